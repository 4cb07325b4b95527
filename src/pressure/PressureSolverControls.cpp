#include "core/FatalError.hpp"
#include "dictionary/Dictionary.hpp"
#include "dictionary/ModelCoefficients.hpp"
#include "pressure/PressureSolver.hpp"

#include <algorithm>

namespace isph
{

PressureSolverControls readPressureSolverControls(const Dictionary& p)
{
    std::vector<std::string> solvers;
    for (const PressureSolver::Type& t : PressureSolver::types())
        solvers.push_back(t.name);
    PressureSolverControls c;
    c.solver = p.getWord("solver", solvers);
    const PressureSolver::Type& type =
        *std::find_if(PressureSolver::types().begin(), PressureSolver::types().end(),
                      [&](const PressureSolver::Type& t) { return t.name == c.solver; });
    if (p.found("preconditioner"))
    {
        c.preconditioner = p.get<std::string>("preconditioner");
        if (std::find(type.preconditioners.begin(), type.preconditioners.end(), c.preconditioner) ==
            type.preconditioners.end())
        {
            std::string names;
            for (const std::string& n : type.preconditioners)
                names += (names.empty() ? "" : " ") + n;
            throw FatalError(
                p.location("preconditioner") + ": keyword 'preconditioner': " + c.preconditioner +
                " does not go with " + c.solver + "; " + c.solver + " takes (" + names + ")");
        }
    }
    else
    {
        c.preconditioner = type.preconditioners.front();
    }
    c.tolerance = p.getOrDefault<double>("tolerance", 1e-8);
    c.relTol = p.getOrDefault<double>("relTol", 0.0);
    c.maxIter = p.getOrDefault<int>("maxIter", 1000);
    if (!(c.tolerance > 0) || c.relTol < 0 || c.maxIter < 1)
        throw FatalError(p.name() + ": expected tolerance > 0, relTol >= 0 and maxIter >= 1");
    if (p.found("multigridAbove"))
    {
        if (c.preconditioner != "auto")
            throw FatalError(p.location("multigridAbove") +
                             ": keyword 'multigridAbove' goes with preconditioner auto only "
                             "(this entry has preconditioner " +
                             c.preconditioner + ")");
        const long above = p.get<long>("multigridAbove");
        if (above < 0 || above > 1000000000L)
            throw FatalError(p.location("multigridAbove") +
                             ": keyword 'multigridAbove': expected a whole number of unknowns "
                             "from 0 to 1e9, found " +
                             std::to_string(above));
        c.multigridAbove = static_cast<std::size_t>(above);
    }
    rejectUnknownCoefficients(
        p, "the pressure solver",
        {"solver", "preconditioner", "tolerance", "relTol", "maxIter", "multigridAbove"});
    return c;
}

} // namespace isph
