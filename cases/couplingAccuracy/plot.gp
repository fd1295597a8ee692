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

#--- 1. the fixed bed: rows the bed depths 12 and 24 D, columns the two eps
set terminal pngcairo size 1400,1000 font ",11"
set output out.'/couplingAccuracy_bed.png'
set multiplot layout 2,2 title 'Fixed bed (D = 5 mm, frozen) against Ergun: mean +- sd over 3 packings; solid: divided void fraction (5), dashed: centre (1)'
set grid
set xlabel 'gas cell size h / D'
set xrange [0.8:4.2]
set key bottom left
sel(depth, div, u) = sprintf("< awk '!/^#/ && $1 == %d && $3 == %d && $4 == %s' %s", depth, div, u, bedSummary)
do for [depth in "12 24"] {
    d = depth + 0
    do for [c in "6 8"] {
        k = c + 0
        set ylabel (k == 6 ? 'error [%] against Ergun at the packing''s eps' : 'error [%] against Ergun at the mesh''s eps')
        set title sprintf('bed %d D deep: %s', d, (k == 6 ? 'the Ergun error (eps of the packing)' : 'against the run''s own slab eps'))
        plot sel(d, 5, '0.15') u 2:k:k + 1 w yerrorlines lw 2 lc 1 pt 7 t 'U0 0.15 m/s', \
             sel(d, 5, '0.6') u 2:k:k + 1 w yerrorlines lw 2 lc 2 pt 7 t '0.6 m/s', \
             sel(d, 5, '1.5') u 2:k:k + 1 w yerrorlines lw 2 lc 3 pt 7 t '1.5 m/s', \
             sel(d, 1, '0.15') u 2:k:k + 1 w yerrorlines lw 2 lc 1 dt 2 pt 4 notitle, \
             sel(d, 1, '0.6') u 2:k:k + 1 w yerrorlines lw 2 lc 2 dt 2 pt 4 notitle, \
             sel(d, 1, '1.5') u 2:k:k + 1 w yerrorlines lw 2 lc 3 dt 2 pt 4 notitle, \
             0 w l lc 'black' notitle
    }
}
unset multiplot

#--- 2. the column
# the reference points: the most frequent coupling (the first row) and the
# finest mesh (the row with the smallest cell size at couplingInterval 130)
ciRef = real(system(sprintf("awk '!/^#/ && $2 == \"4-3-16\" && $26 == 5 { print $1; exit }' %s", column)))
hRef = real(system(sprintf("awk '!/^#/ && $1 == 130 && $26 == 5 { if (m == \"\" || $3 < m) m = $3 } END { print m }' %s", column)))
# refMean(col, key) and the pooled sd of column col + 1 (root mean square of the sds)
refCi(c) = real(system(sprintf("awk '!/^#/ && $1 == %g && $2 == \"4-3-16\" && $26 == 5 { print $%d }' %s", ciRef, c, column)))
refH(c) = real(system(sprintf("awk '!/^#/ && $1 == 130 && $3 == %g && $26 == 5 { print $%d }' %s", hRef, c, column)))
pooled(c) = real(system(sprintf("awk '!/^#/ && $6 >= 2 { s += $%d^2; n++ } END { print sqrt(s / n) }' %s", c + 1, column)))
ciRows = sprintf("< awk '!/^#/ && $2 == \"4-3-16\" && $26 == 5' %s | sort -g -k1", column)
hRows = sprintf("< awk '!/^#/ && $1 == 130 && $26 == 5' %s | sort -g -k3", column)
# the other points: the centre void fraction (divisions 1) and couplingInterval 650 on the coarse meshes
h1Rows = sprintf("< awk '!/^#/ && $1 == 130 && $26 == 1' %s | sort -g -k3", column)
h650Rows = sprintf("< awk '!/^#/ && $1 == 650 && $2 != \"4-3-16\"' %s | sort -g -k3", column)

set terminal pngcairo size 1800,800 font ",11"
set output out.'/couplingAccuracy_column.png'
set multiplot layout 2,5 title "Counter-current percolation (cases/counterCurrent, full column, U0 = 1.5 m/s): mean +- sd of 3 replicates; grey band: reference +- pooled replicate sd\ntop: against the coupling interval (1.6 D cells), reference 26; bottom: against the cell size (couplingInterval 130, filled), reference 1 D; squares: centre eps (divisions 1); open circles: couplingInterval 650"
set key off
set xlabel 'DEM steps per gas step (couplingInterval)'
set logscale x
set xrange [15:1000]
array cols[4] = [7, 9, 11, 13]
array names[4] = ['v_p [m/s]', 'D_{perp} [10^{-5} m^2/s]', 'D_{par} [10^{-5} m^2/s]', 'mean residence time [s]']
array scale[4] = [1, 1e-5, 1e-5, 1]
do for [i = 1:4] {
    c = cols[i]; f = scale[i]; m = refCi(c) / f; s = pooled(c) / f
    set title names[i]
    set ylabel names[i]
    plot '+' u 1:(m - s):(m + s) w filledcurves lc rgb '#dddddd' notitle, \
         m w l lc 'gray40' notitle, \
         ciRows u 1:(column(c) / f):(column(c + 1) / f) w yerrorlines lw 2 pt 7 lc 1 notitle
}
set title 'cost per run'
set ylabel 'CPU time [s] (wall: dashed)'
set yrange [0:*]
plot ciRows u 1:21:22 w yerrorlines lw 2 pt 7 lc 2 notitle, '' u 1:19 w lp dt 2 lc 2 notitle
set autoscale y
unset logscale x
set xlabel 'gas cell size (V/cells)^{1/3} / D'
set xrange [0.8:3.2]
do for [i = 1:4] {
    c = cols[i]; f = scale[i]; m = refH(c) / f; s = pooled(c) / f
    set title names[i]
    set ylabel names[i]
    plot '+' u 1:(m - s):(m + s) w filledcurves lc rgb '#dddddd' notitle, \
         m w l lc 'gray40' notitle, \
         hRows u 3:(column(c) / f):(column(c + 1) / f) w yerrorlines lw 2 pt 7 lc 3 notitle, \
         h1Rows u ($3 + 0.04):(column(c) / f):(column(c + 1) / f) w yerrorbars pt 4 ps 1.5 lc 4 notitle, \
         h650Rows u ($3 - 0.04):(column(c) / f):(column(c + 1) / f) w yerrorbars pt 6 ps 1.5 lc 7 notitle
}
set title 'cost per run'
set ylabel 'CPU time [s] (wall: dashed)'
set yrange [0:*]
plot hRows u 3:21:22 w yerrorlines lw 2 pt 7 lc 2 notitle, '' u 3:19 w lp dt 2 lc 2 notitle
unset multiplot
