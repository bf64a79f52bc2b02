// What `rotkey --version` prints.
#pragma once

#include <string>

namespace rotkey::cli {

// "rotkey 0.1.0 (git 1a2b3c4d5e6f)": the project's version and the git revision it was built
// from ("-dirty" with uncommitted changes, "unknown" when built outside a git checkout).
std::string versionText();

}  // namespace rotkey::cli
