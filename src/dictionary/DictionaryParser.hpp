#pragma once
// Tokenizer and parser for OpenFOAM-format dictionaries (internal to the
// dictionary module; use Dictionary::readFile / readString).
#include "dictionary/Dictionary.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace isph
{

class DictionaryParser
{
public:
    // Parses `text` into `dict` (whose name and file are set to sourceName).
    // `canonical` is the file's canonical path when the text was read from a
    // file (for #include cycle detection), else empty.
    static void parse(Dictionary& dict, const std::string& text, const std::string& sourceName,
                      const std::filesystem::path& baseDir, const std::filesystem::path& canonical);

    // Adds or replaces an entry; a sub-dictionary replacing a sub-dictionary
    // is merged into it (OpenFOAM's default #inputMode merge).
    static void addEntry(Dictionary& dict, DictEntry entry, const std::string& file);

    // A deep copy of `src` renamed to `name` (sub-dictionaries renamed below it).
    static std::shared_ptr<Dictionary> deepCopy(const Dictionary& src, const std::string& name);

    struct Token
    {
        enum class Kind
        {
            word,
            number,
            string,
            punct,     // one of { } ( ) [ ] ;
            directive, // #include, #inputMode, ...
            variable,  // $name (text is the name)
            end
        };
        Kind kind = Kind::end;
        std::string text;
        double number = 0;
        int line = 0;
        bool glued = false; // no white space or comment before it
    };

    static std::vector<Token> tokenize(const std::string& text, const std::string& file);

private:
    struct IncludeFrame
    {
        std::string display;
        std::filesystem::path canonical;
    };
    struct Context
    {
        std::vector<IncludeFrame> chain;
        std::vector<Dictionary*> scopes;
        int nesting = 0;        // open lists, sub-dictionaries and N{...}, across #include
        std::size_t copied = 0; // estimated bytes that N{...} and $name copies made
    };

    DictionaryParser(std::vector<Token> tokens, std::string file, std::filesystem::path baseDir,
                     Context& context, bool included);

    const Token& peek() const { return tokens_[pos_]; }
    const Token& next();
    int lastLine() const { return pos_ > 0 ? tokens_[pos_ - 1].line : 1; }
    std::string at(int line) const;
    [[noreturn]] void fail(int line, const std::string& message) const;
    [[noreturn]] void failEof(const std::string& what, int openLine) const;

    void parseEntries(Dictionary& dict, bool inBraces, int openLine);
    void parseEntry(Dictionary& dict, const Token& keyword);
    void parseDirective(Dictionary& dict, const Token& directive);
    void parseInclude(Dictionary& dict, const Token& directive, bool optional);
    // #includeEtc "caseDicts/...": the file in the first of etcDirectories() that has it.
    void parseIncludeEtc(Dictionary& dict, const Token& directive);
    void includeFile(Dictionary& dict, const Token& directive, const std::filesystem::path& path,
                     bool optional);
    void copyDictionary(Dictionary& dict, const Token& variable);
    void parseValue(std::vector<DictValue>& out, bool inList);
    DictValue parseList(int openLine);
    DictValue parseDimensions(int openLine);
    const DictEntry* lookUp(const std::string& name) const;
    // Bounds on what a few bytes of input can make the parser do: nesting
    // (each level is a recursion) and the values copied by N{...} and $name
    // (which can double at each step).  FatalError past either.
    void openNesting(int line, const char* bracket);
    void closeNesting() { --context_.nesting; }
    void charge(int line, std::size_t bytes, const std::string& what);
    static std::size_t sizeOf(const DictValue& value);
    static std::size_t sizeOf(const Dictionary& dict);

    std::vector<Token> tokens_;
    std::size_t pos_ = 0;
    std::string file_;
    std::filesystem::path baseDir_;
    Context& context_;
    bool included_;
    int depth_ = 0; // sub-dictionary nesting within this file
};

} // namespace isph
