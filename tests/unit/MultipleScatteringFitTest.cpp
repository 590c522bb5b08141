// The fit of the multiple-scattering octaves (EyeScattering.h, MultipleScatteringAmbient.h)
// against the Monte Carlo reference: a measurement driver, disabled by default (it needs Monte
// Carlo images, minutes each to render). Render them with
//
//   for v in front:180 side:90 back:0; do sim_demo shade --type cumulus_humilis --seed 1
//     --size 48 --sun-elev 20 --sun-az ${v#*:} --spp 1024 --out DIR/${v%:*}; done
//
// (one line each), then run
//
//   CLOUDLAYER_OCTAVE_FIT_DIR=DIR cloudlayer_unit_tests
//     --gtest_also_run_disabled_tests --gtest_filter='*OctaveFit*'
//
// It rebuilds the same cloud, camera (shade's framing view) and sun, renders splats_cpu with and
// without the octaves over a coarse grid of (A, B, C, N), prints rel_rmse against each view's
// montecarlo.pfm, the best fit over all views and, for each view, the fit on the other two
// tested on it (leave one out), the same per OctaveBound, and the spellings listed in
// CLOUDLAYER_OCTAVE_FIT_ALSO (comma separated: test another seed's fit). CLOUDLAYER_OCTAVE_FIT_TYPE / _SEED / _ELEV override the cloud
// type (default cumulus_humilis), seed (1) and sun elevation (20 degrees).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "cloudlayer/CloudBuilder.h"
#include "cloudlayer/CloudType.h"
#include "cloudlayer/EyeScattering.h"
#include "cloudlayer/ForwardScattering.h"
#include "cloudlayer/ImageMetrics.h"
#include "cloudlayer/MultipleScatteringAmbient.h"
#include "cloudlayer/PfmFile.h"
#include "cloudlayer/SplatImage.h"

namespace
{
namespace fs = std::filesystem;
using namespace cloudlayer;

struct View
{
  std::string name;
  double azimuthDeg;
  LinearImage monteCarlo;
  PinholeCamera camera;
  glm::dvec3 toSun;
  std::vector<glm::vec3> incident;
};

std::string envOr(const char* name, const char* fallback)
{
  const char* v = std::getenv(name);
  return v ? std::string(v) : std::string(fallback);
}

LinearImage render(const Particles& particles, const View& v,
  const std::optional<MultipleScatteringOctaves>& octaves)
{
  EyeScatteringSettings s;
  s.phase = PhaseFunction::cloudDroplets();
  s.multipleScattering = octaves;
  const auto colours = computeEyeScattering(particles, v.incident, v.toSun, v.camera.eye, s);
  return compositeSplats(particles, colours, v.camera);
}

double msSince(std::chrono::steady_clock::time_point start)
{
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}
} // namespace

TEST(MultipleScatteringFit, DISABLED_OctaveFitAgainstMonteCarlo)
{
  const char* dir = std::getenv("CLOUDLAYER_OCTAVE_FIT_DIR");
  if (!dir)
  {
    GTEST_SKIP() << "set CLOUDLAYER_OCTAVE_FIT_DIR (see the file's header)";
  }
  CloudBuildOptions options;
  const auto type = parseCloudType(envOr("CLOUDLAYER_OCTAVE_FIT_TYPE", "cumulus_humilis"));
  ASSERT_TRUE(type.has_value());
  options.type = *type;
  options.seed = std::stoull(envOr("CLOUDLAYER_OCTAVE_FIT_SEED", "1"));
  const Particles particles = buildCloud(options);
  const double elev = std::stod(envOr("CLOUDLAYER_OCTAVE_FIT_ELEV", "20")) * M_PI / 180.0;

  std::vector<View> views{ { "front", 180.0, {}, {}, {}, {} }, { "side", 90.0, {}, {}, {}, {} },
    { "back", 0.0, {}, {}, {}, {} } };
  double pass1Ms = 0.0;
  for (View& v : views)
  {
    v.monteCarlo = readPfm(fs::path(dir) / v.name / "montecarlo.pfm");
    const double az = v.azimuthDeg * M_PI / 180.0;
    v.toSun = { std::sin(az) * std::cos(elev), std::cos(az) * std::cos(elev), std::sin(elev) };
    // As sim_demo shade frames it (default --fov 40, square image).
    v.camera = framingCamera(
      fitBounds(particles), { 0.0, -1.0, 0.15 }, 40.0, v.monteCarlo.width, v.monteCarlo.height);
    ForwardScatteringSettings fs;
    fs.phase = PhaseFunction::cloudDroplets();
    const auto start = std::chrono::steady_clock::now();
    v.incident = computeForwardScattering(particles, v.toSun, fs).incident;
    pass1Ms += msSince(start) / double(views.size());
  }

  // Timing of the eye pass alone, bare and with the default octaves (median of 9).
  const auto eyeMs = [&](const std::optional<MultipleScatteringOctaves>& o) {
    std::vector<double> t;
    for (int i = 0; i < 9; ++i)
    {
      EyeScatteringSettings s;
      s.phase = PhaseFunction::cloudDroplets();
      s.multipleScattering = o;
      const auto start = std::chrono::steady_clock::now();
      const auto c = computeEyeScattering(particles, views[0].incident, views[0].toSun, views[0].camera.eye, s);
      t.push_back(msSince(start));
      EXPECT_EQ(c.size(), particles.size());
    }
    std::sort(t.begin(), t.end());
    return t[t.size() / 2];
  };
  const double bareEyeMs = eyeMs(std::nullopt);
  const double octaveEyeMs = eyeMs(MultipleScatteringOctaves{});

  std::vector<double> bare;
  for (const View& v : views)
  {
    bare.push_back(relRmse(render(particles, v, std::nullopt).view(), v.monteCarlo.view()));
  }

  struct Point
  {
    MultipleScatteringOctaves o;
    std::vector<double> err;
  };
  std::vector<Point> grid;
  const double scales[] = { 0.2, 0.35, 0.5, 0.65, 0.8, 0.9, 1.0 };
  for (double a : scales)
    for (double b : scales)
      for (double c : { 0.0, 0.25, 0.5, 0.75, 1.0 })
        for (int n : { 2, 4, 8, 16 })
          for (OctaveBound bound : { OctaveBound::LightRemoved, OctaveBound::Series })
        {
          if (b > a)
            continue;
          Point p{ { n, a, b, c, bound }, {} };
          for (const View& v : views)
            p.err.push_back(relRmse(render(particles, v, p.o).view(), v.monteCarlo.view()));
          grid.push_back(std::move(p));
        }
  // Best point by mean rel_rmse over the views whose mask is set.
  const auto best = [&](const std::vector<bool>& use, std::optional<OctaveBound> only = std::nullopt) {
    std::size_t bestIndex = 0;
    double bestScore = 1e300;
    for (std::size_t i = 0; i < grid.size(); ++i)
    {
      if (only && grid[i].o.bound != *only)
        continue;
      double s = 0.0;
      for (std::size_t k = 0; k < views.size(); ++k)
        s += use[k] ? grid[i].err[k] : 0.0;
      if (s < bestScore)
      {
        bestScore = s;
        bestIndex = i;
      }
    }
    return bestIndex;
  };
  const Point& all = grid[best({ true, true, true })];
  std::printf("octave fit: %s seed %llu, %d px, %zu grid points, pass 1 %.1f ms, eye pass bare %.2f ms, "
              "with default octaves %.2f ms\n",
    envOr("CLOUDLAYER_OCTAVE_FIT_TYPE", "cumulus_humilis").c_str(), (unsigned long long)options.seed,
    views[0].monteCarlo.width, grid.size(), pass1Ms, bareEyeMs, octaveEyeMs);
  std::printf("fit on all views: %s\n", octavesName(all.o).c_str());
  for (OctaveBound bound : { OctaveBound::LightRemoved, OctaveBound::Series })
  {
    const Point& p = grid[best({ true, true, true }, bound)];
    std::printf("  best with this bound: %s: front %.3f side %.3f back %.3f\n", octavesName(p.o).c_str(),
      p.err[0], p.err[1], p.err[2]);
    for (std::size_t k = 0; k < views.size(); ++k)
    {
      std::vector<bool> use(views.size(), true);
      use[k] = false;
      const Point& loo = grid[best(use, bound)];
      std::printf("    fit without %s: %s, on %s %.3f\n", views[k].name.c_str(),
        octavesName(loo.o).c_str(), views[k].name.c_str(), loo.err[k]);
    }
  }
  // Given spellings (e.g. a fit on another seed), comma separated.
  std::string also = envOr("CLOUDLAYER_OCTAVE_FIT_ALSO", "");
  while (!also.empty())
  {
    const std::size_t comma = also.find(',');
    const std::string spec = also.substr(0, comma);
    also = comma == std::string::npos ? "" : also.substr(comma + 1);
    const MultipleScatteringOctaves o = parseOctaves(spec);
    std::printf("  given %s:", spec.c_str());
    for (const View& v : views)
      std::printf(" %s %.3f", v.name.c_str(), relRmse(render(particles, v, o).view(), v.monteCarlo.view()));
    std::printf("\n");
  }
  std::printf("%-6s %10s %12s %14s %24s\n", "view", "bare", "default", "fitted(all)", "fitted(other two)");
  Point defaults{ {}, {} };
  for (const View& v : views)
    defaults.err.push_back(relRmse(render(particles, v, defaults.o).view(), v.monteCarlo.view()));
  for (std::size_t k = 0; k < views.size(); ++k)
  {
    std::vector<bool> use(views.size(), true);
    use[k] = false;
    const Point& loo = grid[best(use)];
    std::printf("%-6s %10.3f %12.3f %14.3f %10.3f (%s)\n", views[k].name.c_str(), bare[k],
      defaults.err[k], all.err[k], loo.err[k], octavesName(loo.o).c_str());
  }
  // Light in the image relative to the reference's (sum of all channels): below 1 means the term
  // brings in no more light than full multiple scattering has.
  const auto total = [](const LinearImage& im) {
    double t = 0.0;
    for (float v : im.rgb)
      t += v;
    return t;
  };
  for (const View& v : views)
  {
    std::printf("%-6s light / montecarlo's: bare %.3f, default %.3f, fitted(all) %.3f\n", v.name.c_str(),
      total(render(particles, v, std::nullopt)) / total(v.monteCarlo),
      total(render(particles, v, MultipleScatteringOctaves{})) / total(v.monteCarlo),
      total(render(particles, v, all.o)) / total(v.monteCarlo));
  }
  // The claim the fit has to support: the fitted term brings every view closer to the reference.
  for (std::size_t k = 0; k < views.size(); ++k)
  {
    EXPECT_LT(all.err[k], bare[k]) << views[k].name;
  }
}
