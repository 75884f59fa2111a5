if (!exists('brittle_output')) brittle_output = 'divergence-damage.png'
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

set title 'Mirror-pair divergence with the damage-dependent critical stretch (symmetric frame): the 29 draws of each precision and the round-to-nearest runs'
set xlabel 'time (µs)'
set ylabel '|d_y(a) + d_y(b)| / |d_y(a)|'
set logscale y
set format y '1e%T'
set yrange [*:*]
plot 'divergence-damage.csv' using ($1*1000000):($2*1) skip 1 with lines title 'd-float-damage-nearest: float, damage-dependent s_crit, round to nearest', \
     'divergence-damage.csv' using ($1*1000000):($3*1) skip 1 with lines title 'd-float-damage-seed1: float, damage-dependent s_crit, stochastic, seed 1', \
     'divergence-damage.csv' using ($1*1000000):($4*1) skip 1 with lines title 'd-float-damage-seed2: float, damage-dependent s_crit, stochastic, seed 2', \
     'divergence-damage.csv' using ($1*1000000):($5*1) skip 1 with lines title 'd-float-damage-seed3: float, damage-dependent s_crit, stochastic, seed 3', \
     'divergence-damage.csv' using ($1*1000000):($6*1) skip 1 with lines title 'd-float-damage-seed4: float, damage-dependent s_crit, stochastic, seed 4', \
     'divergence-damage.csv' using ($1*1000000):($7*1) skip 1 with lines title 'd-float-damage-seed5: float, damage-dependent s_crit, stochastic, seed 5', \
     'divergence-damage.csv' using ($1*1000000):($8*1) skip 1 with lines title 'd-float-damage-seed6: float, damage-dependent s_crit, stochastic, seed 6', \
     'divergence-damage.csv' using ($1*1000000):($9*1) skip 1 with lines title 'd-float-damage-seed7: float, damage-dependent s_crit, stochastic, seed 7', \
     'divergence-damage.csv' using ($1*1000000):($10*1) skip 1 with lines title 'd-float-damage-seed8: float, damage-dependent s_crit, stochastic, seed 8', \
     'divergence-damage.csv' using ($1*1000000):($11*1) skip 1 with lines title 'd-float-damage-seed9: float, damage-dependent s_crit, stochastic, seed 9', \
     'divergence-damage.csv' using ($1*1000000):($12*1) skip 1 with lines title 'd-float-damage-seed10: float, damage-dependent s_crit, stochastic, seed 10', \
     'divergence-damage.csv' using ($1*1000000):($13*1) skip 1 with lines title 'd-float-damage-seed11: float, damage-dependent s_crit, stochastic, seed 11', \
     'divergence-damage.csv' using ($1*1000000):($14*1) skip 1 with lines title 'd-float-damage-seed12: float, damage-dependent s_crit, stochastic, seed 12', \
     'divergence-damage.csv' using ($1*1000000):($15*1) skip 1 with lines title 'd-float-damage-seed13: float, damage-dependent s_crit, stochastic, seed 13', \
     'divergence-damage.csv' using ($1*1000000):($16*1) skip 1 with lines title 'd-float-damage-seed14: float, damage-dependent s_crit, stochastic, seed 14', \
     'divergence-damage.csv' using ($1*1000000):($17*1) skip 1 with lines title 'd-float-damage-seed15: float, damage-dependent s_crit, stochastic, seed 15', \
     'divergence-damage.csv' using ($1*1000000):($18*1) skip 1 with lines title 'd-float-damage-seed16: float, damage-dependent s_crit, stochastic, seed 16', \
     'divergence-damage.csv' using ($1*1000000):($19*1) skip 1 with lines title 'd-float-damage-seed17: float, damage-dependent s_crit, stochastic, seed 17', \
     'divergence-damage.csv' using ($1*1000000):($20*1) skip 1 with lines title 'd-float-damage-seed18: float, damage-dependent s_crit, stochastic, seed 18', \
     'divergence-damage.csv' using ($1*1000000):($21*1) skip 1 with lines title 'd-float-damage-seed19: float, damage-dependent s_crit, stochastic, seed 19', \
     'divergence-damage.csv' using ($1*1000000):($22*1) skip 1 with lines title 'd-float-damage-seed20: float, damage-dependent s_crit, stochastic, seed 20', \
     'divergence-damage.csv' using ($1*1000000):($23*1) skip 1 with lines title 'd-float-damage-seed21: float, damage-dependent s_crit, stochastic, seed 21', \
     'divergence-damage.csv' using ($1*1000000):($24*1) skip 1 with lines title 'd-float-damage-seed22: float, damage-dependent s_crit, stochastic, seed 22', \
     'divergence-damage.csv' using ($1*1000000):($25*1) skip 1 with lines title 'd-float-damage-seed23: float, damage-dependent s_crit, stochastic, seed 23', \
     'divergence-damage.csv' using ($1*1000000):($26*1) skip 1 with lines title 'd-float-damage-seed24: float, damage-dependent s_crit, stochastic, seed 24', \
     'divergence-damage.csv' using ($1*1000000):($27*1) skip 1 with lines title 'd-float-damage-seed25: float, damage-dependent s_crit, stochastic, seed 25', \
     'divergence-damage.csv' using ($1*1000000):($28*1) skip 1 with lines title 'd-float-damage-seed26: float, damage-dependent s_crit, stochastic, seed 26', \
     'divergence-damage.csv' using ($1*1000000):($29*1) skip 1 with lines title 'd-float-damage-seed27: float, damage-dependent s_crit, stochastic, seed 27', \
     'divergence-damage.csv' using ($1*1000000):($30*1) skip 1 with lines title 'd-float-damage-seed28: float, damage-dependent s_crit, stochastic, seed 28', \
     'divergence-damage.csv' using ($1*1000000):($31*1) skip 1 with lines title 'd-float-damage-seed29: float, damage-dependent s_crit, stochastic, seed 29', \
     'divergence-damage.csv' using ($1*1000000):($32*1) skip 1 with lines title 'd-double-damage-nearest: double, damage-dependent s_crit, round to nearest', \
     'divergence-damage.csv' using ($1*1000000):($33*1) skip 1 with lines title 'd-double-damage-seed1: double, damage-dependent s_crit, stochastic, seed 1', \
     'divergence-damage.csv' using ($1*1000000):($34*1) skip 1 with lines title 'd-double-damage-seed2: double, damage-dependent s_crit, stochastic, seed 2', \
     'divergence-damage.csv' using ($1*1000000):($35*1) skip 1 with lines title 'd-double-damage-seed3: double, damage-dependent s_crit, stochastic, seed 3', \
     'divergence-damage.csv' using ($1*1000000):($36*1) skip 1 with lines title 'd-double-damage-seed4: double, damage-dependent s_crit, stochastic, seed 4', \
     'divergence-damage.csv' using ($1*1000000):($37*1) skip 1 with lines title 'd-double-damage-seed5: double, damage-dependent s_crit, stochastic, seed 5', \
     'divergence-damage.csv' using ($1*1000000):($38*1) skip 1 with lines title 'd-double-damage-seed6: double, damage-dependent s_crit, stochastic, seed 6', \
     'divergence-damage.csv' using ($1*1000000):($39*1) skip 1 with lines title 'd-double-damage-seed7: double, damage-dependent s_crit, stochastic, seed 7', \
     'divergence-damage.csv' using ($1*1000000):($40*1) skip 1 with lines title 'd-double-damage-seed8: double, damage-dependent s_crit, stochastic, seed 8', \
     'divergence-damage.csv' using ($1*1000000):($41*1) skip 1 with lines title 'd-double-damage-seed9: double, damage-dependent s_crit, stochastic, seed 9', \
     'divergence-damage.csv' using ($1*1000000):($42*1) skip 1 with lines title 'd-double-damage-seed10: double, damage-dependent s_crit, stochastic, seed 10', \
     'divergence-damage.csv' using ($1*1000000):($43*1) skip 1 with lines title 'd-double-damage-seed11: double, damage-dependent s_crit, stochastic, seed 11', \
     'divergence-damage.csv' using ($1*1000000):($44*1) skip 1 with lines title 'd-double-damage-seed12: double, damage-dependent s_crit, stochastic, seed 12', \
     'divergence-damage.csv' using ($1*1000000):($45*1) skip 1 with lines title 'd-double-damage-seed13: double, damage-dependent s_crit, stochastic, seed 13', \
     'divergence-damage.csv' using ($1*1000000):($46*1) skip 1 with lines title 'd-double-damage-seed14: double, damage-dependent s_crit, stochastic, seed 14', \
     'divergence-damage.csv' using ($1*1000000):($47*1) skip 1 with lines title 'd-double-damage-seed15: double, damage-dependent s_crit, stochastic, seed 15', \
     'divergence-damage.csv' using ($1*1000000):($48*1) skip 1 with lines title 'd-double-damage-seed16: double, damage-dependent s_crit, stochastic, seed 16', \
     'divergence-damage.csv' using ($1*1000000):($49*1) skip 1 with lines title 'd-double-damage-seed17: double, damage-dependent s_crit, stochastic, seed 17', \
     'divergence-damage.csv' using ($1*1000000):($50*1) skip 1 with lines title 'd-double-damage-seed18: double, damage-dependent s_crit, stochastic, seed 18', \
     'divergence-damage.csv' using ($1*1000000):($51*1) skip 1 with lines title 'd-double-damage-seed19: double, damage-dependent s_crit, stochastic, seed 19', \
     'divergence-damage.csv' using ($1*1000000):($52*1) skip 1 with lines title 'd-double-damage-seed20: double, damage-dependent s_crit, stochastic, seed 20', \
     'divergence-damage.csv' using ($1*1000000):($53*1) skip 1 with lines title 'd-double-damage-seed21: double, damage-dependent s_crit, stochastic, seed 21', \
     'divergence-damage.csv' using ($1*1000000):($54*1) skip 1 with lines title 'd-double-damage-seed22: double, damage-dependent s_crit, stochastic, seed 22', \
     'divergence-damage.csv' using ($1*1000000):($55*1) skip 1 with lines title 'd-double-damage-seed23: double, damage-dependent s_crit, stochastic, seed 23', \
     'divergence-damage.csv' using ($1*1000000):($56*1) skip 1 with lines title 'd-double-damage-seed24: double, damage-dependent s_crit, stochastic, seed 24', \
     'divergence-damage.csv' using ($1*1000000):($57*1) skip 1 with lines title 'd-double-damage-seed25: double, damage-dependent s_crit, stochastic, seed 25', \
     'divergence-damage.csv' using ($1*1000000):($58*1) skip 1 with lines title 'd-double-damage-seed26: double, damage-dependent s_crit, stochastic, seed 26', \
     'divergence-damage.csv' using ($1*1000000):($59*1) skip 1 with lines title 'd-double-damage-seed27: double, damage-dependent s_crit, stochastic, seed 27', \
     'divergence-damage.csv' using ($1*1000000):($60*1) skip 1 with lines title 'd-double-damage-seed28: double, damage-dependent s_crit, stochastic, seed 28', \
     'divergence-damage.csv' using ($1*1000000):($61*1) skip 1 with lines title 'd-double-damage-seed29: double, damage-dependent s_crit, stochastic, seed 29'
unset multiplot
