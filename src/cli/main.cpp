// rotkey: parse the command line, dispatch to one subcommand, return its exit code.
#include <CLI/CLI.hpp>
#include <clocale>
#include <iostream>

#include "common.hpp"
#include "rotkey/platform/huge_page_heap.hpp"
#include "rotkey/platform/memory.hpp"
#include "batch.hpp"
#include "convert.hpp"
#include "diff.hpp"
#include "inspect.hpp"
#include "plot.hpp"
#include "sample.hpp"
#include "resample.hpp"
#include "suggest.hpp"

int main(int argc, char** argv) {
  rotkey::platform::restartWithHugePageHeapForBigInputs(argc, argv);
  std::setlocale(LC_ALL, "C");  // numbers are written the same everywhere
  rotkey::platform::keepFreedBlocksForReuse();  // each channel's work allocates and frees a few MB
  using namespace rotkey::cli;

  CLI::App app{"rotkey: orientation keyframes for glTF - read any rotation representation, "
               "resample with slerp or quaternion splines, write glTF animation channels.",
               "rotkey"};
  app.set_version_flag("--version", std::string("rotkey ") + ROTKEY_VERSION);
  app.require_subcommand(1);
  CommonOptions common;
  app.add_flag("-q,--quiet", common.quiet, "Print nothing but errors");
  app.add_flag("-v,--verbose", common.verbose, "Print notes about what was done");
  app.fallthrough();

  ConvertOptions convert;
  setupConvert(app, convert);
  ResampleArguments resample;
  setupResample(app, resample);
  InspectOptions inspect;
  setupInspect(app, inspect);
  SampleOptions sample;
  setupSample(app, sample);
  DiffOptions diff;
  setupDiff(app, diff);
  PlotOptions plot;
  setupPlot(app, plot);
  BatchOptions batch;
  setupBatch(app, batch);

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    // Every other CLI11 error is a usage error: exit code 1 of the contract.
    const std::string near = suggestion(app, argc, argv);
    std::cerr << "rotkey: error: " << (near.empty() ? e.what() : near) << "\nRun 'rotkey --help' for usage.\n";
    return 1;
  }

  if (app.got_subcommand("convert")) return runConvert(convert, common);
  if (app.got_subcommand("resample")) return runResample(resample, common);
  if (app.got_subcommand("inspect")) return runInspect(inspect, common);
  if (app.got_subcommand("sample")) return runSample(sample, common);
  if (app.got_subcommand("diff")) return runDiff(diff, common);
  if (app.got_subcommand("plot")) return runPlot(plot, common);
  if (app.got_subcommand("batch")) return runBatch(batch, common, app, argc, argv);
  return 1;
}
