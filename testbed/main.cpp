// `testbed`: every user-facing job of the project is a subcommand of this one program.
// docs/commands.md has the command table and exit codes; `testbed --help` lists what is built in.
//
// The command line is parsed by CLI11. main maps its outcomes onto the exit codes of command.hpp:
// --help is exit 0, every parse error (unknown option, missing or out-of-range value, ...) is exit 2
// with CLI11's message, which names the option; errors thrown while a command runs are exit 2 as
// "testbed <cmd>: <what>".
#include <cstdio>
#include <exception>
#include <memory>
#include <string>
#include <string_view>
#include <utility>

#include "command.hpp"

namespace {

/// Help text laid out as "usage: testbed CMD SYNOPSIS", a blank line, the details, then CLI11's
/// lists of arguments, options and subcommands. (CLI11's own usage line would only say
/// "[OPTIONS] SCENE.json"; the synopsis also says which options belong together.)
class CommandHelp final : public CLI::Formatter {
 public:
  CommandHelp(std::string synopsis, std::string details)
      : synopsis_(std::move(synopsis)), details_(std::move(details)) {}

  std::string make_description(const CLI::App* /*app*/) const override { return {}; }
  std::string make_usage(const CLI::App* /*app*/, std::string name) const override {
    return "usage: " + name + " " + synopsis_ + "\n\n" + details_ + "\n";
  }

 private:
  std::string synopsis_, details_;
};

/// "testbed" or "testbed <cmd>" for the command the parse reached.
std::string commandPath(const CLI::App& program) {
  const auto selected = program.get_subcommands();
  return selected.empty() ? program.get_name() : program.get_name() + " " + selected.front()->get_name();
}

}  // namespace

CLI::App* testbed::addCommand(CLI::App& program, const CommandText& text) {
  CLI::App* command = program.add_subcommand(text.name, text.summary);
  command->formatter(std::make_shared<CommandHelp>(text.synopsis, text.details));
  return command;
}

int main(int argc, char** argv) {
  CLI::App program{"", "testbed"};
  program.formatter(std::make_shared<CommandHelp>("<command> [options]   (testbed <command> --help for details)",
                                                  "Every user-facing job of the project is a subcommand."));
  program.require_subcommand(1);
  // As before CLI11, an option given twice keeps its last value. Subcommands inherit this default.
  program.option_defaults()->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);

  int exitStatus = testbed::kExitOk;
  for (const auto add : {&testbed::addBenchLightsCommand, &testbed::addBvhCheckCommand, &testbed::addCheckRenderCommand,
                         &testbed::addCollideCommand, &testbed::addMakeAssetsCommand, &testbed::addPairsCommand,
                         &testbed::addRandomScenesCommand, &testbed::addRaycastCommand, &testbed::addReferenceCommand,
                         &testbed::addRenderCommand, &testbed::addReportCommand, &testbed::addSamplesCommand,
                         &testbed::addSceneCheckCommand, &testbed::addViewCommand}) {
    add(program, exitStatus);
  }
  testbed::addMergeStatsCommand(program, exitStatus);

  if (argc < 2) {
    std::fputs(program.help().c_str(), stderr);
    return testbed::kExitBadInput;
  }
  const std::string_view first = argv[1];
  if (first == "help") {
    std::fputs(program.help().c_str(), stdout);
    return testbed::kExitOk;
  }
  if (first != "--help" && first != "-h" &&
      std::as_const(program).get_subcommands([&](const CLI::App* c) { return c->get_name() == first; }).empty()) {
    std::fprintf(stderr, "testbed: unknown command '%s'\n%s", argv[1], program.help().c_str());
    return testbed::kExitBadInput;
  }

  try {
    program.parse(argc, argv);  // runs the chosen command's callback after a good parse
    return exitStatus;
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == static_cast<int>(CLI::ExitCodes::Success)) return program.exit(e);  // --help
    const std::string path = commandPath(program);
    std::fprintf(stderr, "%s: %s (see %s --help)\n", path.c_str(), e.what(), path.c_str());
    return testbed::kExitBadInput;
  } catch (const testbed::UsageError& e) {
    std::fprintf(stderr, "%s: %s\n", commandPath(program).c_str(), e.what());
    return testbed::kExitBadInput;
  } catch (const std::exception& e) {
    // Library errors (fw::Error and friends) carry a message that names the file/field at fault.
    std::fprintf(stderr, "%s: error: %s\n", commandPath(program).c_str(), e.what());
    return testbed::kExitBadInput;
  }
}
