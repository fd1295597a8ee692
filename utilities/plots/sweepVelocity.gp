# Percolation velocity against a swept parameter (Figs 7, 10, 12), from
# <d>/sweep.dat of each folder d in dirs (one series each, titled by its
# label.txt): filled circles -slope of <z> over all released fines in the
# bed, open squares the same over the fines that left, open circles
# H / t_mean of the fines that left; error bars +- sd over the replicates.
# Set by the calling figNN.gp: name, xlab; optional logx = 1; fits = 1 adds
# the straight line and the reduced-gravity law v0 sqrt(1 - x) fitted to
# the first series' leavers (Fig 12, x = f_e / m g).
load system("dirname '".ARG0."'")."/common.gp"
set output file(png, name.".png")
set xlabel xlab
set ylabel "v_p / (2gD)^{1/2}"
set key top right
if (exists("logx") && logx) { set logscale x }
set offsets graph 0.05, graph 0.05, graph 0.05, graph 0.05
nRunsNote = system("awk '!/^#/ { print $2; exit }' '".file(word(dirs, 1), "sweep.dat")."' 2>/dev/null")
set title (exists("figtitle") ? figtitle : "Percolation velocity")."\nerror bars: mean +- sd of ".nRunsNote." replicates"
if (exists("fits") && fits) {
    f1 = file(word(dirs, 1), "sweep.dat")
    a = 0.3; b = -0.2; v0 = 0.3
    lin(x) = a + b * x
    root(x) = v0 * sqrt(1 - x)
    set fit quiet nolog
    fit lin(x) f1 using 1:23 via a, b
    fit root(x) f1 using 1:23 via v0
    plot for [i=1:words(dirs)] file(word(dirs, i), "sweep.dat") using 1:3:(sd(4)) \
             with yerrorlines pt 7 lc i title readText(file(word(dirs, i), "label.txt"))." (slope of <z>, all)", \
         for [i=1:words(dirs)] file(word(dirs, i), "sweep.dat") using 1:23:(sd(24)) \
             with yerrorbars pt 4 lc i title readText(file(word(dirs, i), "label.txt"))." (slope of <z>, leavers)", \
         for [i=1:words(dirs)] file(word(dirs, i), "sweep.dat") using 1:5:(sd(6)) \
             with yerrorbars pt 6 lc i title readText(file(word(dirs, i), "label.txt"))." (H / t_mean)", \
         [0:0.95] lin(x) with lines dt 2 lc rgb "#555555" title sprintf("leavers: straight line %.3f - %.3f x", a, -b), \
         [0:0.999] root(x) with lines dt 1 lw 1 lc rgb "#555555" title sprintf("leavers: %.3f sqrt(1 - x)", v0)
} else {
    plot for [i=1:words(dirs)] file(word(dirs, i), "sweep.dat") using 1:3:(sd(4)) \
             with yerrorlines pt 7 lc i title readText(file(word(dirs, i), "label.txt"))." (slope of <z>, all)", \
         for [i=1:words(dirs)] file(word(dirs, i), "sweep.dat") using 1:23:(sd(24)) \
             with yerrorbars pt 4 lc i title readText(file(word(dirs, i), "label.txt"))." (slope of <z>, leavers)", \
         for [i=1:words(dirs)] file(word(dirs, i), "sweep.dat") using 1:5:(sd(6)) \
             with yerrorbars pt 6 lc i title readText(file(word(dirs, i), "label.txt"))." (H / t_mean)"
}
