// "Did you mean" for a command line the parser refused.
#pragma once

#include <CLI/CLI.hpp>
#include <string>

namespace rotkey::cli {

// A message naming the first unknown word where a subcommand is expected, or unknown --name,
// with the nearest subcommand or option of the subcommand given ("--rotaton is not an option
// of resample; did you mean --rotation?"); empty when nothing is within two edits (a swap of
// neighbours is one). Reads argv only; cost O(arguments · options).
std::string suggestion(const CLI::App& app, int argc, char** argv);

}  // namespace rotkey::cli
