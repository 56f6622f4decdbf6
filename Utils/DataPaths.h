#ifndef RAPTOR_DATA_PATHS_H
#define RAPTOR_DATA_PATHS_H

#include <string>

namespace RAPTOR {

/// The folder of RAPTOR's robot descriptions (kinova-gen3/gen3.urdf, franka-panda/...), looked
/// up at run time so that an installed library does not depend on the source checkout:
///   1. the environment variable RAPTOR_ROBOTS_DIR, when set and not empty;
///   2. the folder given to set_robots_directory (the Python module gives its installed one);
///   3. the source tree's Robots/ the library was built from, when it still exists;
///   4. the installed <prefix>/share/RAPTOR/Robots (CMAKE_INSTALL_PREFIX at build time).
/// The installed CMake package also sets RAPTOR_ROBOTS_DIR (a CMake variable) to the last.
std::string robots_directory();
/// Overrides steps 3 and 4 ("" restores them). Not thread-safe: call it before planning.
void set_robots_directory(const std::string& folder);

/// RAPTOR's version, "0.2.0" (CMake's project version).
const char* version();

}  // namespace RAPTOR

#endif
