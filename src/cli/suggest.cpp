#include "suggest.hpp"

#include <algorithm>
#include <vector>

namespace rotkey::cli {
namespace {

// Edit distance with a swap of neighbours as one edit (optimal string alignment).
size_t editDistance(const std::string& a, const std::string& b) {
  std::vector<std::vector<size_t>> d(a.size() + 1, std::vector<size_t>(b.size() + 1));
  for (size_t i = 0; i <= a.size(); ++i) d[i][0] = i;
  for (size_t j = 0; j <= b.size(); ++j) d[0][j] = j;
  for (size_t i = 1; i <= a.size(); ++i) {
    for (size_t j = 1; j <= b.size(); ++j) {
      d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1)});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1]) d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
    }
  }
  return d[a.size()][b.size()];
}

std::string nearest(const std::string& word, const std::vector<std::string>& candidates) {
  std::string best;
  size_t best_distance = 3;
  for (const std::string& c : candidates) {
    const size_t distance = editDistance(word, c);
    if (distance < best_distance && distance < c.size() / 2 + 1) {
      best = c;
      best_distance = distance;
    }
  }
  return best;
}

bool known(const CLI::App& app, const std::string& name) {
  for (const CLI::App* a = &app; a; a = a->get_parent()) {
    if (a->get_option_no_throw(name)) return true;
  }
  return false;
}

}  // namespace

std::string suggestion(const CLI::App& app, int argc, char** argv) {
  const CLI::App* current = &app;
  bool positional_seen = false;  // a subcommand's own positional arguments come after its name
  for (int k = 1; k < argc; ++k) {
    const std::string arg = argv[k];
    if (arg.rfind("--", 0) == 0 && arg.size() > 2) {
      const std::string name = arg.substr(0, arg.find('='));
      if (known(*current, name)) continue;
      std::vector<std::string> names;
      for (const CLI::App* a = current; a; a = a->get_parent()) {
        for (const CLI::Option* option : a->get_options()) {
          for (const std::string& long_name : option->get_lnames()) names.push_back("--" + long_name);
        }
      }
      const std::string near = nearest(name, names);
      if (near.empty()) return {};
      const std::string of = current == &app ? std::string("rotkey") : current->get_name();
      return name + " is not an option of " + of + "; did you mean " + near + "?";
    }
    if (arg[0] == '-' || positional_seen) continue;
    // A word where a subcommand is expected (an option's value there is no near miss).
    const std::vector<CLI::App*> subs = const_cast<CLI::App*>(current)->get_subcommands([](CLI::App*) { return true; });
    const auto sub = std::find_if(subs.begin(), subs.end(), [&](const CLI::App* s) { return s->get_name() == arg; });
    if (sub != subs.end()) {
      current = *sub;
      continue;
    }
    std::vector<std::string> names;
    for (const CLI::App* s : subs) names.push_back(s->get_name());
    if (names.empty()) {
      positional_seen = true;
    } else if (const std::string near = nearest(arg, names); !near.empty()) {
      return arg + " is not a command; did you mean " + near + "?";
    }
  }
  return {};
}

}  // namespace rotkey::cli
