if (!exists('brittle_output')) brittle_output = 'cost-error.png'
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
set title 'The price of accuracy (203 x 82): time per bond update against the error vs the reference at 5 us'
set xlabel 'error vs reference at 5 µs'
set ylabel 'ns per bond update (ns)'
set logscale x
set format x '1e%T'
set logscale y
set format y '%g'
plot 'cost-error.csv' using 2:(($4 == 0 && $5 == 0) ? $3 : NaN) skip 1 with points pt 7 ps 1.6 lt 1 title 'float, plain', \
     'cost-error.csv' using 2:(($4 == 0 && $5 == 1) ? $3 : NaN) skip 1 with points pt 5 ps 1.6 lt 1 notitle, \
     'cost-error.csv' using 2:(($4 == 0 && $5 == 2) ? $3 : NaN) skip 1 with points pt 9 ps 1.6 lt 1 notitle, \
     'cost-error.csv' using 2:(($4 == 0 && $5 == 3) ? $3 : NaN) skip 1 with points pt 11 ps 1.6 lt 1 notitle, \
     'cost-error.csv' using 2:(($4 == 1 && $5 == 0) ? $3 : NaN) skip 1 with points pt 7 ps 1.6 lt 2 title 'float, kahan', \
     'cost-error.csv' using 2:(($4 == 1 && $5 == 1) ? $3 : NaN) skip 1 with points pt 5 ps 1.6 lt 2 notitle, \
     'cost-error.csv' using 2:(($4 == 1 && $5 == 2) ? $3 : NaN) skip 1 with points pt 9 ps 1.6 lt 2 notitle, \
     'cost-error.csv' using 2:(($4 == 1 && $5 == 3) ? $3 : NaN) skip 1 with points pt 11 ps 1.6 lt 2 notitle, \
     'cost-error.csv' using 2:(($4 == 2 && $5 == 0) ? $3 : NaN) skip 1 with points pt 7 ps 1.6 lt 3 title 'double, plain', \
     'cost-error.csv' using 2:(($4 == 2 && $5 == 1) ? $3 : NaN) skip 1 with points pt 5 ps 1.6 lt 3 notitle, \
     'cost-error.csv' using 2:(($4 == 2 && $5 == 2) ? $3 : NaN) skip 1 with points pt 9 ps 1.6 lt 3 notitle, \
     'cost-error.csv' using 2:(($4 == 2 && $5 == 3) ? $3 : NaN) skip 1 with points pt 11 ps 1.6 lt 3 notitle, \
     'cost-error.csv' using 2:(($4 == 3 && $5 == 0) ? $3 : NaN) skip 1 with points pt 7 ps 1.6 lt 4 title 'double, kahan', \
     'cost-error.csv' using 2:(($4 == 3 && $5 == 1) ? $3 : NaN) skip 1 with points pt 5 ps 1.6 lt 4 notitle, \
     'cost-error.csv' using 2:(($4 == 3 && $5 == 2) ? $3 : NaN) skip 1 with points pt 9 ps 1.6 lt 4 notitle, \
     'cost-error.csv' using 2:(($4 == 3 && $5 == 3) ? $3 : NaN) skip 1 with points pt 11 ps 1.6 lt 4 notitle, \
     'cost-error.csv' using 2:(($4 == 4 && $5 == 0) ? $3 : NaN) skip 1 with points pt 7 ps 1.6 lt 5 title 'long double, plain', \
     'cost-error.csv' using 2:(($4 == 4 && $5 == 1) ? $3 : NaN) skip 1 with points pt 5 ps 1.6 lt 5 notitle, \
     'cost-error.csv' using 2:(($4 == 4 && $5 == 2) ? $3 : NaN) skip 1 with points pt 9 ps 1.6 lt 5 notitle, \
     'cost-error.csv' using 2:(($4 == 4 && $5 == 3) ? $3 : NaN) skip 1 with points pt 11 ps 1.6 lt 5 notitle, \
     'cost-error.csv' using 2:(($4 == 5 && $5 == 0) ? $3 : NaN) skip 1 with points pt 7 ps 1.6 lt 6 title 'long double, kahan', \
     'cost-error.csv' using 2:(($4 == 5 && $5 == 1) ? $3 : NaN) skip 1 with points pt 5 ps 1.6 lt 6 notitle, \
     'cost-error.csv' using 2:(($4 == 5 && $5 == 2) ? $3 : NaN) skip 1 with points pt 9 ps 1.6 lt 6 notitle, \
     'cost-error.csv' using 2:(($4 == 5 && $5 == 3) ? $3 : NaN) skip 1 with points pt 11 ps 1.6 lt 6 notitle, \
     'cost-error.csv' using 2:(($4 == 6 && $5 == 0) ? $3 : NaN) skip 1 with points pt 7 ps 1.6 lt 7 title 'float, plain, stable stretch', \
     'cost-error.csv' using 2:(($4 == 6 && $5 == 1) ? $3 : NaN) skip 1 with points pt 5 ps 1.6 lt 7 notitle, \
     'cost-error.csv' using 2:(($4 == 6 && $5 == 2) ? $3 : NaN) skip 1 with points pt 9 ps 1.6 lt 7 notitle, \
     'cost-error.csv' using 2:(($4 == 6 && $5 == 3) ? $3 : NaN) skip 1 with points pt 11 ps 1.6 lt 7 notitle, \
     'cost-error.csv' using 2:(($4 == 7 && $5 == 0) ? $3 : NaN) skip 1 with points pt 7 ps 1.6 lc rgb '#7F3C8D' title 'double, plain, stable stretch', \
     'cost-error.csv' using 2:(($4 == 7 && $5 == 1) ? $3 : NaN) skip 1 with points pt 5 ps 1.6 lc rgb '#7F3C8D' notitle, \
     'cost-error.csv' using 2:(($4 == 7 && $5 == 2) ? $3 : NaN) skip 1 with points pt 9 ps 1.6 lc rgb '#7F3C8D' notitle, \
     'cost-error.csv' using 2:(($4 == 7 && $5 == 3) ? $3 : NaN) skip 1 with points pt 11 ps 1.6 lc rgb '#7F3C8D' notitle, \
     'cost-error.csv' using 2:(($4 == 8 && $5 == 0) ? $3 : NaN) skip 1 with points pt 7 ps 1.6 lc rgb '#11A579' title 'long double, plain, stable stretch', \
     'cost-error.csv' using 2:(($4 == 8 && $5 == 1) ? $3 : NaN) skip 1 with points pt 5 ps 1.6 lc rgb '#11A579' notitle, \
     'cost-error.csv' using 2:(($4 == 8 && $5 == 2) ? $3 : NaN) skip 1 with points pt 9 ps 1.6 lc rgb '#11A579' notitle, \
     'cost-error.csv' using 2:(($4 == 8 && $5 == 3) ? $3 : NaN) skip 1 with points pt 11 ps 1.6 lc rgb '#11A579' notitle, \
     'cost-error.csv' using 2:(($4 == 9 && $5 == 0) ? $3 : NaN) skip 1 with points pt 7 ps 1.6 lc rgb '#F2B701' title 'float, plain, stochastic rounding', \
     'cost-error.csv' using 2:(($4 == 9 && $5 == 1) ? $3 : NaN) skip 1 with points pt 5 ps 1.6 lc rgb '#F2B701' notitle, \
     'cost-error.csv' using 2:(($4 == 9 && $5 == 2) ? $3 : NaN) skip 1 with points pt 9 ps 1.6 lc rgb '#F2B701' notitle, \
     'cost-error.csv' using 2:(($4 == 9 && $5 == 3) ? $3 : NaN) skip 1 with points pt 11 ps 1.6 lc rgb '#F2B701' notitle, \
     'cost-error.csv' using 2:(($4 == 10 && $5 == 0) ? $3 : NaN) skip 1 with points pt 7 ps 1.6 lc rgb '#E73F74' title 'double, plain, stochastic rounding', \
     'cost-error.csv' using 2:(($4 == 10 && $5 == 1) ? $3 : NaN) skip 1 with points pt 5 ps 1.6 lc rgb '#E73F74' notitle, \
     'cost-error.csv' using 2:(($4 == 10 && $5 == 2) ? $3 : NaN) skip 1 with points pt 9 ps 1.6 lc rgb '#E73F74' notitle, \
     'cost-error.csv' using 2:(($4 == 10 && $5 == 3) ? $3 : NaN) skip 1 with points pt 11 ps 1.6 lc rgb '#E73F74' notitle, \
     'cost-error.csv' using 2:(($4 == 11 && $5 == 0) ? $3 : NaN) skip 1 with points pt 7 ps 1.6 lc rgb '#3969AC' title 'double-double, plain', \
     'cost-error.csv' using 2:(($4 == 11 && $5 == 1) ? $3 : NaN) skip 1 with points pt 5 ps 1.6 lc rgb '#3969AC' notitle, \
     'cost-error.csv' using 2:(($4 == 11 && $5 == 2) ? $3 : NaN) skip 1 with points pt 9 ps 1.6 lc rgb '#3969AC' notitle, \
     'cost-error.csv' using 2:(($4 == 11 && $5 == 3) ? $3 : NaN) skip 1 with points pt 11 ps 1.6 lc rgb '#3969AC' notitle, \
     NaN with points pt 7 ps 1.6 lc rgb '#555555' title 'search order, symmetric frame', \
     NaN with points pt 5 ps 1.6 lc rgb '#555555' title 'search order, biased frame', \
     NaN with points pt 9 ps 1.6 lc rgb '#555555' title 'mirrored order, symmetric frame', \
     NaN with points pt 11 ps 1.6 lc rgb '#555555' title 'mirrored order, biased frame'
