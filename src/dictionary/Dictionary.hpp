#pragma once
// An OpenFOAM-format dictionary: FoamFile header, comments, keyword-value
// entries, nested sub-dictionaries, lists, vectors, dimension sets, #include
// and $name substitution.  Typed look-ups report bad input as FatalError with
// the file, the line, the keyword and what was expected, e.g.
//   system/controlDict:12: keyword 'endTime': expected a number, found 'abc'
#include <Eigen/Core>

#include <filesystem>
#include <iosfwd>
#include <map>
#include <memory>
#include <set>
#include <string>
#include <vector>

namespace isph
{

class Dictionary;

// One parsed value: a number, a word (unquoted, incl. yes/no), a quoted string,
// a list "( ... )", or a dimension set "[0 1 -2 0 0 0 0]".  Keeps the line it
// started on so that errors can point at it.
struct DictValue
{
    enum class Kind
    {
        number,
        word,
        string,
        list,
        dimensions
    };
    Kind kind = Kind::word;
    double number = 0;
    std::string text;             // word/string text; for a number, the text as written
    std::vector<DictValue> items; // list items or dimension exponents
    int line = 0;

    std::string describe() const; // as written, for "found '...'" in messages
};

// A keyword's entry: either a sub-dictionary or a sequence of values
// (usually one: "endTime 2;"; several for "nu [0 2 -1 0 0 0 0] 1e-3;").
struct DictEntry
{
    std::string keyword;
    int line = 0;
    std::vector<DictValue> values;
    std::shared_ptr<Dictionary> dict; // non-null for a sub-dictionary
};

class Dictionary
{
public:
    Dictionary() = default;

    // Parses a file; the file name as given is used in messages.
    static Dictionary readFile(const std::filesystem::path& file);
    // Parses text; sourceName stands for the file in messages; #include paths
    // are relative to baseDir.
    static Dictionary readString(const std::string& text, const std::string& sourceName,
                                 const std::filesystem::path& baseDir = ".");

    // "system/controlDict" or "system/particleSetupDict/fluid/column"
    const std::string& name() const { return name_; }
    const std::string& fileName() const { return file_; }

    bool found(const std::string& keyword) const;
    bool isDict(const std::string& keyword) const;
    // Keywords in file order (FoamFile header excluded).
    std::vector<std::string> keywords() const;

    const DictEntry& entry(const std::string& keyword) const;    // FatalError if missing
    const Dictionary& subDict(const std::string& keyword) const; // FatalError if missing/not a dict
    // "file:line" of the keyword, for callers' own messages.
    std::string location(const std::string& keyword) const;

    // Typed look-ups.  T is one of: double, int, long, bool, std::string (word
    // or quoted string), Eigen::Vector3d (a 2- or 3-component vector; a
    // 2-component one gets z = 0), Eigen::Vector2d, std::vector<double>,
    // std::vector<Eigen::Vector3d>, std::vector<std::vector<double>>,
    // std::vector<std::string>.  When the entry has several values (a dimension
    // set and then the value), the last value is the one converted.
    template <class T> T get(const std::string& keyword) const;
    template <class T> T getOrDefault(const std::string& keyword, const T& deflt) const;

    // A word that must be one of the allowed values (error lists them).
    std::string getWord(const std::string& keyword, const std::vector<std::string>& allowed) const;
    std::string getWordOrDefault(const std::string& keyword,
                                 const std::vector<std::string>& allowed,
                                 const std::string& deflt) const;

    // Warns (to `out`) once for each keyword not in `known`, with the nearest
    // known one:  "--> Warning: system/controlDict:5: unknown keyword 'endtime'
    // in system/controlDict - did you mean 'endTime'?"
    void warnUnknownKeywords(const std::set<std::string>& known, std::ostream& out) const;

    // Builders for dictionaries made in code (tests, generated cases).
    void set(const std::string& keyword, DictEntry entry);

private:
    friend class DictionaryParser;
    std::string name_;
    std::string file_;
    std::vector<DictEntry> entries_;
    // The file each entry was read from when it is not file_ (#include).
    std::map<std::string, std::string> entryFiles_;
    const std::string& entryFile(const std::string& keyword) const;
};

} // namespace isph
