# Fig. 1: the surge front Z = x/a against Martin & Moyce's T = n t sqrt(g/a),
# n = sqrt(H/a) = sqrt(2), for the run and both of their series.
# Called by ../Allrun from the case folder as
#   gnuplot -e "term='pngcairo'" plot/leadingEdge.gp
# Reads postProcessing/sampleLeadingEdge/leadingEdge.dat (written with
# normalisation martinMoyce, system/sampleLeadingEdgeDict) and
# validation/martinMoyce1952_n2.csv; writes postProcessing/damBreakFront.png.
if (!exists("term")) term = 'pngcairo'
if (term eq 'pngcairo') {
    set terminal pngcairo size 1000,750 font 'Sans,12'
} else {
    set terminal png size 1000,750
}
set output 'postProcessing/damBreakFront.png'

set title "Dam break: surge front, column a = 1 m wide, H = 2a high (n^2 = H/a = 2)"
set xlabel 'T = n t (g/a)^{1/2},  n = (H/a)^{1/2} = 2^{1/2}   (Martin and Moyce normalisation)'
set ylabel 'Z = x/a  (surge front from the back wall)'
set key top left box opaque
set grid
set datafile separator ' ,'
set xrange [0:10]
set yrange [0:14]

ref = 'validation/martinMoyce1952_n2.csv'
sim = 'postProcessing/sampleLeadingEdge/leadingEdge.dat'
# For information: the run delayed by the best-fitting delay of the measurement
# (sampleLeadingEdge's leadingEdgeErrors.dat, "# with the best delay of the
# measurement, <dT> in T ..."); not drawn when the file has no such line.
delay = real(system("awk '/best delay of the measurement/ { print $9; exit }' postProcessing/sampleLeadingEdge/leadingEdgeErrors.dat 2>/dev/null") . "0")
shifted = (delay > 0) ? sprintf("sim using ($3 + %g):4 with lines lw 1.5 dt 2 lc rgb '#1f77b4' title 'isphFoam, shifted by the best-fitting delay dT = %.3f (for information)', ", delay, delay) : ""
eval "plot sim using 3:4 with lines lw 2.5 lc rgb '#1f77b4' title 'isphFoam, dx = '.dxLabel, ".shifted. \
     "ref using (column(1) == 1 ? column(2) : NaN):3 every ::1 with points pt 7 ps 1.4 lc rgb '#d62728' title 'Martin and Moyce (1952), a = 1.125 in', ". \
     "ref using (column(1) == 2 ? column(2) : NaN):3 every ::1 with points pt 5 ps 1.3 lc rgb '#2ca02c' title 'Martin and Moyce (1952), a = 2.25 in'"
