#include "pressure/IncompleteCholeskyPreconditioner.hpp"

#include <omp.h>

#include <algorithm>
#include <limits>

namespace isph
{

namespace
{
// A pivot this small relative to its diagonal means M is (numerically)
// singular: A is singular or not positive definite.
constexpr scalar pivotTolerance = 1e-12;
} // namespace

std::string IncompleteCholeskyPreconditioner::name() const
{
    const std::string base =
        fill_ == Fill::diagonal ? "DIC" : (fill_ == Fill::zero ? "IC0" : "MIC0");
    return blockPerThread_ ? "block" + base : base;
}

bool IncompleteCholeskyPreconditioner::build(const SparseMatrix& A,
                                             const std::vector<int>& diagonalPosition,
                                             std::string& message)
{
    const auto n = static_cast<int>(A.rows());
    const int* outer = A.outerIndexPtr();
    inner_ = A.innerIndexPtr();
    diagonal_ = diagonalPosition.data();
    const scalar* a = A.valuePtr();

    const int blocks = blockPerThread_ ? std::max(1, std::min(omp_get_max_threads(), n)) : 1;
    blockStart_.resize(static_cast<std::size_t>(blocks) + 1);
    for (int b = 0; b < blocks; ++b)
        blockStart_[static_cast<std::size_t>(b)] =
            static_cast<int>(rowRange(static_cast<std::size_t>(n), b, blocks).first);
    blockStart_.back() = n;

    lowerBegin_.resize(static_cast<std::size_t>(n));
    upperEnd_.resize(static_cast<std::size_t>(n));
    reciprocalD_.resize(static_cast<std::size_t>(n));
    if (fill_ != Fill::diagonal)
    {
        factor_.assign(a, a + outer[n]);
        transposed_.resize(static_cast<std::size_t>(outer[n]));
        rowPosition_.assign(static_cast<std::size_t>(n), -1);
        lower_ = factor_.data();
    }
    else
    {
        lower_ = a;
    }

    long failedRow = -1;
    bool asymmetric = false;
#pragma omp parallel for schedule(static, 1) num_threads(blocks)
    for (int b = 0; b < blocks; ++b)
    {
        const int first = blockStart_[static_cast<std::size_t>(b)];
        const int last = blockStart_[static_cast<std::size_t>(b) + 1];
        for (int i = first; i < last; ++i)
        {
            const int d = diagonal_[i];
            lowerBegin_[static_cast<std::size_t>(i)] =
                static_cast<int>(std::lower_bound(inner_ + outer[i], inner_ + d, first) - inner_);
            upperEnd_[static_cast<std::size_t>(i)] = static_cast<int>(
                std::lower_bound(inner_ + d + 1, inner_ + outer[i + 1], last) - inner_);
        }
        bool blockAsymmetric = false;
        if (fill_ != Fill::diagonal)
        {
            // The in-block lower entries of row j are met in increasing
            // column order when the upper entries (i, j) are walked by row i.
            std::vector<int> next(lowerBegin_.begin() + first, lowerBegin_.begin() + last);
            for (int i = first; i < last; ++i)
            {
                for (int q = diagonal_[i] + 1; q < upperEnd_[static_cast<std::size_t>(i)]; ++q)
                {
                    const int j = inner_[q];
                    const int t = next[static_cast<std::size_t>(j - first)]++;
                    if (t >= diagonal_[j] || inner_[t] != i)
                    {
                        blockAsymmetric = true;
                        break;
                    }
                    transposed_[static_cast<std::size_t>(q)] = t;
                }
            }
        }
        if (blockAsymmetric)
        {
#pragma omp atomic write
            asymmetric = true;
            continue;
        }
        const long failed = factoriseBlock(static_cast<std::size_t>(b), a);
        if (failed >= 0)
        {
#pragma omp critical(isphICFailure)
            if (failedRow < 0 || failed < failedRow)
                failedRow = failed;
        }
    }
    if (asymmetric)
    {
        message = "the matrix is not structurally symmetric (" + name() + " needs it)";
        return false;
    }
    if (failedRow >= 0)
    {
        message = name() + " pivot of row " + std::to_string(failedRow) +
                  " is not positive: the matrix is singular or not positive definite";
        return false;
    }
    return true;
}

long IncompleteCholeskyPreconditioner::factoriseBlock(std::size_t b, const scalar* a)
{
    const int first = blockStart_[b];
    const int last = blockStart_[b + 1];
    scalar* rD = reciprocalD_.data();
    if (fill_ == Fill::diagonal)
    {
        for (int i = first; i < last; ++i)
        {
            const int d = diagonal_[i];
            scalar pivot = a[d];
            for (int p = lowerBegin_[static_cast<std::size_t>(i)]; p < d; ++p)
                pivot -= a[p] * a[p] * rD[inner_[p]];
            if (!(pivot > pivotTolerance * a[d]))
                return i;
            rD[i] = 1 / pivot;
        }
        return -1;
    }

    // IC(0), row by row: row i's lower entries are updated with the rows k
    // < i already done (l_ij -= l_ik l_jk / d_k for j in both patterns).
    scalar* l = factor_.data();
    int* position = rowPosition_.data(); // blocks touch disjoint columns
    for (int i = first; i < last; ++i)
    {
        const int begin = lowerBegin_[static_cast<std::size_t>(i)];
        const int d = diagonal_[i];
        for (int p = begin; p < d; ++p)
            position[inner_[p]] = p;
        scalar pivot = a[d];
        scalar dropped = 0; // MIC0: the fill-in left out of row i
        for (int p = begin; p < d; ++p)
        {
            const int k = inner_[p];
            const scalar lik = l[p] * rD[k];
            // Upper entries (k, j) of row k with k < j < i: l_jk sits at the
            // transposed position, in the finished row j.
            for (int q = diagonal_[k] + 1; q < upperEnd_[static_cast<std::size_t>(k)]; ++q)
            {
                const int j = inner_[q];
                if (j >= i)
                    break;
                const int target = position[j];
                const scalar update = lik * l[transposed_[static_cast<std::size_t>(q)]];
                if (target >= 0)
                    l[target] -= update;
                else
                    dropped += update;
            }
            pivot -= lik * l[p];
        }
        for (int p = begin; p < d; ++p)
            position[inner_[p]] = -1;
        if (fill_ == Fill::modified)
        {
            const scalar compensated = pivot - 0.97 * dropped;
            if (compensated > 0.25 * pivot)
                pivot = compensated;
        }
        if (!(pivot > pivotTolerance * a[d]))
            return i;
        rD[i] = 1 / pivot;
    }
    // The upper positions carry L^T, so that the backward sweep reads rows.
    for (int i = first; i < last; ++i)
        for (int q = diagonal_[i] + 1; q < upperEnd_[static_cast<std::size_t>(i)]; ++q)
            l[q] = l[transposed_[static_cast<std::size_t>(q)]];
    return -1;
}

void IncompleteCholeskyPreconditioner::sweepBlock(std::size_t b, const scalar* r, scalar* z) const
{
    const int first = blockStart_[b];
    const int last = blockStart_[b + 1];
    const scalar* rD = reciprocalD_.data();
    const scalar* l = lower_;
    const int* col = inner_;
    // (D + L) y = r
    for (int i = first; i < last; ++i)
    {
        scalar s = r[i];
        for (int p = lowerBegin_[static_cast<std::size_t>(i)]; p < diagonal_[i]; ++p)
            s -= l[p] * z[col[p]];
        z[i] = s * rD[i];
    }
    // (I + D^-1 L^T) z = y
    for (int i = last - 1; i >= first; --i)
    {
        scalar s = 0;
        for (int p = diagonal_[i] + 1; p < upperEnd_[static_cast<std::size_t>(i)]; ++p)
            s += l[p] * z[col[p]];
        z[i] -= rD[i] * s;
    }
}

void IncompleteCholeskyPreconditioner::apply(const scalar* r, scalar* z, int thread, int team) const
{
    if (isLocal(team))
    {
        sweepBlock(static_cast<std::size_t>(thread), r, z); // the thread's own rows
        return;
    }
    const std::size_t blocks = blockStart_.size() - 1;
#pragma omp for schedule(static, 1)
    for (std::size_t b = 0; b < blocks; ++b)
        sweepBlock(b, r, z);
}

} // namespace isph
