#pragma once
// Scene clouds: from a scene's weather (Weather.h) to the shaded clouds a frame draws, as pure
// steps that `sim_demo run SCENE` chains (issue #6 item 4):
//   1. cloudFieldLayer: a weather layer -> the CloudFieldLayer of its field (CloudField.h):
//      type, coverage, base and top MSL (AGL heights plus the scene's elevation), region, seed,
//      density and particle-size scales, wind (anchored at the scene's origin);
//   2. selectSceneClouds: the clouds of every field around the camera track, within a draw
//      radius, at most `maxClouds` of them, nearest the track first (the splat pass pays for
//      every particle on screen, and much more for the ones the camera is inside of);
//   3. shadeSceneClouds: the light at each cloud's altitude (CloudLight.h, for the sun and moon
//      of Ephemeris.h), each cloud's own I_0 past the clouds upstream (CloudShadowMap.h), then
//      pass 1 per cloud (ForwardScattering.h) in the render frame.
#include <cstddef>
#include <cstdint>
#include <vector>

#include <glm/vec3.hpp>

#include "cloudlayer/CloudField.h"
#include "cloudlayer/CloudInstance.h"
#include "cloudlayer/CloudLight.h"
#include "cloudlayer/EyeScattering.h"
#include "cloudlayer/FloatingOrigin.h"
#include "cloudlayer/GeoFrame.h"
#include "cloudlayer/PhaseFunction.h"
#include "cloudlayer/Weather.h"

namespace cloudlayer
{

/// A layer's thickness (metres) when its weather gives no top (METAR layers): the middle of the
/// usual vertical extent of the type (WMO International Cloud Atlas descriptions, rounded):
/// humilis 500, mediocris 1000, congestus 3000, cumulonimbus 8000, stratocumulus 500, stratus
/// 300, altocumulus 500, cirrus 1000.
double typicalLayerThicknessM(CloudType type);

/// The radius (metres) an `Everywhere` layer's AroundObserver region gets: the clouds are only
/// drawn within the draw radius anyway; this bounds the field's own queries.
inline constexpr double EVERYWHERE_REGION_RADIUS_M = 100000.0;

/// Layer `layer` of a scene whose ground is `elevationM` metres MSL, its wind blowing at
/// `windAnchor` (the scene's origin). Base: the layer's base, or its estimated convective base
/// (AGL) when the report gives none; heights AGL are raised by `elevationM`. Top: the layer's top,
/// or the base plus typicalLayerThicknessM. Region: Everywhere -> AroundObserver
/// (EVERYWHERE_REGION_RADIUS_M), Box -> LatLonBox, Circle -> GeoCircle. No wind: calm.
/// Throws InputError (`error: cloud layer N: ...`, N from 1) for a layer without a base or with a
/// top not above its base.
CloudFieldLayer cloudFieldLayer(const CloudLayer& layer,
  double elevationM,
  const GeodeticPosition& windAnchor,
  std::size_t layerIndex = 0);

/// cloudFieldLayer for each layer of `weather`, in order.
std::vector<CloudFieldLayer> cloudFieldLayers(const Weather& weather,
  double elevationM,
  const GeodeticPosition& windAnchor);

/// How many clouds a scene draws, and how fine. The defaults keep a 1280x720 llvmpipe frame
/// near a second outside clouds: 24 clouds of 600 particles (14,400 splats).
struct SceneCloudBudget
{
  double drawRadiusM = 15000.0;        ///< clouds whose base centre is within this of the track
  std::size_t maxClouds = 24;          ///< at most this many, nearest the track first; >= 1
  std::size_t particlesPerCloud = 600; ///< CloudBuilder particleCount per cloud; >= 1
};

/// Throws InputError naming the bad field (radius not in (0, 2000 km], a count of 0).
void validateSceneCloudBudget(const SceneCloudBudget& budget);

/// A cloud chosen for a scene: which field it came from and how near the track it is.
struct SceneCloud
{
  std::size_t layer = 0; ///< index into the fields
  FieldCloud cloud;
  double trackDistanceM = 0.0; ///< straight-line (ECEF) distance from its base centre to the
                               ///< nearest track point
};

/// The clouds of `fields` at `timeS` within budget.drawRadiusM of any point of `track` (at least
/// one point), each once (a cloud near several track points counts by its nearest), sorted by
/// trackDistanceM (ties: layer, then cell id) and cut to budget.maxClouds. Throws InputError for
/// an empty track or a bad budget.
std::vector<SceneCloud> selectSceneClouds(const std::vector<CloudField>& fields,
  const std::vector<GeodeticPosition>& track,
  double timeS,
  const SceneCloudBudget& budget);

/// The sun and moon for a scene, as lightForCloud takes them (local ENU at the scene's origin).
struct SceneSun
{
  glm::dvec3 sunDir{ 0.0, 0.0, 1.0 };
  glm::dvec3 moonDir{ 0.0, 0.0, 1.0 };
  double moonIlluminatedFraction = 0.0;
};

/// A cloud ready for the splat pass: its particles in the render frame, pass 1's I_k, the light
/// it was shaded for.
struct ShadedCloud
{
  SceneCloud source;
  Particles particles;             ///< render frame (metres)
  std::vector<glm::vec3> incident; ///< ForwardScatteringResult::incident
  CloudLight light;                ///< at the cloud's base altitude
  double transmittance = 1.0;      ///< past the other clouds (CloudShadowMap)
  glm::dvec3 sunlight{ 0.0 };      ///< I_0 used: light.direct * transmittance
  /// The eye pass for this cloud (sceneEyeSettings): its phase, the octaves and the sky ambient.
  EyeScatteringSettings eye;
};

/// The eye-pass settings a scene's cloud is drawn with (DESIGN.md §2's ambient): `phase`, the
/// higher scattering orders with the default octaves (MultipleScatteringOctaves{}: the fit under
/// OctaveBound::LightRemoved, which creates no light) on pass 1's `sunlight`, and the sky light
/// `light.sky.meanRadiance` as the isotropic ambient (EyeScattering.h). Pure.
EyeScatteringSettings sceneEyeSettings(
  const CloudLight& light, const glm::dvec3& sunlight, const PhaseFunction& phase);

/// Builds (budget.particlesPerCloud particles each), lights and shades `clouds` in `origin`'s
/// render frame. The directions of `sun` are taken as the render frame's (the curvature over a
/// draw radius of 15 km turns them by 0.13 degrees). With `shadeFrom` > 0 the clouds before it
/// only cast their shadows (CloudShadowMap) on the others and are not returned: the result holds
/// clouds[shadeFrom..], each shaded as the full call would shade it (cloud streaming adds clouds
/// next to ones already shaded). Throws InputError as the steps do, and for shadeFrom past the
/// end.
std::vector<ShadedCloud> shadeSceneClouds(const std::vector<SceneCloud>& clouds,
  const FloatingOrigin& origin,
  const SceneSun& sun,
  const SceneCloudBudget& budget,
  const PhaseFunction& phase = PhaseFunction::cloudDroplets(),
  std::size_t shadeFrom = 0);

} // namespace cloudlayer
