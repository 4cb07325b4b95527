#include "pressure/SizeSelectedPreconditioner.hpp"

namespace isph
{

SizeSelectedPreconditioner::SizeSelectedPreconditioner(std::size_t multigridAbove)
    : multigridAbove_(multigridAbove), small_(Preconditioner::New("blockMIC0")),
      large_(Preconditioner::New("AMG")), active_(small_.get())
{
}

bool SizeSelectedPreconditioner::build(const SparseMatrix& A,
                                       const std::vector<int>& diagonalPosition,
                                       std::string& message)
{
    active_ = static_cast<std::size_t>(A.rows()) >= multigridAbove_ ? large_.get() : small_.get();
    return active_->build(A, diagonalPosition, message);
}

} // namespace isph
