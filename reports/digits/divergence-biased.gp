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

set title 'Mirror-pair divergence in the biased frame: the 29 draws of each precision, the round-to-nearest runs and the paper''s Table 1 biased column'
set xlabel 'time (µs)'
set ylabel '|d_y(a) + d_y(b)| / |d_y(a)|'
set logscale y
set format y '1e%T'
set yrange [*:*]
plot 'divergence-biased.csv' using ($1*1000000):($2*1) skip 1 with lines title 'd-float-biased-nearest: float, biased frame, round to nearest', \
     'divergence-biased.csv' using ($1*1000000):($3*1) skip 1 with lines title 'd-float-biased-seed1: float, biased frame, stochastic, seed 1', \
     'divergence-biased.csv' using ($1*1000000):($4*1) skip 1 with lines title 'd-float-biased-seed2: float, biased frame, stochastic, seed 2', \
     'divergence-biased.csv' using ($1*1000000):($5*1) skip 1 with lines title 'd-float-biased-seed3: float, biased frame, stochastic, seed 3', \
     'divergence-biased.csv' using ($1*1000000):($6*1) skip 1 with lines title 'd-float-biased-seed4: float, biased frame, stochastic, seed 4', \
     'divergence-biased.csv' using ($1*1000000):($7*1) skip 1 with lines title 'd-float-biased-seed5: float, biased frame, stochastic, seed 5', \
     'divergence-biased.csv' using ($1*1000000):($8*1) skip 1 with lines title 'd-float-biased-seed6: float, biased frame, stochastic, seed 6', \
     'divergence-biased.csv' using ($1*1000000):($9*1) skip 1 with lines title 'd-float-biased-seed7: float, biased frame, stochastic, seed 7', \
     'divergence-biased.csv' using ($1*1000000):($10*1) skip 1 with lines title 'd-float-biased-seed8: float, biased frame, stochastic, seed 8', \
     'divergence-biased.csv' using ($1*1000000):($11*1) skip 1 with lines title 'd-float-biased-seed9: float, biased frame, stochastic, seed 9', \
     'divergence-biased.csv' using ($1*1000000):($12*1) skip 1 with lines title 'd-float-biased-seed10: float, biased frame, stochastic, seed 10', \
     'divergence-biased.csv' using ($1*1000000):($13*1) skip 1 with lines title 'd-float-biased-seed11: float, biased frame, stochastic, seed 11', \
     'divergence-biased.csv' using ($1*1000000):($14*1) skip 1 with lines title 'd-float-biased-seed12: float, biased frame, stochastic, seed 12', \
     'divergence-biased.csv' using ($1*1000000):($15*1) skip 1 with lines title 'd-float-biased-seed13: float, biased frame, stochastic, seed 13', \
     'divergence-biased.csv' using ($1*1000000):($16*1) skip 1 with lines title 'd-float-biased-seed14: float, biased frame, stochastic, seed 14', \
     'divergence-biased.csv' using ($1*1000000):($17*1) skip 1 with lines title 'd-float-biased-seed15: float, biased frame, stochastic, seed 15', \
     'divergence-biased.csv' using ($1*1000000):($18*1) skip 1 with lines title 'd-float-biased-seed16: float, biased frame, stochastic, seed 16', \
     'divergence-biased.csv' using ($1*1000000):($19*1) skip 1 with lines title 'd-float-biased-seed17: float, biased frame, stochastic, seed 17', \
     'divergence-biased.csv' using ($1*1000000):($20*1) skip 1 with lines title 'd-float-biased-seed18: float, biased frame, stochastic, seed 18', \
     'divergence-biased.csv' using ($1*1000000):($21*1) skip 1 with lines title 'd-float-biased-seed19: float, biased frame, stochastic, seed 19', \
     'divergence-biased.csv' using ($1*1000000):($22*1) skip 1 with lines title 'd-float-biased-seed20: float, biased frame, stochastic, seed 20', \
     'divergence-biased.csv' using ($1*1000000):($23*1) skip 1 with lines title 'd-float-biased-seed21: float, biased frame, stochastic, seed 21', \
     'divergence-biased.csv' using ($1*1000000):($24*1) skip 1 with lines title 'd-float-biased-seed22: float, biased frame, stochastic, seed 22', \
     'divergence-biased.csv' using ($1*1000000):($25*1) skip 1 with lines title 'd-float-biased-seed23: float, biased frame, stochastic, seed 23', \
     'divergence-biased.csv' using ($1*1000000):($26*1) skip 1 with lines title 'd-float-biased-seed24: float, biased frame, stochastic, seed 24', \
     'divergence-biased.csv' using ($1*1000000):($27*1) skip 1 with lines title 'd-float-biased-seed25: float, biased frame, stochastic, seed 25', \
     'divergence-biased.csv' using ($1*1000000):($28*1) skip 1 with lines title 'd-float-biased-seed26: float, biased frame, stochastic, seed 26', \
     'divergence-biased.csv' using ($1*1000000):($29*1) skip 1 with lines title 'd-float-biased-seed27: float, biased frame, stochastic, seed 27', \
     'divergence-biased.csv' using ($1*1000000):($30*1) skip 1 with lines title 'd-float-biased-seed28: float, biased frame, stochastic, seed 28', \
     'divergence-biased.csv' using ($1*1000000):($31*1) skip 1 with lines title 'd-float-biased-seed29: float, biased frame, stochastic, seed 29', \
     'divergence-biased.csv' using ($1*1000000):($32*1) skip 1 with lines title 'd-double-biased-nearest: double, biased frame, round to nearest', \
     'divergence-biased.csv' using ($1*1000000):($33*1) skip 1 with lines title 'd-double-biased-seed1: double, biased frame, stochastic, seed 1', \
     'divergence-biased.csv' using ($1*1000000):($34*1) skip 1 with lines title 'd-double-biased-seed2: double, biased frame, stochastic, seed 2', \
     'divergence-biased.csv' using ($1*1000000):($35*1) skip 1 with lines title 'd-double-biased-seed3: double, biased frame, stochastic, seed 3', \
     'divergence-biased.csv' using ($1*1000000):($36*1) skip 1 with lines title 'd-double-biased-seed4: double, biased frame, stochastic, seed 4', \
     'divergence-biased.csv' using ($1*1000000):($37*1) skip 1 with lines title 'd-double-biased-seed5: double, biased frame, stochastic, seed 5', \
     'divergence-biased.csv' using ($1*1000000):($38*1) skip 1 with lines title 'd-double-biased-seed6: double, biased frame, stochastic, seed 6', \
     'divergence-biased.csv' using ($1*1000000):($39*1) skip 1 with lines title 'd-double-biased-seed7: double, biased frame, stochastic, seed 7', \
     'divergence-biased.csv' using ($1*1000000):($40*1) skip 1 with lines title 'd-double-biased-seed8: double, biased frame, stochastic, seed 8', \
     'divergence-biased.csv' using ($1*1000000):($41*1) skip 1 with lines title 'd-double-biased-seed9: double, biased frame, stochastic, seed 9', \
     'divergence-biased.csv' using ($1*1000000):($42*1) skip 1 with lines title 'd-double-biased-seed10: double, biased frame, stochastic, seed 10', \
     'divergence-biased.csv' using ($1*1000000):($43*1) skip 1 with lines title 'd-double-biased-seed11: double, biased frame, stochastic, seed 11', \
     'divergence-biased.csv' using ($1*1000000):($44*1) skip 1 with lines title 'd-double-biased-seed12: double, biased frame, stochastic, seed 12', \
     'divergence-biased.csv' using ($1*1000000):($45*1) skip 1 with lines title 'd-double-biased-seed13: double, biased frame, stochastic, seed 13', \
     'divergence-biased.csv' using ($1*1000000):($46*1) skip 1 with lines title 'd-double-biased-seed14: double, biased frame, stochastic, seed 14', \
     'divergence-biased.csv' using ($1*1000000):($47*1) skip 1 with lines title 'd-double-biased-seed15: double, biased frame, stochastic, seed 15', \
     'divergence-biased.csv' using ($1*1000000):($48*1) skip 1 with lines title 'd-double-biased-seed16: double, biased frame, stochastic, seed 16', \
     'divergence-biased.csv' using ($1*1000000):($49*1) skip 1 with lines title 'd-double-biased-seed17: double, biased frame, stochastic, seed 17', \
     'divergence-biased.csv' using ($1*1000000):($50*1) skip 1 with lines title 'd-double-biased-seed18: double, biased frame, stochastic, seed 18', \
     'divergence-biased.csv' using ($1*1000000):($51*1) skip 1 with lines title 'd-double-biased-seed19: double, biased frame, stochastic, seed 19', \
     'divergence-biased.csv' using ($1*1000000):($52*1) skip 1 with lines title 'd-double-biased-seed20: double, biased frame, stochastic, seed 20', \
     'divergence-biased.csv' using ($1*1000000):($53*1) skip 1 with lines title 'd-double-biased-seed21: double, biased frame, stochastic, seed 21', \
     'divergence-biased.csv' using ($1*1000000):($54*1) skip 1 with lines title 'd-double-biased-seed22: double, biased frame, stochastic, seed 22', \
     'divergence-biased.csv' using ($1*1000000):($55*1) skip 1 with lines title 'd-double-biased-seed23: double, biased frame, stochastic, seed 23', \
     'divergence-biased.csv' using ($1*1000000):($56*1) skip 1 with lines title 'd-double-biased-seed24: double, biased frame, stochastic, seed 24', \
     'divergence-biased.csv' using ($1*1000000):($57*1) skip 1 with lines title 'd-double-biased-seed25: double, biased frame, stochastic, seed 25', \
     'divergence-biased.csv' using ($1*1000000):($58*1) skip 1 with lines title 'd-double-biased-seed26: double, biased frame, stochastic, seed 26', \
     'divergence-biased.csv' using ($1*1000000):($59*1) skip 1 with lines title 'd-double-biased-seed27: double, biased frame, stochastic, seed 27', \
     'divergence-biased.csv' using ($1*1000000):($60*1) skip 1 with lines title 'd-double-biased-seed28: double, biased frame, stochastic, seed 28', \
     'divergence-biased.csv' using ($1*1000000):($61*1) skip 1 with lines title 'd-double-biased-seed29: double, biased frame, stochastic, seed 29', \
     'divergence-biased-paper.csv' using ($1*1000000):($2*1) skip 1 with points pt 7 ps 1.5 title 'paper, biased'
unset multiplot
