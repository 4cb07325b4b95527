#include "pressure/Preconditioner.hpp"

#include "core/FatalError.hpp"
#include "pressure/AggregationMultigridPreconditioner.hpp"
#include "pressure/DiagonalPreconditioner.hpp"
#include "pressure/IncompleteCholeskyPreconditioner.hpp"
#include "pressure/SizeSelectedPreconditioner.hpp"

namespace isph
{

const std::vector<std::string>& Preconditioner::names()
{
    static const std::vector<std::string> list{"none", "diagonal", "DIC",  "blockDIC",
                                               "IC0",  "blockIC0", "MIC0", "blockMIC0",
                                               "AMG",  "auto"};
    return list;
}

std::unique_ptr<Preconditioner> Preconditioner::New(const std::string& name,
                                                    std::size_t multigridAbove)
{
    if (name == "auto")
        return std::make_unique<SizeSelectedPreconditioner>(multigridAbove);
    using IC = IncompleteCholeskyPreconditioner;
    if (name == "none")
        return std::make_unique<IdentityPreconditioner>();
    if (name == "diagonal")
        return std::make_unique<DiagonalPreconditioner>();
    if (name == "DIC")
        return std::make_unique<IC>(IC::Fill::diagonal, false);
    if (name == "blockDIC")
        return std::make_unique<IC>(IC::Fill::diagonal, true);
    if (name == "IC0")
        return std::make_unique<IC>(IC::Fill::zero, false);
    if (name == "blockIC0")
        return std::make_unique<IC>(IC::Fill::zero, true);
    if (name == "MIC0")
        return std::make_unique<IC>(IC::Fill::modified, false);
    if (name == "blockMIC0")
        return std::make_unique<IC>(IC::Fill::modified, true);
    if (name == "AMG")
        return std::make_unique<AggregationMultigridPreconditioner>();
    std::string expected;
    for (const std::string& n : names())
        expected += (expected.empty() ? "" : " ") + n;
    throw FatalError("solver PCG: unknown preconditioner '" + name + "': expected one of (" +
                     expected + ")");
}

} // namespace isph
