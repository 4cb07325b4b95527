#pragma once
// The code path the dictionary fuzzer drives (tests/fuzz/dictionaryFuzzer.cpp),
// shared with the unit test that re-runs its regression inputs in the normal
// build (tests/unit/FuzzRegressionTest.cpp): Dictionary::readString on the
// input, then typed look-ups of every keyword it finds, all the way down.
// isph::FatalError is the expected outcome for bad input and is caught here;
// any other exception, a crash, a hang or a sanitizer report is a bug.
#include "core/FatalError.hpp"
#include "dictionary/Dictionary.hpp"
#include "dictionary/DictionaryParser.hpp"

#include <Eigen/Core>

#include <cstddef>
#include <filesystem>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace isph::fuzz
{

// Whether every #include, #includeIfPresent and #includeEtc in `text` names a
// relative path without "..": the fuzzer reads no file outside the (empty)
// base folder and the etc folders.  Decided on the parser's own tokens, so
// that it sees what the parser will see.
inline bool includesStayInside(const std::string& text)
{
    using Token = DictionaryParser::Token;
    std::vector<Token> tokens;
    try
    {
        tokens = DictionaryParser::tokenize(text, "fuzz");
    }
    catch (const FatalError&)
    {
        return true; // the parser stops at the same place, before any #include
    }
    for (std::size_t i = 0; i + 1 < tokens.size(); ++i)
    {
        if (tokens[i].kind != Token::Kind::directive || tokens[i].text.rfind("#include", 0) != 0)
        {
            continue;
        }
        const std::string& name = tokens[i + 1].text;
        const std::filesystem::path path(name);
        if (path.is_absolute() || (!name.empty() && name[0] == '~'))
        {
            return false;
        }
        for (const std::filesystem::path& part : path)
        {
            if (part == "..")
            {
                return false;
            }
        }
    }
    return true;
}

namespace detail
{

template <class T> void tryGet(const Dictionary& dict, const std::string& keyword)
{
    try
    {
        (void)dict.get<T>(keyword);
    }
    catch (const FatalError&)
    {
    }
}

// Typed look-ups of every keyword, sub-dictionaries 8 deep, at
// most `budget` keywords in all.
inline void lookUpEverything(const Dictionary& dict, int depth, std::size_t& budget)
{
    std::ostringstream sink;
    dict.warnUnknownKeywords({"type", "value", "endTime", "spacing", "writeFormat"}, sink);
    try
    {
        (void)dict.entry("endTme"); // missing: "did you mean" over the keywords
    }
    catch (const FatalError&)
    {
    }
    for (const std::string& keyword : dict.keywords())
    {
        if (budget == 0)
        {
            return;
        }
        --budget;
        (void)dict.found(keyword);
        (void)dict.location(keyword);
        const DictEntry& entry = dict.entry(keyword);
        for (const DictValue& value : entry.values)
        {
            (void)value.describe();
        }
        if (dict.isDict(keyword))
        {
            if (depth < 8)
            {
                lookUpEverything(dict.subDict(keyword), depth + 1, budget);
            }
            continue;
        }
        // The look-ups that fit the value's kind, and one that (mostly) does
        // not, chosen by the keyword's position: each error path is reached
        // without throwing a dozen exceptions a keyword (slow under ASan).
        using VK = DictValue::Kind;
        const VK kind = entry.values.empty() ? VK::word : entry.values.back().kind;
        if (kind == VK::number)
        {
            tryGet<double>(dict, keyword);
            tryGet<int>(dict, keyword);
            tryGet<long>(dict, keyword);
        }
        else if (kind == VK::word || kind == VK::string)
        {
            tryGet<bool>(dict, keyword);
            tryGet<std::string>(dict, keyword);
            try
            {
                (void)dict.getWord(keyword, {"yes", "no", "ascii", "binary", "auto"});
            }
            catch (const FatalError&)
            {
            }
        }
        else
        {
            tryGet<Eigen::Vector3d>(dict, keyword);
            tryGet<Eigen::Vector2d>(dict, keyword);
            tryGet<std::vector<double>>(dict, keyword);
            tryGet<std::vector<Eigen::Vector3d>>(dict, keyword);
            tryGet<std::vector<std::vector<double>>>(dict, keyword);
            tryGet<std::vector<std::string>>(dict, keyword);
        }
        switch ((keyword.size() + static_cast<std::size_t>(depth) + budget) % 8)
        {
        case 0:
            tryGet<double>(dict, keyword);
            break;
        case 1:
            tryGet<long>(dict, keyword);
            break;
        case 2:
            tryGet<bool>(dict, keyword);
            break;
        case 3:
            tryGet<Eigen::Vector3d>(dict, keyword);
            break;
        case 4:
            tryGet<std::vector<std::vector<double>>>(dict, keyword);
            break;
        case 5:
            try
            {
                (void)dict.subDict(keyword); // not a sub-dictionary: an error
            }
            catch (const FatalError&)
            {
            }
            break;
        case 6:
            tryGet<std::string>(dict, keyword);
            break;
        default:
            try
            {
                (void)dict.getOrDefault<int>(keyword, 1);
            }
            catch (const FatalError&)
            {
            }
        }
    }
}

} // namespace detail

// One fuzz input: parsed with #include relative to `baseDir` (an empty
// folder), then looked up.  Returns false for an input the fuzzer skips
// (an #include that would leave the base folder, see includesStayInside).
// The FatalError's message, if any, goes to `message`.
inline bool runDictionaryCase(const std::string& text, const std::filesystem::path& baseDir,
                              std::string* message = nullptr)
{
    if (!includesStayInside(text))
    {
        return false;
    }
    try
    {
        const Dictionary dict = Dictionary::readString(text, "fuzz", baseDir);
        std::size_t budget = 2000;
        detail::lookUpEverything(dict, 0, budget);
    }
    catch (const FatalError& e)
    {
        if (message != nullptr)
        {
            *message = e.what();
        }
    }
    return true;
}

} // namespace isph::fuzz
