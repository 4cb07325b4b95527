// The fuzzers' regression inputs (tests/fuzz/regressions/<target>/, every
// crash, hang or out-of-memory input a fuzz run found, kept with its fix) and
// their seeds, run through the same code as the fuzz targets
// (tests/fuzz/*FuzzCase.hpp) in the default build, so that the default suite
// re-checks them without clang or libFuzzer.  Bad input must end in
// isph::FatalError (caught by the case); anything else fails here.
#include "../fuzz/DictionaryFuzzCase.hpp"
#include "../fuzz/ParticleFileFuzzCase.hpp"

#include "TestDirectory.hpp"
#include "TwoDimensionalScene.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <exception>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace
{

const fs::path sourceDir = ISPH_SOURCE_DIR;

// Every file below the folders (recursively), README files excluded, sorted.
std::vector<fs::path> inputsIn(const std::vector<fs::path>& folders)
{
    std::vector<fs::path> files;
    for (const fs::path& folder : folders)
    {
        if (!fs::is_directory(folder))
        {
            continue;
        }
        for (const fs::directory_entry& e : fs::recursive_directory_iterator(folder))
        {
            if (e.is_regular_file() && e.path().filename().string().rfind("README", 0) != 0)
            {
                files.push_back(e.path());
            }
        }
    }
    std::sort(files.begin(), files.end());
    return files;
}

std::string readBytes(const fs::path& file)
{
    std::ifstream in(file, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

std::vector<fs::path> dictionaryInputs()
{
    std::vector<fs::path> folders{sourceDir / "tests/fuzz/regressions/dictionaryFuzzer",
                                  sourceDir / "etc/caseDicts"};
    for (const fs::directory_entry& t : fs::directory_iterator(sourceDir / "tutorials"))
    {
        folders.push_back(t.path() / "system");
        folders.push_back(t.path() / "constant");
    }
    return inputsIn(folders);
}

std::vector<fs::path> particleFileInputs()
{
    return inputsIn({sourceDir / "tests/fuzz/regressions/particleFileFuzzer",
                     sourceDir / "tests/fuzz/corpus/vtp"});
}

std::string failure(const fs::path& input, const std::exception& e)
{
    return input.string() + ": " + e.what();
}

} // namespace

TEST(FuzzRegression, DictionaryParserInputsEndInFatalErrorOrAResult)
{
    const isph::test::TestDirectory base; // empty: #include finds nothing
    const std::vector<fs::path> inputs = dictionaryInputs();
    ASSERT_FALSE(inputs.empty());
    for (const fs::path& input : inputs)
    {
        SCOPED_TRACE(input.string());
        try
        {
            isph::fuzz::runDictionaryCase(readBytes(input), base.path());
        }
        catch (const std::exception& e)
        {
            ADD_FAILURE() << failure(input, e);
        }
    }
}

TEST(FuzzRegression, ParticleFileInputsEndInFatalErrorOrAResult)
{
    const isph::test::TestDirectory dir;
    const std::vector<fs::path> inputs = particleFileInputs();
    ASSERT_FALSE(inputs.empty());
    for (const fs::path& input : inputs)
    {
        SCOPED_TRACE(input.string());
        try
        {
            isph::fuzz::runParticleFileCase(readBytes(input), dir.path() / "particles.vtp");
        }
        catch (const std::exception& e)
        {
            ADD_FAILURE() << failure(input, e);
        }
    }
}

TEST(FuzzRegression, ParticleFileSeedsReadBack)
{
    ISPH_TWO_DIMENSIONAL_SCENE("the seeds are 2D particle files, which a 3D build refuses");
    // The seeds are particleSetup's own output: each must read without error.
    for (const fs::path& seed : inputsIn({sourceDir / "tests/fuzz/corpus/vtp"}))
    {
        SCOPED_TRACE(seed.string());
        const isph::ParticleFile data = isph::readParticleFile(seed);
        EXPECT_GT(data.particles.size(), 0u);
        EXPECT_DOUBLE_EQ(data.particles.spacing, 0.1);
    }
}

// ---------------------------------------------------------------------------
// What the fuzzers found, one test a fix, with the message each now gives.
// ---------------------------------------------------------------------------

namespace
{

std::string fatalMessage(const std::function<void()>& f)
{
    try
    {
        f();
    }
    catch (const isph::FatalError& e)
    {
        return e.what();
    }
    return "(no FatalError)";
}

::testing::AssertionResult hasSubstr(const std::string& text, const std::string& part)
{
    if (text.find(part) != std::string::npos)
    {
        return ::testing::AssertionSuccess();
    }
    return ::testing::AssertionFailure() << "'" << text << "' does not contain '" << part << "'";
}

std::string parseMessage(const std::string& text)
{
    return fatalMessage([&text] { (void)isph::Dictionary::readString(text, "fuzz"); });
}

std::string repeat(const std::string& s, std::size_t n)
{
    std::string out;
    out.reserve(s.size() * n);
    for (std::size_t i = 0; i < n; ++i)
    {
        out += s;
    }
    return out;
}

} // namespace

TEST(FuzzRegression, DictionaryNestingPastTheLimitIsAFatalErrorNotAStackOverflow)
{
    // Each level was a recursion: 100000 of them overflowed the stack.
    EXPECT_TRUE(hasSubstr(parseMessage("a " + repeat("(", 100000) + ";"),
                          "fuzz:1: '(' nested more than 128 deep"));
    EXPECT_TRUE(
        hasSubstr(parseMessage(repeat("a { ", 100000)), "fuzz:1: '{' nested more than 128 deep"));
    EXPECT_TRUE(
        hasSubstr(parseMessage("a " + repeat("1{", 100000) + "0" + repeat("}", 100000) + ";"),
                  "fuzz:1: '{' nested more than 128 deep"));
    // 128 levels in all still parse.
    const isph::Dictionary ok = isph::Dictionary::readString(
        repeat("a { ", 64) + "b " + repeat("(", 64) + repeat(")", 64) + ";" + repeat("} ", 64),
        "fuzz");
    EXPECT_TRUE(ok.isDict("a"));
}

TEST(FuzzRegression, DictionaryCopiesPastTheLimitAreAFatalErrorNotAnAllocation)
{
    // 999999999{0} asked for 80 GB at once.
    EXPECT_TRUE(hasSubstr(parseMessage("a 999999999{0};"),
                          "fuzz:1: the uniform list 999999999{...} would take the "
                          "values copied by N{...} and $name past 16 MiB"));
    // Each $b doubles the one before: 2^40 values after 40 lines.
    std::string doubling = "b0 (1 1);\n";
    for (int i = 1; i <= 40; ++i)
    {
        doubling += "b" + std::to_string(i) + " ($b" + std::to_string(i - 1) + " $b" +
                    std::to_string(i - 1) + ");\n";
    }
    EXPECT_TRUE(hasSubstr(parseMessage(doubling), "past 16 MiB"));
    std::string dictionaries = "d0 { x 1; }\n";
    for (int i = 1; i <= 40; ++i)
    {
        dictionaries += "d" + std::to_string(i) + " { a { $d" + std::to_string(i - 1) +
                        "; } b { $d" + std::to_string(i - 1) + "; } }\n";
    }
    EXPECT_TRUE(hasSubstr(parseMessage(dictionaries), "past 16 MiB"));
    // What real dictionaries do is far below it.
    const isph::Dictionary ok =
        isph::Dictionary::readString("a 1000{(0 0 0)};\nb ($a $a);\n", "fuzz");
    EXPECT_EQ(ok.get<std::vector<std::vector<double>>>("a").size(), 1000u);
}

TEST(FuzzRegression, RemoveOfAnEmptyValueIsAFatalError)
{
    // `a;` has no value, so `#remove $a` had nothing to read (a null reference).
    EXPECT_TRUE(hasSubstr(parseMessage("a;\n#remove $a\n"),
                          "fuzz:2: #remove: expected a keyword or a list of keywords"));
}

TEST(FuzzRegression, IntegerLookUpsOutsideTheTypeAreAFatalError)
{
    // 2^63 passed the old check (LONG_MAX rounds up to 2^63 as a double) and
    // its conversion to long was undefined.
    const isph::Dictionary d = isph::Dictionary::readString(
        "big 9223372036854775808;\nlowest -9223372036854775808;\nint 2147483648;\n", "fuzz");
    EXPECT_TRUE(hasSubstr(fatalMessage([&d] { (void)d.get<long>("big"); }),
                          "keyword 'big': expected an integer"));
    EXPECT_EQ(d.get<long>("lowest"), std::numeric_limits<long>::min());
    EXPECT_TRUE(hasSubstr(fatalMessage([&d] { (void)d.get<int>("int"); }),
                          "keyword 'int': expected an integer"));
}

TEST(FuzzRegression, ParticleFileSizesPastWhatTheFileHoldsAreAFatalError)
{
    ISPH_TWO_DIMENSIONAL_SCENE("the seeds are 2D particle files, which a 3D build refuses");
    const isph::test::TestDirectory dir;
    const std::string ascii =
        readBytes(sourceDir / "tests/fuzz/corpus/vtp/damBreakTiny-dx0.1-ascii.vtp");
    const std::string binary =
        readBytes(sourceDir / "tests/fuzz/corpus/vtp/damBreakTiny-dx0.1-binary.vtp");
    ASSERT_NE(ascii.find("NumberOfPoints=\"44\""), std::string::npos);
    auto read = [&dir](const std::string& bytes)
    {
        const fs::path file = dir.write("particles.vtp", bytes);
        return fatalMessage([&file] { (void)isph::readParticleFile(file); });
    };
    auto replaced = [](std::string s, const std::string& from, const std::string& to)
    {
        s.replace(s.find(from), from.size(), to);
        return s;
    };
    // 10^11 points from a 7 kB file: VTK allocated them before reading.
    EXPECT_TRUE(
        hasSubstr(read(replaced(ascii, "NumberOfPoints=\"44\"", "NumberOfPoints=\"100000000000\"")),
                  "more than a file of"));
    EXPECT_TRUE(hasSubstr(
        read(replaced(ascii, "NumberOfComponents=\"3\"", "NumberOfComponents=\"2000000000\"")),
        "tuples of 2000000000 components"));
    // The regression inputs: a compression header whose last block VTK
    // allocated as 8e18 bytes (std::bad_alloc, an abort under ASan), one
    // with 10^12 blocks (the same), one with no block but a last one (VTK
    // read block 0 of none: a null dereference), field data with an element
    // that is not a DataArray or of a type VTK does not know (VTK
    // dereferenced the null array it made of it).
    const fs::path regressions = sourceDir / "tests/fuzz/regressions/particleFileFuzzer";
    EXPECT_TRUE(
        hasSubstr(read(readBytes(regressions / "crash-528cbfdb7270f971f677c8e752c20680c9d07f94")),
                  "its array 'p' has a compression header of 1 blocks of 32768 bytes, "
                  "the last of 8380646806639738372 (the file is damaged)"));
    EXPECT_TRUE(
        hasSubstr(read(readBytes(regressions / "crash-14783861d29713361b3dfa5d6a6ae94e7e29659e")),
                  "it declares array 'TimeValue' in 1090921692673 compressed blocks"));
    EXPECT_TRUE(
        hasSubstr(read(readBytes(regressions / "crash-522b1953bc27fc421d24053378ab0a59c1b33b00")),
                  "has a compression header of 0 blocks of 32768 bytes, the last of 44"));
    EXPECT_TRUE(
        hasSubstr(read(readBytes(regressions / "crash-99040b731fb986e1d8d8f1715cdae929cf2364c4")),
                  "its FieldData holds an element <DataArryay>, not a <DataArray>"));
    EXPECT_TRUE(
        hasSubstr(read(readBytes(regressions / "crash-b83c72df51af73325fdd0ab5918ee1ce61cf1cd1")),
                  "its array 'TimeValue' has the type 'Int3264'"));
    // format="app" with an offset: VTK reads appended data whenever there is
    // an offset, so the check does too (the header asked for 2^64 bytes).
    EXPECT_TRUE(
        hasSubstr(read(readBytes(regressions / "crash-716f90a0dba67de0ea5be2c413db5879ca87f164")),
                  "its array 'wallId' has a compression header of 1 blocks"));
    // Points without NumberOfComponents="3": VTK failed and leaked.
    EXPECT_TRUE(
        hasSubstr(read(readBytes(regressions / "leak-165351cec3d9cf46d2a5e97548431a994dc3c5bc")),
                  "its Points array has 1 components, not 3"));
    // The number of blocks in the first array's header (appended raw data,
    // UInt64 header: the first 8 bytes after '_').
    std::string blocks = binary;
    const std::size_t data = blocks.find("<AppendedData encoding=\"raw\">");
    ASSERT_NE(data, std::string::npos);
    const std::size_t underscore = blocks.find('_', data);
    for (std::size_t k = 0; k < 8; ++k)
    {
        blocks[underscore + 1 + k] = k < 7 ? '\xff' : '\x0f';
    }
    EXPECT_TRUE(hasSubstr(read(blocks), "compressed blocks, more than a file of"));
    // The seeds themselves read.
    EXPECT_EQ(isph::readParticleFile(dir.write("ok.vtp", binary)).particles.size(), 44u);
}
