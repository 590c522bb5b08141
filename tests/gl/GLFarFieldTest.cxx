// GL test of vtkCloudLayerPass's far field (issue #7 item 5; FarFieldImpostors.h,
// FarFieldCaptures.h, integration/src/FarFieldDrawer): 600 small cumulus to 10 km around the
// eye, far-field distance 2.5 km (16 sectors, rings x1.5), 320x240, settings pinned:
//  (a) golden image of the far field (tests/baselines/far_field.png);
//  (b) the far-field rendering agrees with per-cloud impostors (far field off) and with splats
//      of the same frame within stated PSNRs;
//  (c) counters: frame 1 needs a few sector captures (one per sector in view, far fewer than
//      the clouds they hold), none while the eye is static; far field off: no sector at all.
//
//   gl_far_field_test --backend egl|osmesa [--out DIR]
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include <vtkCamera.h>
#include <vtkNew.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>

#include "cloudlayer/CloudBuilder.h"
#include "cloudlayer/ForwardScattering.h"
#include "cloudlayer/ImageMetrics.h"
#include "cloudlayer/Random.h"
#include "cloudlayer/vtk/ImageIO.h"
#include "cloudlayer/vtk/RenderContext.h"
#include "cloudlayer/vtk/vtkCloudLayerPass.h"

#include "GLTestImages.h"

namespace
{
using namespace cloudlayer;
constexpr int WIDTH = 320;
constexpr int HEIGHT = 240;
constexpr double DEG = M_PI / 180.0;
constexpr double FAR_FIELD_M = 2500.0;
constexpr int CLOUDS = 600;

cloudlayer::vtk::RenderContext* gContext = nullptr;
std::filesystem::path gOut;

// Four cloud shapes (humilis, 80 particles, shaded once for the sun), placed 600 times with
// deterministic positions uniform in area between 0.5 and 10 km of the eye, centres at 1,300 m.
struct Shape
{
  Particles particles;
  std::vector<glm::vec3> incident;
  glm::dvec3 centre{ 0.0 };
};

const glm::dvec3 SUN = glm::normalize(glm::dvec3(0.4, 0.6, 0.7));
const glm::dvec3 EYE(0.0, 0.0, 1900.0);

struct Field
{
  std::vector<Shape> shapes;
  std::vector<int> shapeOf;
  std::vector<glm::dvec3> origins;
  PhaseFunction phase = PhaseFunction::cloudDroplets();
};

const Field& field()
{
  static const Field f = [] {
    Field x;
    for (int s = 0; s < 4; ++s)
    {
      CloudBuildOptions options;
      options.type = CloudType::CumulusHumilis;
      options.seed = std::uint64_t(11 + s);
      options.particleCount = 80;
      Shape shape;
      shape.particles = buildCloud(options);
      ForwardScatteringSettings settings;
      settings.phase = x.phase;
      shape.incident = computeForwardScattering(shape.particles, SUN, settings).incident;
      shape.centre = fitBounds(shape.particles).centre;
      x.shapes.push_back(std::move(shape));
    }
    Random random(2027);
    for (int i = 0; i < CLOUDS; ++i)
    {
      const double u = random.uniform();
      const double r = std::sqrt(500.0 * 500.0 + u * (10000.0 * 10000.0 - 500.0 * 500.0));
      const double az = random.uniform() * 2.0 * M_PI;
      const int s = i % 4;
      x.shapeOf.push_back(s);
      const glm::dvec3 at(r * std::sin(az), r * std::cos(az), 1300.0);
      x.origins.push_back(at - x.shapes[std::size_t(s)].centre);
    }
    return x;
  }();
  return f;
}

CloudPassSettings pinned(double farFieldM)
{
  CloudPassSettings s; // written out so that a change of a default shows here
  s.mode = CloudPassMode::Impostors;
  s.impostorToleranceDeg = 0.125;
  s.minImpostorResolution = 16;
  s.maxImpostorResolution = 512;
  s.textureMemoryCapBytes = 256ull << 20;
  s.regenerationPixelBudget = 4096ull * 4096ull; // every near cloud captured on frame 1
  s.switchDistanceM = 200.0;
  s.hysteresisM = 50.0;
  s.crossFadeSeconds = 0.0;
  s.nearFadeDistanceM = 0.0;
  s.nearOffscreenScale = 1.0;
  s.outOfViewFrames = 100;
  s.farFieldDistanceM = farFieldM;
  s.farFieldAzimuthSectors = 16;
  s.farFieldRingRatio = 1.5;
  return s;
}

struct Scene
{
  vtkNew<vtkRenderer> renderer;
  vtkNew<vtkCloudLayerPass> clouds;

  explicit Scene(const CloudPassSettings& settings)
  {
    renderer->SetBackground(0.05, 0.1, 0.2);
    gContext->renderWindow()->AddRenderer(renderer);
    clouds->InstallInto(renderer);
    clouds->SetSettings(settings);
    clouds->SetFrameSeconds(1.0 / 30.0);
    clouds->SetExposure(30.0);
    const Field& f = field();
    for (std::size_t i = 0; i < f.origins.size(); ++i)
    {
      const Shape& shape = f.shapes[std::size_t(f.shapeOf[i])];
      clouds->AddCloud(shape.particles, shape.incident, f.phase, SUN, f.origins[i]);
    }
  }
  ~Scene() { gContext->renderWindow()->RemoveRenderer(renderer); }
  Scene(const Scene&) = delete;
  Scene& operator=(const Scene&) = delete;

  // The eye looking north-east, 4 degrees down.
  gltest::Image render(const glm::dvec3& eye = EYE)
  {
    vtkCamera* camera = renderer->GetActiveCamera();
    const glm::dvec3 forward(std::sin(40.0 * DEG) * std::cos(4.0 * DEG),
      std::cos(40.0 * DEG) * std::cos(4.0 * DEG), -std::sin(4.0 * DEG));
    const glm::dvec3 target = eye + 1000.0 * forward;
    camera->SetPosition(eye.x, eye.y, eye.z);
    camera->SetFocalPoint(target.x, target.y, target.z);
    camera->SetViewUp(0.0, 0.0, 1.0);
    camera->SetViewAngle(45.0);
    camera->SetClippingRange(1.0, 30000.0);
    gContext->renderWindow()->Render();
    gContext->finish();
    return cloudlayer::vtk::readFrame(gContext->renderWindow());
  }
};

void print(const char* what, int frame, const CloudPassCounters& k)
{
  std::cout << what << " frame " << frame << ": impostors_drawn " << k.impostors_drawn
            << " (sectors " << k.far_field_sectors_drawn << "), splat_clouds " << k.splat_clouds
            << ", impostors_regenerated " << k.impostors_regenerated << " (sectors "
            << k.far_field_captures << "), far_field_clouds " << k.far_field_clouds
            << ", texture_bytes " << k.texture_bytes << ", cloud_pass_ms " << k.cloud_pass_ms
            << "\n";
}

void save(const gltest::Image& image, const std::string& name)
{
  if (!gOut.empty())
  {
    cloudlayer::vtk::writePng(image, gOut / name);
  }
}
} // namespace

// (a) Thresholds: the brief's 24 levels max and 0.5 mean (llvmpipe on another CPU rounds a few
// pixels differently; the image is mostly soft cloud edges).
TEST(FarField, GoldenImage)
{
  Scene scene(pinned(FAR_FIELD_M));
  const gltest::Image image = scene.render();
  const CloudPassCounters k = scene.clouds->GetCounters();
  print("golden", 1, k);
  EXPECT_GT(k.far_field_sectors_drawn, 0u);
  EXPECT_TRUE(gltest::matchesGolden(image, "far_field", { 24, 0.5 }, gOut));
}

// (b) Measured on llvmpipe (Mesa 22.3.6, EGL and OSMesa): far field vs per-cloud impostors
// 32.0 dB, vs splats 34.2 dB; per-cloud impostors vs splats 32.7 dB. The far field is the
// closer of the two to the splats: a sector sorts its members' particles together, as the
// splats do, where per-cloud impostors overlap whole clouds. The bounds sit 2 dB below the
// measurements (backends and CPUs round a few levels differently), and the test asserts the far
// field is no worse against the splats than per-cloud impostors are.
constexpr double MIN_PSNR_FAR_VS_IMPOSTORS_DB = 30.0;
constexpr double MIN_PSNR_FAR_VS_SPLATS_DB = 32.0;

TEST(FarField, AgreesWithPerCloudImpostorsAndSplats)
{
  gltest::Image far, perCloud, splats;
  {
    Scene scene(pinned(FAR_FIELD_M));
    far = scene.render();
  }
  {
    Scene scene(pinned(0.0));
    perCloud = scene.render();
    EXPECT_EQ(scene.clouds->GetCounters().far_field_captures, 0u);
  }
  {
    CloudPassSettings s = pinned(0.0);
    s.mode = CloudPassMode::Splats;
    Scene scene(s);
    splats = scene.render();
  }
  save(far, "far_field_on.png");
  save(perCloud, "far_field_off.png");
  save(splats, "far_field_splats.png");
  const double vsImpostors = psnrDb(far.view(), perCloud.view());
  const double vsSplats = psnrDb(far.view(), splats.view());
  const double impostorsVsSplats = psnrDb(perCloud.view(), splats.view());
  std::cout << "far field vs per-cloud impostors: PSNR " << vsImpostors << " dB; vs splats "
            << vsSplats << " dB; per-cloud impostors vs splats " << impostorsVsSplats << " dB\n";
  EXPECT_GE(vsImpostors, MIN_PSNR_FAR_VS_IMPOSTORS_DB);
  EXPECT_GE(vsSplats, MIN_PSNR_FAR_VS_SPLATS_DB);
  // No worse against the reference than per-cloud impostors are (1 dB for rounding).
  EXPECT_GE(vsSplats, impostorsVsSplats - 1.0);
}

TEST(FarField, FirstFrameNeedsAFewSectorCapturesAndAStaticEyeNone)
{
  Scene scene(pinned(FAR_FIELD_M));
  (void)scene.render();
  const CloudPassCounters first = scene.clouds->GetCounters();
  print("far field", 1, first);
  // In view from this eye: the sectors of about 4 azimuth bins (45 degree field of view, 64
  // horizontally, 22.5 degree bins) in 4 rings (2.5-3.75-5.6-8.4-12.7 km): at most 6 x 4.
  EXPECT_GT(first.far_field_captures, 0u);
  EXPECT_LE(first.far_field_captures, 24u);
  EXPECT_EQ(first.far_field_sectors_drawn, first.far_field_captures);
  // The clouds they hold: far more than the captures (each capture replaces many).
  EXPECT_GT(first.far_field_clouds, 500u);
  EXPECT_GE(first.impostors_drawn, first.far_field_sectors_drawn);
  EXPECT_LE(first.impostors_regenerated, first.impostors_drawn);
  EXPECT_EQ(first.splat_clouds, 0u);
  EXPECT_GT(first.texture_bytes, 0u);
  for (int frame = 2; frame <= 5; ++frame)
  {
    (void)scene.render();
    const CloudPassCounters k = scene.clouds->GetCounters();
    print("far field", frame, k);
    EXPECT_EQ(k.impostors_regenerated, 0u) << "frame " << frame;
    EXPECT_EQ(k.far_field_captures, 0u) << "frame " << frame;
    EXPECT_EQ(k.far_field_sectors_drawn, first.far_field_sectors_drawn) << "frame " << frame;
    EXPECT_EQ(k.texture_bytes, first.texture_bytes) << "frame " << frame;
  }
  // Far field off: every cloud drawn alone, no sector.
  CloudPassSettings off = pinned(0.0);
  scene.clouds->SetSettings(off);
  (void)scene.render();
  const CloudPassCounters k = scene.clouds->GetCounters();
  print("far field off", 1, k);
  EXPECT_EQ(k.far_field_captures, 0u);
  EXPECT_EQ(k.far_field_sectors_drawn, 0u);
  EXPECT_EQ(k.far_field_clouds, 0u);
  EXPECT_GT(k.impostors_drawn, first.impostors_drawn);
}

TEST(FarField, AMovingEyeRecapturesWithinTheBudget)
{
  CloudPassSettings s = pinned(FAR_FIELD_M);
  s.regenerationPixelBudget = 256ull * 256ull;
  Scene scene(s);
  (void)scene.render();
  // 30 frames at 80 m/s east: rule 4 (the eye moved past nearest * tol / halfWidth, 28 m for
  // the nearest ring) makes sectors stale; the budget serves them a few at a time.
  std::uint64_t captures = 0;
  for (int frame = 1; frame <= 30; ++frame)
  {
    (void)scene.render(EYE + glm::dvec3(80.0 / 30.0 * frame, 0.0, 0.0));
    const CloudPassCounters k = scene.clouds->GetCounters();
    captures += k.far_field_captures;
    // Progress plus what the near clouds left: never more than the budget allows plus one.
    EXPECT_LE(k.far_field_captures, 2u) << "frame " << frame;
    EXPECT_GT(k.far_field_sectors_drawn, 0u) << "frame " << frame;
  }
  std::cout << "moving eye: " << captures << " sector captures in 30 frames\n";
  EXPECT_GT(captures, 0u);
}

int main(int argc, char** argv)
{
  return gltest::runGlTests(argc, argv, "gl_far_field_test", WIDTH, HEIGHT, gContext, gOut);
}
