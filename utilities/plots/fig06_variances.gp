# Fig 6: (a) <(dr)^2> and (b) <(dz)^2> of the fines against time (Eqs. 3, 4),
# band +- sd over replicates, dashed: the least-squares lines 2 D t + c over
# the fit window (mean over the replicates).
load system("dirname '".ARG0."'")."/common.gp"
set output file(png, "fig06_variances.png")
set multiplot layout 1,2 title "Variances of the particle positions (Fig 6)\n".bandNote
set key top left
set xlabel "t / (2D/g)^{1/2}"
set ylabel "<({/Symbol D}r)^2> / D^2"
set title "(a)"
plot for [i=1:words(points)] file(file(dir, word(points, i)), "dispersion.dat") \
         using 2:($7 - sd(8)):($7 + sd(8)) with filledcurves lc i notitle, \
     for [i=1:words(points)] file(file(dir, word(points, i)), "dispersion.dat") \
         using 2:7 with lines lc i title pointTitle(word(points, i)), \
     for [i=1:words(points)] file(file(dir, word(points, i)), "dispersion.dat") \
         using 2:15 with lines dt 2 lw 2 lc rgb "black" title (i == 1 ? "fit 2 D_⊥ t + c" : "")
set ylabel "<({/Symbol D}z)^2> / D^2"
set title "(b)"
plot for [i=1:words(points)] file(file(dir, word(points, i)), "dispersion.dat") \
         using 2:($9 - sd(10)):($9 + sd(10)) with filledcurves lc i notitle, \
     for [i=1:words(points)] file(file(dir, word(points, i)), "dispersion.dat") \
         using 2:9 with lines lc i title pointTitle(word(points, i)), \
     for [i=1:words(points)] file(file(dir, word(points, i)), "dispersion.dat") \
         using 2:16 with lines dt 2 lw 2 lc rgb "black" title (i == 1 ? "fit 2 D_∥ t + c" : "")
unset multiplot
