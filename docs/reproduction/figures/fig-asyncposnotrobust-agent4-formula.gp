# Asynchronous DP-MSR over Fig. 1, agent 4 the text's u_4 literally
# Drawn from the exact trajectory in fig-asyncposnotrobust-agent4-formula.dat (t = kT, then x-hat_i[k] per agent).
set terminal pngcairo size 780,440 font ',11'
set output 'fig-asyncposnotrobust-agent4-formula.png'
set title "Asynchronous DP-MSR over Fig. 1, agent 4 the text's u_4 literally" noenhanced
set xlabel 'time t = kT'
set ylabel 'position'
set key outside bottom center horizontal noenhanced
set yrange [-2007.11:107.310]
set grid
set arrow 1 from graph 0, first 0.8651500000 to graph 1, first 0.8651500000 nohead dt 3 lc rgb 'gray40'
set arrow 2 from graph 0, first 10.40455000 to graph 1, first 10.40455000 nohead dt 3 lc rgb 'gray40'
set label 1 'S_tau' at graph 0.99, first 10.40455000 right offset 0,0.7 tc rgb 'gray40' noenhanced
plot 'fig-asyncposnotrobust-agent4-formula.dat' using 1:2 with lines lw 2 dt 1 title 'agent 1', \
     'fig-asyncposnotrobust-agent4-formula.dat' using 1:3 with lines lw 2 dt 1 title 'agent 2', \
     'fig-asyncposnotrobust-agent4-formula.dat' using 1:4 with lines lw 2 dt 1 title 'agent 3', \
     'fig-asyncposnotrobust-agent4-formula.dat' using 1:5 with lines lw 1 dt 2 title 'agent 4 (malicious)', \
     'fig-asyncposnotrobust-agent4-formula.dat' using 1:6 with lines lw 2 dt 1 title 'agent 5'
set terminal svg size 780,440 font 'sans,11'
set output 'fig-asyncposnotrobust-agent4-formula.svg'
replot
