#include "manual.hpp"

#include <map>
#include <sstream>
#include <vector>

namespace rotkey::cli {
namespace {

// A subcommand with the words that lead to it: "", "convert", "batch resample".
struct Command {
  std::string path;
  const CLI::App* app;
};

void collect(const CLI::App* app, const std::string& path, std::vector<Command>& out) {
  out.push_back({path, app});
  for (const CLI::App* sub : app->get_subcommands([](const CLI::App*) { return true; })) {
    collect(sub, path.empty() ? sub->get_name() : path + " " + sub->get_name(), out);
  }
}

std::vector<Command> commands(const CLI::App& app) {
  std::vector<Command> out;
  collect(&app, "", out);
  return out;
}

std::vector<const CLI::App*> subcommandsOf(const CLI::App* app) { return app->get_subcommands([](const CLI::App*) { return true; }); }

// A flag has no type name (CLI11 gives every option that takes a value one: TEXT, FLOAT, ...).
bool takesValue(const CLI::Option* option) { return !option->get_type_name().empty(); }

// Every name of a named option: "-o", "--output".
std::vector<std::string> names(const CLI::Option* option) {
  std::vector<std::string> out;
  for (const std::string& s : option->get_snames()) out.push_back("-" + s);
  for (const std::string& l : option->get_lnames()) out.push_back("--" + l);
  return out;
}

std::vector<const CLI::Option*> named(const CLI::App* app) {
  return app->get_options([](const CLI::Option* o) { return !o->get_positional(); });
}

std::vector<const CLI::Option*> positionals(const CLI::App* app) {
  return app->get_options([](const CLI::Option* o) { return o->get_positional(); });
}

// The values of the options that take one of a fixed set (the parsers check them by hand, so
// CLI11 does not know them). Keyed by option name; plot's --rotation takes fewer.
const std::map<std::string, std::string>& valueChoices() {
  static const std::map<std::string, std::string> choices{
      {"--from", "json gltf glb bvh fbx"},
      {"--to", "json gltf glb"},
      {"--rotation", "quaternion matrix euler fixed heading-pitch-roll axis-angle rotation-vector"},
      {"--order", "XYZ XZY YXZ YZX ZXY ZYX XYX XZX YXY YZY ZXZ ZYZ xyzw wxyz"},
      {"--frame", "intrinsic extrinsic"},
      {"--unit", "deg rad"},
      {"--method", "step slerp nlerp bezier squad source"},
      {"--output-interpolation", "linear cubicspline"},
  };
  return choices;
}

std::string choicesFor(const Command& command, const std::string& option) {
  if (command.path == "plot" && option == "--rotation") return "quaternion euler fixed";
  const auto found = valueChoices().find(option);
  return found == valueChoices().end() ? "" : found->second;
}

// Options whose value is a file to be written or read.
bool takesFile(const std::string& option) { return option == "-o" || option == "--output" || option == "--report" || option == "--into"; }

// The case patterns that follow the words to a subcommand: "batch/resample" -> "batch resample".
std::vector<std::pair<std::string, std::string>> pathSteps(const std::vector<Command>& all) {
  std::vector<std::pair<std::string, std::string>> steps;
  for (const Command& command : all) {
    for (const CLI::App* sub : subcommandsOf(command.app)) {
      steps.push_back({command.path + "/" + sub->get_name(), command.path.empty() ? sub->get_name() : command.path + " " + sub->get_name()});
    }
  }
  return steps;
}

// What to offer after an option that takes a value: one of its choices, a file, or nothing.
struct ValueRule {
  std::string pattern;  // "\"convert/-o\"|\"convert/--output\""
  std::string choices;  // empty: none
  bool file = false;
};

std::vector<ValueRule> valueRules(const std::vector<Command>& all) {
  std::vector<ValueRule> rules;
  for (const Command& command : all) {
    for (const CLI::Option* option : named(command.app)) {
      if (!takesValue(option)) continue;
      ValueRule rule;
      for (const std::string& name : names(option)) rule.pattern += (rule.pattern.empty() ? "" : "|") + ("\"" + command.path + "/" + name + "\"");
      rule.choices = choicesFor(command, names(option).back());
      rule.file = rule.choices.empty() && takesFile(names(option).back());
      rules.push_back(rule);
    }
  }
  return rules;
}

// --- roff -------------------------------------------------------------------------------

// Text safe in roff: backslashes escaped, hyphens as minus signs (so that options can be
// searched and copied), a line that would start with a control character protected.
std::string roff(const std::string& text) {
  std::string out;
  bool line_start = true;
  for (const char c : text) {
    if (line_start && (c == '.' || c == '\'')) out += "\\&";
    if (c == '\\') out += "\\e";
    else if (c == '-') out += "\\-";
    else out += c;
    line_start = c == '\n';
  }
  return out;
}

std::string optionTag(const CLI::Option* option) {
  std::string tag;
  for (const std::string& name : names(option)) tag += (tag.empty() ? "" : ", ") + std::string("\\fB") + roff(name) + "\\fR";
  if (takesValue(option)) tag += " \\fI" + roff(option->get_type_name()) + "\\fR";
  return tag;
}

// A description: its lines as they are (they hold examples), in no-fill mode.
void describe(std::ostringstream& out, const std::string& text) {
  if (text.empty()) return;
  out << ".nf\n" << roff(text) << "\n.fi\n";
}

void manOptions(std::ostringstream& out, const CLI::App* app) {
  for (const CLI::Option* option : positionals(app)) {
    out << ".TP\n\\fI" << roff(option->get_name()) << "\\fR\n" << roff(option->get_description()) << "\n";
  }
  for (const CLI::Option* option : named(app)) {
    out << ".TP\n" << optionTag(option) << "\n" << roff(option->get_description()) << "\n";
  }
}

}  // namespace

std::string manPage(const CLI::App& app, const std::string& version) {
  std::ostringstream out;
  out << ".TH ROTKEY 1 \"\" \"" << roff(version) << "\" \"User Commands\"\n";
  out << ".SH NAME\nrotkey \\- convert, resample and inspect glTF rotation keyframes\n";
  out << ".SH SYNOPSIS\n.B rotkey\n[\\fB\\-q\\fR | \\fB\\-v\\fR] \\fICOMMAND\\fR [\\fIOPTIONS\\fR] \\fIINPUT\\fR ...\n";
  for (const Command& command : commands(app)) {
    if (command.path.empty()) continue;
    out << ".br\n.B rotkey " << roff(command.path) << "\n[\\fIOPTIONS\\fR]";
    if (!subcommandsOf(command.app).empty()) out << " \\fISUBCOMMAND\\fR";
    for (const CLI::Option* option : positionals(command.app)) out << " \\fI" << roff(option->get_name()) << "\\fR";
    out << "\n";
  }
  out << ".SH DESCRIPTION\n" << roff(app.get_description()) << "\n";
  out << ".PP\nrotkey reads keyframe JSON, glTF (.gltf, .glb, compressed with EXT_meshopt_compression too) and BVH,\n"
         "and writes keyframe JSON and glTF 2.0. Angles in options are degrees; times are seconds.\n";
  out << ".SH OPTIONS\n";
  manOptions(out, &app);
  out << ".SH COMMANDS\n";
  for (const Command& command : commands(app)) {
    if (command.path.empty()) continue;
    out << ".SS \"rotkey " << roff(command.path) << "\"\n";
    describe(out, command.app->get_description());
    if (!command.app->get_footer().empty()) {
      out << ".PP\n";
      describe(out, command.app->get_footer());
    }
    if (!subcommandsOf(command.app).empty()) {
      out << ".PP\nSubcommands:";
      for (const CLI::App* sub : subcommandsOf(command.app)) out << " \\fB" << roff(sub->get_name()) << "\\fR";
      out << ".\n";
    }
    manOptions(out, command.app);
  }
  out << ".SH EXIT STATUS\n"
         ".TP\n0\nsuccess\n"
         ".TP\n1\nusage error\n"
         ".TP\n2\ninput unreadable or invalid (the message names the file and the place)\n"
         ".TP\n3\nthe work could not meet what was asked (a tolerance, \\fB\\-\\-max\\-error\\fR)\n"
         ".TP\n4\nan output could not be written\n";
  out << ".SH SAFETY\nOn any error nothing is written. An output replaces its file atomically; no path written may be one\n"
         "read (except \\fB\\-o\\fR naming the input itself).\n";
  out << ".SH FILES\n.TP\n\\fIshare/doc/rotkey/docs/conventions.md\\fR\n"
         "Which \\fB\\-\\-rotation\\fR, \\fB\\-\\-order\\fR and \\fB\\-\\-frame\\fR match the Euler angles of Blender, Maya,\n"
         "3ds Max, MotionBuilder, Houdini, Unity, Unreal, Godot, three.js, BVH and FBX.\n"
         ".TP\n\\fIshare/doc/rotkey/\\fR\nThe README, CHANGELOG.md and docs/: the CLI reference (cli.md), the formats (format.md), the numerics.\n"
         ".PP\nThese paths are under the prefix rotkey is installed in: /usr for the Debian package.\n";
  return out.str();
}

std::string bashCompletion(const CLI::App& app) {
  const std::vector<Command> all = commands(app);
  std::ostringstream out;
  out << "# bash completion for rotkey, generated from its command line definitions (tools/manual.cpp)\n"
         "_rotkey() {\n"
         "  local cur=\"${COMP_WORDS[COMP_CWORD]}\" prev=\"${COMP_WORDS[COMP_CWORD-1]}\" path=\"\" i\n"
         "  for ((i = 1; i < COMP_CWORD; i++)); do\n"
         "    case \"$path/${COMP_WORDS[i]}\" in\n";
  for (const auto& [pattern, next] : pathSteps(all)) out << "      \"" << pattern << "\") path=\"" << next << "\" ;;\n";
  out << "    esac\n  done\n  case \"$path/$prev\" in\n";
  for (const ValueRule& rule : valueRules(all)) {
    if (!rule.choices.empty()) {
      out << "    " << rule.pattern << ") COMPREPLY=($(compgen -W \"" << rule.choices << "\" -- \"$cur\")); return ;;\n";
    } else if (rule.file) {
      out << "    " << rule.pattern << ") compopt -o filenames 2>/dev/null; COMPREPLY=($(compgen -f -- \"$cur\")); return ;;\n";
    } else {
      out << "    " << rule.pattern << ") return ;;\n";  // a number or a list: nothing to offer
    }
  }
  out << "  esac\n  local words=\"\" files=0\n  case \"$path\" in\n";
  for (const Command& command : all) {
    std::string words;
    for (const CLI::App* sub : subcommandsOf(command.app)) words += sub->get_name() + " ";
    for (const CLI::Option* option : named(command.app)) {
      for (const std::string& name : names(option)) words += name + " ";
    }
    if (!words.empty()) words.pop_back();
    out << "    \"" << command.path << "\") words=\"" << words << "\"" << (positionals(command.app).empty() ? "" : "; files=1") << " ;;\n";
  }
  out << "  esac\n"
         "  if [[ $files == 1 && $cur != -* ]]; then\n"
         "    compopt -o filenames 2>/dev/null\n"
         "    COMPREPLY=($(compgen -f -- \"$cur\"))\n"
         "  else\n"
         "    COMPREPLY=($(compgen -W \"$words\" -- \"$cur\"))\n"
         "  fi\n"
         "}\n"
         "complete -F _rotkey rotkey\n";
  return out.str();
}

std::string zshCompletion(const CLI::App& app) {
  const std::vector<Command> all = commands(app);
  std::ostringstream out;
  out << "#compdef rotkey\n"
         "# zsh completion for rotkey, generated from its command line definitions (tools/manual.cpp)\n"
         "local cur=\"${words[CURRENT]}\" prev=\"${words[CURRENT-1]}\" cmdpath=\"\" i\n"
         "for ((i = 2; i < CURRENT; i++)); do\n"
         "  case \"$cmdpath/${words[i]}\" in\n";
  for (const auto& [pattern, next] : pathSteps(all)) out << "    \"" << pattern << "\") cmdpath=\"" << next << "\" ;;\n";
  out << "  esac\ndone\ncase \"$cmdpath/$prev\" in\n";
  for (const ValueRule& rule : valueRules(all)) {
    if (!rule.choices.empty()) {
      out << "  " << rule.pattern << ") compadd -- " << rule.choices << "; return ;;\n";
    } else if (rule.file) {
      out << "  " << rule.pattern << ") _files; return ;;\n";
    } else {
      out << "  " << rule.pattern << ") return 1 ;;\n";
    }
  }
  out << "esac\ncase \"$cmdpath\" in\n";
  for (const Command& command : all) {
    std::vector<std::string> subs, options;
    for (const CLI::App* sub : subcommandsOf(command.app)) subs.push_back(sub->get_name() + ":" + sub->get_description().substr(0, sub->get_description().find('\n')));
    for (const CLI::Option* option : named(command.app)) {
      for (const std::string& name : names(option)) options.push_back(name);
    }
    out << "  \"" << command.path << "\")\n";
    std::string option_words;
    for (const std::string& o : options) option_words += " " + o;
    if (!subs.empty()) {
      out << "    if [[ $cur == -* ]]; then compadd --" << option_words << "; else\n      local -a subcommands=(";
      for (const std::string& s : subs) {
        std::string quoted;
        for (const char c : s) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
        out << " '" << quoted << "'";
      }
      out << ")\n      _describe command subcommands\n    fi ;;\n";
    } else if (!positionals(command.app).empty()) {
      out << "    if [[ $cur == -* ]]; then compadd --" << option_words << "; else _files; fi ;;\n";
    } else {
      out << "    compadd --" << option_words << " ;;\n";
    }
  }
  out << "esac\n";
  return out.str();
}

}  // namespace rotkey::cli
