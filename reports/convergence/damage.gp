if (!exists('brittle_output')) brittle_output = 'damage.png'
set encoding utf8
set terminal pngcairo size 6786,2788 font 'DejaVu Sans,11' noenhanced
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
set size ratio -1
set xlabel 'x (mm)'
set ylabel 'y (mm)'
set tics out nomirror
set colorbox vertical

# conv-404: 404 x 162, delta ~ 1 mm, dt 25 ns, t = 46 µs
set title 'conv-404: 404 x 162, delta ~ 1 mm, dt 25 ns, t = 46 µs'
set xrange [-50:50]
set yrange [-20.04950495:20.04950495]
set palette defined (0 '#fcfdbf', 0.25 '#fe9f6d', 0.5 '#de4968', 0.75 '#8c2981', 1 '#3b0f70')
unset logscale cb
set format cb '%g'
set cbrange [0:1]
set cblabel 'damage D'
unset colorbox
unset arrow
set arrow 1 from -50,0 to 0,0 nohead front lc rgb '#000000' lw 2
plot 'maps/conv-404-damage-46us.png' binary filetype=png flipy dx=0.2475247525 dy=0.2475247525 origin=(-49.87623762,-19.92574257) with rgbimage notitle, NaN with points palette notitle

# conv-803: 803 x 322, delta ~ 0.5 mm, dt 12.5 ns, t = 46 µs
set title 'conv-803: 803 x 322, delta ~ 0.5 mm, dt 12.5 ns, t = 46 µs'
set xrange [-50:50]
set yrange [-20.0498132:20.0498132]
set palette defined (0 '#fcfdbf', 0.25 '#fe9f6d', 0.5 '#de4968', 0.75 '#8c2981', 1 '#3b0f70')
unset logscale cb
set format cb '%g'
set cbrange [0:1]
set cblabel 'damage D'
set colorbox
unset arrow
set arrow 1 from -50,0 to 0,0 nohead front lc rgb '#000000' lw 2
plot 'maps/conv-803-damage-46us.png' binary filetype=png flipy dx=0.1245330012 dy=0.1245330012 origin=(-49.9377335,-19.9875467) with rgbimage notitle, NaN with points palette notitle

# conv-1603: 1603 x 642, delta ~ 0.25 mm, dt 6.25 ns, t = 46 µs
set title 'conv-1603: 1603 x 642, delta ~ 0.25 mm, dt 6.25 ns, t = 46 µs'
set xrange [-50:50]
set yrange [-20.02495321:20.02495321]
set palette defined (0 '#fcfdbf', 0.25 '#fe9f6d', 0.5 '#de4968', 0.75 '#8c2981', 1 '#3b0f70')
unset logscale cb
set format cb '%g'
set cbrange [0:1]
set cblabel 'damage D'
unset colorbox
unset arrow
set arrow 1 from -50,0 to -7.105427358e-15,0 nohead front lc rgb '#000000' lw 2
plot 'maps/conv-1603-damage-46us.png' binary filetype=png flipy dx=0.06238303182 dy=0.06238303182 origin=(-49.96880848,-19.9937617) with rgbimage notitle, NaN with points palette notitle

# conv-3203: 3203 x 1282, delta ~ 0.125 mm, dt 0.5 us / 159, t = 46 µs
set title 'conv-3203: 3203 x 1282, delta ~ 0.125 mm, dt 0.5 us / 159, t = 46 µs'
set xrange [-50:50]
set yrange [-20.01248829:20.01248829]
set palette defined (0 '#fcfdbf', 0.25 '#fe9f6d', 0.5 '#de4968', 0.75 '#8c2981', 1 '#3b0f70')
unset logscale cb
set format cb '%g'
set cbrange [0:1]
set cblabel 'damage D'
set colorbox
unset arrow
set arrow 1 from -50,0 to -7.105427358e-15,0 nohead front lc rgb '#000000' lw 2
plot 'maps/conv-3203-damage-46us.png' binary filetype=png flipy dx=0.03122073057 dy=0.03122073057 origin=(-49.98438963,-19.99687793) with rgbimage notitle, NaN with points palette notitle
unset multiplot
