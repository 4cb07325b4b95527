#pragma once
// The box particles may occupy (system/particleSetupDict, domain { min; max; }):
// fluid particles leaving it are removed.
#include "core/Types.hpp"

namespace isph
{

struct DomainBounds
{
    Vector min = Vector::Zero();
    Vector max = Vector::Zero();
    bool contains(const Vector& r) const
    {
        return (r.array() >= min.array()).all() && (r.array() <= max.array()).all();
    }
};

} // namespace isph
