# The distribution of the residence times (feed to exit) of the fines that
# passed, per U0, the runs of each U0 pooled (residenceByParticle.dat of
# every run; after ./Allrun): a histogram of bins of 0.1 s as a fraction of
# the fines that passed, per second
#   gnuplot -e "dirs='U0 U2.0'; out='residence.png'" residence.gp
set terminal pngcairo size 800,480 font ",11"
set output out
set grid
set key top right
set xlabel 'residence time, feed to sieve [s]'
set ylabel 'fraction of the fines passed, per s'
set xrange [0:5]
set yrange [0:*]
w = 0.1
bin(t) = w*(floor(t/w) + 0.5)
files(d) = system('ls '.d.'/run*/postProcessing/holdUp/0/residenceByParticle.dat | tr "\n" " "')
count(d) = real(system('cat '.files(d).' | grep -vc "^#"'))
cat(d) = '< cat '.files(d)
plot for [d in dirs] cat(d) u (bin($4)):(1.0/(w*count(d))) smooth frequency w steps lw 2 t d.sprintf(' (%d fines)', count(d))
