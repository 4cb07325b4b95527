#include "dictionary/Dictionary.hpp"

#include "core/FatalError.hpp"
#include "dictionary/DictionaryParser.hpp"
#include "dictionary/EditDistance.hpp"

#include <cerrno>
#include <climits>
#include <cmath>
#include <cstring>
#include <fstream>
#include <limits>
#include <ostream>
#include <sstream>

namespace isph
{

namespace fs = std::filesystem;

// ---------------------------------------------------------------------------
// DictValue
// ---------------------------------------------------------------------------

std::string DictValue::describe() const
{
    switch (kind)
    {
    case Kind::number:
    case Kind::word:
        return text;
    case Kind::string:
    {
        std::string s = "\"";
        for (char c : text)
        {
            if (c == '"' || c == '\\')
            {
                s += '\\';
            }
            s += c;
        }
        return s + "\"";
    }
    case Kind::list:
    case Kind::dimensions:
    {
        std::string s = kind == Kind::list ? "(" : "[";
        for (std::size_t i = 0; i < items.size(); ++i)
        {
            s += (i > 0 ? " " : "") + items[i].describe();
        }
        return s + (kind == Kind::list ? ")" : "]");
    }
    }
    return text;
}

// ---------------------------------------------------------------------------
// Reading
// ---------------------------------------------------------------------------

Dictionary Dictionary::readFile(const fs::path& file)
{
    std::error_code ec;
    std::ifstream in;
    if (!fs::is_directory(file, ec))
    {
        in.open(file, std::ios::binary);
    }
    if (!in)
    {
        const int err = errno;
        const std::string reason = fs::is_directory(file, ec) ? "is a directory"
                                   : err != 0                 ? std::strerror(err)
                                                              : "cannot be read";
        throw FatalError("cannot open dictionary file '" + file.string() + "': " + reason);
    }
    std::ostringstream text;
    text << in.rdbuf();
    fs::path base = file.parent_path();
    if (base.empty())
    {
        base = ".";
    }
    Dictionary dict;
    DictionaryParser::parse(dict, text.str(), file.string(), base, fs::weakly_canonical(file, ec));
    return dict;
}

Dictionary Dictionary::readString(const std::string& text, const std::string& sourceName,
                                  const fs::path& baseDir)
{
    Dictionary dict;
    DictionaryParser::parse(dict, text, sourceName, baseDir, fs::path());
    return dict;
}

// ---------------------------------------------------------------------------
// Look-ups
// ---------------------------------------------------------------------------

const std::string& Dictionary::entryFile(const std::string& keyword) const
{
    const auto it = entryFiles_.find(keyword);
    return it == entryFiles_.end() ? file_ : it->second;
}

bool Dictionary::found(const std::string& keyword) const
{
    for (const DictEntry& e : entries_)
    {
        if (e.keyword == keyword)
        {
            return true;
        }
    }
    return false;
}

bool Dictionary::isDict(const std::string& keyword) const
{
    for (const DictEntry& e : entries_)
    {
        if (e.keyword == keyword)
        {
            return e.dict != nullptr;
        }
    }
    return false;
}

std::vector<std::string> Dictionary::keywords() const
{
    std::vector<std::string> result;
    for (const DictEntry& e : entries_)
    {
        if (e.keyword != "FoamFile")
        {
            result.push_back(e.keyword);
        }
    }
    return result;
}

const DictEntry& Dictionary::entry(const std::string& keyword) const
{
    for (const DictEntry& e : entries_)
    {
        if (e.keyword == keyword)
        {
            return e;
        }
    }
    std::string message =
        file_ + ": keyword '" + keyword + "' is missing from dictionary '" + name_ + "'";
    const std::string suggestion = nearestMatch(keyword, keywords());
    if (!suggestion.empty())
    {
        message += " - did you mean '" + suggestion + "'?";
    }
    throw FatalError(message);
}

const Dictionary& Dictionary::subDict(const std::string& keyword) const
{
    const DictEntry& e = entry(keyword);
    if (!e.dict)
    {
        std::string found = e.values.empty() ? std::string("an empty entry")
                                             : "'" + e.values.back().describe() + "'";
        throw FatalError(location(keyword) + ": keyword '" + keyword +
                         "': expected a sub-dictionary { ... }, found " + found);
    }
    return *e.dict;
}

std::string Dictionary::location(const std::string& keyword) const
{
    const DictEntry& e = entry(keyword);
    return entryFile(keyword) + ":" + std::to_string(e.line);
}

void Dictionary::set(const std::string& keyword, DictEntry newEntry)
{
    newEntry.keyword = keyword;
    if (newEntry.dict && newEntry.dict->name_.empty())
    {
        newEntry.dict->name_ = name_ + "/" + keyword;
        newEntry.dict->file_ = file_;
    }
    entryFiles_.erase(keyword);
    for (DictEntry& e : entries_)
    {
        if (e.keyword == keyword)
        {
            e = std::move(newEntry);
            return;
        }
    }
    entries_.push_back(std::move(newEntry));
}

// ---------------------------------------------------------------------------
// Typed conversions
// ---------------------------------------------------------------------------

namespace
{

// Where a value came from, for messages: "file:line: keyword 'k'[, item i]: "
struct Where
{
    const std::string& file;
    std::string label;

    [[noreturn]] void fail(const DictValue& v, const std::string& expected) const
    {
        std::string found = v.describe();
        if (found.size() > 60)
        {
            found = found.substr(0, 57) + "...";
        }
        throw FatalError(file + ":" + std::to_string(v.line) + ": " + label + ": expected " +
                         expected + ", found '" + found + "'");
    }
    Where item(std::size_t i) const { return {file, label + ", item " + std::to_string(i + 1)}; }
};

template <class T> struct Convert;

template <> struct Convert<double>
{
    static constexpr const char* expected = "a number";
    static double from(const DictValue& v, const Where& w)
    {
        if (v.kind != DictValue::Kind::number)
        {
            w.fail(v, expected);
        }
        return v.number;
    }
};

template <class I> I toInteger(const DictValue& v, const Where& w, const char* expected)
{
    const double x = v.number;
    // [min, -min): both bounds are powers of two, exact as doubles (max is
    // not for a 64-bit I: it rounds up to 2^63, which does not fit).
    const double lowest = static_cast<double>(std::numeric_limits<I>::min());
    if (v.kind != DictValue::Kind::number || std::floor(x) != x || x < lowest || x >= -lowest)
    {
        w.fail(v, expected);
    }
    return static_cast<I>(x);
}

template <> struct Convert<int>
{
    static constexpr const char* expected = "an integer";
    static int from(const DictValue& v, const Where& w) { return toInteger<int>(v, w, expected); }
};

template <> struct Convert<long>
{
    static constexpr const char* expected = "an integer";
    static long from(const DictValue& v, const Where& w) { return toInteger<long>(v, w, expected); }
};

template <> struct Convert<bool>
{
    static constexpr const char* expected = "a boolean (yes/no/on/off/true/false)";
    static bool from(const DictValue& v, const Where& w)
    {
        if (v.kind == DictValue::Kind::word)
        {
            if (v.text == "yes" || v.text == "on" || v.text == "true")
            {
                return true;
            }
            if (v.text == "no" || v.text == "off" || v.text == "false")
            {
                return false;
            }
        }
        w.fail(v, expected);
    }
};

template <> struct Convert<std::string>
{
    static constexpr const char* expected = "a word or a quoted string";
    static std::string from(const DictValue& v, const Where& w)
    {
        if (v.kind != DictValue::Kind::word && v.kind != DictValue::Kind::string)
        {
            w.fail(v, expected);
        }
        return v.text;
    }
};

bool allNumbers(const DictValue& v)
{
    for (const DictValue& item : v.items)
    {
        if (item.kind != DictValue::Kind::number)
        {
            return false;
        }
    }
    return true;
}

template <> struct Convert<Eigen::Vector3d>
{
    static constexpr const char* expected = "a vector of 3 (or 2) numbers, e.g. (0 -9.81 0)";
    static Eigen::Vector3d from(const DictValue& v, const Where& w)
    {
        if (v.kind != DictValue::Kind::list || (v.items.size() != 2 && v.items.size() != 3) ||
            !allNumbers(v))
        {
            w.fail(v, expected);
        }
        return {v.items[0].number, v.items[1].number,
                v.items.size() == 3 ? v.items[2].number : 0.0};
    }
};

template <> struct Convert<Eigen::Vector2d>
{
    static constexpr const char* expected = "a vector of 2 numbers (x y), or (x y 0)";
    static Eigen::Vector2d from(const DictValue& v, const Where& w)
    {
        if (v.kind != DictValue::Kind::list || (v.items.size() != 2 && v.items.size() != 3) ||
            !allNumbers(v) || (v.items.size() == 3 && v.items[2].number != 0.0))
        {
            w.fail(v, expected);
        }
        return {v.items[0].number, v.items[1].number};
    }
};

template <class E> struct ListOf
{
    static std::vector<E> from(const DictValue& v, const Where& w, const std::string& expected)
    {
        if (v.kind != DictValue::Kind::list)
        {
            w.fail(v, expected);
        }
        std::vector<E> result;
        result.reserve(v.items.size());
        for (std::size_t i = 0; i < v.items.size(); ++i)
        {
            result.push_back(Convert<E>::from(v.items[i], w.item(i)));
        }
        return result;
    }
};

template <> struct Convert<std::vector<double>>
{
    static constexpr const char* expected = "a list of numbers ( ... )";
    static std::vector<double> from(const DictValue& v, const Where& w)
    {
        return ListOf<double>::from(v, w, expected);
    }
};

template <> struct Convert<std::vector<std::string>>
{
    static constexpr const char* expected = "a list of words ( ... )";
    static std::vector<std::string> from(const DictValue& v, const Where& w)
    {
        return ListOf<std::string>::from(v, w, expected);
    }
};

template <> struct Convert<std::vector<Eigen::Vector3d>>
{
    static constexpr const char* expected = "a list of vectors ((x y z) ...)";
    static std::vector<Eigen::Vector3d> from(const DictValue& v, const Where& w)
    {
        return ListOf<Eigen::Vector3d>::from(v, w, expected);
    }
};

template <> struct Convert<std::vector<std::vector<double>>>
{
    static constexpr const char* expected = "a list of lists of numbers ((a b) ...)";
    static std::vector<std::vector<double>> from(const DictValue& v, const Where& w)
    {
        return ListOf<std::vector<double>>::from(v, w, expected);
    }
};

} // namespace

template <class T> T Dictionary::get(const std::string& keyword) const
{
    const DictEntry& e = entry(keyword);
    const std::string& file = entryFile(keyword);
    if (e.dict)
    {
        throw FatalError(file + ":" + std::to_string(e.line) + ": keyword '" + keyword +
                         "': expected " + Convert<T>::expected + ", found a sub-dictionary");
    }
    if (e.values.empty())
    {
        throw FatalError(file + ":" + std::to_string(e.line) + ": keyword '" + keyword +
                         "': expected " + Convert<T>::expected + ", found no value");
    }
    return Convert<T>::from(e.values.back(), Where{file, "keyword '" + keyword + "'"});
}

template <class T> T Dictionary::getOrDefault(const std::string& keyword, const T& deflt) const
{
    return found(keyword) ? get<T>(keyword) : deflt;
}

#define ISPH_DICTIONARY_GET(T)                                                                     \
    template T Dictionary::get<T>(const std::string&) const;                                       \
    template T Dictionary::getOrDefault<T>(const std::string&, const T&) const;

ISPH_DICTIONARY_GET(double)
ISPH_DICTIONARY_GET(int)
ISPH_DICTIONARY_GET(long)
ISPH_DICTIONARY_GET(bool)
ISPH_DICTIONARY_GET(std::string)
ISPH_DICTIONARY_GET(Eigen::Vector3d)
ISPH_DICTIONARY_GET(Eigen::Vector2d)
ISPH_DICTIONARY_GET(std::vector<double>)
ISPH_DICTIONARY_GET(std::vector<Eigen::Vector3d>)
ISPH_DICTIONARY_GET(std::vector<std::vector<double>>)
ISPH_DICTIONARY_GET(std::vector<std::string>)

#undef ISPH_DICTIONARY_GET

std::string Dictionary::getWord(const std::string& keyword,
                                const std::vector<std::string>& allowed) const
{
    const std::string word = get<std::string>(keyword);
    for (const std::string& a : allowed)
    {
        if (a == word)
        {
            return word;
        }
    }
    std::string list;
    for (const std::string& a : allowed)
    {
        list += (list.empty() ? "" : " ") + a;
    }
    const DictEntry& e = entry(keyword);
    std::string message = entryFile(keyword) + ":" + std::to_string(e.values.back().line) +
                          ": keyword '" + keyword + "': expected one of (" + list + "), found '" +
                          word + "'";
    const std::string suggestion = nearestMatch(word, allowed);
    if (!suggestion.empty())
    {
        message += " - did you mean '" + suggestion + "'?";
    }
    throw FatalError(message);
}

std::string Dictionary::getWordOrDefault(const std::string& keyword,
                                         const std::vector<std::string>& allowed,
                                         const std::string& deflt) const
{
    return found(keyword) ? getWord(keyword, allowed) : deflt;
}

void Dictionary::warnUnknownKeywords(const std::set<std::string>& known, std::ostream& out) const
{
    const std::vector<std::string> candidates(known.begin(), known.end());
    for (const std::string& keyword : keywords())
    {
        if (known.count(keyword) != 0)
        {
            continue;
        }
        out << "--> Warning: " << location(keyword) << ": unknown keyword '" << keyword << "' in "
            << name_;
        const std::string suggestion = nearestMatch(keyword, candidates);
        if (!suggestion.empty())
        {
            out << " - did you mean '" << suggestion << "'?";
        }
        out << '\n';
    }
}

} // namespace isph
