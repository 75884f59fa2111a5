if (!exists('brittle_output')) brittle_output = 'divergence-biased.png'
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

set title 'The same in the biased frame'
set xlabel 'time (µs)'
set ylabel '|d_y(a) + d_y(b)| / |d_y(a)|'
set logscale y
set format y '1e%T'
set yrange [*:*]
plot 'divergence-biased.csv' using ($1*1000000):($2*1) skip 1 with lines title 'r-float-biased-nearest: float, biased frame, round to nearest', \
     'divergence-biased.csv' using ($1*1000000):($3*1) skip 1 with lines title 'r-float-biased-seed1: float, biased frame, stochastic, seed 1', \
     'divergence-biased.csv' using ($1*1000000):($4*1) skip 1 with lines title 'r-float-biased-seed2: float, biased frame, stochastic, seed 2', \
     'divergence-biased.csv' using ($1*1000000):($5*1) skip 1 with lines title 'r-float-biased-seed3: float, biased frame, stochastic, seed 3', \
     'divergence-biased.csv' using ($1*1000000):($6*1) skip 1 with lines title 'r-float-biased-seed4: float, biased frame, stochastic, seed 4', \
     'divergence-biased.csv' using ($1*1000000):($7*1) skip 1 with lines title 'r-float-biased-seed5: float, biased frame, stochastic, seed 5', \
     'divergence-biased.csv' using ($1*1000000):($8*1) skip 1 with lines title 'r-float-biased-seed6: float, biased frame, stochastic, seed 6', \
     'divergence-biased.csv' using ($1*1000000):($9*1) skip 1 with lines title 'r-double-biased-nearest: double, biased frame, round to nearest', \
     'divergence-biased.csv' using ($1*1000000):($10*1) skip 1 with lines title 'r-double-biased-seed1: double, biased frame, stochastic, seed 1', \
     'divergence-biased.csv' using ($1*1000000):($11*1) skip 1 with lines title 'r-double-biased-seed2: double, biased frame, stochastic, seed 2', \
     'divergence-biased.csv' using ($1*1000000):($12*1) skip 1 with lines title 'r-double-biased-seed3: double, biased frame, stochastic, seed 3', \
     'divergence-biased.csv' using ($1*1000000):($13*1) skip 1 with lines title 'r-double-biased-seed4: double, biased frame, stochastic, seed 4', \
     'divergence-biased.csv' using ($1*1000000):($14*1) skip 1 with lines title 'r-double-biased-seed5: double, biased frame, stochastic, seed 5', \
     'divergence-biased.csv' using ($1*1000000):($15*1) skip 1 with lines title 'r-double-biased-seed6: double, biased frame, stochastic, seed 6', \
     'divergence-biased-paper.csv' using ($1*1000000):($2*1) skip 1 with points pt 7 ps 1.5 title 'paper, biased'
unset multiplot
