#pragma once
// A model's own sub-dictionary, read by the model: each look-up names the
// coefficient and its default, so a model's defaults sit in the model, once.
// The coefficients a model read are the valid ones; anything else in its
// sub-dictionary is an error (see ModelTable), found after construction.
#include "dictionary/Dictionary.hpp"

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
        return dict_.getOrDefault<T>(keyword, deflt);
    }

    // A word among `allowed` (the error lists them and the nearest).
    std::string getWord(const std::string& keyword, const std::vector<std::string>& allowed,
                        const std::string& deflt) const
    {
        read_.push_back(keyword);
        return dict_.getWordOrDefault(keyword, allowed, deflt);
    }

    // FatalError at the keyword's line unless `ok`: "<file>:<line>: keyword
    // 'k' of <type>: expected <expectation>, found <value>".
    void require(bool ok, const std::string& keyword, const std::string& expectation,
                 double value) const;

    // The coefficients looked up so far (the valid names).
    const std::vector<std::string>& read() const { return read_; }

private:
    const Dictionary& dict_;
    std::string type_;
    mutable std::vector<std::string> read_;
};

// FatalError for the first keyword of `dict` that is neither "type" nor
// among `valid`: file:line, the keyword, the valid names and the nearest.
void rejectUnknownCoefficients(const Dictionary& dict, const std::string& typeName,
                               const std::vector<std::string>& valid);

} // namespace isph
