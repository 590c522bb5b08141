// Unit tests of cloudlayer/ParticleFile.h: the particle format of docs/particle-format.md and
// the CSV of CONTRACTS.md §9: bit-identical round trips, hand-written files, and a corpus of
// bad files (tests/data/particles/bad/) and strings, each with its exact message.
#include "ParticleComparison.h"
#include "cloudlayer/ParticleFile.h"

#include <gtest/gtest.h>

#include <cctype>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <limits>
#include <ostream>
#include <string>
#include <string_view>
#include <vector>

#include "cloudlayer/CloudBuilder.h"
#include "cloudlayer/Errors.h"

namespace
{

using namespace std::string_view_literals;
using cloudlayer::formatParticleText;
using cloudlayer::InputError;
using cloudlayer::loadParticleFile;
using cloudlayer::parseParticleText;
using cloudlayer::Particle;
using cloudlayer::Particles;
using cloudlayer::RuntimeFailure;

const std::filesystem::path DATA =
  std::filesystem::path(__FILE__).parent_path().parent_path() / "data" / "particles";

using particle_comparison::identical;
using particle_comparison::sameBytes;

// The message a parse throws, or "" when it does not throw an InputError.
std::string parseError(std::string_view text, std::string_view name = "inline.particles")
{
  try
  {
    parseParticleText(text, name);
  }
  catch (const InputError& e)
  {
    return e.what();
  }
  return "";
}

std::filesystem::path tempPath(const std::string& name)
{
  return std::filesystem::path(testing::TempDir()) / ("cloudlayer-ParticleFileTest-" + name);
}

// ---- round trips -------------------------------------------------------------------------------

TEST(ParticleFile, RoundTripIsBitIdenticalWithColour)
{
  cloudlayer::CloudBuildOptions o;
  o.seed = 77;
  Particles p = cloudlayer::buildCloud(o);
  for (std::size_t i = 0; i < p.size(); ++i)
  {
    p.colour[i] = glm::vec3(float(i % 7) / 6.0f, 0.3f + float(i % 3) * 0.1f, 1.0f);
  }
  // Edge values of float: signed zero, the extremes, a subnormal, the range ends.
  constexpr float MAX = std::numeric_limits<float>::max();
  constexpr float TINY = std::numeric_limits<float>::denorm_min();
  p.push_back({ glm::vec3(-0.0f, MAX, -MAX), MAX, 0.0f, 0.0f, glm::vec3(0.0f) });
  p.push_back({ glm::vec3(TINY, -TINY, 1e-38f), TINY, TINY, 1.0f, glm::vec3(1.0f, 0.0f, -0.0f) });
  p.push_back({ glm::vec3(0.1f, 1.0f / 3.0f, 123456.789f),
    16777217.0f,
    1e30f,
    0.95f,
    glm::vec3(0.1f, 0.2f, 0.7f) });
  const std::string text = formatParticleText(p);
  EXPECT_NE(text.find("\nx y z radius tau albedo r g b\n"), std::string::npos);
  const Particles back = parseParticleText(text, "round-trip.particles");
  ASSERT_EQ(back.size(), p.size());
  EXPECT_TRUE(identical(back, p));
  EXPECT_EQ(formatParticleText(back), text);
}

TEST(ParticleFile, WhiteCloudsOmitTheColourColumnsAndRoundTrip)
{
  cloudlayer::CloudBuildOptions o;
  o.type = cloudlayer::CloudType::Cirrus;
  o.particleCount = 1000;
  const Particles p = cloudlayer::buildCloud(o);
  const std::string text = formatParticleText(p);
  EXPECT_EQ(text.rfind("cloudlayer-particles 1\n", 0), 0u);
  EXPECT_NE(text.find("\nx y z radius tau albedo\n"), std::string::npos);
  EXPECT_EQ(text.find(" r g b"), std::string::npos);
  EXPECT_TRUE(identical(parseParticleText(text, "white.particles"), p));
}

TEST(ParticleFile, SaveAndLoadAFile)
{
  cloudlayer::CloudBuildOptions o;
  o.type = cloudlayer::CloudType::Altocumulus;
  o.particleCount = 2000;
  Particles p = cloudlayer::buildCloud(o);
  p.colour[5] = glm::vec3(0.5f, 0.25f, 0.125f);
  const std::filesystem::path path = tempPath("save.particles");
  cloudlayer::saveParticleFile(p, path);
  EXPECT_TRUE(identical(loadParticleFile(path), p));
  std::filesystem::remove(path);
}

TEST(ParticleFile, EmptyCloudRoundTrips)
{
  const Particles empty;
  const Particles back = parseParticleText(formatParticleText(empty), "empty-cloud.particles");
  EXPECT_TRUE(back.empty());
}

TEST(ParticleFile, SavingToAnUnwritablePathIsARuntimeFailure)
{
  Particles p;
  p.push_back(Particle{});
  const std::filesystem::path path = "/nonexistent-cloudlayer-dir/cloud.particles";
  try
  {
    cloudlayer::saveParticleFile(p, path);
    FAIL() << "no exception";
  }
  catch (const RuntimeFailure& e)
  {
    EXPECT_EQ(std::string(e.what()), "error: " + path.string() + ": cannot write particle file");
  }
}

TEST(ParticleFile, SavingInvalidParticlesThrowsBeforeWriting)
{
  Particles p;
  p.push_back(Particle{});
  p.radiusM[0] = std::numeric_limits<float>::quiet_NaN();
  const std::filesystem::path path = tempPath("invalid.particles");
  std::filesystem::remove(path);
  EXPECT_THROW(cloudlayer::saveParticleFile(p, path), InputError);
  EXPECT_FALSE(std::filesystem::exists(path));
}

// ---- files written by hand, the CSV --------------------------------------------------------

TEST(ParticleFile, LoadsAHandWrittenFile)
{
  const Particles p = loadParticleFile(DATA / "hand-written.particles");
  ASSERT_EQ(p.size(), 3u);
  EXPECT_EQ(p.centre[0], glm::vec3(0.0f, 0.0f, 50.0f));
  EXPECT_EQ(p.radiusM[0], 50.0f);
  EXPECT_EQ(p.tau[0], 2.5f);
  EXPECT_EQ(p.albedo[0], 0.95f);
  EXPECT_EQ(p.centre[1], glm::vec3(-40.0f, 10.0f, 80.0f));
  EXPECT_EQ(p.radiusM[1], 30.5f);
  EXPECT_EQ(p.colour[1], glm::vec3(0.9f, 0.95f, 1.0f));
  EXPECT_EQ(p.centre[2], glm::vec3(100.0f, -0.5f, 60.0f));
  EXPECT_EQ(p.radiusM[2], 20.0f);
  EXPECT_EQ(p.tau[2], 0.0f);
  EXPECT_EQ(p.albedo[2], 1.0f);
  EXPECT_NO_THROW(cloudlayer::validateParticles(p));
}

TEST(ParticleFile, LoadsTheCsvOfTheContract)
{
  const Particles p = loadParticleFile(DATA / "three.csv");
  ASSERT_EQ(p.size(), 3u);
  EXPECT_EQ(p.centre[1], glm::vec3(-12.5f, 3.25f, 70.0f));
  EXPECT_EQ(p.radiusM[1], 25.5f);
  EXPECT_EQ(p.tau[1], 0.5f);
  EXPECT_EQ(p.albedo[1], 0.9f);
  EXPECT_EQ(p.colour[1], glm::vec3(1.0f));
  EXPECT_EQ(p.albedo[2], 0.99f);

  const Particles c = loadParticleFile(DATA / "colour.csv");
  ASSERT_EQ(c.size(), 1u);
  EXPECT_EQ(c.centre[0], glm::vec3(1.0f, 2.0f, 3.0f));
  EXPECT_EQ(c.colour[0], glm::vec3(0.25f, 0.5f, 0.75f));
}

TEST(ParticleFile, AcceptsTheDocumentedVariants)
{
  struct Variant
  {
    const char* name;
    std::string_view text;
  };
  const Variant variants[] = {
    { "blanks", "cloudlayer-particles 1\nx y z radius tau albedo\n1 2 3 4 0.5 0.75\n" },
    { "tabs and CRLF",
      "cloudlayer-particles 1\r\nx\ty\tz\tradius\ttau\talbedo\r\n1\t2\t3\t4\t0.5\t0.75\r\n" },
    { "commas", "cloudlayer-particles 1\nx,y,z,radius,tau,albedo\n1,2,3,4,0.5,0.75\n" },
    { "commas and blanks",
      "cloudlayer-particles 1  # version 1\n  x , y, z ,radius,tau albedo\n 1 ,2, 3,4 0.5 ,0.75 "
      "\n" },
    { "byte order mark",
      "\xEF\xBB\xBF"
      "cloudlayer-particles 1\nx y z radius tau albedo\n"
      "1 2 3 4 0.5 0.75" },
    { "comments and blank lines",
      "cloudlayer-particles 1\n\n# a\n  # b\n\nx y z radius tau albedo # header\n\n# c\n"
      "1 2 3 4 0.5 0.75 # the particle\n\n" },
    { "number forms",
      "cloudlayer-particles 1\nx y z radius tau albedo\n+1 2.0 .3e1 4. 5e-1 "
      "0.75\n" },
    { "column order", "cloudlayer-particles 1\nalbedo tau radius z y x\n0.75 0.5 4 3 2 1\n" },
    { "explicit white",
      "cloudlayer-particles 1\nx y z radius tau albedo r g b\n"
      "1 2 3 4 0.5 0.75 1 1 1\n" },
    { "csv with CRLF", "x,y,z,radius,tau,albedo\r\n1,2,3,4,0.5,0.75\r\n" },
    { "csv with spaces", "x,y,z,radius,tau,albedo\n1, 2, 3, 4, 0.5, 0.75\n" },
  };
  for (const Variant& v : variants)
  {
    Particles p;
    try
    {
      p = parseParticleText(v.text, "variant.particles");
    }
    catch (const InputError& e)
    {
      ADD_FAILURE() << v.name << ": " << e.what();
      continue;
    }
    ASSERT_EQ(p.size(), 1u) << v.name;
    EXPECT_EQ(p.centre[0], glm::vec3(1.0f, 2.0f, 3.0f)) << v.name;
    EXPECT_EQ(p.radiusM[0], 4.0f) << v.name;
    EXPECT_EQ(p.tau[0], 0.5f) << v.name;
    EXPECT_EQ(p.albedo[0], 0.75f) << v.name;
    EXPECT_EQ(p.colour[0], glm::vec3(1.0f)) << v.name;
  }
}

TEST(ParticleFile, NumbersReadAsTheNearestFloat)
{
  const Particles p = parseParticleText("cloudlayer-particles 1\nx y z radius tau albedo\n"
                                        "0.1 -0 1e-50 3.4028234e38 1e-45 0.9999999999\n",
    "numbers.particles");
  ASSERT_EQ(p.size(), 1u);
  EXPECT_EQ(p.centre[0].x, 0.1f);
  EXPECT_TRUE(std::signbit(p.centre[0].y));
  EXPECT_EQ(p.centre[0].z, 0.0f); // below float's range: rounds to zero
  EXPECT_EQ(p.radiusM[0], std::numeric_limits<float>::max());
  EXPECT_EQ(p.tau[0], std::numeric_limits<float>::denorm_min());
  EXPECT_EQ(p.albedo[0], 1.0f);
}

TEST(ParticleFile, AHeaderWithoutParticlesIsAnEmptyCloud)
{
  EXPECT_TRUE(parseParticleText("cloudlayer-particles 1\nx y z radius tau albedo\n", "a").empty());
  EXPECT_TRUE(parseParticleText("x,y,z,radius,tau,albedo", "b").empty());
}

// ---- bad files -------------------------------------------------------------------------------

struct BadFile
{
  const char* file;    ///< in tests/data/particles/bad/
  const char* message; ///< after the path
};

void PrintTo(const BadFile& c, std::ostream* os)
{
  *os << c.file;
}

class ParticleFileBadFiles : public testing::TestWithParam<BadFile>
{
};

INSTANTIATE_TEST_SUITE_P(ParticleFile,
  ParticleFileBadFiles,
  testing::Values(
    BadFile{ "empty.particles",
      ":1:1: error: expected a particle file ('cloudlayer-particles 1' or the CSV header "
      "'x,y,z,radius,tau,albedo'), found an empty file" },
    BadFile{ "wrong-magic.particles",
      ":1:1: error: expected 'cloudlayer-particles 1' or the CSV header "
      "'x,y,z,radius,tau,albedo', found 'cloudlayer-particle 1'" },
    BadFile{ "wrong-version.particles", ":1:22: error: version: expected 1, found '2'" },
    BadFile{ "no-header.particles",
      ":3:1: error: expected a header line of column names (x y z radius tau albedo, optionally "
      "r g b), found the end of the file" },
    BadFile{ "unknown-column.particles",
      ":2:25: error: header: expected a column name (x, y, z, radius, tau, albedo, r, g, b), "
      "found 'alpha'" },
    BadFile{ "missing-column.particles",
      ":2:1: error: header: expected the columns x, y, z, radius, tau and albedo, found no "
      "'tau'" },
    BadFile{ "partial-colour.particles",
      ":2:1: error: header: expected the colour columns r, g and b together, found no 'b'" },
    BadFile{ "too-few-fields.particles",
      ":4:10: error: expected 6 fields (x y z radius tau albedo), found 5" },
    BadFile{ "too-many-fields.particles",
      ":3:15: error: expected 6 fields (x y z radius tau albedo), found 7" },
    BadFile{ "not-a-number.particles", ":7:12: error: radius: expected a number, found 'abc'" },
    BadFile{ "nan.particles", ":3:1: error: x: expected a finite number, found nan" },
    BadFile{ "inf.particles", ":3:5: error: z: expected a finite number, found -inf" },
    BadFile{ "negative-radius.particles",
      ":3:7: error: radius: expected a number > 0 (metres), found -2" },
    BadFile{ "zero-radius.particles",
      ":3:7: error: radius: expected a number > 0 (metres), found 0" },
    BadFile{ "negative-tau.particles", ":3:10: error: tau: expected a number >= 0, found -0.1" },
    BadFile{ "albedo-above-one.particles",
      ":3:12: error: albedo: expected a number in [0, 1], found 1.5" },
    BadFile{ "colour-above-one.particles",
      ":3:18: error: g: expected a number in [0, 1], found 2" },
    BadFile{ "csv-too-few-fields.csv",
      ":3:10: error: expected 6 fields (x y z radius tau albedo), found 5" },
    BadFile{ "csv-empty-field.csv", ":2:3: error: y: expected a number, found ','" }),
  [](const testing::TestParamInfo<BadFile>& param)
  {
    std::string name;
    for (const char c : std::string_view(param.param.file))
    {
      name += std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
    }
    return name;
  });

TEST_P(ParticleFileBadFiles, ThrowsInputErrorWithTheExactMessage)
{
  const std::filesystem::path path = DATA / "bad" / GetParam().file;
  ASSERT_TRUE(std::filesystem::exists(path)) << path;
  try
  {
    loadParticleFile(path);
    FAIL() << "no exception";
  }
  catch (const InputError& e)
  {
    EXPECT_EQ(std::string(e.what()), path.string() + GetParam().message);
  }
}

TEST(ParticleFile, EveryBadFileIsInTheTable)
{
  // A new file in bad/ must get its expected message in ParticleFileBadFiles.
  std::size_t files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(DATA / "bad"))
  {
    files += entry.is_regular_file() ? 1 : 0;
  }
  EXPECT_EQ(files, 19u);
}

struct BadText
{
  const char* name;
  std::string_view text;
  const char* message; ///< after "inline.particles"
};

void PrintTo(const BadText& c, std::ostream* os)
{
  *os << c.name;
}

class ParticleFileBadText : public testing::TestWithParam<BadText>
{
};

INSTANTIATE_TEST_SUITE_P(ParticleFile,
  ParticleFileBadText,
  testing::Values(
    BadText{ "onlyBlankLines",
      " \n\t\r\n\n",
      ":1:1: error: expected a particle file ('cloudlayer-particles 1' or the CSV header "
      "'x,y,z,radius,tau,albedo'), found an empty file" },
    BadText{ "onlyAComment",
      "# a cloud\n",
      ":1:1: error: expected 'cloudlayer-particles 1' or the CSV header "
      "'x,y,z,radius,tau,albedo', found '# a cloud'" },
    BadText{ "binary",
      "\x89PNG\r\n\x1a\n\0\0"sv,
      ":1:1: error: expected 'cloudlayer-particles 1' or the CSV header "
      "'x,y,z,radius,tau,albedo', found '\\x89PNG'" },
    BadText{ "longFirstLine",
      "aaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaa\n",
      ":1:1: error: expected 'cloudlayer-particles 1' or the CSV header "
      "'x,y,z,radius,tau,albedo', found 'aaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaa...'" },
    BadText{ "csvHeaderWithSpaces",
      "x, y, z, radius, tau, albedo\n1, 2, 3, 4, 5, 0.5\n",
      ":1:1: error: expected 'cloudlayer-particles 1' or the CSV header "
      "'x,y,z,radius,tau,albedo', found 'x, y, z, radius, tau, albedo'" },
    BadText{ "magicGlued",
      "cloudlayer-particles1\n",
      ":1:1: error: expected 'cloudlayer-particles 1' or the CSV header "
      "'x,y,z,radius,tau,albedo', found 'cloudlayer-particles1'" },
    BadText{ "noVersion",
      "cloudlayer-particles\nx y z radius tau albedo\n",
      ":1:21: error: version: expected 1, found the end of the line" },
    BadText{ "extraOnMagicLine",
      "cloudlayer-particles 1 extra\n",
      ":1:24: error: expected the end of the line after 'cloudlayer-particles 1', found "
      "'extra'" },
    BadText{ "duplicateColumn",
      "cloudlayer-particles 1\nx y z radius tau albedo x\n",
      ":2:25: error: header: expected each column once, found 'x' again" },
    BadText{ "numbersForAHeader",
      "cloudlayer-particles 1\n1 2 3 4 5 0.5\n",
      ":2:1: error: header: expected a column name (x, y, z, radius, tau, albedo, r, g, b), "
      "found '1'" },
    BadText{ "upperCaseColumn",
      "cloudlayer-particles 1\nX y z radius tau albedo\n",
      ":2:1: error: header: expected a column name (x, y, z, radius, tau, albedo, r, g, b), "
      "found 'X'" },
    BadText{ "invalidUtf8InANumber",
      "cloudlayer-particles 1\nx y z radius tau albedo\n"
      "1 2 3 4\xff 0.5 0.9\n",
      ":3:7: error: radius: expected a number, found '4\\xff'" },
    BadText{ "nulByte",
      "cloudlayer-particles 1\nx y z radius tau albedo\n1 2 3 \0 0.5 0.9\n"sv,
      ":3:7: error: radius: expected a number, found '\\x00'" },
    BadText{ "controlCharacter",
      "cloudlayer-particles 1\nx y z radius tau albedo\n"
      "1 2 3 4 0.5\x1b[31m 0.9\n",
      ":3:9: error: tau: expected a number, found '0.5\\x1b[31m'" },
    BadText{ "decimalComma",
      "cloudlayer-particles 1\nx y z radius tau albedo\n"
      "1 2 3 4 0.5 0,9\xc3\xa9\n",
      ":3:15: error: expected 6 fields (x y z radius tau albedo), found 7" },
    BadText{ "utf8NotANumber",
      "cloudlayer-particles 1\nx y z radius tau albedo\n"
      "1 2 3 4 0.5 0.9\xc3\xa9\n",
      ":3:13: error: albedo: expected a number, found '0.9\xc3\xa9'" },
    BadText{ "hexFloat",
      "cloudlayer-particles 1\nx y z radius tau albedo\n0x10 2 3 4 5 0.5\n",
      ":3:1: error: x: expected a number, found '0x10'" },
    BadText{ "twoPoints",
      "cloudlayer-particles 1\nx y z radius tau albedo\n1.5.2 2 3 4 5 0.5\n",
      ":3:1: error: x: expected a number, found '1.5.2'" },
    BadText{ "plusMinus",
      "cloudlayer-particles 1\nx y z radius tau albedo\n+-1 2 3 4 5 0.5\n",
      ":3:1: error: x: expected a number, found '+-1'" },
    BadText{ "exponentOnly",
      "cloudlayer-particles 1\nx y z radius tau albedo\n1e 2 3 4 5 0.5\n",
      ":3:1: error: x: expected a number, found '1e'" },
    BadText{ "beyondFloat",
      "cloudlayer-particles 1\nx y z radius tau albedo\n1e39 2 3 4 5 0.5\n",
      ":3:1: error: x: expected a number within the range of a 32-bit float, found 1e39" },
    BadText{ "infinityWord",
      "cloudlayer-particles 1\nx y z radius tau albedo\n1 2 3 infinity 5 0.5\n",
      ":3:7: error: radius: expected a finite number, found infinity" },
    BadText{ "nanColour",
      "cloudlayer-particles 1\nx y z radius tau albedo r g b\n"
      "1 2 3 4 5 0.5 1 1 NaN\n",
      ":3:19: error: b: expected a finite number, found NaN" },
    BadText{ "negativeAlbedo",
      "cloudlayer-particles 1\nx y z radius tau albedo\n1 2 3 4 5 -0.01\n",
      ":3:11: error: albedo: expected a number in [0, 1], found -0.01" },
    BadText{ "negativeColour",
      "cloudlayer-particles 1\nx y z radius tau albedo r g b\n"
      "1 2 3 4 5 0.5 -1 1 1\n",
      ":3:15: error: r: expected a number in [0, 1], found -1" },
    BadText{ "tinyNegativeRadius",
      "cloudlayer-particles 1\nx y z radius tau albedo\n1 2 3 -1e-50 5 0.5\n",
      ":3:7: error: radius: expected a number > 0 (metres), found -1e-50" },
    BadText{ "leadingComma",
      "x,y,z,radius,tau,albedo\n,1,2,3,4,5,0.5\n",
      ":2:1: error: x: expected a number, found ','" },
    BadText{ "trailingComma",
      "x,y,z,radius,tau,albedo\n1,2,3,4,5,0.5,\n",
      ":2:15: error: expected a field after ',', found the end of the line" },
    BadText{ "doubleCommaInHeader",
      "cloudlayer-particles 1\nx,,y\n",
      ":2:3: error: expected a name, found ','" },
    BadText{ "csvTooManyFields",
      "x,y,z,radius,tau,albedo\n1,2,3,4,5,0.5,1\n",
      ":2:15: error: expected 6 fields (x y z radius tau albedo), found 7" },
    BadText{ "csvColourTooFew",
      "x,y,z,radius,tau,albedo,r,g,b\n1,2,3,4,5,0.5,1,1\n",
      ":2:18: error: expected 9 fields (x y z radius tau albedo r g b), found 8" },
    BadText{ "fieldsInFileOrder",
      "cloudlayer-particles 1\nalbedo radius x y z tau\n0.5 1 2 3\n",
      ":3:10: error: expected 6 fields (albedo radius x y z tau), found 4" },
    BadText{ "badRowAfterGoodOnes",
      "cloudlayer-particles 1\nx y z radius tau albedo\n1 2 3 4 5 0.5\n1 2 3 4 5 0.5\n"
      "1 2 3 4 5 0.5 # fine\n1 2 3 4 5 five\n",
      ":6:11: error: albedo: expected a number, found 'five'" }),
  [](const testing::TestParamInfo<BadText>& param) { return std::string(param.param.name); });

TEST_P(ParticleFileBadText, ThrowsInputErrorWithTheExactMessage)
{
  EXPECT_EQ(parseError(GetParam().text), std::string("inline.particles") + GetParam().message);
}

TEST(ParticleFile, AMissingFileCannotBeOpened)
{
  const std::filesystem::path path = DATA / "no-such-file.particles";
  try
  {
    loadParticleFile(path);
    FAIL() << "no exception";
  }
  catch (const InputError& e)
  {
    EXPECT_EQ(std::string(e.what()), "error: " + path.string() + ": cannot open particle file");
  }
  try
  {
    loadParticleFile(DATA);
    FAIL() << "no exception";
  }
  catch (const InputError& e)
  {
    EXPECT_EQ(std::string(e.what()), "error: " + DATA.string() + ": cannot open particle file");
  }
}

TEST(ParticleFile, FileNamesAreEscapedInMessages)
{
  EXPECT_EQ(parseError("", "bad\nname\xff.particles"),
    "bad\\x0aname\\xff.particles:1:1: error: expected a particle file ('cloudlayer-particles 1' "
    "or the CSV header 'x,y,z,radius,tau,albedo'), found an empty file");
}

} // namespace
