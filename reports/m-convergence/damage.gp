if (!exists('brittle_output')) brittle_output = 'damage.png'
set encoding utf8
set terminal pngcairo size 3980,708 font 'DejaVu Sans,11' noenhanced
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
set multiplot layout 2,5
set size ratio -1
set xlabel 'x (mm)'
set ylabel 'y (mm)'
set tics out nomirror
set colorbox vertical

# mc-const-m2: m = 2.005, 202 x 80, constant s0, t = 46 µs
set title 'mc-const-m2: m = 2.005, 202 x 80, constant s0, t = 46 µs'
set xrange [-50:50]
set yrange [-19.8019802:19.8019802]
set palette defined (0 '#fcfdbf', 0.25 '#fe9f6d', 0.5 '#de4968', 0.75 '#8c2981', 1 '#3b0f70')
unset logscale cb
set format cb '%g'
set cbrange [0:1]
set cblabel 'damage D'
unset colorbox
unset arrow
set arrow 1 from -50,0 to -7.105427358e-15,0 nohead front lc rgb '#000000' lw 2
plot 'maps/mc-const-m2-damage-46us.png' binary filetype=png flipy dx=0.495049505 dy=0.495049505 origin=(-49.75247525,-19.55445545) with rgbimage notitle, NaN with points palette notitle

# mc-const-m3: m = 3.0075, 303 x 122, constant s0, t = 46 µs
set title 'mc-const-m3: m = 3.0075, 303 x 122, constant s0, t = 46 µs'
set xrange [-50:50]
set yrange [-20.1320132:20.1320132]
set palette defined (0 '#fcfdbf', 0.25 '#fe9f6d', 0.5 '#de4968', 0.75 '#8c2981', 1 '#3b0f70')
unset logscale cb
set format cb '%g'
set cbrange [0:1]
set cblabel 'damage D'
unset colorbox
unset arrow
set arrow 1 from -50,0 to 0,0 nohead front lc rgb '#000000' lw 2
plot 'maps/mc-const-m3-damage-46us.png' binary filetype=png flipy dx=0.3300330033 dy=0.3300330033 origin=(-49.8349835,-19.9669967) with rgbimage notitle, NaN with points palette notitle

# mc-const-m4: m = 4.01, 404 x 162, constant s0, t = 46 µs
set title 'mc-const-m4: m = 4.01, 404 x 162, constant s0, t = 46 µs'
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
plot 'maps/mc-const-m4-damage-46us.png' binary filetype=png flipy dx=0.2475247525 dy=0.2475247525 origin=(-49.87623762,-19.92574257) with rgbimage notitle, NaN with points palette notitle

# mc-const-m5: m = 5.0125, 505 x 202, constant s0, t = 46 µs
set title 'mc-const-m5: m = 5.0125, 505 x 202, constant s0, t = 46 µs'
set xrange [-50:50]
set yrange [-20:20]
set palette defined (0 '#fcfdbf', 0.25 '#fe9f6d', 0.5 '#de4968', 0.75 '#8c2981', 1 '#3b0f70')
unset logscale cb
set format cb '%g'
set cbrange [0:1]
set cblabel 'damage D'
unset colorbox
unset arrow
set arrow 1 from -50,0 to 0,0 nohead front lc rgb '#000000' lw 2
plot 'maps/mc-const-m5-damage-46us.png' binary filetype=png flipy dx=0.198019802 dy=0.198019802 origin=(-49.9009901,-19.9009901) with rgbimage notitle, NaN with points palette notitle

# mc-const-m6: m = 6.015, 606 x 242, constant s0, t = 46 µs
set title 'mc-const-m6: m = 6.015, 606 x 242, constant s0, t = 46 µs'
set xrange [-50:50]
set yrange [-19.9669967:19.9669967]
set palette defined (0 '#fcfdbf', 0.25 '#fe9f6d', 0.5 '#de4968', 0.75 '#8c2981', 1 '#3b0f70')
unset logscale cb
set format cb '%g'
set cbrange [0:1]
set cblabel 'damage D'
set colorbox
unset arrow
set arrow 1 from -50,0 to -7.105427358e-15,0 nohead front lc rgb '#000000' lw 2
plot 'maps/mc-const-m6-damage-46us.png' binary filetype=png flipy dx=0.1650165017 dy=0.1650165017 origin=(-49.91749175,-19.88448845) with rgbimage notitle, NaN with points palette notitle

# mc-dd-m2: m = 2.005, 202 x 80, damage-dependent s0, t = 46 µs
set title 'mc-dd-m2: m = 2.005, 202 x 80, damage-dependent s0, t = 46 µs'
set xrange [-50:50]
set yrange [-19.8019802:19.8019802]
set palette defined (0 '#fcfdbf', 0.25 '#fe9f6d', 0.5 '#de4968', 0.75 '#8c2981', 1 '#3b0f70')
unset logscale cb
set format cb '%g'
set cbrange [0:1]
set cblabel 'damage D'
unset colorbox
unset arrow
set arrow 1 from -50,0 to -7.105427358e-15,0 nohead front lc rgb '#000000' lw 2
plot 'maps/mc-dd-m2-damage-46us.png' binary filetype=png flipy dx=0.495049505 dy=0.495049505 origin=(-49.75247525,-19.55445545) with rgbimage notitle, NaN with points palette notitle

# mc-dd-m3: m = 3.0075, 303 x 122, damage-dependent s0, t = 46 µs
set title 'mc-dd-m3: m = 3.0075, 303 x 122, damage-dependent s0, t = 46 µs'
set xrange [-50:50]
set yrange [-20.1320132:20.1320132]
set palette defined (0 '#fcfdbf', 0.25 '#fe9f6d', 0.5 '#de4968', 0.75 '#8c2981', 1 '#3b0f70')
unset logscale cb
set format cb '%g'
set cbrange [0:1]
set cblabel 'damage D'
unset colorbox
unset arrow
set arrow 1 from -50,0 to 0,0 nohead front lc rgb '#000000' lw 2
plot 'maps/mc-dd-m3-damage-46us.png' binary filetype=png flipy dx=0.3300330033 dy=0.3300330033 origin=(-49.8349835,-19.9669967) with rgbimage notitle, NaN with points palette notitle

# mc-dd-m4: m = 4.01, 404 x 162, damage-dependent s0, t = 46 µs
set title 'mc-dd-m4: m = 4.01, 404 x 162, damage-dependent s0, t = 46 µs'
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
plot 'maps/mc-dd-m4-damage-46us.png' binary filetype=png flipy dx=0.2475247525 dy=0.2475247525 origin=(-49.87623762,-19.92574257) with rgbimage notitle, NaN with points palette notitle

# mc-dd-m5: m = 5.0125, 505 x 202, damage-dependent s0, t = 46 µs
set title 'mc-dd-m5: m = 5.0125, 505 x 202, damage-dependent s0, t = 46 µs'
set xrange [-50:50]
set yrange [-20:20]
set palette defined (0 '#fcfdbf', 0.25 '#fe9f6d', 0.5 '#de4968', 0.75 '#8c2981', 1 '#3b0f70')
unset logscale cb
set format cb '%g'
set cbrange [0:1]
set cblabel 'damage D'
unset colorbox
unset arrow
set arrow 1 from -50,0 to 0,0 nohead front lc rgb '#000000' lw 2
plot 'maps/mc-dd-m5-damage-46us.png' binary filetype=png flipy dx=0.198019802 dy=0.198019802 origin=(-49.9009901,-19.9009901) with rgbimage notitle, NaN with points palette notitle

# mc-dd-m6: m = 6.015, 606 x 242, damage-dependent s0, t = 46 µs
set title 'mc-dd-m6: m = 6.015, 606 x 242, damage-dependent s0, t = 46 µs'
set xrange [-50:50]
set yrange [-19.9669967:19.9669967]
set palette defined (0 '#fcfdbf', 0.25 '#fe9f6d', 0.5 '#de4968', 0.75 '#8c2981', 1 '#3b0f70')
unset logscale cb
set format cb '%g'
set cbrange [0:1]
set cblabel 'damage D'
set colorbox
unset arrow
set arrow 1 from -50,0 to -7.105427358e-15,0 nohead front lc rgb '#000000' lw 2
plot 'maps/mc-dd-m6-damage-46us.png' binary filetype=png flipy dx=0.1650165017 dy=0.1650165017 origin=(-49.91749175,-19.88448845) with rgbimage notitle, NaN with points palette notitle
unset multiplot
