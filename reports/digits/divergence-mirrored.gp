if (!exists('brittle_output')) brittle_output = 'divergence-mirrored.png'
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

set title 'Mirror-pair divergence, mirrored order: draws (round to nearest is 0, off the log scale)'
set xlabel 'time (µs)'
set ylabel '|d_y(a) + d_y(b)| / |d_y(a)|'
set logscale y
set format y '1e%T'
set yrange [*:*]
plot 'divergence-mirrored.csv' using ($1*1000000):($2*1) skip 1 with lines lt 1 title 'd-float-mirrored-nearest: float, mirrored order, round to nearest', \
     'divergence-mirrored.csv' using ($1*1000000):($3*1) skip 1 with lines lt 2 title 'float, stochastic rounding (29 runs)', \
     'divergence-mirrored.csv' using ($1*1000000):($4*1) skip 1 with lines lt 2 notitle, \
     'divergence-mirrored.csv' using ($1*1000000):($5*1) skip 1 with lines lt 2 notitle, \
     'divergence-mirrored.csv' using ($1*1000000):($6*1) skip 1 with lines lt 2 notitle, \
     'divergence-mirrored.csv' using ($1*1000000):($7*1) skip 1 with lines lt 2 notitle, \
     'divergence-mirrored.csv' using ($1*1000000):($8*1) skip 1 with lines lt 2 notitle, \
     'divergence-mirrored.csv' using ($1*1000000):($9*1) skip 1 with lines lt 2 notitle, \
     'divergence-mirrored.csv' using ($1*1000000):($10*1) skip 1 with lines lt 2 notitle, \
     'divergence-mirrored.csv' using ($1*1000000):($11*1) skip 1 with lines lt 2 notitle, \
     'divergence-mirrored.csv' using ($1*1000000):($12*1) skip 1 with lines lt 2 notitle, \
     'divergence-mirrored.csv' using ($1*1000000):($13*1) skip 1 with lines lt 2 notitle, \
     'divergence-mirrored.csv' using ($1*1000000):($14*1) skip 1 with lines lt 2 notitle, \
     'divergence-mirrored.csv' using ($1*1000000):($15*1) skip 1 with lines lt 2 notitle, \
     'divergence-mirrored.csv' using ($1*1000000):($16*1) skip 1 with lines lt 2 notitle, \
     'divergence-mirrored.csv' using ($1*1000000):($17*1) skip 1 with lines lt 2 notitle, \
     'divergence-mirrored.csv' using ($1*1000000):($18*1) skip 1 with lines lt 2 notitle, \
     'divergence-mirrored.csv' using ($1*1000000):($19*1) skip 1 with lines lt 2 notitle, \
     'divergence-mirrored.csv' using ($1*1000000):($20*1) skip 1 with lines lt 2 notitle, \
     'divergence-mirrored.csv' using ($1*1000000):($21*1) skip 1 with lines lt 2 notitle, \
     'divergence-mirrored.csv' using ($1*1000000):($22*1) skip 1 with lines lt 2 notitle, \
     'divergence-mirrored.csv' using ($1*1000000):($23*1) skip 1 with lines lt 2 notitle, \
     'divergence-mirrored.csv' using ($1*1000000):($24*1) skip 1 with lines lt 2 notitle, \
     'divergence-mirrored.csv' using ($1*1000000):($25*1) skip 1 with lines lt 2 notitle, \
     'divergence-mirrored.csv' using ($1*1000000):($26*1) skip 1 with lines lt 2 notitle, \
     'divergence-mirrored.csv' using ($1*1000000):($27*1) skip 1 with lines lt 2 notitle, \
     'divergence-mirrored.csv' using ($1*1000000):($28*1) skip 1 with lines lt 2 notitle, \
     'divergence-mirrored.csv' using ($1*1000000):($29*1) skip 1 with lines lt 2 notitle, \
     'divergence-mirrored.csv' using ($1*1000000):($30*1) skip 1 with lines lt 2 notitle, \
     'divergence-mirrored.csv' using ($1*1000000):($31*1) skip 1 with lines lt 2 notitle, \
     'divergence-mirrored.csv' using ($1*1000000):($32*1) skip 1 with lines lt 3 title 'd-double-mirrored-nearest: double, mirrored order, round to nearest', \
     'divergence-mirrored.csv' using ($1*1000000):($33*1) skip 1 with lines lt 4 title 'double, stochastic rounding (29 runs)', \
     'divergence-mirrored.csv' using ($1*1000000):($34*1) skip 1 with lines lt 4 notitle, \
     'divergence-mirrored.csv' using ($1*1000000):($35*1) skip 1 with lines lt 4 notitle, \
     'divergence-mirrored.csv' using ($1*1000000):($36*1) skip 1 with lines lt 4 notitle, \
     'divergence-mirrored.csv' using ($1*1000000):($37*1) skip 1 with lines lt 4 notitle, \
     'divergence-mirrored.csv' using ($1*1000000):($38*1) skip 1 with lines lt 4 notitle, \
     'divergence-mirrored.csv' using ($1*1000000):($39*1) skip 1 with lines lt 4 notitle, \
     'divergence-mirrored.csv' using ($1*1000000):($40*1) skip 1 with lines lt 4 notitle, \
     'divergence-mirrored.csv' using ($1*1000000):($41*1) skip 1 with lines lt 4 notitle, \
     'divergence-mirrored.csv' using ($1*1000000):($42*1) skip 1 with lines lt 4 notitle, \
     'divergence-mirrored.csv' using ($1*1000000):($43*1) skip 1 with lines lt 4 notitle, \
     'divergence-mirrored.csv' using ($1*1000000):($44*1) skip 1 with lines lt 4 notitle, \
     'divergence-mirrored.csv' using ($1*1000000):($45*1) skip 1 with lines lt 4 notitle, \
     'divergence-mirrored.csv' using ($1*1000000):($46*1) skip 1 with lines lt 4 notitle, \
     'divergence-mirrored.csv' using ($1*1000000):($47*1) skip 1 with lines lt 4 notitle, \
     'divergence-mirrored.csv' using ($1*1000000):($48*1) skip 1 with lines lt 4 notitle, \
     'divergence-mirrored.csv' using ($1*1000000):($49*1) skip 1 with lines lt 4 notitle, \
     'divergence-mirrored.csv' using ($1*1000000):($50*1) skip 1 with lines lt 4 notitle, \
     'divergence-mirrored.csv' using ($1*1000000):($51*1) skip 1 with lines lt 4 notitle, \
     'divergence-mirrored.csv' using ($1*1000000):($52*1) skip 1 with lines lt 4 notitle, \
     'divergence-mirrored.csv' using ($1*1000000):($53*1) skip 1 with lines lt 4 notitle, \
     'divergence-mirrored.csv' using ($1*1000000):($54*1) skip 1 with lines lt 4 notitle, \
     'divergence-mirrored.csv' using ($1*1000000):($55*1) skip 1 with lines lt 4 notitle, \
     'divergence-mirrored.csv' using ($1*1000000):($56*1) skip 1 with lines lt 4 notitle, \
     'divergence-mirrored.csv' using ($1*1000000):($57*1) skip 1 with lines lt 4 notitle, \
     'divergence-mirrored.csv' using ($1*1000000):($58*1) skip 1 with lines lt 4 notitle, \
     'divergence-mirrored.csv' using ($1*1000000):($59*1) skip 1 with lines lt 4 notitle, \
     'divergence-mirrored.csv' using ($1*1000000):($60*1) skip 1 with lines lt 4 notitle, \
     'divergence-mirrored.csv' using ($1*1000000):($61*1) skip 1 with lines lt 4 notitle
unset multiplot
