// The effect plan turned into the cloud pass's settings and the re-shade policy (CloudPassPlan.h):
// each plan decision built with planEffects from a constructed scene, then the settings or the
// policy's decisions it leads to.
#include <algorithm>
#include <cmath>
#include <set>
#include <sstream>
#include <string>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "cloudlayer/CloudPassCounters.h"
#include "cloudlayer/CloudPassPlan.h"
#include "cloudlayer/CloudSplit.h"
#include "cloudlayer/Errors.h"
#include "cloudlayer/Splat.h"

using namespace cloudlayer;

namespace
{
constexpr double DEG = M_PI / 180.0;

glm::dvec3 dirAt(double elevationDeg, double azimuthDeg)
{
  const double e = elevationDeg * DEG;
  const double a = azimuthDeg * DEG;
  return { std::cos(e) * std::sin(a), std::cos(e) * std::cos(a), std::sin(e) };
}

SkySample sky(double t, double sunElevDeg)
{
  return { t, dirAt(sunElevDeg, 180.0), dirAt(-40.0, 90.0), 0.0 };
}

// One cumulus layer 1,200-2,100 m MSL everywhere, day, the sun still, a camera flying level at
// `altitudeM` for 60 s over 4.8 km. Thresholds: the re-shade rule's default angle.
EffectPlanInputs scene(double altitudeM)
{
  EffectPlanInputs in;
  in.origin = { 47.0, 11.0, 500.0 };
  in.durationS = 60.0;
  PlanLayer l;
  l.type = CloudType::CumulusMediocris;
  l.baseMslM = 1200.0;
  l.topMslM = 2100.0;
  in.layers = { l };
  in.sky = { sky(0.0, 40.0), sky(60.0, 40.0) };
  std::vector<CameraSample> track;
  for (int i = 0; i <= 60; ++i)
  {
    track.push_back({ double(i), { 80.0 * i, 0.0, altitudeM } });
  }
  in.camera = track;
  in.thresholds.reshadeAngleDeg = DEFAULT_RESHADE_THRESHOLD_DEG;
  return in;
}
} // namespace

TEST(CloudPassPlan, CameraFarFromEveryCloudDrawsOnlyImpostors)
{
  const EffectPlanInputs in = scene(4000.0); // 1,900 m above the layer's top
  const EffectPlan plan = planEffects(in);
  ASSERT_TRUE(plan.on("impostors"));
  ASSERT_FALSE(plan.on("fly_through_splats"));
  CloudPassSettings base;
  base.mode = CloudPassMode::Auto;
  const CloudPassSettings s = cloudPassSettingsForPlan(plan, base, in.thresholds);
  EXPECT_EQ(s.mode, CloudPassMode::Impostors);
  // Everything else is the base's.
  EXPECT_EQ(s.impostorToleranceDeg, base.impostorToleranceDeg);
  EXPECT_EQ(s.regenerationPixelBudget, base.regenerationPixelBudget);
  EXPECT_EQ(s.switchDistanceM, base.switchDistanceM);
  // Only switches off: a user's reference mode stays.
  base.mode = CloudPassMode::Splats;
  EXPECT_EQ(cloudPassSettingsForPlan(plan, base, in.thresholds).mode, CloudPassMode::Splats);
}

TEST(CloudPassPlan, CameraThroughTheLayerKeepsTheFlyThrough)
{
  const EffectPlanInputs in = scene(1600.0); // inside the band
  const EffectPlan plan = planEffects(in);
  ASSERT_TRUE(plan.on("fly_through_splats"));
  ASSERT_TRUE(plan.on("impostors"));
  EXPECT_EQ(cloudPassSettingsForPlan(plan, CloudPassSettings{}, in.thresholds).mode,
    CloudPassMode::Auto);
}

TEST(CloudPassPlan, NoImpostorsMeansSplats)
{
  EffectPlanInputs in = scene(4000.0);
  in.switches.impostors = false;
  const EffectPlan plan = planEffects(in);
  ASSERT_FALSE(plan.on("impostors"));
  for (const CloudPassMode base :
    { CloudPassMode::Auto, CloudPassMode::Impostors, CloudPassMode::Splats })
  {
    CloudPassSettings s;
    s.mode = base;
    EXPECT_EQ(cloudPassSettingsForPlan(plan, s, in.thresholds).mode, CloudPassMode::Splats)
      << cloudPassModeName(base);
  }
}

TEST(CloudPassPlan, PlanWithASmallerSwitchDistanceDoesNotRuleOutThePasssSplats)
{
  // The plan looked 200 m around the track; a pass switching at 2,500 m could still switch
  // (the camera passes 1,900 m above the layer), so the mode stays Auto.
  const EffectPlanInputs in = scene(4000.0);
  const EffectPlan plan = planEffects(in);
  ASSERT_FALSE(plan.on("fly_through_splats"));
  CloudPassSettings base;
  base.switchDistanceM = 2500.0;
  EXPECT_EQ(cloudPassSettingsForPlan(plan, base, in.thresholds).mode, CloudPassMode::Auto);
  // A plan made with the pass's distance sees the approach.
  EffectPlanInputs wide = in;
  wide.thresholds.switchDistanceM = 2500.0;
  const EffectPlan widePlan = planEffects(wide);
  EXPECT_TRUE(widePlan.on("fly_through_splats"));
  EXPECT_EQ(cloudPassSettingsForPlan(widePlan, base, wide.thresholds).mode, CloudPassMode::Auto);
}

TEST(CloudPassPlan, RefusesBadBaseSettings)
{
  const EffectPlanInputs in = scene(4000.0);
  const EffectPlan plan = planEffects(in);
  CloudPassSettings base;
  base.impostorToleranceDeg = -1.0;
  EXPECT_THROW(cloudPassSettingsForPlan(plan, base, in.thresholds), InputError);
  EXPECT_THROW(reshadePolicyForPlan(plan, 0.0), InputError);
  EXPECT_THROW(reshadePolicyForPlan(plan, std::nan("")), InputError);
  EXPECT_THROW(shouldReshade({ false, 0.5 }, glm::dvec3(0.0), glm::dvec3(0, 0, 1)), InputError);
}

namespace
{
// A frame loop as the caller runs it (ReshadeRule.h): the sun's elevation rises linearly from
// 40 degrees by `degPerFrame`; the shaded direction is replaced only on a re-shade. Returns the
// number of re-shades.
int reshadesOver(const ReshadePolicy& policy, int frames, double degPerFrame)
{
  glm::dvec3 shaded = dirAt(40.0, 180.0);
  int count = 0;
  for (int f = 1; f <= frames; ++f)
  {
    const glm::dvec3 sun = dirAt(40.0 + degPerFrame * f, 180.0);
    if (shouldReshade(policy, shaded, sun))
    {
      shaded = sun;
      ++count;
    }
  }
  return count;
}
} // namespace

TEST(CloudPassPlan, SunThatStaysBelowTheThresholdIsNeverReshaded)
{
  // The sun rises 0.4 degrees over the span: below the 0.5 degree threshold, the plan says off.
  EffectPlanInputs in = scene(4000.0);
  in.sky = { sky(0.0, 40.0), sky(30.0, 40.2), sky(60.0, 40.4) };
  const EffectPlan plan = planEffects(in);
  ASSERT_FALSE(plan.on("reshading")) << plan.at("reshading").reason;
  const ReshadePolicy policy = reshadePolicyForPlan(plan);
  EXPECT_FALSE(policy.enabled);
  // 3,600 frames (60 s at 60 Hz) of the same 0.4 degrees: not one re-shade.
  EXPECT_EQ(reshadesOver(policy, 3600, 0.4 / 3600.0), 0);
  // Disabled means disabled: even a sun moving past the threshold (a plan made from a wrong
  // span) is not re-shaded.
  EXPECT_EQ(reshadesOver(policy, 3600, 2.0 / 3600.0), 0);
}

TEST(CloudPassPlan, SunThatMovesPastTheThresholdIsReshadedAtTheRulesPace)
{
  // The sun rises 2 degrees over the span: the plan keeps re-shading.
  EffectPlanInputs in = scene(4000.0);
  in.sky = { sky(0.0, 40.0), sky(30.0, 41.0), sky(60.0, 42.0) };
  const EffectPlan plan = planEffects(in);
  ASSERT_TRUE(plan.on("reshading")) << plan.at("reshading").reason;
  const ReshadePolicy policy = reshadePolicyForPlan(plan);
  EXPECT_TRUE(policy.enabled);
  EXPECT_EQ(policy.thresholdDeg, DEFAULT_RESHADE_THRESHOLD_DEG);
  // 2 degrees in steps of 2/3600 degrees against a 0.5 degree threshold: a re-shade each time
  // the accumulated motion reaches 0.5 degrees, i.e. 4 (the 4th exactly at the last frame may
  // fall either side of the threshold by rounding: 3 or 4). No storm: far fewer than frames.
  const int n = reshadesOver(policy, 3600, 2.0 / 3600.0);
  EXPECT_GE(n, 3);
  EXPECT_LE(n, 4);
}

TEST(CloudPassPlan, EveryEffectHasAnEntryAndItsCountersExist)
{
  const auto& proofs = effectCounterProofs();
  ASSERT_EQ(proofs.size(), effectNames().size());
  std::set<std::string> counterNames;
  for (const auto& [name, value] : CloudPassCounters{}.fields())
  {
    counterNames.insert(std::string(name));
  }
  for (std::size_t i = 0; i < proofs.size(); ++i)
  {
    EXPECT_EQ(proofs[i].effect, effectNames()[i]);
    EXPECT_EQ(&effectCounterProof(effectNames()[i]), &proofs[i]);
    std::stringstream list{ std::string(proofs[i].counters) };
    std::string counter;
    while (std::getline(list, counter, ','))
    {
      const auto first = counter.find_first_not_of(' ');
      EXPECT_EQ(counterNames.count(counter.substr(first)), 1u) << proofs[i].effect << ": " << counter;
    }
  }
  EXPECT_EQ(effectCounterProof("impostors").how, EffectHonouredBy::PassSettings);
  EXPECT_EQ(effectCounterProof("reshading").how, EffectHonouredBy::ReshadePolicy);
  EXPECT_EQ(effectHonouredByName(EffectHonouredBy::NotImplemented), "not implemented");
  EXPECT_THROW(effectCounterProof("bloom"), InputError);
}

TEST(CloudPassPlan, FramingRadiusHoldsEverySplatQuad)
{
  // Two particles on the x axis: the box holds their spheres, x in [-10, 120], so its centre is
  // at x = 55; the sphere reaches each quad's far edge (splatHalfSize, Splat.h; s = r / 2).
  Particles p;
  p.push_back({ { 0.0f, 0.0f, 0.0f }, 10.0f, 1.0f, 0.9f, glm::vec3(1.0f) });
  p.push_back({ { 100.0f, 0.0f, 0.0f }, 20.0f, 4.0f, 0.9f, glm::vec3(1.0f) });
  const OrientedBox box = fitBounds(p);
  ASSERT_NEAR(box.centre.x, 55.0, 1e-3);
  const double expected = std::max(55.0 + splatHalfSize(5.0, 1.0), 45.0 + splatHalfSize(10.0, 4.0));
  // float particle centres and quad sizes: 1e-4 relative.
  EXPECT_NEAR(impostorFramingRadiusM(p), expected, 1e-4 * expected);
  EXPECT_GT(impostorFramingRadiusM(p), 65.0); // past the far particle's own sphere (45 + 20)
  EXPECT_THROW(impostorFramingRadiusM(Particles{}), InputError);
}

TEST(CloudPassPlan, SplatReachIsTheSpherePastTheNearestFace)
{
  OrientedBox box;
  box.centre = { 10.0, 20.0, 1500.0 };
  box.halfExtentsM = { 400.0, 300.0, 200.0 };
  // 1.05 * 600 - 200 = 430.
  EXPECT_NEAR(splatReachBeyondBoundsM(box, 600.0), 430.0, 1e-9);
  // An eye just beyond the reach from the box (above it, the nearest face) is outside the sphere
  // the pass cannot frame from; a sphere inside the box reaches nothing.
  const glm::dvec3 eye = box.centre + glm::dvec3(0.0, 0.0, 200.0 + 430.0 + 1e-6);
  EXPECT_GT(glm::length(eye - box.centre), IMPOSTOR_FRAMING_FACTOR * 600.0);
  EXPECT_EQ(splatReachBeyondBoundsM(box, 100.0), 0.0);
  EXPECT_THROW(splatReachBeyondBoundsM(box, -1.0), InputError);
  EXPECT_THROW(splatReachBeyondBoundsM(box, 600.0, std::nan("")), InputError);
}

TEST(CloudPassPlan, SplitLeftOutMeansNoCloudHoldsTheObject)
{
  // The pass does not split yet (split_clouds stays 0); the split decision it will count is
  // CloudSplit.h's. Clouds as boxes inside the layer's band (1,200-2,100 m), one object (an
  // aircraft 40 x 40 x 10 m) below, between and inside them.
  std::vector<OrientedBox> clouds;
  for (const glm::dvec3 at : { glm::dvec3(0, 0, 1650), glm::dvec3(1500, 400, 1500),
         glm::dvec3(-1200, 900, 1800) })
  {
    OrientedBox b;
    b.centre = at;
    b.halfExtentsM = { 450.0, 320.0, 200.0 };
    clouds.push_back(b);
  }
  auto planFor = [](const glm::dvec3& at) {
    EffectPlanInputs in = scene(4000.0);
    in.origin.heightM = 0.0; // ENU z is then the height MSL (within 0.3 m over 2 km)
    in.objects = { { "aircraft", at, { 20.0, 20.0, 5.0 } } };
    return planEffects(in);
  };
  auto holding = [&](const glm::dvec3& at) {
    OrientedBox object;
    object.centre = at;
    object.halfExtentsM = { 20.0, 20.0, 5.0 };
    return cloudsHoldingObject(object, clouds).size();
  };
  // Below the band: the plan leaves the split out, and indeed no cloud holds the object.
  const glm::dvec3 below(0.0, 0.0, 900.0);
  EXPECT_FALSE(planFor(below).on("split_impostors")) << planFor(below).at("split_impostors").reason;
  EXPECT_EQ(holding(below), 0u);
  // In cloud 0: kept, and one cloud is split.
  const glm::dvec3 inside(0.0, 0.0, 1650.0);
  EXPECT_TRUE(planFor(inside).on("split_impostors"));
  EXPECT_EQ(holding(inside), 1u);
  // In the band between clouds: kept (the plan's slab is conservative), no cloud to split.
  const glm::dvec3 between(700.0, -800.0, 1650.0);
  EXPECT_TRUE(planFor(between).on("split_impostors"));
  EXPECT_EQ(holding(between), 0u);
}

// sheet_fog: a stratus layer 1,200-2,100 m MSL with the track inside it (1,150 m above the
// 500 m origin: 1,650 m MSL) keeps the sheets' fog (the
// base setting stays true); the track above it, or a cumulus layer, leaves it out (sheetFog
// false). A base with the fog off stays off whatever the plan.
TEST(CloudPassPlan, SheetFogOffSwitchesThePassFogOff)
{
  EffectPlanInputs inside = scene(1150.0);
  inside.layers[0].type = CloudType::Stratus;
  const EffectPlan kept = planEffects(inside);
  ASSERT_TRUE(kept.on("sheet_fog")) << kept.at("sheet_fog").reason;
  EXPECT_TRUE(cloudPassSettingsForPlan(kept, CloudPassSettings{}).sheetFog);
  EffectPlanInputs above = scene(2500.0);
  above.layers[0].type = CloudType::Stratus;
  const EffectPlan out = planEffects(above);
  ASSERT_FALSE(out.on("sheet_fog")) << out.at("sheet_fog").reason;
  EXPECT_FALSE(cloudPassSettingsForPlan(out, CloudPassSettings{}).sheetFog);
  const EffectPlan cumulus = planEffects(scene(1150.0));
  ASSERT_FALSE(cumulus.on("sheet_fog"));
  EXPECT_FALSE(cloudPassSettingsForPlan(cumulus, CloudPassSettings{}).sheetFog);
  CloudPassSettings off;
  off.sheetFog = false;
  EXPECT_FALSE(cloudPassSettingsForPlan(kept, off).sheetFog);
  EXPECT_EQ(effectCounterProof("sheet_fog").how, EffectHonouredBy::PassSettings);
}

TEST(CloudPassPlan, FarFieldOffTurnsTheSectorsOff)
{
  // A constructed plan: every effect on but the far field.
  EffectPlan plan;
  for (const std::string& name : effectNames())
  {
    plan.effects.push_back({ name, name != "far_field_impostors", "" });
  }
  CloudPassSettings base;
  base.farFieldDistanceM = 8000.0;
  EXPECT_EQ(cloudPassSettingsForPlan(plan, base).farFieldDistanceM, 0.0);
  EXPECT_FALSE(cloudPassSettingsForPlan(plan, base).farFieldSettings());
  // On: the base's distance stays (the plan only switches off).
  for (EffectDecision& d : plan.effects)
  {
    d.on = true;
  }
  EXPECT_EQ(cloudPassSettingsForPlan(plan, base).farFieldDistanceM, 8000.0);
  EXPECT_EQ(effectCounterProof("far_field_impostors").how, EffectHonouredBy::PassSettings);
}
