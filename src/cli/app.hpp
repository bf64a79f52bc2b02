// rotkey's whole command line: every subcommand and option, defined once for the parser
// (main.cpp) and for the manual page and shell completions made from it (tools/manual.cpp).
#pragma once

#include <CLI/CLI.hpp>

#include "batch.hpp"
#include "common.hpp"
#include "convert.hpp"
#include "diff.hpp"
#include "help.hpp"
#include "inspect.hpp"
#include "plot.hpp"
#include "resample.hpp"
#include "sample.hpp"

namespace rotkey::cli {

// Where the parser puts what each subcommand was given.
struct Commands {
  CommonOptions common;
  ConvertOptions convert;
  ResampleArguments resample;
  InspectOptions inspect;
  SampleOptions sample;
  DiffOptions diff;
  PlotOptions plot;
  BatchOptions batch;
  HelpOptions help;
};

// The description rotkey's App is made with.
extern const char* const kDescription;

// Defines every option and subcommand of `app` (made with kDescription and the name "rotkey"),
// bound to `commands`, which must outlive it.
void setupApp(CLI::App& app, Commands& commands);

}  // namespace rotkey::cli
