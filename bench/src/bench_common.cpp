#include "bench_common.hpp"

#include "fw/base/error.hpp"

#include <benchmark/benchmark.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>

namespace bench {

namespace {

int gFailures = 0;
std::string gUsage;
std::vector<FlagSpec> gSpecs;

void printHelp() {
  std::cout << gUsage << "\n\nOptions of this program:\n";
  for (const FlagSpec& s : gSpecs) {
    std::string left = "  --" + s.name + (s.isSwitch ? "" : "=<value>");
    if (left.size() < 28) left.resize(28, ' ');
    std::cout << left << ' ' << s.help << '\n';
  }
  std::cout << "\nGoogle Benchmark's options (see its documentation; e.g. --benchmark_filter=<regex>,\n"
               "--benchmark_repetitions=<n>, --benchmark_enable_random_interleaving=true,\n"
               "--benchmark_out=<file> --benchmark_out_format=json):\n";
  benchmark::PrintDefaultHelp();
}

}  // namespace

Flags::Flags(int& argc, char** argv, std::string usage, std::vector<FlagSpec> specs) {
  gUsage = std::move(usage);
  gSpecs = std::move(specs);
  int out = 1;
  for (int i = 1; i < argc; ++i) {
    const std::string_view arg = argv[i];
    if (arg == "--help" || arg == "-h") {
      printHelp();
      std::exit(0);
    }
    bool taken = false;
    for (const FlagSpec& s : gSpecs) {
      const std::string prefix = "--" + s.name;
      if (s.isSwitch && arg == prefix) {
        given_.emplace_back(s.name, "");
        taken = true;
      } else if (!s.isSwitch && arg.size() > prefix.size() && arg.substr(0, prefix.size() + 1) == prefix + "=") {
        given_.emplace_back(s.name, std::string(arg.substr(prefix.size() + 1)));
        taken = true;
      }
      if (taken) break;
    }
    if (!taken) argv[out++] = argv[i];
  }
  argc = out;
  benchmark::Initialize(&argc, argv, printHelp);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) std::exit(2);
}

bool Flags::has(std::string_view name) const {
  for (const auto& [k, v] : given_)
    if (k == name) return true;
  return false;
}

std::string Flags::value(std::string_view name, std::string_view fallback) const {
  for (const auto& [k, v] : given_)
    if (k == name) return v;
  return std::string(fallback);
}

std::uint64_t Flags::number(std::string_view name, std::uint64_t fallback) const {
  const std::string v = value(name, "");
  if (v.empty()) return fallback;
  char* end = nullptr;
  const unsigned long long n = std::strtoull(v.c_str(), &end, 10);
  if (end == v.c_str() || *end != '\0')
    throw fw::Error("--" + std::string(name) + "=" + v + ": expected a whole number");
  return n;
}

void fail(const std::string& message) {
  ++gFailures;
  std::cerr << "\n*** BENCH CHECK FAILED: " << message << " ***\n" << std::flush;
}

int failureCount() { return gFailures; }

glm::mat3 randomRotation(fw::cases::RandomSource& draw) {
  // Shoemake: a uniformly distributed unit quaternion from three uniform numbers.
  const double u1 = draw.unit(), u2 = draw.unit() * 6.283185307179586, u3 = draw.unit() * 6.283185307179586;
  const double a = std::sqrt(1.0 - u1), b = std::sqrt(u1);
  const double x = a * std::sin(u2), y = a * std::cos(u2), z = b * std::sin(u3), w = b * std::cos(u3);
  const glm::dmat3 r(1 - 2 * (y * y + z * z), 2 * (x * y + w * z), 2 * (x * z - w * y),   // column 0
                     2 * (x * y - w * z), 1 - 2 * (x * x + z * z), 2 * (y * z + w * x),   // column 1
                     2 * (x * z + w * y), 2 * (y * z - w * x), 1 - 2 * (x * x + y * y));  // column 2
  return glm::mat3(r);
}

glm::vec3 randomUnit(fw::cases::RandomSource& draw) { return randomRotation(draw)[0]; }

glm::mat4 affine(const glm::mat3& linear, const glm::vec3& translation) {
  glm::mat4 m(linear);
  m[3] = glm::vec4(translation, 1.0f);
  return m;
}

void progress(const std::string& message) {
  using Clock = std::chrono::steady_clock;
  static const Clock::time_point start = Clock::now();
  const double s = std::chrono::duration<double>(Clock::now() - start).count();
  std::fprintf(stderr, "[%7.1f s] %s\n", s, message.c_str());
}

void runBenchmarks() {
  progress("timing");
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
}

int guarded(const char* program, const std::function<void()>& body) {
  try {
    body();
  } catch (const std::exception& e) {
    std::cerr << program << ": " << e.what() << '\n';
    return 1;
  }
  return 0;
}

}  // namespace bench
