// The `testbed` program: one binary, one file per subcommand.
//
// A subcommand file holds a small options struct, a run function that takes it, and one add
// function that declares the subcommand on the program's CLI::App: its options bound to the
// struct's fields (CLI11 validators check ranges and choices), the run function as the callback CLI11
// calls after a good parse. main.cpp calls every add function from one list and only dispatches.
// Exit codes are part of the contract (../shared/DESIGN.md): 0 success, 1 a check failed, 2 bad
// input or usage. A command-line error is exit 2 before anything runs; while running, throw
// testbed::UsageError (or fw::Error) for exit 2.
#pragma once

#include <CLI/CLI.hpp>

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

/// Adds subcommand `name` to `program`. `summary` is its line in `testbed --help`; its own --help
/// starts "usage: testbed NAME SYNOPSIS", then `details`, then the options CLI11 lists.
[[nodiscard]] CLI::App* addCommand(CLI::App& program, const std::string& name, const std::string& summary,
                                   const std::string& synopsis, const std::string& details);

// One add function per subcommand file (main.cpp calls them in order). Each stores its run
// function's result, the exit status, in `exitStatus`.
void addBenchLightsCommand(CLI::App& program, int& exitStatus);  ///< bench_lights.cpp
void addBvhCheckCommand(CLI::App& program, int& exitStatus);    ///< bvh_check.cpp
void addCheckRenderCommand(CLI::App& program, int& exitStatus);  ///< check_render.cpp
void addCollideCommand(CLI::App& program, int& exitStatus);     ///< collide.cpp
void addMakeAssetsCommand(CLI::App& program, int& exitStatus);  ///< make_assets.cpp
void addPairsCommand(CLI::App& program, int& exitStatus);       ///< pairs.cpp
void addRandomScenesCommand(CLI::App& program, int& exitStatus);  ///< random_scenes.cpp
void addRaycastCommand(CLI::App& program, int& exitStatus);     ///< raycast.cpp
void addReferenceCommand(CLI::App& program, int& exitStatus);   ///< reference.cpp
void addRenderCommand(CLI::App& program, int& exitStatus);      ///< render.cpp
void addSceneCheckCommand(CLI::App& program, int& exitStatus);  ///< scene_check.cpp
void addViewCommand(CLI::App& program, int& exitStatus);        ///< view.cpp

}  // namespace testbed
