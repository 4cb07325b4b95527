#include "io/TimeSeriesIndex.hpp"

#include "core/FatalError.hpp"

#include <cctype>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <system_error>

namespace isph
{

namespace
{

// A small JSON reader, enough for the file-series format: objects, arrays,
// strings, numbers, true/false/null.  Values other than the entries'
// names and times are parsed and dropped.
class JsonReader
{
public:
    JsonReader(std::string text, std::string file) : text_(std::move(text)), file_(std::move(file))
    {
    }

    [[noreturn]] void fail(const std::string& expected) const
    {
        int line = 1;
        for (std::size_t i = 0; i < pos_ && i < text_.size(); ++i)
            line += text_[i] == '\n';
        const std::string found =
            pos_ < text_.size() ? "'" + text_.substr(pos_, 12) + "'" : "the end of the file";
        throw FatalError(file_ + ":" + std::to_string(line) + ": expected " + expected +
                         ", found " + found +
                         " (the time-series index isphFoam writes; remove it to let the "
                         "utilities read every time directory)");
    }

    void skipSpace()
    {
        while (pos_ < text_.size() && std::isspace(static_cast<unsigned char>(text_[pos_])))
            ++pos_;
    }

    bool peek(char c)
    {
        skipSpace();
        return pos_ < text_.size() && text_[pos_] == c;
    }

    void expect(char c, const std::string& what)
    {
        if (!peek(c))
            fail(what);
        ++pos_;
    }

    bool atEnd()
    {
        skipSpace();
        return pos_ >= text_.size();
    }

    std::string string()
    {
        expect('"', "a string");
        std::string out;
        while (pos_ < text_.size() && text_[pos_] != '"')
        {
            char c = text_[pos_++];
            if (c == '\\')
            {
                if (pos_ >= text_.size())
                    fail("an escaped character");
                const char e = text_[pos_++];
                switch (e)
                {
                case 'n':
                    c = '\n';
                    break;
                case 't':
                    c = '\t';
                    break;
                case 'r':
                    c = '\r';
                    break;
                case 'b':
                    c = '\b';
                    break;
                case 'f':
                    c = '\f';
                    break;
                case 'u':
                {
                    if (pos_ + 4 > text_.size())
                        fail("four hexadecimal digits after \\u");
                    const unsigned code = static_cast<unsigned>(
                        std::strtoul(text_.substr(pos_, 4).c_str(), nullptr, 16));
                    pos_ += 4;
                    // File names are ASCII in practice; others are kept as UTF-8.
                    if (code < 0x80)
                        c = static_cast<char>(code);
                    else
                    {
                        if (code < 0x800)
                            out += static_cast<char>(0xC0 | (code >> 6));
                        else
                        {
                            out += static_cast<char>(0xE0 | (code >> 12));
                            out += static_cast<char>(0x80 | ((code >> 6) & 0x3F));
                        }
                        c = static_cast<char>(0x80 | (code & 0x3F));
                    }
                    break;
                }
                default:
                    c = e; // \" \\ \/
                }
            }
            out += c;
        }
        if (pos_ >= text_.size())
            fail("the closing quote of a string");
        ++pos_;
        return out;
    }

    double number()
    {
        skipSpace();
        const char* begin = text_.c_str() + pos_;
        char* end = nullptr;
        const double value = std::strtod(begin, &end);
        if (end == begin || !std::isfinite(value))
            fail("a number");
        pos_ += static_cast<std::size_t>(end - begin);
        return value;
    }

    void skipValue()
    {
        skipSpace();
        if (peek('"'))
            string();
        else if (peek('{'))
            object([&](const std::string&) { skipValue(); });
        else if (peek('['))
            array([&] { skipValue(); });
        else if (text_.compare(pos_, 4, "true") == 0 || text_.compare(pos_, 4, "null") == 0)
            pos_ += 4;
        else if (text_.compare(pos_, 5, "false") == 0)
            pos_ += 5;
        else
            number();
    }

    // Calls member(key) with the reader at each member's value.
    template <class F> void object(F member)
    {
        expect('{', "'{'");
        if (peek('}'))
        {
            ++pos_;
            return;
        }
        while (true)
        {
            const std::string key = string();
            expect(':', "':' after \"" + key + "\"");
            member(key);
            if (peek(','))
            {
                ++pos_;
                continue;
            }
            expect('}', "',' or '}'");
            return;
        }
    }

    template <class F> void array(F element)
    {
        expect('[', "'['");
        if (peek(']'))
        {
            ++pos_;
            return;
        }
        while (true)
        {
            element();
            if (peek(','))
            {
                ++pos_;
                continue;
            }
            expect(']', "',' or ']'");
            return;
        }
    }

private:
    std::string text_;
    std::string file_;
    std::size_t pos_ = 0;
};

} // namespace

std::filesystem::path timeSeriesIndexFile(const std::filesystem::path& caseDir)
{
    return caseDir / "particles.vtp.series";
}

std::optional<std::vector<std::pair<double, std::string>>>
readTimeSeriesIndex(const std::filesystem::path& caseDir)
{
    const auto file = timeSeriesIndexFile(caseDir);
    std::error_code ec;
    if (!std::filesystem::is_regular_file(file, ec))
        return std::nullopt;
    std::ifstream in(file, std::ios::binary);
    if (!in)
        throw FatalError("cannot read the time-series index '" + file.string() + "'");
    std::ostringstream text;
    text << in.rdbuf();

    JsonReader json(text.str(), file.string());
    std::vector<std::pair<double, std::string>> entries;
    bool hasFiles = false;
    json.object(
        [&](const std::string& key)
        {
            if (key != "files")
            {
                json.skipValue();
                return;
            }
            hasFiles = true;
            json.array(
                [&]
                {
                    bool hasName = false;
                    bool hasTime = false;
                    std::pair<double, std::string> entry;
                    json.object(
                        [&](const std::string& field)
                        {
                            if (field == "name")
                            {
                                entry.second = json.string();
                                hasName = true;
                            }
                            else if (field == "time")
                            {
                                entry.first = json.number();
                                hasTime = true;
                            }
                            else
                                json.skipValue();
                        });
                    if (!hasName || !hasTime)
                        json.fail("an entry of \"files\" with both \"name\" and \"time\" (before "
                                  "this point)");
                    entries.push_back(std::move(entry));
                });
        });
    if (!json.atEnd())
        json.fail("the end of the file after the index");
    if (!hasFiles)
        json.fail("a list \"files\" in the index");
    return entries;
}

} // namespace isph
