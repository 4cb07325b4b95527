# The force of the water on the downstream wall against t sqrt(g/H), from
# the run's forces function object (postProcessing/downstreamWallForce/0/
# force.dat, written every step): the normal (x) force, total and pressure
# part, and the force along the wall (y), total and viscous part, in
# rho g H^2 W (N over rho g H^2 times the tank's width W = 0.15 m, so that
# the curves compare with the 2D tutorial's per unit width; rho and H of
# the case, 998 kg/m^3 and 0.3 m).  A restart's rows (under its own start
# time) are not drawn.
#   gnuplot -e "term='pngcairo'; label='H/dx = 20'" plot/wallForce.gp
if (!exists("term")) term = "png"
if (!exists("label")) label = "isphFoam"
rho = 998.0
g = 9.81
H = 0.3
W = 0.15
T = sqrt(H / g)
F = rho * g * H * H * W
file = "postProcessing/downstreamWallForce/0/force.dat"
set terminal term size 900,800
set output "postProcessing/wallForce.png"
set multiplot layout 2,1
set xrange [0:7]
set xlabel "t (g/H)^{1/2}"
set ylabel "F / (rho g H^2 W)"
set key top left
# Columns: time, total_x, total_y, total_z, pressure_x, pressure_y,
# pressure_z, viscous_x, viscous_y, viscous_z.
set title sprintf("Downstream wall, normal force (x), over the tank's width: %s", label)
plot file using ($1 / T):($2 / F) with lines lw 1 title "total", \
     file using ($1 / T):($5 / F) with lines lw 1 dt 2 title "pressure"
set title "Along the wall (y): the viscous (shear) force, and the total"
plot file using ($1 / T):($3 / F) with lines lw 1 title "total", \
     file using ($1 / T):($9 / F) with lines lw 1 title "viscous"
unset multiplot
