#include "case/Application.hpp"

#include "core/FatalError.hpp"

#include <cstdlib>
#include <exception>
#include <iostream>
#include <unistd.h>

namespace isph
{

void waitPassivelyUnlessAsked(char* argv[])
{
    // libgomp's threads spin while they wait for work.  On a machine whose
    // cores are busy with other work a spinning thread takes the core its
    // partner needs, and two threads ran the coarse dam break 10 times slower
    // than one.  Passive waiting costs little when the cores are free.  The
    // runtime reads OMP_WAIT_POLICY when it starts, so a program that finds
    // it unset sets it and starts itself again, once.
    if (std::getenv("OMP_WAIT_POLICY") != nullptr)
        return;
    ::setenv("OMP_WAIT_POLICY", "passive", 1);
    ::execv("/proc/self/exe", argv);
    // exec failed (no /proc): carry on with the runtime's default.
}

int runApplication(CommandLine& args, int argc, char* argv[], const std::function<void()>& body)
{
    waitPassivelyUnlessAsked(argv);
    try
    {
        args.parse(argc, argv);
        printBanner(std::cout, args.programName(), args.caseDir(), args.commandText());
        body();
        return 0;
    }
    catch (const FatalError& e)
    {
        std::cout.flush();
        std::cerr << "\n--> FOAM FATAL ERROR: (" << args.programName() << ")\n"
                  << e.what() << "\n\n";
        return 1;
    }
    catch (const std::exception& e)
    {
        std::cout.flush();
        std::cerr << "\n--> FOAM FATAL ERROR: (" << args.programName() << ") unexpected error\n"
                  << e.what() << "\n\n";
        return 2;
    }
}

} // namespace isph
