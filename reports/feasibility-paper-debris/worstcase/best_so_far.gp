set terminal pngcairo size 1000,600 enhanced font 'DejaVu Sans,11'
set grid
set key bottom right
set output 'best_so_far.png'
set title 'feasibility-paper-debris-worstcase: worst case found so far' noenhanced
set xlabel 'evaluations (simulations)'
set ylabel 'objective: peak demanded |h_w|, or cap (2 - t_{cap}/T) for a runaway [N m s]'
plot 'best_so_far.dat' using 1:2 with steps lw 2 lc rgb '#d7191c' title 'NLopt search', \
     'best_so_far.dat' using 1:3 with steps lw 2 lc rgb '#2b83ba' title 'random sampling'
set output
