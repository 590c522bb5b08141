// Unit tests of cloudlayer/ImageMetrics.h: psnrDb, relRmse, compareImages, nonBackgroundFraction.
// Reference values were computed by hand and checked with plain python3 (math.log10, math.sqrt).
#include "cloudlayer/ImageMetrics.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

namespace
{

using cloudlayer::ImageView8;
using cloudlayer::ImageViewF;
using Bytes = std::vector<std::uint8_t>;
using Floats = std::vector<float>;

constexpr float NaNf = std::numeric_limits<float>::quiet_NaN();
constexpr float INFf = std::numeric_limits<float>::infinity();

// Tolerance for reference values given to 14+ significant digits.
constexpr double REL_TOL = 1e-12;

ImageView8 view(const Bytes& pixels, int width, int height, int channels)
{
  return ImageView8{ pixels, width, height, channels };
}

ImageViewF view(const Floats& pixels, int width, int height, int channels)
{
  return ImageViewF{ pixels, width, height, channels };
}

// ---- psnrDb ---------------------------------------------------------------------------------------

struct PsnrCase
{
  const char* name;
  Bytes image;
  Bytes reference;
  int width, height, channels;
  double expectedDb; // 10 log10(255^2 / MSE), capped at 100
};

void PrintTo(const PsnrCase& c, std::ostream* os)
{
  *os << c.name;
}

class PsnrTable : public testing::TestWithParam<PsnrCase>
{
};

TEST_P(PsnrTable, MatchesReference)
{
  const PsnrCase& c = GetParam();
  const double db = cloudlayer::psnrDb(view(c.image, c.width, c.height, c.channels),
    view(c.reference, c.width, c.height, c.channels));
  EXPECT_NEAR(db, c.expectedDb, REL_TOL * std::abs(c.expectedDb) + 1e-12);
}

TEST_P(PsnrTable, IsSymmetric)
{
  const PsnrCase& c = GetParam();
  EXPECT_EQ(cloudlayer::psnrDb(view(c.image, c.width, c.height, c.channels), view(c.reference, c.width, c.height, c.channels)),
    cloudlayer::psnrDb(view(c.reference, c.width, c.height, c.channels), view(c.image, c.width, c.height, c.channels)));
}

const PsnrCase PSNR_CASES[] = {
  // MSE = 255^2: exactly 0 dB.
  { "BlackVsWhite1x1", { 0 }, { 255 }, 1, 1, 1, 0.0 },
  // MSE = (1 + 4 + 9) / 3 = 14/3: 10 log10(65025 * 3 / 14) = 41.440735799093346.
  { "OnePixelRgb", { 10, 20, 30 }, { 11, 22, 33 }, 1, 1, 3, 41.440735799093346 },
  // Off by one everywhere: MSE = 1, 10 log10(65025) = 48.1308036086791.
  { "OffByOne2x2Rgb", Bytes(12, 0), Bytes(12, 1), 2, 2, 3, 48.1308036086791 },
  // Off by 16 everywhere: MSE = 256, 10 log10(65025 / 256) = 24.04840395556061.
  { "OffBy16_2x2Rgb", Bytes(12, 100), Bytes(12, 116), 2, 2, 3, 24.04840395556061 },
  // One channel of four off by 10: MSE = 100 / 4 = 25, 10 log10(2601) = 34.15140352195873.
  { "OneChannelOff2x2Gray", { 100, 100, 100, 100 }, { 100, 100, 100, 110 }, 2, 2, 1, 34.15140352195873 },
  // Squared differences sum to 288 over 12 samples: MSE = 24, 10 log10(65025 / 24) = 34.328691191563045.
  { "Mixed2x2Rgb", { 0, 50, 100, 150, 200, 250, 10, 20, 30, 40, 50, 60 },
    { 3, 47, 104, 150, 190, 255, 10, 25, 30, 30, 50, 62 }, 2, 2, 3, 34.328691191563045 },
  // Same mixed samples read as a 3x1 RGBA image: the metric is over all channels, layout-blind.
  { "Mixed3x1Rgba", { 0, 50, 100, 150, 200, 250, 10, 20, 30, 40, 50, 60 },
    { 3, 47, 104, 150, 190, 255, 10, 25, 30, 30, 50, 62 }, 3, 1, 4, 34.328691191563045 },
  // Identical images: exactly the cap.
  { "Identical", { 1, 2, 3, 4, 5, 6 }, { 1, 2, 3, 4, 5, 6 }, 2, 1, 3, 100.0 },
  { "IdenticalBlack", Bytes(3, 0), Bytes(3, 0), 1, 1, 3, 100.0 },
  // 300x300 gray, one sample off by 1: MSE = 1/90000, 10 log10(65025 * 90000) = 97.67322870307237
  // (below the cap: returned as is).
  { "OneLevelIn90000", Bytes(90000, 7), [] { Bytes b(90000, 7); b[12345] = 8; return b; }(), 300, 300, 1,
    97.67322870307237 },
  // 400x400 gray, one sample off by 1: 10 log10(65025 * 160000) = 100.17200343523837, capped to 100.
  { "OneLevelIn160000IsCapped", Bytes(160000, 7), [] { Bytes b(160000, 7); b[0] = 6; return b; }(), 400, 400, 1,
    100.0 },
};

std::string psnrCaseName(const testing::TestParamInfo<PsnrCase>& info)
{
  return info.param.name;
}

INSTANTIATE_TEST_SUITE_P(Reference, PsnrTable, testing::ValuesIn(PSNR_CASES), psnrCaseName);

TEST(PsnrDb, IdenticalIsExactlyTheCap)
{
  const Bytes a = { 9, 8, 7, 6 };
  EXPECT_EQ(cloudlayer::psnrDb(view(a, 2, 2, 1), view(a, 2, 2, 1)), cloudlayer::PSNR_CAP_DB);
  EXPECT_EQ(cloudlayer::PSNR_CAP_DB, 100.0);
}

TEST(PsnrDb, NeverAboveTheCap)
{
  // Sizes from 1 to 1000 samples with a single one-level difference: min(100, 10 log10(65025 n)).
  for (int n = 1; n <= 1000; n += 37)
  {
    Bytes a(std::size_t(n), 128);
    Bytes b = a;
    b[std::size_t(n) / 2] = 129;
    const double db = cloudlayer::psnrDb(view(a, n, 1, 1), view(b, n, 1, 1));
    const double expected = std::min(100.0, 10.0 * std::log10(65025.0 * n));
    EXPECT_NEAR(db, expected, 1e-10) << "n = " << n;
    EXPECT_LE(db, 100.0);
  }
}

TEST(PsnrDb, LargerDifferenceGivesLowerPsnr)
{
  const Bytes ref(48, 100);
  double previous = 100.0;
  for (int d = 1; d <= 155; d += 11)
  {
    const Bytes img(48, std::uint8_t(100 + d));
    const double db = cloudlayer::psnrDb(view(img, 4, 4, 3), view(ref, 4, 4, 3));
    EXPECT_LT(db, previous) << "difference " << d;
    previous = db;
  }
}

TEST(PsnrDb, ExtraBufferBytesAreIgnored)
{
  // A 1x1 RGB view over 6 bytes: only the first 3 count. MSE = 1 -> 48.1308036086791 dB.
  const Bytes a = { 0, 0, 0, 255, 255, 255 };
  const Bytes b = { 1, 1, 1, 0, 0, 0 };
  EXPECT_NEAR(cloudlayer::psnrDb(view(a, 1, 1, 3), view(b, 1, 1, 3)), 48.1308036086791, 1e-12);
}

// ---- invalid views: shared by psnrDb, relRmse and compareImages ---------------------------------

struct BadViewCase
{
  const char* name;
  int w1, h1, c1;
  std::size_t n1; // buffer size of the image
  int w2, h2, c2;
  std::size_t n2; // buffer size of the reference
};

void PrintTo(const BadViewCase& c, std::ostream* os)
{
  *os << c.name;
}

class InvalidViewsTable : public testing::TestWithParam<BadViewCase>
{
};

TEST_P(InvalidViewsTable, AllComparisonsThrowInvalidArgument)
{
  const BadViewCase& c = GetParam();
  const Bytes b1(c.n1, 0);
  const Bytes b2(c.n2, 0);
  const Floats f1(c.n1, 0.0f);
  const Floats f2(c.n2, 0.0f);
  EXPECT_THROW(cloudlayer::psnrDb(view(b1, c.w1, c.h1, c.c1), view(b2, c.w2, c.h2, c.c2)), std::invalid_argument);
  EXPECT_THROW(cloudlayer::compareImages(view(b1, c.w1, c.h1, c.c1), view(b2, c.w2, c.h2, c.c2)), std::invalid_argument);
  EXPECT_THROW(cloudlayer::relRmse(view(f1, c.w1, c.h1, c.c1), view(f2, c.w2, c.h2, c.c2)), std::invalid_argument);
  // And with the arguments swapped.
  EXPECT_THROW(cloudlayer::psnrDb(view(b2, c.w2, c.h2, c.c2), view(b1, c.w1, c.h1, c.c1)), std::invalid_argument);
  EXPECT_THROW(cloudlayer::compareImages(view(b2, c.w2, c.h2, c.c2), view(b1, c.w1, c.h1, c.c1)), std::invalid_argument);
  EXPECT_THROW(cloudlayer::relRmse(view(f2, c.w2, c.h2, c.c2), view(f1, c.w1, c.h1, c.c1)), std::invalid_argument);
}

const BadViewCase BAD_VIEW_CASES[] = {
  { "WidthDiffers", 2, 2, 3, 12, 3, 2, 3, 18 },
  { "HeightDiffers", 2, 2, 3, 12, 2, 3, 3, 18 },
  { "ChannelsDiffer", 2, 2, 3, 12, 2, 2, 4, 16 },
  { "TransposedSameSampleCount", 2, 3, 1, 6, 3, 2, 1, 6 },
  { "SameBufferDifferentShape", 4, 1, 3, 12, 1, 4, 3, 12 },
  { "BothZeroWidth", 0, 4, 3, 0, 0, 4, 3, 0 },
  { "BothZeroHeight", 4, 0, 3, 0, 4, 0, 3, 0 },
  { "BothZeroChannels", 2, 2, 0, 0, 2, 2, 0, 0 },
  { "BothNegativeWidth", -2, 2, 3, 12, -2, 2, 3, 12 },
  { "BothNegativeHeightAndChannels", 2, -2, -3, 12, 2, -2, -3, 12 },
  { "EmptyBuffersForDeclaredSize", 2, 2, 3, 0, 2, 2, 3, 0 },
  { "ImageBufferOneShort", 2, 2, 3, 11, 2, 2, 3, 12 },
  { "ReferenceBufferOneShort", 2, 2, 3, 12, 2, 2, 3, 11 },
  { "DefaultConstructedViews", 0, 0, 3, 0, 0, 0, 3, 0 },
};

std::string badViewCaseName(const testing::TestParamInfo<BadViewCase>& info)
{
  return info.param.name;
}

INSTANTIATE_TEST_SUITE_P(Reference, InvalidViewsTable, testing::ValuesIn(BAD_VIEW_CASES), badViewCaseName);

TEST(InvalidViews, DefaultConstructedViewsThrow)
{
  EXPECT_THROW(cloudlayer::psnrDb(ImageView8{}, ImageView8{}), std::invalid_argument);
  EXPECT_THROW(cloudlayer::compareImages(ImageView8{}, ImageView8{}), std::invalid_argument);
  EXPECT_THROW(cloudlayer::relRmse(ImageViewF{}, ImageViewF{}), std::invalid_argument);
}

TEST(InvalidViews, MismatchMessageNamesFunctionAndBothSizes)
{
  const Bytes a(12, 0);
  const Bytes b(18, 0);
  try
  {
    cloudlayer::psnrDb(view(a, 2, 2, 3), view(b, 3, 2, 3));
    FAIL() << "expected std::invalid_argument";
  }
  catch (const std::invalid_argument& e)
  {
    const std::string message = e.what();
    EXPECT_NE(message.find("psnrDb"), std::string::npos) << message;
    EXPECT_NE(message.find("2x2x3"), std::string::npos) << message;
    EXPECT_NE(message.find("3x2x3"), std::string::npos) << message;
  }
}

// ---- relRmse ------------------------------------------------------------------------------------

struct RelRmseCase
{
  const char* name;
  Floats image;
  Floats reference;
  int width, height, channels;
  double expected; // sqrt(sum((x - ref)^2) / sum(ref^2))
};

void PrintTo(const RelRmseCase& c, std::ostream* os)
{
  *os << c.name;
}

class RelRmseTable : public testing::TestWithParam<RelRmseCase>
{
};

TEST_P(RelRmseTable, MatchesReference)
{
  const RelRmseCase& c = GetParam();
  const double value = cloudlayer::relRmse(view(c.image, c.width, c.height, c.channels),
    view(c.reference, c.width, c.height, c.channels));
  if (std::isinf(c.expected))
  {
    EXPECT_EQ(value, c.expected);
  }
  else
  {
    EXPECT_NEAR(value, c.expected, REL_TOL * std::abs(c.expected) + 1e-15);
  }
}

const RelRmseCase REL_RMSE_CASES[] = {
  { "Identical", { 0.5f, 1.5f, 2.0f }, { 0.5f, 1.5f, 2.0f }, 1, 1, 3, 0.0 },
  // Twice the reference everywhere: sqrt(4 * 1 / 4) = 1.
  { "DoubleTheReference", { 2, 2, 2, 2 }, { 1, 1, 1, 1 }, 2, 2, 1, 1.0 },
  // Black against (3, 4): sqrt(25 / 25) = 1.
  { "BlackImage", { 0, 0 }, { 3, 4 }, 2, 1, 1, 1.0 },
  // One channel off by one: sqrt(1 / (1 + 4 + 9)) = sqrt(1/14) = 0.2672612419124244.
  { "OneChannelOff", { 1, 2, 4 }, { 1, 2, 3 }, 1, 1, 3, 0.2672612419124244 },
  // Swapped roles: sqrt(1 / (1 + 4 + 16)) = sqrt(1/21) = 0.21821789023599236 (not symmetric).
  { "OneChannelOffSwapped", { 1, 2, 3 }, { 1, 2, 4 }, 1, 1, 3, 0.21821789023599236 },
  // sum diff^2 = 0.375, sum ref^2 = 4.375: sqrt(3/35) = 0.29277002188455997.
  { "Mixed2x1Rgb", { 0.5f, 0.25f, 1.0f, 0.0f, 2.0f, 0.75f }, { 0.5f, 0.5f, 1.0f, 0.25f, 1.5f, 0.75f }, 2, 1, 3,
    0.29277002188455997 },
  // Negative values are squared like any other: sum diff^2 = 8, sum ref^2 = 2 -> 2.
  { "SignFlipped", { 1, -1 }, { -1, 1 }, 1, 1, 2, 2.0 },
  // All-zero reference: 0 when the image is all zero too, else +infinity.
  { "ZeroReferenceZeroImage", { 0, 0, 0 }, { 0, 0, 0 }, 1, 1, 3, 0.0 },
  { "ZeroReferenceNegativeZeroImage", { -0.0f, 0, 0 }, { 0, -0.0f, 0 }, 1, 1, 3, 0.0 },
  { "ZeroReferenceNonZeroImage", { 0, 1e-3f, 0 }, { 0, 0, 0 }, 1, 1, 3, std::numeric_limits<double>::infinity() },
  // HDR radiance far beyond 1: sqrt(1e6^2 / (3 * 1e6^2)) = sqrt(1/3) = 0.5773502691896257.
  { "HdrValues", { 2e6f, 1e6f, 1e6f }, { 1e6f, 1e6f, 1e6f }, 1, 1, 3, 0.5773502691896257 },
};

std::string relRmseCaseName(const testing::TestParamInfo<RelRmseCase>& info)
{
  return info.param.name;
}

INSTANTIATE_TEST_SUITE_P(Reference, RelRmseTable, testing::ValuesIn(REL_RMSE_CASES), relRmseCaseName);

TEST(RelRmse, ScaleInvariant)
{
  // Scaling both images by a power of two changes nothing (exactly, in binary floating point).
  const Floats x = { 0.1f, 0.7f, 0.3f, 1.9f, 0.0f, 2.5f };
  const Floats r = { 0.2f, 0.6f, 0.3f, 2.0f, 0.1f, 2.4f };
  const double base = cloudlayer::relRmse(view(x, 2, 1, 3), view(r, 2, 1, 3));
  for (float scale : { 0.25f, 8.0f, 1024.0f })
  {
    Floats xs = x;
    Floats rs = r;
    for (float& v : xs) v *= scale;
    for (float& v : rs) v *= scale;
    EXPECT_NEAR(cloudlayer::relRmse(view(xs, 2, 1, 3), view(rs, 2, 1, 3)), base, 1e-15) << "scale " << scale;
  }
}

TEST(RelRmse, ExtraBufferValuesAreIgnored)
{
  const Floats x = { 2, 2, NaNf };
  const Floats r = { 1, 1, 5 };
  EXPECT_DOUBLE_EQ(cloudlayer::relRmse(view(x, 2, 1, 1), view(r, 2, 1, 1)), 1.0);
}

TEST(RelRmse, NonFiniteInputNeverLooksLikeAPass)
{
  // A NaN or infinite sample must not produce a finite error that a threshold could accept.
  const Floats ref = { 1, 2, 3 };
  const Floats zero = { 0, 0, 0 };
  const Floats cases[] = { { NaNf, 2, 3 }, { 1, 2, INFf }, { 1, -INFf, 3 } };
  for (const Floats& img : cases)
  {
    EXPECT_FALSE(std::isfinite(cloudlayer::relRmse(view(img, 3, 1, 1), view(ref, 3, 1, 1))));
    EXPECT_FALSE(std::isfinite(cloudlayer::relRmse(view(img, 3, 1, 1), view(zero, 3, 1, 1))));
  }
  const Floats nanRef = { 1, NaNf, 3 };
  EXPECT_FALSE(std::isfinite(cloudlayer::relRmse(view(ref, 3, 1, 1), view(nanRef, 3, 1, 1))));
  EXPECT_FALSE(std::isfinite(cloudlayer::relRmse(view(nanRef, 3, 1, 1), view(nanRef, 3, 1, 1))));
}

// ---- compareImages ------------------------------------------------------------------------------

struct CompareCase
{
  const char* name;
  Bytes image;
  Bytes reference;
  int width, height, channels;
  int threshold;
  int maxAbs;
  double meanAbs;
  double fractionOver;
};

void PrintTo(const CompareCase& c, std::ostream* os)
{
  *os << c.name;
}

class CompareImagesTable : public testing::TestWithParam<CompareCase>
{
};

TEST_P(CompareImagesTable, MatchesReference)
{
  const CompareCase& c = GetParam();
  const cloudlayer::ImageDifference d = cloudlayer::compareImages(
    view(c.image, c.width, c.height, c.channels), view(c.reference, c.width, c.height, c.channels), c.threshold);
  EXPECT_EQ(d.maxAbs, c.maxAbs);
  EXPECT_NEAR(d.meanAbs, c.meanAbs, 1e-12);
  EXPECT_NEAR(d.fractionOver, c.fractionOver, 1e-12);
}

TEST_P(CompareImagesTable, IsSymmetric)
{
  const CompareCase& c = GetParam();
  const auto ab = cloudlayer::compareImages(
    view(c.image, c.width, c.height, c.channels), view(c.reference, c.width, c.height, c.channels), c.threshold);
  const auto ba = cloudlayer::compareImages(
    view(c.reference, c.width, c.height, c.channels), view(c.image, c.width, c.height, c.channels), c.threshold);
  EXPECT_EQ(ab.maxAbs, ba.maxAbs);
  EXPECT_EQ(ab.meanAbs, ba.meanAbs);
  EXPECT_EQ(ab.fractionOver, ba.fractionOver);
}

const Bytes MIXED_A = { 0, 50, 100, 150, 200, 250, 10, 20, 30, 40, 50, 60 };
const Bytes MIXED_B = { 3, 47, 104, 150, 190, 255, 10, 25, 30, 30, 50, 62 };
// |A - B| = 3 3 4 0 10 5 0 5 0 10 0 2: max 10, sum 42, mean 3.5.

const CompareCase COMPARE_CASES[] = {
  { "Identical", { 1, 2, 3 }, { 1, 2, 3 }, 1, 1, 3, 0, 0, 0.0, 0.0 },
  // Differences 255 0 10 5: max 255, mean 270/4 = 67.5; over 5: 255 and 10 -> 2/4.
  { "Extremes", { 0, 0, 0, 0 }, { 255, 0, 10, 5 }, 2, 2, 1, 5, 255, 67.5, 0.5 },
  // Threshold 0 (the default value): the fraction of channels that differ at all, 8/12.
  { "MixedThreshold0", MIXED_A, MIXED_B, 2, 2, 3, 0, 10, 3.5, 8.0 / 12.0 },
  // Over 4 (strictly): 10, 5, 5, 10 -> 4/12; a difference equal to the threshold (4) is not over.
  { "MixedThreshold4", MIXED_A, MIXED_B, 2, 2, 3, 4, 10, 3.5, 4.0 / 12.0 },
  { "MixedThreshold9", MIXED_A, MIXED_B, 2, 2, 3, 9, 10, 3.5, 2.0 / 12.0 },
  { "MixedThreshold10", MIXED_A, MIXED_B, 2, 2, 3, 10, 10, 3.5, 0.0 },
  // A negative threshold counts every channel, even equal ones.
  { "NegativeThreshold", MIXED_A, MIXED_B, 2, 2, 3, -1, 10, 3.5, 1.0 },
  { "Threshold255", { 0 }, { 255 }, 1, 1, 1, 255, 255, 255.0, 0.0 },
  { "Threshold254", { 0 }, { 255 }, 1, 1, 1, 254, 255, 255.0, 1.0 },
  // Per channel, not per pixel: one channel of one RGBA pixel of two differs by 8.
  { "PerChannelRgba", { 9, 9, 9, 9, 9, 9, 9, 9 }, { 9, 9, 9, 9, 9, 9, 1, 9 }, 2, 1, 4, 0, 8, 1.0, 1.0 / 8.0 },
};

std::string compareCaseName(const testing::TestParamInfo<CompareCase>& info)
{
  return info.param.name;
}

INSTANTIATE_TEST_SUITE_P(Reference, CompareImagesTable, testing::ValuesIn(COMPARE_CASES), compareCaseName);

TEST(CompareImages, DefaultThresholdIsZero)
{
  const auto d = cloudlayer::compareImages(view(MIXED_A, 2, 2, 3), view(MIXED_B, 2, 2, 3));
  EXPECT_NEAR(d.fractionOver, 8.0 / 12.0, 1e-12);
}

TEST(CompareImages, ExtraBufferBytesAreIgnored)
{
  const Bytes a = { 5, 5, 0 };
  const Bytes b = { 5, 7, 255 };
  const auto d = cloudlayer::compareImages(view(a, 2, 1, 1), view(b, 2, 1, 1));
  EXPECT_EQ(d.maxAbs, 2);
  EXPECT_DOUBLE_EQ(d.meanAbs, 1.0);
  EXPECT_DOUBLE_EQ(d.fractionOver, 0.5);
}

// ---- nonBackgroundFraction ----------------------------------------------------------------------

struct BackgroundCase
{
  const char* name;
  Bytes image;
  int width, height, channels;
  std::uint8_t background[3];
  int tolerance;
  double expected;
};

void PrintTo(const BackgroundCase& c, std::ostream* os)
{
  *os << c.name;
}

class NonBackgroundFractionTable : public testing::TestWithParam<BackgroundCase>
{
};

TEST_P(NonBackgroundFractionTable, MatchesReference)
{
  const BackgroundCase& c = GetParam();
  EXPECT_NEAR(cloudlayer::nonBackgroundFraction(view(c.image, c.width, c.height, c.channels), c.background, c.tolerance),
    c.expected, 1e-12);
}

// A 2x2 RGB sky (135, 206, 235) with one pixel changed, for the tolerance cases.
Bytes skyWith(std::size_t index, std::uint8_t value)
{
  Bytes b = { 135, 206, 235, 135, 206, 235, 135, 206, 235, 135, 206, 235 };
  b[index] = value;
  return b;
}

const BackgroundCase BACKGROUND_CASES[] = {
  { "AllBackground", skyWith(0, 135), 2, 2, 3, { 135, 206, 235 }, 0, 0.0 },
  // Blue of the last pixel off by 3: counted when the tolerance is below 3, not at 3.
  { "BlueOffBy3Tolerance2", skyWith(11, 238), 2, 2, 3, { 135, 206, 235 }, 2, 0.25 },
  { "BlueOffBy3Tolerance3", skyWith(11, 238), 2, 2, 3, { 135, 206, 235 }, 3, 0.0 },
  { "RedOffBy3Below", skyWith(0, 132), 2, 2, 3, { 135, 206, 235 }, 2, 0.25 },
  // A pixel that differs in every channel counts once.
  { "AllChannelsOfOnePixel", { 0, 0, 0, 135, 206, 235, 135, 206, 235, 135, 206, 235 }, 2, 2, 3, { 135, 206, 235 }, 0, 0.25 },
  { "EveryPixelDiffers", Bytes(12, 0), 2, 2, 3, { 255, 255, 255 }, 10, 1.0 },
  { "WhiteBackgroundBlackPixel", { 255, 255, 255, 0, 0, 0 }, 2, 1, 3, { 255, 255, 255 }, 254, 0.5 },
  { "ToleranceCoversEverything", { 255, 255, 255, 0, 0, 0 }, 2, 1, 3, { 255, 255, 255 }, 255, 0.0 },
  // A negative tolerance counts every pixel, background included.
  { "NegativeTolerance", skyWith(0, 135), 2, 2, 3, { 135, 206, 235 }, -1, 1.0 },
  // RGBA: the pixel stride is 4 and alpha is never read.
  { "RgbaAlphaIgnored", { 10, 20, 30, 0, 10, 20, 30, 255, 10, 20, 31, 128 }, 3, 1, 4, { 10, 20, 30 }, 0, 1.0 / 3.0 },
  // Five channels: only the first three of each pixel count.
  { "FiveChannelsStride", { 1, 2, 3, 99, 99, 1, 2, 3, 0, 0, 9, 2, 3, 7, 7, 1, 2, 3, 255, 255 }, 2, 2, 5, { 1, 2, 3 }, 0,
    0.25 },
  // 3x3 single cloud pixel in the middle: 1/9.
  { "OneOfNine", [] { Bytes b(27, 40); b[12] = b[13] = b[14] = 250; return b; }(), 3, 3, 3, { 40, 40, 40 }, 5,
    1.0 / 9.0 },
};

std::string backgroundCaseName(const testing::TestParamInfo<BackgroundCase>& info)
{
  return info.param.name;
}

INSTANTIATE_TEST_SUITE_P(Reference, NonBackgroundFractionTable, testing::ValuesIn(BACKGROUND_CASES), backgroundCaseName);

TEST(NonBackgroundFraction, InvalidViewsThrow)
{
  const std::uint8_t bg[3] = { 0, 0, 0 };
  const Bytes buffer(64, 0);
  EXPECT_THROW(cloudlayer::nonBackgroundFraction(ImageView8{}, bg, 0), std::invalid_argument);
  EXPECT_THROW(cloudlayer::nonBackgroundFraction(view(buffer, 0, 2, 3), bg, 0), std::invalid_argument);
  EXPECT_THROW(cloudlayer::nonBackgroundFraction(view(buffer, 2, 0, 3), bg, 0), std::invalid_argument);
  EXPECT_THROW(cloudlayer::nonBackgroundFraction(view(buffer, -2, -2, 3), bg, 0), std::invalid_argument);
  EXPECT_THROW(cloudlayer::nonBackgroundFraction(view(buffer, 2, 2, 1), bg, 0), std::invalid_argument);
  EXPECT_THROW(cloudlayer::nonBackgroundFraction(view(buffer, 2, 2, 2), bg, 0), std::invalid_argument);
  const Bytes shortBuffer(11, 0);
  EXPECT_THROW(cloudlayer::nonBackgroundFraction(view(shortBuffer, 2, 2, 3), bg, 0), std::invalid_argument);
  const Bytes emptyBuffer;
  EXPECT_THROW(cloudlayer::nonBackgroundFraction(view(emptyBuffer, 1, 1, 3), bg, 0), std::invalid_argument);
}

} // namespace
