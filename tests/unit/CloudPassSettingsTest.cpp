#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "cloudlayer/CloudPassCounters.h"
#include "cloudlayer/CloudPassSettings.h"
#include "cloudlayer/Errors.h"

using namespace cloudlayer;

TEST(CloudPassSettings, DefaultsAreValidAndDocumented)
{
  const CloudPassSettings s;
  EXPECT_NO_THROW(validateCloudPassSettings(s));
  EXPECT_EQ(s.mode, CloudPassMode::Auto);
  EXPECT_EQ(s.impostorToleranceDeg, 0.125);
  EXPECT_EQ(s.switchDistanceM, 200.0);
  EXPECT_EQ(s.outOfViewFrames, 100);
  EXPECT_EQ(s.nearOffscreenScale, 0.25);
  EXPECT_EQ(s.drawModeRule().switchDistanceM, s.switchDistanceM);
  EXPECT_EQ(parseCloudPassMode("impostors"), CloudPassMode::Impostors);
  EXPECT_EQ(parseCloudPassMode("splats"), CloudPassMode::Splats);
  EXPECT_EQ(parseCloudPassMode("auto"), CloudPassMode::Auto);
  EXPECT_FALSE(parseCloudPassMode("Auto"));
}

namespace
{
std::string messageOf(const CloudPassSettings& s)
{
  try
  {
    validateCloudPassSettings(s);
  }
  catch (const InputError& e)
  {
    return e.what();
  }
  return "";
}
} // namespace

TEST(CloudPassSettings, EachBadSettingIsNamed)
{
  struct Case
  {
    void (*change)(CloudPassSettings&);
    const char* key;
  };
  const Case cases[] = {
    { [](CloudPassSettings& s) { s.impostorToleranceDeg = 0.0; }, "impostorToleranceDeg" },
    { [](CloudPassSettings& s) { s.impostorToleranceDeg = std::nan(""); }, "impostorToleranceDeg" },
    { [](CloudPassSettings& s) { s.minImpostorResolution = 24; }, "minImpostorResolution" },
    { [](CloudPassSettings& s) { s.minImpostorResolution = 2; }, "minImpostorResolution" },
    { [](CloudPassSettings& s) { s.maxImpostorResolution = 8; }, "maxImpostorResolution" },
    { [](CloudPassSettings& s) { s.maxImpostorResolution = 8192; }, "maxImpostorResolution" },
    { [](CloudPassSettings& s) { s.textureMemoryCapBytes = 1000; }, "textureMemoryCapBytes" },
    { [](CloudPassSettings& s) { s.regenerationPixelBudget = 0; }, "regenerationPixelBudget" },
    { [](CloudPassSettings& s) { s.switchDistanceM = -1.0; }, "switchDistanceM" },
    { [](CloudPassSettings& s) { s.hysteresisM = INFINITY; }, "hysteresisM" },
    { [](CloudPassSettings& s) { s.crossFadeSeconds = 11.0; }, "crossFadeSeconds" },
    { [](CloudPassSettings& s) { s.nearFadeDistanceM = -2.0; }, "nearFadeDistanceM" },
    { [](CloudPassSettings& s) { s.nearOffscreenScale = 0.3; }, "nearOffscreenScale" },
    { [](CloudPassSettings& s) { s.outOfViewFrames = 0; }, "outOfViewFrames" },
    { [](CloudPassSettings& s) { s.mode = CloudPassMode(7); }, "mode" },
    { [](CloudPassSettings& s) { s.splitToleranceM = -0.5; }, "splitToleranceM" },
    { [](CloudPassSettings& s) { s.splitToleranceM = std::nan(""); }, "splitToleranceM" },
    { [](CloudPassSettings& s) { s.impostorReplaceFadeSeconds = -0.1; }, "impostorReplaceFadeSeconds" },
    { [](CloudPassSettings& s) { s.impostorReplaceFadeSeconds = std::nan(""); }, "impostorReplaceFadeSeconds" },
  };
  for (const Case& c : cases)
  {
    CloudPassSettings s;
    c.change(s);
    const std::string m = messageOf(s);
    EXPECT_EQ(m.rfind("error: cloud pass: " + std::string(c.key) + ": expected", 0), 0u) << m;
  }
  CloudPassSettings ok;
  ok.nearOffscreenScale = 0.25;
  ok.minImpostorResolution = ok.maxImpostorResolution = 64;
  ok.textureMemoryCapBytes = 64 * 64 * 4;
  EXPECT_NO_THROW(validateCloudPassSettings(ok));
}

TEST(CloudPassCounters, FieldsCarryTheContractNamesInOrder)
{
  CloudPassCounters c;
  c.impostors_drawn = 3;
  c.shading_ms = 1.5;
  const auto f = c.fields();
  const char* names[] = { "impostors_drawn", "splat_clouds", "split_clouds",
    "impostors_regenerated", "particles_splatted", "texture_bytes", "sorts", "reshades",
    "cloud_pass_ms", "shading_ms" };
  for (std::size_t i = 0; i < f.size(); ++i)
  {
    EXPECT_EQ(f[i].first, names[i]);
  }
  EXPECT_EQ(f[0].second, 3.0);
  EXPECT_EQ(f[9].second, 1.5);
}

TEST(CloudPassSettings, SoftDepthDistanceDefaultsOffAndIsRanged)
{
  EXPECT_EQ(CloudPassSettings{}.softDepthDistanceM, 0.0);
  for (const double bad : { -1.0, 1.0e4 + 1.0, std::nan("") })
  {
    CloudPassSettings s;
    s.softDepthDistanceM = bad;
    const std::string m = messageOf(s);
    EXPECT_EQ(m.rfind("error: cloud pass: softDepthDistanceM: expected", 0), 0u) << m;
  }
  CloudPassSettings ok;
  ok.softDepthDistanceM = 100.0;
  EXPECT_NO_THROW(validateCloudPassSettings(ok));
}

TEST(CloudPassSettings, FarFieldSettingsAreValidatedAndZeroTurnsItOff)
{
  struct Case
  {
    void (*change)(CloudPassSettings&);
    const char* key;
  };
  const Case cases[] = {
    { [](CloudPassSettings& s) { s.farFieldDistanceM = 50.0; }, "farFieldDistanceM" },
    { [](CloudPassSettings& s) { s.farFieldDistanceM = -1.0; }, "farFieldDistanceM" },
    { [](CloudPassSettings& s) { s.farFieldDistanceM = std::nan(""); }, "farFieldDistanceM" },
    { [](CloudPassSettings& s) { s.farFieldDistanceM = 2.0e6; }, "farFieldDistanceM" },
    { [](CloudPassSettings& s) { s.farFieldAzimuthSectors = 0; }, "farFieldAzimuthSectors" },
    { [](CloudPassSettings& s) { s.farFieldAzimuthSectors = 361; }, "farFieldAzimuthSectors" },
    { [](CloudPassSettings& s) { s.farFieldRingRatio = 1.0; }, "farFieldRingRatio" },
  };
  for (const Case& c : cases)
  {
    CloudPassSettings s;
    c.change(s);
    const std::string m = messageOf(s);
    EXPECT_EQ(m.rfind("error: cloud pass: " + std::string(c.key) + ": expected", 0), 0u) << m;
  }
  CloudPassSettings s;
  EXPECT_EQ(s.farFieldDistanceM, DEFAULT_PASS_FAR_FIELD_DISTANCE_M);
  EXPECT_FALSE(s.farFieldSettings()); // off by default
  s.farFieldDistanceM = 8000.0;
  s.farFieldAzimuthSectors = 24;
  s.farFieldRingRatio = 2.0;
  s.impostorToleranceDeg = 0.25;
  const auto f = s.farFieldSettings();
  ASSERT_TRUE(f);
  EXPECT_EQ(f->farFieldDistanceM, 8000.0);
  EXPECT_EQ(f->azimuthSectors, 24);
  EXPECT_EQ(f->ringRatio, 2.0);
  EXPECT_EQ(f->toleranceDeg, 0.25);
  EXPECT_NO_THROW(validateFarFieldSettings(*f));
  s.farFieldDistanceM = 0.0;
  EXPECT_NO_THROW(validateCloudPassSettings(s));
  EXPECT_FALSE(s.farFieldSettings());
}
