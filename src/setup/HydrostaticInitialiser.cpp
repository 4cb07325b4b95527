#include "setup/HydrostaticInitialiser.hpp"

#include "core/FatalError.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <functional>
#include <map>
#include <utility>
#include <vector>

namespace isph
{

namespace
{
// A column of fluid one spacing wide (2D: second index 0) or one spacing
// square (3D), by its cells' indices across gravity.
using Column = std::pair<long, long>;

// A contiguous run of fluid in one column, between bottom and its free surface.
struct WaterRun
{
    scalar bottom;
    scalar surface;
};
} // namespace

void initialiseHydrostaticPressure(ParticleSet& particles, const Vector& gravity, scalar density,
                                   scalar reach)
{
    std::fill(particles.pressure.begin(), particles.pressure.end(), scalar(0));
    const scalar g = gravity.norm();
    if (g == 0 || particles.size() == 0)
    {
        return;
    }
    const scalar dx = particles.spacing;
    if (!(dx > 0))
    {
        throw FatalError("hydrostatic pressure: the particle spacing is not set");
    }
    const Vector up = -gravity / g;
    const auto height = [&](const Vector& r) { return r.dot(up); };
    // The coordinates across gravity: in 2D r x up; in 3D along two
    // directions square to up, x and z when gravity is along -y.
    Vector acrossFirst = Vector::Zero();
    Vector acrossSecond = Vector::Zero();
    if constexpr (dim == 3)
    {
        Vector x = Vector::Zero();
        x[0] = 1;
        if (std::abs(up[0]) > 0.9) // gravity along x: start from z instead
        {
            x = Vector::Zero();
            x[2] = 1;
        }
        acrossFirst = (x - x.dot(up) * up).normalized();
        Eigen::Vector3d second = Eigen::Vector3d(acrossFirst[0], acrossFirst[1], acrossFirst[2])
                                     .cross(Eigen::Vector3d(up[0], up[1], up[2]));
        for (int d = 0; d < dim; ++d)
        {
            acrossSecond[d] = second[d];
        }
    }
    const auto cell = [&](scalar across) { return static_cast<long>(std::floor(across / dx)); };
    const auto columnOf = [&](const Vector& r) -> Column
    {
        if constexpr (dim == 2)
        {
            return {cell(r[0] * up[1] - r[1] * up[0]), 0};
        }
        return {cell(r.dot(acrossFirst)), cell(r.dot(acrossSecond))};
    };

    std::map<Column, std::vector<scalar>> fluidHeights;
    for (std::size_t i = 0; i < particles.size(); ++i)
    {
        if (isFluid(particles.type[i]))
        {
            fluidHeights[columnOf(particles.position[i])].push_back(height(particles.position[i]));
        }
    }
    std::map<Column, std::vector<WaterRun>> columns; // runs from the lowest up
    for (auto& [column, z] : fluidHeights)
    {
        std::sort(z.begin(), z.end());
        std::vector<WaterRun>& runs = columns[column];
        std::size_t start = 0;
        for (std::size_t k = 1; k <= z.size(); ++k)
        {
            if (k == z.size() || z[k] - z[k - 1] > 1.5 * dx)
            {
                runs.push_back({z[start] - dx / 2, z[k - 1] + dx / 2});
                start = k;
            }
        }
    }
    const auto pressureBelow = [&](const WaterRun& run, scalar z)
    { return density * g * std::max(scalar(0), run.surface - z); };

    const long lateralColumns = static_cast<long>(std::ceil(reach / dx));
    for (std::size_t i = 0; i < particles.size(); ++i)
    {
        const Vector& r = particles.position[i];
        const scalar z = height(r);
        const Column column = columnOf(r);
        if (isFluid(particles.type[i]))
        {
            for (const WaterRun& run : columns[column])
            {
                if (z >= run.bottom && z <= run.surface)
                {
                    particles.pressure[i] = pressureBelow(run, z);
                }
            }
            continue;
        }
        // The nearest wet column: this one, then the ring of columns one
        // step away (2D: either side), ...
        const std::vector<WaterRun>* runs = nullptr;
        for (long offset = 0; offset <= lateralColumns && !runs; ++offset)
        {
            const long sideways = dim == 3 ? offset : 0;
            for (long a = -offset; a <= offset && !runs; ++a)
            {
                for (long b = -sideways; b <= sideways; ++b)
                {
                    if (std::max(std::abs(a), std::abs(b)) != offset)
                    {
                        continue;
                    }
                    const auto found = columns.find({column.first + a, column.second + b});
                    if (found != columns.end())
                    {
                        runs = &found->second;
                        break;
                    }
                }
            }
        }
        if (!runs)
        {
            continue;
        }
        // The lowest run whose surface is above the particle and which starts
        // near enough above it.
        for (const WaterRun& run : *runs)
        {
            if (run.surface > z && run.bottom - z <= reach)
            {
                particles.pressure[i] = pressureBelow(run, z);
                break;
            }
        }
    }
}

} // namespace isph
