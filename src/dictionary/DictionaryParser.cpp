#include "dictionary/DictionaryParser.hpp"

#include "dictionary/EtcDirectories.hpp"

#include "core/FatalError.hpp"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>

namespace isph
{

namespace fs = std::filesystem;
using Token = DictionaryParser::Token;
using Kind = Token::Kind;

namespace
{

// Deeper nesting than any real dictionary has; each level is a recursion of
// the parser (and of every walk over the result), so the limit keeps a small
// input from overflowing the stack.
constexpr int maxNesting = 128;
// What N{...} and $name may copy in all: a few such copies inside one another
// grow exponentially, a real dictionary copies a few kilobytes.
constexpr std::size_t maxCopiedBytes = std::size_t(16) << 20;

bool isPunct(char c)
{
    return std::strchr("{}()[];", c) != nullptr && c != '\0';
}

bool isSpace(char c)
{
    return std::isspace(static_cast<unsigned char>(c)) != 0;
}

bool startsNumber(const std::string& w)
{
    const char c = w[0];
    if (std::isdigit(static_cast<unsigned char>(c)))
    {
        return true;
    }
    return (c == '-' || c == '+' || c == '.') && w.size() > 1;
}

std::string describeToken(const Token& t)
{
    switch (t.kind)
    {
    case Kind::string:
        return "\"" + t.text + "\"";
    case Kind::variable:
        return "$" + t.text;
    case Kind::end:
        return "end of file";
    default:
        return t.text;
    }
}

void setLine(DictValue& v, int line)
{
    v.line = line;
    for (DictValue& item : v.items)
    {
        setLine(item, line);
    }
}

bool isPunct(const Token& t, const char* text)
{
    return t.kind == Kind::punct && t.text == text;
}

} // namespace

// ---------------------------------------------------------------------------
// Tokenizer
// ---------------------------------------------------------------------------

std::vector<Token> DictionaryParser::tokenize(const std::string& s, const std::string& file)
{
    auto where = [&file](int line) { return file + ":" + std::to_string(line) + ": "; };
    std::vector<Token> out;
    const std::size_t n = s.size();
    std::size_t i = 0;
    int line = 1;
    for (;;)
    {
        const std::size_t tokenStart = i;
        // White space and comments.
        while (i < n)
        {
            const char c = s[i];
            if (c == '\n')
            {
                ++line;
                ++i;
            }
            else if (isSpace(c))
            {
                ++i;
            }
            else if (c == '/' && i + 1 < n && s[i + 1] == '/')
            {
                while (i < n && s[i] != '\n')
                {
                    ++i;
                }
            }
            else if (c == '/' && i + 1 < n && s[i + 1] == '*')
            {
                const int start = line;
                i += 2;
                bool closed = false;
                while (i < n)
                {
                    if (s[i] == '*' && i + 1 < n && s[i + 1] == '/')
                    {
                        i += 2;
                        closed = true;
                        break;
                    }
                    if (s[i] == '\n')
                    {
                        ++line;
                    }
                    ++i;
                }
                if (!closed)
                {
                    throw FatalError(where(start) +
                                     "unterminated comment: '/*' is never closed by '*/'");
                }
            }
            else
            {
                break;
            }
        }

        Token t;
        t.line = line;
        t.glued = i == tokenStart && !out.empty();
        if (i >= n)
        {
            t.kind = Kind::end;
            out.push_back(t);
            return out;
        }
        const char c = s[i];
        if (isPunct(c))
        {
            t.kind = Kind::punct;
            t.text = std::string(1, c);
            ++i;
        }
        else if (c == '"')
        {
            t.kind = Kind::string;
            ++i;
            for (;;)
            {
                if (i >= n)
                {
                    throw FatalError(where(t.line) + "unterminated string: '\"' is never closed");
                }
                const char d = s[i];
                if (d == '\\' && i + 1 < n && (s[i + 1] == '"' || s[i + 1] == '\\'))
                {
                    t.text += s[i + 1];
                    i += 2;
                }
                else if (d == '"')
                {
                    ++i;
                    break;
                }
                else
                {
                    if (d == '\n')
                    {
                        ++line;
                    }
                    t.text += d;
                    ++i;
                }
            }
        }
        else if (c == '$' && i + 1 < n && s[i + 1] == '{')
        {
            const std::size_t close = s.find('}', i + 2);
            if (close == std::string::npos || s.find('\n', i) < close)
            {
                throw FatalError(where(line) +
                                 "unterminated variable: '${' is never closed by '}'");
            }
            t.kind = Kind::variable;
            t.text = s.substr(i + 2, close - i - 2);
            i = close + 1;
        }
        else
        {
            // A word, number, directive or variable: up to a delimiter.  Words
            // that start with a letter may hold balanced parentheses, as in
            // div(phi,U); unbalanced ones end the word at the first '('.
            const std::size_t start = i;
            const bool canNest = std::isalpha(static_cast<unsigned char>(c)) || c == '_';
            std::size_t firstParen = std::string::npos;
            int depth = 0;
            while (i < n)
            {
                const char d = s[i];
                if (isSpace(d) || d == '"' || d == ';' || d == '{' || d == '}' || d == '[' ||
                    d == ']')
                {
                    break;
                }
                if (d == '/' && i + 1 < n && (s[i + 1] == '/' || s[i + 1] == '*'))
                {
                    break;
                }
                if (d == '(')
                {
                    if (!canNest)
                    {
                        break;
                    }
                    if (firstParen == std::string::npos)
                    {
                        firstParen = i;
                    }
                    ++depth;
                }
                else if (d == ')')
                {
                    if (depth == 0)
                    {
                        break;
                    }
                    --depth;
                }
                ++i;
            }
            if (depth != 0)
            {
                i = firstParen;
            }
            const std::string w = s.substr(start, i - start);
            if (w[0] == '#')
            {
                t.kind = Kind::directive;
                t.text = w;
            }
            else if (w[0] == '$')
            {
                if (w.size() == 1)
                {
                    throw FatalError(where(line) + "expected a variable name after '$'");
                }
                t.kind = Kind::variable;
                t.text = w.substr(1);
            }
            else
            {
                t.kind = Kind::word;
                t.text = w;
                if (startsNumber(w))
                {
                    char* endPtr = nullptr;
                    const double x = std::strtod(w.c_str(), &endPtr);
                    if (endPtr == w.c_str() + w.size())
                    {
                        t.kind = Kind::number;
                        t.number = x;
                    }
                }
            }
        }
        out.push_back(std::move(t));
    }
}

// ---------------------------------------------------------------------------
// Parser
// ---------------------------------------------------------------------------

DictionaryParser::DictionaryParser(std::vector<Token> tokens, std::string file, fs::path baseDir,
                                   Context& context, bool included)
    : tokens_(std::move(tokens)), file_(std::move(file)), baseDir_(std::move(baseDir)),
      context_(context), included_(included)
{
}

void DictionaryParser::parse(Dictionary& dict, const std::string& text,
                             const std::string& sourceName, const fs::path& baseDir,
                             const fs::path& canonical)
{
    dict.name_ = sourceName;
    dict.file_ = sourceName;
    Context context;
    context.chain.push_back({sourceName, canonical});
    context.scopes.push_back(&dict);
    DictionaryParser parser(tokenize(text, sourceName), sourceName, baseDir, context, false);
    parser.parseEntries(dict, false, 0);
}

const Token& DictionaryParser::next()
{
    const Token& t = tokens_[pos_];
    if (t.kind != Kind::end)
    {
        ++pos_;
    }
    return t;
}

std::string DictionaryParser::at(int line) const
{
    return file_ + ":" + std::to_string(line) + ": ";
}

void DictionaryParser::fail(int line, const std::string& message) const
{
    throw FatalError(at(line) + message);
}

void DictionaryParser::failEof(const std::string& what, int openLine) const
{
    throw FatalError(file_ + ": unexpected end of file: '" + what + "' opened at line " +
                     std::to_string(openLine) + " is not closed");
}

void DictionaryParser::parseEntries(Dictionary& dict, bool inBraces, int openLine)
{
    for (;;)
    {
        const Token& t = next();
        switch (t.kind)
        {
        case Kind::end:
            if (inBraces)
            {
                failEof("{", openLine);
            }
            return;
        case Kind::punct:
            if (t.text == "}")
            {
                if (!inBraces)
                {
                    fail(t.line, "unmatched '}'");
                }
                return;
            }
            if (t.text == ";")
            {
                break; // a stray ';' is harmless
            }
            if (t.text == ")" || t.text == "]")
            {
                fail(t.line, "unmatched '" + t.text + "'");
            }
            fail(t.line, "expected a keyword, found '" + t.text + "'");
        case Kind::directive:
            parseDirective(dict, t);
            break;
        case Kind::variable:
            copyDictionary(dict, t);
            break;
        case Kind::number:
            fail(t.line, "expected a keyword, found '" + t.text + "'");
        case Kind::word:
        case Kind::string:
            parseEntry(dict, t);
            break;
        }
    }
}

void DictionaryParser::parseEntry(Dictionary& dict, const Token& keyword)
{
    const std::string label = "keyword '" + keyword.text + "'";
    DictEntry entry;
    entry.keyword = keyword.text;
    entry.line = keyword.line;

    if (isPunct(peek(), "{"))
    {
        const Token& open = next();
        auto sub = std::make_shared<Dictionary>();
        sub->name_ = dict.name_ + "/" + keyword.text;
        sub->file_ = file_;
        context_.scopes.push_back(sub.get());
        ++depth_;
        openNesting(open.line, "{");
        parseEntries(*sub, true, open.line);
        closeNesting();
        --depth_;
        context_.scopes.pop_back();
        if (included_ && depth_ == 0 && keyword.text == "FoamFile")
        {
            return; // an included file's own header
        }
        entry.dict = sub;
        addEntry(dict, std::move(entry), file_);
        return;
    }

    for (;;)
    {
        const Token& t = peek();
        if (t.kind == Kind::end)
        {
            fail(keyword.line, label + ": missing ';' at the end of the file");
        }
        if (t.kind == Kind::punct)
        {
            if (t.text == ";")
            {
                next();
                break;
            }
            if (t.text == "}")
            {
                fail(keyword.line,
                     label + ": missing ';' before '}' on line " + std::to_string(t.line));
            }
            if (t.text == "{")
            {
                fail(t.line, label + ": unexpected '{' after a value (missing ';'?)");
            }
            if (t.text == ")" || t.text == "]")
            {
                fail(t.line, "unmatched '" + t.text + "'");
            }
        }
        const bool startsEntry =
            t.kind == Kind::word || t.kind == Kind::string || t.kind == Kind::variable;
        if (t.kind == Kind::directive ||
            (startsEntry && !entry.values.empty() && t.line > lastLine()))
        {
            fail(keyword.line, label + ": missing ';' before '" + describeToken(t) + "' on line " +
                                   std::to_string(t.line));
        }
        parseValue(entry.values, false);
    }
    addEntry(dict, std::move(entry), file_);
}

void DictionaryParser::parseValue(std::vector<DictValue>& out, bool inList)
{
    const Token& t = next();
    DictValue v;
    v.line = t.line;
    switch (t.kind)
    {
    case Kind::number:
    {
        const Token& p = peek();
        // A count before a list: "3(1 2 3)", or at the top of an entry also
        // "3 (1 2 3)" and the count on its own line.  Inside a list only the
        // glued form counts, so that "(0 (1 2 3))" stays a number and a vector.
        const bool isCount = (!inList || p.glued) && t.number >= 0 && t.number < 1e9 &&
                             std::floor(t.number) == t.number &&
                             t.text.find_first_of(".eE") == std::string::npos;
        if (isCount && isPunct(p, "("))
        {
            const Token& open = next();
            DictValue list = parseList(open.line);
            if (list.items.size() != static_cast<std::size_t>(t.number))
            {
                fail(t.line, "the list declares " + t.text + " items but has " +
                                 std::to_string(list.items.size()));
            }
            list.line = t.line;
            out.push_back(std::move(list));
            return;
        }
        if (isCount && isPunct(p, "{"))
        {
            // Uniform list: N{value}
            const Token& open = next();
            std::vector<DictValue> one;
            if (peek().kind == Kind::end)
            {
                failEof("{", open.line);
            }
            openNesting(open.line, "{");
            parseValue(one, true);
            closeNesting();
            if (!isPunct(peek(), "}") || one.size() != 1)
            {
                fail(open.line, "a uniform list " + t.text + "{...} holds exactly one value");
            }
            next();
            const auto count = static_cast<std::size_t>(t.number);
            charge(t.line, count * sizeOf(one.front()), "the uniform list " + t.text + "{...}");
            v.kind = DictValue::Kind::list;
            v.items.assign(count, one.front());
            out.push_back(std::move(v));
            return;
        }
        v.kind = DictValue::Kind::number;
        v.number = t.number;
        v.text = t.text;
        out.push_back(std::move(v));
        return;
    }
    case Kind::word:
        v.kind = DictValue::Kind::word;
        v.text = t.text;
        out.push_back(std::move(v));
        return;
    case Kind::string:
        v.kind = DictValue::Kind::string;
        v.text = t.text;
        out.push_back(std::move(v));
        return;
    case Kind::variable:
    {
        const DictEntry* e = lookUp(t.text);
        if (e == nullptr)
        {
            fail(t.line, "'$" + t.text + "' is not defined: there is no keyword '" + t.text +
                             "' earlier in this dictionary or an enclosing one");
        }
        if (e->dict)
        {
            fail(t.line, "'$" + t.text + "' is a sub-dictionary and cannot be used as a value");
        }
        std::size_t bytes = 0;
        for (const DictValue& x : e->values)
        {
            bytes += sizeOf(x);
        }
        charge(t.line, bytes, "'$" + t.text + "'");
        std::vector<DictValue> copy = e->values;
        for (DictValue& x : copy)
        {
            setLine(x, t.line);
            out.push_back(std::move(x));
        }
        return;
    }
    case Kind::punct:
        if (t.text == "(")
        {
            out.push_back(parseList(t.line));
            return;
        }
        if (t.text == "[")
        {
            out.push_back(parseDimensions(t.line));
            return;
        }
        fail(t.line, "unexpected '" + t.text + "'");
    case Kind::directive:
        fail(t.line, "unexpected '" + t.text + "' inside a value");
    case Kind::end:
        break;
    }
    throw FatalError(file_ + ": unexpected end of file");
}

DictValue DictionaryParser::parseList(int openLine)
{
    DictValue v;
    v.kind = DictValue::Kind::list;
    v.line = openLine;
    const std::string opened = "the list '(' opened at line " + std::to_string(openLine);
    openNesting(openLine, "(");
    for (;;)
    {
        const Token& t = peek();
        if (t.kind == Kind::end)
        {
            failEof("(", openLine);
        }
        if (t.kind == Kind::punct)
        {
            if (t.text == ")")
            {
                next();
                closeNesting();
                return v;
            }
            if (t.text == "}" || t.text == "]")
            {
                fail(t.line, "unmatched '" + t.text + "' (" + opened + " is not closed)");
            }
            if (t.text == ";")
            {
                fail(t.line, "unexpected ';': " + opened + " is not closed");
            }
            if (t.text == "{")
            {
                fail(t.line, "unexpected '{' in " + opened +
                                 " (lists of dictionaries are not "
                                 "supported)");
            }
        }
        if (t.kind == Kind::directive)
        {
            fail(t.line, "unexpected '" + t.text + "' in " + opened);
        }
        parseValue(v.items, true);
    }
}

DictValue DictionaryParser::parseDimensions(int openLine)
{
    DictValue v;
    v.kind = DictValue::Kind::dimensions;
    v.line = openLine;
    for (;;)
    {
        const Token& t = next();
        if (t.kind == Kind::end)
        {
            failEof("[", openLine);
        }
        if (isPunct(t, "]"))
        {
            return v;
        }
        DictValue item;
        item.line = t.line;
        item.text = t.text;
        if (t.kind == Kind::number)
        {
            item.kind = DictValue::Kind::number;
            item.number = t.number;
        }
        else if (t.kind == Kind::word)
        {
            item.kind = DictValue::Kind::word; // units such as [m^2/s]
        }
        else
        {
            fail(t.line, "unexpected '" + describeToken(t) +
                             "' in the dimension set '[' opened at line " +
                             std::to_string(openLine));
        }
        v.items.push_back(std::move(item));
    }
}

const DictEntry* DictionaryParser::lookUp(const std::string& name) const
{
    for (auto it = context_.scopes.rbegin(); it != context_.scopes.rend(); ++it)
    {
        for (const DictEntry& e : (*it)->entries_)
        {
            if (e.keyword == name)
            {
                return &e;
            }
        }
    }
    return nullptr;
}

void DictionaryParser::openNesting(int line, const char* bracket)
{
    if (++context_.nesting > maxNesting)
    {
        fail(line, std::string("'") + bracket + "' nested more than " + std::to_string(maxNesting) +
                       " deep (lists, sub-dictionaries and uniform lists N{...} together)");
    }
}

void DictionaryParser::charge(int line, std::size_t bytes, const std::string& what)
{
    if (bytes > maxCopiedBytes || context_.copied + bytes > maxCopiedBytes)
    {
        fail(line, what + " would take the values copied by N{...} and $name past " +
                       std::to_string(maxCopiedBytes >> 20) +
                       " MiB (copies inside copies grow exponentially)");
    }
    context_.copied += bytes;
}

std::size_t DictionaryParser::sizeOf(const DictValue& value)
{
    std::size_t bytes = sizeof(DictValue) + value.text.size();
    for (const DictValue& item : value.items)
    {
        bytes += sizeOf(item);
    }
    return bytes;
}

std::size_t DictionaryParser::sizeOf(const Dictionary& dict)
{
    std::size_t bytes = sizeof(Dictionary) + dict.name_.size();
    for (const DictEntry& e : dict.entries_)
    {
        bytes += sizeof(DictEntry) + e.keyword.size();
        for (const DictValue& v : e.values)
        {
            bytes += sizeOf(v);
        }
        if (e.dict)
        {
            bytes += sizeOf(*e.dict);
        }
    }
    return bytes;
}

void DictionaryParser::copyDictionary(Dictionary& dict, const Token& variable)
{
    const DictEntry* e = lookUp(variable.text);
    if (e == nullptr)
    {
        fail(variable.line, "'$" + variable.text + "' is not defined: there is no keyword '" +
                                variable.text + "' earlier in this dictionary or an enclosing one");
    }
    if (!e->dict)
    {
        fail(variable.line,
             "'$" + variable.text + "' is not a sub-dictionary, so it cannot be copied into one");
    }
    charge(variable.line, sizeOf(*e->dict), "'$" + variable.text + "'");
    // Copy first: adding to `dict` may move the entry `e` points at.
    const std::shared_ptr<Dictionary> copy = deepCopy(*e->dict, dict.name_);
    for (const DictEntry& entry : copy->entries_)
    {
        addEntry(dict, entry, copy->entryFile(entry.keyword));
    }
    if (isPunct(peek(), ";"))
    {
        next();
    }
}

void DictionaryParser::parseDirective(Dictionary& dict, const Token& directive)
{
    if (directive.text == "#include")
    {
        parseInclude(dict, directive, false);
    }
    else if (directive.text == "#includeIfPresent")
    {
        parseInclude(dict, directive, true);
    }
    else if (directive.text == "#includeEtc")
    {
        parseIncludeEtc(dict, directive);
    }
    else if (directive.text == "#inputMode")
    {
        const Token& mode = next();
        if (mode.kind != Kind::word)
        {
            fail(directive.line, "#inputMode: expected a mode (merge, overwrite, ...), found '" +
                                     describeToken(mode) + "'");
        }
    }
    else if (directive.text == "#remove")
    {
        std::vector<DictValue> names;
        if (peek().kind == Kind::end)
        {
            fail(directive.line, "#remove: expected a keyword or a list of keywords");
        }
        parseValue(names, false);
        if (names.empty())
        {
            fail(directive.line, "#remove: expected a keyword or a list of keywords, found an "
                                 "empty value");
        }
        std::vector<DictValue> flat =
            names.front().kind == DictValue::Kind::list ? names.front().items : names;
        for (const DictValue& n : flat)
        {
            auto& entries = dict.entries_;
            for (auto it = entries.begin(); it != entries.end(); ++it)
            {
                if (it->keyword == n.text)
                {
                    dict.entryFiles_.erase(it->keyword);
                    entries.erase(it);
                    break;
                }
            }
        }
    }
    else
    {
        fail(directive.line,
             "unknown or unsupported directive '" + directive.text +
                 "' (supported: #include, #includeIfPresent, #includeEtc, #inputMode, #remove)");
    }
}

void DictionaryParser::parseIncludeEtc(Dictionary& dict, const Token& directive)
{
    const Token& name = next();
    if (name.kind != Kind::string && name.kind != Kind::word)
    {
        fail(directive.line, directive.text + ": expected a file name in quotes, found '" +
                                 describeToken(name) + "'");
    }
    const std::vector<fs::path> dirs = etcDirectories();
    std::error_code ec;
    for (const fs::path& dir : dirs)
    {
        const fs::path candidate = (dir / name.text).lexically_normal();
        if (fs::is_regular_file(candidate, ec))
        {
            includeFile(dict, directive, candidate, false);
            return;
        }
    }
    std::string searched;
    for (const fs::path& dir : dirs)
        searched += (searched.empty() ? "" : " ") + dir.string();
    // What the folder does hold, where it exists: a misspelt preset name.
    std::string available;
    const fs::path folder = fs::path(name.text).parent_path();
    for (const fs::path& dir : dirs)
    {
        if (!fs::is_directory(dir / folder, ec))
            continue;
        std::vector<std::string> names;
        for (const fs::directory_entry& e : fs::directory_iterator(dir / folder, ec))
            if (e.is_regular_file(ec))
                names.push_back(e.path().filename().string());
        std::sort(names.begin(), names.end());
        for (const std::string& n : names)
            available += (available.empty() ? "" : " ") + n;
        break;
    }
    fail(directive.line,
         "#includeEtc: '" + name.text + "' is in none of the etc folders (" +
             (searched.empty() ? std::string("none found") : searched) + ")" +
             (available.empty() ? std::string()
                                : "; " + folder.string() + " holds (" + available + ")"));
}

void DictionaryParser::parseInclude(Dictionary& dict, const Token& directive, bool optional)
{
    const Token& name = next();
    if (name.kind != Kind::string && name.kind != Kind::word)
    {
        fail(directive.line, directive.text + ": expected a file name in quotes, found '" +
                                 describeToken(name) + "'");
    }
    fs::path path(name.text);
    if (path.is_relative())
    {
        path = (baseDir_ / path).lexically_normal();
    }
    includeFile(dict, directive, path, optional);
}

void DictionaryParser::includeFile(Dictionary& dict, const Token& directive, const fs::path& path,
                                   bool optional)
{
    const std::string display = path.string();

    std::error_code ec;
    std::ifstream in;
    if (!fs::is_directory(path, ec))
    {
        in.open(path, std::ios::binary);
    }
    if (!in)
    {
        if (optional)
        {
            return;
        }
        const int err = errno;
        const std::string reason = fs::is_directory(path, ec) ? "is a directory"
                                   : err != 0                 ? std::strerror(err)
                                                              : "cannot be read";
        fail(directive.line, "cannot open included file '" + display + "': " + reason);
    }

    const fs::path canonical = fs::weakly_canonical(path, ec);
    for (const IncludeFrame& frame : context_.chain)
    {
        if (!frame.canonical.empty() && frame.canonical == canonical)
        {
            std::string chain;
            for (const IncludeFrame& f : context_.chain)
            {
                chain += f.display + " -> ";
            }
            fail(directive.line, "#include cycle: " + chain + display);
        }
    }
    if (context_.chain.size() > 64)
    {
        fail(directive.line, "#include nested more than 64 deep");
    }

    std::ostringstream text;
    text << in.rdbuf();
    fs::path base = path.parent_path();
    if (base.empty())
    {
        base = ".";
    }
    context_.chain.push_back({display, canonical});
    DictionaryParser sub(tokenize(text.str(), display), display, base, context_, true);
    sub.parseEntries(dict, false, 0);
    context_.chain.pop_back();
}

namespace
{
// A model sub-dictionary (one with a `type`) that names another type than
// the one it meets replaces it: the old type's coefficients mean nothing to
// the new one.  The same type (or none) merges keyword by keyword.
bool namesAnotherType(const Dictionary& existing, const Dictionary& incoming)
{
    if (!existing.found("type") || !incoming.found("type"))
        return false;
    const DictEntry& a = existing.entry("type");
    const DictEntry& b = incoming.entry("type");
    return a.values.empty() || b.values.empty() || a.values.back().text != b.values.back().text;
}
} // namespace

void DictionaryParser::addEntry(Dictionary& dict, DictEntry entry, const std::string& file)
{
    const std::string keyword = entry.keyword;
    for (DictEntry& existing : dict.entries_)
    {
        if (existing.keyword != keyword)
        {
            continue;
        }
        if (existing.dict && entry.dict && !namesAnotherType(*existing.dict, *entry.dict))
        {
            Dictionary& target = *existing.dict;
            for (const DictEntry& e : entry.dict->entries_)
            {
                addEntry(target, e, entry.dict->entryFile(e.keyword));
            }
            return;
        }
        existing = std::move(entry);
        if (file == dict.file_)
        {
            dict.entryFiles_.erase(keyword);
        }
        else
        {
            dict.entryFiles_[keyword] = file;
        }
        return;
    }
    dict.entries_.push_back(std::move(entry));
    if (file != dict.file_)
    {
        dict.entryFiles_[keyword] = file;
    }
}

std::shared_ptr<Dictionary> DictionaryParser::deepCopy(const Dictionary& src,
                                                       const std::string& name)
{
    auto copy = std::make_shared<Dictionary>(src);
    copy->name_ = name;
    for (DictEntry& e : copy->entries_)
    {
        if (e.dict)
        {
            e.dict = deepCopy(*e.dict, name + "/" + e.keyword);
        }
    }
    return copy;
}

} // namespace isph
