# Fig 12: percolation velocity against the upward force f_e / (m g) (force), from <dir>/sweep.dat
# (percolationStats --sweep ...). Several series, one series per folder:
#   gnuplot -e "dirs='outA outB'; png='plots'" fig12_sweepVelocity.gp
name = "fig12_sweepVelocity"
xlab = "upward force f_e / (m g)"
logx = 0
fits = 1
figtitle = "Percolation velocity against the upward force (Fig 12)"
load system("dirname '".ARG0."'")."/sweepVelocity.gp"
