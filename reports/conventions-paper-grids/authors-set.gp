if (!exists('brittle_output')) brittle_output = 'authors-set.png'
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

# fig4c-authors: Fig. 4c: the authors' code's set, t = 38 µs
set title 'fig4c-authors: Fig. 4c: the authors'' code''s set, t = 38 µs'
set xrange [-50.12406948:50.12406948]
set yrange [-20.12406948:20.07444169]
set palette defined (0 '#fcfdbf', 0.25 '#fe9f6d', 0.5 '#de4968', 0.75 '#8c2981', 1 '#3b0f70')
unset logscale cb
set format cb '%g'
set cbrange [0:1]
set cblabel 'damage D'
unset colorbox
unset arrow
set arrow 1 from -50.12406948,0 to 0,0 nohead front lc rgb '#000000' lw 2
plot 'maps/fig4c-authors-damage-38us.png' binary filetype=png flipy dx=0.2481389578 dy=0.2481389578 origin=(-50,-20) with rgbimage notitle, NaN with points palette notitle

# fig10-authors: Fig. 10: the authors' code's set, t = 75 µs
set title 'fig10-authors: Fig. 10: the authors'' code''s set, t = 75 µs'
set xrange [-50.12406948:50.12406948]
set yrange [-20.12406948:20.07444169]
set palette defined (0 '#fcfdbf', 0.25 '#fe9f6d', 0.5 '#de4968', 0.75 '#8c2981', 1 '#3b0f70')
unset logscale cb
set format cb '%g'
set cbrange [0:1]
set cblabel 'damage D'
unset colorbox
unset arrow
set arrow 1 from -50.12406948,0 to 0,0 nohead front lc rgb '#000000' lw 2
plot 'maps/fig10-authors-damage-75us.png' binary filetype=png flipy dx=0.2481389578 dy=0.2481389578 origin=(-50,-20) with rgbimage notitle, NaN with points palette notitle

# table1-symmetric-authors: Table 1, symmetric frame: the authors' code's set, t = 40 µs
set title 'table1-symmetric-authors: Table 1, symmetric frame: the authors'' code''s set, t = 40 µs'
set xrange [-50.12406948:50.12406948]
set yrange [-20.12406948:20.07444169]
set palette defined (0 '#fcfdbf', 0.25 '#fe9f6d', 0.5 '#de4968', 0.75 '#8c2981', 1 '#3b0f70')
unset logscale cb
set format cb '%g'
set cbrange [0:1]
set cblabel 'damage D'
unset colorbox
unset arrow
set arrow 1 from -50.12406948,0 to 0,0 nohead front lc rgb '#000000' lw 2
plot 'maps/table1-symmetric-authors-damage-40us.png' binary filetype=png flipy dx=0.2481389578 dy=0.2481389578 origin=(-50,-20) with rgbimage notitle, NaN with points palette notitle

# table1-biased-authors: Table 1, biased frame: the authors' code's set, t = 40 µs
set title 'table1-biased-authors: Table 1, biased frame: the authors'' code''s set, t = 40 µs'
set xrange [-50.12406948:50.12406948]
set yrange [-20.12406948:20.07444169]
set palette defined (0 '#fcfdbf', 0.25 '#fe9f6d', 0.5 '#de4968', 0.75 '#8c2981', 1 '#3b0f70')
unset logscale cb
set format cb '%g'
set cbrange [0:1]
set cblabel 'damage D'
set colorbox
unset arrow
set arrow 1 from -50.12406948,0 to 0,0 nohead front lc rgb '#000000' lw 2
plot 'maps/table1-biased-authors-damage-40us.png' binary filetype=png flipy dx=0.2481389578 dy=0.2481389578 origin=(-50,-20) with rgbimage notitle, NaN with points palette notitle

# fig4a-authors: Fig. 4a: the authors' code's set, t = 46 µs
set title 'fig4a-authors: Fig. 4a: the authors'' code''s set, t = 46 µs'
set xrange [-50.12406948:50.12406948]
set yrange [-20.12406948:20.07444169]
set palette defined (0 '#fcfdbf', 0.25 '#fe9f6d', 0.5 '#de4968', 0.75 '#8c2981', 1 '#3b0f70')
unset logscale cb
set format cb '%g'
set cbrange [0:1]
set cblabel 'damage D'
unset colorbox
unset arrow
set arrow 1 from -50.12406948,0 to 0,0 nohead front lc rgb '#000000' lw 2
plot 'maps/fig4a-authors-damage-46us.png' binary filetype=png flipy dx=0.2481389578 dy=0.2481389578 origin=(-50,-20) with rgbimage notitle, NaN with points palette notitle

# fig4b-authors: Fig. 4b: the authors' code's set, t = 46 µs
set title 'fig4b-authors: Fig. 4b: the authors'' code''s set, t = 46 µs'
set xrange [-50.12406948:50.12406948]
set yrange [-20.12406948:20.07444169]
set palette defined (0 '#fcfdbf', 0.25 '#fe9f6d', 0.5 '#de4968', 0.75 '#8c2981', 1 '#3b0f70')
unset logscale cb
set format cb '%g'
set cbrange [0:1]
set cblabel 'damage D'
unset colorbox
unset arrow
set arrow 1 from -50.12406948,0 to 0,0 nohead front lc rgb '#000000' lw 2
plot 'maps/fig4b-authors-damage-46us.png' binary filetype=png flipy dx=0.2481389578 dy=0.2481389578 origin=(-50,-20) with rgbimage notitle, NaN with points palette notitle

# fig7a-authors: Fig. 7a: the authors' code's set, t = 46 µs
set title 'fig7a-authors: Fig. 7a: the authors'' code''s set, t = 46 µs'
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
plot 'maps/fig7a-authors-damage-46us.png' binary filetype=png flipy dx=0.495049505 dy=0.495049505 origin=(-50,-20) with rgbimage notitle, NaN with points palette notitle

# fig7b-authors: Fig. 7b: the authors' code's set, t = 46 µs
set title 'fig7b-authors: Fig. 7b: the authors'' code''s set, t = 46 µs'
set xrange [-50.12406948:50.12406948]
set yrange [-20.12406948:20.07444169]
set palette defined (0 '#fcfdbf', 0.25 '#fe9f6d', 0.5 '#de4968', 0.75 '#8c2981', 1 '#3b0f70')
unset logscale cb
set format cb '%g'
set cbrange [0:1]
set cblabel 'damage D'
set colorbox
unset arrow
set arrow 1 from -50.12406948,0 to 0,0 nohead front lc rgb '#000000' lw 2
plot 'maps/fig7b-authors-damage-46us.png' binary filetype=png flipy dx=0.2481389578 dy=0.2481389578 origin=(-50,-20) with rgbimage notitle, NaN with points palette notitle

# fig11-authors: Fig. 11a: the authors' code's set, t = 100 µs
set title 'fig11-authors: Fig. 11a: the authors'' code''s set, t = 100 µs'
set xrange [-50.12406948:50.12406948]
set yrange [-20.12406948:20.07444169]
set palette defined (0 '#fcfdbf', 0.25 '#fe9f6d', 0.5 '#de4968', 0.75 '#8c2981', 1 '#3b0f70')
unset logscale cb
set format cb '%g'
set cbrange [0:1]
set cblabel 'damage D'
unset colorbox
unset arrow
set arrow 1 from -50.12406948,0 to 0,0 nohead front lc rgb '#000000' lw 2
plot 'maps/fig11-authors-damage-100us.png' binary filetype=png flipy dx=0.2481389578 dy=0.2481389578 origin=(-50,-20) with rgbimage notitle, NaN with points palette notitle

# fig7c-authors: Fig. 7c: the authors' code's set, t = 46 µs
set title 'fig7c-authors: Fig. 7c: the authors'' code''s set, t = 46 µs'
set xrange [-50.06234414:50.06234414]
set yrange [-20.06234414:20.0872818]
set palette defined (0 '#fcfdbf', 0.25 '#fe9f6d', 0.5 '#de4968', 0.75 '#8c2981', 1 '#3b0f70')
unset logscale cb
set format cb '%g'
set cbrange [0:1]
set cblabel 'damage D'
unset colorbox
unset arrow
set arrow 1 from -50.06234414,0 to 0,0 nohead front lc rgb '#000000' lw 2
plot 'maps/fig7c-authors-damage-46us.png' binary filetype=png flipy dx=0.1246882793 dy=0.1246882793 origin=(-50,-20) with rgbimage notitle, NaN with points palette notitle

# fig9a-authors: Fig. 9a: the authors' code's set, t = 46 µs
set title 'fig9a-authors: Fig. 9a: the authors'' code''s set, t = 46 µs'
set xrange [-50.06234414:50.06234414]
set yrange [-20.06234414:20.0872818]
set palette defined (0 '#fcfdbf', 0.25 '#fe9f6d', 0.5 '#de4968', 0.75 '#8c2981', 1 '#3b0f70')
unset logscale cb
set format cb '%g'
set cbrange [0:1]
set cblabel 'damage D'
unset colorbox
unset arrow
set arrow 1 from -50.06234414,0 to 0,0 nohead front lc rgb '#000000' lw 2
plot 'maps/fig9a-authors-damage-46us.png' binary filetype=png flipy dx=0.1246882793 dy=0.1246882793 origin=(-50,-20) with rgbimage notitle, NaN with points palette notitle

# fig9b-authors: Fig. 9b: the authors' code's set, t = 38 µs
set title 'fig9b-authors: Fig. 9b: the authors'' code''s set, t = 38 µs'
set xrange [-50.06234414:50.06234414]
set yrange [-20.06234414:20.0872818]
set palette defined (0 '#fcfdbf', 0.25 '#fe9f6d', 0.5 '#de4968', 0.75 '#8c2981', 1 '#3b0f70')
unset logscale cb
set format cb '%g'
set cbrange [0:1]
set cblabel 'damage D'
set colorbox
unset arrow
set arrow 1 from -50.06234414,0 to 0,0 nohead front lc rgb '#000000' lw 2
plot 'maps/fig9b-authors-damage-38us.png' binary filetype=png flipy dx=0.1246882793 dy=0.1246882793 origin=(-50,-20) with rgbimage notitle, NaN with points palette notitle

# fig9c-authors: Fig. 9c: the authors' code's set, t = 36 µs
set title 'fig9c-authors: Fig. 9c: the authors'' code''s set, t = 36 µs'
set xrange [-50.06234414:50.06234414]
set yrange [-20.06234414:20.0872818]
set palette defined (0 '#fcfdbf', 0.25 '#fe9f6d', 0.5 '#de4968', 0.75 '#8c2981', 1 '#3b0f70')
unset logscale cb
set format cb '%g'
set cbrange [0:1]
set cblabel 'damage D'
unset colorbox
unset arrow
set arrow 1 from -50.06234414,0 to 0,0 nohead front lc rgb '#000000' lw 2
plot 'maps/fig9c-authors-damage-36us.png' binary filetype=png flipy dx=0.1246882793 dy=0.1246882793 origin=(-50,-20) with rgbimage notitle, NaN with points palette notitle

# fig9d-authors: Fig. 9d: the authors' code's set, t = 36 µs
set title 'fig9d-authors: Fig. 9d: the authors'' code''s set, t = 36 µs'
set xrange [-50.06234414:50.06234414]
set yrange [-20.06234414:20.0872818]
set palette defined (0 '#fcfdbf', 0.25 '#fe9f6d', 0.5 '#de4968', 0.75 '#8c2981', 1 '#3b0f70')
unset logscale cb
set format cb '%g'
set cbrange [0:1]
set cblabel 'damage D'
set colorbox
unset arrow
set arrow 1 from -50.06234414,0 to 0,0 nohead front lc rgb '#000000' lw 2
plot 'maps/fig9d-authors-damage-36us.png' binary filetype=png flipy dx=0.1246882793 dy=0.1246882793 origin=(-50,-20) with rgbimage notitle, NaN with points palette notitle
unset multiplot
