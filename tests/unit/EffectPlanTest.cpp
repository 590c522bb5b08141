// The effect plan's rules (EffectPlan.h), each with both outcomes, and the scene switches.
#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "cloudlayer/EffectPlan.h"
#include "cloudlayer/Ephemeris.h"
#include "cloudlayer/Errors.h"
#include <glm/geometric.hpp>

using namespace cloudlayer;

namespace
{
constexpr double DEG = 3.14159265358979323846 / 180.0;

glm::dvec3 dirAt(double elevationDeg, double azimuthDeg)
{
  const double e = elevationDeg * DEG;
  const double a = azimuthDeg * DEG;
  return { std::cos(e) * std::sin(a), std::cos(e) * std::cos(a), std::sin(e) };
}

SkySample sky(double sunElevDeg, double moonElevDeg = -40.0, double moonLit = 1.0, double t = 0.0,
  double sunAzDeg = 180.0)
{
  return { t, dirAt(sunElevDeg, sunAzDeg), dirAt(moonElevDeg, 90.0), moonLit };
}

PlanLayer layer(CloudType type, double base, double top, double coverage = 0.4375)
{
  PlanLayer l;
  l.type = type;
  l.coverage = coverage;
  l.baseMslM = base;
  l.topMslM = top;
  return l;
}

// A cumulus layer 1,200-2,100 m over everywhere, day, a camera 3 km from it far above (4,000 m):
// the plan's "quiet" baseline that each test changes in one way.
EffectPlanInputs baseline()
{
  EffectPlanInputs in;
  in.origin = { 47.0, 11.0, 500.0 };
  in.durationS = 60.0;
  in.timeRate = 1.0;
  in.layers = { layer(CloudType::CumulusMediocris, 1200.0, 2100.0) };
  in.sky = { sky(40.0, -40.0, 1.0, 0.0), sky(40.0, -40.0, 1.0, 60.0) };
  in.camera = std::vector<CameraSample>{ { 0.0, { 0.0, 0.0, 4000.0 } },
    { 60.0, { 4800.0, 0.0, 4000.0 } } };
  return in;
}

bool contains(const std::string& text, const std::string& part)
{
  return text.find(part) != std::string::npos;
}
} // namespace

TEST(EffectPlan, ListsEveryEffectInOrder)
{
  const EffectPlan plan = planEffects(baseline());
  ASSERT_EQ(plan.effects.size(), effectNames().size());
  ASSERT_EQ(effectNames().size(), 12u);
  for (std::size_t i = 0; i < plan.effects.size(); ++i)
  {
    EXPECT_EQ(plan.effects[i].name, effectNames()[i]);
    EXPECT_FALSE(plan.effects[i].reason.empty()) << plan.effects[i].name;
  }
  EXPECT_THROW(plan.at("bloom"), InputError);
}

TEST(EffectPlan, SwitchesOffForceEffectsOff)
{
  EffectPlanInputs in = baseline();
  in.objects = { { "mast", { 0.0, 0.0, 1000.0 }, { 5.0, 5.0, 900.0 } } };
  in.visibilityM = 80000.0;
  const EffectPlan on = planEffects(in);
  ASSERT_TRUE(on.on("impostors"));
  ASSERT_TRUE(on.on("split_impostors"));
  ASSERT_TRUE(on.on("far_field_impostors"));
  ASSERT_TRUE(on.on("multiple_forward_scattering"));

  in.switches.impostors = false;
  in.switches.multipleForwardScattering = false;
  const EffectPlan off = planEffects(in);
  for (const char* name :
    { "impostors", "split_impostors", "far_field_impostors", "multiple_forward_scattering" })
  {
    EXPECT_FALSE(off.on(name)) << name;
    EXPECT_EQ(off.at(name).reason, "disabled by the scene") << name;
  }
  in.switches = {};
  in.switches.splitClouds = false;
  const EffectPlan noSplit = planEffects(in);
  EXPECT_FALSE(noSplit.on("split_impostors"));
  EXPECT_EQ(noSplit.at("split_impostors").reason, "disabled by the scene");
  EXPECT_TRUE(noSplit.on("impostors"));
}

TEST(EffectPlan, ClearSkyComputesNothing)
{
  EffectPlanInputs in = baseline();
  in.layers.clear();
  const EffectPlan plan = planEffects(in);
  for (const EffectDecision& e : plan.effects)
  {
    EXPECT_FALSE(e.on) << e.name;
  }
}

TEST(EffectPlan, ForwardScatteringPerLayerAltitude)
{
  EffectPlanInputs in = baseline();
  EXPECT_TRUE(planEffects(in).on("multiple_forward_scattering"));

  // Night: the sun 30 deg below the horizon reaches no layer.
  in.sky = { sky(-30.0), sky(-30.0, -40.0, 1.0, 60.0) };
  const EffectPlan night = planEffects(in);
  EXPECT_FALSE(night.on("multiple_forward_scattering"));
  EXPECT_TRUE(contains(night.at("multiple_forward_scattering").reason, "-30.0 deg"));

  // Sunset: the sun 2.5 deg below the horizon; the Earth's shadow at 2,100 m has a dip of
  // acos(R / (R + h)) = 1.5 deg, at 10 km 3.2 deg: the high cirrus stays lit, the cumulus not.
  in.sky = { sky(-2.5), sky(-2.5, -40.0, 1.0, 60.0) };
  in.layers = { layer(CloudType::CumulusMediocris, 1200.0, 2100.0),
    layer(CloudType::Cirrus, 9000.0, 10000.0) };
  const EffectPlan sunset = planEffects(in);
  ASSERT_EQ(sunset.layers.size(), 2u);
  EXPECT_FALSE(sunset.layers[0].sunLit);
  EXPECT_TRUE(sunset.layers[1].sunLit);
  EXPECT_TRUE(sunset.on("multiple_forward_scattering"));
  EXPECT_TRUE(contains(sunset.at("multiple_forward_scattering").reason, "1 of 2 layer(s)"));
}

TEST(EffectPlan, EyePhaseAnisotropyUnlessIsotropic)
{
  EffectPlanInputs in = baseline();
  EXPECT_TRUE(planEffects(in).on("eye_phase_anisotropy"));
  in.phase = PhaseKind::Isotropic;
  EXPECT_FALSE(planEffects(in).on("eye_phase_anisotropy"));
}

TEST(EffectPlan, ReshadingOnlyWhenTheSunMovesPastTheThreshold)
{
  EffectPlanInputs in = baseline();
  in.sky = { sky(40.0, -40.0, 1.0, 0.0, 180.0), sky(40.1, -40.0, 1.0, 60.0, 180.0) };
  const EffectPlan still = planEffects(in);
  EXPECT_FALSE(still.on("reshading"));
  EXPECT_TRUE(contains(still.at("reshading").reason, "the sun moves 0.100 deg"));
  EXPECT_TRUE(contains(still.at("reshading").reason, "below the 0.50 deg re-shade threshold"));

  in.sky = { sky(40.0, -40.0, 1.0, 0.0, 180.0), sky(41.0, -40.0, 1.0, 600.0, 180.0) };
  const EffectPlan moving = planEffects(in);
  EXPECT_TRUE(moving.on("reshading"));
  EXPECT_TRUE(contains(moving.at("reshading").reason, "1.000 deg"));

  // No light on any layer: nothing to re-shade however the sun moves.
  in.sky = { sky(-40.0, -40.0, 1.0, 0.0, 180.0), sky(-30.0, -40.0, 1.0, 600.0, 180.0) };
  EXPECT_FALSE(planEffects(in).on("reshading"));
}

TEST(EffectPlan, ImpostorsOnlyWhenCloudsLieBeyondTheSwitchDistance)
{
  EffectPlanInputs in = baseline();
  EXPECT_TRUE(planEffects(in).on("impostors")); // everywhere: clouds at every distance
  // A 50 m circle right under a camera inside its band: every cloud within hypot(50, 450) m.
  in.layers[0].region.shape = LayerRegion::Shape::Circle;
  in.layers[0].region.centreLatDeg = 47.0;
  in.layers[0].region.centreLonDeg = 11.0;
  in.layers[0].region.radiusM = 50.0;
  in.layers[0].baseMslM = 1100.0;
  in.layers[0].topMslM = 1200.0;
  in.camera = std::vector<CameraSample>{ { 0.0, { 0.0, 0.0, 650.0 } } }; // 1,150 m MSL
  const EffectPlan plan = planEffects(in);
  EXPECT_FALSE(plan.on("impostors")) << plan.at("impostors").reason;
}

TEST(EffectPlan, SplatsOnlyWhenTheCameraComesNearALayer)
{
  EffectPlanInputs in = baseline();
  const EffectPlan far = planEffects(in); // 4,500 m MSL: 2,400 m above the tops
  EXPECT_FALSE(far.on("fly_through_splats"));
  EXPECT_TRUE(contains(far.at("fly_through_splats").reason, "2400 m"));
  EXPECT_TRUE(contains(far.at("fly_through_splats").reason, "200 m switch distance"));

  // Descending to 150 m above the tops, inside the switch distance.
  in.camera->push_back({ 60.0, { 0.0, 0.0, 1750.0 } });
  EXPECT_TRUE(planEffects(in).on("fly_through_splats"));

  // A region the track stays 10 km from: off although the height is in the band.
  in.layers[0].region.shape = LayerRegion::Shape::Circle;
  in.layers[0].region.centreLatDeg = 47.2;
  in.layers[0].region.centreLonDeg = 11.0;
  in.layers[0].region.radiusM = 10000.0;
  const EffectPlan outside = planEffects(in);
  EXPECT_FALSE(outside.on("fly_through_splats")) << outside.at("fly_through_splats").reason;

  // Unknown track: kept on, conservatively.
  in.camera.reset();
  const EffectPlan unknown = planEffects(in);
  EXPECT_TRUE(unknown.on("fly_through_splats"));
  EXPECT_TRUE(contains(unknown.at("fly_through_splats").reason, "conservative"));
}

TEST(EffectPlan, SplitOnlyWhenAnObjectIsInALayer)
{
  EffectPlanInputs in = baseline();
  EXPECT_FALSE(planEffects(in).on("split_impostors")); // no object
  in.objects = { { "tower", { 0.0, 0.0, 20.0 }, { 6.0, 6.0, 20.0 } } }; // 500-540 m MSL
  const EffectPlan below = planEffects(in);
  EXPECT_FALSE(below.on("split_impostors"));
  EXPECT_TRUE(contains(below.at("split_impostors").reason, "none of the 1 object(s)"));
  in.objects.push_back({ "balloon", { 100.0, 0.0, 1000.0 }, { 10.0, 10.0, 10.0 } }); // 1,500 m
  const EffectPlan inside = planEffects(in);
  EXPECT_TRUE(inside.on("split_impostors"));
  EXPECT_TRUE(contains(inside.at("split_impostors").reason, "'balloon'"));
}

TEST(EffectPlan, SheetFogOnlyInsideASheetLayer)
{
  EffectPlanInputs in = baseline();
  in.camera = std::vector<CameraSample>{ { 0.0, { 0.0, 0.0, 1000.0 } } }; // 1,500 m: in the band
  const EffectPlan cumulus = planEffects(in);
  EXPECT_FALSE(cumulus.on("sheet_fog")); // cumulus is no sheet
  in.layers[0].type = CloudType::Stratus;
  EXPECT_TRUE(planEffects(in).on("sheet_fog"));
  in.camera = std::vector<CameraSample>{ { 0.0, { 0.0, 0.0, 3000.0 } } }; // 3,500 m: above
  const EffectPlan above = planEffects(in);
  EXPECT_FALSE(above.on("sheet_fog"));
  EXPECT_TRUE(contains(above.at("sheet_fog").reason, "1400 m"));
  // Overcast cumulus counts as a sheet.
  in.layers[0].type = CloudType::CumulusMediocris;
  in.layers[0].cover = CloudCover::Overcast;
  in.camera = std::vector<CameraSample>{ { 0.0, { 0.0, 0.0, 1000.0 } } };
  EXPECT_TRUE(planEffects(in).on("sheet_fog"));
}

TEST(EffectPlan, FarFieldOnlyWhenTheVisibleRangeReachesIt)
{
  EffectPlanInputs in = baseline();
  in.visibilityM = 5000.0;
  const EffectPlan hazy = planEffects(in);
  EXPECT_FALSE(hazy.on("far_field_impostors"));
  EXPECT_TRUE(contains(hazy.at("far_field_impostors").reason, "5000 m"));
  in.visibilityM = 60000.0;
  EXPECT_TRUE(planEffects(in).on("far_field_impostors"));
  // Without a visibility the assumed 10 km is within the 20 km far-field distance.
  in.visibilityM.reset();
  EXPECT_FALSE(planEffects(in).on("far_field_impostors"));
  // A 3 km circle around the track: no cloud beyond 20 km.
  in.visibilityM = 60000.0;
  in.layers[0].region.shape = LayerRegion::Shape::Circle;
  in.layers[0].region.centreLatDeg = 47.0;
  in.layers[0].region.centreLonDeg = 11.0;
  in.layers[0].region.radiusM = 3000.0;
  EXPECT_FALSE(planEffects(in).on("far_field_impostors"));
}

TEST(EffectPlan, InterCloudShadowsByLayersAndCoverage)
{
  EffectPlanInputs in = baseline();
  in.layers[0].coverage = 0.3;
  const EffectPlan sparse = planEffects(in);
  EXPECT_FALSE(sparse.on("inter_cloud_shadows"));
  EXPECT_TRUE(contains(sparse.at("inter_cloud_shadows").reason, "0.300"));
  in.layers[0].coverage = 0.75;
  EXPECT_TRUE(planEffects(in).on("inter_cloud_shadows"));
  in.layers[0].coverage = 0.3;
  in.layers.push_back(layer(CloudType::Altocumulus, 4000.0, 5000.0, 0.2));
  EXPECT_TRUE(planEffects(in).on("inter_cloud_shadows"));
  // Neither light reaches a layer: no shadow.
  in.sky = { sky(-40.0, -40.0) };
  EXPECT_FALSE(planEffects(in).on("inter_cloud_shadows"));
}

TEST(EffectPlan, MoonlightOnlyAtNightWithTheMoonUp)
{
  EffectPlanInputs in = baseline();
  in.sky = { sky(40.0, 30.0, 1.0) };
  EXPECT_FALSE(planEffects(in).on("moonlight")); // the sun outshines it
  in.sky = { sky(-30.0, 30.0, 1.0) };
  const EffectPlan night = planEffects(in);
  EXPECT_TRUE(night.on("moonlight"));
  EXPECT_TRUE(night.layers[0].moonLit);
  in.sky = { sky(-30.0, -20.0, 1.0) };
  EXPECT_FALSE(planEffects(in).on("moonlight")); // moon down
}

TEST(EffectPlan, MoonMotionReshadesAtNight)
{
  EffectPlanInputs in = baseline();
  in.sky = { sky(-30.0, 30.0, 1.0, 0.0), { 600.0, dirAt(-30.0, 180.0), dirAt(32.0, 90.0), 1.0 } };
  const EffectPlan plan = planEffects(in);
  EXPECT_TRUE(plan.on("reshading"));
  EXPECT_TRUE(contains(plan.at("reshading").reason, "the moon 2.000 deg"));
}

TEST(EffectPlan, SkyAmbientWithDaylightOrTwilight)
{
  EffectPlanInputs in = baseline();
  in.sky = { sky(-10.0) };
  EXPECT_TRUE(planEffects(in).on("sky_ambient"));
  in.sky = { sky(-25.0) };
  const EffectPlan night = planEffects(in);
  EXPECT_FALSE(night.on("sky_ambient"));
  EXPECT_TRUE(contains(night.at("sky_ambient").reason, "-25.0 deg"));
}

TEST(EffectPlan, WindMotionOnlyWhenCloudsMoveNoticeably)
{
  EffectPlanInputs in = baseline();
  EXPECT_FALSE(planEffects(in).on("wind_motion")); // still air
  in.layers[0].windSpeedMps = 0.1; // 6 m over 60 s, below 10 m
  const EffectPlan slow = planEffects(in);
  EXPECT_FALSE(slow.on("wind_motion"));
  EXPECT_TRUE(contains(slow.at("wind_motion").reason, "6 m"));
  in.layers[0].windSpeedMps = 5.0;
  EXPECT_TRUE(planEffects(in).on("wind_motion"));
}

TEST(EffectPlan, LayersFromWeather)
{
  CloudLayer l;
  l.type = CloudType::Cumulonimbus;
  l.base = LayerHeight{ 750.0, true };
  const PlanLayer p = planLayerFor(l, 3.0);
  EXPECT_DOUBLE_EQ(p.baseMslM, 753.0);
  EXPECT_DOUBLE_EQ(p.topMslM, 753.0 + maxLayerDepthM(CloudType::Cumulonimbus));
  EXPECT_TRUE(p.bandEstimated);
  EXPECT_THROW(planLayerFor(l, std::nullopt), InputError);
}

TEST(EffectPlan, RefusesBadInputs)
{
  EffectPlanInputs in = baseline();
  in.sky.clear();
  EXPECT_THROW(planEffects(in), InputError);
  in = baseline();
  in.layers[0].topMslM = in.layers[0].baseMslM;
  EXPECT_THROW(planEffects(in), InputError);
  in = baseline();
  in.durationS = 0.0;
  EXPECT_THROW(planEffects(in), InputError);
}

TEST(EffectPlan, SampledSkyMovesAtTheEarthsRate)
{
  // Innsbruck, 2024-07-14 13:30 UTC, an hour of simulated time (600 s at rate 6). The sun moves
  // along its diurnal circle at 15 deg/h times cos(declination 21.6 deg) = 13.9 deg; the chord
  // between the end directions is a little shorter. Tolerance 0.5 deg covers the chord.
  const UtcTime start = parseUtcTime("2024-07-14T13:30:00Z");
  const auto samples = sampleSky(start, 600.0, 6.0, { 47.26, 11.34, 581.0 }, 5);
  ASSERT_EQ(samples.size(), 5u);
  EXPECT_DOUBLE_EQ(samples.back().simTimeS, 3600.0);
  const double moved =
    std::acos(glm::dot(samples.front().sunEnu, samples.back().sunEnu)) / DEG;
  EXPECT_NEAR(moved, 13.9, 0.5);
  EXPECT_THROW(sampleSky(start, 60.0, 1.0, { 47.26, 11.34, 581.0 }, 1), InputError);
  // Across midnight and a month's end: 23:59:30 on 31 July plus 60 s is 1 August 00:00:30; the
  // same ephemeris at the same instant, so to rounding (1e-12).
  const auto late = sampleSky(parseUtcTime("2024-07-31T23:59:30Z"), 60.0, 1.0, { 47.26, 11.34, 581.0 }, 7);
  const auto direct = sunAndMoonPosition(parseUtcTime("2024-08-01T00:00:30Z"), { 47.26, 11.34, 581.0 });
  EXPECT_NEAR(glm::distance(late.back().sunEnu, direct.sun.enu), 0.0, 1e-12);
  EXPECT_NEAR(glm::distance(late.back().moonEnu, direct.moon.enu), 0.0, 1e-12);
}
