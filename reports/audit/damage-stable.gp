if (!exists('brittle_output')) brittle_output = 'damage-stable.png'
set encoding utf8
set terminal pngcairo size 3000,670 font 'DejaVu Sans,11' noenhanced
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
set multiplot layout 2,4
set size ratio -1
set xlabel 'x (mm)'
set ylabel 'y (mm)'
set tics out nomirror
set colorbox vertical

# m-dd-search-plain-biased: double-double, search, plain, biased, t = 46 µs
set title 'm-dd-search-plain-biased: double-double, search, plain, biased, t = 46 µs'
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
plot 'maps/m-dd-search-plain-biased-damage-46us.png' binary filetype=png flipy dx=0.2475247525 dy=0.2475247525 origin=(-49.87623762,-19.92574257) with rgbimage notitle, NaN with points palette notitle

# m-double-search-plain-biased: double, search, plain, biased, t = 46 µs
set title 'm-double-search-plain-biased: double, search, plain, biased, t = 46 µs'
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
plot 'maps/m-double-search-plain-biased-damage-46us.png' binary filetype=png flipy dx=0.2475247525 dy=0.2475247525 origin=(-49.87623762,-19.92574257) with rgbimage notitle, NaN with points palette notitle

# m-float-search-plain-biased: float, search, plain, biased, t = 46 µs
set title 'm-float-search-plain-biased: float, search, plain, biased, t = 46 µs'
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
plot 'maps/m-float-search-plain-biased-damage-46us.png' binary filetype=png flipy dx=0.2475247525 dy=0.2475247525 origin=(-49.87623762,-19.92574257) with rgbimage notitle, NaN with points palette notitle

# m-float-search-plain-biased-stable: float, search, plain, biased, stable stretch, t = 46 µs
set title 'm-float-search-plain-biased-stable: float, search, plain, biased, stable stretch, t = 46 µs'
set xrange [-50:50]
set yrange [-20.04950495:20.04950495]
set palette defined (0 '#fcfdbf', 0.25 '#fe9f6d', 0.5 '#de4968', 0.75 '#8c2981', 1 '#3b0f70')
unset logscale cb
set format cb '%g'
set cbrange [0:1]
set cblabel 'damage D'
set colorbox
unset arrow
set arrow 1 from -50,0 to 0,0 nohead front lc rgb '#000000' lw 2
plot 'maps/m-float-search-plain-biased-stable-damage-46us.png' binary filetype=png flipy dx=0.2475247525 dy=0.2475247525 origin=(-49.87623762,-19.92574257) with rgbimage notitle, NaN with points palette notitle

# m-double-mirrored-plain-sym: double, mirrored, plain, symmetric, t = 46 µs
set title 'm-double-mirrored-plain-sym: double, mirrored, plain, symmetric, t = 46 µs'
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
plot 'maps/m-double-mirrored-plain-sym-damage-46us.png' binary filetype=png flipy dx=0.2475247525 dy=0.2475247525 origin=(-49.87623762,-19.92574257) with rgbimage notitle, NaN with points palette notitle

# m-double-mirrored-plain-sym-stable: double, mirrored, plain, symmetric, stable stretch, t = 46 µs
set title 'm-double-mirrored-plain-sym-stable: double, mirrored, plain, symmetric, stable stretch, t = 46 µs'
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
plot 'maps/m-double-mirrored-plain-sym-stable-damage-46us.png' binary filetype=png flipy dx=0.2475247525 dy=0.2475247525 origin=(-49.87623762,-19.92574257) with rgbimage notitle, NaN with points palette notitle

# m-float-mirrored-plain-sym: float, mirrored, plain, symmetric, t = 46 µs
set title 'm-float-mirrored-plain-sym: float, mirrored, plain, symmetric, t = 46 µs'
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
plot 'maps/m-float-mirrored-plain-sym-damage-46us.png' binary filetype=png flipy dx=0.2475247525 dy=0.2475247525 origin=(-49.87623762,-19.92574257) with rgbimage notitle, NaN with points palette notitle

# m-float-mirrored-plain-sym-stable: float, mirrored, plain, symmetric, stable stretch, t = 46 µs
set title 'm-float-mirrored-plain-sym-stable: float, mirrored, plain, symmetric, stable stretch, t = 46 µs'
set xrange [-50:50]
set yrange [-20.04950495:20.04950495]
set palette defined (0 '#fcfdbf', 0.25 '#fe9f6d', 0.5 '#de4968', 0.75 '#8c2981', 1 '#3b0f70')
unset logscale cb
set format cb '%g'
set cbrange [0:1]
set cblabel 'damage D'
set colorbox
unset arrow
set arrow 1 from -50,0 to 0,0 nohead front lc rgb '#000000' lw 2
plot 'maps/m-float-mirrored-plain-sym-stable-damage-46us.png' binary filetype=png flipy dx=0.2475247525 dy=0.2475247525 origin=(-49.87623762,-19.92574257) with rgbimage notitle, NaN with points palette notitle
unset multiplot
