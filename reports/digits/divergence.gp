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

set title 'Mirror-pair divergence of the 29 draws of each precision, the round-to-nearest runs and the paper''s Table 1 (symmetric frame, constant s0)'
set xlabel 'time (µs)'
set ylabel '|d_y(a) + d_y(b)| / |d_y(a)|'
set logscale y
set format y '1e%T'
set yrange [*:*]
plot 'divergence.csv' using ($1*1000000):($2*1) skip 1 with lines title 'd-float-nearest: float, round to nearest', \
     'divergence.csv' using ($1*1000000):($3*1) skip 1 with lines title 'd-float-seed1: float, stochastic, seed 1', \
     'divergence.csv' using ($1*1000000):($4*1) skip 1 with lines title 'd-float-seed2: float, stochastic, seed 2', \
     'divergence.csv' using ($1*1000000):($5*1) skip 1 with lines title 'd-float-seed3: float, stochastic, seed 3', \
     'divergence.csv' using ($1*1000000):($6*1) skip 1 with lines title 'd-float-seed4: float, stochastic, seed 4', \
     'divergence.csv' using ($1*1000000):($7*1) skip 1 with lines title 'd-float-seed5: float, stochastic, seed 5', \
     'divergence.csv' using ($1*1000000):($8*1) skip 1 with lines title 'd-float-seed6: float, stochastic, seed 6', \
     'divergence.csv' using ($1*1000000):($9*1) skip 1 with lines title 'd-float-seed7: float, stochastic, seed 7', \
     'divergence.csv' using ($1*1000000):($10*1) skip 1 with lines title 'd-float-seed8: float, stochastic, seed 8', \
     'divergence.csv' using ($1*1000000):($11*1) skip 1 with lines title 'd-float-seed9: float, stochastic, seed 9', \
     'divergence.csv' using ($1*1000000):($12*1) skip 1 with lines title 'd-float-seed10: float, stochastic, seed 10', \
     'divergence.csv' using ($1*1000000):($13*1) skip 1 with lines title 'd-float-seed11: float, stochastic, seed 11', \
     'divergence.csv' using ($1*1000000):($14*1) skip 1 with lines title 'd-float-seed12: float, stochastic, seed 12', \
     'divergence.csv' using ($1*1000000):($15*1) skip 1 with lines title 'd-float-seed13: float, stochastic, seed 13', \
     'divergence.csv' using ($1*1000000):($16*1) skip 1 with lines title 'd-float-seed14: float, stochastic, seed 14', \
     'divergence.csv' using ($1*1000000):($17*1) skip 1 with lines title 'd-float-seed15: float, stochastic, seed 15', \
     'divergence.csv' using ($1*1000000):($18*1) skip 1 with lines title 'd-float-seed16: float, stochastic, seed 16', \
     'divergence.csv' using ($1*1000000):($19*1) skip 1 with lines title 'd-float-seed17: float, stochastic, seed 17', \
     'divergence.csv' using ($1*1000000):($20*1) skip 1 with lines title 'd-float-seed18: float, stochastic, seed 18', \
     'divergence.csv' using ($1*1000000):($21*1) skip 1 with lines title 'd-float-seed19: float, stochastic, seed 19', \
     'divergence.csv' using ($1*1000000):($22*1) skip 1 with lines title 'd-float-seed20: float, stochastic, seed 20', \
     'divergence.csv' using ($1*1000000):($23*1) skip 1 with lines title 'd-float-seed21: float, stochastic, seed 21', \
     'divergence.csv' using ($1*1000000):($24*1) skip 1 with lines title 'd-float-seed22: float, stochastic, seed 22', \
     'divergence.csv' using ($1*1000000):($25*1) skip 1 with lines title 'd-float-seed23: float, stochastic, seed 23', \
     'divergence.csv' using ($1*1000000):($26*1) skip 1 with lines title 'd-float-seed24: float, stochastic, seed 24', \
     'divergence.csv' using ($1*1000000):($27*1) skip 1 with lines title 'd-float-seed25: float, stochastic, seed 25', \
     'divergence.csv' using ($1*1000000):($28*1) skip 1 with lines title 'd-float-seed26: float, stochastic, seed 26', \
     'divergence.csv' using ($1*1000000):($29*1) skip 1 with lines title 'd-float-seed27: float, stochastic, seed 27', \
     'divergence.csv' using ($1*1000000):($30*1) skip 1 with lines title 'd-float-seed28: float, stochastic, seed 28', \
     'divergence.csv' using ($1*1000000):($31*1) skip 1 with lines title 'd-float-seed29: float, stochastic, seed 29', \
     'divergence.csv' using ($1*1000000):($32*1) skip 1 with lines title 'd-double-nearest: double, round to nearest', \
     'divergence.csv' using ($1*1000000):($33*1) skip 1 with lines title 'd-double-seed1: double, stochastic, seed 1', \
     'divergence.csv' using ($1*1000000):($34*1) skip 1 with lines title 'd-double-seed2: double, stochastic, seed 2', \
     'divergence.csv' using ($1*1000000):($35*1) skip 1 with lines title 'd-double-seed3: double, stochastic, seed 3', \
     'divergence.csv' using ($1*1000000):($36*1) skip 1 with lines title 'd-double-seed4: double, stochastic, seed 4', \
     'divergence.csv' using ($1*1000000):($37*1) skip 1 with lines title 'd-double-seed5: double, stochastic, seed 5', \
     'divergence.csv' using ($1*1000000):($38*1) skip 1 with lines title 'd-double-seed6: double, stochastic, seed 6', \
     'divergence.csv' using ($1*1000000):($39*1) skip 1 with lines title 'd-double-seed7: double, stochastic, seed 7', \
     'divergence.csv' using ($1*1000000):($40*1) skip 1 with lines title 'd-double-seed8: double, stochastic, seed 8', \
     'divergence.csv' using ($1*1000000):($41*1) skip 1 with lines title 'd-double-seed9: double, stochastic, seed 9', \
     'divergence.csv' using ($1*1000000):($42*1) skip 1 with lines title 'd-double-seed10: double, stochastic, seed 10', \
     'divergence.csv' using ($1*1000000):($43*1) skip 1 with lines title 'd-double-seed11: double, stochastic, seed 11', \
     'divergence.csv' using ($1*1000000):($44*1) skip 1 with lines title 'd-double-seed12: double, stochastic, seed 12', \
     'divergence.csv' using ($1*1000000):($45*1) skip 1 with lines title 'd-double-seed13: double, stochastic, seed 13', \
     'divergence.csv' using ($1*1000000):($46*1) skip 1 with lines title 'd-double-seed14: double, stochastic, seed 14', \
     'divergence.csv' using ($1*1000000):($47*1) skip 1 with lines title 'd-double-seed15: double, stochastic, seed 15', \
     'divergence.csv' using ($1*1000000):($48*1) skip 1 with lines title 'd-double-seed16: double, stochastic, seed 16', \
     'divergence.csv' using ($1*1000000):($49*1) skip 1 with lines title 'd-double-seed17: double, stochastic, seed 17', \
     'divergence.csv' using ($1*1000000):($50*1) skip 1 with lines title 'd-double-seed18: double, stochastic, seed 18', \
     'divergence.csv' using ($1*1000000):($51*1) skip 1 with lines title 'd-double-seed19: double, stochastic, seed 19', \
     'divergence.csv' using ($1*1000000):($52*1) skip 1 with lines title 'd-double-seed20: double, stochastic, seed 20', \
     'divergence.csv' using ($1*1000000):($53*1) skip 1 with lines title 'd-double-seed21: double, stochastic, seed 21', \
     'divergence.csv' using ($1*1000000):($54*1) skip 1 with lines title 'd-double-seed22: double, stochastic, seed 22', \
     'divergence.csv' using ($1*1000000):($55*1) skip 1 with lines title 'd-double-seed23: double, stochastic, seed 23', \
     'divergence.csv' using ($1*1000000):($56*1) skip 1 with lines title 'd-double-seed24: double, stochastic, seed 24', \
     'divergence.csv' using ($1*1000000):($57*1) skip 1 with lines title 'd-double-seed25: double, stochastic, seed 25', \
     'divergence.csv' using ($1*1000000):($58*1) skip 1 with lines title 'd-double-seed26: double, stochastic, seed 26', \
     'divergence.csv' using ($1*1000000):($59*1) skip 1 with lines title 'd-double-seed27: double, stochastic, seed 27', \
     'divergence.csv' using ($1*1000000):($60*1) skip 1 with lines title 'd-double-seed28: double, stochastic, seed 28', \
     'divergence.csv' using ($1*1000000):($61*1) skip 1 with lines title 'd-double-seed29: double, stochastic, seed 29', \
     'divergence-paper.csv' using ($1*1000000):($2*1) skip 1 with points pt 7 ps 1.5 title 'paper, symmetric'
unset multiplot
