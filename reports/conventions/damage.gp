if (!exists('brittle_output')) brittle_output = 'damage.png'
set encoding utf8
set terminal pngcairo size 4500,2688 font 'DejaVu Sans,11' noenhanced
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
set multiplot layout 8,6
set size ratio -1
set xlabel 'x (mm)'
set ylabel 'y (mm)'
set tics out nomirror
set colorbox vertical

# c4a-paper: fig4a: the paper's conventions, t = 46 µs
set title 'c4a-paper: fig4a: the paper''s conventions, t = 46 µs'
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
plot 'maps/c4a-paper-damage-46us.png' binary filetype=png flipy dx=0.4926108374 dy=0.4926108374 origin=(-49.75369458,-19.95073892) with rgbimage notitle, NaN with points palette notitle

# c4a-authors: fig4a: the authors' code's set, t = 46 µs
set title 'c4a-authors: fig4a: the authors'' code''s set, t = 46 µs'
set xrange [-50.24752475:50.24752475]
set yrange [-20.24752475:20.34653465]
set palette defined (0 '#fcfdbf', 0.25 '#fe9f6d', 0.5 '#de4968', 0.75 '#8c2981', 1 '#3b0f70')
unset logscale cb
set format cb '%g'
set cbrange [0:1]
set cblabel 'damage D'
unset colorbox
unset arrow
set arrow 1 from -50.24752475,0 to 0,0 nohead front lc rgb '#000000' lw 2
plot 'maps/c4a-authors-damage-46us.png' binary filetype=png flipy dx=0.495049505 dy=0.495049505 origin=(-50,-20) with rgbimage notitle, NaN with points palette notitle

# c4a-vertex: fig4a: node placement: vertex (1) alone, t = 46 µs
set title 'c4a-vertex: fig4a: node placement: vertex (1) alone, t = 46 µs'
set xrange [-50.24752475:50.24752475]
set yrange [-20.24752475:20.34653465]
set palette defined (0 '#fcfdbf', 0.25 '#fe9f6d', 0.5 '#de4968', 0.75 '#8c2981', 1 '#3b0f70')
unset logscale cb
set format cb '%g'
set cbrange [0:1]
set cblabel 'damage D'
unset colorbox
unset arrow
set arrow 1 from -50.24752475,0 to 0,0 nohead front lc rgb '#000000' lw 2
plot 'maps/c4a-vertex-damage-46us.png' binary filetype=png flipy dx=0.495049505 dy=0.495049505 origin=(-50,-20) with rgbimage notitle, NaN with points palette notitle

# c4a-partial: fig4a: partial volumes: linear (2) alone, t = 46 µs
set title 'c4a-partial: fig4a: partial volumes: linear (2) alone, t = 46 µs'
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
plot 'maps/c4a-partial-damage-46us.png' binary filetype=png flipy dx=0.4926108374 dy=0.4926108374 origin=(-49.75369458,-19.95073892) with rgbimage notitle, NaN with points palette notitle

# c4a-c135: fig4a: micromodulus: 13.5 E (3) alone, t = 46 µs
set title 'c4a-c135: fig4a: micromodulus: 13.5 E (3) alone, t = 46 µs'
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
plot 'maps/c4a-c135-damage-46us.png' binary filetype=png flipy dx=0.4926108374 dy=0.4926108374 origin=(-49.75369458,-19.95073892) with rgbimage notitle, NaN with points palette notitle

# c4a-edges: fig4a: edge rows unbreakable (4) alone, t = 46 µs
set title 'c4a-edges: fig4a: edge rows unbreakable (4) alone, t = 46 µs'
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
plot 'maps/c4a-edges-damage-46us.png' binary filetype=png flipy dx=0.4926108374 dy=0.4926108374 origin=(-49.75369458,-19.95073892) with rgbimage notitle, NaN with points palette notitle

# c4c-paper: fig4c: the paper's conventions, t = 38 µs
set title 'c4c-paper: fig4c: the paper''s conventions, t = 38 µs'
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
plot 'maps/c4c-paper-damage-38us.png' binary filetype=png flipy dx=0.4926108374 dy=0.4926108374 origin=(-49.75369458,-19.95073892) with rgbimage notitle, NaN with points palette notitle

# c4c-authors: fig4c: the authors' code's set, t = 38 µs
set title 'c4c-authors: fig4c: the authors'' code''s set, t = 38 µs'
set xrange [-50.24752475:50.24752475]
set yrange [-20.24752475:20.34653465]
set palette defined (0 '#fcfdbf', 0.25 '#fe9f6d', 0.5 '#de4968', 0.75 '#8c2981', 1 '#3b0f70')
unset logscale cb
set format cb '%g'
set cbrange [0:1]
set cblabel 'damage D'
unset colorbox
unset arrow
set arrow 1 from -50.24752475,0 to 0,0 nohead front lc rgb '#000000' lw 2
plot 'maps/c4c-authors-damage-38us.png' binary filetype=png flipy dx=0.495049505 dy=0.495049505 origin=(-50,-20) with rgbimage notitle, NaN with points palette notitle

# c4c-vertex: fig4c: node placement: vertex (1) alone, t = 38 µs
set title 'c4c-vertex: fig4c: node placement: vertex (1) alone, t = 38 µs'
set xrange [-50.24752475:50.24752475]
set yrange [-20.24752475:20.34653465]
set palette defined (0 '#fcfdbf', 0.25 '#fe9f6d', 0.5 '#de4968', 0.75 '#8c2981', 1 '#3b0f70')
unset logscale cb
set format cb '%g'
set cbrange [0:1]
set cblabel 'damage D'
unset colorbox
unset arrow
set arrow 1 from -50.24752475,0 to 0,0 nohead front lc rgb '#000000' lw 2
plot 'maps/c4c-vertex-damage-38us.png' binary filetype=png flipy dx=0.495049505 dy=0.495049505 origin=(-50,-20) with rgbimage notitle, NaN with points palette notitle

# c4c-partial: fig4c: partial volumes: linear (2) alone, t = 38 µs
set title 'c4c-partial: fig4c: partial volumes: linear (2) alone, t = 38 µs'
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
plot 'maps/c4c-partial-damage-38us.png' binary filetype=png flipy dx=0.4926108374 dy=0.4926108374 origin=(-49.75369458,-19.95073892) with rgbimage notitle, NaN with points palette notitle

# c4c-c135: fig4c: micromodulus: 13.5 E (3) alone, t = 38 µs
set title 'c4c-c135: fig4c: micromodulus: 13.5 E (3) alone, t = 38 µs'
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
plot 'maps/c4c-c135-damage-38us.png' binary filetype=png flipy dx=0.4926108374 dy=0.4926108374 origin=(-49.75369458,-19.95073892) with rgbimage notitle, NaN with points palette notitle

# c4c-edges: fig4c: edge rows unbreakable (4) alone, t = 38 µs
set title 'c4c-edges: fig4c: edge rows unbreakable (4) alone, t = 38 µs'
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
plot 'maps/c4c-edges-damage-38us.png' binary filetype=png flipy dx=0.4926108374 dy=0.4926108374 origin=(-49.75369458,-19.95073892) with rgbimage notitle, NaN with points palette notitle

# c7b-paper: fig7b: the paper's conventions, t = 46 µs
set title 'c7b-paper: fig7b: the paper''s conventions, t = 46 µs'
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
plot 'maps/c7b-paper-damage-46us.png' binary filetype=png flipy dx=0.4926108374 dy=0.4926108374 origin=(-49.75369458,-19.95073892) with rgbimage notitle, NaN with points palette notitle

# c7b-authors: fig7b: the authors' code's set, t = 46 µs
set title 'c7b-authors: fig7b: the authors'' code''s set, t = 46 µs'
set xrange [-50.24752475:50.24752475]
set yrange [-20.24752475:20.34653465]
set palette defined (0 '#fcfdbf', 0.25 '#fe9f6d', 0.5 '#de4968', 0.75 '#8c2981', 1 '#3b0f70')
unset logscale cb
set format cb '%g'
set cbrange [0:1]
set cblabel 'damage D'
unset colorbox
unset arrow
set arrow 1 from -50.24752475,0 to 0,0 nohead front lc rgb '#000000' lw 2
plot 'maps/c7b-authors-damage-46us.png' binary filetype=png flipy dx=0.495049505 dy=0.495049505 origin=(-50,-20) with rgbimage notitle, NaN with points palette notitle

# c7b-vertex: fig7b: node placement: vertex (1) alone, t = 46 µs
set title 'c7b-vertex: fig7b: node placement: vertex (1) alone, t = 46 µs'
set xrange [-50.24752475:50.24752475]
set yrange [-20.24752475:20.34653465]
set palette defined (0 '#fcfdbf', 0.25 '#fe9f6d', 0.5 '#de4968', 0.75 '#8c2981', 1 '#3b0f70')
unset logscale cb
set format cb '%g'
set cbrange [0:1]
set cblabel 'damage D'
unset colorbox
unset arrow
set arrow 1 from -50.24752475,0 to 0,0 nohead front lc rgb '#000000' lw 2
plot 'maps/c7b-vertex-damage-46us.png' binary filetype=png flipy dx=0.495049505 dy=0.495049505 origin=(-50,-20) with rgbimage notitle, NaN with points palette notitle

# c7b-partial: fig7b: partial volumes: linear (2) alone, t = 46 µs
set title 'c7b-partial: fig7b: partial volumes: linear (2) alone, t = 46 µs'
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
plot 'maps/c7b-partial-damage-46us.png' binary filetype=png flipy dx=0.4926108374 dy=0.4926108374 origin=(-49.75369458,-19.95073892) with rgbimage notitle, NaN with points palette notitle

# c7b-c135: fig7b: micromodulus: 13.5 E (3) alone, t = 46 µs
set title 'c7b-c135: fig7b: micromodulus: 13.5 E (3) alone, t = 46 µs'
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
plot 'maps/c7b-c135-damage-46us.png' binary filetype=png flipy dx=0.4926108374 dy=0.4926108374 origin=(-49.75369458,-19.95073892) with rgbimage notitle, NaN with points palette notitle

# c7b-edges: fig7b: edge rows unbreakable (4) alone, t = 46 µs
set title 'c7b-edges: fig7b: edge rows unbreakable (4) alone, t = 46 µs'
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
plot 'maps/c7b-edges-damage-46us.png' binary filetype=png flipy dx=0.4926108374 dy=0.4926108374 origin=(-49.75369458,-19.95073892) with rgbimage notitle, NaN with points palette notitle

# c7b-maxpair: fig7b: damage pair: max D (5) alone, t = 46 µs
set title 'c7b-maxpair: fig7b: damage pair: max D (5) alone, t = 46 µs'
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
plot 'maps/c7b-maxpair-damage-46us.png' binary filetype=png flipy dx=0.4926108374 dy=0.4926108374 origin=(-49.75369458,-19.95073892) with rgbimage notitle, NaN with points palette notitle

# c7b-precut: fig7b: pre-cut bonds count as damage (7) alone, t = 46 µs
set title 'c7b-precut: fig7b: pre-cut bonds count as damage (7) alone, t = 46 µs'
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
plot 'maps/c7b-precut-damage-46us.png' binary filetype=png flipy dx=0.4926108374 dy=0.4926108374 origin=(-49.75369458,-19.95073892) with rgbimage notitle, NaN with points palette notitle

# c7b-paper-mirrored: fig7b: paper, mirrored order (exactly symmetric), t = 46 µs
set title 'c7b-paper-mirrored: fig7b: paper, mirrored order (exactly symmetric), t = 46 µs'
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
plot 'maps/c7b-paper-mirrored-damage-46us.png' binary filetype=png flipy dx=0.4926108374 dy=0.4926108374 origin=(-49.75369458,-19.95073892) with rgbimage notitle, NaN with points palette notitle

# c7b-inloop-mirrored: fig7b: in-loop alone, mirrored order, t = 46 µs
set title 'c7b-inloop-mirrored: fig7b: in-loop alone, mirrored order, t = 46 µs'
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
plot 'maps/c7b-inloop-mirrored-damage-46us.png' binary filetype=png flipy dx=0.4926108374 dy=0.4926108374 origin=(-49.75369458,-19.95073892) with rgbimage notitle, NaN with points palette notitle

# c9c-paper: fig9c: the paper's conventions, t = 36 µs
set title 'c9c-paper: fig9c: the paper''s conventions, t = 36 µs'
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
plot 'maps/c9c-paper-damage-36us.png' binary filetype=png flipy dx=0.4926108374 dy=0.4926108374 origin=(-49.75369458,-19.95073892) with rgbimage notitle, NaN with points palette notitle

# c9c-authors: fig9c: the authors' code's set, t = 36 µs
set title 'c9c-authors: fig9c: the authors'' code''s set, t = 36 µs'
set xrange [-50.24752475:50.24752475]
set yrange [-20.24752475:20.34653465]
set palette defined (0 '#fcfdbf', 0.25 '#fe9f6d', 0.5 '#de4968', 0.75 '#8c2981', 1 '#3b0f70')
unset logscale cb
set format cb '%g'
set cbrange [0:1]
set cblabel 'damage D'
set colorbox
unset arrow
set arrow 1 from -50.24752475,0 to 0,0 nohead front lc rgb '#000000' lw 2
plot 'maps/c9c-authors-damage-36us.png' binary filetype=png flipy dx=0.495049505 dy=0.495049505 origin=(-50,-20) with rgbimage notitle, NaN with points palette notitle

# c9c-vertex: fig9c: node placement: vertex (1) alone, t = 36 µs
set title 'c9c-vertex: fig9c: node placement: vertex (1) alone, t = 36 µs'
set xrange [-50.24752475:50.24752475]
set yrange [-20.24752475:20.34653465]
set palette defined (0 '#fcfdbf', 0.25 '#fe9f6d', 0.5 '#de4968', 0.75 '#8c2981', 1 '#3b0f70')
unset logscale cb
set format cb '%g'
set cbrange [0:1]
set cblabel 'damage D'
unset colorbox
unset arrow
set arrow 1 from -50.24752475,0 to 0,0 nohead front lc rgb '#000000' lw 2
plot 'maps/c9c-vertex-damage-36us.png' binary filetype=png flipy dx=0.495049505 dy=0.495049505 origin=(-50,-20) with rgbimage notitle, NaN with points palette notitle

# c9c-partial: fig9c: partial volumes: linear (2) alone, t = 36 µs
set title 'c9c-partial: fig9c: partial volumes: linear (2) alone, t = 36 µs'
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
plot 'maps/c9c-partial-damage-36us.png' binary filetype=png flipy dx=0.4926108374 dy=0.4926108374 origin=(-49.75369458,-19.95073892) with rgbimage notitle, NaN with points palette notitle

# c9c-c135: fig9c: micromodulus: 13.5 E (3) alone, t = 36 µs
set title 'c9c-c135: fig9c: micromodulus: 13.5 E (3) alone, t = 36 µs'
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
plot 'maps/c9c-c135-damage-36us.png' binary filetype=png flipy dx=0.4926108374 dy=0.4926108374 origin=(-49.75369458,-19.95073892) with rgbimage notitle, NaN with points palette notitle

# c9c-edges: fig9c: edge rows unbreakable (4) alone, t = 36 µs
set title 'c9c-edges: fig9c: edge rows unbreakable (4) alone, t = 36 µs'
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
plot 'maps/c9c-edges-damage-36us.png' binary filetype=png flipy dx=0.4926108374 dy=0.4926108374 origin=(-49.75369458,-19.95073892) with rgbimage notitle, NaN with points palette notitle

# c9c-maxpair: fig9c: damage pair: max D (5) alone, t = 36 µs
set title 'c9c-maxpair: fig9c: damage pair: max D (5) alone, t = 36 µs'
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
plot 'maps/c9c-maxpair-damage-36us.png' binary filetype=png flipy dx=0.4926108374 dy=0.4926108374 origin=(-49.75369458,-19.95073892) with rgbimage notitle, NaN with points palette notitle

# c9c-precut: fig9c: pre-cut bonds count as damage (7) alone, t = 36 µs
set title 'c9c-precut: fig9c: pre-cut bonds count as damage (7) alone, t = 36 µs'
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
plot 'maps/c9c-precut-damage-36us.png' binary filetype=png flipy dx=0.4926108374 dy=0.4926108374 origin=(-49.75369458,-19.95073892) with rgbimage notitle, NaN with points palette notitle

# c9c-paper-mirrored: fig9c: paper, mirrored order (exactly symmetric), t = 36 µs
set title 'c9c-paper-mirrored: fig9c: paper, mirrored order (exactly symmetric), t = 36 µs'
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
plot 'maps/c9c-paper-mirrored-damage-36us.png' binary filetype=png flipy dx=0.4926108374 dy=0.4926108374 origin=(-49.75369458,-19.95073892) with rgbimage notitle, NaN with points palette notitle

# c9c-inloop-mirrored: fig9c: in-loop alone, mirrored order, t = 36 µs
set title 'c9c-inloop-mirrored: fig9c: in-loop alone, mirrored order, t = 36 µs'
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
plot 'maps/c9c-inloop-mirrored-damage-36us.png' binary filetype=png flipy dx=0.4926108374 dy=0.4926108374 origin=(-49.75369458,-19.95073892) with rgbimage notitle, NaN with points palette notitle

# c9c-edges-mirrored: fig9c: unbreakable edge rows, mirrored order, t = 36 µs
set title 'c9c-edges-mirrored: fig9c: unbreakable edge rows, mirrored order, t = 36 µs'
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
plot 'maps/c9c-edges-mirrored-damage-36us.png' binary filetype=png flipy dx=0.4926108374 dy=0.4926108374 origin=(-49.75369458,-19.95073892) with rgbimage notitle, NaN with points palette notitle

# c9c-edges-inloop-mirrored: fig9c: unbreakable edge rows and in-loop update, mirrored order, t = 36 µs
set title 'c9c-edges-inloop-mirrored: fig9c: unbreakable edge rows and in-loop update, mirrored order, t = 36 µs'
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
plot 'maps/c9c-edges-inloop-mirrored-damage-36us.png' binary filetype=png flipy dx=0.4926108374 dy=0.4926108374 origin=(-49.75369458,-19.95073892) with rgbimage notitle, NaN with points palette notitle

# c9c-authors-mirrored: fig9c: authors' set, mirrored order, t = 36 µs
set title 'c9c-authors-mirrored: fig9c: authors'' set, mirrored order, t = 36 µs'
set xrange [-50.24752475:50.24752475]
set yrange [-20.24752475:20.34653465]
set palette defined (0 '#fcfdbf', 0.25 '#fe9f6d', 0.5 '#de4968', 0.75 '#8c2981', 1 '#3b0f70')
unset logscale cb
set format cb '%g'
set cbrange [0:1]
set cblabel 'damage D'
unset colorbox
unset arrow
set arrow 1 from -50.24752475,0 to 0,0 nohead front lc rgb '#000000' lw 2
plot 'maps/c9c-authors-mirrored-damage-36us.png' binary filetype=png flipy dx=0.495049505 dy=0.495049505 origin=(-50,-20) with rgbimage notitle, NaN with points palette notitle

# c10-paper: fig10: the paper's conventions, t = 75 µs
set title 'c10-paper: fig10: the paper''s conventions, t = 75 µs'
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
plot 'maps/c10-paper-damage-75us.png' binary filetype=png flipy dx=0.4926108374 dy=0.4926108374 origin=(-49.75369458,-19.95073892) with rgbimage notitle, NaN with points palette notitle

# c10-authors: fig10: the authors' code's set, t = 75 µs
set title 'c10-authors: fig10: the authors'' code''s set, t = 75 µs'
set xrange [-50.24752475:50.24752475]
set yrange [-20.24752475:20.34653465]
set palette defined (0 '#fcfdbf', 0.25 '#fe9f6d', 0.5 '#de4968', 0.75 '#8c2981', 1 '#3b0f70')
unset logscale cb
set format cb '%g'
set cbrange [0:1]
set cblabel 'damage D'
unset colorbox
unset arrow
set arrow 1 from -50.24752475,0 to 0,0 nohead front lc rgb '#000000' lw 2
plot 'maps/c10-authors-damage-75us.png' binary filetype=png flipy dx=0.495049505 dy=0.495049505 origin=(-50,-20) with rgbimage notitle, NaN with points palette notitle

# c10-vertex: fig10: node placement: vertex (1) alone, t = 75 µs
set title 'c10-vertex: fig10: node placement: vertex (1) alone, t = 75 µs'
set xrange [-50.24752475:50.24752475]
set yrange [-20.24752475:20.34653465]
set palette defined (0 '#fcfdbf', 0.25 '#fe9f6d', 0.5 '#de4968', 0.75 '#8c2981', 1 '#3b0f70')
unset logscale cb
set format cb '%g'
set cbrange [0:1]
set cblabel 'damage D'
unset colorbox
unset arrow
set arrow 1 from -50.24752475,0 to 0,0 nohead front lc rgb '#000000' lw 2
plot 'maps/c10-vertex-damage-75us.png' binary filetype=png flipy dx=0.495049505 dy=0.495049505 origin=(-50,-20) with rgbimage notitle, NaN with points palette notitle

# c10-partial: fig10: partial volumes: linear (2) alone, t = 75 µs
set title 'c10-partial: fig10: partial volumes: linear (2) alone, t = 75 µs'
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
plot 'maps/c10-partial-damage-75us.png' binary filetype=png flipy dx=0.4926108374 dy=0.4926108374 origin=(-49.75369458,-19.95073892) with rgbimage notitle, NaN with points palette notitle

# c10-c135: fig10: micromodulus: 13.5 E (3) alone, t = 75 µs
set title 'c10-c135: fig10: micromodulus: 13.5 E (3) alone, t = 75 µs'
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
plot 'maps/c10-c135-damage-75us.png' binary filetype=png flipy dx=0.4926108374 dy=0.4926108374 origin=(-49.75369458,-19.95073892) with rgbimage notitle, NaN with points palette notitle

# c10-edges: fig10: edge rows unbreakable (4) alone, t = 75 µs
set title 'c10-edges: fig10: edge rows unbreakable (4) alone, t = 75 µs'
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
plot 'maps/c10-edges-damage-75us.png' binary filetype=png flipy dx=0.4926108374 dy=0.4926108374 origin=(-49.75369458,-19.95073892) with rgbimage notitle, NaN with points palette notitle

# c10-maxpair: fig10: damage pair: max D (5) alone, t = 75 µs
set title 'c10-maxpair: fig10: damage pair: max D (5) alone, t = 75 µs'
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
plot 'maps/c10-maxpair-damage-75us.png' binary filetype=png flipy dx=0.4926108374 dy=0.4926108374 origin=(-49.75369458,-19.95073892) with rgbimage notitle, NaN with points palette notitle

# c10-precut: fig10: pre-cut bonds count as damage (7) alone, t = 75 µs
set title 'c10-precut: fig10: pre-cut bonds count as damage (7) alone, t = 75 µs'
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
plot 'maps/c10-precut-damage-75us.png' binary filetype=png flipy dx=0.4926108374 dy=0.4926108374 origin=(-49.75369458,-19.95073892) with rgbimage notitle, NaN with points palette notitle

# c10-paper-mirrored: fig10: paper, mirrored order (exactly symmetric), t = 75 µs
set title 'c10-paper-mirrored: fig10: paper, mirrored order (exactly symmetric), t = 75 µs'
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
plot 'maps/c10-paper-mirrored-damage-75us.png' binary filetype=png flipy dx=0.4926108374 dy=0.4926108374 origin=(-49.75369458,-19.95073892) with rgbimage notitle, NaN with points palette notitle

# c10-inloop-mirrored: fig10: in-loop alone, mirrored order, t = 75 µs
set title 'c10-inloop-mirrored: fig10: in-loop alone, mirrored order, t = 75 µs'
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
plot 'maps/c10-inloop-mirrored-damage-75us.png' binary filetype=png flipy dx=0.4926108374 dy=0.4926108374 origin=(-49.75369458,-19.95073892) with rgbimage notitle, NaN with points palette notitle
unset multiplot
