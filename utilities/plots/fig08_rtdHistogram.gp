# Fig 8: residence-time distributions (probability density of the released
# fines' exit times), one row of panels per point (small multiples, the same
# axes in every row): (a) against t, (b) against t / t_mean; error bars
# +- sd over the replicates. Reads <dir>/<point>/rtdHistogram.dat and
# rtdHistogramNormalised.dat.
load system("dirname '".ARG0."'")."/common.gp"
n = words(points)
rowHeight = n > 1 ? 190 : 420
if (strstrt(GPVAL_TERMINALS, "pngcairo") > 0) {
    set terminal pngcairo enhanced size 900, 90 + rowHeight * n font "Sans,10" linewidth 1.5
} else {
    set terminal png enhanced size 900, 90 + rowHeight * n font "Sans,10"
}
set output file(png, "fig08_rtdHistogram.png")
# common ranges over the points
xMaxA = 0; yMaxA = 0; xMaxB = 0; yMaxB = 0
do for [i=1:n] {
    stats file(file(dir, word(points, i)), "rtdHistogram.dat") using 4:($7 + sd(8)) nooutput
    xMaxA = STATS_max_x > xMaxA ? STATS_max_x : xMaxA
    yMaxA = STATS_max_y > yMaxA ? STATS_max_y : yMaxA
    stats file(file(dir, word(points, i)), "rtdHistogramNormalised.dat") using 3:($4 + sd(5)) nooutput
    xMaxB = STATS_max_x > xMaxB ? STATS_max_x : xMaxB
    yMaxB = STATS_max_y > yMaxB ? STATS_max_y : yMaxB
}
set multiplot layout n,2 title "Residence-time distributions (Fig 8): (a) per released fine, (b) per fine that left\n".bandNote
set key top right
do for [i=1:n] {
    p = word(points, i)
    set xrange [0:xMaxA * 1.05]
    set yrange [0:yMaxA * 1.05]
    set xlabel (i == n ? "t / (2D/g)^{1/2}" : "")
    set ylabel "density per unit t*"
    set title "(a) ".pointTitle(p) noenhanced
    plot file(file(dir, p), "rtdHistogram.dat") using 4:7:(sd(8)) with yerrorbars pt 0 lc i notitle, \
         file(file(dir, p), "rtdHistogram.dat") using 4:7 with histeps lc i lw 2 notitle
    set xrange [0:xMaxB * 1.05]
    set yrange [0:yMaxB * 1.05]
    set xlabel (i == n ? "t / t_{mean}" : "")
    set ylabel "density per unit t / t_{mean}"
    set title "(b) ".pointTitle(p) noenhanced
    plot file(file(dir, p), "rtdHistogramNormalised.dat") using 3:4:(sd(5)) with yerrorbars pt 0 lc i notitle, \
         file(file(dir, p), "rtdHistogramNormalised.dat") using 3:4 with histeps lc i lw 2 notitle
}
unset multiplot
