# Fig 3: mean vertical velocity of the fines against time (band: +- one
# standard deviation over the replicates). Reads <dir>/<point>/meanVelocity.dat.
load system("dirname '".ARG0."'")."/common.gp"
set output file(png, "fig03_meanVelocity.png")
set title "Mean vertical velocity of the percolating particles (Fig 3)\n".bandNote
set xlabel "t / (2D/g)^{1/2}"
set ylabel "-<v_z> / (2gD)^{1/2}"
plot for [i=1:words(points)] file(file(dir, word(points, i)), "meanVelocity.dat") \
         using 2:(-$5 - sd(6)):(-$5 + sd(6)) with filledcurves lc i notitle, \
     for [i=1:words(points)] file(file(dir, word(points, i)), "meanVelocity.dat") \
         using 2:(-$5) with lines lc i title pointTitle(word(points, i))
