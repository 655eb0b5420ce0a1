// The `testbed` program: one binary, one file per subcommand.
//
// A subcommand file defines a run function and registers it with TESTBED_COMMAND; main.cpp only
// dispatches. Exit codes are part of the contract (../shared/DESIGN.md): 0 success, 1 a check
// failed, 2 bad input or usage. Throw testbed::UsageError (or fw::Error) for exit 2.
#pragma once

#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace testbed {

inline constexpr int kExitOk = 0;
inline constexpr int kExitCheckFailed = 1;
inline constexpr int kExitBadInput = 2;

/// Bad command line or bad input file: main prints "testbed <cmd>: <what>" and exits 2.
struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// One subcommand: its name, a one-line summary for `testbed --help`, and its entry point.
/// `args` excludes the program and subcommand names.
struct Command {
  std::string_view name;
  std::string_view summary;
  int (*run)(std::span<const std::string> args);
};

/// Adds a command to the table main.cpp dispatches on (called from static initialisers).
void registerCommand(const Command& command);
/// All registered commands, sorted by name.
[[nodiscard]] const std::vector<Command>& commands();

struct CommandRegistrar {
  explicit CommandRegistrar(const Command& command) { registerCommand(command); }
};

}  // namespace testbed

/// Registers `fn` as subcommand `name` (a string literal) with a one-line summary.
#define TESTBED_COMMAND(name, summary, fn) \
  static const ::testbed::CommandRegistrar testbedRegistrar_##fn{::testbed::Command{name, summary, fn}}
