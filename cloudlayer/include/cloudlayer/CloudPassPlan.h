#pragma once
// The effect plan (EffectPlan.h) turned into what the cloud pass (vtkCloudLayerPass) and its
// caller do, so that an effect the plan leaves out does zero work (issue #8 part 3), and which
// counter of CONTRACTS.md §7 (CloudPassCounters.h) proves it.
//
// Only switches OFF: an effect the plan keeps leaves the base settings as they are (a user's
// `mode = splats`, the reference, stays splats even where the plan would allow impostors).
//  - impostors off                  -> mode Splats (every cloud as splats; impostors_drawn and
//                                      impostors_regenerated 0, texture_bytes 0).
//  - impostors on, fly_through_splats off, base mode Auto
//                                   -> mode Impostors (the fly-through rule never runs; the
//                                      switch distance and hysteresis no longer matter). Only
//                                      when the plan was made with a switch distance at least
//                                      the pass's (thresholds.switchDistanceM >=
//                                      base.switchDistanceM): otherwise the plan's "no camera
//                                      sample within the switch distance" does not cover the
//                                      pass's larger distance and the mode stays Auto.
//  - sheet_fog off                  -> sheetFog false: the pass draws no sheet fog (no depth
//                                      copy, no quad; GetSheetFogDraws() 0; no §7 counter for it,
//                                      the names are fixed).
//  - far_field_impostors off        -> farFieldDistanceM 0 (no sector impostors: every cloud is
//                                      drawn alone; CloudPassCounters' far_field_captures and
//                                      far_field_sectors_drawn 0, the shares of
//                                      impostors_regenerated and impostors_drawn). Always safe:
//                                      the far field only saves work. The plan's threshold
//                                      (EffectThresholds::farFieldDistanceM, 20 km) is not the
//                                      pass's distance (CloudPassSettings, 10 km): make the plan
//                                      with the pass's distance for "on" to mean the pass merges.
//  - reshading off                  -> ReshadePolicy disabled: shouldReshade is always false, so
//                                      the caller calls neither pass 1 nor SetCloudIncident and
//                                      the `reshades` counter does not grow. On: needsReshade
//                                      (ReshadeRule.h) at the policy's threshold.
//
// What the pass itself cannot switch off (no setting for it; the integrator's list):
//  - fly_through_splats off does not make splat_clouds 0 in every case: in mode Impostors the
//    pass still draws splats for a cloud whose framing sphere (times IMPOSTOR_FRAMING_FACTOR)
//    holds the eye, and for a cloud with no impostor yet that the regeneration budget or the
//    texture pool does not serve that frame. The plan's slab test keeps the eye switchDistanceM
//    from the layer's band, which keeps it out of the spheres only for clouds whose sphere
//    reaches less than that beyond their bounds: splatReachBeyondBoundsM says how far it
//    reaches (a 1,500-particle cumulus humilis: 324 m, so a plan at the default 200 m says
//    "off" for a track 210 to 300 m above its band where the pass does draw splats). Make the
//    plan with thresholds.switchDistanceM >= max(pass switch distance, the largest reach) for
//    "off" to mean zero splats (the budget fallback aside).
//  - split_impostors: nothing to switch: the pass splits only a cloud drawn as an impostor whose
//    bounds meet an object it was given (vtkCloudLayerPass::SetObjects / AddObject;
//    SplitImpostor.h), so with no object in a cloud split_clouds is 0 and no extra capture is
//    made. Give the pass the plan's objects (in the render frame) for "on" to split.
//  - inter_cloud_shadows: not implemented.
//  - multiple_forward_scattering (pass 1), moonlight, sky_ambient, eye_phase_anisotropy,
//    wind_motion: the caller's work before the pass (computeForwardScattering's incident light,
//    EyeScatteringSettings' phase, octaves and ambient radiance via SetCloudEyeSettings, the
//    clouds' positions); no pass setting and no counter (shading_ms times the eye pass only).
//  - clouds out of view: decided per frame by the pass's frustum test, not by the plan; the
//    counters show it (no capture, no quad for a cloud outside the frustum).
//  - re-shading a moved sun: SetCloudIncident replaces the incident light but not the sun
//    direction the eye pass uses (AddCloud's directionToSun): the pass needs both.
#include <string_view>
#include <vector>

#include <glm/vec3.hpp>

#include "cloudlayer/Cloud.h"
#include "cloudlayer/CloudPassSettings.h"
#include "cloudlayer/EffectPlan.h"
#include "cloudlayer/ReshadeRule.h"

namespace cloudlayer
{

/// The pass's settings for `plan` (rules above), from `base`. `thresholds` are the ones the plan
/// was made with. Throws InputError when `base` is invalid (validateCloudPassSettings) or when
/// the plan lacks one of the effects it reads (EffectPlan::at).
CloudPassSettings cloudPassSettingsForPlan(
  const EffectPlan& plan, CloudPassSettings base, const EffectThresholds& thresholds = {});

/// vtkCloudLayerPass draws a cloud as splats, whatever its mode, while the eye is within this
/// factor times the cloud's framing sphere radius of its centre (an impostor cannot frame the
/// sphere from there). The same constant as the pass's (integration/src/vtkCloudLayerPass.cxx);
/// to be shared with it.
inline constexpr double IMPOSTOR_FRAMING_FACTOR = 1.05;

/// The radius (metres) of the sphere around fitBounds(particles).centre that holds every
/// particle's splat quad (SplatInstances.h: the quad's half size, beyond the particle's radius),
/// as vtkCloudLayerPass computes it. Throws InputError for no particles.
double impostorFramingRadiusM(const Particles& particles);

/// How far beyond its bounds (metres, >= 0) the pass may draw the cloud as splats in mode
/// Impostors: factor * framingRadiusM less the smallest half extent of `bounds` (the nearest the
/// bounds' surface comes to the centre), at least 0. An eye farther than this from the bounds is
/// outside the sphere. Throws InputError for a negative or non-finite radius or factor.
double splatReachBeyondBoundsM(const OrientedBox& bounds, double framingRadiusM,
  double factor = IMPOSTOR_FRAMING_FACTOR);

/// Whether re-shading runs at all, and at which threshold (degrees, as needsReshade's).
struct ReshadePolicy
{
  bool enabled = true;
  double thresholdDeg = DEFAULT_RESHADE_THRESHOLD_DEG;
};

/// The plan's `reshading` decision as a policy at `thresholdDeg` (in (0, 180]; throws InputError
/// otherwise). Make the plan with the same threshold (EffectThresholds::reshadeAngleDeg) so that
/// "off" means the sun never moves that far: the plan compares every sample with the first, as
/// the rule compares with the last shaded direction.
ReshadePolicy reshadePolicyForPlan(
  const EffectPlan& plan, double thresholdDeg = DEFAULT_RESHADE_THRESHOLD_DEG);

/// False when the policy is disabled; else needsReshade(lastShadedSunDir, currentSunDir,
/// policy.thresholdDeg). Throws as needsReshade does (checked even when disabled).
bool shouldReshade(
  const ReshadePolicy& policy, const glm::dvec3& lastShadedSunDir, const glm::dvec3& currentSunDir);

/// How an effect of the plan is honoured.
enum class EffectHonouredBy
{
  PassSettings,   ///< cloudPassSettingsForPlan switches the pass
  ReshadePolicy,  ///< reshadePolicyForPlan switches the caller's re-shades
  Caller,         ///< work the caller does before the pass (no pass setting)
  NotImplemented, ///< the pass does not do it yet
};

/// "pass settings", "re-shade policy", "caller", "not implemented".
std::string_view effectHonouredByName(EffectHonouredBy how);

/// Per effect: how it is honoured and the counters (CONTRACTS.md §7 names) that prove it, empty
/// when none does.
struct EffectCounterProof
{
  std::string_view effect;
  EffectHonouredBy how = EffectHonouredBy::NotImplemented;
  std::string_view counters; ///< e.g. "splat_clouds, particles_splatted"; empty: none
};

/// One entry per effectNames() name, in that order.
const std::vector<EffectCounterProof>& effectCounterProofs();
/// The entry for `effect`; throws InputError for an unknown name.
const EffectCounterProof& effectCounterProof(std::string_view effect);

} // namespace cloudlayer
