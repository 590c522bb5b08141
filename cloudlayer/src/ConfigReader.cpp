#include "cloudlayer/ConfigReader.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>
#include <system_error>

#include <toml++/toml.h>

#include "cloudlayer/Errors.h"
#include "cloudlayer/Suggest.h"

namespace cloudlayer
{

struct ConfigValue::Document
{
  std::string fileName;
  toml::table root;
};

namespace
{
const toml::node& nodeOf(const void* node)
{
  return *static_cast<const toml::node*>(node);
}

bool isBareKey(std::string_view key)
{
  return !key.empty() && std::all_of(key.begin(),
                           key.end(),
                           [](char c)
                           {
                             return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') ||
                                    (c >= '0' && c <= '9') || c == '_' || c == '-';
                           });
}

// A key as a path shows it: bare keys as they are, others quoted as TOML would write them.
std::string keyText(std::string_view key)
{
  return isBareKey(key) ? std::string(key) : "\"" + std::string(key) + "\"";
}

std::string joinPath(const std::string& parent, std::string_view key)
{
  return parent.empty() ? keyText(key) : parent + "." + keyText(key);
}

// "a, b or c"
std::string listText(std::span<const std::string> items, std::string_view lastJoin)
{
  std::string out;
  for (std::size_t i = 0; i < items.size(); ++i)
  {
    if (i > 0)
    {
      out += i + 1 == items.size() ? std::string(lastJoin) : std::string(", ");
    }
    out += items[i];
  }
  return out;
}

std::vector<std::string> toStrings(std::initializer_list<std::string_view> list)
{
  return std::vector<std::string>(list.begin(), list.end());
}

// At most `limit` bytes, cut at a UTF-8 character boundary, with "..." when cut.
std::string shortened(std::string_view text, std::size_t limit = 60)
{
  if (text.size() <= limit)
  {
    return std::string(text);
  }
  std::size_t end = limit;
  while (end > 0 && (static_cast<unsigned char>(text[end]) & 0xC0u) == 0x80u)
  {
    --end;
  }
  return std::string(text.substr(0, end)) + "...";
}

// toml++'s "Error while parsing key-value pair: expected '=', saw 'x'" as
// "invalid TOML (key-value pair): expected '=', saw 'x'".
std::string syntaxMessage(std::string_view description)
{
  constexpr std::string_view prefix = "Error while parsing ";
  if (description.substr(0, prefix.size()) == prefix)
  {
    const std::string_view rest = description.substr(prefix.size());
    if (const std::size_t colon = rest.find(": "); colon != std::string_view::npos)
    {
      return "invalid TOML (" + std::string(rest.substr(0, colon)) +
             "): " + std::string(rest.substr(colon + 2));
    }
  }
  std::string text(description);
  if (!text.empty() && text[0] >= 'A' && text[0] <= 'Z')
  {
    text[0] = static_cast<char>(text[0] - 'A' + 'a');
  }
  return "invalid TOML: " + text;
}
} // namespace

// ---- NumberRange ------------------------------------------------------------------------------

NumberRange NumberRange::closed(double min, double max, std::string unit)
{
  return NumberRange{ min, max, false, false, std::move(unit) };
}

NumberRange NumberRange::above(double min, std::string unit)
{
  return NumberRange{ min, std::numeric_limits<double>::infinity(), true, false, std::move(unit) };
}

NumberRange NumberRange::atLeast(double min, std::string unit)
{
  return NumberRange{ min, std::numeric_limits<double>::infinity(), false, false, std::move(unit) };
}

NumberRange NumberRange::finite(std::string unit)
{
  return NumberRange{ -std::numeric_limits<double>::infinity(),
    std::numeric_limits<double>::infinity(),
    false,
    false,
    std::move(unit) };
}

bool NumberRange::contains(double value) const
{
  if (!std::isfinite(value))
  {
    return false;
  }
  const bool aboveMin = minExclusive ? value > min : value >= min;
  const bool belowMax = maxExclusive ? value < max : value <= max;
  return aboveMin && belowMax;
}

std::string NumberRange::describe() const
{
  const bool hasMin = std::isfinite(min);
  const bool hasMax = std::isfinite(max);
  std::string out = "a number";
  if (hasMin && hasMax)
  {
    out += std::string(" in ") + (minExclusive ? "(" : "[") + formatNumber(min) + ", " +
           formatNumber(max) + (maxExclusive ? ")" : "]");
  }
  else if (hasMin)
  {
    out += (minExclusive ? " > " : " >= ") + formatNumber(min);
  }
  else if (hasMax)
  {
    out += (maxExclusive ? " < " : " <= ") + formatNumber(max);
  }
  else
  {
    out = "a finite number";
  }
  if (!unit.empty())
  {
    out += " (" + unit + ")";
  }
  return out;
}

std::string formatNumber(double value)
{
  if (std::isnan(value))
  {
    return "nan";
  }
  if (std::isinf(value))
  {
    return value > 0 ? "inf" : "-inf";
  }
  char buffer[64];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value + 0.0);
  return std::string(buffer, result.ptr);
}

// ---- ConfigValue ------------------------------------------------------------------------------

ConfigValue::ConfigValue(std::shared_ptr<const Document> document,
  const void* node,
  std::string keyPath)
  : mDocument(std::move(document))
  , mNode(node)
  , mKeyPath(std::move(keyPath))
{
}

ConfigValue::Kind ConfigValue::kind() const
{
  switch (nodeOf(mNode).type())
  {
    case toml::node_type::string:
      return Kind::String;
    case toml::node_type::integer:
      return Kind::Integer;
    case toml::node_type::floating_point:
      return Kind::Float;
    case toml::node_type::boolean:
      return Kind::Boolean;
    case toml::node_type::date:
      return Kind::Date;
    case toml::node_type::time:
      return Kind::Time;
    case toml::node_type::date_time:
      return Kind::DateTime;
    case toml::node_type::array:
      return Kind::Array;
    case toml::node_type::table:
    case toml::node_type::none:
      break;
  }
  return Kind::Table;
}

bool ConfigValue::isNumber() const
{
  return kind() == Kind::Integer || kind() == Kind::Float;
}

bool ConfigValue::isString() const
{
  return kind() == Kind::String;
}

bool ConfigValue::isTable() const
{
  return kind() == Kind::Table;
}

bool ConfigValue::isArray() const
{
  return kind() == Kind::Array;
}

const std::string& ConfigValue::fileName() const
{
  return mDocument->fileName;
}

int ConfigValue::line() const
{
  return static_cast<int>(nodeOf(mNode).source().begin.line);
}

int ConfigValue::column() const
{
  return static_cast<int>(nodeOf(mNode).source().begin.column);
}

std::string ConfigValue::describe() const
{
  const toml::node& node = nodeOf(mNode);
  std::ostringstream out;
  switch (kind())
  {
    case Kind::String:
      return "the string \"" + shortened(node.as_string()->get()) + "\"";
    case Kind::Integer:
      return std::to_string(node.as_integer()->get());
    case Kind::Float:
    {
      // A float always shows that it is one: "3.0", not "3" (an integer was expected).
      std::string text = formatNumber(node.as_floating_point()->get());
      if (text.find_first_of(".eni") == std::string::npos)
      {
        text += ".0";
      }
      return text;
    }
    case Kind::Boolean:
      return std::string("the boolean ") + (node.as_boolean()->get() ? "true" : "false");
    case Kind::Date:
      out << "the date " << node.as_date()->get();
      return out.str();
    case Kind::Time:
      out << "the time " << node.as_time()->get();
      return out.str();
    case Kind::DateTime:
      out << "the date-time " << node.as_date_time()->get();
      return out.str();
    case Kind::Table:
      return "a table";
    case Kind::Array:
    {
      const std::size_t n = node.as_array()->size();
      if (n == 0)
      {
        return "an empty array";
      }
      return "an array of " + std::to_string(n) + (n == 1 ? " value" : " values");
    }
  }
  return "a value";
}

void ConfigValue::fail(std::string_view expected) const
{
  fail(expected, describe());
}

void ConfigValue::fail(std::string_view expected, std::string_view found) const
{
  throw InputError(fileName(), line(), column(), mKeyPath, expected, found);
}

double ConfigValue::number(const NumberRange& range) const
{
  const toml::node& node = nodeOf(mNode);
  double value = 0.0;
  if (const auto* i = node.as_integer())
  {
    value = static_cast<double>(i->get());
  }
  else if (const auto* f = node.as_floating_point())
  {
    value = f->get();
  }
  else
  {
    fail(range.describe());
  }
  if (!range.contains(value))
  {
    fail(range.describe());
  }
  return value;
}

std::int64_t ConfigValue::integer(std::int64_t min, std::int64_t max, std::string_view unit) const
{
  std::string expected = "an integer in [" + std::to_string(min) + ", " + std::to_string(max) + "]";
  if (!unit.empty())
  {
    expected += " (" + std::string(unit) + ")";
  }
  const auto* i = nodeOf(mNode).as_integer();
  if (i == nullptr || i->get() < min || i->get() > max)
  {
    fail(expected);
  }
  return i->get();
}

std::string ConfigValue::string() const
{
  const auto* s = nodeOf(mNode).as_string();
  if (s == nullptr)
  {
    fail("a string");
  }
  return s->get();
}

std::string ConfigValue::choice(std::span<const std::string> options) const
{
  const std::string expected = "one of " + listText(options, " or ");
  const auto* s = nodeOf(mNode).as_string();
  if (s == nullptr)
  {
    fail(expected);
  }
  const std::string& text = s->get();
  if (std::find(options.begin(), options.end(), text) != options.end())
  {
    return text;
  }
  if (const auto near = suggestNearest(text, options))
  {
    fail(expected + " (did you mean '" + *near + "'?)");
  }
  fail(expected);
}

bool ConfigValue::boolean() const
{
  const auto* b = nodeOf(mNode).as_boolean();
  if (b == nullptr)
  {
    fail("true or false");
  }
  return b->get();
}

ConfigTable ConfigValue::table() const
{
  if (!nodeOf(mNode).is_table())
  {
    fail("a table");
  }
  return ConfigTable(*this);
}

std::vector<ConfigValue> ConfigValue::array(std::size_t minSize, std::size_t maxSize) const
{
  std::string expected = "an array";
  if (minSize == maxSize)
  {
    expected += " of " + std::to_string(minSize) + (minSize == 1 ? " value" : " values");
  }
  else if (maxSize == std::numeric_limits<std::size_t>::max())
  {
    if (minSize > 0)
    {
      expected += " of at least " + std::to_string(minSize) + (minSize == 1 ? " value" : " values");
    }
  }
  else
  {
    expected += " of " + std::to_string(minSize) + " to " + std::to_string(maxSize) + " values";
  }
  const auto* a = nodeOf(mNode).as_array();
  if (a == nullptr || a->size() < minSize || a->size() > maxSize)
  {
    fail(expected);
  }
  std::vector<ConfigValue> out;
  out.reserve(a->size());
  for (std::size_t i = 0; i < a->size(); ++i)
  {
    out.push_back(ConfigValue(mDocument, a->get(i), mKeyPath + "[" + std::to_string(i) + "]"));
  }
  return out;
}

// ---- ConfigTable ------------------------------------------------------------------------------

ConfigTable::ConfigTable(ConfigValue value)
  : mValue(std::move(value))
{
}

namespace
{
const toml::table& tableOf(const void* node)
{
  return *nodeOf(node).as_table();
}

struct KeyInFile
{
  std::string key;
  int line = 0;
  int column = 0;
};

std::vector<KeyInFile> keysInFileOrder(const toml::table& table)
{
  std::vector<KeyInFile> keys;
  for (const auto& [key, node] : table)
  {
    const toml::source_position at =
      key.source().begin.line > 0 ? key.source().begin : node.source().begin;
    keys.push_back(
      KeyInFile{ std::string(key.str()), static_cast<int>(at.line), static_cast<int>(at.column) });
  }
  std::stable_sort(keys.begin(),
    keys.end(),
    [](const KeyInFile& a, const KeyInFile& b)
    { return a.line != b.line ? a.line < b.line : a.column < b.column; });
  return keys;
}
} // namespace

std::vector<std::string> ConfigTable::keys() const
{
  std::vector<std::string> out;
  for (KeyInFile& k : keysInFileOrder(tableOf(mValue.mNode)))
  {
    out.push_back(std::move(k.key));
  }
  return out;
}

bool ConfigTable::has(std::string_view key) const
{
  return tableOf(mValue.mNode).contains(key);
}

std::string ConfigTable::pathOf(std::string_view key) const
{
  return joinPath(keyPath(), key);
}

std::optional<ConfigValue> ConfigTable::find(std::string_view key) const
{
  const toml::node* node = tableOf(mValue.mNode).get(key);
  if (node == nullptr)
  {
    return std::nullopt;
  }
  return ConfigValue(mValue.mDocument, node, pathOf(key));
}

ConfigValue ConfigTable::get(std::string_view key, std::string_view expected) const
{
  std::optional<ConfigValue> value = find(key);
  if (!value)
  {
    fail(pathOf(key), expected, "nothing (" + keyText(key) + " is required)");
  }
  return *value;
}

void ConfigTable::fail(std::string_view keyPath,
  std::string_view expected,
  std::string_view found) const
{
  throw InputError(fileName(), line(), column(), keyPath, expected, found);
}

void ConfigTable::checkKeys(std::initializer_list<std::string_view> known) const
{
  const std::vector<std::string> names = toStrings(known);
  checkKeys(std::span<const std::string>(names));
}

void ConfigTable::checkKeys(std::span<const std::string> known) const
{
  for (const KeyInFile& k : keysInFileOrder(tableOf(mValue.mNode)))
  {
    if (std::find(known.begin(), known.end(), k.key) != known.end())
    {
      continue;
    }
    std::string expected = "a known key";
    if (const auto near = suggestNearest(k.key, known))
    {
      expected += " (did you mean '" + *near + "'?)";
    }
    else
    {
      expected += " (one of " + listText(known, ", ") + ")";
    }
    throw InputError(fileName(),
      k.line,
      k.column,
      pathOf(k.key),
      expected,
      "unknown key '" + shortened(k.key) + "'");
  }
}

std::optional<std::string> ConfigTable::whichOf(
  std::initializer_list<std::string_view> alternatives,
  bool required) const
{
  const std::vector<std::string> names = toStrings(alternatives);
  const toml::table& table = tableOf(mValue.mNode);
  std::vector<KeyInFile> present;
  for (const KeyInFile& k : keysInFileOrder(table))
  {
    if (std::find(names.begin(), names.end(), k.key) != names.end())
    {
      present.push_back(k);
    }
  }
  if (present.empty())
  {
    if (required)
    {
      fail(keyPath(), "one of " + listText(names, " or "), "none of them");
    }
    return std::nullopt;
  }
  if (present.size() > 1)
  {
    throw InputError(fileName(),
      present[1].line,
      present[1].column,
      pathOf(present[1].key),
      "only one of " + listText(names, " or "),
      "both " + present[0].key + " and " + present[1].key);
  }
  return present[0].key;
}

double ConfigTable::number(std::string_view key, const NumberRange& range) const
{
  return get(key, range.describe()).number(range);
}

std::optional<double> ConfigTable::optionalNumber(std::string_view key,
  const NumberRange& range) const
{
  const std::optional<ConfigValue> value = find(key);
  return value ? std::optional<double>(value->number(range)) : std::nullopt;
}

namespace
{
std::string integerText(std::int64_t min, std::int64_t max, std::string_view unit)
{
  std::string out = "an integer in [" + std::to_string(min) + ", " + std::to_string(max) + "]";
  return unit.empty() ? out : out + " (" + std::string(unit) + ")";
}
} // namespace

std::int64_t ConfigTable::integer(std::string_view key,
  std::int64_t min,
  std::int64_t max,
  std::string_view unit) const
{
  return get(key, integerText(min, max, unit)).integer(min, max, unit);
}

std::optional<std::int64_t> ConfigTable::optionalInteger(std::string_view key,
  std::int64_t min,
  std::int64_t max,
  std::string_view unit) const
{
  const std::optional<ConfigValue> value = find(key);
  return value ? std::optional<std::int64_t>(value->integer(min, max, unit)) : std::nullopt;
}

std::string ConfigTable::string(std::string_view key) const
{
  return get(key, "a string").string();
}

std::optional<std::string> ConfigTable::optionalString(std::string_view key) const
{
  const std::optional<ConfigValue> value = find(key);
  return value ? std::optional<std::string>(value->string()) : std::nullopt;
}

std::string ConfigTable::choice(std::string_view key, std::span<const std::string> options) const
{
  return get(key, "one of " + listText(options, " or ")).choice(options);
}

std::optional<std::string> ConfigTable::optionalChoice(std::string_view key,
  std::span<const std::string> options) const
{
  const std::optional<ConfigValue> value = find(key);
  return value ? std::optional<std::string>(value->choice(options)) : std::nullopt;
}

bool ConfigTable::boolean(std::string_view key) const
{
  return get(key, "true or false").boolean();
}

std::optional<bool> ConfigTable::optionalBoolean(std::string_view key) const
{
  const std::optional<ConfigValue> value = find(key);
  return value ? std::optional<bool>(value->boolean()) : std::nullopt;
}

ConfigTable ConfigTable::table(std::string_view key) const
{
  return get(key, "a table").table();
}

std::optional<ConfigTable> ConfigTable::optionalTable(std::string_view key) const
{
  const std::optional<ConfigValue> value = find(key);
  return value ? std::optional<ConfigTable>(value->table()) : std::nullopt;
}

std::vector<ConfigTable> ConfigTable::tables(std::string_view key, std::size_t minCount) const
{
  std::string expected = "an array of tables ([[" + keyText(key) + "]] sections)";
  if (minCount > 0)
  {
    expected = "an array of at least " + std::to_string(minCount) +
               (minCount == 1 ? " table" : " tables") + " ([[" + keyText(key) + "]] sections)";
  }
  const std::optional<ConfigValue> value = find(key);
  if (!value)
  {
    if (minCount > 0)
    {
      fail(pathOf(key), expected, "nothing (" + keyText(key) + " is required)");
    }
    return {};
  }
  if (!value->isArray())
  {
    value->fail(expected);
  }
  const std::vector<ConfigValue> elements = value->array();
  if (elements.size() < minCount)
  {
    value->fail(expected);
  }
  std::vector<ConfigTable> out;
  out.reserve(elements.size());
  for (const ConfigValue& element : elements)
  {
    out.push_back(element.table());
  }
  return out;
}

// ---- ConfigDocument ---------------------------------------------------------------------------

ConfigDocument::ConfigDocument(std::shared_ptr<const ConfigValue::Document> document)
  : mDocument(std::move(document))
{
}

namespace
{
// Line and column (from 1) of byte `offset`, counting columns in characters as the TOML parser
// does.
std::pair<int, int> positionOf(std::string_view text, std::size_t offset)
{
  int line = 1;
  int column = 1;
  for (std::size_t i = 0; i < offset && i < text.size(); ++i)
  {
    const auto byte = static_cast<unsigned char>(text[i]);
    if (byte == '\n')
    {
      ++line;
      column = 1;
    }
    else if ((byte & 0xC0u) != 0x80u)
    {
      ++column;
    }
  }
  return { line, column };
}

bool isAscii(char c)
{
  return static_cast<unsigned char>(c) < 0x80;
}

// The UTF-8 character at `offset` (the text is valid UTF-8 by then).
std::string characterAt(std::string_view text, std::size_t offset)
{
  std::size_t end = offset + 1;
  while (end < text.size() && (static_cast<unsigned char>(text[end]) & 0xC0u) == 0x80u)
  {
    ++end;
  }
  return std::string(text.substr(offset, end - offset));
}

[[noreturn]] void nonAsciiError(std::string_view text,
  std::size_t offset,
  std::string_view fileName,
  std::string_view where)
{
  const auto [line, column] = positionOf(text, offset);
  throw InputError(fileName,
    line,
    column,
    std::string("invalid TOML: expected ") + std::string(where) + ", found '" +
      characterAt(text, offset) + "'");
}

bool startsWithAt(std::string_view text, std::size_t i, std::string_view prefix)
{
  return text.substr(i, prefix.size()) == prefix;
}

// Characters of bare keys, numbers and dates: a quote right after one does not open a string
// (`x = 5abc'...` is a bad value, not a string), so what follows it is checked as outside one.
bool isBareTokenChar(char c)
{
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' ||
    c == '-' || c == '+' || c == ':';
}

// Non-ASCII text is valid TOML only inside strings and comments. Debian's toml++ 3.3.0 reaches
// __builtin_unreachable() (undefined behaviour, found by fuzz/fuzz_weather_file) when it tests a
// non-ASCII character for whitespace: outside strings and comments, and in a multi-line basic
// string right after a line-ending backslash. A small lexer of strings and comments refuses
// those inputs before the parser sees them; the first case is invalid TOML anyway, the second
// is refused as a limit of the parser.
void checkNonAsciiPlacement(std::string_view text, std::string_view fileName)
{
  const std::size_t n = text.size();
  std::size_t i = 0;
  while (i < n)
  {
    const char c = text[i];
    if (c == '#')
    {
      while (i < n && text[i] != '\n')
      {
        ++i;
      }
    }
    else if (startsWithAt(text, i, "\"\"\""))
    {
      i += 3;
      while (i < n)
      {
        if (text[i] == '\\')
        {
          ++i;
          if (i < n && !isAscii(text[i]))
          {
            nonAsciiError(text, i, fileName, "an escape sequence after a backslash");
          }
          std::size_t j = i;
          while (j < n && (text[j] == ' ' || text[j] == '\t'))
          {
            ++j;
          }
          if (j < n && (text[j] == '\n' || text[j] == '\r'))
          {
            while (
              j < n && (text[j] == ' ' || text[j] == '\t' || text[j] == '\n' || text[j] == '\r'))
            {
              ++j;
            }
            if (j < n && !isAscii(text[j]))
            {
              nonAsciiError(text,
                j,
                fileName,
                "an ASCII character first after a line-ending backslash (a limit of the TOML "
                "parser)");
            }
            i = j;
          }
          else
          {
            ++i;
          }
          continue;
        }
        if (startsWithAt(text, i, "\"\"\""))
        {
          i += 3;
          for (int extra = 0; extra < 2 && i < n && text[i] == '"'; ++extra)
          {
            ++i;
          }
          break;
        }
        ++i;
      }
    }
    else if (startsWithAt(text, i, "'''"))
    {
      i += 3;
      while (i < n && !startsWithAt(text, i, "'''"))
      {
        ++i;
      }
      i += 3;
      for (int extra = 0; extra < 2 && i < n && text[i] == '\''; ++extra)
      {
        ++i;
      }
    }
    else if ((c == '"' || c == '\'') && !(i > 0 && isBareTokenChar(text[i - 1])))
    {
      // A one-line string: to its closing quote or the end of the line (the parser reports an
      // unterminated one).
      ++i;
      while (i < n && text[i] != c && text[i] != '\n')
      {
        i += (c == '"' && text[i] == '\\' && i + 1 < n && text[i + 1] != '\n') ? 2 : 1;
      }
      if (i < n && text[i] == c)
      {
        ++i;
      }
    }
    else if (!isAscii(c))
    {
      nonAsciiError(text, i, fileName, "ASCII outside strings and comments");
    }
    else
    {
      ++i;
    }
  }
}
} // namespace

ConfigDocument ConfigDocument::parse(std::string_view text, std::string_view fileName)
{
  if (const std::size_t bad = findInvalidUtf8(text); bad != std::string_view::npos)
  {
    const auto [line, column] = positionOf(text, bad);
    throw InputError(
      fileName, line, column, "", "UTF-8 text", "the byte " + std::string(1, text[bad]));
  }
  checkNonAsciiPlacement(text, fileName);
  auto document = std::make_shared<ConfigValue::Document>();
  document->fileName = std::string(fileName);
  try
  {
    document->root = toml::parse(text, std::string_view(fileName));
  }
  catch (const toml::parse_error& e)
  {
    throw InputError(fileName,
      static_cast<int>(e.source().begin.line),
      static_cast<int>(e.source().begin.column),
      syntaxMessage(e.description()));
  }
  if (document->root.empty())
  {
    const bool blank = std::all_of(text.begin(),
      text.end(),
      [](char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; });
    throw InputError(fileName,
      1,
      1,
      "",
      "KEY = VALUE lines (TOML)",
      blank ? "an empty file" : "no key (only comments)");
  }
  return ConfigDocument(std::move(document));
}

ConfigDocument ConfigDocument::load(const std::filesystem::path& path)
{
  const std::string name = path.string();
  std::error_code ec;
  if (!std::filesystem::exists(path, ec))
  {
    throw InputError(name + ": no such file");
  }
  if (std::filesystem::is_directory(path, ec))
  {
    throw InputError(name + ": expected a file, found a directory");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in)
  {
    throw InputError(name + ": cannot open file");
  }
  std::ostringstream content;
  content << in.rdbuf();
  if (in.bad())
  {
    throw InputError(name + ": cannot read file");
  }
  return parse(content.str(), name);
}

ConfigTable ConfigDocument::root() const
{
  return ConfigTable(ConfigValue(mDocument, &mDocument->root, ""));
}

const std::string& ConfigDocument::fileName() const
{
  return mDocument->fileName;
}

} // namespace cloudlayer
