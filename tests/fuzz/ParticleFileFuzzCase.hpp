#pragma once
// The code path the particle-file fuzzer drives (tests/fuzz/particleFileFuzzer.cpp),
// shared with the unit test that re-runs its regression inputs in the normal
// build (tests/unit/FuzzRegressionTest.cpp): the input bytes written to a
// file, readParticleFile on it, and the particle set it returns checked.
// isph::FatalError is the expected outcome for bad input and is caught here;
// any other exception, a crash, a hang or a sanitizer report is a bug.
#include "core/FatalError.hpp"
#include "io/ParticleFile.hpp"

#include <cstddef>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

namespace isph::fuzz
{

// `file` is (re)written with `bytes` and read back; the FatalError's message,
// if any, goes to `message`.
inline void runParticleFileCase(const std::string& bytes, const std::filesystem::path& file,
                                std::string* message = nullptr)
{
    {
        std::ofstream out(file, std::ios::binary | std::ios::trunc);
        out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
        if (!out)
        {
            throw std::runtime_error("cannot write the fuzz input to '" + file.string() + "'");
        }
    }
    try
    {
        const ParticleFile data = readParticleFile(file);
        data.particles.checkConsistent();
        double sum = data.time + data.particles.spacing;
        for (std::size_t i = 0; i < data.particles.size(); ++i)
        {
            sum += data.particles.pressure[i] + data.particles.density[i] +
                   static_cast<double>(data.particles.id[i]);
        }
        for (const auto& [name, values] : data.extraScalars)
        {
            if (values.size() != data.particles.size())
            {
                throw std::logic_error("extra scalar '" + name + "' has " +
                                       std::to_string(values.size()) + " values for " +
                                       std::to_string(data.particles.size()) + " particles");
            }
        }
        (void)sum;
    }
    catch (const FatalError& e)
    {
        if (message != nullptr)
        {
            *message = e.what();
        }
    }
}

} // namespace isph::fuzz
