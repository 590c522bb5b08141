#pragma once
// Reading configuration files (TOML: weather, scenes, flight paths): a typed reader over a parsed
// document that checks the type and range of every value it hands out and reports bad input as
// one InputError line, `FILE:LINE:COL: error: KEY.PATH: expected ..., found ...` (CONTRACTS.md §1),
// with the line and column of the offending value. Unknown keys are refused with the nearest
// valid key suggested, so a typo never turns into a silent default.
//
// The TOML parser (toml++) is an implementation detail: nothing of it appears here.
//
// Usage, one table at a time:
//
//     const ConfigDocument doc = ConfigDocument::load("config/weather/fair.toml");
//     const ConfigTable root = doc.root();
//     root.checkKeys({ "seed", "layers" });                 // unknown keys first
//     const std::int64_t seed = root.integer("seed", 0, 1'000'000);
//     for (const ConfigTable& layer : root.tables("layers", 1))
//     {
//       layer.checkKeys({ "type", "base_msl_m" });
//       const double baseM = layer.number("base_msl_m", NumberRange::closed(-500, 20000,
//       "metres"));
//     }
#include <cstdint>
#include <filesystem>
#include <initializer_list>
#include <limits>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace cloudlayer
{

/// The range a number must lie in, and its unit, for checks and for the `expected ...` text:
/// "a number in [0, 1]", "a number > 0 (metres)", "a number >= 0 (m/s)". NaN is in no range.
struct NumberRange
{
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
  bool minExclusive = false;
  bool maxExclusive = false;
  std::string unit; ///< "metres", "degrees"; empty when the number has none

  /// [min, max].
  static NumberRange closed(double min, double max, std::string unit = {});
  /// (min, +inf): "a number > min".
  static NumberRange above(double min, std::string unit = {});
  /// [min, +inf): "a number >= min".
  static NumberRange atLeast(double min, std::string unit = {});
  /// Any finite number.
  static NumberRange finite(std::string unit = {});

  /// True when `value` is finite and in the range.
  bool contains(double value) const;
  /// "a number in [0, 1] (metres)" etc.
  std::string describe() const;
};

/// "0.1875", "3400", "-1e+30": the shortest text that reads back as the same double, as the
/// messages print numbers.
std::string formatNumber(double value);

class ConfigTable;

/// One value in a configuration file, with where it is: the file, its line and column (from 1),
/// and its key path (`layers[0].base_agl_ft`). Accessors check the type (and range) and throw
/// InputError at this value's location when it does not fit. Cheap to copy; keeps the parsed
/// document alive.
class ConfigValue
{
public:
  enum class Kind
  {
    String,
    Integer,
    Float,
    Boolean,
    Date,
    Time,
    DateTime,
    Table,
    Array,
  };

  Kind kind() const;
  bool isNumber() const; ///< an integer or a float
  bool isString() const;
  bool isTable() const;
  bool isArray() const;

  const std::string& keyPath() const { return mKeyPath; }
  const std::string& fileName() const;
  int line() const;
  int column() const;

  /// An integer or a float, finite and in `range`. Expected text: range.describe().
  double number(const NumberRange& range) const;
  /// A TOML integer in [min, max] (a float such as 3.0 is refused: counts and seeds are exact).
  std::int64_t integer(std::int64_t min, std::int64_t max, std::string_view unit = {}) const;
  /// A string (any, possibly empty).
  std::string string() const;
  /// A string that is one of `options` (exact, case-sensitive); an unknown one gets the nearest
  /// option suggested.
  std::string choice(std::span<const std::string> options) const;
  bool boolean() const;
  /// A table (a `[header]` table or an inline `{ ... }`).
  ConfigTable table() const;
  /// An array with a size in [minSize, maxSize]; its elements' key paths are `KEY[i]`.
  std::vector<ConfigValue> array(std::size_t minSize = 0,
    std::size_t maxSize = std::numeric_limits<std::size_t>::max()) const;

  /// What the value is, as the `found ...` part prints it: `1.5`, `the string "abc"`, `a table`,
  /// `an array of 3 values`, `the boolean true`, `the date 2024-01-01`.
  std::string describe() const;
  /// Throws InputError at this value: `KEY.PATH: expected EXPECTED, found <describe()>`.
  [[noreturn]] void fail(std::string_view expected) const;
  /// Throws InputError at this value with an explicit `found` text.
  [[noreturn]] void fail(std::string_view expected, std::string_view found) const;

private:
  friend class ConfigTable;
  friend class ConfigDocument;
  struct Document;
  ConfigValue(std::shared_ptr<const Document> document, const void* node, std::string keyPath);
  std::shared_ptr<const Document> mDocument;
  const void* mNode = nullptr; ///< a toml::node owned by mDocument
  std::string mKeyPath;
};

/// One table of a configuration file: the document's root, a `[section]`, an inline table or an
/// element of an array of tables. Required accessors throw InputError when the key is missing
/// (`KEY.PATH: expected ..., found nothing (KEY is required)`, located at the table); optional
/// ones return std::nullopt. Every present value is checked as ConfigValue does.
class ConfigTable
{
public:
  /// "" for the root, else the path of the table (`layers[1]`, `region`).
  const std::string& keyPath() const { return mValue.keyPath(); }
  const std::string& fileName() const { return mValue.fileName(); }
  int line() const { return mValue.line(); }
  int column() const { return mValue.column(); }

  /// The keys present, in the order they appear in the file.
  std::vector<std::string> keys() const;
  bool has(std::string_view key) const;
  std::optional<ConfigValue> find(std::string_view key) const;
  /// The value of a required key; `expected` is the text of the error when it is missing.
  ConfigValue get(std::string_view key, std::string_view expected) const;
  /// The path a key of this table has in messages: `layers[0].base_agl_ft`.
  std::string pathOf(std::string_view key) const;

  /// Throws InputError at the first key (in file order) that is not in `known`:
  /// `KEY.PATH: expected a known key (did you mean 'base_ft'?), found 'bsae_ft'`, or, when no
  /// known key is near, `expected a known key (one of a, b, c), found 'x'`. Call it before
  /// reading, so that a misspelt key is reported as such rather than as a missing one.
  void checkKeys(std::initializer_list<std::string_view> known) const;
  void checkKeys(std::span<const std::string> known) const;

  /// Which of the mutually exclusive `alternatives` is present: std::nullopt when none is
  /// (InputError instead when `required`), InputError at the second one when two are
  /// (`expected only one of a, b or c, found both a and b`).
  std::optional<std::string> whichOf(std::initializer_list<std::string_view> alternatives,
    bool required) const;

  double number(std::string_view key, const NumberRange& range) const;
  std::optional<double> optionalNumber(std::string_view key, const NumberRange& range) const;
  std::int64_t integer(std::string_view key,
    std::int64_t min,
    std::int64_t max,
    std::string_view unit = {}) const;
  std::optional<std::int64_t> optionalInteger(std::string_view key,
    std::int64_t min,
    std::int64_t max,
    std::string_view unit = {}) const;
  std::string string(std::string_view key) const;
  std::optional<std::string> optionalString(std::string_view key) const;
  std::string choice(std::string_view key, std::span<const std::string> options) const;
  std::optional<std::string> optionalChoice(std::string_view key,
    std::span<const std::string> options) const;
  bool boolean(std::string_view key) const;
  std::optional<bool> optionalBoolean(std::string_view key) const;
  ConfigTable table(std::string_view key) const;
  std::optional<ConfigTable> optionalTable(std::string_view key) const;
  /// An array of tables (`[[key]]` sections or `key = [{...}, ...]`) with at least `minCount`
  /// elements; an absent key is an error when minCount > 0, else no tables.
  std::vector<ConfigTable> tables(std::string_view key, std::size_t minCount = 0) const;

  /// Throws InputError located at the table itself (e.g. a rule between two of its keys).
  [[noreturn]] void fail(std::string_view keyPath,
    std::string_view expected,
    std::string_view found) const;

  /// The table as a value (for describe()).
  const ConfigValue& value() const { return mValue; }

private:
  friend class ConfigValue;
  friend class ConfigDocument;
  explicit ConfigTable(ConfigValue value);
  ConfigValue mValue;
};

/// A parsed configuration file. Syntax errors are InputError `FILE:LINE:COL: error: invalid
/// TOML: ...`; bytes that are not UTF-8 are `FILE:LINE:COL: error: expected UTF-8 text, found the
/// byte \xe9`; a file with no key at all (empty, or only comments) is `FILE:1:1: error: expected
/// KEY = VALUE lines (TOML), found an empty file`.
class ConfigDocument
{
public:
  /// Parses `text`; `fileName` is what messages print as FILE.
  static ConfigDocument parse(std::string_view text, std::string_view fileName);
  /// Reads and parses a file. A file that cannot be opened or read is InputError
  /// `error: FILE: cannot open file`.
  static ConfigDocument load(const std::filesystem::path& path);

  ConfigTable root() const;
  const std::string& fileName() const;

private:
  explicit ConfigDocument(std::shared_ptr<const ConfigValue::Document> document);
  std::shared_ptr<const ConfigValue::Document> mDocument;
};

} // namespace cloudlayer
