#include "help.hpp"

#include <algorithm>
#include <cctype>
#include <iostream>
#include <sstream>
#include <vector>

#include "rotkey/conventions_page.hpp"

namespace rotkey::cli {
namespace {

// The cells of a Markdown table row, trimmed, backticks dropped.
std::vector<std::string> cellsOf(const std::string& line) {
  std::vector<std::string> cells;
  std::string cell;
  for (size_t i = 1; i < line.size(); ++i) {
    if (line[i] == '|') {
      const size_t first = cell.find_first_not_of(' '), last = cell.find_last_not_of(' ');
      cells.push_back(first == std::string::npos ? "" : cell.substr(first, last - first + 1));
      cell.clear();
    } else if (line[i] != '`') {
      cell += line[i];
    }
  }
  return cells;
}

// The conventions table: its header, then a row a package.
std::vector<std::vector<std::string>> conventionsTable() {
  std::vector<std::vector<std::string>> rows;
  std::istringstream page(kConventionsPage);
  std::string line;
  while (std::getline(page, line)) {
    if (line.rfind("|---", 0) == 0) continue;  // under the header
    if (line.rfind("| ", 0) != 0) {
      if (!rows.empty()) break;  // the table ends
      continue;
    }
    rows.push_back(cellsOf(line));
  }
  return rows;
}

// "3ds Max" and "3dsmax", "three.js" and "threejs" alike.
std::string key(const std::string& name) {
  std::string out;
  for (const char c : name) {
    if (std::isalnum(static_cast<unsigned char>(c))) out += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  }
  return out;
}

}  // namespace

void setupHelp(CLI::App& app, HelpOptions& options) {
  CLI::App* help = app.add_subcommand("help", "Which --rotation, --order and --frame match a package's Euler angles (docs/conventions.md).");
  setExamples(*help, {"rotkey help conventions", "rotkey help blender"}, "");
  help->add_option("topic", options.topic, "conventions, or a package: Blender, Maya, 3ds Max, MotionBuilder, Houdini, Unity, Unreal, Godot, three.js, BVH, FBX");
}

int runHelp(const HelpOptions& options, const CLI::App& app) {
  const std::vector<std::vector<std::string>> rows = conventionsTable();
  std::string names;
  for (size_t r = 1; r < rows.size(); ++r) names += (r > 1 ? ", " : "") + rows[r][0];
  if (options.topic.empty()) {
    std::cout << app.help() << "\nTopics: rotkey help conventions, or rotkey help PACKAGE for one of " << names << ".\n";
    return 0;
  }
  if (key(options.topic) == "conventions") {
    std::cout << "Which keyframe JSON rotation/order (and convert --rotation/--order/--frame) give each package's rotation:\n\n";
    for (size_t r = 1; r < rows.size(); ++r) {
      std::cout << rows[r][0] << ": " << rows[r][2] << ", values " << rows[r][3] << "\n";
    }
    std::cout << "\nrotkey help PACKAGE says more of one; the whole guide is docs/conventions.md.\n";
    return 0;
  }
  for (size_t r = 1; r < rows.size(); ++r) {
    if (key(rows[r][0]) != key(options.topic)) continue;
    for (size_t c = 0; c < rows[r].size() && c < rows[0].size(); ++c) std::cout << rows[0][c] << ": " << rows[r][c] << "\n";
    return 0;
  }
  std::cerr << "rotkey: error: help " << options.topic << ": use conventions or one of " << names << "\n";
  return 1;
}

}  // namespace rotkey::cli
