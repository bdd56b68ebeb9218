# Synchronous DP-MSR over a (2,2)-robust graph
# Drawn from the exact trajectory in fig-syncposrobust.dat (t = kT, then x-hat_i[k] per agent).
set terminal pngcairo size 780,440 font ',11'
set output 'fig-syncposrobust.png'
set title "Synchronous DP-MSR over a (2,2)-robust graph" noenhanced
set xlabel 'time t = kT'
set ylabel 'position'
set key outside bottom center horizontal noenhanced
set yrange [-0.299555:10.4905]
set grid
set arrow 1 from graph 0, first 0.1909000000 to graph 1, first 0.1909000000 nohead dt 3 lc rgb 'gray40'
set arrow 2 from graph 0, first 8.539400000 to graph 1, first 8.539400000 nohead dt 3 lc rgb 'gray40'
set label 1 'S' at graph 0.99, first 8.539400000 right offset 0,0.7 tc rgb 'gray40' noenhanced
plot 'fig-syncposrobust.dat' using 1:2 with lines lw 1 dt 2 title 'agent 1 (malicious)', \
     'fig-syncposrobust.dat' using 1:3 with lines lw 2 dt 1 title 'agent 2', \
     'fig-syncposrobust.dat' using 1:4 with lines lw 2 dt 1 title 'agent 3', \
     'fig-syncposrobust.dat' using 1:5 with lines lw 2 dt 1 title 'agent 4', \
     'fig-syncposrobust.dat' using 1:6 with lines lw 2 dt 1 title 'agent 5'
set terminal svg size 780,440 font 'sans,11'
set output 'fig-syncposrobust.svg'
replot
