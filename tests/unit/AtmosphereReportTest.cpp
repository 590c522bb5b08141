// Figures for the report on the atmosphere (issue #5 items 4-5): the sunlight colour table by
// sun elevation and cloud altitude, and timings. The table test asserts what the table must show
// (light never falls with altitude, never rises as the sun sinks); the timing test is a
// measurement, not a test, and is disabled: run it with
//   cloudlayer_unit_tests --gtest_filter='AtmosphereReport*' --gtest_also_run_disabled_tests
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <vector>

#include <gtest/gtest.h>

#include "cloudlayer/AerialPerspective.h"
#include "cloudlayer/CloudLight.h"
#include "cloudlayer/MultipleScatteringAmbient.h"

namespace
{
constexpr double DEG = std::numbers::pi / 180.0;

glm::dvec3 direction(double elevationDeg, double azimuthDeg)
{
  const double e = elevationDeg * DEG;
  const double a = azimuthDeg * DEG;
  return { std::cos(e) * std::sin(a), std::cos(e) * std::cos(a), std::sin(e) };
}

double median(std::vector<double> v)
{
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}
} // namespace

TEST(AtmosphereReport, SunlightColourTable)
{
  const double elevations[] = { 90.0, 30.0, 10.0, 5.0, 2.0, 0.0, -2.0, -4.0 };
  const double altitudes[] = { 0.0, 1000.0, 5000.0, 10000.0 };
  const glm::dvec3 moonDown = direction(-60.0, 0.0);
  std::printf("direct sunlight at the cloud, relative to the sun above the atmosphere (R G B)\n");
  std::printf("elev  |        0 km          |        1 km          |        5 km          |"
              "       10 km\n");
  std::vector<glm::dvec3> previousRow(4, glm::dvec3(1.0));
  for (double e : elevations)
  {
    std::printf("%5.0f ", e);
    glm::dvec3 lower(0.0);
    for (std::size_t k = 0; k < 4; ++k)
    {
      const cloudlayer::CloudLight light =
        cloudlayer::lightForCloud(direction(e, 0.0), moonDown, 0.0, altitudes[k]);
      std::printf("| %.3g %.3g %.3g ", light.direct.x, light.direct.y, light.direct.z);
      for (int c = 0; c < 3; ++c)
      {
        EXPECT_GE(light.direct[c], lower[c]) << e << " " << altitudes[k];
        EXPECT_LE(light.direct[c], previousRow[k][c]) << e << " " << altitudes[k];
      }
      lower = light.direct;
      previousRow[k] = light.direct;
    }
    std::printf("\n");
  }
  const cloudlayer::CloudLight noon =
    cloudlayer::lightForCloud({ 0.0, 0.0, 1.0 }, moonDown, 0.0, 0.0);
  const glm::dvec3 ratio = noon.sky.fromAbove / noon.direct;
  std::printf("noon (sun at zenith), sea level: sky from above / direct = %.3f %.3f %.3f\n",
    ratio.x,
    ratio.y,
    ratio.z);
  EXPECT_GT(ratio.y, 0.05);
}

TEST(AtmosphereReport, DISABLED_Timings)
{
  const cloudlayer::SkyModel& sky = cloudlayer::SkyModel::earth();
  const int calls = 4000;
  std::vector<double> skyUs;
  std::vector<double> lightUs;
  std::vector<double> aerialUs;
  std::vector<double> octaveUs;
  double sink = 0.0;
  for (int run = 0; run < 7; ++run)
  {
    auto t0 = std::chrono::steady_clock::now();
    for (int i = 0; i < calls; ++i)
      sink +=
        sky.skyRadiance(direction(-10.0 + 100.0 * i / calls, 7.0 * i), direction(20.0, 0.0), 1000.0)
          .y;
    auto t1 = std::chrono::steady_clock::now();
    for (int i = 0; i < calls; ++i)
      sink += cloudlayer::lightForCloud(
        direction(-5.0 + 30.0 * i / calls, 0.0), direction(30.0, 180.0), 0.7, 1000.0 + i)
                .direct.x;
    auto t2 = std::chrono::steady_clock::now();
    for (int i = 0; i < calls; ++i)
      sink += cloudlayer::aerialPerspective(
        1000.0 + 20.0 * i, direction(2.0, 7.0 * i), direction(20.0, 0.0), 1000.0, sky)
                .inScattered.y;
    auto t3 = std::chrono::steady_clock::now();
    for (int i = 0; i < calls; ++i)
      sink += cloudlayer::higherOrderScatteringSource(
        0.01 * i, 0.3, 0.99, cloudlayer::PhaseFunction::cloudDroplets());
    auto t4 = std::chrono::steady_clock::now();
    const auto us = [&](auto a, auto b)
    { return std::chrono::duration<double, std::micro>(b - a).count() / calls; };
    skyUs.push_back(us(t0, t1));
    lightUs.push_back(us(t1, t2));
    aerialUs.push_back(us(t2, t3));
    octaveUs.push_back(us(t3, t4));
  }
  std::printf("median of 7 runs of %d calls (us per call): skyRadiance %.2f, lightForCloud %.3f, "
              "aerialPerspective %.2f, higherOrderScatteringSource %.3f (sink %g)\n",
    calls,
    median(skyUs),
    median(lightUs),
    median(aerialUs),
    median(octaveUs),
    sink);
}
