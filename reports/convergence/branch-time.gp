if (!exists('brittle_output')) brittle_output = 'branch-time.png'
set encoding utf8
set terminal pngcairo size 1100,800 font 'DejaVu Sans,11' noenhanced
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
set grid lc rgb '#dddddd'
set tics out nomirror
set key outside right top vertical
set offsets graph 0.05, graph 0.05, graph 0.08, graph 0.08
set title 'When the crack first branches against the horizon'
set xlabel 'horizon delta (mm)'
set ylabel 'first branch time (µs)'
set logscale x
set format x '1e%T'
set format y '%g'
plot 'branch-time.csv' using 2:(($4 == 0 && $5 == 0) ? $3 : NaN) skip 1 with points pt 7 ps 1.6 lt 1 title 'double, plain', \
     NaN with points pt 7 ps 1.6 lc rgb '#555555' title 'search order, symmetric frame'
