# p/(rho g H) against t sqrt(g/H) at the three sensors, the run's probes
# (postProcessing/wallPressure.dat, written by validation/wallPressure.py
# --csv) against Lobovsky et al. (2014) (validation/lobovsky2014_P*.csv).
#   gnuplot -e "term='pngcairo'; label='H/dx = 40'" plot/wallPressure.gp
if (!exists("term")) term = "png"
if (!exists("label")) label = "isphFoam"
set terminal term size 900,900
set output "postProcessing/wallPressure.png"
set multiplot layout 3,1
set xrange [0:7]
set xlabel "t (g/H)^{1/2}"
set ylabel "p / (rho g H)"
set key top left
do for [k = 1:3] {
    name = word("P1 P3 P4", k)
    height = word("3 30 80", k)
    set title sprintf("%s, %s mm above the bed", name, height)
    set yrange [-0.5:(k == 1 ? 3.5 : 2)]
    plot "postProcessing/wallPressure.dat" using 1:(column(k + 1)) with lines lw 1 title label, \
         sprintf("< tr ',' ' ' < validation/lobovsky2014_%s.csv", name) using 1:2 every ::1 \
         with linespoints pt 7 ps 0.4 lw 2 title "Lobovsky et al. 2014"
}
unset multiplot
