if (!exists('brittle_output')) brittle_output = 'ledger.png'
set encoding utf8
set terminal pngcairo size 6329,1580 font 'DejaVu Sans,11' noenhanced
set output brittle_output
set datafile separator ','
set linetype 1 lc rgb '#0072B2' lw 2
set linetype 2 lc rgb '#D55E00' lw 2
set linetype 3 lc rgb '#009E73' lw 2
set linetype 4 lc rgb '#CC79A7' lw 2
set linetype 5 lc rgb '#E69F00' lw 2
set linetype 6 lc rgb '#56B4E9' lw 2
set linetype 7 lc rgb '#000000' lw 2
set linetype 8 lc rgb '#0072B2' lw 2 dt 2
set linetype 9 lc rgb '#D55E00' lw 2 dt 2
set linetype 10 lc rgb '#009E73' lw 2 dt 2
set linetype 11 lc rgb '#CC79A7' lw 2 dt 2
set linetype 12 lc rgb '#E69F00' lw 2 dt 2
set linetype 13 lc rgb '#56B4E9' lw 2 dt 2
set linetype 14 lc rgb '#000000' lw 2 dt 2
set linetype cycle 14
set title 'The paper''s statements: verdicts by configuration'
set key below horizontal
set tics nomirror scale 0
unset border
set xrange [-0.5:48.5]
set yrange [59.5:-0.5]
set xtics rotate by 30 right ('paper' 0, 'float' 1, 'authors_code' 2, 'whole_field_measure' 3, 'float_stable_stretch' 4, 'perturbed_traction_1em3' 5, 'double' 6, 'single-coordinates' 7, 'single-displacements' 8, 'single-force-sums' 9, 'single-stretch' 10, 'single-constants' 11, 'single-delta' 12, 'single-micromodulus' 13, 'single-critical-stretch' 14, 'single-time-step' 15, 'single-traction' 16, 'coordinates-8-decimals' 17, 'position-verlet' 18, 'segment-precrack' 19, 'vertex' 20, 'vertex-per-node-horizon' 21, 'vertex-8-decimals' 22, 'vertex-8-decimals-per-node-horizon' 23, 'authors-preset' 24, 'authors-code' 25, 'paper 203 x 82' 26, 'authors_code 203 x 82' 27, 'authors-vertex-nodes' 28, 'authors-partial-volumes' 29, 'authors-micromodulus' 30, 'authors-unbreakable-rows' 31, 'authors-in-loop-update' 32, 'in_loop_mirrored' 33, 'authors-in-loop-update-mirrored' 34, 'authors-set-mirrored' 35, 'in_loop' 36, 'authors-max-damage-pair' 37, 'authors-precut-damage' 38, 'authors_code_mirrored' 39, 'edges_in_loop_mirrored' 40, 'unbreakable_rows' 41, 'upper_half' 42, 'damage_dependent' 43, 'float-damage_dependent' 44, 'biased' 45, 'float-biased' 46, 'mirrored' 47, 'float-mirrored' 48)
set ytics ('t1-grows' 0, 't1-biased-larger' 1, 't1-symmetric-values' 2, 't1-biased-values' 3, '4a-branches' 4, '4a-symmetric' 5, '4b-more-asymmetric' 6, '4c-asymmetric' 7, '4c-more-branching' 8, '6-flat' 9, '6-growth' 10, '6-cap' 11, '7-single-branching' 12, '7-symmetry-breaking' 13, '7-similar-speeds' 14, '9-toward-notch' 15, '9a-single' 16, '9-successive' 17, '9d-asymmetric' 18, '9-damage-dependent-enhances' 19, '10-attempt-13us' 20, '10-lower-arrests' 21, '10-branching-21us' 22, '10-secondary-75us' 23, '10-secondary-after-edge' 24, '11-secondary' 25, '11-after-edge' 26, 'audit-order-breaks' 27, 'audit-mirrored-exact' 28, '9c-asymmetric-paper' 29, 'sens-exact-practical' 30, 'sens-grows' 31, 'sens-unstable-crack' 32, 'sens-not-branching' 33, 'sens-easily-severe' 34, 'st-probe-range' 35, 'st-fixed-s0-speeds-a' 36, 'st-fixed-s0-speeds-b' 37, 'st-fixed-s0-speeds-c' 38, 'st-lose-symmetry-soon' 39, 'st-enhanced-by-s0' 40, 'st-waves-ahead-31us' 41, 'st-tips-reach-edge' 42, 'st-stable-time-step' 43, 'ss-only-place' 44, 'rg-inherent' 45, 'rg-visible' 46, 'ls-no-branching-below-12' 47, 'ls-runs-below-12' 48, 'ls-straight-06' 49, 'ls-straight-08' 50, 'ls-straight-10' 51, 'ls-straight-11' 52, 'ls-branching-above-12' 53, 'ls-more-branching-events' 54, 'ls-wider-area' 55, 'mc-const-branches' 56, 'mc-const-branch-x' 57, 'mc-const-speed' 58, 'digits-visible-double' 59)
plot 'ledger.csv' using 2:(($3 == 0) ? $1 : NaN):(0.47):(0.47) skip 1 with boxxyerror fs solid 1.0 noborder fc rgb '#009E73' title 'agrees', \
     'ledger.csv' using 2:(($3 == 1) ? $1 : NaN):(0.47):(0.47) skip 1 with boxxyerror fs solid 1.0 noborder fc rgb '#D55E00' title 'differs', \
     'ledger.csv' using 2:(($3 == 2) ? $1 : NaN):(0.47):(0.47) skip 1 with boxxyerror fs solid 1.0 noborder fc rgb '#CC79A7' title 'agrees and differs (its claims disagree)', \
     'ledger.csv' using 2:(($3 == 3) ? $1 : NaN):(0.47):(0.47) skip 1 with boxxyerror fs solid 1.0 noborder fc rgb '#9ECAE9' title 'exploratory (no verdict)', \
     'ledger.csv' using 2:(($3 == 4) ? $1 : NaN):(0.47):(0.47) skip 1 with boxxyerror fs solid 1.0 noborder fc rgb '#BBBBBB' title 'not measured', \
     'ledger.csv' using 2:(($3 == 5) ? $1 : NaN):(0.47):(0.47) skip 1 with boxxyerror fs solid 1.0 noborder fc rgb '#F0F0F0' title 'not tested', \
     'ledger.csv' using 2:(($4 == 0) ? $1 : NaN) skip 1 with points pt 7 ps 1.3 lc rgb '#000000' title 'measured cause', \
     'ledger.csv' using 2:(($4 == 1) ? $1 : NaN) skip 1 with points pt 6 ps 1.3 lc rgb '#000000' title 'unexplained', \
     'ledger.csv' using 2:(($4 == 2) ? $1 : NaN) skip 1 with points pt 2 ps 1.3 lc rgb '#000000' title 'no cause recorded'
