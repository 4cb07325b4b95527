#include "dynamics/WallCollision.hpp"

#include "dictionary/ModelTable.hpp"

#include "dynamics/SphModel.hpp"
#include "neighbourhood/NeighbourList.hpp"
#include "particles/ParticleSet.hpp"

#include <algorithm>
#include <cmath>

namespace isph
{

std::size_t separateFromWalls(ParticleSet& p, const NeighbourList& nl, const SphModel& model,
                              scalar minDistance, std::vector<Vector>& push,
                              CollisionDirection direction)
{
    const std::size_t n = p.size();
    // minDistance is given for 2D, where the point of a wall line farthest
    // from its wall particles is sqrt(2)/2 dx from them; on a 3D face (the
    // middle of four wall particles) it is sqrt(3)/2 dx, so the distance
    // scales by sqrt(dim/2): 0.75 dx in 2D is 0.92 dx in 3D.  With 0.75 in 3D
    // the stress suite's 3D drop and impact had fluid 0.2 dx behind a face.
    const scalar dmin = minDistance * std::sqrt(dim / 2.0) * model.spacing;
    const bool alongNormal = direction == CollisionDirection::wallNormal;
    const scalar r2support = model.kernel.radius() * model.kernel.radius();
    push.assign(n, Vector::Zero());
    std::size_t moved = 0;
#pragma omp parallel for schedule(dynamic, 128) reduction(+ : moved)
    for (std::size_t a = 0; a < n; ++a)
    {
        if (!isFluid(p.type[a]))
            continue;
        Vector shift = Vector::Zero();
        // wallNormal: the wall's normal at a, from the solid particles in
        // its support, n ~ sum_b (r_a - r_b) W_ab (pointing into the fluid).
        Vector wallward = Vector::Zero();
        for (const std::int32_t* it = nl.begin(a); it != nl.end(a); ++it)
        {
            const auto b = static_cast<std::size_t>(*it);
            if (isFluid(p.type[b]))
                continue;
            const Vector rab = p.position[a] - p.position[b];
            const scalar d2 = rab.squaredNorm();
            if (alongNormal && d2 < r2support)
                wallward += model.kernel.W(std::sqrt(d2)) * rab;
            if (d2 >= dmin * dmin || d2 == 0)
                continue;
            const scalar d = std::sqrt(d2);
            const Vector normal = rab / d;
            shift += (dmin - d) * normal;
            if (alongNormal)
                continue;
            const scalar approach = p.velocity[a].dot(normal);
            if (approach < 0)
                p.velocity[a] -= approach * normal;
        }
        if (alongNormal && shift.squaredNorm() > 0 && wallward.squaredNorm() > 0)
        {
            // The push and the stop along the wall's normal only: the parts
            // along the joining lines that are tangential to the wall would
            // brake a particle sliding past the wall particles.
            const Vector wallNormal = wallward.normalized();
            shift = std::max<scalar>(shift.dot(wallNormal), 0) * wallNormal;
            const scalar approach = p.velocity[a].dot(wallNormal);
            if (approach < 0)
                p.velocity[a] -= approach * wallNormal;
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

namespace
{
class NoWallCollision final : public WallCollision
{
public:
    std::size_t separate(ParticleSet&, const NeighbourList&, const SphModel&,
                         std::vector<Vector>&) const override
    {
        return 0;
    }
};

class MinimumDistanceCollision final : public WallCollision
{
public:
    MinimumDistanceCollision(scalar minDistance, CollisionDirection direction)
        : minDistance_(minDistance), direction_(direction)
    {
    }
    std::size_t separate(ParticleSet& p, const NeighbourList& nl, const SphModel& model,
                         std::vector<Vector>& work) const override
    {
        return separateFromWalls(p, nl, model, minDistance_, work, direction_);
    }

private:
    scalar minDistance_;
    CollisionDirection direction_;
};
} // namespace

std::unique_ptr<WallCollision> WallCollision::New(const Dictionary& sphSchemes,
                                                  std::string* summary)
{
    static const ModelTable<WallCollision> table(
        "wallCollision", "none",
        {{"none",
          [](const ModelCoefficients&) -> std::unique_ptr<WallCollision>
          { return std::make_unique<NoWallCollision>(); }},
         {"minimumDistance",
          [](const ModelCoefficients& c) -> std::unique_ptr<WallCollision>
          {
              const scalar d = c.get<double>("minDistance", 0.75);
              c.require(d > 0.5 && d < 1, "minDistance",
                        "a value in (0.5, 1) (units of dx; wall particles sit dx/2 behind the "
                        "wall line)",
                        d);
              const bool normal =
                  c.getWord("direction", {"line", "wallNormal"}, "line") == "wallNormal";
              return std::make_unique<MinimumDistanceCollision>(
                  d, normal ? CollisionDirection::wallNormal : CollisionDirection::line);
          }}});
    return table.New(sphSchemes, summary);
}

} // namespace isph
