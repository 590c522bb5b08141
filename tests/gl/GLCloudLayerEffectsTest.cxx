// GL test of issue #8 part 3's proof: an effect the plan leaves out does zero work in
// vtkCloudLayerPass, and one it keeps does, asserted through GetCounters() (CONTRACTS.md §7).
// Each test builds the effect plan (planEffects) of a small constructed scene whose clouds are
// the pass's clouds (a layer band holding them, the camera track the frames fly), turns it into
// the pass's settings (cloudPassSettingsForPlan) or the re-shade policy (reshadePolicyForPlan),
// renders the frames and checks the counters of every frame:
//  (a) a track that never comes near a cloud: plan fly_through_splats off -> mode impostors ->
//      splat_clouds 0 and particles_splatted 0 on every frame, impostors_drawn > 0;
//  (b) a track through a cloud: fly_through_splats on -> mode auto -> splat_clouds > 0 on the
//      frames inside it, 0 on those far from every cloud;
//  (c) no object: split_impostors off -> split_clouds 0 (and (h): with an object in a cloud,
//      split_clouds > 0);
//  (d) a static camera and sun: after the first frame impostors_regenerated 0, sorts 0,
//      reshades not growing; the same static camera inside a cloud sorts once;
//  (e) a sun moving less than the re-shade threshold over the span: plan reshading off -> no
//      SetCloudIncident -> reshades 0 and no capture; more: re-shades > 0, each followed by the
//      clouds' captures;
//  (f) clouds out of view: no capture, no quad, no texture for them; in view again: captured;
//  (g) a plan made with the pass's splat reach (splatReachBeyondBoundsM: the sphere the pass
//      cannot frame an impostor from reaches past the bounds) as its switch distance: "off"
//      means zero splats; between 200 m and the reach the plan keeps the fly-through and the
//      pass does splat;
//  (h) sheet_fog: a track in a stratus sheet keeps the sheets' fog (drawn every frame); one
//      above it leaves it out (sheetFog false, no fog drawn).
//  (h) an object outside every cloud: plan split_impostors off, split_clouds 0 and no extra
//      capture; inside a cloud: on, split_clouds 1.
//
//   gl_cloud_layer_effects_test --backend egl|osmesa
#include <filesystem>
#include <algorithm>
#include <cmath>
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
#include "cloudlayer/CloudPassPlan.h"
#include "cloudlayer/CloudSheetTiles.h"
#include "cloudlayer/EffectPlan.h"
#include "cloudlayer/ForwardScattering.h"
#include "cloudlayer/vtk/RenderContext.h"
#include "cloudlayer/vtk/vtkCloudLayerPass.h"

#include "GLTestImages.h"

namespace
{
using namespace cloudlayer;
constexpr int SIZE = 128;
constexpr double DEG = M_PI / 180.0;
constexpr double FPS = 30.0;

cloudlayer::vtk::RenderContext* gContext = nullptr;

glm::dvec3 dirAt(double elevationDeg, double azimuthDeg)
{
  const double e = elevationDeg * DEG;
  const double a = azimuthDeg * DEG;
  return { std::cos(e) * std::sin(a), std::cos(e) * std::cos(a), std::sin(e) };
}

// Three cumulus humilis clouds (the layer pass test's cloud, 1,500 particles) with their centres
// at 1,500 m, spread over 2.7 km, in ENU metres at a sea-level origin (so z is the height MSL
// within 1 m over these distances: the Earth's drop is d^2 / 2R = 0.6 m at 2.7 km).
struct Field
{
  Particles particles;
  PhaseFunction phase = PhaseFunction::cloudDroplets();
  OrientedBox localBounds;
  std::vector<glm::dvec3> origins;
  std::vector<OrientedBox> bounds; // world
  double radiusM = 0.0;            // of the box's bounding sphere
  double bandBaseM = 0.0, bandTopM = 0.0;
};

const Field& field()
{
  static const Field f = [] {
    Field x;
    CloudBuildOptions options;
    options.type = CloudType::CumulusHumilis;
    options.seed = 7;
    options.particleCount = 1500;
    x.particles = buildCloud(options);
    x.localBounds = fitBounds(x.particles);
    x.radiusM = x.localBounds.boundingRadiusM();
    const glm::dvec3 c = x.localBounds.centre;
    for (const glm::dvec3 at : { glm::dvec3(0, 0, 1500), glm::dvec3(1500, 400, 1500),
           glm::dvec3(-1200, 900, 1500) })
    {
      x.origins.push_back(at - c);
      OrientedBox b = x.localBounds;
      b.centre = at;
      x.bounds.push_back(b);
    }
    x.bandBaseM = 1500.0 - x.localBounds.halfExtentsM.z - 1.0;
    x.bandTopM = 1500.0 + x.localBounds.halfExtentsM.z + 1.0;
    return x;
  }();
  return f;
}

std::vector<glm::vec3> incidentFor(const glm::dvec3& toSun)
{
  ForwardScatteringSettings s;
  s.phase = field().phase;
  return computeForwardScattering(field().particles, toSun, s).incident;
}

const glm::dvec3 SUN = dirAt(40.0, 200.0);

struct Frame
{
  glm::dvec3 eye, target;
};

// The plan's inputs for the field and a track of frames at FPS, the sun still at SUN (or the
// given samples). Region everywhere, band [bandBase, bandTop], no objects.
EffectPlanInputs planInputs(const std::vector<Frame>& frames, std::vector<SkySample> sky = {})
{
  EffectPlanInputs in;
  in.origin = { 47.0, 11.0, 0.0 };
  in.durationS = std::max(1.0, double(frames.size())) / FPS;
  PlanLayer l;
  l.type = CloudType::CumulusHumilis;
  l.baseMslM = field().bandBaseM;
  l.topMslM = field().bandTopM;
  in.layers = { l };
  if (sky.empty())
  {
    sky = { { 0.0, SUN, dirAt(-40.0, 90.0), 0.0 }, { in.durationS, SUN, dirAt(-40.0, 90.0), 0.0 } };
  }
  in.sky = sky;
  std::vector<CameraSample> track;
  for (std::size_t i = 0; i < frames.size(); ++i)
  {
    track.push_back({ double(i) / FPS, frames[i].eye });
  }
  in.camera = track;
  in.thresholds.reshadeAngleDeg = DEFAULT_RESHADE_THRESHOLD_DEG;
  return in;
}

struct PassScene
{
  vtkNew<vtkRenderer> renderer;
  vtkNew<vtkCloudLayerPass> clouds;

  explicit PassScene(const CloudPassSettings& settings)
  {
    renderer->SetBackground(0.0, 0.0, 0.0);
    gContext->renderWindow()->AddRenderer(renderer);
    clouds->InstallInto(renderer);
    clouds->SetSettings(settings);
    clouds->SetFrameSeconds(1.0 / FPS);
    clouds->SetExposure(30.0);
    const std::vector<glm::vec3> incident = incidentFor(SUN);
    for (const glm::dvec3& o : field().origins)
    {
      clouds->AddCloud(field().particles, incident, field().phase, SUN, o);
    }
  }
  ~PassScene() { gContext->renderWindow()->RemoveRenderer(renderer); }
  PassScene(const PassScene&) = delete;
  PassScene& operator=(const PassScene&) = delete;

  CloudPassCounters render(const Frame& f)
  {
    vtkCamera* camera = renderer->GetActiveCamera();
    camera->SetPosition(f.eye.x, f.eye.y, f.eye.z);
    camera->SetFocalPoint(f.target.x, f.target.y, f.target.z);
    camera->SetViewUp(0.0, 0.0, 1.0);
    camera->SetViewAngle(50.0);
    camera->SetClippingRange(1.0, 20000.0);
    gContext->renderWindow()->Render();
    gContext->finish();
    return clouds->GetCounters();
  }
};

void print(const char* what, int frame, const CloudPassCounters& k)
{
  std::cout << what << " frame " << frame << ": impostors_drawn " << k.impostors_drawn
            << ", splat_clouds " << k.splat_clouds << ", split_clouds " << k.split_clouds
            << ", impostors_regenerated " << k.impostors_regenerated << ", particles_splatted "
            << k.particles_splatted << ", texture_bytes " << k.texture_bytes << ", sorts "
            << k.sorts << ", reshades " << k.reshades << ", cloud_pass_ms " << k.cloud_pass_ms
            << ", shading_ms " << k.shading_ms << "\n";
}

// A level pass 2R + 300 m above the clouds' tops, 3 km south of the field, looking at its
// centre: never within the switch distance of the band (nor of a bounding sphere).
std::vector<Frame> highTrack(int n)
{
  const double z = field().bandTopM + 2.0 * field().radiusM + 300.0;
  std::vector<Frame> frames;
  for (int i = 0; i < n; ++i)
  {
    frames.push_back({ { -1500.0 + 100.0 * i, -3000.0, z }, { 100.0, 400.0, 1500.0 } });
  }
  return frames;
}

// Level through cloud 0's centre along +x at 100 m a frame, from 2.5 km west of it.
std::vector<Frame> throughTrack(int n)
{
  std::vector<Frame> frames;
  for (int i = 0; i < n; ++i)
  {
    const glm::dvec3 eye(-2500.0 + 100.0 * i, 0.0, 1500.0);
    frames.push_back({ eye, eye + glm::dvec3(1000.0, 0.0, 0.0) });
  }
  return frames;
}
} // namespace

TEST(CloudLayerEffects, TrackFarFromEveryCloudNeverSplats)
{
  const std::vector<Frame> frames = highTrack(30);
  const EffectPlanInputs in = planInputs(frames);
  const EffectPlan plan = planEffects(in);
  ASSERT_TRUE(plan.on("impostors")) << plan.at("impostors").reason;
  ASSERT_FALSE(plan.on("fly_through_splats")) << plan.at("fly_through_splats").reason;
  ASSERT_FALSE(plan.on("split_impostors")) << plan.at("split_impostors").reason;
  const CloudPassSettings settings = cloudPassSettingsForPlan(plan, CloudPassSettings{}, in.thresholds);
  ASSERT_EQ(settings.mode, CloudPassMode::Impostors);
  PassScene scene(settings);
  std::uint64_t captures = 0;
  for (std::size_t i = 0; i < frames.size(); ++i)
  {
    const CloudPassCounters k = scene.render(frames[i]);
    if (i == 0 || i + 1 == frames.size())
    {
      print("far track", int(i), k);
    }
    EXPECT_EQ(k.splat_clouds, 0u) << "frame " << i;
    EXPECT_EQ(k.particles_splatted, 0u) << "frame " << i;
    EXPECT_EQ(k.split_clouds, 0u) << "frame " << i;
    EXPECT_GT(k.impostors_drawn, 0u) << "frame " << i;
    captures += k.impostors_regenerated;
  }
  // Every cloud was captured at least once (they are all in view), and the work was done by
  // impostors.
  EXPECT_GE(captures, field().origins.size());
}

TEST(CloudLayerEffects, TrackThroughACloudSplatsInsideIt)
{
  const std::vector<Frame> frames = throughTrack(51);
  const EffectPlanInputs in = planInputs(frames);
  const EffectPlan plan = planEffects(in);
  ASSERT_TRUE(plan.on("fly_through_splats")) << plan.at("fly_through_splats").reason;
  ASSERT_TRUE(plan.on("impostors")) << plan.at("impostors").reason;
  ASSERT_FALSE(plan.on("split_impostors"));
  const CloudPassSettings settings = cloudPassSettingsForPlan(plan, CloudPassSettings{}, in.thresholds);
  ASSERT_EQ(settings.mode, CloudPassMode::Auto);
  PassScene scene(settings);
  int inside = 0, far = 0;
  for (std::size_t i = 0; i < frames.size(); ++i)
  {
    const CloudPassCounters k = scene.render(frames[i]);
    EXPECT_EQ(k.split_clouds, 0u) << "frame " << i;
    double nearest = 1e300;
    for (const OrientedBox& b : field().bounds)
    {
      nearest = std::min(nearest,
        std::min(b.signedDistance(frames[i].eye), glm::length(frames[i].eye - b.centre) -
          1.05 * field().radiusM));
    }
    if (field().bounds[0].signedDistance(frames[i].eye) < 0.0)
    {
      ++inside;
      if (inside == 1)
      {
        print("through track, inside", int(i), k);
      }
      EXPECT_GE(k.splat_clouds, 1u) << "frame " << i;
      EXPECT_GE(k.particles_splatted, field().particles.size()) << "frame " << i;
    }
    else if (nearest > settings.switchDistanceM + settings.hysteresisM)
    {
      ++far;
      if (far == 1)
      {
        print("through track, far", int(i), k);
      }
      EXPECT_EQ(k.splat_clouds, 0u) << "frame " << i;
      EXPECT_EQ(k.particles_splatted, 0u) << "frame " << i;
    }
  }
  std::cout << "through track: " << inside << " frames inside cloud 0, " << far
            << " frames far from every cloud\n";
  EXPECT_GE(inside, 3);
  EXPECT_GE(far, 10);
}

TEST(CloudLayerEffects, StaticCameraAndSunDoNoRepeatedWork)
{
  // Outside the clouds: the first frame captures, the rest reuse.
  {
    const std::vector<Frame> frames(12, highTrack(1).front());
    const EffectPlanInputs in = planInputs(frames);
    const EffectPlan plan = planEffects(in);
    ASSERT_FALSE(plan.on("reshading")) << plan.at("reshading").reason;
    ASSERT_FALSE(plan.on("fly_through_splats"));
    const ReshadePolicy policy = reshadePolicyForPlan(plan);
    PassScene scene(cloudPassSettingsForPlan(plan, CloudPassSettings{}, in.thresholds));
    CloudPassCounters first;
    for (std::size_t i = 0; i < frames.size(); ++i)
    {
      // The caller's re-shade check every frame (the sun is still; disabled anyway).
      for (int c = 0; c < scene.clouds->GetNumberOfClouds(); ++c)
      {
        if (shouldReshade(policy, SUN, SUN))
        {
          scene.clouds->SetCloudIncident(c, incidentFor(SUN));
        }
      }
      const CloudPassCounters k = scene.render(frames[i]);
      if (i == 0)
      {
        first = k;
        print("static outside", 0, k);
        EXPECT_EQ(k.impostors_regenerated, k.impostors_drawn);
        EXPECT_EQ(k.sorts, k.impostors_regenerated); // one sort per capture
        continue;
      }
      EXPECT_EQ(k.impostors_regenerated, 0u) << "frame " << i;
      EXPECT_EQ(k.sorts, 0u) << "frame " << i;
      EXPECT_EQ(k.reshades, 0u) << "frame " << i;
      EXPECT_EQ(k.impostors_drawn, first.impostors_drawn) << "frame " << i;
      EXPECT_EQ(k.texture_bytes, first.texture_bytes) << "frame " << i;
    }
    EXPECT_GT(first.impostors_regenerated, 0u);
  }
  // Inside cloud 0 (the plan keeps the fly-through): splats, sorted on the first frame only.
  {
    const Frame at{ { 0.0, 0.0, 1500.0 }, { 1000.0, 0.0, 1500.0 } };
    const std::vector<Frame> frames(8, at);
    const EffectPlanInputs in = planInputs(frames);
    const EffectPlan plan = planEffects(in);
    ASSERT_TRUE(plan.on("fly_through_splats"));
    PassScene scene(cloudPassSettingsForPlan(plan, CloudPassSettings{}, in.thresholds));
    for (std::size_t i = 0; i < frames.size(); ++i)
    {
      const CloudPassCounters k = scene.render(frames[i]);
      EXPECT_GE(k.splat_clouds, 1u) << "frame " << i;
      if (i == 0)
      {
        print("static inside", 0, k);
        EXPECT_GE(k.sorts, 1u);
        continue;
      }
      EXPECT_EQ(k.sorts, 0u) << "frame " << i;
      EXPECT_EQ(k.impostors_regenerated, 0u) << "frame " << i;
      if (i + 1 == frames.size())
      {
        print("static inside", int(i), k); // the eye colours are computed again every frame
      }
    }
  }
}

namespace
{
struct SunRun
{
  std::uint64_t reshades = 0;
  std::uint64_t capturesAfterFirstFrame = 0;
  bool planOn = false;
};

// The sun's elevation rises linearly by `totalDeg` over `n` frames of a static camera (the
// plan's sky samples the same motion); the caller re-shades a cloud (pass 1 for the new sun,
// SetCloudIncident) when the policy says so.
SunRun runSun(double totalDeg, int n)
{
  const std::vector<Frame> frames(std::size_t(n), highTrack(1).front());
  const double span = double(n) / FPS;
  std::vector<SkySample> sky;
  for (int s = 0; s <= 4; ++s)
  {
    sky.push_back({ span * s / 4.0, dirAt(40.0 + totalDeg * s / 4.0, 200.0), dirAt(-40.0, 90.0), 0.0 });
  }
  const EffectPlanInputs in = planInputs(frames, sky);
  const EffectPlan plan = planEffects(in);
  const ReshadePolicy policy = reshadePolicyForPlan(plan);
  PassScene scene(cloudPassSettingsForPlan(plan, CloudPassSettings{}, in.thresholds));
  SunRun run;
  run.planOn = plan.on("reshading");
  std::cout << "sun " << totalDeg << " deg: reshading " << (run.planOn ? "on" : "off") << ": "
            << plan.at("reshading").reason << "\n";
  std::vector<glm::dvec3> shaded(field().origins.size(), SUN);
  for (int i = 0; i < n; ++i)
  {
    const glm::dvec3 sun = dirAt(40.0 + totalDeg * (i + 1) / n, 200.0);
    for (std::size_t c = 0; c < shaded.size(); ++c)
    {
      if (shouldReshade(policy, shaded[c], sun))
      {
        scene.clouds->SetCloudIncident(int(c), incidentFor(sun));
        shaded[c] = sun;
      }
    }
    const CloudPassCounters k = scene.render(frames[std::size_t(i)]);
    if (i > 0)
    {
      run.capturesAfterFirstFrame += k.impostors_regenerated;
    }
    run.reshades = k.reshades;
  }
  std::cout << "sun " << totalDeg << " deg over " << n << " frames: reshades " << run.reshades
            << ", captures after the first frame " << run.capturesAfterFirstFrame << "\n";
  return run;
}
} // namespace

TEST(CloudLayerEffects, SunBelowTheThresholdIsNotReshaded)
{
  // 0.4 degrees over the span against the 0.5 degree threshold.
  const SunRun run = runSun(0.4, 20);
  EXPECT_FALSE(run.planOn);
  EXPECT_EQ(run.reshades, 0u);
  EXPECT_EQ(run.capturesAfterFirstFrame, 0u);
}

TEST(CloudLayerEffects, SunPastTheThresholdIsReshadedAndRecaptured)
{
  // 1.2 degrees over 20 frames: each cloud re-shaded when the accumulated motion reaches 0.5
  // degrees (after frames 9 and 18 of 20 at 0.06 degrees a frame: 0.54 and 1.08 degrees), so 2 re-shades per cloud.
  const SunRun run = runSun(1.2, 20);
  EXPECT_TRUE(run.planOn);
  EXPECT_EQ(run.reshades, 2u * field().origins.size());
  // Each re-shade invalidates that cloud's impostor: captured again (all in view, budget 512^2).
  EXPECT_EQ(run.capturesAfterFirstFrame, 2u * field().origins.size());
}

TEST(CloudLayerEffects, CloudsOutOfViewAreNeitherCapturedNorDrawn)
{
  // From the high track's first point, looking away from the field (north-west clouds behind).
  const glm::dvec3 eye = highTrack(1).front().eye;
  const Frame away{ eye, eye + glm::dvec3(0.0, -1000.0, 0.0) };
  const std::vector<Frame> frames(6, away);
  const EffectPlanInputs in = planInputs(frames);
  const EffectPlan plan = planEffects(in);
  PassScene scene(cloudPassSettingsForPlan(plan, CloudPassSettings{}, in.thresholds));
  for (std::size_t i = 0; i < frames.size(); ++i)
  {
    const CloudPassCounters k = scene.render(frames[i]);
    if (i == 0)
    {
      print("out of view", 0, k);
    }
    EXPECT_EQ(k.impostors_drawn, 0u) << "frame " << i;
    EXPECT_EQ(k.impostors_regenerated, 0u) << "frame " << i;
    EXPECT_EQ(k.splat_clouds, 0u) << "frame " << i;
    EXPECT_EQ(k.particles_splatted, 0u) << "frame " << i;
    EXPECT_EQ(k.texture_bytes, 0u) << "frame " << i;
    EXPECT_EQ(k.sorts, 0u) << "frame " << i;
  }
  for (int c = 0; c < scene.clouds->GetNumberOfClouds(); ++c)
  {
    EXPECT_EQ(scene.clouds->GetCloudImpostorResolution(c), 0) << "cloud " << c;
  }
  EXPECT_EQ(scene.clouds->GetNumberOfTextures(), 0u);
  // Turned to the field: now they are captured and drawn (the counters can show work).
  const CloudPassCounters k = scene.render(highTrack(1).front());
  print("back in view", 0, k);
  EXPECT_GT(k.impostors_drawn, 0u);
  EXPECT_EQ(k.impostors_regenerated, k.impostors_drawn);
  EXPECT_GT(k.texture_bytes, 0u);
  EXPECT_EQ(scene.clouds->GetNumberOfTextures(), k.impostors_drawn);
}

TEST(CloudLayerEffects, PlanMadeWithTheSplatReachMeansZeroSplats)
{
  // How far beyond its bounds the pass may splat a cloud whatever its mode (CloudPassPlan.h).
  const double reach =
    splatReachBeyondBoundsM(field().localBounds, impostorFramingRadiusM(field().particles));
  const double planDistance = std::max(DEFAULT_SWITCH_DISTANCE_M, reach);
  std::cout << "splat reach beyond the bounds: " << reach << " m (framing radius "
            << impostorFramingRadiusM(field().particles) << " m, box half height "
            << field().localBounds.halfExtentsM.z << " m)\n";
  // Level over cloud 0 at `gap` above the band, looking ahead and down.
  auto overTrack = [](double gap) {
    std::vector<Frame> frames;
    for (int i = 0; i < 5; ++i)
    {
      const glm::dvec3 eye(-100.0 + 50.0 * i, 0.0, field().bandTopM + gap);
      frames.push_back({ eye, eye + glm::dvec3(1000.0, 0.0, -300.0) });
    }
    return frames;
  };
  auto splatFrames = [](CloudPassSettings s, const std::vector<Frame>& frames) {
    // Every cloud's first capture in the first frame (the default budget, 256^2, defers some to
    // the next frames, drawn as splats meanwhile): splats here come from the fly-through only.
    s.regenerationPixelBudget = 512ull * 512ull;
    PassScene scene(s);
    int n = 0;
    for (const Frame& f : frames)
    {
      const CloudPassCounters k = scene.render(f);
      n += k.splat_clouds > 0 ? 1 : 0;
      EXPECT_GT(k.impostors_drawn + k.splat_clouds, 0u);
    }
    return n;
  };
  // Above the reach: the widened plan leaves the fly-through out, and the pass splats nothing.
  {
    const std::vector<Frame> frames = overTrack(reach + 50.0);
    EffectPlanInputs in = planInputs(frames);
    in.thresholds.switchDistanceM = planDistance;
    const EffectPlan plan = planEffects(in);
    ASSERT_FALSE(plan.on("fly_through_splats")) << plan.at("fly_through_splats").reason;
    const CloudPassSettings s = cloudPassSettingsForPlan(plan, CloudPassSettings{}, in.thresholds);
    ASSERT_EQ(s.mode, CloudPassMode::Impostors);
    EXPECT_EQ(splatFrames(s, frames), 0);
  }
  // Between the default 200 m and the reach: the widened plan keeps the fly-through, and the
  // pass does splat there (the eye is in cloud 0's framing sphere).
  ASSERT_GT(reach, 260.0) << "the track below needs a reach past 250 m";
  {
    const std::vector<Frame> frames = overTrack(250.0);
    EffectPlanInputs in = planInputs(frames);
    const bool defaultPlanOn = planEffects(in).on("fly_through_splats");
    in.thresholds.switchDistanceM = planDistance;
    const EffectPlan plan = planEffects(in);
    EXPECT_TRUE(plan.on("fly_through_splats")) << plan.at("fly_through_splats").reason;
    const CloudPassSettings s = cloudPassSettingsForPlan(plan, CloudPassSettings{}, in.thresholds);
    const int n = splatFrames(s, frames);
    EXPECT_GT(n, 0);
    std::cout << "250 m above the band: the plan at 200 m says fly_through_splats "
              << (defaultPlanOn ? "on" : "off") << ", at " << planDistance << " m on; the pass splats on "
              << n << " of " << frames.size() << " frames\n";
  }
}

// (h) Objects (#7 item 4): the plan's split_impostors is off with no object in a layer's band,
// and the pass then splits nothing (an object outside every cloud costs no extra capture); an
// object inside cloud 0 turns the plan on and the pass splits that cloud (split_clouds > 0,
// two captures for its pair).
TEST(CloudLayerEffects, SplitCloudsOnlyWithAnObjectInACloud)
{
  const std::vector<Frame> frames(4, highTrack(1).front());
  CloudPassSettings settings;
  settings.mode = CloudPassMode::Impostors;
  const OrientedBox& cloud0 = field().bounds[0];
  // An aircraft-sized box (40 x 36 x 8 m) 300 m above the band (no cloud holds it), then at
  // cloud 0's centre.
  OrientedBox aircraft;
  aircraft.halfExtentsM = { 20.0, 18.0, 4.0 };
  aircraft.centre = cloud0.centre + glm::dvec3(0.0, 0.0, field().bandTopM - 1500.0 + 300.0);
  for (const bool inCloud : { false, true })
  {
    if (inCloud)
    {
      aircraft.centre = cloud0.centre;
    }
    EffectPlanInputs in = planInputs(frames);
    in.objects = { { "aircraft", aircraft.centre, aircraft.halfExtentsM } };
    const EffectPlan plan = planEffects(in);
    EXPECT_EQ(plan.on("split_impostors"), inCloud) << plan.at("split_impostors").reason;
    PassScene scene(settings);
    scene.clouds->SetObjects(std::span<const OrientedBox>(&aircraft, 1));
    for (std::size_t i = 0; i < frames.size(); ++i)
    {
      const CloudPassCounters k = scene.render(frames[i]);
      if (i == 0)
      {
        print(inCloud ? "object in cloud 0" : "object above the band", 0, k);
        // One capture per cloud; cloud 0's pair counts two (its whole impostor is not needed).
        EXPECT_EQ(k.impostors_regenerated, field().origins.size() + (inCloud ? 1u : 0u));
        EXPECT_EQ(k.impostors_drawn, field().origins.size() + (inCloud ? 1u : 0u));
      }
      else
      {
        EXPECT_EQ(k.impostors_regenerated, 0u) << "frame " << i;
      }
      if (inCloud)
      {
        EXPECT_EQ(k.split_clouds, 1u) << "frame " << i;
      }
      else
      {
        EXPECT_EQ(k.split_clouds, 0u) << "frame " << i;
      }
    }
  }
}

// (h) sheet_fog: a stratus sheet (AddSheet, 3,000 particles, base at 1,000 m) and a plan with a
// stratus layer on the sheet's band. A track inside the band over the sheet: the plan keeps
// sheet_fog, the pass's sheetFog stays on and every frame draws the fog (GetSheetFogDraws 1; no
// CONTRACTS.md §7 counter for it, the names are fixed). A track 300 m above the band: the plan
// leaves it out, sheetFog false, no fog drawn on any frame. The inside track with sheetFog
// false draws none either: the setting, not only the camera, does the switching.
TEST(CloudLayerEffects, SheetFogLeftOutDoesNoFogWork)
{
  CloudBuildOptions options;
  options.type = CloudType::Stratus;
  options.seed = 4;
  options.particleCount = 3000;
  const Particles sheet = buildCloud(options);
  const OrientedBox box = fitBounds(sheet);
  ForwardScatteringSettings fs;
  fs.phase = PhaseFunction::cloudDroplets();
  const std::vector<glm::vec3> incident = computeForwardScattering(sheet, SUN, fs).incident;
  const glm::dvec3 origin(0.0, 0.0, 1000.0);
  SheetLayerBand band;
  band.baseM = box.centre.z - box.halfExtentsM.z;
  band.topM = box.centre.z + box.halfExtentsM.z;
  band.inCloudVisibilityM = 300.0;
  auto track = [&](double z) {
    std::vector<Frame> frames;
    for (int i = 0; i < 6; ++i)
    {
      const glm::dvec3 eye(box.centre.x - 300.0 + 100.0 * i, box.centre.y, z);
      frames.push_back({ eye, eye + glm::dvec3(1000.0, 0.0, -50.0) });
    }
    return frames;
  };
  auto planFor = [&](const std::vector<Frame>& frames) {
    EffectPlanInputs in = planInputs(frames);
    in.layers[0].type = CloudType::Stratus;
    in.layers[0].cover = CloudCover::Overcast;
    in.layers[0].baseMslM = origin.z + band.baseM;
    in.layers[0].topMslM = origin.z + band.topM;
    return planEffects(in);
  };
  auto fogDraws = [&](const CloudPassSettings& settings, const std::vector<Frame>& frames) {
    vtkNew<vtkRenderer> renderer;
    vtkNew<vtkCloudLayerPass> clouds;
    gContext->renderWindow()->AddRenderer(renderer);
    clouds->InstallInto(renderer);
    clouds->SetSettings(settings);
    clouds->SetFrameSeconds(1.0 / FPS);
    clouds->SetExposure(30.0);
    clouds->AddSheet(sheet, incident, fs.phase, SUN, band, origin);
    std::vector<int> draws;
    for (const Frame& f : frames)
    {
      vtkCamera* camera = renderer->GetActiveCamera();
      camera->SetPosition(f.eye.x, f.eye.y, f.eye.z);
      camera->SetFocalPoint(f.target.x, f.target.y, f.target.z);
      camera->SetViewUp(0.0, 0.0, 1.0);
      camera->SetViewAngle(50.0);
      camera->SetClippingRange(1.0, 20000.0);
      gContext->renderWindow()->Render();
      gContext->finish();
      draws.push_back(clouds->GetSheetFogDraws());
      EXPECT_GT(clouds->GetCounters().impostors_drawn + clouds->GetCounters().splat_clouds, 0u);
    }
    gContext->renderWindow()->RemoveRenderer(renderer);
    return draws;
  };
  const std::vector<Frame> inside = track(origin.z + 0.5 * (band.baseM + band.topM));
  const EffectPlan kept = planFor(inside);
  ASSERT_TRUE(kept.on("sheet_fog")) << kept.at("sheet_fog").reason;
  const CloudPassSettings keptSettings = cloudPassSettingsForPlan(kept, CloudPassSettings{});
  ASSERT_TRUE(keptSettings.sheetFog);
  for (const int d : fogDraws(keptSettings, inside))
  {
    EXPECT_EQ(d, 1);
  }
  const std::vector<Frame> above = track(origin.z + band.topM + 300.0);
  const EffectPlan left = planFor(above);
  ASSERT_FALSE(left.on("sheet_fog")) << left.at("sheet_fog").reason;
  const CloudPassSettings leftSettings = cloudPassSettingsForPlan(left, CloudPassSettings{});
  ASSERT_FALSE(leftSettings.sheetFog);
  for (const int d : fogDraws(leftSettings, above))
  {
    EXPECT_EQ(d, 0);
  }
  for (const int d : fogDraws(leftSettings, inside))
  {
    EXPECT_EQ(d, 0);
  }
  std::cout << "sheet_fog kept: " << kept.at("sheet_fog").reason << "; left out: "
            << left.at("sheet_fog").reason << "\n";
}

// (h) far_field_impostors: the high track's clouds lie 3 to 4.2 km away. A plan made with a
// 2 km far-field distance and 50 km visibility keeps the effect -> the pass (at 2 km) merges
// them into sector impostors: far_field_captures > 0 on the first frame. A plan at 5 km
// visibility, within the default 20 km, leaves it out -> farFieldDistanceM 0 -> no sector
// captured or drawn, ever.
TEST(CloudLayerEffects, FarFieldOffByPlanCapturesNoSector)
{
  const std::vector<Frame> frames = highTrack(10);
  for (const bool wanted : { true, false })
  {
    EffectPlanInputs in = planInputs(frames);
    in.visibilityM = wanted ? 50000.0 : 5000.0;
    in.thresholds.farFieldDistanceM = wanted ? 2000.0 : 20000.0;
    const EffectPlan plan = planEffects(in);
    ASSERT_EQ(plan.on("far_field_impostors"), wanted) << plan.at("far_field_impostors").reason;
    CloudPassSettings base;
    base.farFieldDistanceM = 2000.0;
    const CloudPassSettings settings = cloudPassSettingsForPlan(plan, base, in.thresholds);
    ASSERT_EQ(settings.farFieldDistanceM, wanted ? 2000.0 : 0.0);
    PassScene scene(settings);
    std::uint64_t sectorCaptures = 0, sectorsDrawn = 0;
    for (std::size_t i = 0; i < frames.size(); ++i)
    {
      const CloudPassCounters k = scene.render(frames[i]);
      if (i == 0)
      {
        print(wanted ? "far field on" : "far field off", int(i), k);
        EXPECT_EQ(k.far_field_captures > 0, wanted);
      }
      if (!wanted)
      {
        EXPECT_EQ(k.far_field_captures, 0u) << "frame " << i;
        EXPECT_EQ(k.far_field_sectors_drawn, 0u) << "frame " << i;
        EXPECT_EQ(k.far_field_clouds, 0u) << "frame " << i;
      }
      sectorCaptures += k.far_field_captures;
      sectorsDrawn += k.far_field_sectors_drawn;
    }
    EXPECT_EQ(sectorCaptures > 0, wanted);
    EXPECT_EQ(sectorsDrawn > 0, wanted);
  }
}

int main(int argc, char** argv)
{
  std::filesystem::path out; // these tests write no images
  return gltest::runGlTests(argc, argv, "gl_cloud_layer_effects_test", SIZE, SIZE, gContext, out);
}
