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

set title 'Tip speed of the longest branch: the paper''s micromodulus and 13.5 E alone (Fig. 9c: unbreakable rows alone, the paper''s run has no crack)'
set xlabel 'time (µs)'
set ylabel 'tip speed of the longest branch (m/s)'
unset logscale y
set format y '%g'
set yrange [*:*]
plot 'tip-speed.csv' using ($1*1000000):($2*1) skip 1 with lines title 'c4c-paper: fig4c: the paper''s conventions', \
     'tip-speed.csv' using ($1*1000000):($3*1) skip 1 with lines title 'c4c-c135: fig4c: micromodulus: 13.5 E (3) alone', \
     'tip-speed.csv' using ($1*1000000):($4*1) skip 1 with lines title 'c7b-paper: fig7b: the paper''s conventions', \
     'tip-speed.csv' using ($1*1000000):($5*1) skip 1 with lines title 'c7b-c135: fig7b: micromodulus: 13.5 E (3) alone', \
     'tip-speed.csv' using ($1*1000000):($6*1) skip 1 with lines title 'c10-paper: fig10: the paper''s conventions', \
     'tip-speed.csv' using ($1*1000000):($7*1) skip 1 with lines title 'c10-c135: fig10: micromodulus: 13.5 E (3) alone', \
     'tip-speed.csv' using ($1*1000000):($8*1) skip 1 with lines title 'c9c-edges: fig9c: edge rows unbreakable (4) alone', \
     'tip-speed.csv' using ($1*1000000):($9*1) skip 1 with lines title 'c9c-c135: fig9c: micromodulus: 13.5 E (3) alone'
unset multiplot
