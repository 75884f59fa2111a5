if (!exists('brittle_output')) brittle_output = 'single-conventions.png'
set encoding utf8
set terminal pngcairo size 3972,1736 font 'DejaVu Sans,11' noenhanced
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
set multiplot layout 4,4
set size ratio -1
set xlabel 'x (mm)'
set ylabel 'y (mm)'
set tics out nomirror
set colorbox vertical

# fig9a-micromodulus: Fig. 9a: micromodulus 13.5 E and its s0 (3) alone, t = 46 µs
set title 'fig9a-micromodulus: Fig. 9a: micromodulus 13.5 E and its s0 (3) alone, t = 46 µs'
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
plot 'maps/fig9a-micromodulus-damage-46us.png' binary filetype=png flipy dx=0.1245330012 dy=0.1245330012 origin=(-49.9377335,-19.9875467) with rgbimage notitle, NaN with points palette notitle

# fig9b-micromodulus: Fig. 9b: micromodulus 13.5 E and its s0 (3) alone, t = 38 µs
set title 'fig9b-micromodulus: Fig. 9b: micromodulus 13.5 E and its s0 (3) alone, t = 38 µs'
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
plot 'maps/fig9b-micromodulus-damage-38us.png' binary filetype=png flipy dx=0.1245330012 dy=0.1245330012 origin=(-49.9377335,-19.9875467) with rgbimage notitle, NaN with points palette notitle

# fig9c-micromodulus: Fig. 9c: micromodulus 13.5 E and its s0 (3) alone, t = 36 µs
set title 'fig9c-micromodulus: Fig. 9c: micromodulus 13.5 E and its s0 (3) alone, t = 36 µs'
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
plot 'maps/fig9c-micromodulus-damage-36us.png' binary filetype=png flipy dx=0.1245330012 dy=0.1245330012 origin=(-49.9377335,-19.9875467) with rgbimage notitle, NaN with points palette notitle

# fig9d-micromodulus: Fig. 9d: micromodulus 13.5 E and its s0 (3) alone, t = 36 µs
set title 'fig9d-micromodulus: Fig. 9d: micromodulus 13.5 E and its s0 (3) alone, t = 36 µs'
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
plot 'maps/fig9d-micromodulus-damage-36us.png' binary filetype=png flipy dx=0.1245330012 dy=0.1245330012 origin=(-49.9377335,-19.9875467) with rgbimage notitle, NaN with points palette notitle

# fig7a-in-loop: Fig. 7a: in-loop damage update (6) alone, t = 46 µs
set title 'fig7a-in-loop: Fig. 7a: in-loop damage update (6) alone, t = 46 µs'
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
plot 'maps/fig7a-in-loop-damage-46us.png' binary filetype=png flipy dx=0.4926108374 dy=0.4926108374 origin=(-49.75369458,-19.95073892) with rgbimage notitle, NaN with points palette notitle

# fig7b-in-loop: Fig. 7b: in-loop damage update (6) alone, t = 46 µs
set title 'fig7b-in-loop: Fig. 7b: in-loop damage update (6) alone, t = 46 µs'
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
plot 'maps/fig7b-in-loop-damage-46us.png' binary filetype=png flipy dx=0.2475247525 dy=0.2475247525 origin=(-49.87623762,-19.92574257) with rgbimage notitle, NaN with points palette notitle

# fig7b-in-loop-mirrored: Fig. 7b: in-loop damage update (6) alone, mirrored family order, t = 46 µs
set title 'fig7b-in-loop-mirrored: Fig. 7b: in-loop damage update (6) alone, mirrored family order, t = 46 µs'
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
plot 'maps/fig7b-in-loop-mirrored-damage-46us.png' binary filetype=png flipy dx=0.2475247525 dy=0.2475247525 origin=(-49.87623762,-19.92574257) with rgbimage notitle, NaN with points palette notitle

# fig7c-in-loop: Fig. 7c: in-loop damage update (6) alone, t = 46 µs
set title 'fig7c-in-loop: Fig. 7c: in-loop damage update (6) alone, t = 46 µs'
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
plot 'maps/fig7c-in-loop-damage-46us.png' binary filetype=png flipy dx=0.1245330012 dy=0.1245330012 origin=(-49.9377335,-19.9875467) with rgbimage notitle, NaN with points palette notitle

# fig9c-in-loop: Fig. 9c: in-loop damage update (6) alone, t = 36 µs
set title 'fig9c-in-loop: Fig. 9c: in-loop damage update (6) alone, t = 36 µs'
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
plot 'maps/fig9c-in-loop-damage-36us.png' binary filetype=png flipy dx=0.1245330012 dy=0.1245330012 origin=(-49.9377335,-19.9875467) with rgbimage notitle, NaN with points palette notitle

# fig9d-in-loop: Fig. 9d: in-loop damage update (6) alone, t = 36 µs
set title 'fig9d-in-loop: Fig. 9d: in-loop damage update (6) alone, t = 36 µs'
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
plot 'maps/fig9d-in-loop-damage-36us.png' binary filetype=png flipy dx=0.1245330012 dy=0.1245330012 origin=(-49.9377335,-19.9875467) with rgbimage notitle, NaN with points palette notitle

# fig9a-unbreakable-rows: Fig. 9a: unbreakable loaded rows (4) alone, t = 46 µs
set title 'fig9a-unbreakable-rows: Fig. 9a: unbreakable loaded rows (4) alone, t = 46 µs'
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
plot 'maps/fig9a-unbreakable-rows-damage-46us.png' binary filetype=png flipy dx=0.1245330012 dy=0.1245330012 origin=(-49.9377335,-19.9875467) with rgbimage notitle, NaN with points palette notitle

# fig9b-unbreakable-rows: Fig. 9b: unbreakable loaded rows (4) alone, t = 38 µs
set title 'fig9b-unbreakable-rows: Fig. 9b: unbreakable loaded rows (4) alone, t = 38 µs'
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
plot 'maps/fig9b-unbreakable-rows-damage-38us.png' binary filetype=png flipy dx=0.1245330012 dy=0.1245330012 origin=(-49.9377335,-19.9875467) with rgbimage notitle, NaN with points palette notitle

# fig9c-unbreakable-rows: Fig. 9c: unbreakable loaded rows (4) alone, t = 36 µs
set title 'fig9c-unbreakable-rows: Fig. 9c: unbreakable loaded rows (4) alone, t = 36 µs'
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
plot 'maps/fig9c-unbreakable-rows-damage-36us.png' binary filetype=png flipy dx=0.1245330012 dy=0.1245330012 origin=(-49.9377335,-19.9875467) with rgbimage notitle, NaN with points palette notitle

# fig9d-unbreakable-rows: Fig. 9d: unbreakable loaded rows (4) alone, t = 36 µs
set title 'fig9d-unbreakable-rows: Fig. 9d: unbreakable loaded rows (4) alone, t = 36 µs'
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
plot 'maps/fig9d-unbreakable-rows-damage-36us.png' binary filetype=png flipy dx=0.1245330012 dy=0.1245330012 origin=(-49.9377335,-19.9875467) with rgbimage notitle, NaN with points palette notitle
unset multiplot
