if (!exists('brittle_output')) brittle_output = 'damage.png'
set encoding utf8
set terminal pngcairo size 1986,1296 font 'DejaVu Sans,11' noenhanced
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
set multiplot layout 3,2
set size ratio -1
set xlabel 'x (mm)'
set ylabel 'y (mm)'
set tics out nomirror
set colorbox vertical

# fig9a: (a) damage-dependent, 12 MPa, t = 46 µs
set title 'fig9a: (a) damage-dependent, 12 MPa, t = 46 µs'
set xrange [-50:50]
set yrange [-20.0498132:20.0498132]
set palette defined (0 '#fcfdbf', 0.25 '#fe9f6d', 0.5 '#de4968', 0.75 '#8c2981', 1 '#3b0f70')
unset logscale cb
set format cb '%g'
set cbrange [0:1]
set cblabel 'damage D'
unset colorbox
unset arrow
set arrow 1 from -50,0 to 0,0 nohead front lc rgb '#000000' lw 2
plot 'maps/fig9a-damage-46us.png' binary filetype=png flipy dx=0.1245330012 dy=0.1245330012 origin=(-49.9377335,-19.9875467) with rgbimage notitle, NaN with points palette notitle

# fig9b: (b) damage-dependent, 27 MPa, t = 38 µs
set title 'fig9b: (b) damage-dependent, 27 MPa, t = 38 µs'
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
plot 'maps/fig9b-damage-38us.png' binary filetype=png flipy dx=0.1245330012 dy=0.1245330012 origin=(-49.9377335,-19.9875467) with rgbimage notitle, NaN with points palette notitle

# fig9c: (c) damage-dependent, 32 MPa, t = 36 µs
set title 'fig9c: (c) damage-dependent, 32 MPa, t = 36 µs'
set xrange [-50:50]
set yrange [-20.0498132:20.0498132]
set palette defined (0 '#fcfdbf', 0.25 '#fe9f6d', 0.5 '#de4968', 0.75 '#8c2981', 1 '#3b0f70')
unset logscale cb
set format cb '%g'
set cbrange [0:1]
set cblabel 'damage D'
unset colorbox
unset arrow
set arrow 1 from -50,0 to 0,0 nohead front lc rgb '#000000' lw 2
plot 'maps/fig9c-damage-36us.png' binary filetype=png flipy dx=0.1245330012 dy=0.1245330012 origin=(-49.9377335,-19.9875467) with rgbimage notitle, NaN with points palette notitle

# fig9d: (d) constant s0, 32 MPa, t = 36 µs
set title 'fig9d: (d) constant s0, 32 MPa, t = 36 µs'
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
plot 'maps/fig9d-damage-36us.png' binary filetype=png flipy dx=0.1245330012 dy=0.1245330012 origin=(-49.9377335,-19.9875467) with rgbimage notitle, NaN with points palette notitle

# fig9c-float: (c) in float, t = 36 µs
set title 'fig9c-float: (c) in float, t = 36 µs'
set xrange [-50:50]
set yrange [-20.0498132:20.0498132]
set palette defined (0 '#fcfdbf', 0.25 '#fe9f6d', 0.5 '#de4968', 0.75 '#8c2981', 1 '#3b0f70')
unset logscale cb
set format cb '%g'
set cbrange [0:1]
set cblabel 'damage D'
unset colorbox
unset arrow
set arrow 1 from -50,0 to 0,0 nohead front lc rgb '#000000' lw 2
plot 'maps/fig9c-float-damage-36us.png' binary filetype=png flipy dx=0.1245330012 dy=0.1245330012 origin=(-49.9377335,-19.9875467) with rgbimage notitle, NaN with points palette notitle

# fig9d-float: (d) in float, t = 36 µs
set title 'fig9d-float: (d) in float, t = 36 µs'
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
plot 'maps/fig9d-float-damage-36us.png' binary filetype=png flipy dx=0.1245330012 dy=0.1245330012 origin=(-49.9377335,-19.9875467) with rgbimage notitle, NaN with points palette notitle
unset multiplot
