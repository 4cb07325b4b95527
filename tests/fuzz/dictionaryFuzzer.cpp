// libFuzzer target: the dictionary parser (src/dictionary), see
// DictionaryFuzzCase.hpp.  #include in an input resolves against an empty
// temporary folder; inputs whose #include would leave it are skipped.
#include "DictionaryFuzzCase.hpp"
#include "FuzzTemporaryFolder.hpp"

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

// ISPH_FUZZ_VERBOSE=1: each input's FatalError message on stderr (to triage).
static bool verbose()
{
    static const bool on = std::getenv("ISPH_FUZZ_VERBOSE") != nullptr;
    return on;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    static const std::filesystem::path base = []
    {
        const std::filesystem::path folder = isph::fuzz::temporaryFolder() / "case";
        std::filesystem::create_directories(folder);
        return folder;
    }();
    const std::string text(reinterpret_cast<const char*>(data), size);
    std::string message;
    const bool run = isph::fuzz::runDictionaryCase(text, base, &message);
    if (verbose() && !message.empty())
    {
        std::fprintf(stderr, "FatalError: %s\n", message.c_str());
    }
    return run ? 0 : -1;
}
