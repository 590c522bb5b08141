// GL test of vtkDepthPartitionPass (issue #7 item 6): clouds 100 km away ordered against terrain
// with a near plane of 1 m, through one headless backend forced to llvmpipe. Settings pinned in
// each test (CloudPassSettings, DepthPartitionSettings):
//  (a) an impostor cloud a few hundred metres behind a terrain ridge at 100 km: without
//      partitions it shows over the ridge (one 24-bit depth step there is ~600 m), with them it
//      is hidden; one in front covers the ridge either way;
//  (b) the counters of a two-partition frame: each cloud captured once and drawn once a frame
//      (the partitions' Renders are one frame of the cloud pass);
//  (c) a near scene needs one partition: the image is byte-identical to the scene without the
//      pass (and the frame time ratio is printed);
//  (d) a golden of clouds over a terrain mesh (320x240).
//
//   gl_depth_partition_test --backend egl|osmesa [--out DIR]
#include <algorithm>
#include <chrono>
#include <cstdint>
#include <utility>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkCubeSource.h>
#include <vtkPointData.h>
#include <vtkUnsignedCharArray.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>

#include "cloudlayer/CloudBuilder.h"
#include "cloudlayer/DepthPartitions.h"
#include "cloudlayer/ForwardScattering.h"
#include "cloudlayer/vtk/RenderContext.h"
#include "cloudlayer/vtk/vtkCloudLayerPass.h"
#include "cloudlayer/vtk/vtkDepthPartitionPass.h"

#include "GLTestImages.h"

namespace
{
constexpr int WIDTH = 320;
constexpr int HEIGHT = 240;
constexpr double NEAR_M = 1.0;
constexpr double FAR_M = 200000.0;
constexpr double RIDGE_Y_M = 100000.0; // the ridge's face, 100 km ahead of the eye
constexpr double EYE_Z_M = 1000.0;
constexpr double EXPOSURE = 30.0;

cloudlayer::vtk::RenderContext* gContext = nullptr;
std::filesystem::path gOut;

struct TestCloud
{
  cloudlayer::Particles particles;
  std::vector<glm::vec3> incident;
  cloudlayer::PhaseFunction phase = cloudlayer::PhaseFunction::cloudDroplets();
  glm::dvec3 toSun{ 0.3, 0.6, 0.75 }; // ahead of the eye: the clouds' bright forward lobe
  glm::dvec3 centre{ 0.0 }; // of its bounds, cloud frame
  double radiusM = 0.0;     // of its bounds
};

TestCloud makeCloud(double sizeScale, std::uint64_t seed)
{
    TestCloud c;
    cloudlayer::CloudBuildOptions options;
    options.type = cloudlayer::CloudType::CumulusHumilis;
    options.seed = seed;
    options.sizeScale = sizeScale;
    options.particleCount = 800;
    c.particles = cloudlayer::buildCloud(options);
    cloudlayer::ForwardScatteringSettings settings;
    settings.phase = c.phase;
    c.incident = cloudlayer::computeForwardScattering(c.particles, c.toSun, settings).incident;
    const cloudlayer::OrientedBox box = cloudlayer::fitBounds(c.particles);
    c.centre = box.centre;
    c.radiusM = box.boundingRadiusM();
    return c;
}

const TestCloud& testCloud()
{
  static const TestCloud cloud = makeCloud(1.0, 11);
  return cloud;
}

cloudlayer::CloudPassSettings pinned()
{
  cloudlayer::CloudPassSettings s;
  s.mode = cloudlayer::CloudPassMode::Impostors;
  s.impostorToleranceDeg = 0.125;
  s.minImpostorResolution = 16;
  s.maxImpostorResolution = 512;
  s.textureMemoryCapBytes = 64ull << 20;
  s.regenerationPixelBudget = 4ull * 512ull * 512ull;
  s.switchDistanceM = 200.0;
  s.hysteresisM = 50.0;
  s.crossFadeSeconds = 0.0;
  s.nearFadeDistanceM = 0.0;
  s.nearOffscreenScale = 1.0;
  s.outOfViewFrames = 100;
  return s;
}

cloudlayer::DepthPartitionSettings pinnedPartitions()
{
  cloudlayer::DepthPartitionSettings s;
  s.nearM = NEAR_M; // (replaced by the camera's range each frame)
  s.farM = FAR_M;
  s.relativeTolerance = 1e-3;
  s.bits = 24;
  s.maxPartitions = 8;
  return s;
}

struct Scene
{
  vtkNew<vtkRenderer> renderer;
  vtkNew<vtkCloudLayerPass> clouds;
  vtkNew<vtkDepthPartitionPass> depth;

  explicit Scene(bool partitions)
  {
    renderer->SetBackground(0.0, 0.0, 0.0);
    gContext->renderWindow()->AddRenderer(renderer);
    clouds->InstallInto(renderer);
    clouds->SetSettings(pinned());
    clouds->SetFrameSeconds(1.0 / 30.0);
    clouds->SetExposure(EXPOSURE);
    if (partitions)
    {
      depth->SetCloudLayer(clouds);
      depth->SetSettings(pinnedPartitions());
      depth->InstallInto(renderer);
    }
  }
  ~Scene() { gContext->renderWindow()->RemoveRenderer(renderer); }
  Scene(const Scene&) = delete;
  Scene& operator=(const Scene&) = delete;

  void addCloud(const glm::dvec3& centreWorld, const TestCloud& c = testCloud())
  {
    const int index = clouds->AddCloud(c.particles, c.incident, c.phase, c.toSun, centreWorld - c.centre);
    (void)index;
  }

  void look(const glm::dvec3& eye, const glm::dvec3& target, double fovDeg)
  {
    vtkCamera* camera = renderer->GetActiveCamera();
    camera->SetPosition(eye.x, eye.y, eye.z);
    camera->SetFocalPoint(target.x, target.y, target.z);
    camera->SetViewUp(0.0, 0.0, 1.0);
    camera->SetViewAngle(fovDeg);
    camera->SetClippingRange(NEAR_M, FAR_M);
  }

  gltest::Image render()
  {
    gContext->renderWindow()->Render();
    gContext->finish();
    return cloudlayer::vtk::readFrame(gContext->renderWindow());
  }
};

// A steep ridge: a wall 40 km wide whose face is at y = RIDGE_Y_M, its crest at the eye's height
// (the horizon line through the cloud's centre), unlit dark green.
void addRidge(vtkRenderer* renderer)
{
  vtkNew<vtkCubeSource> wall;
  wall->SetBounds(-20000.0, 20000.0, RIDGE_Y_M, RIDGE_Y_M + 500.0, -10000.0, EYE_Z_M);
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(wall->GetOutputPort());
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  actor->GetProperty()->SetColor(0.15, 0.35, 0.1);
  actor->GetProperty()->LightingOff();
  renderer->AddActor(actor);
}

void save(const gltest::Image& image, const std::string& name)
{
  if (!gOut.empty())
  {
    cloudlayer::vtk::writePng(image, gOut / (name + ".png"));
  }
}

int maxChannelDiff(const gltest::Image& a, const gltest::Image& b, std::size_t pixel)
{
  int d = 0;
  for (int c = 0; c < 3; ++c)
  {
    d = std::max(d, std::abs(int(a.rgb[3 * pixel + c]) - int(b.rgb[3 * pixel + c])));
  }
  return d;
}

// Pixels of `mask` (non-black in it) where `image` differs from `base` by more than `levels`.
std::size_t changedWithin(const gltest::Image& base, const gltest::Image& image,
  const gltest::Image& mask, int levels)
{
  std::size_t n = 0;
  for (std::size_t p = 0; p < std::size_t(base.width) * std::size_t(base.height); ++p)
  {
    const bool inMask = mask.rgb[3 * p] + mask.rgb[3 * p + 1] + mask.rgb[3 * p + 2] > 0;
    if (inMask && maxChannelDiff(base, image, p) > levels)
    {
      ++n;
    }
  }
  return n;
}

// 2 levels: the cloud's faint fringe (alpha below 1 %) is not counted; 8-bit rounding of a
// blend over the ridge or over black differs by at most one level.
constexpr int CHANGED_LEVELS = 2;

struct RidgeResult
{
  std::size_t expected = 0; // ridge pixels the cloud covers when it is in front (cloud over ridge)
  std::size_t changed = 0;  // ridge pixels the cloud changed
};

// The cloud's centre at RIDGE_Y_M + offsetM on the view axis (the crest through its centre).
RidgeResult ridgeCase(double offsetM, bool partitions, const std::string& name)
{
  const TestCloud& c = testCloud();
  const glm::dvec3 eye(0.0, 0.0, EYE_Z_M);
  const glm::dvec3 centre(0.0, RIDGE_Y_M + offsetM, EYE_Z_M);
  const double fov = 2.0 * std::atan(1.6 * c.radiusM / RIDGE_Y_M) * 180.0 / M_PI;
  gltest::Image ridgeOnly, cloudOnly, both;
  {
    Scene s(partitions);
    addRidge(s.renderer);
    s.look(eye, centre, fov);
    ridgeOnly = s.render();
  }
  {
    Scene s(partitions);
    s.addCloud(centre);
    s.look(eye, centre, fov);
    cloudOnly = s.render();
  }
  {
    Scene s(partitions);
    addRidge(s.renderer);
    s.addCloud(centre);
    s.look(eye, centre, fov);
    both = s.render();
    if (partitions)
    {
      EXPECT_EQ(s.depth->GetPartitions().size(), 2u);
      EXPECT_EQ(s.depth->GetNumberOfClippedClouds(), 0u);
    }
    EXPECT_EQ(s.clouds->GetCounters().impostors_drawn, 1u);
  }
  save(both, name);
  // The ridge's pixels the cloud would cover: cloud-only pixels lit above black, on the ridge.
  gltest::Image cloudOnRidge = ridgeOnly;
  for (std::size_t p = 0; p < std::size_t(WIDTH) * HEIGHT; ++p)
  {
    const bool ridge = ridgeOnly.rgb[3 * p] + ridgeOnly.rgb[3 * p + 1] + ridgeOnly.rgb[3 * p + 2] > 0;
    const bool cloud = cloudOnly.rgb[3 * p] + cloudOnly.rgb[3 * p + 1] + cloudOnly.rgb[3 * p + 2] >
      3 * CHANGED_LEVELS;
    for (int k = 0; k < 3; ++k)
    {
      cloudOnRidge.rgb[3 * p + std::size_t(k)] = (ridge && cloud) ? 255 : 0;
    }
  }
  RidgeResult r;
  for (std::size_t p = 0; p < std::size_t(WIDTH) * HEIGHT; ++p)
  {
    r.expected += cloudOnRidge.rgb[3 * p] ? 1u : 0u;
  }
  r.changed = changedWithin(ridgeOnly, both, cloudOnRidge, CHANGED_LEVELS);
  std::cout << name << ": offset " << offsetM << " m, partitions " << partitions
            << ": ridge pixels the cloud covers in front " << r.expected << ", changed "
            << r.changed << "\n";
  return r;
}

// The offset of the cloud behind the ridge: 250 m, under half a depth step at 100 km for
// [1 m, 200 km] (depthResolutionM: 596 m), so that the 24-bit depths of ridge and quad mostly
// coincide without partitions.
constexpr double BEHIND_M = 250.0;
constexpr double IN_FRONT_M = -250.0;
} // namespace

TEST(DepthPartitions, ResolutionAtOneHundredKilometres)
{
  // The figures the pass rests on (formula (2) of DepthPartitions.h).
  const double single = cloudlayer::depthResolutionM(RIDGE_Y_M, NEAR_M, FAR_M);
  const std::vector<cloudlayer::DepthPartition> parts =
    cloudlayer::computeDepthPartitions(pinnedPartitions());
  ASSERT_EQ(parts.size(), 2u);
  const double partitioned =
    cloudlayer::depthResolutionM(RIDGE_Y_M, parts.back().nearM, parts.back().farM);
  std::cout << "depth step at 100 km: [1 m, 200 km] " << single << " m; partition ["
            << parts.back().nearM << " m, " << parts.back().farM << " m] " << partitioned
            << " m\n";
  EXPECT_GT(single, 2.0 * BEHIND_M); // the case (a) is below the single range's resolution
  EXPECT_LT(partitioned, BEHIND_M / 100.0);
}

TEST(DepthPartitions, CloudBehindARidgeAtOneHundredKilometresIsHidden)
{
  const RidgeResult without = ridgeCase(BEHIND_M, false, "ridge_behind_single");
  const RidgeResult with = ridgeCase(BEHIND_M, true, "ridge_behind_partitions");
  ASSERT_GT(without.expected, 200u); // the case is not empty: the cloud spans many ridge pixels
  // Without partitions the order is wrong: most of the cloud shows over the ridge in front of it.
  EXPECT_GT(double(without.changed), 0.5 * double(without.expected));
  // With them, not one ridge pixel changes.
  EXPECT_EQ(with.changed, 0u);
}

TEST(DepthPartitions, CloudInFrontOfARidgeAtOneHundredKilometresCoversIt)
{
  const RidgeResult with = ridgeCase(IN_FRONT_M, true, "ridge_front_partitions");
  ASSERT_GT(with.expected, 200u);
  // Every ridge pixel the cloud covers over black changes over the ridge too (a pixel or two
  // at the fringe, where the blend over green rounds within 2 levels, may not).
  EXPECT_GE(double(with.changed), 0.98 * double(with.expected));
}

TEST(DepthPartitions, PartitionsOfAFrameAreOneFrameOfTheCloudPass)
{
  // A small cloud 400 m away (nearest partition) and one at 100 km (the far one).
  const TestCloud small = makeCloud(0.25, 5);
  const glm::dvec3 eye(0.0, 0.0, EYE_Z_M);
  Scene s(true);
  addRidge(s.renderer);
  s.addCloud({ 0.0, 400.0, EYE_Z_M }, small);
  s.addCloud({ 0.0, RIDGE_Y_M - 250.0, EYE_Z_M });
  s.look(eye, { 0.0, 1000.0, EYE_Z_M }, 60.0);
  (void)s.render();
  const std::vector<cloudlayer::DepthPartition> parts = s.depth->GetPartitions();
  ASSERT_EQ(parts.size(), 2u);
  // The boundary moved off the near cloud's extent: it lies wholly in the nearest partition.
  const cloudlayer::DepthItem nearItem =
    s.clouds->GetCloudDepthItems(eye, { 0.0, 1.0, 0.0 }).at(0);
  EXPECT_TRUE(parts[0].farM >= nearItem.farM || parts[0].farM <= nearItem.nearM)
    << parts[0].farM << " in (" << nearItem.nearM << ", " << nearItem.farM << ")";
  EXPECT_EQ(s.depth->GetNumberOfClippedClouds(), 0u);
  auto k = s.clouds->GetCounters();
  EXPECT_EQ(k.impostors_regenerated, 2u); // each once, not once per partition
  EXPECT_EQ(k.impostors_drawn, 2u);
  EXPECT_EQ(s.clouds->GetNumberOfTextures(), 2u);
  (void)s.render();
  k = s.clouds->GetCounters();
  EXPECT_EQ(k.impostors_regenerated, 0u); // kept: the eye did not move
  EXPECT_EQ(k.impostors_drawn, 2u);
  // Camera and renderer as they were.
  double range[2];
  s.renderer->GetActiveCamera()->GetClippingRange(range);
  EXPECT_EQ(range[0], NEAR_M);
  EXPECT_EQ(range[1], FAR_M);
  EXPECT_FALSE(s.renderer->GetPreserveColorBuffer());
  EXPECT_FALSE(s.renderer->GetPreserveDepthBuffer());
  // Turned off: one Render with the camera's range.
  s.depth->EnabledOff();
  (void)s.render();
  EXPECT_EQ(s.depth->GetPartitions().size(), 1u);
  EXPECT_EQ(s.clouds->GetCounters().impostors_drawn, 2u);
}

namespace
{
// Median milliseconds of `frames` renders of each scene, interleaved (the machine is shared).
std::pair<double, double> medianFrameMs(Scene& a, Scene& b, int frames)
{
  std::vector<double> ta, tb;
  for (int f = 0; f < frames; ++f)
  {
    for (Scene* s : { &a, &b })
    {
      gContext->renderWindow()->RemoveRenderer(a.renderer);
      gContext->renderWindow()->RemoveRenderer(b.renderer);
      gContext->renderWindow()->AddRenderer(s->renderer);
      const auto t0 = std::chrono::steady_clock::now();
      gContext->renderWindow()->Render();
      gContext->finish();
      const double ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
      (s == &a ? ta : tb).push_back(ms);
    }
  }
  gContext->renderWindow()->AddRenderer(a.renderer);
  auto median = [](std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
  };
  return { median(ta), median(tb) };
}

void addFieldOfClouds(Scene& s, double farthestM)
{
  for (int i = 0; i < 6; ++i)
  {
    const double y = farthestM * (0.3 + 0.7 * i / 5.0);
    s.addCloud({ (i % 2 ? 1.0 : -1.0) * 0.15 * y, y, EYE_Z_M + 200.0 * (i % 3) });
  }
}
} // namespace

TEST(DepthPartitions, NearSceneIsOnePartitionAndUnchanged)
{
  // Far plane 10 km: 1e4 <= R = 16,778 (0.1 % at 24 bits), one partition.
  const glm::dvec3 eye(0.0, 0.0, EYE_Z_M);
  Scene without(false);
  Scene with(true);
  for (Scene* s : { &without, &with })
  {
    addFieldOfClouds(*s, 8000.0);
    s->look(eye, { 0.0, 1000.0, EYE_Z_M - 50.0 }, 60.0);
    s->renderer->GetActiveCamera()->SetClippingRange(NEAR_M, 10000.0);
  }
  gContext->renderWindow()->RemoveRenderer(with.renderer);
  const gltest::Image a = without.render();
  gContext->renderWindow()->RemoveRenderer(without.renderer);
  gContext->renderWindow()->AddRenderer(with.renderer);
  const gltest::Image b = with.render();
  EXPECT_EQ(with.depth->GetPartitions().size(), 1u);
  EXPECT_TRUE(a.rgb == b.rgb) << "the one-partition path changed the image";
  save(b, "near_scene");
  gContext->renderWindow()->AddRenderer(without.renderer);
  const auto [msWithout, msWith] = medianFrameMs(without, with, 15);
  std::cout << "near scene (one partition), median of 15 frames: without the pass " << msWithout
            << " ms, with it " << msWith << " ms, ratio " << msWith / msWithout << "\n";
}

TEST(DepthPartitions, FarSceneFrameTimeOfTwoPartitions)
{
  // Not a bound (the machine is shared): the cost of the second partition, printed.
  const glm::dvec3 eye(0.0, 0.0, EYE_Z_M);
  Scene without(false);
  Scene with(true);
  for (Scene* s : { &without, &with })
  {
    addRidge(s->renderer);
    addFieldOfClouds(*s, RIDGE_Y_M);
    s->look(eye, { 0.0, 1000.0, EYE_Z_M }, 60.0);
  }
  gContext->renderWindow()->RemoveRenderer(with.renderer);
  (void)without.render();
  gContext->renderWindow()->RemoveRenderer(without.renderer);
  gContext->renderWindow()->AddRenderer(with.renderer);
  (void)with.render();
  EXPECT_EQ(with.depth->GetPartitions().size(), 2u);
  gContext->renderWindow()->AddRenderer(without.renderer);
  const auto [msWithout, msWith] = medianFrameMs(without, with, 15);
  std::cout << "far scene (two partitions), median of 15 frames: without the pass " << msWithout
            << " ms, with it " << msWith << " ms, ratio " << msWith / msWithout << "\n";
}

namespace
{
// A terrain mesh: a height field over x in [-60, 60] km, y in [0, 160] km of rolling hills and a
// ridge whose crest runs at y = 100 km; vertex colours from height and a fixed sun (unlit).
vtkSmartPointer<vtkActor> makeTerrain()
{
  constexpr int NX = 121;
  constexpr int NY = 161;
  auto height = [](double x, double y) {
    const double hills = 250.0 * (1.0 + std::sin(x / 6000.0) * std::cos(y / 8000.0));
    const double ridge = 1400.0 * std::exp(-std::pow((y - RIDGE_Y_M) / 2500.0, 2.0)) *
      (0.8 + 0.2 * std::cos(x / 9000.0));
    return hills + ridge;
  };
  vtkNew<vtkPoints> points;
  vtkNew<vtkUnsignedCharArray> colours;
  colours->SetNumberOfComponents(3);
  colours->SetName("colour");
  const glm::dvec3 sun = glm::normalize(glm::dvec3(0.5, -1.0, 0.8));
  for (int j = 0; j < NY; ++j)
  {
    for (int i = 0; i < NX; ++i)
    {
      const double x = -60000.0 + 120000.0 * i / (NX - 1);
      const double y = 160000.0 * j / (NY - 1);
      const double z = height(x, y);
      points->InsertNextPoint(x, y, z);
      const double e = 50.0;
      const glm::dvec3 n = glm::normalize(glm::dvec3(
        -(height(x + e, y) - height(x - e, y)) / (2 * e),
        -(height(x, y + e) - height(x, y - e)) / (2 * e), 1.0));
      const double lit = 0.35 + 0.65 * std::max(0.0, glm::dot(n, sun));
      const double t = std::clamp(z / 1800.0, 0.0, 1.0); // green low, brown high
      const double rgb[3] = { (0.18 + 0.25 * t) * lit, (0.38 - 0.1 * t) * lit, (0.12 + 0.08 * t) * lit };
      for (int c = 0; c < 3; ++c)
      {
        colours->InsertNextValue(static_cast<unsigned char>(std::lround(255.0 * rgb[c])));
      }
    }
  }
  vtkNew<vtkCellArray> cells;
  for (int j = 0; j + 1 < NY; ++j)
  {
    for (int i = 0; i + 1 < NX; ++i)
    {
      const vtkIdType a = j * NX + i;
      const vtkIdType tri1[3] = { a, a + 1, a + NX + 1 };
      const vtkIdType tri2[3] = { a, a + NX + 1, a + NX };
      cells->InsertNextCell(3, tri1);
      cells->InsertNextCell(3, tri2);
    }
  }
  vtkNew<vtkPolyData> mesh;
  mesh->SetPoints(points);
  mesh->SetPolys(cells);
  mesh->GetPointData()->SetScalars(colours);
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(mesh);
  mapper->SetColorModeToDirectScalars();
  mapper->ScalarVisibilityOn();
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  actor->GetProperty()->LightingOff();
  return actor;
}
} // namespace

// Thresholds: the brief's suggestion for llvmpipe goldens (max 24 levels: another CPU's llvmpipe
// rounds a few edge pixels differently; mean 0.5 levels). Measured here: egl and osmesa both
// match the golden exactly.
TEST(DepthPartitions, GoldenCloudsOverTerrain)
{
  const TestCloud far = makeCloud(8.0, 21);
  const TestCloud mid = makeCloud(3.0, 23);
  const TestCloud small = makeCloud(0.6, 22);
  Scene s(true);
  s.renderer->SetBackground(0.45, 0.6, 0.85);
  s.renderer->AddActor(makeTerrain());
  // Near to far: 6 km, 30 km, and two at 100 km, one 600 m in front of the crest (over the
  // ridge), one 600 m behind it (its lower part hidden by the ridge).
  s.clouds->SetExposure(2.0 * EXPOSURE);
  s.addCloud({ 450.0, 6000.0, 900.0 }, small);
  s.addCloud({ -2600.0, 30000.0, 1400.0 }, mid);
  s.addCloud({ -1000.0, RIDGE_Y_M - 600.0, 1800.0 }, far);
  s.addCloud({ 5000.0, RIDGE_Y_M + 600.0, 1800.0 }, far);
  s.look({ 0.0, 0.0, 600.0 }, { 0.0, RIDGE_Y_M, 900.0 }, 10.0);
  const gltest::Image image = s.render();
  EXPECT_EQ(s.depth->GetPartitions().size(), 2u);
  EXPECT_EQ(s.clouds->GetCounters().impostors_drawn, 4u);
  EXPECT_TRUE(gltest::matchesGolden(image, "clouds_over_terrain", { 24, 0.5 }, gOut));
}

TEST(DepthPartitions, TerrainAcrossABoundaryHasNoCrack)
{
  // The ground seen from 100 m, the partition boundary (447 m for [1 m, 200 km]) across the
  // view: the ground drawn in both partitions, clipped at the same plane, meets without a gap
  // (a background pixel between) or a seam (a changed ground colour).
  gltest::Image single, split;
  for (const bool partitions : { false, true })
  {
    Scene s(partitions);
    s.renderer->SetBackground(1.0, 0.0, 1.0);
    s.renderer->AddActor(makeTerrain());
    s.look({ 0.0, 1000.0, 350.0 }, { 0.0, 1500.0, 200.0 }, 60.0);
    (partitions ? split : single) = s.render();
    if (partitions)
    {
      ASSERT_EQ(s.depth->GetPartitions().size(), 2u);
    }
  }
  save(split, "terrain_boundary");
  std::size_t background = 0, differing = 0;
  for (std::size_t p = 0; p < std::size_t(WIDTH) * HEIGHT; ++p)
  {
    const bool magenta = split.rgb[3 * p] == 255 && split.rgb[3 * p + 1] == 0 && split.rgb[3 * p + 2] == 255;
    const bool magentaBefore =
      single.rgb[3 * p] == 255 && single.rgb[3 * p + 1] == 0 && single.rgb[3 * p + 2] == 255;
    background += (magenta && !magentaBefore) ? 1u : 0u;
    differing += maxChannelDiff(single, split, p) > 1 ? 1u : 0u;
  }
  std::cout << "terrain across the boundary: new background pixels " << background
            << ", pixels differing by more than 1 level " << differing << "\n";
  EXPECT_EQ(background, 0u);
  // Colours interpolated over a clipped triangle round by at most one level (0 tolerated here:
  // a seam would be a row of pixels, ~WIDTH of them).
  EXPECT_LT(differing, std::size_t(WIDTH / 4));
}

int main(int argc, char** argv)
{
  return gltest::runGlTests(argc, argv, "gl_depth_partition_test", WIDTH, HEIGHT, gContext, gOut);
}
