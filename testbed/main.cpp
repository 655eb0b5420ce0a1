// `testbed`: every user-facing job of the project is a subcommand of this one program.
// See ../shared/DESIGN.md for the contracts; `testbed --help` lists what is built in.
#include <algorithm>
#include <cstdio>
#include <exception>
#include <string>
#include <vector>

#include "command.hpp"

namespace testbed {

namespace {
std::vector<Command>& table() {
  static std::vector<Command> t;
  return t;
}
}  // namespace

void registerCommand(const Command& command) {
  auto& t = table();
  t.push_back(command);
  std::sort(t.begin(), t.end(), [](const Command& a, const Command& b) { return a.name < b.name; });
}

const std::vector<Command>& commands() { return table(); }

}  // namespace testbed

namespace {
void printUsage(std::FILE* out) {
  std::fputs("usage: testbed <command> [options]   (testbed <command> --help for details)\n\ncommands:\n", out);
  for (const auto& c : testbed::commands()) {
    std::fprintf(out, "  %-14.*s %.*s\n", static_cast<int>(c.name.size()), c.name.data(),
                 static_cast<int>(c.summary.size()), c.summary.data());
  }
}
}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    printUsage(stderr);
    return testbed::kExitBadInput;
  }
  const std::string name = argv[1];
  if (name == "--help" || name == "-h" || name == "help") {
    printUsage(stdout);
    return testbed::kExitOk;
  }
  const auto& cmds = testbed::commands();
  auto it = std::find_if(cmds.begin(), cmds.end(), [&](const testbed::Command& c) { return c.name == name; });
  if (it == cmds.end()) {
    std::fprintf(stderr, "testbed: unknown command '%s'\n", name.c_str());
    printUsage(stderr);
    return testbed::kExitBadInput;
  }
  const std::vector<std::string> args(argv + 2, argv + argc);
  try {
    return it->run(args);
  } catch (const testbed::UsageError& e) {
    std::fprintf(stderr, "testbed %s: %s\n", name.c_str(), e.what());
    return testbed::kExitBadInput;
  } catch (const std::exception& e) {
    // Library errors (fw::Error and friends) carry a message that names the file/field at fault.
    std::fprintf(stderr, "testbed %s: error: %s\n", name.c_str(), e.what());
    return testbed::kExitBadInput;
  }
}
