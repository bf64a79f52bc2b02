// rotkey_manual: writes rotkey's manual page and its bash and zsh completions, made from the
// same command line definitions rotkey parses with (cli/app.hpp), at build time.
// Usage: rotkey_manual MAN_PAGE BASH_COMPLETION ZSH_COMPLETION
#include <fstream>
#include <iostream>

#include "cli/app.hpp"
#include "cli/manual.hpp"
#include "cli/version.hpp"

namespace {

bool write(const char* path, const std::string& text) {
  std::ofstream file(path, std::ios::binary);
  file << text;
  file.close();
  if (!file) std::cerr << "rotkey_manual: cannot write " << path << "\n";
  return static_cast<bool>(file);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 4) {
    std::cerr << "usage: rotkey_manual MAN_PAGE BASH_COMPLETION ZSH_COMPLETION\n";
    return 1;
  }
  using namespace rotkey::cli;
  CLI::App app{kDescription, "rotkey"};
  Commands commands;
  setupApp(app, commands);
  const bool ok = write(argv[1], manPage(app, versionText())) && write(argv[2], bashCompletion(app)) && write(argv[3], zshCompletion(app));
  return ok ? 0 : 2;
}
