# Asynchronous DP-MSR over a 3-robust graph
# Drawn from the exact trajectory in fig-asyncposrobust.dat (t = kT, then x-hat_i[k] per agent).
set terminal pngcairo size 780,440 font ',11'
set output 'fig-asyncposrobust.png'
set title "Asynchronous DP-MSR over a 3-robust graph" noenhanced
set xlabel 'time t = kT'
set ylabel 'position'
set key outside bottom center horizontal noenhanced
set yrange [0.388180:10.8815]
set grid
set arrow 1 from graph 0, first 0.8651500000 to graph 1, first 0.8651500000 nohead dt 3 lc rgb 'gray40'
set arrow 2 from graph 0, first 10.40455000 to graph 1, first 10.40455000 nohead dt 3 lc rgb 'gray40'
set label 1 'S_tau' at graph 0.99, first 10.40455000 right offset 0,0.7 tc rgb 'gray40' noenhanced
plot 'fig-asyncposrobust.dat' using 1:2 with lines lw 2 dt 1 title 'agent 1', \
     'fig-asyncposrobust.dat' using 1:3 with lines lw 2 dt 1 title 'agent 2', \
     'fig-asyncposrobust.dat' using 1:4 with lines lw 2 dt 1 title 'agent 3', \
     'fig-asyncposrobust.dat' using 1:5 with lines lw 1 dt 2 title 'agent 4 (malicious)', \
     'fig-asyncposrobust.dat' using 1:6 with lines lw 2 dt 1 title 'agent 5'
set terminal svg size 780,440 font 'sans,11'
set output 'fig-asyncposrobust.svg'
replot
