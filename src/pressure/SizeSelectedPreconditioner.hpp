#pragma once
// `preconditioner auto`: the preconditioner chosen for each matrix by its
// size.  Below multigridAbove unknowns, blockMIC0 (its iterations grow like
// N^0.5, but it costs little to build); from there on, AMG (its iterations
// hardly grow, and its hierarchy, built for every matrix, costs more than
// the iterations it saves on small matrices).  benchmark/measurements.md
// measures the two by size.
#include "pressure/Preconditioner.hpp"

namespace isph
{

class SizeSelectedPreconditioner final : public Preconditioner
{
public:
    explicit SizeSelectedPreconditioner(std::size_t multigridAbove);

    bool build(const SparseMatrix& A, const std::vector<int>& diagonalPosition,
               std::string& message) override;
    void apply(const scalar* r, scalar* z, int thread, int team) const override
    {
        active_->apply(r, z, thread, team);
    }
    bool isLocal(int team) const override { return active_->isLocal(team); }
    void useBarrier(TeamBarrier* b) override
    {
        small_->useBarrier(b);
        large_->useBarrier(b);
    }
    // The one chosen for the last matrix ("blockMIC0" before any).
    std::string name() const override { return active_->name(); }

private:
    std::size_t multigridAbove_;
    std::unique_ptr<Preconditioner> small_, large_;
    Preconditioner* active_;
};

} // namespace isph
