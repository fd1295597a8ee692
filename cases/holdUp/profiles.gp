# The hold-up profiles of Allrun's sweep per U0 (after ./profiles.sh U0DIR...:
# U0DIR/heightProfile.mean.dat and radialProfile.mean.dat, the means over the
# replicates of the last second with their 95 % intervals):
#   gnuplot -e "dirs='U0 U2.0'; out='profiles.png'" profiles.gp
set terminal pngcairo size 1200,480 font ",11"
set output out
set multiplot layout 1,2
set grid
set key top right
set title 'Along the height (slabs over the section)'
set xlabel 'hold-up [kg per m^3 of slab]'
set ylabel 'z [m]'
set yrange [0:0.08]     # the bed of the case, 8 D
set xrange [0:*]
h(d) = d.'/heightProfile.mean.dat'
plot for [d in dirs] h(d) u 3:(($1+$2)/2):($3-$4):($3+$4) w xerrorlines lw 1.5 pt 7 t d.', at rest', \
     for [d in dirs] h(d) u 5:(($1+$2)/2):($5-$6):($5+$6) w xerrorlines lw 1.5 pt 6 dt 2 t d.', moving'
set title 'Along the radius (annuli over the bed)'
set xlabel 'r [m]'
set ylabel 'hold-up [kg per m^3 of annulus]'
set xrange [0:0.03]     # the column's radius, 3 D
set yrange [0:*]
set key top left
r(d) = d.'/radialProfile.mean.dat'
plot for [d in dirs] r(d) u (($1+$2)/2):3:($3-$4):($3+$4) w yerrorlines lw 1.5 pt 7 t d.', at rest', \
     for [d in dirs] r(d) u (($1+$2)/2):5:($5-$6):($5+$6) w yerrorlines lw 1.5 pt 6 dt 2 t d.', moving'
unset multiplot
