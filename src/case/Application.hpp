#pragma once
// Every program's outer frame: parse the command line, print the banner, run
// the body, and turn a FatalError into OpenFOAM's "--> FOAM FATAL ERROR"
// report on stderr with exit code 1.
#include "case/CommandLine.hpp"

#include <functional>

namespace isph
{

// Programs' OpenMP threads wait passively (OMP_WAIT_POLICY=passive) unless
// the user set OMP_WAIT_POLICY: the program sets it and re-executes itself
// once.  runApplication calls it first; isphBenchmark calls it itself.
void waitPassivelyUnlessAsked(char* argv[]);

// Keeps freed memory in the process's heap for reuse (glibc mallopt), so
// that the arrays a step allocates again do not fault fresh pages in.
// runApplication calls it; isphBenchmark calls it itself.
void keepFreedMemory();

int runApplication(CommandLine& args, int argc, char* argv[], const std::function<void()>& body);

} // namespace isph
