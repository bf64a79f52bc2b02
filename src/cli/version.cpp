#include "version.hpp"

#include "rotkey/revision.hpp"  // generated at build time by cmake/revision.cmake

namespace rotkey::cli {

std::string versionText() { return std::string("rotkey ") + ROTKEY_VERSION + " (git " + ROTKEY_REVISION + ")"; }

}  // namespace rotkey::cli
