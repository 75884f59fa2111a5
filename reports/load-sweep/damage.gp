if (!exists('brittle_output')) brittle_output = 'damage.png'
set encoding utf8
set terminal pngcairo size 2979,1296 font 'DejaVu Sans,11' noenhanced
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
set multiplot layout 3,3
set size ratio -1
set xlabel 'x (mm)'
set ylabel 'y (mm)'
set tics out nomirror
set colorbox vertical

# ls-06: 6 MPa, t = 46 µs
set title 'ls-06: 6 MPa, t = 46 µs'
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
plot 'maps/ls-06-damage-46us.png' binary filetype=png flipy dx=0.1245330012 dy=0.1245330012 origin=(-49.9377335,-19.9875467) with rgbimage notitle, NaN with points palette notitle

# ls-08: 8 MPa, t = 46 µs
set title 'ls-08: 8 MPa, t = 46 µs'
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
plot 'maps/ls-08-damage-46us.png' binary filetype=png flipy dx=0.1245330012 dy=0.1245330012 origin=(-49.9377335,-19.9875467) with rgbimage notitle, NaN with points palette notitle

# ls-10: 10 MPa, t = 46 µs
set title 'ls-10: 10 MPa, t = 46 µs'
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
plot 'maps/ls-10-damage-46us.png' binary filetype=png flipy dx=0.1245330012 dy=0.1245330012 origin=(-49.9377335,-19.9875467) with rgbimage notitle, NaN with points palette notitle

# ls-11: 11 MPa, t = 46 µs
set title 'ls-11: 11 MPa, t = 46 µs'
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
plot 'maps/ls-11-damage-46us.png' binary filetype=png flipy dx=0.1245330012 dy=0.1245330012 origin=(-49.9377335,-19.9875467) with rgbimage notitle, NaN with points palette notitle

# ls-12: 12 MPa, t = 46 µs
set title 'ls-12: 12 MPa, t = 46 µs'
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
plot 'maps/ls-12-damage-46us.png' binary filetype=png flipy dx=0.1245330012 dy=0.1245330012 origin=(-49.9377335,-19.9875467) with rgbimage notitle, NaN with points palette notitle

# ls-16: 16 MPa, t = 46 µs
set title 'ls-16: 16 MPa, t = 46 µs'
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
plot 'maps/ls-16-damage-46us.png' binary filetype=png flipy dx=0.1245330012 dy=0.1245330012 origin=(-49.9377335,-19.9875467) with rgbimage notitle, NaN with points palette notitle

# ls-20: 20 MPa, t = 46 µs
set title 'ls-20: 20 MPa, t = 46 µs'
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
plot 'maps/ls-20-damage-46us.png' binary filetype=png flipy dx=0.1245330012 dy=0.1245330012 origin=(-49.9377335,-19.9875467) with rgbimage notitle, NaN with points palette notitle

# ls-24: 24 MPa, t = 46 µs
set title 'ls-24: 24 MPa, t = 46 µs'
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
plot 'maps/ls-24-damage-46us.png' binary filetype=png flipy dx=0.1245330012 dy=0.1245330012 origin=(-49.9377335,-19.9875467) with rgbimage notitle, NaN with points palette notitle

# ls-28: 28 MPa, t = 46 µs
set title 'ls-28: 28 MPa, t = 46 µs'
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
plot 'maps/ls-28-damage-46us.png' binary filetype=png flipy dx=0.1245330012 dy=0.1245330012 origin=(-49.9377335,-19.9875467) with rgbimage notitle, NaN with points palette notitle
unset multiplot
