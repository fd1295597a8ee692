# The hold-up regimes (cases/holdUp/regimeMap.sh's table): each (D/d, U0),
# (feed rate, U0) and (mu_r, U0) point of the sweeps classed against U0 = 0
# of its sweep, against U0 over the terminal velocity of a fine alone
#   gnuplot -e "table='regimeMap.dat'; out='regimeMap.png'" regimeMap.gp
set terminal pngcairo size 2000,560 font ",11"
set output out
set multiplot layout 1,3
set grid
set key below horizontal Left reverse width 2 maxrows 1
set xlabel 'U_0 / U_t (U_t: terminal velocity of a fine alone)'
set xrange [-0.03:*]
set offsets 0, 0.03, 0, 0
reg(r, y) = (column(7) == r ? y : 1/0)
# the rolling friction of the sweep (column 28, m): the first two panels at
# the case's mu_r = 0.001 D = 1e-5 m
base(y) = (abs($28 - 1e-5) < 1e-9 ? y : 1/0)
set ylabel 'size ratio D/d'
set yrange [8:22]
set ytics (10, 14, 20)
set title 'Regimes against U_0/U_t and D/d (feed 100 per second)'
plot table u 6:(abs($3 - 100) < 1e-6 ? base(reg(0, $1)) : 1/0) w p pt 6 ps 2.5 lw 2 lc rgb '#1a9850' t 'free percolation', \
     '' u 6:(abs($3 - 100) < 1e-6 ? base(reg(1, $1)) : 1/0) w p pt 9 ps 2.5 lc rgb '#91bfdb' t 'slowed', \
     '' u 6:(abs($3 - 100) < 1e-6 ? base(reg(2, $1)) : 1/0) w p pt 5 ps 2.5 lc rgb '#d73027' t 'loading', \
     '' u 6:(abs($3 - 100) < 1e-6 ? base(reg(3, $1)) : 1/0) w p pt 3 ps 3 lw 3 lc rgb '#4d4d4d' t 'carried over: fines above the bed >= 2 x'
set ylabel 'feed rate [fines per second]'
set logscale y 2
set yrange [35:280]
set ytics (50, 100, 200)
set title 'Regimes against U_0/U_t and the feed rate (D/d = 14)'
plot table u 6:(abs($1 - 14) < 0.1 ? base(reg(0, $3)) : 1/0) w p pt 6 ps 2.5 lw 2 lc rgb '#1a9850' t 'free percolation', \
     '' u 6:(abs($1 - 14) < 0.1 ? base(reg(1, $3)) : 1/0) w p pt 9 ps 2.5 lc rgb '#91bfdb' t 'slowed', \
     '' u 6:(abs($1 - 14) < 0.1 ? base(reg(2, $3)) : 1/0) w p pt 5 ps 2.5 lc rgb '#d73027' t 'loading', \
     '' u 6:(abs($1 - 14) < 0.1 ? base(reg(3, $3)) : 1/0) w p pt 3 ps 3 lw 3 lc rgb '#4d4d4d' t 'carried over: fines above the bed >= 2 x'
unset logscale y
set ylabel 'rolling friction mu_r / D'
set logscale y 10
set yrange [0.0006:0.009]
set ytics (0.001, 0.005)
set title 'Regimes against U_0/U_t and mu_r (D/d = 14, feed 100 per second)'
mr(r) = (abs($1 - 14) < 0.1 && abs($3 - 100) < 1e-6 ? reg(r, $28 / 0.01) : 1/0)
plot table u 6:(mr(0)) w p pt 6 ps 2.5 lw 2 lc rgb '#1a9850' t 'free percolation', \
     '' u 6:(mr(1)) w p pt 9 ps 2.5 lc rgb '#91bfdb' t 'slowed', \
     '' u 6:(mr(2)) w p pt 5 ps 2.5 lc rgb '#d73027' t 'loading', \
     '' u 6:(mr(3)) w p pt 3 ps 3 lw 3 lc rgb '#4d4d4d' t 'carried over: fines above the bed >= 2 x'
unset multiplot
