if (!exists('brittle_output')) brittle_output = 'crack-length.png'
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

set title 'Main crack length'
set xlabel 'time (µs)'
set ylabel 'main crack path length (mm)'
unset logscale y
set format y '%g'
set yrange [*:*]
plot 'crack-length.csv' using ($1*1000000):($2*1000) skip 1 with lines title 'ls-06: 6 MPa', \
     'crack-length.csv' using ($1*1000000):($3*1000) skip 1 with lines title 'ls-08: 8 MPa', \
     'crack-length.csv' using ($1*1000000):($4*1000) skip 1 with lines title 'ls-10: 10 MPa', \
     'crack-length.csv' using ($1*1000000):($5*1000) skip 1 with lines title 'ls-11: 11 MPa', \
     'crack-length.csv' using ($1*1000000):($6*1000) skip 1 with lines title 'ls-12: 12 MPa', \
     'crack-length.csv' using ($1*1000000):($7*1000) skip 1 with lines title 'ls-16: 16 MPa', \
     'crack-length.csv' using ($1*1000000):($8*1000) skip 1 with lines title 'ls-20: 20 MPa', \
     'crack-length.csv' using ($1*1000000):($9*1000) skip 1 with lines title 'ls-24: 24 MPa', \
     'crack-length.csv' using ($1*1000000):($10*1000) skip 1 with lines title 'ls-28: 28 MPa'
unset multiplot
