// GL test of split impostors (issue #7 item 4, DESIGN.md §2 "Objects in clouds";
// SplitImpostor.h, integration/src/SplitImpostors.h): an opaque aircraft (two vtkCubeSource
// boxes, fuselage and wings, unlit) inside, behind and in front of a cloud drawn as an impostor
// (mode impostors), seen from above. Goldens of the three frames (tests/baselines/split_*.png),
// and measured:
//  - in front: the aircraft's pixels equal the aircraft-only frame (the cloud's quad is behind it
//    and fails the depth test there);
//  - behind: where the cloud is dense (its opacity >= 0.95, from the cloud over two backgrounds)
//    the aircraft's pixels are the cloud-only frame's;
//  - inside: the cloud is split (split_clouds 1, two quads, two captures); the aircraft is partly
//    veiled: its pixels differ from the aircraft-only frame, less than behind the cloud; the
//    split frame agrees with the splat rendering of the same frame (each particle depth-tested)
//    within a stated PSNR, better than the whole impostor does (no objects given to the pass);
//  - the pair is kept while the aircraft moves within the split tolerance and captured again
//    past it; its textures go when the aircraft leaves the cloud; splat clouds are never split;
//  - AddObject(prop) (the prop's bounds read each frame) draws what SetObjects does;
//  - split frames leave the GL state as they found it.
//
//   gl_split_impostors_test --backend egl|osmesa [--out DIR]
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
#include <vtkAssembly.h>
#include <vtkCamera.h>
#include <vtkCubeSource.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkOpenGLRenderWindow.h>
#include <vtkOpenGLState.h>
#include <vtkRenderPass.h>
#include <vtkRenderState.h>
#include <vtkRenderStepsPass.h>
#include <vtk_glew.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>

#include "cloudlayer/CloudBuilder.h"
#include "cloudlayer/Errors.h"
#include "cloudlayer/ForwardScattering.h"
#include "cloudlayer/ImageMetrics.h"
#include "cloudlayer/SplitImpostor.h"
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

cloudlayer::vtk::RenderContext* gContext = nullptr;
std::filesystem::path gOut;

// The golden thresholds of the brief: llvmpipe on another CPU rounds a few pixels differently.
const gltest::GoldenThresholds GOLDEN{ 24, 0.5 };

glm::dvec3 dirAt(double elevationDeg, double azimuthDeg)
{
  const double e = elevationDeg * DEG;
  const double a = azimuthDeg * DEG;
  return { std::cos(e) * std::sin(a), std::cos(e) * std::cos(a), std::sin(e) };
}

const glm::dvec3 SUN = dirAt(40.0, 200.0);

// One cumulus humilis (1,500 particles, seed 7: the effects test's cloud) centred at 1,500 m.
struct TheCloud
{
  Particles particles;
  PhaseFunction phase = PhaseFunction::cloudDroplets();
  std::vector<glm::vec3> incident;
  OrientedBox bounds; // world
  glm::dvec3 origin{ 0.0 };
  double radiusM = 0.0;
};

const TheCloud& theCloud()
{
  static const TheCloud c = []
  {
    TheCloud x;
    CloudBuildOptions options;
    options.type = CloudType::CumulusHumilis;
    options.seed = 7;
    options.particleCount = 1500;
    x.particles = buildCloud(options);
    ForwardScatteringSettings s;
    s.phase = x.phase;
    x.incident = computeForwardScattering(x.particles, SUN, s).incident;
    x.bounds = fitBounds(x.particles);
    x.radiusM = x.bounds.boundingRadiusM();
    const glm::dvec3 at(0.0, 0.0, 1500.0);
    x.origin = at - x.bounds.centre;
    x.bounds.centre = at;
    return x;
  }();
  return c;
}

// The aircraft, sized to the cloud so it covers enough pixels: fuselage along y, wings along x,
// flat in z (the camera looks down -z).
struct AircraftShape
{
  glm::dvec3 fuselageHalf, wingHalf;
};

AircraftShape aircraftShape()
{
  const double r = theCloud().radiusM;
  return { { 0.035 * r, 0.3 * r, 0.015 * r }, { 0.28 * r, 0.06 * r, 0.008 * r } };
}

// The aircraft's box (the union of its two boxes) centred at `at`.
OrientedBox aircraftBox(const glm::dvec3& at)
{
  const AircraftShape a = aircraftShape();
  OrientedBox b;
  b.centre = at;
  b.halfExtentsM = glm::max(a.fuselageHalf, a.wingHalf);
  return b;
}

// Where the aircraft flies: inside (in the cloud's upper half, 40% of the box's half height above
// its centre: seen from above, the veil in front of it is thinner than the whole cloud behind
// which it is hidden), behind (below the cloud's box, seen from above) and in front (above it),
// both 5% of the radius clear of the box.
glm::dvec3 insideAt()
{
  const OrientedBox& b = theCloud().bounds;
  return b.centre + glm::dvec3(0.0, 0.0, 0.4 * b.halfExtentsM.z);
}
glm::dvec3 behindAt()
{
  // Also 0.3 R to the side, so that a wing reaches out past the cloud's edge (seen there).
  const OrientedBox& b = theCloud().bounds;
  return b.centre +
         glm::dvec3(0.3 * theCloud().radiusM,
           0.0,
           -(b.halfExtentsM.z + aircraftShape().fuselageHalf.z + 0.05 * theCloud().radiusM));
}
glm::dvec3 frontAt()
{
  const OrientedBox& b = theCloud().bounds;
  return b.centre +
         glm::dvec3(
           0.0, 0.0, b.halfExtentsM.z + aircraftShape().fuselageHalf.z + 0.05 * theCloud().radiusM);
}

// Every setting pinned (the goldens depend on them).
CloudPassSettings pinnedSettings(CloudPassMode mode)
{
  CloudPassSettings s;
  s.mode = mode;
  s.impostorToleranceDeg = 0.125;
  s.minImpostorResolution = 16;
  s.maxImpostorResolution = 512;
  s.textureMemoryCapBytes = 64ull << 20;
  s.regenerationPixelBudget = 1024ull * 1024ull;
  s.switchDistanceM = 200.0;
  s.hysteresisM = 50.0;
  s.crossFadeSeconds = 0.0;
  s.nearFadeDistanceM = 0.0;
  s.nearOffscreenScale = 1.0;
  s.outOfViewFrames = 100;
  s.splitToleranceM = 5.0;
  s.impostorReplaceFadeSeconds = 0.0; // a re-capture replaces at once (counted per frame here)
  s.firstCapturePixelBudget = 0;      // one budget for every capture
  return s;
}

struct Scene
{
  vtkNew<vtkRenderer> renderer;
  vtkNew<vtkCloudLayerPass> clouds;
  vtkNew<vtkCubeSource> fuselageSource, wingSource;
  vtkNew<vtkPolyDataMapper> fuselageMapper, wingMapper;
  vtkNew<vtkActor> fuselage, wing;
  vtkNew<vtkAssembly> aircraft;

  Scene(CloudPassMode mode, bool withCloud, bool withAircraft)
  {
    renderer->SetBackground(0.0, 0.0, 0.0);
    gContext->renderWindow()->AddRenderer(renderer);
    clouds->InstallInto(renderer);
    clouds->SetSettings(pinnedSettings(mode));
    clouds->SetFrameSeconds(1.0 / 30.0);
    clouds->SetExposure(60.0);
    if (withCloud)
    {
      clouds->AddCloud(
        theCloud().particles, theCloud().incident, theCloud().phase, SUN, theCloud().origin);
    }
    const AircraftShape a = aircraftShape();
    fuselageSource->SetXLength(2.0 * a.fuselageHalf.x);
    fuselageSource->SetYLength(2.0 * a.fuselageHalf.y);
    fuselageSource->SetZLength(2.0 * a.fuselageHalf.z);
    wingSource->SetXLength(2.0 * a.wingHalf.x);
    wingSource->SetYLength(2.0 * a.wingHalf.y);
    wingSource->SetZLength(2.0 * a.wingHalf.z);
    fuselageMapper->SetInputConnection(fuselageSource->GetOutputPort());
    wingMapper->SetInputConnection(wingSource->GetOutputPort());
    fuselage->SetMapper(fuselageMapper);
    wing->SetMapper(wingMapper);
    for (vtkActor* actor : { fuselage.Get(), wing.Get() })
    {
      actor->GetProperty()->LightingOff(); // flat colours: the pixels compare exactly
    }
    fuselage->GetProperty()->SetColor(0.85, 0.2, 0.1);
    wing->GetProperty()->SetColor(0.2, 0.35, 0.9);
    aircraft->AddPart(fuselage);
    aircraft->AddPart(wing);
    aircraft->SetVisibility(withAircraft);
    renderer->AddActor(aircraft);
  }
  ~Scene() { gContext->renderWindow()->RemoveRenderer(renderer); }
  Scene(const Scene&) = delete;
  Scene& operator=(const Scene&) = delete;

  // The aircraft at `at`; `tell`: give its box to the pass (SetObjects).
  void placeAircraft(const glm::dvec3& at, bool tell)
  {
    aircraft->SetPosition(at.x, at.y, at.z);
    const OrientedBox box = aircraftBox(at);
    clouds->SetObjects(
      tell ? std::span<const OrientedBox>(&box, 1) : std::span<const OrientedBox>());
  }

  gltest::Image render(const glm::dvec3& background = glm::dvec3(0.0))
  {
    renderer->SetBackground(background.x, background.y, background.z);
    const OrientedBox& b = theCloud().bounds;
    const glm::dvec3 eye = b.centre + glm::dvec3(0.0, 0.0, 1.7 * theCloud().radiusM);
    vtkCamera* camera = renderer->GetActiveCamera();
    camera->SetPosition(eye.x, eye.y, eye.z);
    camera->SetFocalPoint(b.centre.x, b.centre.y, b.centre.z);
    camera->SetViewUp(0.0, 1.0, 0.0);
    camera->SetViewAngle(55.0);
    camera->SetClippingRange(1.0, 20000.0);
    gContext->renderWindow()->Render();
    gContext->finish();
    return cloudlayer::vtk::readFrame(gContext->renderWindow());
  }
};

// Pixels where the aircraft-only frame shows the aircraft (any channel above 8 levels on black).
std::vector<std::size_t> aircraftPixels(const gltest::Image& aircraftOnly)
{
  std::vector<std::size_t> out;
  for (std::size_t p = 0; p * 3 < aircraftOnly.rgb.size(); ++p)
  {
    const std::uint8_t* c = &aircraftOnly.rgb[3 * p];
    if (std::max({ c[0], c[1], c[2] }) > 8)
    {
      out.push_back(p);
    }
  }
  return out;
}

struct Difference
{
  double mean = 0.0; // levels, over the pixels' channels
  int max = 0;
};

Difference differenceOver(const gltest::Image& a,
  const gltest::Image& b,
  const std::vector<std::size_t>& pixels)
{
  Difference d;
  double sum = 0.0;
  for (const std::size_t p : pixels)
  {
    for (int k = 0; k < 3; ++k)
    {
      const int v = std::abs(int(a.rgb[3 * p + k]) - int(b.rgb[3 * p + k]));
      sum += v;
      d.max = std::max(d.max, v);
    }
  }
  d.mean = pixels.empty() ? 0.0 : sum / (3.0 * double(pixels.size()));
  return d;
}

// The frames every test compares with, rendered once.
struct References
{
  gltest::Image aircraftOnly; // no cloud (the aircraft at the given place)
  gltest::Image cloudOnly;    // no aircraft, black background
  gltest::Image cloudOnGrey;  // no aircraft, background grey 0.4 (for the cloud's opacity)
  std::vector<std::size_t> mask;
};

References references(const glm::dvec3& at)
{
  References r;
  {
    Scene s(CloudPassMode::Impostors, false, true);
    s.placeAircraft(at, true);
    r.aircraftOnly = s.render();
  }
  {
    Scene s(CloudPassMode::Impostors, true, false);
    r.cloudOnly = s.render();
    r.cloudOnGrey = s.render(glm::dvec3(0.4));
  }
  r.mask = aircraftPixels(r.aircraftOnly);
  return r;
}

// The cloud's opacity at pixel p from the two backgrounds: over grey g the frame is
// C + (1 - alpha) g, over black C, so alpha = 1 - (grey - black) / g (per channel, the mean).
double cloudOpacity(const References& r, std::size_t p)
{
  double t = 0.0;
  for (int k = 0; k < 3; ++k)
  {
    t +=
      (double(r.cloudOnGrey.rgb[3 * p + k]) - double(r.cloudOnly.rgb[3 * p + k])) / (0.4 * 255.0);
  }
  return 1.0 - t / 3.0;
}

void save(const gltest::Image& image, const std::string& name)
{
  if (!gOut.empty())
  {
    cloudlayer::vtk::writePng(image, gOut / (name + ".png"));
  }
}
} // namespace

TEST(SplitImpostors, AircraftInFrontOfACloudIsNotVeiled)
{
  const References ref = references(frontAt());
  ASSERT_GT(ref.mask.size(), 1000u) << "the aircraft must cover enough pixels";
  {
    std::vector<float> r = theCloud().particles.radiusM;
    std::sort(r.begin(), r.end());
    std::cout << "the cloud: " << r.size() << " particles, radius min " << r.front() << " median "
              << r[r.size() / 2] << " m; bounding radius " << theCloud().radiusM
              << " m; split tolerance " << DEFAULT_SPLIT_TOLERANCE_M << " m\n";
    // The split tolerance's premise (SplitImpostor.h): well under a particle's size.
    EXPECT_LT(DEFAULT_SPLIT_TOLERANCE_M, 0.5 * r[r.size() / 2]);
  }
  Scene s(CloudPassMode::Impostors, true, true);
  s.placeAircraft(frontAt(), true);
  const gltest::Image frame = s.render();
  const CloudPassCounters k = s.clouds->GetCounters();
  EXPECT_EQ(k.split_clouds, 0u); // the aircraft is outside the cloud's bounds
  EXPECT_EQ(k.impostors_drawn, 1u);
  EXPECT_EQ(k.impostors_regenerated, 1u); // no extra capture
  EXPECT_TRUE(gltest::matchesGolden(frame, "split_aircraft_front", GOLDEN, gOut));
  // The cloud's quad lies behind the aircraft: the depth test keeps the aircraft's pixels as
  // they are (exactly; 2 levels for a rounding difference in the blend of an edge pixel).
  const Difference front = differenceOver(frame, ref.aircraftOnly, ref.mask);
  const Difference cloud = differenceOver(ref.cloudOnly, ref.aircraftOnly, ref.mask);
  std::cout << "in front: aircraft pixels " << ref.mask.size() << ", against the aircraft-only "
            << "frame mean " << front.mean << " max " << front.max << " levels (cloud-only "
            << "frame there: mean " << cloud.mean << ")\n";
  EXPECT_LE(front.max, 2);
  EXPECT_GT(cloud.mean, 20.0) << "the cloud must lie behind the aircraft's pixels";
}

TEST(SplitImpostors, AircraftBehindACloudIsHiddenWhereItIsDense)
{
  const References ref = references(behindAt());
  Scene s(CloudPassMode::Impostors, true, true);
  s.placeAircraft(behindAt(), true);
  const gltest::Image frame = s.render();
  const CloudPassCounters k = s.clouds->GetCounters();
  EXPECT_EQ(k.split_clouds, 0u);
  EXPECT_EQ(k.impostors_drawn, 1u);
  EXPECT_TRUE(gltest::matchesGolden(frame, "split_aircraft_behind", GOLDEN, gOut));
  // Over the aircraft's pixels where the cloud's opacity is >= 0.95 the frame is the cloud-only
  // frame up to (1 - alpha) of the aircraft: at most 5% of 255 = 12.75 levels, plus 2 for
  // rounding.
  std::vector<std::size_t> dense;
  for (const std::size_t p : ref.mask)
  {
    if (cloudOpacity(ref, p) >= 0.95)
    {
      dense.push_back(p);
    }
  }
  const Difference hidden = differenceOver(frame, ref.cloudOnly, dense);
  const Difference seen = differenceOver(ref.aircraftOnly, ref.cloudOnly, dense);
  std::cout << "behind: " << dense.size() << " of " << ref.mask.size()
            << " aircraft pixels under dense cloud; there against the cloud-only frame mean "
            << hidden.mean << " max " << hidden.max << " levels (the aircraft alone: mean "
            << seen.mean << ")\n";
  ASSERT_GT(dense.size(), ref.mask.size() / 4) << "the cloud must be dense over the aircraft";
  EXPECT_LE(hidden.max, 15);
  EXPECT_GT(seen.mean, 5.0 * std::max(hidden.mean, 1.0));
}

TEST(SplitImpostors, AircraftInsideACloudIsSplitAndPartlyVeiled)
{
  const References ref = references(insideAt());
  // Behind the cloud, for the comparison (the same aircraft pixels are not needed: the mean
  // over each case's own mask).
  const References refBehind = references(behindAt());
  gltest::Image behind;
  {
    Scene s(CloudPassMode::Impostors, true, true);
    s.placeAircraft(behindAt(), true);
    behind = s.render();
  }
  Scene s(CloudPassMode::Impostors, true, true);
  s.placeAircraft(insideAt(), true);
  const gltest::Image frame = s.render();
  const CloudPassCounters k = s.clouds->GetCounters();
  EXPECT_EQ(k.split_clouds, 1u);
  EXPECT_EQ(k.impostors_drawn, 2u);               // far part and near part
  EXPECT_EQ(k.impostors_regenerated, 2u);         // each captured from its own particles
  EXPECT_EQ(s.clouds->GetNumberOfTextures(), 2u); // the whole impostor is not captured
  EXPECT_EQ(s.clouds->GetCloudImpostorResolution(0), 0);
  EXPECT_TRUE(gltest::matchesGolden(frame, "split_aircraft_inside", GOLDEN, gOut));
  // The same frame again: kept.
  (void)s.render();
  EXPECT_EQ(s.clouds->GetCounters().impostors_regenerated, 0u);
  EXPECT_EQ(s.clouds->GetCounters().split_clouds, 1u);

  const Difference inside = differenceOver(frame, ref.aircraftOnly, ref.mask);
  const Difference hidden = differenceOver(behind, refBehind.aircraftOnly, refBehind.mask);
  std::cout << "inside: aircraft pixels against the aircraft-only frame mean " << inside.mean
            << " max " << inside.max << " levels; behind the cloud mean " << hidden.mean << "\n";
  // Veiled by the near part: it differs (by more than rounding: 3 levels mean) ...
  EXPECT_GT(inside.mean, 3.0);
  // ... but less than behind the whole cloud.
  EXPECT_LT(inside.mean, hidden.mean);

  // The splat rendering of the same frame (every particle depth-tested against the aircraft)
  // is the reference; the whole impostor (no object told to the pass) is cut by the aircraft
  // at its quad through the cloud's centre.
  gltest::Image splats, whole;
  {
    Scene r(CloudPassMode::Splats, true, true);
    r.placeAircraft(insideAt(), true);
    splats = r.render();
    EXPECT_EQ(r.clouds->GetCounters().split_clouds, 0u); // splat clouds are not split
    EXPECT_EQ(r.clouds->GetCounters().splat_clouds, 1u);
  }
  {
    Scene w(CloudPassMode::Impostors, true, true);
    w.placeAircraft(insideAt(), false);
    whole = w.render();
    EXPECT_EQ(w.clouds->GetCounters().split_clouds, 0u);
  }
  save(splats, "split_inside_splats");
  save(whole, "split_inside_whole_impostor");
  const double splitDb = psnrDb(frame.view(), splats.view());
  const double wholeDb = psnrDb(whole.view(), splats.view());
  const Difference splitOnAircraft = differenceOver(frame, splats, ref.mask);
  const Difference wholeOnAircraft = differenceOver(whole, splats, ref.mask);
  std::cout << "inside, against splats: split impostor " << splitDb << " dB (aircraft pixels "
            << "mean " << splitOnAircraft.mean << " levels), whole impostor " << wholeDb
            << " dB (aircraft pixels mean " << wholeOnAircraft.mean << " levels)\n";
  // 35 dB: the impostor targets of the standard flyby's outside segment (CONTRACTS.md §8).
  EXPECT_GE(splitDb, 35.0);
  EXPECT_GT(splitDb, wholeDb);
  EXPECT_LT(splitOnAircraft.mean, wholeOnAircraft.mean);
}

TEST(SplitImpostors, PairIsKeptWithinTheSplitToleranceAndGoesWithTheObject)
{
  Scene s(CloudPassMode::Impostors, true, true);
  s.placeAircraft(insideAt(), true);
  (void)s.render();
  EXPECT_EQ(s.clouds->GetCounters().impostors_regenerated, 2u);
  // Across the view (in the split plane) by 20 m, and along it by 3 m (< 5 m): kept; the quads
  // follow the aircraft's box.
  s.placeAircraft(insideAt() + glm::dvec3(20.0, -10.0, 3.0), true);
  (void)s.render();
  EXPECT_EQ(s.clouds->GetCounters().impostors_regenerated, 0u);
  EXPECT_EQ(s.clouds->GetCounters().split_clouds, 1u);
  // Along the view by 6 m from the captured plane: captured again.
  s.placeAircraft(insideAt() + glm::dvec3(20.0, -10.0, -6.0), true);
  (void)s.render();
  EXPECT_EQ(s.clouds->GetCounters().impostors_regenerated, 2u);
  // Out of the cloud: no split; the whole impostor is captured, the pair's textures deleted.
  s.placeAircraft(frontAt(), true);
  (void)s.render();
  const CloudPassCounters k = s.clouds->GetCounters();
  EXPECT_EQ(k.split_clouds, 0u);
  EXPECT_EQ(k.impostors_regenerated, 1u);
  EXPECT_EQ(s.clouds->GetNumberOfTextures(), 1u);
  const int res = s.clouds->GetCloudImpostorResolution(0);
  EXPECT_EQ(k.texture_bytes, std::uint64_t(4) * std::uint64_t(res) * std::uint64_t(res));
  // And back in, then the objects removed.
  s.placeAircraft(insideAt(), true);
  (void)s.render();
  EXPECT_EQ(s.clouds->GetCounters().split_clouds, 1u);
  EXPECT_EQ(s.clouds->GetNumberOfTextures(), 3u); // the whole impostor stays in the pool
  s.clouds->RemoveAllObjects();
  (void)s.render();
  EXPECT_EQ(s.clouds->GetCounters().split_clouds, 0u);
  EXPECT_EQ(s.clouds->GetNumberOfTextures(), 1u);
}

TEST(SplitImpostors, PropBoundsDrawWhatTheExplicitBoxDraws)
{
  gltest::Image byBox, byProp;
  {
    Scene s(CloudPassMode::Impostors, true, true);
    s.placeAircraft(insideAt(), true);
    byBox = s.render();
  }
  {
    Scene s(CloudPassMode::Impostors, true, true);
    s.placeAircraft(insideAt(), false);
    s.clouds->AddObject(s.aircraft);
    byProp = s.render();
    EXPECT_EQ(s.clouds->GetCounters().split_clouds, 1u);
    // A hidden prop is no object.
    s.aircraft->SetVisibility(false);
    (void)s.render();
    EXPECT_EQ(s.clouds->GetCounters().split_clouds, 0u);
  }
  // The assembly's bounds are the union of its two boxes, the explicit box's (up to VTK's
  // float bounds).
  EXPECT_GE(psnrDb(byProp.view(), byBox.view()), 60.0);
  EXPECT_THROW(
    {
      vtkNew<vtkCloudLayerPass> p;
      OrientedBox bad;
      bad.halfExtentsM = glm::dvec3(-1.0, 1.0, 1.0);
      p->SetObjects(std::span<const OrientedBox>(&bad, 1));
    },
    InputError);
}

// The cost of a split, printed for the report (frame wall time, Render + glFinish, medians of
// 15 frames each, llvmpipe; not a threshold: the machine is shared): frames that capture (a
// shading change every frame) and frames that keep, split against whole. Asserted: the capture
// counts of each kind of frame.
TEST(SplitImpostors, SplitCostPerFrame)
{
  const auto median = [](std::vector<double> v)
  {
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
  };
  double ms[2][2] = { { 0, 0 }, { 0, 0 } }; // [split][capturing]
  for (const bool split : { false, true })
  {
    Scene s(CloudPassMode::Impostors, true, true);
    s.placeAircraft(insideAt(), split);
    (void)s.render();
    for (const bool capturing : { true, false })
    {
      std::vector<double> t;
      for (int i = 0; i < 15; ++i)
      {
        if (capturing)
        {
          s.clouds->MarkCloudShadingChanged(0);
        }
        const auto start = std::chrono::steady_clock::now();
        (void)s.render();
        const double wallMs =
          std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
            .count();
        const CloudPassCounters k = s.clouds->GetCounters();
        EXPECT_EQ(k.impostors_regenerated, capturing ? (split ? 2u : 1u) : 0u);
        EXPECT_EQ(k.split_clouds, split ? 1u : 0u);
        t.push_back(wallMs);
      }
      ms[split][capturing] = median(t);
    }
  }
  std::cout << "frame ms (Render + finish + read back), medians of 15 frames at " << WIDTH << "x"
            << HEIGHT << ": capturing whole " << ms[0][1] << ", split " << ms[1][1] << " (ratio "
            << ms[1][1] / ms[0][1] << "); kept whole " << ms[0][0] << ", split " << ms[1][0]
            << " (ratio " << ms[1][0] / ms[0][0] << ")\n";
}

namespace
{
// The GL state the pass must put back (a subset of gl_cloud_layer_test's snapshot: what the
// split captures and quads touch).
struct StateSnapshot
{
  GLboolean blend = 0, depthTest = 0, depthMask = 0, scissor = 0;
  GLint depthFunc = 0, srcRgb = 0, dstRgb = 0, program = 0, vao = 0, arrayBuffer = 0;
  GLint drawFbo = 0, readFbo = 0, activeTexture = 0, texture = 0;
  GLint viewport[4] = { 0, 0, 0, 0 };

  static StateSnapshot take()
  {
    StateSnapshot s;
    s.blend = glIsEnabled(GL_BLEND);
    s.depthTest = glIsEnabled(GL_DEPTH_TEST);
    s.scissor = glIsEnabled(GL_SCISSOR_TEST);
    glGetBooleanv(GL_DEPTH_WRITEMASK, &s.depthMask);
    glGetIntegerv(GL_DEPTH_FUNC, &s.depthFunc);
    glGetIntegerv(GL_BLEND_SRC_RGB, &s.srcRgb);
    glGetIntegerv(GL_BLEND_DST_RGB, &s.dstRgb);
    glGetIntegerv(GL_CURRENT_PROGRAM, &s.program);
    glGetIntegerv(GL_VERTEX_ARRAY_BINDING, &s.vao);
    glGetIntegerv(GL_ARRAY_BUFFER_BINDING, &s.arrayBuffer);
    glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &s.drawFbo);
    glGetIntegerv(GL_READ_FRAMEBUFFER_BINDING, &s.readFbo);
    glGetIntegerv(GL_ACTIVE_TEXTURE, &s.activeTexture);
    glGetIntegerv(GL_TEXTURE_BINDING_2D, &s.texture);
    glGetIntegerv(GL_VIEWPORT, s.viewport);
    return s;
  }
  bool operator==(const StateSnapshot& o) const
  {
    return blend == o.blend && depthTest == o.depthTest && depthMask == o.depthMask &&
           scissor == o.scissor && depthFunc == o.depthFunc && srcRgb == o.srcRgb &&
           dstRgb == o.dstRgb && program == o.program && vao == o.vao &&
           arrayBuffer == o.arrayBuffer && drawFbo == o.drawFbo && readFbo == o.readFbo &&
           activeTexture == o.activeTexture && texture == o.texture &&
           std::equal(viewport, viewport + 4, o.viewport);
  }
};

// Wraps the cloud pass: sets a state unlike the pass's own, snapshots it around the pass.
class ProbePass : public vtkRenderPass
{
public:
  static ProbePass* New();
  vtkTypeMacro(ProbePass, vtkRenderPass);
  vtkSmartPointer<vtkRenderPass> delegate;
  StateSnapshot before, after;

  void Render(const vtkRenderState* s) override
  {
    auto* win = vtkOpenGLRenderWindow::SafeDownCast(s->GetRenderer()->GetRenderWindow());
    vtkOpenGLState* state = win->GetState();
    vtkOpenGLState::ScopedglEnableDisable blendSaver(state, GL_BLEND);
    vtkOpenGLState::ScopedglEnableDisable depthSaver(state, GL_DEPTH_TEST);
    vtkOpenGLState::ScopedglBlendFuncSeparate blendFuncSaver(state);
    vtkOpenGLState::ScopedglDepthMask depthMaskSaver(state);
    vtkOpenGLState::ScopedglDepthFunc depthFuncSaver(state);
    state->vtkglDisable(GL_BLEND);
    state->vtkglBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ZERO, GL_ONE);
    state->vtkglEnable(GL_DEPTH_TEST);
    state->vtkglDepthMask(GL_TRUE);
    state->vtkglDepthFunc(GL_LESS);
    before = StateSnapshot::take();
    delegate->Render(s);
    after = StateSnapshot::take();
  }

protected:
  ProbePass() = default;
  ~ProbePass() override = default;
};
vtkStandardNewMacro(ProbePass);
} // namespace

TEST(SplitImpostors, SplitFramesLeaveTheGLStateAsFound)
{
  Scene s(CloudPassMode::Impostors, true, true);
  vtkNew<vtkRenderStepsPass> steps;
  s.clouds->SetTranslucentPass(steps->GetTranslucentPass());
  vtkNew<ProbePass> probe;
  probe->delegate = s.clouds.Get();
  steps->SetTranslucentPass(probe);
  s.renderer->SetPass(steps);
  s.placeAircraft(insideAt(), true);
  // A capture frame, a kept frame, and a recapture past the tolerance.
  for (const double dz : { 0.0, 0.0, -6.0 })
  {
    s.placeAircraft(insideAt() + glm::dvec3(0.0, 0.0, dz), true);
    (void)s.render();
    EXPECT_EQ(s.clouds->GetCounters().split_clouds, 1u);
    EXPECT_TRUE(probe->after == probe->before) << "dz " << dz;
    EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
  }
  // Released with the context current: no texture left.
  s.clouds->ReleaseGraphicsResources(gContext->renderWindow());
  EXPECT_EQ(s.clouds->GetNumberOfTextures(), 0u);
}

int main(int argc, char** argv)
{
  return gltest::runGlTests(argc, argv, "gl_split_impostors_test", WIDTH, HEIGHT, gContext, gOut);
}
