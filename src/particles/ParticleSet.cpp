#include "particles/ParticleSet.hpp"

#include "core/FatalError.hpp"

#include <algorithm>
#include <string>

namespace isph
{

void ParticleSet::resize(std::size_t n)
{
    position.resize(n, Vector::Zero());
    velocity.resize(n, Vector::Zero());
    pressure.resize(n, 0);
    density.resize(n, 0);
    type.resize(n, static_cast<std::uint8_t>(ParticleType::fluid));
    id.resize(n, -1);
    wallId.resize(n, -1);
    freeSurface.resize(n, 0);
}

void ParticleSet::add(const Vector& r, ParticleType t, label particleId, const Vector& u, scalar p,
                      scalar rho, label wall)
{
    position.push_back(r);
    velocity.push_back(u);
    pressure.push_back(p);
    density.push_back(rho);
    type.push_back(static_cast<std::uint8_t>(t));
    id.push_back(particleId);
    wallId.push_back(wall);
    freeSurface.push_back(0);
}

namespace
{
template <class T> void permute(std::vector<T>& field, const std::vector<std::size_t>& order)
{
    // Every step reorders every field by cell: on the whole team, or the
    // other thread waits through it.
    std::vector<T> out(order.size());
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < order.size(); ++i)
    {
        out[i] = field[order[i]];
    }
    field.swap(out);
}

template <class T> void compact(std::vector<T>& field, const std::vector<std::uint8_t>& remove)
{
    std::size_t j = 0;
    for (std::size_t i = 0; i < field.size(); ++i)
    {
        if (!remove[i])
        {
            field[j++] = field[i];
        }
    }
    field.resize(j);
}
} // namespace

void ParticleSet::reorder(const std::vector<std::size_t>& order)
{
    permute(position, order);
    permute(velocity, order);
    permute(pressure, order);
    permute(density, order);
    permute(type, order);
    permute(id, order);
    permute(wallId, order);
    permute(freeSurface, order);
}

std::size_t ParticleSet::removeIf(const std::vector<std::uint8_t>& remove)
{
    const std::size_t before = size();
    compact(position, remove);
    compact(velocity, remove);
    compact(pressure, remove);
    compact(density, remove);
    compact(type, remove);
    compact(id, remove);
    compact(wallId, remove);
    compact(freeSurface, remove);
    return before - size();
}

std::size_t ParticleSet::count(ParticleType t) const
{
    return static_cast<std::size_t>(
        std::count(type.begin(), type.end(), static_cast<std::uint8_t>(t)));
}

void ParticleSet::checkConsistent() const
{
    const std::size_t n = position.size();
    if (velocity.size() != n || pressure.size() != n || density.size() != n || type.size() != n ||
        id.size() != n || wallId.size() != n || freeSurface.size() != n)
    {
        throw FatalError("particle fields have inconsistent lengths (" + std::to_string(n) +
                         " positions)");
    }
}

} // namespace isph
