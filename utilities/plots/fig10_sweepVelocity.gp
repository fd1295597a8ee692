# Fig 10: percolation velocity against D / d (Dd), from <dir>/sweep.dat
# (percolationStats --sweep ...). Several series, one series per folder, e.g. one per mu_r as in the paper:
#   gnuplot -e "dirs='outA outB'; png='plots'" fig10_sweepVelocity.gp
name = "fig10_sweepVelocity"
xlab = "D / d"
logx = 0
figtitle = "Percolation velocity against size ratio (Fig 10)"
load system("dirname '".ARG0."'")."/sweepVelocity.gp"
