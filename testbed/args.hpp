// A small, strict command-line parser shared by every subcommand.
//
//   Args args("render", "SCENE.json --out FILE.png [options]", "Renders one frame headless.");
//   args.option("out", "FILE.png", "where the image goes").required();
//   args.option("width", "W", "image width in pixels", "800");
//   args.flag("json", "one JSON object per line");
//   args.positional("SCENE.json", "the scene to render");
//   if (!args.parse(argv)) return 0;          // --help was printed
//   int w = args.getInt("width", 1, 16384);
//
// Unknown options, missing values, bad numbers and missing required options throw UsageError with
// a message that names the option and what was expected.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace testbed {

class Args {
 public:
  Args(std::string command, std::string synopsis, std::string description);

  /// Declares `--name VALUE`; an empty default means "no value unless given".
  Args& option(std::string name, std::string valueName, std::string help, std::string defaultValue = {});
  /// Declares a boolean `--name`.
  Args& flag(std::string name, std::string help);
  /// Declares a positional argument (in order). Positionals are required unless optional is set.
  Args& positional(std::string name, std::string help, bool optional = false);
  /// Marks the option declared last as required.
  Args& required();

  /// Parses; returns false when --help/-h was given (help already printed to stdout).
  [[nodiscard]] bool parse(std::span<const std::string> argv);

  [[nodiscard]] bool has(const std::string& name) const;           ///< option given or defaulted
  [[nodiscard]] bool flagSet(const std::string& name) const;
  [[nodiscard]] std::string get(const std::string& name) const;    ///< throws if absent
  [[nodiscard]] std::optional<std::string> getOptional(const std::string& name) const;
  [[nodiscard]] std::int64_t getInt(const std::string& name, std::int64_t min, std::int64_t max) const;
  [[nodiscard]] double getDouble(const std::string& name, double min, double max) const;
  /// Comma-separated integers, e.g. --counts 1,4,16.
  [[nodiscard]] std::vector<std::int64_t> getIntList(const std::string& name, std::int64_t min,
                                                     std::int64_t max) const;
  /// One of `choices`; the error lists them.
  [[nodiscard]] std::string getChoice(const std::string& name, const std::vector<std::string>& choices) const;
  [[nodiscard]] const std::string& positionalValue(std::size_t index) const;
  [[nodiscard]] std::size_t positionalCount() const { return positionalValues_.size(); }

  [[nodiscard]] std::string help() const;

 private:
  struct Option {
    std::string valueName;  // empty for flags
    std::string help;
    std::string defaultValue;
    bool isFlag = false;
    bool isRequired = false;
  };
  struct Positional {
    std::string name;
    std::string help;
    bool optional = false;
  };
  std::string command_, synopsis_, description_;
  std::vector<std::string> order_;
  std::map<std::string, Option> options_;
  std::vector<Positional> positionals_;
  std::map<std::string, std::string> values_;
  std::vector<std::string> flagsSet_;
  std::vector<std::string> positionalValues_;
  std::string last_;
};

}  // namespace testbed
