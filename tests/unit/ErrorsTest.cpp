// Unit tests of cloudlayer/Errors.h: escapeForMessage, InputError, RuntimeFailure.
#include "cloudlayer/Errors.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <cstdio>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace
{

using namespace std::string_literals;
using cloudlayer::escapeForMessage;
using cloudlayer::InputError;
using cloudlayer::RuntimeFailure;

// The escape of one byte, written independently of the library: `\x` and two lower-case hex digits.
std::string hexEscape(unsigned char byte)
{
  char buffer[5];
  std::snprintf(buffer, sizeof buffer, "\\x%02x", byte);
  return buffer;
}

std::string hexEscapeAll(std::string_view bytes)
{
  std::string out;
  for (char c : bytes)
  {
    out += hexEscape(static_cast<unsigned char>(c));
  }
  return out;
}

// UTF-8 encoding of a code point in exactly `length` bytes (1..4), overlong forms included, so
// that the tests can build both valid and deliberately invalid sequences.
std::string encodeUtf8(std::uint32_t cp, int length)
{
  std::string out;
  switch (length)
  {
    case 1:
      out += static_cast<char>(cp);
      break;
    case 2:
      out += static_cast<char>(0xC0u | (cp >> 6));
      out += static_cast<char>(0x80u | (cp & 0x3Fu));
      break;
    case 3:
      out += static_cast<char>(0xE0u | (cp >> 12));
      out += static_cast<char>(0x80u | ((cp >> 6) & 0x3Fu));
      out += static_cast<char>(0x80u | (cp & 0x3Fu));
      break;
    default:
      out += static_cast<char>(0xF0u | (cp >> 18));
      out += static_cast<char>(0x80u | ((cp >> 12) & 0x3Fu));
      out += static_cast<char>(0x80u | ((cp >> 6) & 0x3Fu));
      out += static_cast<char>(0x80u | (cp & 0x3Fu));
      break;
  }
  return out;
}

int shortestUtf8Length(std::uint32_t cp)
{
  return cp < 0x80 ? 1 : cp < 0x800 ? 2 : cp < 0x10000 ? 3 : 4;
}

// ---- escapeForMessage: reference table -------------------------------------------------------

struct EscapeCase
{
  const char* name; // test name suffix (alphanumeric and '_')
  std::string input;
  std::string expected;
};

void PrintTo(const EscapeCase& c, std::ostream* os)
{
  *os << c.name;
}

class EscapeForMessageTable : public testing::TestWithParam<EscapeCase>
{
};

TEST_P(EscapeForMessageTable, MatchesReference)
{
  const EscapeCase& c = GetParam();
  EXPECT_EQ(escapeForMessage(c.input), c.expected);
}

// Note on the literals: a hex escape swallows every following hex digit, so a byte escape that
// is followed by a letter a-f or a digit is closed by splitting the literal ("\xC3" "b").
const EscapeCase ESCAPE_CASES[] = {
  // Empty and printable ASCII: unchanged.
  { "Empty", "", "" },
  { "PlainAscii", "scene.json", "scene.json" },
  { "SpaceAndPunctuation", "a b, c: 'd' \"e\" {f} [g] ~", "a b, c: 'd' \"e\" {f} [g] ~" },
  { "BackslashIsPrintableAndKept", "C:\\dir\\x41", "C:\\dir\\x41" },
  { "FirstPrintableSpace", " ", " " },
  { "LastPrintableTilde", "~", "~" },

  // ASCII control characters and DEL: escaped, lower-case hex.
  { "Nul", "\0"s, "\\x00" },
  { "NulInsideText", "a\0b"s, "a\\x00b" },
  { "Tab", "\t", "\\x09" },
  { "Newline", "\n", "\\x0a" },
  { "CarriageReturn", "\r", "\\x0d" },
  { "Escape", "\x1b[31m", "\\x1b[31m" },
  { "UnitSeparator0x1F", "\x1f", "\\x1f" },
  { "Del0x7F", "\x7f", "\\x7f" },
  { "TwoLinesBecomeOne", "line1\nline2\r\n", "line1\\x0aline2\\x0d\\x0a" },

  // Valid multi-byte UTF-8: kept byte for byte, including the boundaries of each length.
  { "TwoByteU0080", "\xC2\x80", "\xC2\x80" },
  { "TwoByteEAcute", "caf\xC3\xA9", "caf\xC3\xA9" },
  { "TwoByteU07FF", "\xDF\xBF", "\xDF\xBF" },
  { "ThreeByteU0800", "\xE0\xA0\x80", "\xE0\xA0\x80" },
  { "ThreeByteEuro", "\xE2\x82\xAC" "5", "\xE2\x82\xAC" "5" },
  { "ThreeByteUD7FFBeforeSurrogates", "\xED\x9F\xBF", "\xED\x9F\xBF" },
  { "ThreeByteUE000AfterSurrogates", "\xEE\x80\x80", "\xEE\x80\x80" },
  { "ThreeByteUFFFF", "\xEF\xBF\xBF", "\xEF\xBF\xBF" },
  { "FourByteU10000", "\xF0\x90\x80\x80", "\xF0\x90\x80\x80" },
  { "FourByteGClef", "\xF0\x9D\x84\x9E", "\xF0\x9D\x84\x9E" },
  { "FourByteU10FFFF", "\xF4\x8F\xBF\xBF", "\xF4\x8F\xBF\xBF" },
  { "MixedScripts", "\xCE\xB1\xE6\x97\xA5\xF0\x9F\x98\x80" "x", "\xCE\xB1\xE6\x97\xA5\xF0\x9F\x98\x80" "x" },

  // Invalid bytes: every byte escaped on its own.
  { "LoneContinuation0x80", "\x80", "\\x80" },
  { "LoneContinuation0xBF", "a\xBF" "b", "a\\xbfb" },
  { "Byte0xFE", "\xFE", "\\xfe" },
  { "Byte0xFF", "\xFF", "\\xff" },
  { "LeadF5NeverValid", "\xF5\x80\x80\x80", "\\xf5\\x80\\x80\\x80" },
  { "LeadF8FiveByteForm", "\xF8\x88\x80\x80\x80", "\\xf8\\x88\\x80\\x80\\x80" },
  { "Latin1NotUtf8", "caf\xE9", "caf\\xe9" },

  // Overlong encodings: every byte escaped.
  { "OverlongSlashC0AF", "\xC0\xAF", "\\xc0\\xaf" },
  { "OverlongNulC080", "\xC0\x80", "\\xc0\\x80" },
  { "OverlongC1BF", "\xC1\xBF", "\\xc1\\xbf" },
  { "OverlongThreeByteSlash", "\xE0\x80\xAF", "\\xe0\\x80\\xaf" },
  { "OverlongThreeByteU07FF", "\xE0\x9F\xBF", "\\xe0\\x9f\\xbf" },
  { "OverlongFourByteSlash", "\xF0\x80\x80\xAF", "\\xf0\\x80\\x80\\xaf" },
  { "OverlongFourByteUFFFF", "\xF0\x8F\xBF\xBF", "\\xf0\\x8f\\xbf\\xbf" },

  // UTF-16 surrogates encoded as UTF-8 (CESU-8 style): every byte escaped.
  { "SurrogateUD800", "\xED\xA0\x80", "\\xed\\xa0\\x80" },
  { "SurrogateUDBFF", "\xED\xAF\xBF", "\\xed\\xaf\\xbf" },
  { "SurrogateUDC00", "\xED\xB0\x80", "\\xed\\xb0\\x80" },
  { "SurrogateUDFFF", "\xED\xBF\xBF", "\\xed\\xbf\\xbf" },
  { "SurrogatePairCesu8", "\xED\xA0\xBD\xED\xB8\x80", "\\xed\\xa0\\xbd\\xed\\xb8\\x80" },

  // Above U+10FFFF: every byte escaped.
  { "AboveMaxU110000", "\xF4\x90\x80\x80", "\\xf4\\x90\\x80\\x80" },
  { "AboveMaxF7BFBFBF", "\xF7\xBF\xBF\xBF", "\\xf7\\xbf\\xbf\\xbf" },

  // Truncated sequences: at the end, before ASCII, before another lead byte.
  { "TruncatedTwoByteAtEnd", "ab\xC3", "ab\\xc3" },
  { "TruncatedTwoByteBeforeAscii", "a\xC3" "b", "a\\xc3" "b" },
  { "TruncatedThreeByteAtEnd", "\xE2\x82", "\\xe2\\x82" },
  { "TruncatedThreeByteBeforeAscii", "\xE2\x28\xA1", "\\xe2(\\xa1" },
  { "TruncatedFourByteAtEnd", "\xF0\x9D\x84", "\\xf0\\x9d\\x84" },
  { "TruncatedThenValid", "\xE2\x82\xC3\xA9", "\\xe2\\x82\xC3\xA9" },
  { "LeadThenNulContinuation", "\xC3\0"s, "\\xc3\\x00" },
  { "ValidThenStrayContinuation", "\xC3\xA9\xA9", "\xC3\xA9\\xa9" },

  // Everything together: a realistic message with one bad byte and one control character.
  { "RealisticMixed", "clouds/\xE2\x98\x81.json\t\xFF", "clouds/\xE2\x98\x81.json\\x09\\xff" },
};

std::string escapeCaseName(const testing::TestParamInfo<EscapeCase>& info)
{
  return info.param.name;
}

INSTANTIATE_TEST_SUITE_P(Reference, EscapeForMessageTable, testing::ValuesIn(ESCAPE_CASES), escapeCaseName);

// ---- escapeForMessage: exhaustive properties ------------------------------------------------

TEST(EscapeForMessage, EverySingleByte)
{
  for (int b = 0; b < 256; ++b)
  {
    const auto byte = static_cast<unsigned char>(b);
    const std::string input(1, static_cast<char>(byte));
    const std::string expected = (byte >= 0x20 && byte < 0x7F) ? input : hexEscape(byte);
    EXPECT_EQ(escapeForMessage(input), expected) << "byte 0x" << std::hex << b;
  }
}

TEST(EscapeForMessage, EveryValidCodePointIsKept)
{
  // U+0080..U+10FFFF minus the surrogates, each in its shortest (the only valid) form.
  int failures = 0;
  for (std::uint32_t cp = 0x80; cp <= 0x10FFFF; ++cp)
  {
    if (cp >= 0xD800 && cp <= 0xDFFF)
    {
      continue;
    }
    const std::string encoded = encodeUtf8(cp, shortestUtf8Length(cp));
    if (escapeForMessage(encoded) != encoded && ++failures <= 5)
    {
      ADD_FAILURE() << "U+" << std::hex << cp << " was not kept";
    }
  }
  EXPECT_EQ(failures, 0);
}

TEST(EscapeForMessage, EverySurrogateIsEscaped)
{
  for (std::uint32_t cp = 0xD800; cp <= 0xDFFF; ++cp)
  {
    const std::string encoded = encodeUtf8(cp, 3);
    ASSERT_EQ(escapeForMessage(encoded), hexEscapeAll(encoded)) << "U+" << std::hex << cp;
  }
}

TEST(EscapeForMessage, EveryOverlongFormIsEscaped)
{
  // Each code point below a length's minimum, encoded in that longer length.
  int checked = 0;
  for (int length = 2; length <= 4; ++length)
  {
    const std::uint32_t limit = length == 2 ? 0x80 : length == 3 ? 0x800 : 0x10000;
    // Every code point for the 2- and 3-byte forms; every 7th for the 4-byte forms (speed).
    const std::uint32_t step = length == 4 ? 7 : 1;
    for (std::uint32_t cp = 0; cp < limit; cp += step)
    {
      const std::string encoded = encodeUtf8(cp, length);
      ASSERT_EQ(escapeForMessage(encoded), hexEscapeAll(encoded))
        << "overlong U+" << std::hex << cp << " in " << std::dec << length << " bytes";
      ++checked;
    }
  }
  EXPECT_EQ(checked, 0x80 + 0x800 + (0x10000 + 6) / 7);
}

TEST(EscapeForMessage, EveryFourByteFormAboveU10FFFFIsEscaped)
{
  // 0x110000..0x1FFFFF: what a 4-byte form can carry beyond Unicode (every 13th, for speed).
  for (std::uint32_t cp = 0x110000; cp <= 0x1FFFFF; cp += 13)
  {
    const std::string encoded = encodeUtf8(cp, 4);
    ASSERT_EQ(escapeForMessage(encoded), hexEscapeAll(encoded)) << "U+" << std::hex << cp;
  }
}

TEST(EscapeForMessage, EveryTwoByteStringIsIdempotentAndPrintable)
{
  // Over all 65536 two-byte inputs: the output contains no control byte or DEL, escaping it again
  // changes nothing (it is printable ASCII and valid UTF-8 only), and it is never shorter.
  for (int hi = 0; hi < 256; ++hi)
  {
    for (int lo = 0; lo < 256; ++lo)
    {
      const std::string input{ static_cast<char>(hi), static_cast<char>(lo) };
      const std::string once = escapeForMessage(input);
      for (char c : once)
      {
        const auto u = static_cast<unsigned char>(c);
        ASSERT_FALSE(u < 0x20 || u == 0x7F) << "control byte in output for " << hi << "," << lo;
      }
      ASSERT_EQ(escapeForMessage(once), once) << "not idempotent for " << hi << "," << lo;
      ASSERT_GE(once.size(), input.size());
    }
  }
}

// ---- InputError ---------------------------------------------------------------------------------

struct FormatCase
{
  const char* name;
  std::string file;
  int line;
  int column;
  std::string keyPath;
  std::string expected;
  std::string found;
  std::string message;
};

void PrintTo(const FormatCase& c, std::ostream* os)
{
  *os << c.name;
}

class InputErrorFormatTable : public testing::TestWithParam<FormatCase>
{
};

TEST_P(InputErrorFormatTable, FormatLineMatchesReference)
{
  const FormatCase& c = GetParam();
  EXPECT_EQ(InputError::formatLine(c.file, c.line, c.column, c.keyPath, c.expected, c.found), c.message);
}

TEST_P(InputErrorFormatTable, WhatIsFormatLine)
{
  const FormatCase& c = GetParam();
  const InputError error(c.file, c.line, c.column, c.keyPath, c.expected, c.found);
  EXPECT_EQ(std::string(error.what()), c.message);
  EXPECT_EQ(std::string(error.what()).find('\n'), std::string::npos) << "message must be one line";
}

const FormatCase FORMAT_CASES[] = {
  { "FullLocationAndKey", "scene.json", 3, 14, "render.backend", "one of egl, osmesa, x, auto", "'vulkan'",
    "scene.json:3:14: error: render.backend: expected one of egl, osmesa, x, auto, found 'vulkan'" },
  { "LineWithoutColumn", "scene.json", 5, 0, "render.width", "an integer", "\"wide\"",
    "scene.json:5: error: render.width: expected an integer, found \"wide\"" },
  { "NoLineNoColumn", "weather.json", 0, 0, "layers[2].base_m", "a number", "null",
    "weather.json: error: layers[2].base_m: expected a number, found null" },
  { "ColumnWithoutLineIsOmitted", "weather.json", 0, 7, "k", "a number", "null",
    "weather.json: error: k: expected a number, found null" },
  { "NegativeLineIsUnknown", "a.json", -1, -1, "k", "x", "y", "a.json: error: k: expected x, found y" },
  { "EmptyKeyPath", "paths/route.csv", 12, 1, "", "4 columns", "3 columns",
    "paths/route.csv:12:1: error: expected 4 columns, found 3 columns" },
  { "EmptyExpectedAndFound", "f", 1, 1, "k", "", "", "f:1:1: error: k: expected , found " },
  { "LargeLineAndColumn", "big.json", 2147483647, 99999, "k", "e", "f",
    "big.json:2147483647:99999: error: k: expected e, found f" },
  { "FileIsEscaped", "dir\n/\xFF.json", 1, 2, "k", "e", "f", "dir\\x0a/\\xff.json:1:2: error: k: expected e, found f" },
  { "KeyPathIsEscaped", "f", 1, 2, "a\tb", "e", "f", "f:1:2: error: a\\x09b: expected e, found f" },
  { "ExpectedIsEscaped", "f", 1, 2, "k", "e\x7f", "f", "f:1:2: error: k: expected e\\x7f, found f" },
  { "FoundIsEscaped", "f", 1, 2, "k", "e", "\"\xC0\xAF\"\r\n", "f:1:2: error: k: expected e, found \"\\xc0\\xaf\"\\x0d\\x0a" },
  { "ValidUtf8Kept", "m\xC3\xA9t\xC3\xA9o.json", 1, 1, "nuage.\xE2\x98\x81", "\xC2\xB0" "C", "\xE2\x82\xAC",
    "m\xC3\xA9t\xC3\xA9o.json:1:1: error: nuage.\xE2\x98\x81: expected \xC2\xB0" "C, found \xE2\x82\xAC" },
};

std::string formatCaseName(const testing::TestParamInfo<FormatCase>& info)
{
  return info.param.name;
}

INSTANTIATE_TEST_SUITE_P(Reference, InputErrorFormatTable, testing::ValuesIn(FORMAT_CASES), formatCaseName);

TEST(InputError, FileLocationWithAFreeMessage)
{
  EXPECT_STREQ(InputError("w.toml", 3, 7, "invalid TOML: \x01").what(),
    "w.toml:3:7: error: invalid TOML: \\x01");
  EXPECT_STREQ(InputError("w.toml", 0, 0, "m").what(), "w.toml: error: m");
}

TEST(FindInvalidUtf8, FirstBadByte)
{
  using cloudlayer::findInvalidUtf8;
  EXPECT_EQ(findInvalidUtf8(""), std::string_view::npos);
  EXPECT_EQ(findInvalidUtf8("caf\xC3\xA9 \x01\x7F"), std::string_view::npos); // controls are UTF-8
  EXPECT_EQ(findInvalidUtf8("caf\xE9"), 3u);
  EXPECT_EQ(findInvalidUtf8("\xC3\xA9\xC0\xAF"), 2u);      // overlong '/'
  EXPECT_EQ(findInvalidUtf8("ab\xED\xA0\x80"), 2u);         // surrogate U+D800
  EXPECT_EQ(findInvalidUtf8("\xF0\x9F\x98"), 0u);           // truncated 4-byte form
}

TEST(InputError, MessageOnly)
{
  const InputError error("unknown command 'fly'");
  EXPECT_STREQ(error.what(), "error: unknown command 'fly'");
}

TEST(InputError, MessageOnlyIsEscaped)
{
  const InputError error("bad \xFF\nvalue\0!"s);
  EXPECT_STREQ(error.what(), "error: bad \\xff\\x0avalue\\x00!");
}

TEST(InputError, EmptyMessage)
{
  const InputError error("");
  EXPECT_STREQ(error.what(), "error: ");
}

TEST(InputError, IsARuntimeErrorAndNotARuntimeFailure)
{
  try
  {
    throw InputError("x");
  }
  catch (const std::runtime_error& e)
  {
    EXPECT_NE(dynamic_cast<const InputError*>(&e), nullptr);
    EXPECT_EQ(dynamic_cast<const RuntimeFailure*>(&e), nullptr);
    EXPECT_STREQ(e.what(), "error: x");
  }
}

// ---- RuntimeFailure -----------------------------------------------------------------------------

TEST(RuntimeFailure, Message)
{
  const RuntimeFailure failure("no EGL device: eglInitialize failed");
  EXPECT_STREQ(failure.what(), "error: no EGL device: eglInitialize failed");
}

TEST(RuntimeFailure, MessageIsEscaped)
{
  const RuntimeFailure failure("cannot write 'out/\xE2\x82\xAC\x80.png':\tdisk full\n");
  // The euro sign (E2 82 AC) is valid and kept; the stray continuation byte 0x80 after it is not.
  EXPECT_STREQ(failure.what(), "error: cannot write 'out/\xE2\x82\xAC\\x80.png':\\x09disk full\\x0a");
}

TEST(RuntimeFailure, ValidUtf8Kept)
{
  const RuntimeFailure failure("r\xC3\xA9sultats");
  EXPECT_STREQ(failure.what(), "error: r\xC3\xA9sultats");
}

TEST(RuntimeFailure, IsARuntimeErrorAndNotAnInputError)
{
  try
  {
    throw RuntimeFailure("x");
  }
  catch (const std::runtime_error& e)
  {
    EXPECT_NE(dynamic_cast<const RuntimeFailure*>(&e), nullptr);
    EXPECT_EQ(dynamic_cast<const InputError*>(&e), nullptr);
  }
}

} // namespace
