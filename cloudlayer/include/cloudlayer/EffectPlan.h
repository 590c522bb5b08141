#pragma once
// The effect plan (issue #8 part 3): from a scene's weather, time span, sun and moon, camera
// track and objects, decide which effects are simulated at all, each with one sentence giving the
// numbers that decided it. The renderer computes nothing the plan leaves out. `sim_demo explain
// SCENE` prints it.
//
// planEffects is pure: the caller passes the sun and moon sampled over the span (sampleSky does
// it from Ephemeris.h), the camera track as sampled positions (from a flight path or a fixed
// camera; std::nullopt when the track is not known, e.g. a path file before the flight-path code
// lands: then every effect that depends on the track stays on, conservatively, and says so).
//
// Rules (in this order of precedence for each effect):
//   0. An effect whose scene switch is off (SceneEffects) is off, "disabled by the scene":
//      `impostors` turns off impostors, split_impostors and far_field_impostors (the latter two
//      are kinds of impostors); `split_clouds` turns off split_impostors;
//      `multiple_forward_scattering` turns off multiple_forward_scattering. A clear sky (no
//      layer) turns every cloud effect off.
//   multiple_forward_scattering (the sun's light through each cloud, DESIGN.md §3): per layer,
//      lightForCloud at the layer's TOP altitude (the part the sun reaches first and leaves
//      last, so a high layer lit at sunset keeps it) for every sky sample; a layer is sun-lit
//      when some sample gives LightSource::Sun. On when at least one layer is sun-lit; the
//      per-layer decision is in EffectPlan::layers.
//   eye_phase_anisotropy: on unless the phase function is isotropic.
//   reshading (re-shade over time): on only when the light source (the sun; the moon too when
//      moonlight is on) moves by more than reshadeAngleDeg from its first sample over the span
//      (largest angle between the first direction and any later sample); off when neither the
//      sun nor the moon reaches any layer (nothing to re-shade).
//   impostors: on when some layer's clouds lie farther than the fly-through switch distance
//      from some camera sample (horizontal distance to the region's farthest point, or the
//      vertical distance to the band); for a region "everywhere" always. Unknown track: on.
//   fly_through_splats: on only when some camera sample comes within switchDistanceM of a
//      layer's cloud volume, taken as the whole slab [base, top] over the layer's region.
//      Conservative: the slab holds every cloud of the layer (clouds fill only `coverage` of
//      it), so "off" is certain and "on" may be spared later per cloud; the region distance of a
//      box is measured to the nearest point of the box clamped in latitude and longitude.
//      Samples must be dense enough (the caller's step times the speed below the switch
//      distance) for the test to see every approach.
//   split_impostors: on only when an object lies within a layer's band (its vertical extent
//      overlaps [base, top]) and region (its centre within the region, widened by its
//      horizontal half-size).
//   sheet_fog (sheets' fog, the camera inside a sheet layer): on only when a stratus,
//      stratocumulus or overcast/obscured (OVC, VV) layer exists AND some camera sample lies in
//      its band and region. Unknown track with such a layer: on.
//   far_field_impostors: on only when the visible range (the weather's visibility; without one
//      assumedVisibilityM) exceeds farFieldDistanceM and some layer's clouds reach beyond
//      farFieldDistanceM from some camera sample (as for impostors).
//   inter_cloud_shadows: on only when the sun or the moon reaches some layer and there is more
//      than one layer or a layer's coverage exceeds shadowCoverage.
//   moonlight: on only when, for some sky sample and layer, the moon's direct light is the
//      brighter at the layer (lightForCloud picks LightSource::Moon: the sun is down there and
//      the moon is up and lit).
//   sky_ambient: on only when some sky sample has daylight or twilight at the observer: the
//      sun's elevation above twilightSunElevationDeg (-18 deg, astronomical twilight).
//   wind_motion: on only when some layer has a wind speed above 0 AND speed times the flown
//      duration (the wind moves clouds in flight time, not the sun's accelerated time) exceeds
//      windNoticeableM.
//
// Not decided here yet: which clouds are out of view (needs the clouds themselves and the
// camera's frustum per frame; the cloud pass does it).
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <glm/vec3.hpp>

#include "cloudlayer/CloudType.h"
#include "cloudlayer/FlightSegments.h"
#include "cloudlayer/GeoFrame.h"
#include "cloudlayer/PhaseFunction.h"
#include "cloudlayer/ReshadeRule.h"
#include "cloudlayer/SceneFile.h"
#include "cloudlayer/UtcTime.h"
#include "cloudlayer/Weather.h"

namespace cloudlayer
{

/// A cloud layer as the plan sees it: type, cover, coverage, band (metres MSL), region, wind.
struct PlanLayer
{
  CloudType type = CloudType::CumulusMediocris;
  CloudCover cover = CloudCover::Scattered;
  double coverage = 0.4375;
  double baseMslM = 0.0;
  double topMslM = 0.0;
  /// True when the band was estimated (METAR layers give no top; `///` gives no base).
  bool bandEstimated = false;
  LayerRegion region;
  double windSpeedMps = 0.0;
};

/// Conservative upper bound on a layer's depth when the weather gives no top (METAR), metres:
/// cumulonimbus 15,000 (tops to the tropopause), congestus 6,000, mediocris 2,000, humilis
/// 1,000, stratocumulus 1,000, stratus 1,000, altocumulus 1,000, cirrus 3,000 (typical
/// meteorological extents, chosen on the high side).
double maxLayerDepthM(CloudType type);

/// The plan's view of a weather layer: the band in metres MSL with `elevationM` (the scene's
/// ground elevation). No top: base + maxLayerDepthM; no base: the dew-point estimate, else the
/// ground (conservative). Throws InputError when a height is AGL and no elevation is known.
PlanLayer planLayerFor(const CloudLayer& layer, std::optional<double> elevationM);

/// The sun and the moon at one simulated instant, directions to them in the observer's ENU.
struct SkySample
{
  double simTimeS = 0.0; ///< simulated seconds since the start (flight time times the rate)
  glm::dvec3 sunEnu{ 0.0, 0.0, 1.0 };
  glm::dvec3 moonEnu{ 0.0, 0.0, -1.0 };
  double moonIlluminatedFraction = 0.0;
};

/// The sun and moon at `samples` (>= 2) instants evenly spread over the simulated span
/// durationS * timeRate from `start` (seconds added ignoring leap seconds), seen from `observer`
/// (Ephemeris.h). Throws InputError for samples < 2 or a negative or non-finite span.
std::vector<SkySample> sampleSky(const UtcTime& start,
  double durationS,
  double timeRate,
  const GeodeticPosition& observer,
  int samples = 25);

/// One camera position: flight time (seconds) and ENU metres at the scene's origin.
struct CameraSample
{
  double timeS = 0.0;
  glm::dvec3 enuM{ 0.0 };
};

/// An object clouds may split around, as an axis-aligned box in ENU (a sphere's box).
struct PlanObject
{
  std::string name;
  glm::dvec3 centreEnuM{ 0.0 };
  glm::dvec3 halfSizeM{ 0.0 };
};

struct EffectThresholds
{
  /// Re-shade when the light moved more than this: ReshadeRule.h's threshold, the one the
  /// pass's re-shade policy (CloudPassPlan.h) applies, so the plan and the work agree.
  double reshadeAngleDeg = DEFAULT_RESHADE_THRESHOLD_DEG;
  double switchDistanceM = DEFAULT_SWITCH_DISTANCE_M; ///< fly-through switch distance
  double farFieldDistanceM = 20000.0; ///< beyond it clouds may be far-field impostors
  double assumedVisibilityM = 10000.0; ///< when the weather gives none (METAR's "10 km or more")
  double windNoticeableM = 10.0; ///< the drift over the flight that counts as motion
  double shadowCoverage = 0.5;   ///< one layer above this coverage shades its own clouds
  double twilightSunElevationDeg = -18.0; ///< astronomical twilight
};

struct EffectPlanInputs
{
  GeodeticPosition origin; ///< the ENU frame's origin (scene origin at ground elevation)
  double durationS = 60.0; ///< flight time
  double timeRate = 1.0;   ///< simulated seconds per flight second (the sun's motion)
  std::vector<PlanLayer> layers;
  std::optional<double> visibilityM;
  std::vector<SkySample> sky; ///< at least one
  /// The camera track; std::nullopt when not known (cameraUnknownReason says why).
  std::optional<std::vector<CameraSample>> camera;
  std::string cameraUnknownReason = "the camera track is not known";
  std::vector<PlanObject> objects;
  SceneEffects switches;
  PhaseKind phase = PhaseKind::Rayleigh; ///< the paper's phase function
  EffectThresholds thresholds;
};

/// One effect's decision.
struct EffectDecision
{
  std::string name; ///< stable snake_case, one of effectNames()
  bool on = false;
  std::string reason; ///< one sentence with the numbers that decided it
};

/// Per layer: whether the sun, the moon reaches it over the span.
struct LayerLighting
{
  bool sunLit = false;
  bool moonLit = false;
  double maxSunElevationDeg = -90.0; ///< the sun's highest elevation over the span (observer)
};

struct EffectPlan
{
  std::vector<EffectDecision> effects; ///< in effectNames() order
  std::vector<LayerLighting> layers;   ///< parallel to the inputs' layers
  /// The decision named `name`; throws InputError for an unknown name.
  const EffectDecision& at(std::string_view name) const;
  bool on(std::string_view name) const { return at(name).on; }
};

/// The effects, in the order the plan lists them: multiple_forward_scattering,
/// eye_phase_anisotropy, reshading, impostors, fly_through_splats, split_impostors, sheet_fog,
/// far_field_impostors, inter_cloud_shadows, moonlight, sky_ambient, wind_motion.
const std::vector<std::string>& effectNames();

/// The plan (rules above). Throws InputError for empty sky samples, a non-finite or
/// non-positive duration, a negative time rate, or a layer whose top is not above its base.
EffectPlan planEffects(const EffectPlanInputs& inputs);

/// The inputs for a scene with a fixed camera, or for a path (then `camera` std::nullopt and
/// the reason names the path file), sky sampled with sampleSky. Thresholds default.
EffectPlanInputs effectPlanInputsForScene(const Scene& scene, int skySamples = 25);

} // namespace cloudlayer
