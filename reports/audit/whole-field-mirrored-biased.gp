if (!exists('brittle_output')) brittle_output = 'whole-field-mirrored-biased.png'
set encoding utf8
set terminal pngcairo size 760,500 font 'DejaVu Sans,11' noenhanced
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
set multiplot layout 1,1
set grid lc rgb '#dddddd'
set key below maxrows 3
set tics out nomirror

set title 'Whole-field mirror divergence, mirrored order in the biased frame: what the coordinates alone contribute (404 x 162)'
set xlabel 'time (µs)'
set ylabel 'whole-field mirror divergence'
set logscale y
set format y '1e%T'
set yrange [*:*]
plot 'whole-field-mirrored-biased.csv' using ($1*1000000):($2*1) skip 1 with lines title 'm-float-mirrored-plain-biased: float, mirrored, plain, biased', \
     'whole-field-mirrored-biased.csv' using ($1*1000000):($3*1) skip 1 with lines title 'm-float-mirrored-kahan-biased: float, mirrored, kahan, biased', \
     'whole-field-mirrored-biased.csv' using ($1*1000000):($4*1) skip 1 with lines title 'm-double-mirrored-plain-biased: double, mirrored, plain, biased', \
     'whole-field-mirrored-biased.csv' using ($1*1000000):($5*1) skip 1 with lines title 'm-double-mirrored-kahan-biased: double, mirrored, kahan, biased'
unset multiplot
