// The manual page and the shell completions of rotkey, made from its CLI11 definitions
// (setupApp), so that they name exactly the subcommands and options --help shows.
#pragma once

#include <CLI/CLI.hpp>
#include <string>

namespace rotkey::cli {

// rotkey(1) in man(7) roff: every subcommand (nested ones too) with its description, examples
// and options, the exit codes and where the documentation is installed.
std::string manPage(const CLI::App& app, const std::string& version);

// A bash completion script (for /usr/share/bash-completion/completions/rotkey): subcommands,
// their options, the values of options that take one of a fixed set, and files elsewhere.
std::string bashCompletion(const CLI::App& app);

// The same for zsh (`_rotkey`, for a directory in $fpath).
std::string zshCompletion(const CLI::App& app);

}  // namespace rotkey::cli
