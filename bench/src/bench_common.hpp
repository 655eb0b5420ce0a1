// What both benchmark programs share: their own command-line flags (taken out of argv before Google
// Benchmark sees the rest), the help text, and the failure record that makes a run exit non-zero
// when a check fails (a pair count that disagrees, a verdict table that could not be written).
#pragma once

#include "fw/cases/cases.hpp"

#include <glm/glm.hpp>

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace bench {

/// One flag of a program: "--name=value" (or "--name" for a switch) and its help line.
struct FlagSpec {
  std::string name;       ///< without the leading "--"
  std::string help;       ///< one line for --help
  bool isSwitch = false;  ///< takes no value
};

/// The flags a program was given (those it declared), by name.
class Flags {
 public:
  /// Removes the declared flags from argv (argc shrinks); prints `usage`, the flags and Google
  /// Benchmark's own help on --help / -h and exits 0 (a program's main may exit; the library may not).
  Flags(int& argc, char** argv, std::string usage, std::vector<FlagSpec> specs);
  /// True if the switch was given.
  [[nodiscard]] bool has(std::string_view name) const;
  /// The value of a flag, or `fallback`.
  [[nodiscard]] std::string value(std::string_view name, std::string_view fallback) const;
  /// The value as an unsigned number (fw::Error if it is not one), or `fallback`.
  [[nodiscard]] std::uint64_t number(std::string_view name, std::uint64_t fallback) const;

 private:
  std::vector<std::pair<std::string, std::string>> given_;
};

/// Records a failed check (printed at once to stderr, loudly); the run exits non-zero at the end.
void fail(const std::string& message);
/// Number of failures recorded.
[[nodiscard]] int failureCount();

/// A uniformly random rotation (Shoemake's method from three draws).
[[nodiscard]] glm::mat3 randomRotation(fw::cases::RandomSource& draw);
/// A uniformly random unit vector.
[[nodiscard]] glm::vec3 randomUnit(fw::cases::RandomSource& draw);
/// A 4x4 affine matrix from a linear part and a translation.
[[nodiscard]] glm::mat4 affine(const glm::mat3& linear, const glm::vec3& translation);

/// Prints a progress line to stderr (benchmark output stays on stdout).
void progress(const std::string& message);

/// Runs the registered benchmarks after a "timing" progress line, then shuts Google Benchmark down.
void runBenchmarks();

/// A program's main body: runs `body` (which registers and runs the benchmarks) and prints an
/// exception out of it as "<program>: <what>". Returns 0, or 1 after an exception.
[[nodiscard]] int guarded(const char* program, const std::function<void()>& body);

}  // namespace bench
