# The run-up law: maximum run-up R/d against wave height H/d on the 1:19.85
# beach, Synolakis' laboratory table against the simulated heights, with the
# non-breaking law R/d = 2.831 sqrt(cot beta) (H/d)^(5/4) for reference.
# Called by tests/studies/runupLaw as
#   gnuplot -e "term='pngcairo'; lab='<csv>'; sim='<dat>'; out='<png>'; cotBeta=19.85" plot/runupLaw.gp
# lab: H_over_d,R_over_d,d_cm (a header line); sim: H/d R/d_sim R/d_lab ... (# comments).
if (!exists("term")) term = 'pngcairo'
if (!exists("cotBeta")) cotBeta = 19.85
if (term eq 'pngcairo') {
    set terminal pngcairo size 1100,800 font 'Sans,12'
} else {
    set terminal png size 1100,800
}
set output out
# Log-log, as Synolakis draws it: the law is a straight line, and the table
# spans H/d = 0.005-0.63.
set logscale xy
set xrange [0.004:1]
set yrange [0.01:2]
set xlabel 'H/d'
set ylabel 'R/d'
set grid lc rgb '#dddddd'
set key top left
set title sprintf('Maximum run-up of solitary waves on a 1:%g beach: ISPH at dx = d/20 against Synolakis (1987)', cotBeta)
law(x) = 2.831 * sqrt(cotBeta) * x**1.25
set datafile separator ','
set table $lab
plot lab using 1:2 with table
unset table
set datafile separator whitespace
# The law is for waves that do not break; the simulated heights are large
# waves (the tutorial's 0.28 breaks as a plunger): a reference only.
plot law(x) with lines lw 2 lc rgb '#555555' \
         title 'R/d = 2.831 (cot {/Symbol b})^{1/2} (H/d)^{5/4}, non-breaking law', \
     $lab using 1:2 with points pt 6 ps 1.2 lc rgb 'black' title 'Synolakis (1987), laboratory', \
     sim using 1:3 with points pt 4 ps 1.6 lw 2 lc rgb '#d62728' title 'laboratory mean within ±0.01 of H/d', \
     sim using 1:2 with points pt 7 ps 1.6 lc rgb '#1f77b4' title 'ISPH, dx = d/20 (tutorial schemes)'
