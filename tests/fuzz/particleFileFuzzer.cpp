// libFuzzer target: the VTK XML particle-file reader (src/io/ParticleFile),
// see ParticleFileFuzzCase.hpp.  Each input is written to one file in a
// temporary folder and read from there, the path a program takes.
#include "FuzzTemporaryFolder.hpp"
#include "ParticleFileFuzzCase.hpp"

#include <vtkObject.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

extern "C" int LLVMFuzzerInitialize(int*, char***)
{
    // readParticleFile collects the reader's messages into its FatalError;
    // this only keeps VTK objects it does not observe from printing.
    vtkObject::GlobalWarningDisplayOff();
    return 0;
}

// ISPH_FUZZ_VERBOSE=1: each input's FatalError message on stderr (to triage).
static bool verbose()
{
    static const bool on = std::getenv("ISPH_FUZZ_VERBOSE") != nullptr;
    return on;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    static const std::filesystem::path file = isph::fuzz::temporaryFolder() / "particles.vtp";
    std::string message;
    isph::fuzz::runParticleFileCase(std::string(reinterpret_cast<const char*>(data), size), file,
                                    &message);
    if (verbose() && !message.empty())
    {
        std::fprintf(stderr, "FatalError: %s\n", message.c_str());
    }
    return 0;
}
