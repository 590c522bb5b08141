// GL test of soft depth (cloudlayer/SoftDepth.h) in vtkCloudLayerPass, through one headless
// backend forced to llvmpipe: a cloud cut by a ground plane through its middle shows a hard line
// where the ground meets it with soft depth off; with it on the line becomes a ramp. Measured as
// the largest change between adjacent image rows across the intersection line (the median over
// the columns through the cloud's middle third), for impostors and for splats. Settings pinned
// (CloudPassSettings).
//
//   gl_soft_depth_test --backend egl|osmesa [--out DIR]
#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkNew.h>
#include <vtkPlaneSource.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>

#include "cloudlayer/CloudBuilder.h"
#include "cloudlayer/ForwardScattering.h"
#include "cloudlayer/SoftDepth.h"
#include "cloudlayer/vtk/RenderContext.h"
#include "cloudlayer/vtk/vtkCloudLayerPass.h"

#include "GLTestImages.h"

namespace
{
constexpr int WIDTH = 320;
constexpr int HEIGHT = 240;
constexpr double EXPOSURE = 30.0;
constexpr double DISTANCE_M = 3000.0; // ground distance from below the eye to the cloud's centre
constexpr double EYE_HEIGHT_M = 1000.0; // above the ground, which passes through the centre

cloudlayer::vtk::RenderContext* gContext = nullptr;
std::filesystem::path gOut;

struct TestCloud
{
  cloudlayer::Particles particles;
  std::vector<glm::vec3> incident;
  cloudlayer::PhaseFunction phase = cloudlayer::PhaseFunction::cloudDroplets();
  glm::dvec3 toSun{ 0.3, 0.6, 0.75 };
  glm::dvec3 centre{ 0.0 };
  double radiusM = 0.0;
};

TestCloud makeCloud(std::size_t count, double particleSizeScale);

// Splats: few large particles, so that each one's cut by the ground is a line of its own (with
// hundreds of small ones the cuts spread out and the hard edge is the impostor's problem).
const TestCloud& testCloud(bool coarse)
{
  static const TestCloud fine = [] { return makeCloud(800, 1.0); }();
  static const TestCloud big = [] { return makeCloud(60, 2.5); }();
  return coarse ? big : fine;
}

TestCloud makeCloud(std::size_t count, double particleSizeScale)
{
  {
    TestCloud c;
    cloudlayer::CloudBuildOptions options;
    options.type = cloudlayer::CloudType::CumulusHumilis;
    options.seed = 11;
    options.particleCount = count;
    options.particleSizeScale = particleSizeScale;
    c.particles = cloudlayer::buildCloud(options);
    cloudlayer::ForwardScatteringSettings settings;
    settings.phase = c.phase;
    c.incident = cloudlayer::computeForwardScattering(c.particles, c.toSun, settings).incident;
    const cloudlayer::OrientedBox box = cloudlayer::fitBounds(c.particles);
    c.centre = box.centre;
    c.radiusM = box.boundingRadiusM();
    return c;
  }
}

cloudlayer::CloudPassSettings pinned(cloudlayer::CloudPassMode mode, double softDepthM)
{
  cloudlayer::CloudPassSettings s;
  s.mode = mode;
  s.impostorToleranceDeg = 0.125;
  s.minImpostorResolution = 16;
  s.maxImpostorResolution = 512;
  s.textureMemoryCapBytes = 64ull << 20;
  s.regenerationPixelBudget = 512ull * 512ull;
  s.switchDistanceM = 200.0;
  s.hysteresisM = 50.0;
  s.crossFadeSeconds = 0.0;
  s.nearFadeDistanceM = 0.0;
  s.nearOffscreenScale = 1.0;
  s.outOfViewFrames = 100;
  s.softDepthDistanceM = softDepthM;
  return s;
}

gltest::Image renderCut(cloudlayer::CloudPassMode mode, double softDepthM, bool ground)
{
  const TestCloud& c = testCloud(mode == cloudlayer::CloudPassMode::Splats);
  vtkNew<vtkRenderer> renderer;
  renderer->SetBackground(0.45, 0.6, 0.85);
  gContext->renderWindow()->AddRenderer(renderer);
  vtkNew<vtkCloudLayerPass> clouds;
  clouds->InstallInto(renderer);
  clouds->SetSettings(pinned(mode, softDepthM));
  clouds->SetFrameSeconds(1.0 / 30.0);
  clouds->SetExposure(EXPOSURE);
  const glm::dvec3 centre(0.0, DISTANCE_M, 0.0);
  clouds->AddCloud(c.particles, c.incident, c.phase, c.toSun, centre - c.centre);
  if (ground)
  {
    vtkNew<vtkPlaneSource> plane;
    plane->SetOrigin(-20000.0, -20000.0, 0.0);
    plane->SetPoint1(20000.0, -20000.0, 0.0);
    plane->SetPoint2(-20000.0, 20000.0, 0.0);
    vtkNew<vtkPolyDataMapper> mapper;
    mapper->SetInputConnection(plane->GetOutputPort());
    vtkNew<vtkActor> actor;
    actor->SetMapper(mapper);
    actor->GetProperty()->SetColor(0.2, 0.35, 0.15);
    actor->GetProperty()->LightingOff();
    renderer->AddActor(actor);
  }
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->SetPosition(0.0, 0.0, EYE_HEIGHT_M);
  camera->SetFocalPoint(centre.x, centre.y, centre.z);
  camera->SetViewUp(0.0, 0.0, 1.0);
  const double d = std::hypot(DISTANCE_M, EYE_HEIGHT_M);
  camera->SetViewAngle(2.0 * std::atan(1.4 * c.radiusM / d) * 180.0 / M_PI);
  camera->SetClippingRange(1.0, 20000.0);
  gContext->renderWindow()->Render();
  gContext->finish();
  gltest::Image image = cloudlayer::vtk::readFrame(gContext->renderWindow());
  gContext->renderWindow()->RemoveRenderer(renderer);
  return image;
}

int at(const gltest::Image& im, int x, int y, int ch)
{
  return im.rgb[3 * (std::size_t(y) * std::size_t(im.width) + std::size_t(x)) + std::size_t(ch)];
}

// The largest change between adjacent rows within `band` rows of the image's middle row (where
// the ground meets the cloud's centre: the camera looks at it), per column of the middle third
// of the cloud's footprint (columns where the cloud shows in `cloudOnly`), the median of those.
double edgeGradient(const gltest::Image& image, const gltest::Image& cloudOnly, int band)
{
  const int mid = HEIGHT / 2;
  std::vector<int> cols;
  for (int x = 0; x < WIDTH; ++x)
  {
    // The cloud covers this column just above the line (differs from the sky by > 8 levels).
    const int y = mid + 3;
    int diff = 0;
    const int sky[3] = { 115, 153, 217 };
    for (int ch = 0; ch < 3; ++ch)
    {
      diff = std::max(diff, std::abs(at(cloudOnly, x, y, ch) - sky[ch]));
    }
    if (diff > 8)
    {
      cols.push_back(x);
    }
  }
  if (cols.size() < 9)
  {
    return -1.0;
  }
  const std::size_t third = cols.size() / 3;
  std::vector<double> maxima;
  for (std::size_t k = third; k < 2 * third; ++k)
  {
    const int x = cols[k];
    int best = 0;
    for (int y = mid - band; y < mid + band; ++y)
    {
      for (int ch = 0; ch < 3; ++ch)
      {
        best = std::max(best, std::abs(at(image, x, y + 1, ch) - at(image, x, y, ch)));
      }
    }
    maxima.push_back(best);
  }
  std::sort(maxima.begin(), maxima.end());
  return maxima[maxima.size() / 2];
}

void save(const gltest::Image& image, const std::string& name)
{
  if (!gOut.empty())
  {
    cloudlayer::vtk::writePng(image, gOut / (name + ".png"));
  }
}

struct Gradients
{
  double off = 0.0;
  double on = 0.0;
  double cloudAlone = 0.0; // the cloud's own texture in the same band, no ground
};

Gradients measure(cloudlayer::CloudPassMode mode, const std::string& name, int band)
{
  const gltest::Image cloudOnly = renderCut(mode, 0.0, false);
  const gltest::Image off = renderCut(mode, 0.0, true);
  const gltest::Image on = renderCut(mode, cloudlayer::DEFAULT_SOFT_DEPTH_DISTANCE_M, true);
  save(off, name + "_off");
  save(on, name + "_on");
  Gradients g;
  g.off = edgeGradient(off, cloudOnly, band);
  g.on = edgeGradient(on, cloudOnly, band);
  g.cloudAlone = edgeGradient(cloudOnly, cloudOnly, band);
  std::cout << name << ": largest row-to-row change across the line (levels, median over columns):"
            << " soft depth off " << g.off << ", on (" << cloudlayer::DEFAULT_SOFT_DEPTH_DISTANCE_M
            << " m) " << g.on << ", the cloud alone " << g.cloudAlone << "\n";
  return g;
}
// Bounds on the row-to-row change across the line (levels). Measured on llvmpipe (Mesa 22.3.6),
// EGL and OSMesa alike, with D = 100 m (SoftDepth.h's default; the ground's depth changes by
// ~19 m a row at the line, so the ramp spans ~5 rows): impostor off 32, on 10 (the cloud's own
// texture alone 5); splats (60 particles of 2.5x size, each cut by the ground) off 38, on 20
// (alone 7). Each bound is the midpoint of its off/on pair: ~10 levels from either, more than
// another CPU's llvmpipe rounding moves them, and a soft depth that does nothing (or reads no
// depth) stays at the off value, above it.
constexpr double MAX_SOFT_EDGE_LEVELS_IMPOSTOR = 21.0;
constexpr double MAX_SOFT_EDGE_LEVELS_SPLATS = 29.0;
} // namespace

TEST(SoftDepth, ImpostorMeetingTheGroundHasNoHardEdge)
{
  const Gradients g = measure(cloudlayer::CloudPassMode::Impostors, "soft_depth_impostor", 8);
  ASSERT_GE(g.off, 0.0) << "the cloud does not cover the middle of the image";
  EXPECT_GT(g.off, MAX_SOFT_EDGE_LEVELS_IMPOSTOR);
  EXPECT_LT(g.on, MAX_SOFT_EDGE_LEVELS_IMPOSTOR);
}

TEST(SoftDepth, SplatsMeetingTheGroundHaveNoHardEdge)
{
  const Gradients g = measure(cloudlayer::CloudPassMode::Splats, "soft_depth_splats", 30);
  ASSERT_GE(g.off, 0.0) << "the cloud does not cover the middle of the image";
  EXPECT_GT(g.off, MAX_SOFT_EDGE_LEVELS_SPLATS);
  EXPECT_LT(g.on, MAX_SOFT_EDGE_LEVELS_SPLATS);
}

TEST(SoftDepth, FrameTimeOnAgainstOff)
{
  // Not a bound (the machine is shared): the cost of the depth copy and the per-fragment read,
  // medians of 15 frames each, interleaved, the cloud of the impostor case drawn as splats and
  // as an impostor over the ground.
  const TestCloud& c = testCloud(false);
  for (const cloudlayer::CloudPassMode mode :
    { cloudlayer::CloudPassMode::Splats, cloudlayer::CloudPassMode::Impostors })
  {
    vtkNew<vtkRenderer> renderer;
    gContext->renderWindow()->AddRenderer(renderer);
    vtkNew<vtkCloudLayerPass> clouds;
    clouds->InstallInto(renderer);
    clouds->SetSettings(pinned(mode, 0.0));
    clouds->SetExposure(EXPOSURE);
    const glm::dvec3 centre(0.0, DISTANCE_M, 0.0);
    clouds->AddCloud(c.particles, c.incident, c.phase, c.toSun, centre - c.centre);
    vtkNew<vtkPlaneSource> plane;
    plane->SetOrigin(-20000.0, -20000.0, 0.0);
    plane->SetPoint1(20000.0, -20000.0, 0.0);
    plane->SetPoint2(-20000.0, 20000.0, 0.0);
    vtkNew<vtkPolyDataMapper> mapper;
    mapper->SetInputConnection(plane->GetOutputPort());
    vtkNew<vtkActor> actor;
    actor->SetMapper(mapper);
    renderer->AddActor(actor);
    vtkCamera* camera = renderer->GetActiveCamera();
    camera->SetPosition(0.0, 0.0, EYE_HEIGHT_M);
    camera->SetFocalPoint(centre.x, centre.y, centre.z);
    camera->SetViewUp(0.0, 0.0, 1.0);
    camera->SetViewAngle(2.0 * std::atan(1.4 * c.radiusM / std::hypot(DISTANCE_M, EYE_HEIGHT_M)) * 180.0 / M_PI);
    camera->SetClippingRange(1.0, 20000.0);
    std::vector<double> off, on;
    for (int f = 0; f < 16; ++f)
    {
      for (const bool soft : { false, true })
      {
        clouds->SetSettings(pinned(mode, soft ? cloudlayer::DEFAULT_SOFT_DEPTH_DISTANCE_M : 0.0));
        const auto t0 = std::chrono::steady_clock::now();
        gContext->renderWindow()->Render();
        gContext->finish();
        const double ms =
          std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
        if (f > 0) // the first frame compiles the shaders and captures
        {
          (soft ? on : off).push_back(ms);
        }
      }
    }
    std::sort(off.begin(), off.end());
    std::sort(on.begin(), on.end());
    const double mOff = off[off.size() / 2];
    const double mOn = on[on.size() / 2];
    std::cout << "soft depth " << cloudlayer::cloudPassModeName(mode) << " " << WIDTH << "x"
              << HEIGHT << ": off " << mOff << " ms, on " << mOn << " ms, ratio " << mOn / mOff
              << "\n";
    // The frames drew the one cloud, in the mode asked.
    const cloudlayer::CloudPassCounters k = clouds->GetCounters();
    EXPECT_EQ(mode == cloudlayer::CloudPassMode::Splats ? k.splat_clouds : k.impostors_drawn, 1u);
    gContext->renderWindow()->RemoveRenderer(renderer);
  }
}

int main(int argc, char** argv)
{
  return gltest::runGlTests(argc, argv, "gl_soft_depth_test", WIDTH, HEIGHT, gContext, gOut);
}
