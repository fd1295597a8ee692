# Fig 7: percolation velocity against mu_r / D (muR), from <dir>/sweep.dat
# (percolationStats --sweep ...). Several series, one series per percolationStats folder, e.g. one per size ratio:
#   gnuplot -e "dirs='outA outB'; png='plots'" fig07_sweepVelocity.gp
name = "fig07_sweepVelocity"
xlab = "{/Symbol m}_r / D"
logx = 1
figtitle = "Percolation velocity against rolling friction (Fig 7)"
load system("dirname '".ARG0."'")."/sweepVelocity.gp"
