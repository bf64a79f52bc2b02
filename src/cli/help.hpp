// rotkey help [TOPIC]: the conventions guide (docs/conventions.md, built in) from the command
// line: `rotkey help conventions` its table, `rotkey help blender` one package's row.
#pragma once

#include <CLI/CLI.hpp>
#include <string>

#include "common.hpp"

namespace rotkey::cli {

struct HelpOptions {
  std::string topic;  // empty: what topics there are
};

void setupHelp(CLI::App& app, HelpOptions& options);
// Prints the topic to standard output: 0; an unknown topic is a usage error (1) naming the
// topics. `app` prints its own help for no topic.
int runHelp(const HelpOptions& options, const CLI::App& app);

}  // namespace rotkey::cli
