// The replay driver of a fuzz target (no clang, no libFuzzer): runs inputs through the target's
// LLVMFuzzerTestOneInput and reports its findings (fuzz/finding.hpp) with the input that found each
// one. Linked with fuzz/sat (fuzz_sat_replay) and fuzz/bvh (bvh_fuzz_replay, built by tests/bvh).
//
//   fuzz_sat_replay [--keep-going] [--random N [--seed S] [--max-len L]] [--findings FILE.jsonl] [PATH...]
//   fuzz_sat_replay --print-cases PATH...
//
// PATH: an input file, or a directory whose files are replayed (in name order). Exit 0 when no input
// found anything, 1 when one did, 2 on bad usage: a PATH that does not exist or a file that cannot
// be read (named before anything runs), or no input at all.
#include "finding.hpp"

#include "fw/cases/cases.hpp"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <optional>
#include <string>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

namespace {

constexpr int kExitOk = 0, kExitFinding = 1, kExitBadInput = 2;

/// The command line.
struct ReplayArgs {
  std::vector<std::string> paths;
  bool keepGoing = false;
  std::int64_t random = 0;
  std::int64_t seed = 1;
  std::int64_t maxLen = 256;
  std::optional<std::string> findings;
  bool printCases = false;
};

/// Bad usage found after parsing: exit 2 with this message.
struct BadInput {
  std::string what;
};

/// One input: its name in messages and its bytes.
struct Input {
  std::string name;
  std::vector<std::uint8_t> bytes;
};

std::vector<std::uint8_t> readFile(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw BadInput{path.string() + ": cannot read this file"};
  std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) throw BadInput{path.string() + ": read error"};
  return bytes;
}

/// Every input of the paths, read up front (a missing or unreadable one is exit 2 before any runs).
std::vector<Input> readInputs(const std::vector<std::string>& paths) {
  std::vector<Input> out;
  for (const std::string& p : paths) {
    std::error_code ec;
    const auto status = std::filesystem::status(p, ec);
    if (ec || !std::filesystem::exists(status)) throw BadInput{p + ": no such file or directory"};
    std::vector<std::filesystem::path> files;
    if (std::filesystem::is_directory(status)) {
      for (const auto& e : std::filesystem::directory_iterator(p, ec))
        if (e.is_regular_file()) files.push_back(e.path());
      if (ec) throw BadInput{p + ": cannot list this directory (" + ec.message() + ")"};
      std::sort(files.begin(), files.end());
    } else {
      files.emplace_back(p);
    }
    for (const auto& f : files) out.push_back({f.string(), readFile(f)});
  }
  return out;
}

/// `count` random inputs of 2 .. maxLen bytes from the project's seeded random source.
std::vector<Input> randomInputs(std::int64_t count, std::int64_t seed, std::int64_t maxLen) {
  fw::cases::RandomSource draw(static_cast<std::uint64_t>(seed));
  std::vector<Input> out;
  for (std::int64_t i = 0; i < count; ++i) {
    const int len = 2 + draw.index(static_cast<int>(maxLen) - 1);
    Input in{"random input " + std::to_string(i) + " of seed " + std::to_string(seed), {}};
    for (int k = 0; k < len; ++k) in.bytes.push_back(draw.byte());
    out.push_back(std::move(in));
  }
  return out;
}

/// Runs one input; its finding, if any (an exception escaping the target is one too).
std::optional<fuzz::Finding> replay(const Input& in) {
  try {
    LLVMFuzzerTestOneInput(in.bytes.data(), in.bytes.size());
  } catch (const fuzz::Finding& f) {
    return f;
  } catch (const std::exception& e) {
    return fuzz::Finding{std::string("an exception escaped the target: ") + e.what(), {}, {}};
  }
  return std::nullopt;
}

int printCases(const std::vector<Input>& inputs) {
  const auto caseOf = fuzz::targetInfo().caseOf;
  if (!caseOf) throw BadInput{std::string("--print-cases: ") + fuzz::targetInfo().name + " has no case lines"};
  for (const Input& in : inputs) {
    if (const auto line = caseOf(in.bytes))
      std::printf("%s\n", line->c_str());
    else
      std::fprintf(stderr, "%s: not a valid pair (no case line)\n", in.name.c_str());
  }
  return kExitOk;
}

int run(const ReplayArgs& args) {
  const char* name = fuzz::targetInfo().name;
  std::vector<Input> inputs = readInputs(args.paths);
  if (args.printCases) return printCases(inputs);
  std::vector<Input> random = randomInputs(args.random, args.seed, args.maxLen);
  inputs.insert(inputs.end(), std::make_move_iterator(random.begin()), std::make_move_iterator(random.end()));
  if (inputs.empty()) throw BadInput{"no inputs: give PATH... (files or directories) or --random N"};
  std::ofstream findingsFile;
  if (args.findings) {
    findingsFile.open(*args.findings);
    if (!findingsFile) throw BadInput{"--findings: cannot write " + *args.findings};
  }
  fuzz::throwFindings(true);
  std::size_t replayed = 0, found = 0;
  for (const Input& in : inputs) {
    ++replayed;
    const std::optional<fuzz::Finding> f = replay(in);
    if (!f) continue;
    ++found;
    std::fprintf(stderr, "%s: finding in %s: %s\n", name, in.name.c_str(), f->what.c_str());
    if (!f->details.empty()) std::fprintf(stderr, "%s\n", f->details.c_str());
    if (!f->caseLine.empty()) {
      std::fprintf(stderr, "case line (testbed collide --cases FILE.jsonl judges it the same way):\n%s\n",
                   f->caseLine.c_str());
      if (findingsFile.is_open()) findingsFile << f->caseLine << '\n' << std::flush;
    }
    if (!args.keepGoing) break;
  }
  std::printf("replayed %zu of %zu inputs, %zu findings\n", replayed, inputs.size(), found);
  return found ? kExitFinding : kExitOk;
}

}  // namespace

int main(int argc, char** argv) {
  const fuzz::TargetInfo& target = fuzz::targetInfo();
  const std::string program = argc > 0 ? std::filesystem::path(argv[0]).filename().string() : "replay";
  CLI::App app(std::string("Replays inputs through ") + target.name + ", " + target.summary +
                   ". Every finding is printed with the input that found it and, where it is about one pair, its "
                   "case line (testbed collide --cases judges that line the same way). Exit 0: no finding; 1: a "
                   "finding; 2: bad usage, a missing or unreadable PATH.",
               program);
  ReplayArgs args;
  app.add_option("PATH", args.paths, "input files, or directories whose files are replayed")->type_name("PATH");
  app.add_flag("--keep-going", args.keepGoing, "go on after a finding and count them (default: stop at the first)");
  app.add_option("--random", args.random, "also replay N random inputs (deterministic for a --seed)")
      ->type_name("N")
      ->check(CLI::Range(std::int64_t{0}, std::int64_t{100'000'000}));
  app.add_option("--seed", args.seed, "seed of the --random inputs")->type_name("S")->capture_default_str();
  app.add_option("--max-len", args.maxLen, "longest --random input in bytes")
      ->type_name("L")
      ->capture_default_str()
      ->check(CLI::Range(std::int64_t{2}, std::int64_t{1'000'000}));
  app.add_option("--findings", args.findings, "write the case line of every finding here")->type_name("FILE.jsonl");
  app.add_flag("--print-cases", args.printCases,
               "print the case line each input decodes to, run no check (a fuzz input back to a case line)");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int rc = app.exit(e);
    return rc == 0 ? kExitOk : kExitBadInput;
  }
  try {
    return run(args);
  } catch (const BadInput& e) {
    std::fprintf(stderr, "%s: %s\n", program.c_str(), e.what.c_str());
    return kExitBadInput;
  }
}
