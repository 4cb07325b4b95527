#include "dictionary/ModelCoefficients.hpp"

#include "core/FatalError.hpp"
#include "dictionary/EditDistance.hpp"

#include <algorithm>
#include <sstream>

namespace isph
{

void ModelCoefficients::require(bool ok, const std::string& keyword, const std::string& expectation,
                                double value) const
{
    if (ok)
        return;
    std::ostringstream message;
    message << (dict_.found(keyword) ? dict_.location(keyword) : dict_.name()) << ": keyword '"
            << keyword << "' of " << type_ << ": expected " << expectation << ", found " << value;
    throw FatalError(message.str());
}

void rejectUnknownCoefficients(const Dictionary& dict, const std::string& typeName,
                               const std::vector<std::string>& valid,
                               const std::string& typeKeyword)
{
    for (const std::string& keyword : dict.keywords())
    {
        if (keyword == typeKeyword || std::find(valid.begin(), valid.end(), keyword) != valid.end())
            continue;
        std::string list;
        for (const std::string& v : valid)
            list += (list.empty() ? "" : " ") + v;
        std::string message = dict.location(keyword) + ": unknown keyword '" + keyword + "' in " +
                              dict.name() + " (" + typeName + " takes " +
                              (list.empty() ? std::string("no coefficients") : "(" + list + ")") +
                              ")";
        const std::string suggestion = nearestMatch(keyword, valid);
        if (!suggestion.empty())
            message += " - did you mean '" + suggestion + "'?";
        throw FatalError(message);
    }
}

} // namespace isph
