# Dispersion coefficients against a swept parameter (Figs 9, 11, 13): (a)
# D_perp, (b) D_par from <d>/sweep.dat of each folder d in dirs: filled
# circles over all released fines in the bed, open squares over the fines
# that left; error bars +- sd over the replicates. Set by the calling
# figNN.gp: name, xlab; optional logx = 1.
load system("dirname '".ARG0."'")."/common.gp"
set output file(png, name.".png")
nRunsNote = system("awk '!/^#/ { print $2; exit }' '".file(word(dirs, 1), "sweep.dat")."' 2>/dev/null")
set multiplot layout 1,2 title (exists("figtitle") ? figtitle : "Dispersion coefficients")."\nerror bars: mean +- sd of ".nRunsNote." replicates"
set xlabel xlab
if (exists("logx") && logx) { set logscale x }
set offsets graph 0.05, graph 0.05, graph 0.05, graph 0.05
set key top left
set title "(a) transverse"
set ylabel "D_⊥ / (D^2 / (2D/g)^{1/2})"
plot for [i=1:words(dirs)] file(word(dirs, i), "sweep.dat") using 1:7:(sd(8)) \
         with yerrorlines pt 7 lc i title readText(file(word(dirs, i), "label.txt"))." (all)", \
     for [i=1:words(dirs)] file(word(dirs, i), "sweep.dat") using 1:25:(sd(26)) \
         with yerrorlines pt 4 dt 2 lc i title readText(file(word(dirs, i), "label.txt"))." (leavers)"
set title "(b) longitudinal"
set ylabel "D_∥ / (D^2 / (2D/g)^{1/2})"
plot for [i=1:words(dirs)] file(word(dirs, i), "sweep.dat") using 1:9:(sd(10)) \
         with yerrorlines pt 7 lc i title readText(file(word(dirs, i), "label.txt"))." (all)", \
     for [i=1:words(dirs)] file(word(dirs, i), "sweep.dat") using 1:27:(sd(28)) \
         with yerrorlines pt 4 dt 2 lc i title readText(file(word(dirs, i), "label.txt"))." (leavers)"
unset multiplot
