if (!exists('brittle_output')) brittle_output = 'energies.png'
set encoding utf8
set terminal pngcairo size 1520,1000 font 'DejaVu Sans,11' noenhanced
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
set multiplot layout 2,2
set grid lc rgb '#dddddd'
set key below maxrows 3
set tics out nomirror

set title 'conv-404: 404 x 162, delta ~ 1 mm, dt 25 ns'
set xlabel 'time (µs)'
set ylabel 'energy per unit thickness (J/m)'
set logscale y
set format y '1e%T'
set yrange [*:*]
plot 'energies-conv-404.csv' using ($1*1000000):($2*1) skip 1 with lines title 'kinetic', \
     'energies-conv-404.csv' using ($1*1000000):($3*1) skip 1 with lines title 'elastic', \
     'energies-conv-404.csv' using ($1*1000000):($4*1) skip 1 with lines title 'work of the loads', \
     'energies-conv-404.csv' using ($1*1000000):($5*1) skip 1 with lines title 'fracture (broken bonds)', \
     'energies-conv-404.csv' using ($1*1000000):($7*1) skip 1 with lines title '|balance| = |kinetic + elastic + fracture - work|'

set title 'conv-803: 803 x 322, delta ~ 0.5 mm, dt 12.5 ns'
set xlabel 'time (µs)'
set ylabel 'energy per unit thickness (J/m)'
set logscale y
set format y '1e%T'
set yrange [*:*]
plot 'energies-conv-803.csv' using ($1*1000000):($2*1) skip 1 with lines title 'kinetic', \
     'energies-conv-803.csv' using ($1*1000000):($3*1) skip 1 with lines title 'elastic', \
     'energies-conv-803.csv' using ($1*1000000):($4*1) skip 1 with lines title 'work of the loads', \
     'energies-conv-803.csv' using ($1*1000000):($5*1) skip 1 with lines title 'fracture (broken bonds)', \
     'energies-conv-803.csv' using ($1*1000000):($7*1) skip 1 with lines title '|balance| = |kinetic + elastic + fracture - work|'

set title 'conv-1603: 1603 x 642, delta ~ 0.25 mm, dt 6.25 ns'
set xlabel 'time (µs)'
set ylabel 'energy per unit thickness (J/m)'
set logscale y
set format y '1e%T'
set yrange [*:*]
plot 'energies-conv-1603.csv' using ($1*1000000):($2*1) skip 1 with lines title 'kinetic', \
     'energies-conv-1603.csv' using ($1*1000000):($3*1) skip 1 with lines title 'elastic', \
     'energies-conv-1603.csv' using ($1*1000000):($4*1) skip 1 with lines title 'work of the loads', \
     'energies-conv-1603.csv' using ($1*1000000):($5*1) skip 1 with lines title 'fracture (broken bonds)', \
     'energies-conv-1603.csv' using ($1*1000000):($7*1) skip 1 with lines title '|balance| = |kinetic + elastic + fracture - work|'

set title 'conv-3203: 3203 x 1282, delta ~ 0.125 mm, dt 0.5 us / 159'
set xlabel 'time (µs)'
set ylabel 'energy per unit thickness (J/m)'
set logscale y
set format y '1e%T'
set yrange [*:*]
plot 'energies-conv-3203.csv' using ($1*1000000):($2*1) skip 1 with lines title 'kinetic', \
     'energies-conv-3203.csv' using ($1*1000000):($3*1) skip 1 with lines title 'elastic', \
     'energies-conv-3203.csv' using ($1*1000000):($4*1) skip 1 with lines title 'work of the loads', \
     'energies-conv-3203.csv' using ($1*1000000):($5*1) skip 1 with lines title 'fracture (broken bonds)', \
     'energies-conv-3203.csv' using ($1*1000000):($7*1) skip 1 with lines title '|balance| = |kinetic + elastic + fracture - work|'
unset multiplot
