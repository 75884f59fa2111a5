if (!exists('brittle_output')) brittle_output = 'damage.png'
set encoding utf8
set terminal pngcairo size 3000,1008 font 'DejaVu Sans,11' noenhanced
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
set multiplot layout 3,4
set size ratio -1
set xlabel 'x (mm)'
set ylabel 'y (mm)'
set tics out nomirror
set colorbox vertical

# p12-sudden: 12 MPa, sudden, t = 46 µs
set title 'p12-sudden: 12 MPa, sudden, t = 46 µs'
set xrange [-50:50]
set yrange [-20.19704433:20.19704433]
set palette defined (0 '#fcfdbf', 0.25 '#fe9f6d', 0.5 '#de4968', 0.75 '#8c2981', 1 '#3b0f70')
unset logscale cb
set format cb '%g'
set cbrange [0:1]
set cblabel 'damage D'
unset colorbox
unset arrow
set arrow 1 from -50,0 to 0,0 nohead front lc rgb '#000000' lw 2
plot 'maps/p12-sudden-damage-46us.png' binary filetype=png flipy dx=0.4926108374 dy=0.4926108374 origin=(-49.75369458,-19.95073892) with rgbimage notitle, NaN with points palette notitle

# p12-pre50: 12 MPa, preload 0.5 sigma_crit, t = 46 µs
set title 'p12-pre50: 12 MPa, preload 0.5 sigma_crit, t = 46 µs'
set xrange [-50:50]
set yrange [-20.19704433:20.19704433]
set palette defined (0 '#fcfdbf', 0.25 '#fe9f6d', 0.5 '#de4968', 0.75 '#8c2981', 1 '#3b0f70')
unset logscale cb
set format cb '%g'
set cbrange [0:1]
set cblabel 'damage D'
unset colorbox
unset arrow
set arrow 1 from -50,0 to 0,0 nohead front lc rgb '#000000' lw 2
plot 'maps/p12-pre50-damage-46us.png' binary filetype=png flipy dx=0.4926108374 dy=0.4926108374 origin=(-49.75369458,-19.95073892) with rgbimage notitle, NaN with points palette notitle

# p12-pre80: 12 MPa, preload 0.8 sigma_crit, t = 46 µs
set title 'p12-pre80: 12 MPa, preload 0.8 sigma_crit, t = 46 µs'
set xrange [-50:50]
set yrange [-20.19704433:20.19704433]
set palette defined (0 '#fcfdbf', 0.25 '#fe9f6d', 0.5 '#de4968', 0.75 '#8c2981', 1 '#3b0f70')
unset logscale cb
set format cb '%g'
set cbrange [0:1]
set cblabel 'damage D'
unset colorbox
unset arrow
set arrow 1 from -50,0 to 0,0 nohead front lc rgb '#000000' lw 2
plot 'maps/p12-pre80-damage-46us.png' binary filetype=png flipy dx=0.4926108374 dy=0.4926108374 origin=(-49.75369458,-19.95073892) with rgbimage notitle, NaN with points palette notitle

# p12-pre95: 12 MPa, preload 0.95 sigma_crit, t = 46 µs
set title 'p12-pre95: 12 MPa, preload 0.95 sigma_crit, t = 46 µs'
set xrange [-50:50]
set yrange [-20.19704433:20.19704433]
set palette defined (0 '#fcfdbf', 0.25 '#fe9f6d', 0.5 '#de4968', 0.75 '#8c2981', 1 '#3b0f70')
unset logscale cb
set format cb '%g'
set cbrange [0:1]
set cblabel 'damage D'
set colorbox
unset arrow
set arrow 1 from -50,0 to 0,0 nohead front lc rgb '#000000' lw 2
plot 'maps/p12-pre95-damage-46us.png' binary filetype=png flipy dx=0.4926108374 dy=0.4926108374 origin=(-49.75369458,-19.95073892) with rgbimage notitle, NaN with points palette notitle

# p23-sudden: 23 MPa, sudden, t = 46 µs
set title 'p23-sudden: 23 MPa, sudden, t = 46 µs'
set xrange [-50:50]
set yrange [-20.19704433:20.19704433]
set palette defined (0 '#fcfdbf', 0.25 '#fe9f6d', 0.5 '#de4968', 0.75 '#8c2981', 1 '#3b0f70')
unset logscale cb
set format cb '%g'
set cbrange [0:1]
set cblabel 'damage D'
unset colorbox
unset arrow
set arrow 1 from -50,0 to 0,0 nohead front lc rgb '#000000' lw 2
plot 'maps/p23-sudden-damage-46us.png' binary filetype=png flipy dx=0.4926108374 dy=0.4926108374 origin=(-49.75369458,-19.95073892) with rgbimage notitle, NaN with points palette notitle

# p23-pre50: 23 MPa, preload 0.5 sigma_crit, t = 46 µs
set title 'p23-pre50: 23 MPa, preload 0.5 sigma_crit, t = 46 µs'
set xrange [-50:50]
set yrange [-20.19704433:20.19704433]
set palette defined (0 '#fcfdbf', 0.25 '#fe9f6d', 0.5 '#de4968', 0.75 '#8c2981', 1 '#3b0f70')
unset logscale cb
set format cb '%g'
set cbrange [0:1]
set cblabel 'damage D'
unset colorbox
unset arrow
set arrow 1 from -50,0 to 0,0 nohead front lc rgb '#000000' lw 2
plot 'maps/p23-pre50-damage-46us.png' binary filetype=png flipy dx=0.4926108374 dy=0.4926108374 origin=(-49.75369458,-19.95073892) with rgbimage notitle, NaN with points palette notitle

# p23-pre80: 23 MPa, preload 0.8 sigma_crit, t = 46 µs
set title 'p23-pre80: 23 MPa, preload 0.8 sigma_crit, t = 46 µs'
set xrange [-50:50]
set yrange [-20.19704433:20.19704433]
set palette defined (0 '#fcfdbf', 0.25 '#fe9f6d', 0.5 '#de4968', 0.75 '#8c2981', 1 '#3b0f70')
unset logscale cb
set format cb '%g'
set cbrange [0:1]
set cblabel 'damage D'
unset colorbox
unset arrow
set arrow 1 from -50,0 to 0,0 nohead front lc rgb '#000000' lw 2
plot 'maps/p23-pre80-damage-46us.png' binary filetype=png flipy dx=0.4926108374 dy=0.4926108374 origin=(-49.75369458,-19.95073892) with rgbimage notitle, NaN with points palette notitle

# p23-pre95: 23 MPa, preload 0.95 sigma_crit, t = 46 µs
set title 'p23-pre95: 23 MPa, preload 0.95 sigma_crit, t = 46 µs'
set xrange [-50:50]
set yrange [-20.19704433:20.19704433]
set palette defined (0 '#fcfdbf', 0.25 '#fe9f6d', 0.5 '#de4968', 0.75 '#8c2981', 1 '#3b0f70')
unset logscale cb
set format cb '%g'
set cbrange [0:1]
set cblabel 'damage D'
set colorbox
unset arrow
set arrow 1 from -50,0 to 0,0 nohead front lc rgb '#000000' lw 2
plot 'maps/p23-pre95-damage-46us.png' binary filetype=png flipy dx=0.4926108374 dy=0.4926108374 origin=(-49.75369458,-19.95073892) with rgbimage notitle, NaN with points palette notitle

# p32-sudden: 32 MPa, sudden, t = 36 µs
set title 'p32-sudden: 32 MPa, sudden, t = 36 µs'
set xrange [-50:50]
set yrange [-20.19704433:20.19704433]
set palette defined (0 '#fcfdbf', 0.25 '#fe9f6d', 0.5 '#de4968', 0.75 '#8c2981', 1 '#3b0f70')
unset logscale cb
set format cb '%g'
set cbrange [0:1]
set cblabel 'damage D'
unset colorbox
unset arrow
set arrow 1 from -50,0 to 0,0 nohead front lc rgb '#000000' lw 2
plot 'maps/p32-sudden-damage-36us.png' binary filetype=png flipy dx=0.4926108374 dy=0.4926108374 origin=(-49.75369458,-19.95073892) with rgbimage notitle, NaN with points palette notitle

# p32-pre50: 32 MPa, preload 0.5 sigma_crit, t = 36 µs
set title 'p32-pre50: 32 MPa, preload 0.5 sigma_crit, t = 36 µs'
set xrange [-50:50]
set yrange [-20.19704433:20.19704433]
set palette defined (0 '#fcfdbf', 0.25 '#fe9f6d', 0.5 '#de4968', 0.75 '#8c2981', 1 '#3b0f70')
unset logscale cb
set format cb '%g'
set cbrange [0:1]
set cblabel 'damage D'
unset colorbox
unset arrow
set arrow 1 from -50,0 to 0,0 nohead front lc rgb '#000000' lw 2
plot 'maps/p32-pre50-damage-36us.png' binary filetype=png flipy dx=0.4926108374 dy=0.4926108374 origin=(-49.75369458,-19.95073892) with rgbimage notitle, NaN with points palette notitle

# p32-pre80: 32 MPa, preload 0.8 sigma_crit, t = 36 µs
set title 'p32-pre80: 32 MPa, preload 0.8 sigma_crit, t = 36 µs'
set xrange [-50:50]
set yrange [-20.19704433:20.19704433]
set palette defined (0 '#fcfdbf', 0.25 '#fe9f6d', 0.5 '#de4968', 0.75 '#8c2981', 1 '#3b0f70')
unset logscale cb
set format cb '%g'
set cbrange [0:1]
set cblabel 'damage D'
unset colorbox
unset arrow
set arrow 1 from -50,0 to 0,0 nohead front lc rgb '#000000' lw 2
plot 'maps/p32-pre80-damage-36us.png' binary filetype=png flipy dx=0.4926108374 dy=0.4926108374 origin=(-49.75369458,-19.95073892) with rgbimage notitle, NaN with points palette notitle

# p32-pre95: 32 MPa, preload 0.95 sigma_crit, t = 36 µs
set title 'p32-pre95: 32 MPa, preload 0.95 sigma_crit, t = 36 µs'
set xrange [-50:50]
set yrange [-20.19704433:20.19704433]
set palette defined (0 '#fcfdbf', 0.25 '#fe9f6d', 0.5 '#de4968', 0.75 '#8c2981', 1 '#3b0f70')
unset logscale cb
set format cb '%g'
set cbrange [0:1]
set cblabel 'damage D'
set colorbox
unset arrow
set arrow 1 from -50,0 to 0,0 nohead front lc rgb '#000000' lw 2
plot 'maps/p32-pre95-damage-36us.png' binary filetype=png flipy dx=0.4926108374 dy=0.4926108374 origin=(-49.75369458,-19.95073892) with rgbimage notitle, NaN with points palette notitle
unset multiplot
