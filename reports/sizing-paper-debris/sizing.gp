set terminal pngcairo size 1000,600 enhanced font 'DejaVu Sans,11'
set grid
set key top left
set output 'sizing.png'
set title 'sizing-paper-debris: required wheel momentum against the largest debris spin' noenhanced
set xlabel 'largest debris spin [deg/s]'
set ylabel 'H_{max} [N m s]'
plot 'sizing_table.dat' using 1:2 with linespoints lw 2 pt 7 lc rgb '#d7191c' title 'required (worst case)', \
     'sizing_table.dat' using 1:3 with linespoints lw 2 dt 2 pt 6 lc rgb 'black' title 'lower bound |I_C w_{DI}|'
set output
