// rotkey: parse the command line, dispatch to one subcommand, return its exit code.
#include <CLI/CLI.hpp>
#include <clocale>
#include <iostream>

#include "app.hpp"
#include "rotkey/platform/huge_page_heap.hpp"
#include "rotkey/platform/memory.hpp"
#include "suggest.hpp"

int main(int argc, char** argv) {
  rotkey::platform::restartWithHugePageHeapForBigInputs(argc, argv);
  std::setlocale(LC_ALL, "C");  // numbers are written the same everywhere
  rotkey::platform::keepFreedBlocksForReuse();  // each channel's work allocates and frees a few MB
  using namespace rotkey::cli;

  CLI::App app{kDescription, "rotkey"};
  Commands c;
  setupApp(app, c);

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

  if (app.got_subcommand("convert")) return runConvert(c.convert, c.common);
  if (app.got_subcommand("resample")) return runResample(c.resample, c.common);
  if (app.got_subcommand("inspect")) return runInspect(c.inspect, c.common);
  if (app.got_subcommand("sample")) return runSample(c.sample, c.common);
  if (app.got_subcommand("diff")) return runDiff(c.diff, c.common);
  if (app.got_subcommand("plot")) return runPlot(c.plot, c.common);
  if (app.got_subcommand("batch")) return runBatch(c.batch, c.common, app, argc, argv);
  if (app.got_subcommand("help")) return runHelp(c.help, app);
  return 1;
}
