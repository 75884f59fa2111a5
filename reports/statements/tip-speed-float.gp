if (!exists('brittle_output')) brittle_output = 'tip-speed-float.png'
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

set title 'Tip speed of the longest branch, damage-dependent and constant s0 (float)'
set xlabel 'time (µs)'
set ylabel 'tip speed of the longest branch (m/s)'
unset logscale y
set format y '%g'
set yrange [*:*]
plot 'tip-speed-float.csv' using ($1*1000000):($2*1) skip 1 with lines title 'fig7a-float: Fig. 7a''s grid, 203 x 82, damage-dependent s0, float', \
     'tip-speed-float.csv' using ($1*1000000):($3*1) skip 1 with lines title 'fig7b-float: Fig. 7b''s grid, 404 x 162, damage-dependent s0, float', \
     'tip-speed-float.csv' using ($1*1000000):($4*1) skip 1 with lines title 'fig7c-float: Fig. 7c''s grid, 803 x 322, damage-dependent s0, float', \
     'tip-speed-float.csv' using ($1*1000000):($5*1) skip 1 with lines title 'fixed7a-float: Fig. 7a''s grid, 203 x 82, constant s0, float', \
     'tip-speed-float.csv' using ($1*1000000):($6*1) skip 1 with lines title 'fixed7b-float: Fig. 7b''s grid, 404 x 162, constant s0, float', \
     'tip-speed-float.csv' using ($1*1000000):($7*1) skip 1 with lines title 'fixed7c-float: Fig. 7c''s grid, 803 x 322, constant s0, float'
unset multiplot
