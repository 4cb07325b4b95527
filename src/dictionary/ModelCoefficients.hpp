#pragma once
// A model's own sub-dictionary, read by the model: each look-up names the
// coefficient and its default, so a model's defaults sit in the model, once.
// The coefficients a model read are the valid ones; anything else in its
// sub-dictionary is an error (see ModelTable), found after construction.
#include "dictionary/Dictionary.hpp"

#include <sstream>
#include <string>
#include <vector>

namespace isph
{

class ModelCoefficients
{
public:
    ModelCoefficients(const Dictionary& dict, std::string typeName)
        : dict_(dict), type_(std::move(typeName))
    {
    }

    const Dictionary& dict() const { return dict_; }
    const std::string& typeName() const { return type_; }

    template <class T> T get(const std::string& keyword, const T& deflt) const
    {
        read_.push_back(keyword);
        const T value = dict_.getOrDefault<T>(keyword, deflt);
        std::ostringstream text;
        text << value;
        note(keyword, text.str());
        return value;
    }

    // A word among `allowed` (the error lists them and the nearest).
    std::string getWord(const std::string& keyword, const std::vector<std::string>& allowed,
                        const std::string& deflt) const
    {
        read_.push_back(keyword);
        const std::string value = dict_.getWordOrDefault(keyword, allowed, deflt);
        note(keyword, value);
        return value;
    }

    // FatalError at the keyword's line unless `ok`: "<file>:<line>: keyword
    // 'k' of <type>: expected <expectation>, found <value>".
    void require(bool ok, const std::string& keyword, const std::string& expectation,
                 double value) const;

    // The coefficients looked up so far (the valid names).
    const std::vector<std::string>& read() const { return read_; }

    // "type (keyword value, ...)" of what was read, for the log.
    std::string summary() const { return summary_.empty() ? type_ : type_ + " (" + summary_ + ")"; }

private:
    void note(const std::string& keyword, const std::string& value) const
    {
        summary_ += (summary_.empty() ? "" : ", ") + keyword + " " + value;
    }

    const Dictionary& dict_;
    std::string type_;
    mutable std::vector<std::string> read_;
    mutable std::string summary_;
};

// FatalError for the first keyword of `dict` that is neither typeKeyword nor
// among `valid`: file:line, the keyword, the valid names and the nearest.
void rejectUnknownCoefficients(const Dictionary& dict, const std::string& typeName,
                               const std::vector<std::string>& valid,
                               const std::string& typeKeyword = "type");

} // namespace isph
