#include "cloudlayer/CloudPassPlan.h"

#include <algorithm>
#include <cmath>
#include <string>

#include <glm/geometric.hpp>

#include "cloudlayer/ConfigReader.h"
#include "cloudlayer/Errors.h"
#include "cloudlayer/SplatInstances.h"

namespace cloudlayer
{

CloudPassSettings cloudPassSettingsForPlan(
  const EffectPlan& plan, CloudPassSettings base, const EffectThresholds& thresholds)
{
  validateCloudPassSettings(base);
  const bool impostors = plan.on("impostors");
  const bool flyThrough = plan.on("fly_through_splats");
  if (!impostors)
  {
    base.mode = CloudPassMode::Splats;
  }
  else if (!flyThrough && base.mode == CloudPassMode::Auto &&
    thresholds.switchDistanceM >= base.switchDistanceM)
  {
    base.mode = CloudPassMode::Impostors;
  }
  if (!plan.on("sheet_fog"))
  {
    base.sheetFog = false;
  }
  if (!plan.on("far_field_impostors"))
  {
    base.farFieldDistanceM = 0.0; // every cloud drawn alone (always exact: the far field only saves work)
  }
  return base;
}

double impostorFramingRadiusM(const Particles& particles)
{
  if (particles.empty())
  {
    throw InputError("impostor framing radius: expected at least one particle");
  }
  const glm::dvec3 centre = fitBounds(particles).centre;
  double radius = 0.0;
  for (std::size_t k = 0; k < particles.size(); ++k)
  {
    const SplatInstance s = makeSplatInstance(particles, k, glm::vec3(0.0f), glm::dvec3(0.0));
    radius = std::max(radius, glm::length(glm::dvec3(s.centre) - centre) + double(s.halfSizeM));
  }
  return radius;
}

double splatReachBeyondBoundsM(const OrientedBox& bounds, double framingRadiusM, double factor)
{
  if (!(framingRadiusM >= 0.0 && std::isfinite(framingRadiusM)))
  {
    throw InputError("splat reach: framing radius: expected a finite number >= 0, found " +
      formatNumber(framingRadiusM));
  }
  if (!(factor >= 0.0 && std::isfinite(factor)))
  {
    throw InputError(
      "splat reach: factor: expected a finite number >= 0, found " + formatNumber(factor));
  }
  const double nearestSurface =
    std::min({ bounds.halfExtentsM.x, bounds.halfExtentsM.y, bounds.halfExtentsM.z });
  return std::max(0.0, factor * framingRadiusM - nearestSurface);
}

ReshadePolicy reshadePolicyForPlan(const EffectPlan& plan, double thresholdDeg)
{
  if (!(thresholdDeg > 0.0 && thresholdDeg <= 180.0))
  {
    throw InputError("re-shade policy: threshold: expected (0, 180] degrees, found " +
      formatNumber(thresholdDeg));
  }
  return { plan.on("reshading"), thresholdDeg };
}

bool shouldReshade(
  const ReshadePolicy& policy, const glm::dvec3& lastShadedSunDir, const glm::dvec3& currentSunDir)
{
  // Evaluated first so that bad directions are refused whether or not the policy is enabled.
  const bool needed = needsReshade(lastShadedSunDir, currentSunDir, policy.thresholdDeg);
  return policy.enabled && needed;
}

std::string_view effectHonouredByName(EffectHonouredBy how)
{
  switch (how)
  {
    case EffectHonouredBy::PassSettings:
      return "pass settings";
    case EffectHonouredBy::ReshadePolicy:
      return "re-shade policy";
    case EffectHonouredBy::Caller:
      return "caller";
    case EffectHonouredBy::NotImplemented:
      break;
  }
  return "not implemented";
}

const std::vector<EffectCounterProof>& effectCounterProofs()
{
  using H = EffectHonouredBy;
  static const std::vector<EffectCounterProof> proofs = {
    { "multiple_forward_scattering", H::Caller, "" },
    { "eye_phase_anisotropy", H::Caller, "" },
    { "reshading", H::ReshadePolicy, "reshades" },
    { "impostors", H::PassSettings, "impostors_drawn, impostors_regenerated, texture_bytes" },
    { "fly_through_splats", H::PassSettings, "splat_clouds, particles_splatted" },
    { "split_impostors", H::NotImplemented, "split_clouds" },
    { "sheet_fog", H::PassSettings, "" },
    { "far_field_impostors", H::PassSettings, "impostors_drawn, impostors_regenerated" },
    { "inter_cloud_shadows", H::NotImplemented, "" },
    { "moonlight", H::Caller, "" },
    { "sky_ambient", H::Caller, "" },
    { "wind_motion", H::Caller, "" },
  };
  return proofs;
}

const EffectCounterProof& effectCounterProof(std::string_view effect)
{
  for (const EffectCounterProof& p : effectCounterProofs())
  {
    if (p.effect == effect)
    {
      return p;
    }
  }
  throw InputError("effect counter proof: unknown effect '" + escapeForMessage(effect) + "'");
}

} // namespace cloudlayer
