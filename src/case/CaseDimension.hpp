#pragma once
// The dimension of a case, 2 or 3, and the program for it.  Every program
// holds a 2D and a 3D build of itself (isph_program in src/CMakeLists.txt);
// main() asks runForCaseDimension which one to run.
//
//  * The particle files are the truth of a case that has them: each carries
//    its dimension as field data (io/ParticleFile.hpp; a file without it is
//    2D, as every file before 3D was).  The first time listed
//    (listCaseTimes) with a particles.vtp decides.
//  * Without particle files (before particleSetup), system/particleSetupDict
//    says it: `dimension 3;`, 2 when the keyword is not there.
//
// particleSetup asks the dictionary only (it makes the files); the solver and
// the utilities ask the files first.  A disagreement between the two is
// found by the program that runs (the particle file reader and the setup
// dictionary's reader each check their dimension against the build's).
#include <filesystem>

namespace isph
{

enum class DimensionSource
{
    setupDict, // system/particleSetupDict only
    caseFiles  // the particle files, else system/particleSetupDict
};

// 2 or 3.  FatalError for a 'dimension' that is neither (with file:line).
int caseDimension(const std::filesystem::path& caseDir, DimensionSource source);

// system/particleSetupDict's 'dimension' (2 without the keyword or the file).
int setupDictDimension(const std::filesystem::path& caseDir);

// What a program defines in place of main(): built once a dimension, with
// main() generated (src/case/programMain.cpp.in) to call runForCaseDimension.
int programMain(int argc, char* argv[]);

using ProgramMain = int (*)(int argc, char* argv[]);

// Runs twoD or threeD, as the case of the command line (-case, default the
// working folder) needs; -help and -doc run twoD (the usage is the same).
// An error finding the dimension is reported as the programs report theirs
// (FOAM FATAL ERROR, exit status 1).
int runForCaseDimension(int argc, char* argv[], DimensionSource source, ProgramMain twoD,
                        ProgramMain threeD);

} // namespace isph
