// Where an installed robosim keeps its files, found at run time from the file librobosim_core was
// loaded from, so that a prefix can be moved as a whole: <prefix>/share/robosim (models/,
// templates/) and <prefix>/lib/robosim (the renderer module). In a build tree the libraries are not
// beside such a prefix and both are empty: the binaries then use the source tree's files.
#pragma once

#include <string>

namespace robosim::core {

// "<prefix>/share/robosim", or "" when this librobosim_core is not an installed one.
std::string installedDataDir();
// "<prefix>/lib/robosim", or "" likewise.
std::string installedModuleDir();

}  // namespace robosim::core
