// rotkey batch (convert|resample) [OPTIONS] -o OUTDIR IN...: one output per input, in parallel.
//
// Each input is its own rotkey process with the same options (so every output is byte-identical
// to running the files one by one); their messages are printed in input order, then a summary.
// The exit code is the worst of the inputs'.
#pragma once

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

#include "common.hpp"
#include "convert.hpp"
#include "resample.hpp"

namespace rotkey::cli {

struct BatchOptions {
  int jobs = 0;  // 0: one per core
  std::vector<std::string> inputs;
  ConvertOptions convert;
  ResampleArguments resample;
};

void setupBatch(CLI::App& app, BatchOptions& options);
int runBatch(const BatchOptions& options, const CommonOptions& common, const CLI::App& app, int argc, char** argv);

}  // namespace rotkey::cli
