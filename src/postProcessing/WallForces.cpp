#include "postProcessing/WallForces.hpp"

#include "core/FatalError.hpp"
#include "particles/ParticleSet.hpp"

#include <Eigen/LU>
#include <omp.h>

#include <algorithm>
#include <array>
#include <cmath>

namespace isph
{

WallForceSampler::WallForceSampler(const ParticleSet& p, const std::vector<WallForceWeight>& weight,
                                   const SmoothingKernel& kernel)
    : kernel_(kernel)
{
    if (weight.size() != p.size())
        throw FatalError("WallForceSampler: " + std::to_string(weight.size()) + " weights for " +
                         std::to_string(p.size()) + " particles");
    label maxId = -1;
    for (std::size_t i = 0; i < p.size(); ++i)
        if (!isFluid(p.type[i]))
        {
            if (p.id[i] < 0)
                throw FatalError("WallForceSampler: a solid particle without an id (" +
                                 std::to_string(p.id[i]) + ")");
            maxId = std::max(maxId, p.id[i]);
        }
    slotOfId_.assign(static_cast<std::size_t>(maxId + 1), -1);
    for (std::size_t i = 0; i < p.size(); ++i)
    {
        if (isFluid(p.type[i]))
            continue;
        slotOfId_[static_cast<std::size_t>(p.id[i])] = static_cast<std::int64_t>(position_.size());
        position_.push_back(p.position[i]);
        std::size_t share = 0;
        if (weight[i] == WallForceWeight::Identity())
            share = 1;
        else if (weight[i] != WallForceWeight::Zero())
        {
            share = shared_.size() + 2;
            shared_.push_back(weight[i]);
        }
        share_.push_back(share);
        selectedCount_ += share != 0;
    }
    if (position_.empty())
        return;
    grid_.fit(position_, kernel_.radius());
    grid_.sortByCell(position_, order_, cellStart_);
    // The selected slots by the same cells: a stable sort of a subset keeps
    // the full sort's order within each cell.
    std::vector<Vector> selectedPosition;
    std::vector<std::size_t> selectedSlot;
    for (std::size_t s = 0; s < position_.size(); ++s)
        if (share_[s] != 0)
        {
            selectedPosition.push_back(position_[s]);
            selectedSlot.push_back(s);
        }
    grid_.sortByCell(selectedPosition, selectedOrder_, selectedCellStart_);
    for (std::size_t& q : selectedOrder_)
        q = selectedSlot[q];
    selectedNear_.assign(grid_.cellCount(), 0);
    for (const Vector& r : selectedPosition)
        grid_.forEachCellIndexAround(grid_.cellCoordinates(r),
                                     [&](std::size_t cell) { selectedNear_[cell] = 1; });
    // The cells within two of a selected slot's: the fluid a corrected
    // gradient's K_a needs (a's neighbours lie a cell from a).
    selectedNear2_.assign(grid_.cellCount(), 0);
    for (const Vector& r : selectedPosition)
        grid_.forEachCellIndexAround<2>(grid_.cellCoordinates(r),
                                        [&](std::size_t cell) { selectedNear2_[cell] = 1; });
}

std::vector<WallForceWeight> WallForceSampler::weights(const std::vector<std::uint8_t>& selected)
{
    std::vector<WallForceWeight> w(selected.size(), WallForceWeight::Zero());
    for (std::size_t i = 0; i < selected.size(); ++i)
        if (selected[i])
            w[i].setIdentity();
    return w;
}

WallForce WallForceSampler::sample(const ParticleSet& p, const WallForceTerms& terms) const
{
    WallForce out;
    if (selectedCount_ == 0)
        return out;
    // The solid particles' present pressure and density, by slot; with a
    // corrected gradient also which are dry walls (left out of K_a) and the
    // fluid within two cells of a selected slot (K_a's fluid neighbours),
    // sorted by cell, when a particle the scheme corrects lies near one.
    const std::size_t slots = position_.size();
    const bool corrected = terms.corrected != CorrectedGradient::none;
    std::vector<scalar> pOverRho2(slots, 0), density(slots, 1), pressure(slots, 0);
    std::vector<std::uint8_t> dry(corrected ? slots : 0, 0);
    std::vector<std::size_t> fluid, fluidOrder, fluidCellStart;
    bool anyCorrected = false;
    for (std::size_t i = 0; i < p.size(); ++i)
    {
        if (isFluid(p.type[i]))
        {
            if (!corrected)
                continue;
            const std::array<long, dim> c = grid_.cellCoordinates(p.position[i]);
            // Outside the grid (beyond a cell past every solid particle): a
            // neighbour only of the particles in the grid's nearest cell.
            if (!grid_.inside(c))
            {
                if (selectedNear2_[grid_.linearIndex(grid_.clamped(c))])
                    fluid.push_back(i);
                continue;
            }
            const std::size_t cell = grid_.linearIndex(c);
            if (selectedNear2_[cell])
                fluid.push_back(i);
            anyCorrected =
                anyCorrected || (selectedNear_[cell] &&
                                 (terms.corrected == CorrectedGradient::all || p.freeSurface[i]));
            continue;
        }
        const label id = p.id[i];
        if (id < 0 || static_cast<std::size_t>(id) >= slotOfId_.size() ||
            slotOfId_[static_cast<std::size_t>(id)] < 0)
            continue;
        const auto slot = static_cast<std::size_t>(slotOfId_[static_cast<std::size_t>(id)]);
        density[slot] = p.density[i];
        pOverRho2[slot] = p.pressure[i] / (p.density[i] * p.density[i]);
        pressure[slot] = p.pressure[i];
        if (corrected)
            dry[slot] = p.freeSurface[i] && p.pressure[i] <= 0;
    }
    CellGrid fluidGrid;
    if (anyCorrected)
    {
        std::vector<Vector> fluidPosition(fluid.size());
        for (std::size_t k = 0; k < fluid.size(); ++k)
            fluidPosition[k] = p.position[fluid[k]];
        fluidGrid.fit(fluidPosition, kernel_.radius());
        fluidGrid.sortByCell(fluidPosition, fluidOrder, fluidCellStart);
    }

    const scalar m = terms.mass;
    const scalar r2max = kernel_.radius() * kernel_.radius();
    // L_a of the corrected particle a (the identity where K_a is too
    // sparse to invert, as the solver keeps the uncorrected form there).
    const auto correction = [&](std::size_t a, const std::array<long, dim>& solidCell)
    {
        using Matrix = Eigen::Matrix<scalar, dim, dim>;
        Matrix K = Matrix::Zero();
        const Vector& ra = p.position[a];
        const auto add = [&](const Vector& rab, scalar rhoB)
        {
            const scalar r2 = rab.squaredNorm();
            if (r2 >= r2max || r2 == 0)
                return;
            K -= (m / rhoB * kernel_.gradientFactor(std::sqrt(r2))) * rab * rab.transpose();
        };
        fluidGrid.forEachCellAround(fluidGrid.cellCoordinates(ra), fluidCellStart,
                                    [&](std::size_t first, std::size_t last)
                                    {
                                        for (std::size_t q = first; q < last; ++q)
                                        {
                                            const std::size_t b = fluid[fluidOrder[q]];
                                            add(ra - p.position[b], p.density[b]);
                                        }
                                    });
        grid_.forEachCellAround(solidCell, cellStart_,
                                [&](std::size_t first, std::size_t last)
                                {
                                    for (std::size_t q = first; q < last; ++q)
                                    {
                                        const std::size_t s = order_[q];
                                        if (!dry[s])
                                            add(ra - position_[s], density[s]);
                                    }
                                });
        // The solver's threshold (SurfacePressureGradient.cpp).
        return std::abs(K.determinant()) > 0.05 ? Matrix(K.inverse()) : Matrix(Matrix::Identity());
    };
    const bool noSlip = terms.wall == WallViscousTerm::noSlip && terms.nu > 0;
    const bool lawOfTheWall = terms.wall == WallViscousTerm::wallFunction && terms.nu > 0;
    const bool friction =
        (terms.wall == WallViscousTerm::friction && terms.frictionCoefficient > 0) || lawOfTheWall;
    const scalar yLam = terms.law.yPlusLaminar();
    // ViscousAcceleration's 4 m nu / (rho_a + rho_s), times the fluid particle's mass.
    const scalar viscousFactor = m * 4 * m * terms.nu;
    const scalar reach2 = 1.25 * 1.25 * terms.spacing * terms.spacing;
    const scalar frictionFactor =
        friction ? m * terms.frictionCoefficient / (2 * terms.spacing) : 0.0;

    // Per-thread sums, added in thread order: the same numbers for the same
    // thread count, and no atomics in the particle loop.
    // The shared particles' forces are kept apart, to be weighted at the end.
    const int threads = omp_get_max_threads();
    const std::size_t shares = shared_.size();
    std::vector<WallForce> partial(static_cast<std::size_t>(threads) * (1 + shares));
    const std::size_t n = p.size();
    const std::vector<std::size_t>& candidateOrder = friction ? order_ : selectedOrder_;
    const std::vector<std::size_t>& candidateStart = friction ? cellStart_ : selectedCellStart_;
#pragma omp parallel num_threads(threads)
    {
        WallForce* const sums =
            partial.data() + static_cast<std::size_t>(omp_get_thread_num()) * (1 + shares);
#pragma omp for schedule(static)
        for (std::size_t a = 0; a < n; ++a)
        {
            if (!isFluid(p.type[a]))
                continue;
            const Vector& ra = p.position[a];
            const std::array<long, dim> c = grid_.cellCoordinates(ra);
            if (!friction && grid_.inside(c) && !selectedNear_[grid_.linearIndex(c)])
                continue;
            const scalar pa = p.pressure[a] / (p.density[a] * p.density[a]);
            // Corrected, and near a selected slot (anyCorrected then holds).
            const bool correctedA =
                (terms.corrected == CorrectedGradient::all ||
                 (terms.corrected == CorrectedGradient::surfaceParticles && p.freeSurface[a])) &&
                grid_.inside(c) && selectedNear_[grid_.linearIndex(c)];
            const Eigen::Matrix<scalar, dim, dim> L =
                correctedA ? correction(a, c) : Eigen::Matrix<scalar, dim, dim>::Identity();
            scalar nearest2 = reach2;
            std::size_t nearest = slots;
            Vector normal = Vector::Zero();
            grid_.forEachCellAround(
                c, candidateStart,
                [&](std::size_t first, std::size_t last)
                {
                    for (std::size_t q = first; q < last; ++q)
                    {
                        const std::size_t s = candidateOrder[q];
                        const Vector ras = ra - position_[s];
                        const scalar r2 = ras.squaredNorm();
                        if (r2 >= r2max || r2 == 0)
                            continue;
                        if (friction && r2 < nearest2)
                        {
                            nearest2 = r2;
                            nearest = s;
                            normal = ras / std::sqrt(r2);
                        }
                        if (share_[s] == 0)
                            continue;
                        WallForce& sum = sums[share_[s] - 1];
                        const scalar r = std::sqrt(r2);
                        const scalar dWdr = kernel_.dWdr(r);
                        if (!correctedA)
                            sum.pressure +=
                                (m * m * (pa + pOverRho2[s]) * kernel_.gradientFactor(r)) * ras;
                        else if (!dry[s])
                            sum.pressure += (m * m / density[s] * (p.pressure[a] + pressure[s]) /
                                             terms.rho0 * kernel_.gradientFactor(r)) *
                                            (L * ras);
                        if (noSlip)
                            sum.viscous -= (viscousFactor * dWdr * r /
                                            ((p.density[a] + density[s]) * (r2 + terms.eta2))) *
                                           p.velocity[a];
                    }
                });
            if (friction && nearest < slots && share_[nearest] != 0)
            {
                // The stress of dynamics' addWallFriction, on the wall.
                const Vector ut = p.velocity[a] - p.velocity[a].dot(normal) * normal;
                const scalar speed = ut.norm();
                const scalar force =
                    lawOfTheWall
                        ? m * terms.law.firstRowDecelerationRate(speed, std::sqrt(nearest2),
                                                                 terms.spacing, terms.nu, yLam)
                        : frictionFactor * speed;
                sums[share_[nearest] - 1].viscous += force * ut;
            }
        }
    }
    for (int t = 0; t < threads; ++t)
    {
        const WallForce* const sums = partial.data() + static_cast<std::size_t>(t) * (1 + shares);
        out.pressure += sums[0].pressure;
        out.viscous += sums[0].viscous;
        for (std::size_t k = 0; k < shares; ++k)
        {
            out.pressure += shared_[k] * sums[1 + k].pressure;
            out.viscous += shared_[k] * sums[1 + k].viscous;
        }
    }
    return out;
}

} // namespace isph
