#include "app.hpp"

#include "version.hpp"

namespace rotkey::cli {

const char* const kDescription =
    "rotkey: orientation keyframes for glTF - read any rotation representation, "
    "resample with slerp or quaternion splines, write glTF animation channels.";

void setupApp(CLI::App& app, Commands& commands) {
  app.set_version_flag("--version", versionText());
  app.require_subcommand(1);
  app.add_flag("-q,--quiet", commands.common.quiet, "Print nothing but errors");
  app.add_flag("-v,--verbose", commands.common.verbose, "Print notes about what was done");
  app.fallthrough();
  app.footer("Conventions of Blender, Maya, Unity and other packages (which --rotation, --order and --frame): "
             "rotkey help conventions, and docs/conventions.md, installed as share/doc/rotkey/docs/conventions.md (in /usr from the Debian package). Exit codes: 0 done, 1 usage, 2 bad input, "
             "3 a tolerance or --max-error not met, 4 an output that cannot be written.");
  setupConvert(app, commands.convert);
  setupResample(app, commands.resample);
  setupInspect(app, commands.inspect);
  setupSample(app, commands.sample);
  setupDiff(app, commands.diff);
  setupPlot(app, commands.plot);
  setupBatch(app, commands.batch);
  setupHelp(app, commands.help);
}

}  // namespace rotkey::cli
