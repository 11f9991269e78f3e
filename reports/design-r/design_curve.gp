set terminal pngcairo size 1000,600 enhanced font 'DejaVu Sans,11'
set grid
set logscale x
set key top right
set output 'design_curve.png'
set title 'design-r: worst-case peak wheel momentum against R_wheel' noenhanced
set xlabel 'R_wheel (R~)'
set ylabel 'worst-case peak demanded |h_w| [N m s]'
plot 'design_curve.dat' using 1:2 with linespoints lw 2 pt 7 lc rgb '#d7191c' title 'worst case', \
     '-' using 1:2 with points pt 9 ps 2 lc rgb 'black' title 'R*'
30 10
e
set output
