# Coupling accuracy (cases/couplingAccuracy, docs/couplingAccuracy.md).
#   gnuplot -e "bed='postProcessing/bed/table.dat'; column='postProcessing/column/U1.5/table.dat'; out='postProcessing'" plot.gp
# Writes out/couplingAccuracy_bed.png (the fixed bed against Ergun) and
# out/couplingAccuracy_column.png (the percolation statistics against the
# coupling interval and the gas cell size). In the column figure the grey
# band is the reference point's mean +- the replicate sd pooled over all
# points (the spread of one run): a point inside it differs from the
# reference by less than two runs of the same point do.
if (!exists("bed")) bed = 'postProcessing/bed/table.dat'
if (!exists("column")) column = 'postProcessing/column/U1.5/table.dat'
if (!exists("out")) out = 'postProcessing'
bedSummary = system('dirname '.bed).'/summary.dat'
set datafile missing 'nan'

#--- 1. the fixed bed
set terminal pngcairo size 1400,520 font ",11"
set output out.'/couplingAccuracy_bed.png'
set multiplot layout 1,2 title 'Fixed bed (D = 5 mm, 12 D deep, frozen) against Ergun: mean +- sd over 3 packings'
set grid
set xlabel 'gas cell size h / D'
set xrange [0.8:4.2]
set key bottom right
set ylabel 'Ergun error [%] (eps of the packing)'
set title 'pressure gradient in the bed vs Ergun at the packing''s eps'
sel(div, u) = sprintf("< awk '!/^#/ && $2 == %d && $3 == %s' %s", div, u, bedSummary)
plot sel(5, '0.15') u 1:5:6 w yerrorlines lw 2 lc 1 pt 7 t 'divided (5), U0 0.15 m/s', \
     sel(5, '0.6') u 1:5:6 w yerrorlines lw 2 lc 2 pt 7 t 'divided, 0.6 m/s', \
     sel(5, '1.5') u 1:5:6 w yerrorlines lw 2 lc 3 pt 7 t 'divided, 1.5 m/s', \
     sel(1, '0.15') u 1:5:6 w yerrorlines lw 2 lc 1 dt 2 pt 4 t 'centre (1), 0.15 m/s', \
     sel(1, '0.6') u 1:5:6 w yerrorlines lw 2 lc 2 dt 2 pt 4 t 'centre, 0.6 m/s', \
     sel(1, '1.5') u 1:5:6 w yerrorlines lw 2 lc 3 dt 2 pt 4 t 'centre, 1.5 m/s', \
     0 w l lc 'black' notitle
set ylabel 'error [%] (eps of the run''s own voidfraction)'
set title 'the same against Ergun at the slab''s mean eps on the mesh'
plot sel(5, '0.15') u 1:7:8 w yerrorlines lw 2 lc 1 pt 7 t 'divided (5), U0 0.15 m/s', \
     sel(5, '0.6') u 1:7:8 w yerrorlines lw 2 lc 2 pt 7 t 'divided, 0.6 m/s', \
     sel(5, '1.5') u 1:7:8 w yerrorlines lw 2 lc 3 pt 7 t 'divided, 1.5 m/s', \
     sel(1, '0.15') u 1:7:8 w yerrorlines lw 2 lc 1 dt 2 pt 4 t 'centre (1), 0.15 m/s', \
     sel(1, '0.6') u 1:7:8 w yerrorlines lw 2 lc 2 dt 2 pt 4 t 'centre, 0.6 m/s', \
     sel(1, '1.5') u 1:7:8 w yerrorlines lw 2 lc 3 dt 2 pt 4 t 'centre, 1.5 m/s', \
     0 w l lc 'black' notitle
unset multiplot

#--- 2. the column
# the reference points: the most frequent coupling (the first row) and the
# finest mesh (the row with the smallest cell size at couplingInterval 130)
ciRef = real(system(sprintf("awk '!/^#/ && $2 == \"4-3-16\" { print $1; exit }' %s", column)))
hRef = real(system(sprintf("awk '!/^#/ && $1 == 130 { if (m == \"\" || $3 < m) m = $3 } END { print m }' %s", column)))
# refMean(col, key) and the pooled sd of column col + 1 (root mean square of the sds)
refCi(c) = real(system(sprintf("awk '!/^#/ && $1 == %g && $2 == \"4-3-16\" { print $%d }' %s", ciRef, c, column)))
refH(c) = real(system(sprintf("awk '!/^#/ && $1 == 130 && $3 == %g { print $%d }' %s", hRef, c, column)))
pooled(c) = real(system(sprintf("awk '!/^#/ { s += $%d^2; n++ } END { print sqrt(s / n) }' %s", c + 1, column)))
ciRows = sprintf("< awk '!/^#/ && $2 == \"4-3-16\"' %s | sort -g -k1", column)
hRows = sprintf("< awk '!/^#/ && $1 == 130' %s | sort -g -k3", column)

set terminal pngcairo size 1800,800 font ",11"
set output out.'/couplingAccuracy_column.png'
set multiplot layout 2,5 title sprintf('Counter-current percolation (cases/counterCurrent, full column, U0 = 1.5 m/s): mean +- sd of 3 replicates; band: reference +- pooled replicate sd')
set key off
set xlabel 'DEM steps per gas step (couplingInterval)'
set logscale x
set xrange [15:1000]
array cols[4] = [7, 9, 11, 13]
array names[4] = ['v_p [m/s]', 'D_{perp} [m^2/s]', 'D_{par} [m^2/s]', 'mean residence time [s]']
do for [i = 1:4] {
    c = cols[i]; m = refCi(c); s = pooled(c)
    set title names[i]
    set ylabel names[i]
    plot '+' u 1:(m - s):(m + s) w filledcurves lc rgb '#dddddd' notitle, \
         m w l lc 'gray40' notitle, \
         ciRows u 1:c:c + 1 w yerrorlines lw 2 pt 7 lc 1 notitle
}
set title 'cost per run'
set ylabel 'CPU time [s] (wall: dashed)'
set yrange [0:*]
plot ciRows u 1:21:22 w yerrorlines lw 2 pt 7 lc 2 notitle, '' u 1:19 w lp dt 2 lc 2 notitle
set autoscale y
unset logscale x
set xlabel 'gas cell size (V/cells)^{1/3} / D (couplingInterval 130)'
set xrange [0.8:3.2]
do for [i = 1:4] {
    c = cols[i]; m = refH(c); s = pooled(c)
    set title names[i]
    set ylabel names[i]
    plot '+' u 1:(m - s):(m + s) w filledcurves lc rgb '#dddddd' notitle, \
         m w l lc 'gray40' notitle, \
         hRows u 3:c:c + 1 w yerrorlines lw 2 pt 7 lc 3 notitle
}
set title 'cost per run'
set ylabel 'CPU time [s] (wall: dashed)'
set yrange [0:*]
plot hRows u 3:21:22 w yerrorlines lw 2 pt 7 lc 2 notitle, '' u 3:19 w lp dt 2 lc 2 notitle
unset multiplot
