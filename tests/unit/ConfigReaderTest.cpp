// ConfigReader: the typed reader over TOML files. Each bad input gives one InputError whose
// message is checked exactly (file, line, column, key path, expected, found).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <optional>
#include <string>

#include "cloudlayer/ConfigReader.h"
#include "cloudlayer/Errors.h"

namespace
{

using cloudlayer::ConfigDocument;
using cloudlayer::ConfigTable;
using cloudlayer::ConfigValue;
using cloudlayer::InputError;
using cloudlayer::NumberRange;

// The message `read` throws, or "" when it throws no InputError.
template<typename F>
std::string messageOf(F&& read)
{
  try
  {
    read();
  }
  catch (const InputError& e)
  {
    return e.what();
  }
  return "";
}

ConfigTable rootOf(std::string_view text)
{
  return ConfigDocument::parse(text, "t.toml").root();
}

TEST(NumberRange, DescribesItsBoundsAndUnit)
{
  EXPECT_EQ(NumberRange::closed(0, 1).describe(), "a number in [0, 1]");
  EXPECT_EQ(NumberRange::closed(-90, 90, "degrees").describe(), "a number in [-90, 90] (degrees)");
  EXPECT_EQ(NumberRange::above(0, "metres").describe(), "a number > 0 (metres)");
  EXPECT_EQ(NumberRange::atLeast(0.5).describe(), "a number >= 0.5");
  EXPECT_EQ(NumberRange::finite("m").describe(), "a finite number (m)");
  NumberRange halfOpen = NumberRange::closed(0, 360, "degrees");
  halfOpen.maxExclusive = true;
  EXPECT_EQ(halfOpen.describe(), "a number in [0, 360) (degrees)");
}

TEST(NumberRange, ContainsHonoursOpenBoundsAndRefusesNaN)
{
  EXPECT_TRUE(NumberRange::closed(0, 1).contains(0.0));
  EXPECT_TRUE(NumberRange::closed(0, 1).contains(1.0));
  EXPECT_FALSE(NumberRange::closed(0, 1).contains(1.0000001));
  EXPECT_FALSE(NumberRange::above(0).contains(0.0));
  EXPECT_FALSE(NumberRange::above(0).contains(-0.0));
  EXPECT_TRUE(NumberRange::above(0).contains(1e-300));
  EXPECT_FALSE(NumberRange::finite().contains(std::nan("")));
  EXPECT_FALSE(NumberRange::finite().contains(std::numeric_limits<double>::infinity()));
}

TEST(FormatNumber, ShortestRoundTrip)
{
  EXPECT_EQ(cloudlayer::formatNumber(0.1875), "0.1875");
  EXPECT_EQ(cloudlayer::formatNumber(3400.0), "3400");
  EXPECT_EQ(cloudlayer::formatNumber(-0.0), "0");
  EXPECT_EQ(cloudlayer::formatNumber(0.1), "0.1");
  EXPECT_EQ(cloudlayer::formatNumber(1e30), "1e+30");
}

TEST(ConfigReader, ReadsTypedValues)
{
  const ConfigTable root = rootOf(R"(seed = 42
name = "fair weather"
scale = 1.5
count = 3
flag = true
[region]
lat = -33.9
[[layers]]
base = 1
[[layers]]
base = 2.5
)");
  EXPECT_EQ(root.integer("seed", 0, 100), 42);
  EXPECT_EQ(root.string("name"), "fair weather");
  EXPECT_DOUBLE_EQ(root.number("scale", NumberRange::above(0)), 1.5);
  EXPECT_DOUBLE_EQ(root.number("count", NumberRange::finite()), 3.0); // integers are numbers
  EXPECT_TRUE(root.boolean("flag"));
  EXPECT_FALSE(root.optionalNumber("missing", NumberRange::finite()).has_value());
  EXPECT_DOUBLE_EQ(root.table("region").number("lat", NumberRange::closed(-90, 90)), -33.9);
  const std::vector<ConfigTable> layers = root.tables("layers", 1);
  ASSERT_EQ(layers.size(), 2u);
  EXPECT_EQ(layers[1].keyPath(), "layers[1]");
  EXPECT_DOUBLE_EQ(layers[1].number("base", NumberRange::finite()), 2.5);
  EXPECT_EQ(layers[1].line(), 10);
  EXPECT_EQ(root.keys(),
    (std::vector<std::string>{ "seed", "name", "scale", "count", "flag", "region", "layers" }));
}

TEST(ConfigReader, InlineTablesAndArraysCarryPaths)
{
  const ConfigTable root = rootOf("layers = [{ base = 1 }, { base = \"x\" }]\nv = [1, 2, 3]\n");
  const std::vector<ConfigTable> layers = root.tables("layers");
  ASSERT_EQ(layers.size(), 2u);
  EXPECT_EQ(messageOf([&] { layers[1].number("base", NumberRange::finite()); }),
    "t.toml:1:34: error: layers[1].base: expected a finite number, found the string \"x\"");
  const std::vector<ConfigValue> v = root.get("v", "an array").array(3, 3);
  EXPECT_EQ(v[2].keyPath(), "v[2]");
  EXPECT_EQ(v[2].integer(0, 9), 3);
  EXPECT_EQ(messageOf([&] { root.get("v", "").array(2, 2); }),
    "t.toml:2:5: error: v: expected an array of 2 values, found an array of 3 values");
}

struct BadValue
{
  const char* name;
  const char* text;
  std::function<void(const ConfigTable&)> read;
  const char* message;
};

void PrintTo(const BadValue& c, std::ostream* os)
{
  *os << c.name;
}

class ConfigReaderBadValues : public testing::TestWithParam<BadValue>
{
};

const std::vector<std::string> TYPES{ "cumulus_mediocris", "stratus" };

INSTANTIATE_TEST_SUITE_P(ConfigReader,
  ConfigReaderBadValues,
  testing::Values(
    BadValue{ "outOfRange",
      "lat = 91\n",
      [](const ConfigTable& doc) { doc.number("lat", NumberRange::closed(-90, 90, "degrees")); },
      "t.toml:1:7: error: lat: expected a number in [-90, 90] (degrees), found 91" },
    BadValue{ "wrongTypeString",
      "a = 1\n  coverage = \"half\"\n",
      [](const ConfigTable& doc) { doc.number("coverage", NumberRange::closed(0, 1)); },
      "t.toml:2:14: error: coverage: expected a number in [0, 1], found the string \"half\"" },
    BadValue{ "nan",
      "x = nan\n",
      [](const ConfigTable& doc) { doc.number("x", NumberRange::finite()); },
      "t.toml:1:5: error: x: expected a finite number, found nan" },
    BadValue{ "negativeInf",
      "x = -inf\n",
      [](const ConfigTable& doc) { doc.number("x", NumberRange::atLeast(0)); },
      "t.toml:1:5: error: x: expected a number >= 0, found -inf" },
    BadValue{ "floatForInteger",
      "seed = 3.0\n",
      [](const ConfigTable& doc) { doc.integer("seed", 0, 100); },
      "t.toml:1:8: error: seed: expected an integer in [0, 100], found 3.0" },
    BadValue{ "integerOutOfRange",
      "oktas = 9\n",
      [](const ConfigTable& doc) { doc.integer("oktas", 0, 8, "eighths of the sky"); },
      "t.toml:1:9: error: oktas: expected an integer in [0, 8] (eighths of the sky), found 9" },
    BadValue{ "missing",
      "a = 1\n",
      [](const ConfigTable& doc) { doc.number("b", NumberRange::above(0, "metres")); },
      "t.toml:1:1: error: b: expected a number > 0 (metres), found nothing (b is required)" },
    BadValue{ "missingInTable",
      "\n[region]\nlat = 1\n",
      [](const ConfigTable& doc) { doc.table("region").number("lon", NumberRange::finite()); },
      "t.toml:2:1: error: region.lon: expected a finite number, found nothing (lon is required)" },
    BadValue{ "booleanForString",
      "name = true\n",
      [](const ConfigTable& doc) { doc.string("name"); },
      "t.toml:1:8: error: name: expected a string, found the boolean true" },
    BadValue{ "dateForNumber",
      "x = 2024-01-02\n",
      [](const ConfigTable& doc) { doc.number("x", NumberRange::finite()); },
      "t.toml:1:5: error: x: expected a finite number, found the date 2024-01-02" },
    BadValue{ "tableForNumber",
      "[x]\ny = 1\n",
      [](const ConfigTable& doc) { doc.number("x", NumberRange::finite()); },
      "t.toml:1:1: error: x: expected a finite number, found a table" },
    BadValue{ "arrayForTable",
      "region = [1, 2]\n",
      [](const ConfigTable& doc) { doc.table("region"); },
      "t.toml:1:10: error: region: expected a table, found an array of 2 values" },
    BadValue{ "notBoolean",
      "flag = \"yes\"\n",
      [](const ConfigTable& doc) { doc.boolean("flag"); },
      "t.toml:1:8: error: flag: expected true or false, found the string \"yes\"" },
    BadValue{ "choiceSuggests",
      "type = \"stratos\"\n",
      [](const ConfigTable& doc) { doc.choice("type", TYPES); },
      "t.toml:1:8: error: type: expected one of cumulus_mediocris or stratus (did you mean "
      "'stratus'?), found the string \"stratos\"" },
    BadValue{ "choiceWithoutNearOne",
      "type = \"fog\"\n",
      [](const ConfigTable& doc) { doc.choice("type", TYPES); },
      "t.toml:1:8: error: type: expected one of cumulus_mediocris or stratus, found the string "
      "\"fog\"" },
    BadValue{ "tablesNotAnArray",
      "layers = 3\n",
      [](const ConfigTable& doc) { doc.tables("layers", 1); },
      "t.toml:1:10: error: layers: expected an array of at least 1 table ([[layers]] sections), "
      "found 3" },
    BadValue{ "tablesMissing",
      "a = 1\n",
      [](const ConfigTable& doc) { doc.tables("layers", 1); },
      "t.toml:1:1: error: layers: expected an array of at least 1 table ([[layers]] sections), "
      "found nothing (layers is required)" },
    BadValue{ "tablesEmpty",
      "layers = []\n",
      [](const ConfigTable& doc) { doc.tables("layers", 1); },
      "t.toml:1:10: error: layers: expected an array of at least 1 table ([[layers]] sections), "
      "found an empty array" },
    BadValue{ "tablesElementNotTable",
      "layers = [{ a = 1 }, 2]\n",
      [](const ConfigTable& doc) { doc.tables("layers"); },
      "t.toml:1:22: error: layers[1]: expected a table, found 2" },
    BadValue{ "unknownKeySuggests",
      "[[layers]]\nbase_ft = 1\n\n[[layers]]\nbsae_ft = 2\n",
      [](const ConfigTable& doc)
      {
        for (const ConfigTable& layer : doc.tables("layers"))
        {
          layer.checkKeys({ "type", "base_ft", "top_ft" });
        }
      },
      "t.toml:5:1: error: layers[1].bsae_ft: expected a known key (did you mean 'base_ft'?), "
      "found unknown key 'bsae_ft'" },
    BadValue{ "unknownKeyListsKnown",
      "seed = 1\nwind = 3\n",
      [](const ConfigTable& doc) {
        doc.checkKeys({ "seed", "layers" });
      },
      "t.toml:2:1: error: wind: expected a known key (one of seed, layers), found unknown key "
      "'wind'" },
    BadValue{ "unknownKeyFirstInFileOrder",
      "zzz = 1\naaa = 2\n",
      [](const ConfigTable& doc) { doc.checkKeys({ "seed" }); },
      "t.toml:1:1: error: zzz: expected a known key (one of seed), found unknown key 'zzz'" },
    BadValue{ "unknownQuotedKey",
      "\"odd key\" = 1\n",
      [](const ConfigTable& doc) { doc.checkKeys({ "seed" }); },
      "t.toml:1:1: error: \"odd key\": expected a known key (one of seed), found unknown key "
      "'odd key'" },
    BadValue{ "controlCharacterEscaped",
      "\"a\\u0007b\" = 1\n",
      [](const ConfigTable& doc) { doc.checkKeys({ "seed" }); },
      "t.toml:1:1: error: \"a\\x07b\": expected a known key (one of seed), found unknown key "
      "'a\\x07b'" },
    BadValue{ "twoAlternatives",
      "base_agl_ft = 1\nbase_msl_m = 2\n",
      [](const ConfigTable& doc) {
        doc.whichOf({ "base_msl_m", "base_agl_m", "base_agl_ft" }, true);
      },
      "t.toml:2:1: error: base_msl_m: expected only one of base_msl_m, base_agl_m or base_agl_ft, "
      "found both base_agl_ft and base_msl_m" },
    BadValue{ "noAlternative",
      "\n[[layers]]\ntype = \"stratus\"\n",
      [](const ConfigTable& doc) {
        doc.tables("layers")[0].whichOf({ "base_msl_m", "base_agl_m" }, true);
      },
      "t.toml:2:1: error: layers[0]: expected one of base_msl_m or base_agl_m, found none of "
      "them" }),
  [](const testing::TestParamInfo<BadValue>& param) { return std::string(param.param.name); });

TEST_P(ConfigReaderBadValues, ThrowsInputErrorWithTheExactMessage)
{
  const ConfigTable root = rootOf(GetParam().text);
  EXPECT_EQ(messageOf([&] { GetParam().read(root); }), GetParam().message);
}

TEST(ConfigReader, AKnownKeyPassesCheckKeys)
{
  const ConfigTable root = rootOf("seed = 1\n[[layers]]\ntype = \"stratus\"\n");
  EXPECT_NO_THROW(root.checkKeys({ "seed", "layers" }));
  EXPECT_EQ(root.whichOf({ "seed", "x" }, true), "seed");
  EXPECT_EQ(root.whichOf({ "y", "x" }, false), std::nullopt);
}

TEST(ConfigReader, LongStringsAreShortenedInMessages)
{
  const std::string text = "name = \"" + std::string(100, 'a') + "\"\n";
  EXPECT_EQ(messageOf([&] { rootOf(text).number("name", NumberRange::finite()); }),
    "t.toml:1:8: error: name: expected a finite number, found the string \"" +
      std::string(60, 'a') + "...\"");
}

struct BadText
{
  const char* name;
  std::string_view text;
  const char* message;
};

void PrintTo(const BadText& c, std::ostream* os)
{
  *os << c.name;
}

class ConfigReaderBadText : public testing::TestWithParam<BadText>
{
};

using namespace std::string_view_literals;

INSTANTIATE_TEST_SUITE_P(ConfigReader,
  ConfigReaderBadText,
  testing::Values(
    BadText{ "syntaxError",
      "a = 1\nb = 2 3\n",
      "t.toml:2:7: error: invalid TOML (key-value pair): expected a comment or whitespace, saw "
      "'3'" },
    BadText{ "duplicateKey",
      "a = 1\na = 2\n",
      "t.toml:2:5: error: invalid TOML (key-value pair): cannot redefine existing integer 'a'" },
    BadText{ "missingValue",
      "a = ",
      "t.toml:1:5: error: invalid TOML (key-value pair): encountered end-of-file" },
    BadText{ "integerOverflow",
      "x = 99999999999999999999\n",
      "t.toml:1:25: error: invalid TOML (decimal integer): '99999999999999999999' is not "
      "representable in 64 bits" },
    BadText{ "controlCharacter",
      "a = \"\x01\"\n",
      "t.toml:1:6: error: invalid TOML (string): unescaped control characters other than TAB "
      "(U+0009) are explicitly prohibited" },
    BadText{ "latin1Byte",
      "a = 1\n# caf\xe9\n",
      "t.toml:2:6: error: expected UTF-8 text, found the byte \\xe9" },
    BadText{ "latin1AfterUtf8",
      "a = \"\xc3\xa9\xff\"\n",
      "t.toml:1:7: error: expected UTF-8 text, found the byte \\xff" },
    BadText{ "overlong",
      "a = \"\xc0\xaf\"\n",
      "t.toml:1:6: error: expected UTF-8 text, found the byte \\xc0" },
    BadText{ "nulByte",
      "a = 1\0\n"sv,
      "t.toml:1:6: error: invalid TOML (decimal integer): expected digit, saw '\\u0000'" },
    BadText{ "nonAsciiKey",
      "\xc4\xb0 = 1\n",
      "t.toml:1:1: error: invalid TOML: expected ASCII outside strings and comments, found "
      "'\xc4\xb0'" },
    BadText{ "nonAsciiAfterValue",
      "a = \"x\" # ok \xc3\xa9\nb = 1 \xc2\xa0\n",
      "t.toml:2:7: error: invalid TOML: expected ASCII outside strings and comments, found "
      "'\xc2\xa0'" },
    BadText{ "nonAsciiAfterLineEndingBackslash",
      "a = \"\"\"x\\\n  \xc4\xb0\"\"\"\n",
      "t.toml:2:3: error: invalid TOML: expected an ASCII character first after a line-ending "
      "backslash (a limit of the TOML parser), found '\xc4\xb0'" },
    BadText{ "nonAsciiAfterQuoteInBareValue", // found by fuzz_weather_file
      "m = 5e'\xef\xb2\xbf" "e\"\n",
      "t.toml:1:8: error: invalid TOML: expected ASCII outside strings and comments, found "
      "'\xef\xb2\xbf'" },
    BadText{ "nonAsciiEscape",
      "a = \"\"\"x\\\xc4\xb0\"\"\"\n",
      "t.toml:1:10: error: invalid TOML: expected an escape sequence after a backslash, found "
      "'\xc4\xb0'" },
    BadText{ "empty",
      "",
      "t.toml:1:1: error: expected KEY = VALUE lines (TOML), found an empty file" },
    BadText{ "blank",
      " \n\n\t\r\n",
      "t.toml:1:1: error: expected KEY = VALUE lines (TOML), found an empty file" },
    BadText{ "onlyComments",
      "# nothing here\n",
      "t.toml:1:1: error: expected KEY = VALUE lines (TOML), found no key (only comments)" }),
  [](const testing::TestParamInfo<BadText>& param) { return std::string(param.param.name); });

TEST_P(ConfigReaderBadText, ThrowsInputErrorWithTheExactMessage)
{
  EXPECT_EQ(
    messageOf([&] { ConfigDocument::parse(GetParam().text, "t.toml"); }), GetParam().message);
}

TEST(ConfigReader, NonAsciiInStringsAndCommentsIsRead)
{
  const ConfigTable root =
    rootOf("# caf\xc3\xa9\n\"cl\xc3\xa9\" = \"\xc4\xb0\\\"\xc4\xb0\" # \xc4\xb0\n"
           "b = '\xc4\xb0'\nc = \"\"\"\n\xc4\xb0\\\n  x\xc4\xb0\"\"\"\"\n"
           "d = '''\xc4\xb0'''''\n");
  EXPECT_EQ(root.string("cl\xc3\xa9"), "\xc4\xb0\"\xc4\xb0");
  EXPECT_EQ(root.string("b"), "\xc4\xb0");
  EXPECT_EQ(root.string("c"), "\xc4\xb0x\xc4\xb0\"");
  EXPECT_EQ(root.string("d"), "\xc4\xb0''");
}

TEST(ConfigReader, FileNamesAreEscaped)
{
  EXPECT_EQ(messageOf([] { ConfigDocument::parse("", "bad\nname\xff.toml"); }),
    "bad\\x0aname\\xff.toml:1:1: error: expected KEY = VALUE lines (TOML), found an empty file");
}

TEST(ConfigReader, LoadReportsMissingFilesAndDirectories)
{
  EXPECT_EQ(messageOf([] { ConfigDocument::load("/nonexistent/weather.toml"); }),
    "error: /nonexistent/weather.toml: no such file");
  const std::filesystem::path dir = std::filesystem::temp_directory_path();
  EXPECT_EQ(messageOf([&] { ConfigDocument::load(dir); }),
    "error: " + dir.string() + ": expected a file, found a directory");
}

TEST(ConfigReader, LoadReadsAFile)
{
  const std::filesystem::path path =
    std::filesystem::temp_directory_path() / "cloudlayer_config_reader_test.toml";
  {
    std::ofstream out(path, std::ios::binary);
    out << "seed = 7\nx = \"y\"\n";
  }
  const ConfigDocument doc = ConfigDocument::load(path);
  std::filesystem::remove(path);
  EXPECT_EQ(doc.fileName(), path.string());
  EXPECT_EQ(doc.root().integer("seed", 0, 10), 7);
  EXPECT_EQ(messageOf([&] { doc.root().number("x", NumberRange::finite()); }),
    path.string() + ":2:5: error: x: expected a finite number, found the string \"y\"");
}

TEST(ConfigReader, ValuesKeepTheDocumentAlive)
{
  std::optional<ConfigValue> value;
  {
    const ConfigTable root = rootOf("x = 2.5\n");
    value = root.find("x");
  }
  ASSERT_TRUE(value.has_value());
  EXPECT_DOUBLE_EQ(value->number(NumberRange::finite()), 2.5);
}

} // namespace
