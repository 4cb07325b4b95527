#include "dynamics/WallCollision.hpp"

#include "dynamics/SphModel.hpp"
#include "neighbourhood/NeighbourList.hpp"
#include "particles/ParticleSet.hpp"

#include <cmath>

namespace isph
{

std::size_t separateFromWalls(ParticleSet& p, const NeighbourList& nl, const SphModel& model,
                              std::vector<Vector>& push)
{
    const std::size_t n = p.size();
    const scalar dmin = model.wallCollision.minDistance * model.spacing;
    push.assign(n, Vector::Zero());
    std::size_t moved = 0;
#pragma omp parallel for schedule(dynamic, 128) reduction(+ : moved)
    for (std::size_t a = 0; a < n; ++a)
    {
        if (!isFluid(p.type[a]))
            continue;
        Vector shift = Vector::Zero();
        for (const std::int32_t* it = nl.begin(a); it != nl.end(a); ++it)
        {
            const auto b = static_cast<std::size_t>(*it);
            if (isFluid(p.type[b]))
                continue;
            const Vector rab = p.position[a] - p.position[b];
            const scalar d2 = rab.squaredNorm();
            if (d2 >= dmin * dmin || d2 == 0)
                continue;
            const scalar d = std::sqrt(d2);
            const Vector normal = rab / d;
            shift += (dmin - d) * normal;
            const scalar approach = p.velocity[a].dot(normal);
            if (approach < 0)
                p.velocity[a] -= approach * normal;
        }
        if (shift.squaredNorm() > 0)
        {
            push[a] = shift;
            ++moved;
        }
    }
#pragma omp parallel for schedule(static)
    for (std::size_t a = 0; a < n; ++a)
        p.position[a] += push[a];
    return moved;
}

} // namespace isph
