if (!exists('brittle_output')) brittle_output = 'tip-speed.png'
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

set title 'Tip speed of the longest branch'
set xlabel 'time (µs)'
set ylabel 'tip speed of the longest branch (m/s)'
unset logscale y
set format y '%g'
set yrange [*:*]
plot 'tip-speed.csv' using ($1*1000000):($2*1) skip 1 with lines title 'mc-const-m2: m = 2.005, 202 x 80, constant s0', \
     'tip-speed.csv' using ($1*1000000):($3*1) skip 1 with lines title 'mc-const-m3: m = 3.0075, 303 x 122, constant s0', \
     'tip-speed.csv' using ($1*1000000):($4*1) skip 1 with lines title 'mc-const-m4: m = 4.01, 404 x 162, constant s0', \
     'tip-speed.csv' using ($1*1000000):($5*1) skip 1 with lines title 'mc-const-m5: m = 5.0125, 505 x 202, constant s0', \
     'tip-speed.csv' using ($1*1000000):($6*1) skip 1 with lines title 'mc-const-m6: m = 6.015, 606 x 242, constant s0', \
     'tip-speed.csv' using ($1*1000000):($7*1) skip 1 with lines title 'mc-dd-m2: m = 2.005, 202 x 80, damage-dependent s0', \
     'tip-speed.csv' using ($1*1000000):($8*1) skip 1 with lines title 'mc-dd-m3: m = 3.0075, 303 x 122, damage-dependent s0', \
     'tip-speed.csv' using ($1*1000000):($9*1) skip 1 with lines title 'mc-dd-m4: m = 4.01, 404 x 162, damage-dependent s0', \
     'tip-speed.csv' using ($1*1000000):($10*1) skip 1 with lines title 'mc-dd-m5: m = 5.0125, 505 x 202, damage-dependent s0', \
     'tip-speed.csv' using ($1*1000000):($11*1) skip 1 with lines title 'mc-dd-m6: m = 6.015, 606 x 242, damage-dependent s0'
unset multiplot
