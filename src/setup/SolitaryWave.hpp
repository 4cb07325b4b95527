#pragma once
// A solitary wave as the initial condition of a case (system/particleSetupDict):
//
//   initialCondition
//   {
//       type            solitaryWave;
//       depth           0.21;    // d, still-water depth over the flat bed [m]
//       height          0.0588;  // H, crest height above still water [m]
//       crest           -5.17;   // x0, the crest's x at t = 0 [m]
//       stillWaterLevel 0;       // y of the still-water surface (default 0)
//   }
//
// The first-order (Boussinesq) solitary wave travelling towards +x:
//   eta(x) = H sech^2(k (x - x0)),   k = sqrt(3 H / (4 d^3)),
//   c      = sqrt(g (d + H)),
//   u(x)   = c eta / (d + eta)                 (uniform over the depth),
//   w(x,z) = u dz_b/dx - (z - z_b(x)) du/dx    (continuity, w = u dz_b/dx at the bed),
// z = y - stillWaterLevel, z_b(x) the bed (the bottom of the fluid regions):
// on the flat bed z_b = -d and w = -(z + d) du/dx; over a slope the same
// depth-integrated continuity from the local bed.  The pressure is
// hydrostatic under the wave, p = rho |g| (eta(x) - z).
//
// The fluid is the still water of the fluid regions (their top at the
// still-water level) plus the lattice points between the still-water level
// and eta(x) over it.  Its volume above still water is the integral of eta,
// 2 H / k = 4 sqrt(H d^3 / 3) over the whole line.
//
// Geometry checks (FatalError naming the file, the line and the keyword):
//  * the crest must stand on the flat bed, depth d within 1%;
//  * the beach toe (where the bed first rises above -d landward of the
//    crest, found by root finding) must be at least half a wavelength
//    L/2 = arccosh(sqrt(20))/k from the crest: eta(toe) <= H/20 (Synolakis'
//    starting condition; 1% tolerance on that value);
//  * the wave's 1% tail seaward, x0 - arccosh(10)/k, must lie inside the
//    fluid (not beyond the seaward wall or the domain).
#include "setup/ParticleSetupSpec.hpp"

#include <string>
#include <utility>
#include <vector>

namespace isph
{

class ParticleSet;

class SolitaryWave
{
public:
    // gravity: the magnitude |g|.
    SolitaryWave(const SolitaryWaveSpec& spec, double gravity);

    double k() const { return k_; }
    double celerity() const { return c_; }
    // L = (2/k) arccosh(sqrt(20)): eta = H/20 at x0 +- L/2.
    double wavelength() const;
    // Half-width where eta = fraction H: arccosh(1/sqrt(fraction))/k.
    double halfWidthAt(double fraction) const;

    double eta(double x) const;
    double detadx(double x) const;
    double u(double x) const;
    double dudx(double x) const;
    // Vertical velocity at height y over a bed at yBed with slope dyBed/dx.
    double w(double x, double y, double yBed, double bedSlope) const;
    // Hydrostatic pressure at (x, y); 0 above the surface.
    double pressure(double x, double y, double rho) const;
    // The integral of eta over [a, b] (H/k (tanh k(b-x0) - tanh k(a-x0))).
    double volume(double a, double b) const;

    const SolitaryWaveSpec& spec() const { return spec_; }

private:
    SolitaryWaveSpec spec_;
    double g_;
    double k_;
    double c_;
};

// The still-water depth at x: still-water level minus the lowest point of
// the fluid regions on the vertical line at x, 0 where no fluid region
// reaches the still-water level there.
double stillWaterDepth(const ParticleSetupSpec& spec, double x);

// The bed under still water at x (stillWaterLevel - depth) and its slope,
// by a central difference of dx.
std::pair<double, double> bedAt(const ParticleSetupSpec& spec, double x);

// Where the bed first leaves the depth d landward of the crest (the beach
// toe), by Brent's method; +infinity if the fluid never gets shallower.
double beachToe(const ParticleSetupSpec& spec);

// Throws FatalError when the wave does not fit the geometry (see above).
void checkSolitaryWave(const ParticleSetupSpec& spec);

// Lattice cells (j, i) (points ((i+1/2) dx, (j+1/2) dx), moved by
// latticeShift when the lattice is fitted to the bed) between the
// still-water level and the surface, over still water.
std::vector<std::pair<long, long>> solitaryWaveLattice(const ParticleSetupSpec& spec);

// Velocity and pressure of the fluid particles from the wave; wall and
// dummy particles keep the column-wise hydrostatic pressure they have.
void initialiseSolitaryWave(ParticleSet& particles, const ParticleSetupSpec& spec);

} // namespace isph
