#include "cloudlayer/EffectPlan.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <sstream>

#include <GeographicLib/Geodesic.hpp>
#include <glm/geometric.hpp>

#include "cloudlayer/CloudLight.h"
#include "cloudlayer/Ephemeris.h"
#include "cloudlayer/Errors.h"

namespace cloudlayer
{

namespace
{
constexpr double DEG = 3.14159265358979323846 / 180.0;
constexpr double INF = std::numeric_limits<double>::infinity();

std::string num(double x, int decimals)
{
  if (std::isinf(x))
  {
    return x > 0 ? "unbounded" : "-unbounded";
  }
  std::ostringstream s;
  s.setf(std::ios::fixed);
  s.precision(decimals);
  s << x;
  return s.str();
}

// Metres: whole metres; kilometres above 10 km.
std::string metres(double m)
{
  if (std::isinf(m))
  {
    return "unbounded";
  }
  if (std::abs(m) >= 10000.0)
  {
    return num(m / 1000.0, 1) + " km";
  }
  return num(m, 0) + " m";
}

double geodesicM(double lat1, double lon1, double lat2, double lon2)
{
  double s12 = 0.0;
  GeographicLib::Geodesic::WGS84().Inverse(lat1, lon1, lat2, lon2, s12);
  return s12;
}

// Longitude difference a - b wrapped to (-180, 180].
double lonDiff(double a, double b)
{
  double d = std::fmod(a - b, 360.0);
  if (d > 180.0)
  {
    d -= 360.0;
  }
  if (d <= -180.0)
  {
    d += 360.0;
  }
  return d;
}

// Horizontal distance from a point to the nearest point of a region (0 inside).
double distanceToRegionM(const LayerRegion& region, double lat, double lon)
{
  switch (region.shape)
  {
  case LayerRegion::Shape::Everywhere:
    return 0.0;
  case LayerRegion::Shape::Circle:
    return std::max(0.0,
      geodesicM(region.centreLatDeg, region.centreLonDeg, lat, lon) - region.radiusM);
  case LayerRegion::Shape::Box:
    break;
  }
  if (region.contains(lat, lon))
  {
    return 0.0;
  }
  const double clampedLat = std::clamp(lat, region.latSouthDeg, region.latNorthDeg);
  double clampedLon = lon;
  const double width = std::fmod(region.lonEastDeg - region.lonWestDeg + 360.0, 360.0);
  const double fromWest = std::fmod(lon - region.lonWestDeg + 720.0, 360.0);
  if (fromWest > width)
  {
    // Outside the longitude range: the nearer edge.
    clampedLon = std::abs(lonDiff(lon, region.lonWestDeg)) < std::abs(lonDiff(lon, region.lonEastDeg))
      ? region.lonWestDeg
      : region.lonEastDeg;
  }
  return geodesicM(lat, lon, clampedLat, clampedLon);
}

// Horizontal distance from a point to the farthest point of a region (corners and edge
// midpoints of a box; +infinity for everywhere).
double farthestInRegionM(const LayerRegion& region, double lat, double lon)
{
  switch (region.shape)
  {
  case LayerRegion::Shape::Everywhere:
    return INF;
  case LayerRegion::Shape::Circle:
    return geodesicM(region.centreLatDeg, region.centreLonDeg, lat, lon) + region.radiusM;
  case LayerRegion::Shape::Box:
    break;
  }
  const double width = std::fmod(region.lonEastDeg - region.lonWestDeg + 360.0, 360.0);
  const double midLon = region.lonWestDeg + width / 2.0;
  const double midLat = (region.latSouthDeg + region.latNorthDeg) / 2.0;
  double best = 0.0;
  for (double la : { region.latSouthDeg, midLat, region.latNorthDeg })
  {
    for (double lo : { region.lonWestDeg, midLon, region.lonEastDeg })
    {
      best = std::max(best, geodesicM(lat, lon, la, lo));
    }
  }
  return best;
}

double verticalGapM(const PlanLayer& layer, double heightM)
{
  return std::max({ 0.0, layer.baseMslM - heightM, heightM - layer.topMslM });
}

double angleDeg(const glm::dvec3& a, const glm::dvec3& b)
{
  const double c = glm::dot(glm::normalize(a), glm::normalize(b));
  return std::acos(std::clamp(c, -1.0, 1.0)) / DEG;
}

double elevationDeg(const glm::dvec3& enu)
{
  return std::asin(std::clamp(glm::normalize(enu).z, -1.0, 1.0)) / DEG;
}

std::string layerLabel(const PlanLayer& layer, std::size_t index)
{
  return "layer " + std::to_string(index) + " (" + std::string(cloudTypeName(layer.type)) + ", " +
    num(layer.baseMslM, 0) + " to " + num(layer.topMslM, 0) + " m MSL" +
    (layer.bandEstimated ? ", band estimated" : "") + ")";
}

bool isSheet(const PlanLayer& layer)
{
  return layer.type == CloudType::Stratus || layer.type == CloudType::Stratocumulus ||
    layer.cover == CloudCover::Overcast || layer.cover == CloudCover::VerticalVisibility;
}

struct TrackPoint
{
  double timeS;
  double lat;
  double lon;
  double heightM;
};

// Days since 1970-01-01 of a proleptic Gregorian date, and back (the civil-calendar arithmetic
// over 400-year eras).
std::int64_t daysFromCivil(std::int64_t y, int m, int d)
{
  y -= m <= 2 ? 1 : 0;
  const std::int64_t era = (y >= 0 ? y : y - 399) / 400;
  const std::int64_t yoe = y - era * 400;
  const std::int64_t doy = (153 * (m + (m > 2 ? -3 : 9)) + 2) / 5 + d - 1;
  const std::int64_t doe = yoe * 365 + yoe / 4 - yoe / 100 + doy;
  return era * 146097 + doe - 719468;
}

void civilFromDays(std::int64_t z, int& year, int& month, int& day)
{
  z += 719468;
  const std::int64_t era = (z >= 0 ? z : z - 146096) / 146097;
  const std::int64_t doe = z - era * 146097;
  const std::int64_t yoe = (doe - doe / 1460 + doe / 36524 - doe / 146096) / 365;
  const std::int64_t doy = doe - (365 * yoe + yoe / 4 - yoe / 100);
  const std::int64_t mp = (5 * doy + 2) / 153;
  day = static_cast<int>(doy - (153 * mp + 2) / 5 + 1);
  month = static_cast<int>(mp < 10 ? mp + 3 : mp - 9);
  year = static_cast<int>(yoe + era * 400 + (month <= 2 ? 1 : 0));
}

UtcTime addSeconds(const UtcTime& t, double seconds)
{
  const double total = static_cast<double>(daysFromCivil(t.year, t.month, t.day)) * 86400.0 +
    std::min(t.secondsOfDay(), 86399.999999) + seconds;
  const double days = std::floor(total / 86400.0);
  double rest = total - days * 86400.0;
  UtcTime out;
  civilFromDays(static_cast<std::int64_t>(days), out.year, out.month, out.day);
  out.hour = std::min(23, static_cast<int>(rest / 3600.0));
  rest -= out.hour * 3600.0;
  out.minute = std::min(59, static_cast<int>(rest / 60.0));
  out.second = std::clamp(rest - out.minute * 60.0, 0.0, 59.999999999);
  return out;
}

} // namespace

double maxLayerDepthM(CloudType type)
{
  switch (type)
  {
  case CloudType::Cumulonimbus:
    return 15000.0;
  case CloudType::CumulusCongestus:
    return 6000.0;
  case CloudType::CumulusMediocris:
    return 2000.0;
  case CloudType::Cirrus:
    return 3000.0;
  case CloudType::CumulusHumilis:
  case CloudType::Stratocumulus:
  case CloudType::Stratus:
  case CloudType::Altocumulus:
    return 1000.0;
  }
  return 15000.0;
}

PlanLayer planLayerFor(const CloudLayer& layer, std::optional<double> elevationM)
{
  PlanLayer out;
  out.type = layer.type;
  out.cover = layer.cover;
  out.coverage = layer.coverage;
  out.region = layer.region;
  out.windSpeedMps = layer.wind ? layer.wind->speedMps : 0.0;
  const std::string what = "effect plan: layer of " + std::string(cloudTypeName(layer.type));
  if (layer.base)
  {
    const auto base = heightMslM(*layer.base, elevationM);
    if (!base)
    {
      throw InputError(what + ": expected an elevation to place its AGL base, found none");
    }
    out.baseMslM = *base;
  }
  else
  {
    out.bandEstimated = true;
    out.baseMslM = elevationM.value_or(0.0) + layer.estimatedBaseAglM.value_or(0.0);
  }
  if (layer.top)
  {
    const auto top = heightMslM(*layer.top, elevationM);
    if (!top)
    {
      throw InputError(what + ": expected an elevation to place its AGL top, found none");
    }
    out.topMslM = *top;
  }
  else
  {
    out.bandEstimated = true;
    out.topMslM = out.baseMslM + maxLayerDepthM(layer.type);
  }
  return out;
}

std::vector<SkySample> sampleSky(const UtcTime& start,
  double durationS,
  double timeRate,
  const GeodeticPosition& observer,
  int samples)
{
  if (samples < 2)
  {
    throw InputError("sampleSky: expected at least 2 samples, found " + std::to_string(samples));
  }
  const double span = durationS * timeRate;
  if (!std::isfinite(span) || span < 0.0)
  {
    throw InputError("sampleSky: expected a finite span >= 0 s, found " + num(span, 3));
  }
  GeodeticObserver where;
  where.latitudeDeg = observer.latitudeDeg;
  where.longitudeDeg = normalizeLongitudeDeg(observer.longitudeDeg);
  where.heightM = observer.heightM;
  std::vector<SkySample> out;
  out.reserve(static_cast<std::size_t>(samples));
  for (int i = 0; i < samples; ++i)
  {
    const double t = span * i / (samples - 1);
    const SunMoonPosition p = sunAndMoonPosition(addSeconds(start, t), where);
    out.push_back({ t, p.sun.enu, p.moon.enu, p.moonIlluminatedFraction });
  }
  return out;
}

const std::vector<std::string>& effectNames()
{
  static const std::vector<std::string> names{ "multiple_forward_scattering",
    "eye_phase_anisotropy", "reshading", "impostors", "fly_through_splats", "split_impostors",
    "sheet_fog", "far_field_impostors", "inter_cloud_shadows", "moonlight", "sky_ambient",
    "wind_motion" };
  return names;
}

const EffectDecision& EffectPlan::at(std::string_view name) const
{
  for (const EffectDecision& e : effects)
  {
    if (e.name == name)
    {
      return e;
    }
  }
  throw InputError("effect plan: expected an effect name, found '" + std::string(name) + "'");
}

EffectPlan planEffects(const EffectPlanInputs& in)
{
  if (in.sky.empty())
  {
    throw InputError("effect plan: expected at least one sky sample, found none");
  }
  if (!std::isfinite(in.durationS) || in.durationS <= 0.0)
  {
    throw InputError("effect plan: expected a duration > 0 s, found " + num(in.durationS, 3));
  }
  if (!std::isfinite(in.timeRate) || in.timeRate < 0.0)
  {
    throw InputError("effect plan: expected a time rate >= 0, found " + num(in.timeRate, 3));
  }
  for (std::size_t i = 0; i < in.layers.size(); ++i)
  {
    if (!(in.layers[i].topMslM > in.layers[i].baseMslM))
    {
      throw InputError("effect plan: layer " + std::to_string(i) +
        ": expected a top above its base, found " + num(in.layers[i].baseMslM, 1) + "-" +
        num(in.layers[i].topMslM, 1) + " m");
    }
  }
  const EffectThresholds& th = in.thresholds;
  const SceneEffects& sw = in.switches;
  const double simSpanS = in.durationS * in.timeRate;
  const bool clear = in.layers.empty();
  const std::string clearReason = "the sky is clear: the weather has no cloud layer";
  const std::string disabled = "disabled by the scene";

  // The camera track in geodetic terms.
  std::vector<TrackPoint> track;
  const bool trackKnown = in.camera.has_value();
  if (trackKnown)
  {
    if (in.camera->empty())
    {
      throw InputError("effect plan: expected at least one camera sample, found none");
    }
    const GeoFrame frame(in.origin);
    for (const CameraSample& c : *in.camera)
    {
      const GeodeticPosition g = frame.enuToGeodetic(c.enuM);
      track.push_back({ c.timeS, g.latitudeDeg, g.longitudeDeg, g.heightM });
    }
  }

  EffectPlan plan;
  plan.layers.resize(in.layers.size());
  double maxSunElevation = -90.0;
  for (const SkySample& s : in.sky)
  {
    maxSunElevation = std::max(maxSunElevation, elevationDeg(s.sunEnu));
  }
  for (std::size_t i = 0; i < in.layers.size(); ++i)
  {
    LayerLighting& l = plan.layers[i];
    l.maxSunElevationDeg = maxSunElevation;
    for (const SkySample& s : in.sky)
    {
      const CloudLight light =
        lightForCloud(s.sunEnu, s.moonEnu, s.moonIlluminatedFraction, in.layers[i].topMslM);
      l.sunLit = l.sunLit || light.source == LightSource::Sun;
      l.moonLit = l.moonLit || light.source == LightSource::Moon;
    }
  }
  const auto sunLitCount = static_cast<std::size_t>(std::count_if(
    plan.layers.begin(), plan.layers.end(), [](const LayerLighting& l) { return l.sunLit; }));
  const auto moonLitCount = static_cast<std::size_t>(std::count_if(
    plan.layers.begin(), plan.layers.end(), [](const LayerLighting& l) { return l.moonLit; }));

  auto add = [&plan](const std::string& name, bool on, const std::string& reason) {
    plan.effects.push_back({ name, on, reason });
  };
  const std::string spanText = num(simSpanS, simSpanS < 10.0 ? 1 : 0) + " s simulated span (" +
    num(in.durationS, in.durationS < 10.0 ? 1 : 0) + " s flight at time rate " +
    num(in.timeRate, in.timeRate == std::floor(in.timeRate) ? 0 : 2) + ")";

  // multiple_forward_scattering
  if (!sw.multipleForwardScattering)
  {
    add("multiple_forward_scattering", false, disabled);
  }
  else if (clear)
  {
    add("multiple_forward_scattering", false, clearReason);
  }
  else
  {
    std::string detail;
    for (std::size_t i = 0; i < in.layers.size(); ++i)
    {
      detail += (i ? "; " : "") + layerLabel(in.layers[i], i) +
        (plan.layers[i].sunLit ? " lit" : " unlit");
    }
    const std::string counts = std::to_string(sunLitCount) + " of " +
      std::to_string(in.layers.size()) + " layer(s)";
    if (sunLitCount > 0)
    {
      add("multiple_forward_scattering", true,
        "the sun reaches " + counts + " at their tops over the span (sun up to " +
          num(maxSunElevation, 1) + " deg at the observer): " + detail);
    }
    else
    {
      add("multiple_forward_scattering", false,
        "the sun reaches none of the " + std::to_string(in.layers.size()) +
          " layer(s) at their tops over the span (sun at most " + num(maxSunElevation, 1) +
          " deg at the observer): " + detail);
    }
  }

  // eye_phase_anisotropy
  if (clear)
  {
    add("eye_phase_anisotropy", false, clearReason);
  }
  else if (in.phase == PhaseKind::Isotropic)
  {
    add("eye_phase_anisotropy", false, "the phase function is isotropic: the eye sees the same "
                                       "light from every direction");
  }
  else
  {
    add("eye_phase_anisotropy", true, "the phase function is anisotropic: scattering towards "
                                      "the eye depends on the angle to the light");
  }

  // moonlight (needed by reshading)
  const bool moonlight = !clear && moonLitCount > 0;

  // reshading
  double sunMoveDeg = 0.0;
  double moonMoveDeg = 0.0;
  for (const SkySample& s : in.sky)
  {
    sunMoveDeg = std::max(sunMoveDeg, angleDeg(in.sky.front().sunEnu, s.sunEnu));
    moonMoveDeg = std::max(moonMoveDeg, angleDeg(in.sky.front().moonEnu, s.moonEnu));
  }
  if (clear)
  {
    add("reshading", false, clearReason);
  }
  else if (sunLitCount == 0 && !moonlight)
  {
    add("reshading", false, "neither the sun nor the moon reaches a layer over the span: nothing "
                            "to re-shade");
  }
  else
  {
    const bool sunMoves = sunLitCount > 0 && sunMoveDeg > th.reshadeAngleDeg;
    const bool moonMoves = moonlight && moonMoveDeg > th.reshadeAngleDeg;
    std::string what = "the sun moves " + num(sunMoveDeg, 3) + " deg";
    if (moonlight)
    {
      what += " and the moon " + num(moonMoveDeg, 3) + " deg";
    }
    what += " over the " + spanText + ", ";
    add("reshading", sunMoves || moonMoves,
      what + (sunMoves || moonMoves ? "above" : "below") + " the " + num(th.reshadeAngleDeg, 2) +
        " deg re-shade threshold");
  }

  // Geometry over the track.
  double nearestSlabM = INF;  // nearest approach to any layer's slab
  double farthestCloudM = 0.0; // farthest cloud from some sample
  std::size_t nearestLayer = 0;
  if (trackKnown)
  {
    for (const TrackPoint& p : track)
    {
      for (std::size_t i = 0; i < in.layers.size(); ++i)
      {
        const PlanLayer& layer = in.layers[i];
        const double h = distanceToRegionM(layer.region, p.lat, p.lon);
        const double v = verticalGapM(layer, p.heightM);
        const double d = std::hypot(h, v);
        if (d < nearestSlabM)
        {
          nearestSlabM = d;
          nearestLayer = i;
        }
        const double farH = farthestInRegionM(layer.region, p.lat, p.lon);
        const double farV =
          std::max(std::abs(p.heightM - layer.baseMslM), std::abs(p.heightM - layer.topMslM));
        farthestCloudM = std::max(farthestCloudM, std::isinf(farH) ? INF : std::hypot(farH, farV));
      }
    }
  }
  const std::string unknown = in.cameraUnknownReason + "; the effect stays on (conservative)";

  // impostors
  [&] {
    if (!sw.impostors)
    {
      add("impostors", false, disabled);
      return;
    }
    if (clear)
    {
      add("impostors", false, clearReason);
      return;
    }
    if (!trackKnown)
    {
      add("impostors", true, unknown);
      return;
    }
    const bool on = farthestCloudM > th.switchDistanceM;
    const std::string where = std::isinf(farthestCloudM)
      ? "a layer lies everywhere, so clouds lie at every distance from the camera"
      : "the farthest cloud volume lies " + metres(farthestCloudM) + " from the camera";
    add("impostors", on,
      where + ", " + (on ? "beyond" : "within") + " the " + metres(th.switchDistanceM) +
        " fly-through switch distance");
  }();

  // fly_through_splats
  if (clear)
  {
    add("fly_through_splats", false, clearReason);
  }
  else if (!trackKnown)
  {
    add("fly_through_splats", true, unknown);
  }
  else
  {
    const bool on = nearestSlabM <= th.switchDistanceM;
    add("fly_through_splats", on,
      "the camera comes within " + metres(nearestSlabM) + " of " +
        layerLabel(in.layers[nearestLayer], nearestLayer) + "'s band (the whole slab, a "
        "conservative test), " + (on ? "inside" : "outside") + " the " +
        metres(th.switchDistanceM) + " switch distance");
  }

  // split_impostors
  if (!sw.impostors || !sw.splitClouds)
  {
    add("split_impostors", false, disabled);
  }
  else if (clear)
  {
    add("split_impostors", false, clearReason);
  }
  else if (in.objects.empty())
  {
    add("split_impostors", false, "the scene has no object for a cloud to split around");
  }
  else
  {
    const GeoFrame frame(in.origin);
    std::string hit;
    for (const PlanObject& o : in.objects)
    {
      const GeodeticPosition g = frame.enuToGeodetic(o.centreEnuM);
      const double lowM = g.heightM - o.halfSizeM.z;
      const double highM = g.heightM + o.halfSizeM.z;
      const double widen = std::hypot(o.halfSizeM.x, o.halfSizeM.y);
      for (std::size_t i = 0; i < in.layers.size() && hit.empty(); ++i)
      {
        const PlanLayer& layer = in.layers[i];
        if (highM >= layer.baseMslM && lowM <= layer.topMslM &&
          distanceToRegionM(layer.region, g.latitudeDeg, g.longitudeDeg) <= widen)
        {
          hit = "object '" + escapeForMessage(o.name) + "' (" + num(lowM, 0) + " to " + num(highM, 0) +
            " m MSL) lies in " + layerLabel(layer, i);
        }
      }
      if (!hit.empty())
      {
        break;
      }
    }
    if (!hit.empty())
    {
      add("split_impostors", true, hit);
    }
    else
    {
      add("split_impostors", false,
        "none of the " + std::to_string(in.objects.size()) +
          " object(s) lies within a layer's band and region (lowest base " +
          num(in.layers.front().baseMslM, 0) + " m MSL)");
    }
  }

  // sheet_fog
  {
    std::vector<std::size_t> sheets;
    for (std::size_t i = 0; i < in.layers.size(); ++i)
    {
      if (isSheet(in.layers[i]))
      {
        sheets.push_back(i);
      }
    }
    if (clear)
    {
      add("sheet_fog", false, clearReason);
    }
    else if (sheets.empty())
    {
      add("sheet_fog", false, "no stratus, stratocumulus or overcast layer: no sheet to fly into");
    }
    else if (!trackKnown)
    {
      add("sheet_fog", true, unknown);
    }
    else
    {
      std::string inside;
      double nearestV = INF;
      for (std::size_t i : sheets)
      {
        const PlanLayer& layer = in.layers[i];
        for (const TrackPoint& p : track)
        {
          const double v = verticalGapM(layer, p.heightM);
          const bool inRegion = distanceToRegionM(layer.region, p.lat, p.lon) <= 0.0;
          if (inRegion)
          {
            nearestV = std::min(nearestV, v);
          }
          if (inRegion && v <= 0.0 && inside.empty())
          {
            inside = "the camera enters " + layerLabel(layer, i) + " at " +
              num(p.heightM, 0) + " m MSL, t = " + num(p.timeS, 1) + " s";
          }
        }
      }
      if (!inside.empty())
      {
        add("sheet_fog", true, inside);
      }
      else
      {
        add("sheet_fog", false,
          "the camera never enters a sheet layer's band (closest " + metres(nearestV) +
            " above or below it)");
      }
    }
  }

  // far_field_impostors
  {
    const double visible = in.visibilityM.value_or(th.assumedVisibilityM);
    const std::string visText = in.visibilityM
      ? "the visibility is " + metres(visible)
      : "the weather gives no visibility (assumed " + metres(visible) + ")";
    if (!sw.impostors)
    {
      add("far_field_impostors", false, disabled);
    }
    else if (clear)
    {
      add("far_field_impostors", false, clearReason);
    }
    else if (visible <= th.farFieldDistanceM)
    {
      add("far_field_impostors", false,
        visText + ", within the " + metres(th.farFieldDistanceM) + " far-field distance");
    }
    else if (!trackKnown)
    {
      add("far_field_impostors", true, visText + " and " + unknown);
    }
    else
    {
      const bool on = farthestCloudM > th.farFieldDistanceM;
      add("far_field_impostors", on,
        visText + " and " +
          (std::isinf(farthestCloudM)
              ? std::string("a layer lies everywhere, so clouds lie at every distance")
              : "the farthest cloud volume lies " + metres(farthestCloudM)) +
          ", " +
          (on ? "beyond" : "within") + " the " + metres(th.farFieldDistanceM) +
          " far-field distance");
    }
  }

  // inter_cloud_shadows
  if (clear)
  {
    add("inter_cloud_shadows", false, clearReason);
  }
  else if (sunLitCount == 0 && moonLitCount == 0)
  {
    add("inter_cloud_shadows", false, "neither the sun nor the moon reaches a layer: no shadow "
                                      "to cast");
  }
  else if (in.layers.size() > 1)
  {
    add("inter_cloud_shadows", true,
      std::to_string(in.layers.size()) + " layers: the upper ones shade the lower");
  }
  else
  {
    const bool on = in.layers.front().coverage > th.shadowCoverage;
    add("inter_cloud_shadows", on,
      "one layer of coverage " + num(in.layers.front().coverage, 3) + ", " +
        (on ? "above" : "not above") + " the " + num(th.shadowCoverage, 2) +
        " coverage at which its clouds shade each other");
  }

  // moonlight
  if (clear)
  {
    add("moonlight", false, clearReason);
  }
  else if (moonlight)
  {
    add("moonlight", true,
      "the sun is down and the moon up at " + std::to_string(moonLitCount) + " of " +
        std::to_string(in.layers.size()) + " layer(s) (moon " +
        num(in.sky.front().moonIlluminatedFraction * 100.0, 0) + " % lit)");
  }
  else
  {
    double maxMoon = -90.0;
    for (const SkySample& s : in.sky)
    {
      maxMoon = std::max(maxMoon, elevationDeg(s.moonEnu));
    }
    add("moonlight", false,
      "the moon's light is never the brighter at a layer (sun up to " + num(maxSunElevation, 1) +
        " deg, moon up to " + num(maxMoon, 1) + " deg at the observer)");
  }

  // sky_ambient
  if (clear)
  {
    add("sky_ambient", false, clearReason);
  }
  else
  {
    const bool on = maxSunElevation > th.twilightSunElevationDeg;
    add("sky_ambient", on,
      "the sun reaches " + num(maxSunElevation, 1) + " deg at the observer, " +
        (on ? "above" : "below") + " the " + num(th.twilightSunElevationDeg, 0) +
        " deg end of twilight");
  }

  // wind_motion
  if (clear)
  {
    add("wind_motion", false, clearReason);
  }
  else
  {
    double fastest = 0.0;
    for (const PlanLayer& layer : in.layers)
    {
      fastest = std::max(fastest, layer.windSpeedMps);
    }
    const double drift = fastest * in.durationS;
    const bool on = fastest > 0.0 && drift > th.windNoticeableM;
    if (fastest <= 0.0)
    {
      add("wind_motion", false, "no layer has wind: the clouds stay where they are");
    }
    else
    {
      add("wind_motion", on,
        "the fastest layer wind, " + num(fastest, 1) + " m/s, moves clouds " + metres(drift) +
          " over the " + num(in.durationS, 0) + " s flight, " + (on ? "above" : "below") + " the " +
          metres(th.windNoticeableM) + " that counts as motion");
    }
  }
  return plan;
}

EffectPlanInputs effectPlanInputsForScene(const Scene& scene, int skySamples)
{
  EffectPlanInputs in;
  in.origin = scene.origin;
  in.durationS = scene.durationS;
  in.timeRate = scene.timeRate;
  for (const CloudLayer& layer : scene.weather.layers)
  {
    in.layers.push_back(planLayerFor(layer, scene.weather.elevationM.has_value()
        ? scene.weather.elevationM
        : std::optional<double>(scene.origin.heightM)));
  }
  in.visibilityM = scene.weather.visibilityM;
  in.sky = sampleSky(scene.utcStart, scene.durationS, scene.timeRate, scene.origin, skySamples);
  if (scene.camera)
  {
    const glm::dvec3 p(scene.camera->positionEnuM[0], scene.camera->positionEnuM[1],
      scene.camera->positionEnuM[2]);
    in.camera = std::vector<CameraSample>{ { 0.0, p }, { scene.durationS, p } };
  }
  else
  {
    in.cameraUnknownReason = "the scene flies the path " +
      (scene.pathFile ? scene.pathFile->filename().string() : std::string("(none)")) +
      " and this build reads no flight paths yet, so the camera track is unknown";
  }
  for (const SceneObject& o : scene.objects)
  {
    PlanObject p;
    p.name = o.name;
    p.centreEnuM = glm::dvec3(o.centreEnuM[0], o.centreEnuM[1], o.centreEnuM[2]);
    p.halfSizeM = o.shape == SceneObject::Shape::Box
      ? glm::dvec3(o.sizeM[0], o.sizeM[1], o.sizeM[2]) / 2.0
      : glm::dvec3(o.radiusM);
    in.objects.push_back(p);
  }
  in.switches = scene.effects;
  return in;
}

} // namespace cloudlayer
