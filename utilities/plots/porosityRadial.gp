# Porosity of the packing against the distance from the axis
# (docs/percolation.md), one curve per point, band +- sd over the replicates;
# reads <dir>/<point>/porosityRadial.dat.
load system("dirname '".ARG0."'")."/common.gp"
set output file(png, "porosityRadial.png")
set title "Radial porosity of the packed bed\n".bandNote
set xlabel "r / D"
set ylabel "porosity"
set yrange [0:1]
set key bottom left
plot for [i=1:words(points)] file(file(dir, word(points, i)), "porosityRadial.dat") \
         using 2:($3 - sd(4)):($3 + sd(4)) with filledcurves lc i notitle, \
     for [i=1:words(points)] file(file(dir, word(points, i)), "porosityRadial.dat") \
         using 2:3 with linespoints pt 7 ps 0.6 lc i title pointTitle(word(points, i))
