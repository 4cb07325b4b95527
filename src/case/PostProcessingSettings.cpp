#include "case/PostProcessingSettings.hpp"

#include "case/SolverSettings.hpp"
#include "core/FatalError.hpp"

#include <ostream>

namespace isph
{

CaseConstants readCaseConstants(const std::filesystem::path& caseDir)
{
    CaseConstants c;
    const Dictionary props = Dictionary::readFile(caseDir / "constant/physicalProperties");
    c.rho = props.get<double>("rho");
    if (!(c.rho > 0))
        throw FatalError(props.location("rho") + ": keyword 'rho': expected a positive density");
    const Dictionary gDict = Dictionary::readFile(caseDir / "constant/g");
    c.g = gDict.get<Eigen::Vector3d>("value").norm();
    if (!(c.g > 0))
        throw FatalError(gDict.location("value") + ": keyword 'value': gravity must not be zero");
    c.smoothingLengthRatio = readKernelModel(caseDir).smoothingLengthRatio;
    return c;
}

void UtilitySettings::addDictOption(CommandLine& args, const std::string& defaultDict)
{
    args.addOption("dict", "file",
                   "Settings dictionary, relative to the case (default " + defaultDict +
                       ", optional)");
    args.addDictionary(defaultDict, "the utility's settings (optional; options override it)");
}

UtilitySettings::UtilitySettings(const CommandLine& args, const std::string& defaultDict,
                                 const std::set<std::string>& known, std::ostream& warnings)
    : args_(args)
{
    std::filesystem::path file = args.caseDir() / defaultDict;
    if (args.optionFound("dict"))
    {
        const auto given = args.option<std::filesystem::path>("dict");
        file = given.is_absolute() ? given : args.caseDir() / given;
        if (!std::filesystem::exists(file))
            throw FatalError("option '-dict': no file '" + file.string() + "'");
    }
    if (std::filesystem::exists(file))
    {
        dict_ = Dictionary::readFile(file);
        dictFile_ = file.string();
        std::set<std::string> all = known;
        dict_->warnUnknownKeywords(all, warnings);
    }
}

bool UtilitySettings::found(const std::string& name) const
{
    return args_.optionFound(name) || (dict_ && dict_->found(name));
}

double UtilitySettings::number(const std::string& name, double deflt) const
{
    if (args_.optionFound(name))
        return args_.option<double>(name);
    if (dict_ && dict_->found(name))
        return dict_->get<double>(name);
    return deflt;
}

double UtilitySettings::number(const std::string& name) const
{
    if (!found(name))
        throw FatalError("'" + name + "' is needed: give the option -" + name +
                         " or the keyword '" + name + "' in " +
                         (dict_ ? dictFile_ : std::string("the utility's dictionary")));
    return number(name, 0);
}

std::string UtilitySettings::word(const std::string& name, const std::string& deflt) const
{
    if (args_.optionFound(name))
        return args_.option<std::string>(name);
    if (dict_ && dict_->found(name))
        return dict_->get<std::string>(name);
    return deflt;
}

} // namespace isph
