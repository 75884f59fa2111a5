if (!exists('brittle_output')) brittle_output = 'divergence.png'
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

set title 'Mirror-pair divergence: round to nearest and six stochastic draws, float and double'
set xlabel 'time (µs)'
set ylabel '|d_y(a) + d_y(b)| / |d_y(a)|'
set logscale y
set format y '1e%T'
set yrange [*:*]
plot 'divergence.csv' using ($1*1000000):($2*1) skip 1 with lines title 'r-float-nearest: float, round to nearest', \
     'divergence.csv' using ($1*1000000):($3*1) skip 1 with lines title 'r-float-seed1: float, stochastic, seed 1', \
     'divergence.csv' using ($1*1000000):($4*1) skip 1 with lines title 'r-float-seed2: float, stochastic, seed 2', \
     'divergence.csv' using ($1*1000000):($5*1) skip 1 with lines title 'r-float-seed3: float, stochastic, seed 3', \
     'divergence.csv' using ($1*1000000):($6*1) skip 1 with lines title 'r-float-seed4: float, stochastic, seed 4', \
     'divergence.csv' using ($1*1000000):($7*1) skip 1 with lines title 'r-float-seed5: float, stochastic, seed 5', \
     'divergence.csv' using ($1*1000000):($8*1) skip 1 with lines title 'r-float-seed6: float, stochastic, seed 6', \
     'divergence.csv' using ($1*1000000):($9*1) skip 1 with lines title 'r-double-nearest: double, round to nearest', \
     'divergence.csv' using ($1*1000000):($10*1) skip 1 with lines title 'r-double-seed1: double, stochastic, seed 1', \
     'divergence.csv' using ($1*1000000):($11*1) skip 1 with lines title 'r-double-seed2: double, stochastic, seed 2', \
     'divergence.csv' using ($1*1000000):($12*1) skip 1 with lines title 'r-double-seed3: double, stochastic, seed 3', \
     'divergence.csv' using ($1*1000000):($13*1) skip 1 with lines title 'r-double-seed4: double, stochastic, seed 4', \
     'divergence.csv' using ($1*1000000):($14*1) skip 1 with lines title 'r-double-seed5: double, stochastic, seed 5', \
     'divergence.csv' using ($1*1000000):($15*1) skip 1 with lines title 'r-double-seed6: double, stochastic, seed 6', \
     'divergence-paper.csv' using ($1*1000000):($2*1) skip 1 with points pt 7 ps 1.5 title 'paper, symmetric'
unset multiplot
