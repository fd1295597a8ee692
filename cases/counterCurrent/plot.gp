# Counter-current study against U0: percolation velocity, dispersion and the
# fraction of fines that left, resolved gas against the constant force of the
# same mean (f_e). Input: postProcessing/counterCurrent/table.dat (Allrun).
#   gnuplot -e "table='postProcessing/counterCurrent/table.dat'; out='postProcessing/counterCurrent'" plot.gp
if (!exists("table")) table = 'postProcessing/counterCurrent/table.dat'
if (!exists("out")) out = 'postProcessing/counterCurrent'
set terminal pngcairo size 1500,450 font ",11"
set output out.'/counterCurrent.png'
set multiplot layout 1,3
set grid
set key top right
set xlabel 'superficial gas velocity U0 [m/s]'
# 'nan' (no sd of one replicate) is read as NaN: error bars of 0 then
set title 'percolation velocity (slope of <z>)'
set ylabel 'v_p [m/s]'
plot table u 1:4:($5 == $5 ? $5 : 0) w yerrorlines lw 2 t 'resolved gas', \
     '' u 1:6:($7 == $7 ? $7 : 0) w yerrorlines lw 2 dt 2 t 'constant force, same mean f_e'
set title 'dispersion coefficients'
set ylabel 'D [m^2/s]'
set logscale y
plot table u 1:8 w lp lw 2 t 'D_{perp}, gas', '' u 1:9 w lp lw 2 dt 2 t 'D_{perp}, force', \
     '' u 1:10 w lp lw 2 t 'D_{par}, gas', '' u 1:11 w lp lw 2 dt 2 t 'D_{par}, force'
unset logscale y
set title 'fines that left the bed; f_e of the gas'
set ylabel 'fraction'
set yrange [0:1.05]
plot table u 1:12 w lp lw 2 t 'left, gas', '' u 1:13 w lp lw 2 dt 2 t 'left, force', \
     '' u 1:2:($3 == $3 ? $3 : 0) w yerrorlines lw 2 t 'f_e = mean gas force / weight'
unset multiplot
