// The `testbed` program: one binary, one file per subcommand.
//
// A subcommand file holds a small options struct, a run function that takes it, and one add
// function that declares the subcommand on the program's CLI::App: its options bound to the
// struct's fields (CLI11 validators check ranges and choices), the run function as the callback CLI11
// calls after a good parse. main.cpp calls every add function from one list and only dispatches.
// Exit codes are part of the contract (docs/commands.md): 0 success, 1 a check failed, 2 bad
// input or usage. A command-line error is exit 2 before anything runs; while running, throw
// testbed::UsageError (or fw::Error) for exit 2.
#pragma once

#include <CLI/CLI.hpp>

#include <memory>
#include <stdexcept>
#include <string>

namespace testbed {

inline constexpr int kExitOk = 0;
inline constexpr int kExitCheckFailed = 1;
inline constexpr int kExitBadInput = 2;

/// Bad input found while running: main prints "testbed <cmd>: <what>" and exits 2.
struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// What a subcommand says about itself.
struct CommandText {
  std::string name;      ///< the subcommand's name
  std::string summary;   ///< its line in `testbed --help`
  std::string synopsis;  ///< its own --help starts "usage: testbed NAME SYNOPSIS"
  std::string details;   ///< then this paragraph, then the options CLI11 lists
};

/// Adds the subcommand `text` describes to `program`.
[[nodiscard]] CLI::App* addCommand(CLI::App& program, const CommandText& text);

/// A subcommand and the options struct its options bind to.
template <class Args>
struct Command {
  CLI::App* app;               ///< the subcommand (add its options here)
  std::shared_ptr<Args> args;  ///< the values the parse fills in
};

/// Adds the subcommand `text` describes, with a fresh Args for its options and `run(args)` as the
/// callback CLI11 calls after a good parse; run's result, the exit status, goes to `exitStatus`.
template <class Args>
[[nodiscard]] Command<Args> addCommand(CLI::App& program, const CommandText& text, int& exitStatus,
                                       int (*run)(const Args&)) {
  auto args = std::make_shared<Args>();
  CLI::App* app = addCommand(program, text);
  app->callback([args, &exitStatus, run] { exitStatus = run(*args); });
  return {app, args};
}

/// What each subcommand file defines: declare the subcommand on `program` and store its run
/// function's result, the exit status, in `exitStatus`. main.cpp calls them in order.
using AddCommand = void(CLI::App& program, int& exitStatus);

/// One per subcommand, in the file named after it (addRandomScenesCommand: random_scenes.cpp).
AddCommand addBenchLightsCommand, addBvhCheckCommand, addCheckRenderCommand, addCollideCommand, addMakeAssetsCommand,
    addPairsCommand, addRandomScenesCommand, addRaycastCommand, addReferenceCommand, addRenderCommand,
    addMergeStatsCommand, addSamplesCommand, addSceneCheckCommand, addViewCommand;
/// `testbed report` (report.cpp; its sections in report_*.cpp).
AddCommand addReportCommand;

}  // namespace testbed
