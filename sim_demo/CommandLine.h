#pragma once
// A small command-line parser for sim_demo's subcommands: options with and without values,
// positionals, `--help`, and the error format of CONTRACTS.md §1 (cloudlayer::InputError,
// exit code 2) with the nearest valid option suggested.
#include <array>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace sim_demo
{

struct OptionSpec
{
  std::string name;      ///< "--out"
  std::string valueName; ///< "DIR"; empty for a flag
  std::string help;
};

struct CommandSpec
{
  std::string name;     ///< "run"
  std::string usage;    ///< "sim_demo run [SCENE] [--out DIR] [--window]"
  std::string summary;  ///< one line
  std::vector<OptionSpec> options;
  int maxPositionals = 0;
  std::string positionalName; ///< "SCENE"
};

class ParsedArgs
{
public:
  bool has(const std::string& name) const;
  std::optional<std::string> value(const std::string& name) const;
  /// An integer option in [min, max]; `fallback` when absent. Throws InputError otherwise.
  int intValue(const std::string& name, int fallback, int min, int max) const;
  /// A number option in [min, max]: the whole word a finite decimal ("12.5", "1e3", a leading
  /// '+'; no "nan", "inf", hex or spaces). std::nullopt when absent and not required. Throws
  /// InputError `sim_demo CMD: NAME: expected a number in [min, max], found '...'`.
  std::optional<double> numberValue(const std::string& name, double min, double max,
    bool required) const;
  /// X,Y,Z: three finite numbers separated by commas; std::nullopt when absent. Throws InputError.
  std::optional<std::array<double, 3>> vectorValue(const std::string& name) const;
  /// WIDTHxHEIGHT, each in [16, 8192]; `fallback` when absent.
  std::pair<int, int> sizeValue(const std::string& name, std::pair<int, int> fallback) const;

  std::vector<std::string> positionals;
  std::map<std::string, std::string> values; ///< options with values (last one wins)
  std::vector<std::string> flags;
  std::string command;
};

/// Parses `args` (the words after the subcommand name). `--help` is always accepted and
/// recorded as a flag. Throws cloudlayer::InputError on an unknown option, a missing value,
/// or too many positionals.
ParsedArgs parseCommandLine(const CommandSpec& spec, const std::vector<std::string>& args);

/// "[min, max]" as the error messages and help texts print ranges.
std::string rangeText(double min, double max);

/// The `--help` text of a command.
std::string helpText(const CommandSpec& spec);

} // namespace sim_demo
