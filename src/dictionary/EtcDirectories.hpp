#pragma once
// The etc folders that #includeEtc searches, in this order (those that exist):
//   $ISPH_PROJECT_DIR/etc      the tree etc/bashrc set up (source or install)
//   <program>/../../etc        the tree the running program belongs to
//                              (<prefix>/bin/isphFoam -> <prefix>/etc)
//   <source>/etc               the source tree the library was built from
#include <filesystem>
#include <vector>

namespace isph
{

std::vector<std::filesystem::path> etcDirectories();

} // namespace isph
