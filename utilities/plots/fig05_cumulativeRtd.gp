# Fig 5: cumulative residence-time distribution (a) against t, (b) against
# t / t_mean, one curve per point (e.g. a bed-height sweep); band: +- sd.
# (a) is the fraction of the exited fines; with -e "released=1" the fraction
# of all released fines (shows those held in the bed).
load system("dirname '".ARG0."'")."/common.gp"
c = (exists("released") && released) ? 5 : 3
set output file(png, "fig05_cumulativeRtd.png")
set multiplot layout 1,2 title "Cumulative residence-time distributions (Fig 5)\n".bandNote
set key bottom right
set yrange [0:1.05]
set xlabel "t / (2D/g)^{1/2}"
set ylabel (c == 5 ? "cumulative fraction of the released particles" : "cumulative fraction of the exited particles")
set title "(a)"
plot for [i=1:words(points)] file(file(dir, word(points, i)), "rtdCumulative.dat") \
         using 2:(column(c) - sd(c + 1)):(column(c) + sd(c + 1)) with filledcurves lc i notitle, \
     for [i=1:words(points)] file(file(dir, word(points, i)), "rtdCumulative.dat") \
         using 2:c with lines lc i title pointTitle(word(points, i))
set ylabel "cumulative fraction of the exited particles"
set xlabel "t / t_{mean}"
set title "(b)"
plot for [i=1:words(points)] file(file(dir, word(points, i)), "rtdCumulativeNormalised.dat") \
         using 1:($2 - sd(3)):($2 + sd(3)) with filledcurves lc i notitle, \
     for [i=1:words(points)] file(file(dir, word(points, i)), "rtdCumulativeNormalised.dat") \
         using 1:2 with lines lc i title pointTitle(word(points, i))
unset multiplot
