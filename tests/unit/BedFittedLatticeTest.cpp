// particleSetup's bedFittedLattice: the fluid lattice over a sloping wall
// (src/setup/ParticleGenerator.hpp, latticeShift).
#include "TwoDimensionalScene.hpp"
#include "dictionary/Dictionary.hpp"
#include "setup/ParticleGenerator.hpp"
#include "setup/ParticleSetupSpecReader.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

using namespace isph;

namespace
{
ParticleSetupSpec specFromText(const std::string& setupText)
{
    return readParticleSetupSpec(
        Dictionary::readString(setupText, "system/particleSetupDict"),
        Dictionary::readString("smoothingLengthRatio 1.3;", "system/sphSchemes"),
        Dictionary::readString("rho [1 -3 0 0 0 0 0] 1000;", "constant/physicalProperties"),
        Dictionary::readString("dimensions [0 1 -2 0 0 0 0]; value (0 -9.81 0);", "constant/g"));
}

// A beach of slope 1:20 rising from a flat bed at y = 0 (x < 1) to the right,
// still water up to y = 0.1 over both, at dx = 0.01: the slope's water is
// the triangle (1, 0) (3, 0.1) (1, 0.1).  The flat bed is on a lattice line.
const double dx = 0.01;
const double slope = 1.0 / 20;
std::string beach(bool fitted)
{
    return std::string(R"(
        spacing 0.01;
        domain { min (-0.1 -0.1 0); max (5.1 0.5 0); }
        dummyLayers auto;
        bedFittedLattice )") +
           (fitted ? "yes" : "no") + R"(;
        fluid { water { type polygon; points ((0 0) (1 0) (3 0.1) (0 0.1)); } }
        walls { bed { type polyline; points ((0 0.3) (0 0) (1 0) (5 0.2)); } }
    )";
}

double distanceAboveSlope(const Vector& r)
{
    return (r[1] - slope * (r[0] - 1)) / std::sqrt(1 + slope * slope);
}

double nearestOfType(const ParticleSet& p, std::size_t i, ParticleType type)
{
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t j = 0; j < p.size(); ++j)
    {
        if (j != i && p.type[j] == static_cast<std::uint8_t>(type))
        {
            best = std::min(best, (p.position[j] - p.position[i]).norm());
        }
    }
    return best;
}

// Over the wet slope away from its ends (1.1 < x < 2.7): for every wall
// particle the distance to its nearest fluid particle, and for every fluid
// particle of the first row (less than dx above the slope line) its height
// above the line, both over dx.
struct SlopeContact
{
    std::vector<double> wallToFluid;
    std::vector<double> firstRowHeight;
    std::vector<double> firstRowToWall;
};

SlopeContact slopeContact(const ParticleSet& p)
{
    SlopeContact c;
    for (std::size_t i = 0; i < p.size(); ++i)
    {
        const double x = p.position[i][0];
        if (!(x > 1.1 && x < 2.7))
        {
            continue;
        }
        if (p.type[i] == static_cast<std::uint8_t>(ParticleType::wall))
        {
            c.wallToFluid.push_back(nearestOfType(p, i, ParticleType::fluid) / dx);
        }
        else if (isFluid(p.type[i]) && distanceAboveSlope(p.position[i]) < dx)
        {
            c.firstRowHeight.push_back(distanceAboveSlope(p.position[i]) / dx);
            c.firstRowToWall.push_back(nearestOfType(p, i, ParticleType::wall) / dx);
        }
    }
    return c;
}

double largest(const std::vector<double>& v)
{
    return *std::max_element(v.begin(), v.end());
}
double smallest(const std::vector<double>& v)
{
    return *std::min_element(v.begin(), v.end());
}
} // namespace

TEST(BedFittedLattice, FluidMeetsTheSlopeAsItMeetsAFlatBed)
{
    ISPH_TWO_DIMENSIONAL_SCENE("the particle setup's geometry is two-dimensional");
    const ParticleSet p = generateParticles(specFromText(beach(true)));
    const SlopeContact c = slopeContact(p);
    // One wall particle per dx of slope, each facing a fluid particle about
    // dx away (over the flat bed: exactly dx).  Band [0.99, 1.15] dx: the
    // fluid columns are dx apart in x, the wall particles dx apart along the
    // slope, so the two rows slide against each other by up to dx/2 along it
    // (sqrt(1 + 0.5^2) / 2 + 1/2 = 1.06 dx at most) and the columns'
    // heights are rounded to the lattice by nothing more.
    ASSERT_GT(c.wallToFluid.size(), 150u);
    EXPECT_GE(smallest(c.wallToFluid), 0.99);
    EXPECT_LE(largest(c.wallToFluid), 1.15);
    // Every column's lowest point half a spacing above the slope line
    // ((dx/2) cos a), as over the flat bed, and a fluid particle in every
    // column.
    ASSERT_GT(c.firstRowHeight.size(), 150u);
    EXPECT_NEAR(smallest(c.firstRowHeight), 0.5, 0.01);
    EXPECT_NEAR(largest(c.firstRowHeight), 0.5, 0.01);
    EXPECT_GE(smallest(c.firstRowToWall), 0.99);
    EXPECT_LE(largest(c.firstRowToWall), 1.15);
    // The water's area over dx^2 in particles: 0.1 m over the flat metre,
    // the triangle 0.1 m^2 over the slope (each column of the slope's
    // triangle holds the whole spacings below y = 0.1: 1000 on average).
    const double fluid = static_cast<double>(p.count(ParticleType::fluid));
    EXPECT_NEAR(fluid, 1000.0 + 1000.0, 15.0);
}

TEST(BedFittedLattice, TheUnfittedLatticeLeavesAGapAlongTheSlope)
{
    ISPH_TWO_DIMENSIONAL_SCENE("the particle setup's geometry is two-dimensional");
    // The same beach without the option: the defect the option removes, so
    // that the bands above are known to tell the two apart.
    const ParticleSet p = generateParticles(specFromText(beach(false)));
    const SlopeContact c = slopeContact(p);
    EXPECT_GT(largest(c.wallToFluid), 1.5);
    EXPECT_LT(static_cast<double>(p.count(ParticleType::fluid)), 2000.0 - 60.0);
}

TEST(BedFittedLattice, AFlatBedOnTheLatticeLinesIsLeftAsItIs)
{
    ISPH_TWO_DIMENSIONAL_SCENE("the particle setup's geometry is two-dimensional");
    // A tank whose walls lie on the lattice's lines: the same particles with
    // and without the option.
    const std::string tank = R"(
        spacing 0.02;
        domain { min (-0.3 -0.3 0); max (1.3 1.5 0); }
        dummyLayers auto;
        fluid { water { type box; min (0 0 0); max (1 0.5 0); } }
        walls { tank { type polyline; points ((0 1) (0 0) (1 0) (1 1)); } }
    )";
    const ParticleSet plain = generateParticles(specFromText(tank));
    const ParticleSet fitted = generateParticles(specFromText(tank + "bedFittedLattice yes;"));
    ASSERT_EQ(plain.size(), fitted.size());
    for (std::size_t i = 0; i < plain.size(); ++i)
    {
        EXPECT_EQ(plain.type[i], fitted.type[i]);
        EXPECT_LT((plain.position[i] - fitted.position[i]).norm(), 1e-12) << "particle " << i;
    }
}

TEST(BedFittedLattice, ShiftFollowsTheFloorBeneathThePoint)
{
    const ParticleSetupSpec spec = specFromText(beach(true));
    // Over the flat bed on a lattice line: no shift.
    EXPECT_NEAR(latticeShift(spec, Point2(0.505, 0.055)), 0.0, 1e-12);
    // Over the slope at x = 1.505 the bed is at y_b = 0.505/20 = 0.02525:
    // shift y_b - dx round(y_b/dx) = 0.02525 - 0.03 = -0.00475.
    EXPECT_NEAR(latticeShift(spec, Point2(1.505, 0.085)), 0.02525 - 0.03, 1e-12);
    // A point below the bed (inside the solid) has no floor beneath it.
    EXPECT_EQ(latticeShift(spec, Point2(1.505, 0.005)), 0.0);
    // Without the option nothing moves.
    EXPECT_EQ(latticeShift(specFromText(beach(false)), Point2(1.505, 0.085)), 0.0);
}
