# Shared set-up of the percolation plots; loaded by the figNN.gp scripts.
# Variables (gnuplot -e "dir='out'; png='plots'"):
#   dir   output folder of percolationStats (default ".")
#   png   folder for the PNG files (default: dir)
#   dirs  for the sweep figures: several percolationStats folders, one
#         series each (default: dir)
set encoding utf8
if (!exists("dir")) dir = "."
if (!exists("png")) png = dir
if (!exists("dirs")) dirs = dir
if (strstrt(GPVAL_TERMINALS, "pngcairo") > 0) {
    set terminal pngcairo enhanced size 900,650 font "Sans,11" linewidth 1.5
} else {
    set terminal png enhanced size 900,650 font "Sans,11"
}
system("mkdir -p '".png."'")
file(d, f) = d."/".f
readText(f) = system("cat '".f."' 2>/dev/null")
points = readText(file(dir, "points.txt"))
# A standard deviation that is nan (one replicate) draws no error bar.
sd(c) = (column(c) == column(c)) ? column(c) : 0
set key top right noenhanced
# Colours that read on white (no yellow), the same order in every figure
set linetype 1 lc rgb "#0072b2" lw 1.5
set linetype 2 lc rgb "#d55e00" lw 1.5
set linetype 3 lc rgb "#009e73" lw 1.5
set linetype 4 lc rgb "#cc79a7" lw 1.5
set linetype 5 lc rgb "#000000" lw 1.5
set linetype 6 lc rgb "#8c564b" lw 1.5
set linetype 7 lc rgb "#56b4e9" lw 1.5
set linetype 8 lc rgb "#e69f00" lw 1.5
set linetype cycle 8
# The legend of a point with its unit: muR=0.01 -> mu_r = 0.01 D, Dd=14 ->
# D/d = 14, H=20 -> H = 20 D, force=0.6 -> f_e / mg = 0.6, mobile=1 ->
# packing mobile; all (the default case) -> default case
pName(p) = strstrt(p, "=") > 0 ? p[1:strstrt(p, "=") - 1] : p
pValue(p) = strstrt(p, "=") > 0 ? p[strstrt(p, "=") + 1:] : ""
pointTitle(p) = pName(p) eq "muR" ? "mu_r = ".pValue(p)." D" : \
                pName(p) eq "Dd" ? "D/d = ".pValue(p) : \
                pName(p) eq "H" ? "H = ".pValue(p)." D" : \
                pName(p) eq "force" ? "f_e / mg = ".pValue(p) : \
                pName(p) eq "mobile" ? (pValue(p) eq "1" ? "packing mobile" : "packing frozen") : \
                p eq "all" ? "default case" : p
# The replicates behind the bands and error bars (summary.dat, column nRuns)
nRuns = system("awk '!/^#/ { print $2; exit }' '".file(dir, "summary.dat")."' 2>/dev/null")
bandNote = (nRuns ne "" ? "band / bars: mean +- sd of ".nRuns." replicates" : "band / bars: mean +- sd of the replicates")
set grid lc rgb "#dddddd"
set style fill transparent solid 0.25 noborder
set datafile missing "nan"
