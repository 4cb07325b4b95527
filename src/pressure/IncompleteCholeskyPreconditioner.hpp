#pragma once
// Incomplete Cholesky preconditioners, M = (D + L) D^-1 (D + L^T), with L
// strictly lower triangular on the sparsity of A (no fill-in):
//
//   DIC  OpenFOAM's diagonal incomplete Cholesky: L is A's own lower part,
//        only the diagonal is modified, d_i = a_ii - sum_{j<i} a_ij^2 / d_j.
//        Building it costs one pass over A.
//   IC0  incomplete Cholesky with zero fill: the off-diagonals are modified
//        as well, l_ij = a_ij - sum_{k<j} l_ik l_jk / d_k, so that M agrees
//        with A on A's whole pattern.  A stronger M for a costlier build.
//   MIC0 modified IC(0): the fill-in IC(0) drops at (i, j), j < i, is moved
//        onto the diagonal of the later row i (times 0.97, Bridson's
//        relaxation); the row-by-row factorisation does not also move its
//        mirror (j, i) onto row j, so M keeps A's row sums only in part.
//        Measured: 12% fewer iterations than IC(0) in the dam break on two
//        threads, 9% on a 40 x 40 Poisson matrix.  A pivot the compensation
//        would take below a quarter of its IC(0) value keeps the IC(0) value.
//
// Each also as one block per thread ("blockDIC", "blockIC0", "blockMIC0"): the couplings
// between the threads' contiguous row ranges are dropped (block Jacobi), so
// the build and the two triangular sweeps run in parallel.  The particles
// are cell-sorted, so the ranges are strips of the domain and few couplings
// are lost.  With one block the sweeps are serial, as in OpenFOAM.
#include "pressure/Preconditioner.hpp"

namespace isph
{

class IncompleteCholeskyPreconditioner final : public Preconditioner
{
public:
    enum class Fill
    {
        diagonal, // DIC
        zero,     // IC(0)
        modified  // MIC(0)
    };

    IncompleteCholeskyPreconditioner(Fill fill, bool blockPerThread)
        : fill_(fill), blockPerThread_(blockPerThread)
    {
    }

    // Keeps pointers into A and diagonalPosition: both must outlive apply().
    bool build(const SparseMatrix& A, const std::vector<int>& diagonalPosition,
               std::string& message) override;
    void apply(const scalar* r, scalar* z, int thread, int team) const override;
    bool isLocal(int team) const override
    {
        return blockPerThread_ && static_cast<int>(blockStart_.size()) - 1 == team;
    }
    std::string name() const override;

private:
    // Factorises the rows of block b; returns the first row with a
    // non-positive pivot, or -1.
    long factoriseBlock(std::size_t b, const scalar* a);
    void sweepBlock(std::size_t b, const scalar* r, scalar* z) const;

    Fill fill_;
    bool blockPerThread_;

    const int* inner_ = nullptr;
    const int* diagonal_ = nullptr; // position of (i, i)
    const scalar* lower_ = nullptr; // the values of L (and L^T at the upper positions)
    std::vector<int> blockStart_;   // rows [blockStart_[b], blockStart_[b + 1])
    std::vector<int> lowerBegin_;   // first position of row i inside its block
    std::vector<int> upperEnd_;     // one past the last position of row i inside its block
    std::vector<scalar> reciprocalD_;
    std::vector<scalar> factor_;   // IC0: the modified values, at every position of A
    std::vector<int> transposed_;  // IC0: position of (j, i) for an upper entry (i, j)
    std::vector<int> rowPosition_; // IC0: work array, position of column j in the current row
};

} // namespace isph
