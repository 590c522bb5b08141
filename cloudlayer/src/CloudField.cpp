#include "cloudlayer/CloudField.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include <GeographicLib/Constants.hpp>
#include <GeographicLib/Geodesic.hpp>
#include <glm/geometric.hpp>
#include <glm/matrix.hpp>

#include "cloudlayer/Errors.h"
#include "cloudlayer/Random.h"

namespace cloudlayer
{

namespace
{
constexpr double PI = 3.14159265358979323846;
constexpr double DEG = PI / 180.0;
constexpr double MAX_RADIUS_M = 2.0e6;
constexpr double MIN_BASE_MSL_M = -500.0;
constexpr double MAX_BASE_MSL_M = 20000.0;
constexpr double MAX_TOP_MSL_M = 25000.0;
constexpr double MIN_CELL_SIZE_M = 10.0;
constexpr double MAX_CELL_SIZE_M = 1.0e6;
// Per-cell generator: one stream of the cell's own seed.
constexpr std::uint64_t CELL_STREAM = 11;
// The share of the layer's depth that cloud bases spread over.
constexpr double BASE_SPREAD = 0.1;

double ellipsoidA()
{
  return GeographicLib::Constants::WGS84_a();
}
double ellipsoidE2()
{
  const double f = GeographicLib::Constants::WGS84_f();
  return f * (2.0 - f);
}
// The largest radius of curvature of WGS84, at the poles: a^2 / b.
double polarRadiusOfCurvature()
{
  const double f = GeographicLib::Constants::WGS84_f();
  return ellipsoidA() / (1.0 - f);
}
// The smallest, the meridional radius at the equator: a (1 - e^2). Bounds the normal's turn
// along a geodesic of length s: at most s / this.
double minRadiusOfCurvature()
{
  return ellipsoidA() * (1.0 - ellipsoidE2());
}

[[noreturn]] void fail(const char* key, const char* expected, double found)
{
  char buffer[240];
  std::snprintf(
    buffer, sizeof buffer, "cloud layer: %s: expected %s, found %g", key, expected, found);
  throw InputError(buffer);
}

void checkRange(const char* key, double value, double lo, double hi)
{
  if (!(value >= lo && value <= hi))
  {
    char expected[120];
    std::snprintf(expected, sizeof expected, "a number in [%g, %g]", lo, hi);
    fail(key, expected, value);
  }
}

void checkRadius(const char* key, double value)
{
  if (!(value > 0.0 && value <= MAX_RADIUS_M))
  {
    fail(key, "metres in (0, 2000000]", value);
  }
}

void checkLatitude(const char* key, double value)
{
  if (!(value >= -90.0 && value <= 90.0))
  {
    fail(key, "degrees in [-90, 90]", value);
  }
}

void checkLongitude(const char* key, double value, double lo, double hi)
{
  if (!(value >= lo && value <= hi))
  {
    char expected[120];
    std::snprintf(expected, sizeof expected, "degrees in [%g, %g]", lo, hi);
    fail(key, expected, value);
  }
}

// The box's width east of its west edge (degrees, in (0, 360]).
double boxSpanDeg(const LatLonBox& box)
{
  return box.eastDeg > box.westDeg ? box.eastDeg - box.westDeg : box.eastDeg - box.westDeg + 360.0;
}

bool boxContains(const LatLonBox& box, double latDeg, double lonDeg)
{
  if (!(latDeg >= box.southDeg && latDeg <= box.northDeg))
  {
    return false;
  }
  const double span = boxSpanDeg(box);
  if (span >= 360.0)
  {
    return true;
  }
  double east = lonDeg - box.westDeg; // degrees east of the west edge, in [0, 360)
  east -= 360.0 * std::floor(east / 360.0);
  return east <= span;
}

double geodesicDistanceM(double lat1, double lon1, double lat2, double lon2)
{
  double s12 = 0.0;
  GeographicLib::Geodesic::WGS84().Inverse(lat1, lon1, lat2, lon2, s12);
  return s12;
}

// A cap of directions that holds every normal within geodesic distance `radiusM` of `centre`.
SphericalCap capAround(double latDeg, double lonDeg, double radiusM)
{
  // 1e-9 rad (6 mm) of slack for rounding in the conversions.
  return { geodeticNormal(latDeg, lonDeg), std::min(PI, radiusM / minRadiusOfCurvature() + 1e-9) };
}

double angleBetween(const glm::dvec3& a, const glm::dvec3& b)
{
  return std::atan2(glm::length(glm::cross(a, b)), glm::dot(a, b));
}

// A cap holding the box: centred at its middle (or at the pole it holds all around); its radius
// is the largest angle to a boundary point sampled every (edge length) / SAMPLES, plus half the
// longest sample step (the angle to a point is
// 1-Lipschitz along the boundary, so the true maximum is within that of the sampled one).
SphericalCap capAroundBox(const LatLonBox& box)
{
  constexpr int SAMPLES = 256;
  const double span = boxSpanDeg(box);
  const double midLat = 0.5 * (box.southDeg + box.northDeg);
  SphericalCap cap;
  if (box.northDeg == 90.0 && span >= 360.0)
  {
    cap.centre = glm::dvec3(0.0, 0.0, 1.0);
  }
  else if (box.southDeg == -90.0 && span >= 360.0)
  {
    cap.centre = glm::dvec3(0.0, 0.0, -1.0);
  }
  else
  {
    cap.centre = geodeticNormal(midLat, box.westDeg + 0.5 * span);
  }
  double radius = 0.0;
  for (int k = 0; k <= SAMPLES; ++k)
  {
    const double t = double(k) / SAMPLES;
    const double lon = box.westDeg + t * span;
    const double lat = box.southDeg + t * (box.northDeg - box.southDeg);
    radius = std::max(radius, angleBetween(cap.centre, geodeticNormal(box.southDeg, lon)));
    radius = std::max(radius, angleBetween(cap.centre, geodeticNormal(box.northDeg, lon)));
    radius = std::max(radius, angleBetween(cap.centre, geodeticNormal(lat, box.westDeg)));
    radius = std::max(radius, angleBetween(cap.centre, geodeticNormal(lat, box.westDeg + span)));
  }
  // Sample spacing along the boundary: a parallel at latitude phi is cos(phi) * dlon long.
  const double widest = std::max(std::cos(box.southDeg * DEG), std::cos(box.northDeg * DEG)) * span;
  const double step = std::max(widest, box.northDeg - box.southDeg) * DEG / SAMPLES;
  cap.radiusRad = std::min(PI, radius + 0.5 * step + 1e-9);
  return cap;
}

// The radii of curvature (M, N) of WGS84 at geodetic latitude asin(sinLat).
void radiiOfCurvature(double sinLat, double& meridional, double& primeVertical)
{
  const double e2 = ellipsoidE2();
  const double w = 1.0 - e2 * sinLat * sinLat;
  primeVertical = ellipsoidA() / std::sqrt(w);
  meridional = ellipsoidA() * (1.0 - e2) / (w * std::sqrt(w));
}

void validate(const CloudFieldLayer& layer)
{
  bool knownType = false;
  for (CloudType t : ALL_CLOUD_TYPES)
  {
    knownType = knownType || t == layer.type;
  }
  if (!knownType)
  {
    fail("type",
      "one of the cloud types of CONTRACTS.md section 3",
      double(static_cast<int>(layer.type)));
  }
  checkRange("coverage", layer.coverage, 0.0, 1.0);
  checkRange("baseMslM", layer.baseMslM, MIN_BASE_MSL_M, MAX_BASE_MSL_M);
  if (!(layer.topMslM > layer.baseMslM && layer.topMslM <= MAX_TOP_MSL_M))
  {
    char expected[120];
    std::snprintf(expected,
      sizeof expected,
      "metres above the base (%g) and at most %g",
      layer.baseMslM,
      MAX_TOP_MSL_M);
    fail("topMslM", expected, layer.topMslM);
  }
  if (!(layer.sizeScale > 0.0 && layer.sizeScale <= 100.0))
  {
    fail("sizeScale", "a number in (0, 100]", layer.sizeScale);
  }
  if (!(layer.densityScale > 0.0 && layer.densityScale <= 100.0))
  {
    fail("densityScale", "a number in (0, 100]", layer.densityScale);
  }
  if (!(layer.particleSizeScale > 0.0 && layer.particleSizeScale <= 100.0))
  {
    fail("particleSizeScale", "a number in (0, 100]", layer.particleSizeScale);
  }
  if (!(layer.cellSizeM == 0.0 ||
        (layer.cellSizeM >= MIN_CELL_SIZE_M && layer.cellSizeM <= MAX_CELL_SIZE_M)))
  {
    fail("cellSizeM", "0 (the default) or metres in [10, 1000000]", layer.cellSizeM);
  }
  if (const auto* box = std::get_if<LatLonBox>(&layer.region))
  {
    checkLatitude("region.southDeg", box->southDeg);
    checkLatitude("region.northDeg", box->northDeg);
    if (!(box->southDeg <= box->northDeg))
    {
      char expected[120];
      std::snprintf(
        expected, sizeof expected, "degrees at least the south edge (%g)", box->southDeg);
      fail("region.northDeg", expected, box->northDeg);
    }
    checkLongitude("region.westDeg", box->westDeg, -180.0, 180.0);
    checkLongitude("region.eastDeg", box->eastDeg, -180.0, 180.0);
    if (box->westDeg == box->eastDeg)
    {
      fail("region.eastDeg",
        "degrees other than the west edge (the box runs east from west to east; -180 to 180 "
        "is every longitude)",
        box->eastDeg);
    }
  }
  else if (const auto* circle = std::get_if<GeoCircle>(&layer.region))
  {
    checkLatitude("region.centreLatDeg", circle->centreLatDeg);
    if (!std::isfinite(circle->centreLonDeg))
    {
      fail("region.centreLonDeg", "a finite number of degrees", circle->centreLonDeg);
    }
    checkRadius("region.radiusM", circle->radiusM);
  }
  else
  {
    const auto& around = std::get<AroundObserver>(layer.region);
    checkRadius("region.radiusM", around.radiusM);
    if (layer.wind.speedMps != 0.0 && !layer.windAnchor)
    {
      fail("windAnchor",
        "a position where the wind blows (an AroundObserver layer with wind needs one: the "
        "observer moves, the field must not); wind speed",
        layer.wind.speedMps);
    }
  }
  if (layer.windAnchor)
  {
    checkLatitude("windAnchor.latitudeDeg", layer.windAnchor->latitudeDeg);
    if (!std::isfinite(layer.windAnchor->longitudeDeg))
    {
      fail("windAnchor.longitudeDeg", "a finite number of degrees", layer.windAnchor->longitudeDeg);
    }
  }
  if (!std::isfinite(layer.wind.fromDeg))
  {
    fail("wind.fromDeg", "a finite number of degrees", layer.wind.fromDeg);
  }
  checkRange("wind.speedMps", layer.wind.speedMps, 0.0, 150.0);
}

GeodeticPosition anchorOf(const CloudFieldLayer& layer)
{
  GeodeticPosition anchor;
  if (layer.windAnchor)
  {
    anchor = *layer.windAnchor;
  }
  else if (const auto* box = std::get_if<LatLonBox>(&layer.region))
  {
    anchor.latitudeDeg = 0.5 * (box->southDeg + box->northDeg);
    anchor.longitudeDeg = box->westDeg + 0.5 * boxSpanDeg(*box);
  }
  else if (const auto* circle = std::get_if<GeoCircle>(&layer.region))
  {
    anchor.latitudeDeg = circle->centreLatDeg;
    anchor.longitudeDeg = circle->centreLonDeg;
  }
  anchor.heightM = layer.baseMslM;
  return anchor;
}
} // namespace

double cloudFootprintM2(CloudType type)
{
  // Measured: the mean over 48 seeds (1000..1047) of pi a b from fitBounds of buildCloud at the
  // default particle count; CloudFieldTest checks it against other seeds.
  switch (type)
  {
    case CloudType::CumulusHumilis:
      return 0.378e6;
    case CloudType::CumulusMediocris:
      return 0.754e6;
    case CloudType::CumulusCongestus:
      return 2.38e6;
    case CloudType::Cumulonimbus:
      return 96.2e6;
    case CloudType::Stratocumulus:
      return 18.6e6;
    case CloudType::Stratus:
      return 46.0e6;
    case CloudType::Altocumulus:
      return 5.13e6;
    case CloudType::Cirrus:
      return 18.1e6;
  }
  return 0.754e6;
}

glm::dmat3 FieldCloud::cloudToEnu(const GeoFrame& frame) const
{
  return glm::transpose(frame.enuToEcefRotation()) * cloudToEcef;
}

CloudField::CloudField(const CloudFieldLayer& layer)
  : mLayer(layer)
{
  validate(layer);
  mFootprintM2 = cloudFootprintM2(layer.type) * layer.sizeScale * layer.sizeScale;
  const double requested = layer.cellSizeM > 0.0 ? layer.cellSizeM : std::sqrt(mFootprintM2);
  // The nominal edge is measured on the largest sphere the cells lie on (the polar radius of
  // curvature at the layer's base), so no cell's edge exceeds it.
  const double sphere = polarRadiusOfCurvature() + layer.baseMslM;
  const double perEdge = std::ceil(sphere * (PI / 2.0) / requested);
  if (!(perEdge <= double(CubeSphereGrid::MAX_CELLS_PER_EDGE)))
  {
    fail("cellSizeM", "a larger cell (the grid would be too fine)", requested);
  }
  mGrid = CubeSphereGrid(std::max(std::int64_t(1), static_cast<std::int64_t>(perEdge)));
  mCellSizeM = sphere * mGrid.stepRad();
  if (layer.coverage * mCellSizeM * mCellSizeM > mFootprintM2 * (1.0 + 1e-12))
  {
    char expected[200];
    std::snprintf(expected,
      sizeof expected,
      "metres at most %.6g for coverage %g of %s (so that no cell needs two clouds)",
      std::sqrt(mFootprintM2 / layer.coverage),
      layer.coverage,
      std::string(cloudTypeName(layer.type)).c_str());
    fail("cellSizeM", expected, layer.cellSizeM);
  }
  const bool around = std::holds_alternative<AroundObserver>(layer.region);
  if (!(around && !layer.windAnchor))
  {
    mDrift = WindDrift(anchorOf(layer), layer.wind);
  }
}

double CloudField::cellAreaM2(const CubeSphereCell& cell) const
{
  const glm::dvec3 centre = mGrid.direction(cell, 0.5, 0.5);
  double m = 0.0;
  double n = 0.0;
  radiiOfCurvature(centre.z, m, n);
  const double h = mLayer.baseMslM;
  return mGrid.cellSolidAngle(cell) * (m + h) * (n + h);
}

double CloudField::cloudProbability(const CubeSphereCell& cell) const
{
  return std::min(1.0, mLayer.coverage * cellAreaM2(cell) / mFootprintM2);
}

std::optional<FieldCloud> CloudField::cloudInCell(std::int64_t cellId, double timeS) const
{
  if (!std::isfinite(timeS))
  {
    fail("time (seconds since the layer's epoch)", "a finite number", timeS);
  }
  if (!(cellId >= 0 && cellId < mGrid.cellCount()))
  {
    throw InputError("cloud layer: cell id: expected an integer in [0, " +
                     std::to_string(mGrid.cellCount()) + "), found " + std::to_string(cellId));
  }
  return place(mGrid.cell(cellId), mDrift.toEarth(timeS), nullptr);
}

std::optional<FieldCloud> CloudField::place(const CubeSphereCell& cell,
  const glm::dmat3& toEarth,
  const SphericalCap* windCap) const
{
  const std::int64_t cellId = mGrid.id(cell);
  Random rng = Random::stream(
    Random::mix(mLayer.seed ^ Random::mix(static_cast<std::uint64_t>(cellId))), CELL_STREAM);
  // Every draw in its own statement, always all of them, in this order (CloudField.h).
  const double presence = rng.uniform();
  const double a = rng.uniform();
  const double b = rng.uniform();
  double yawCos = 1.0;
  double yawSin = 0.0;
  rng.unitCircle(yawCos, yawSin);
  const double baseU = rng.uniform();
  const std::uint64_t builderSeed = rng.nextU64();
  if (!(presence < cloudProbability(cell)))
  {
    return std::nullopt;
  }

  // In the wind frame: the cloud's normal and its x axis (the yaw from the face's u axis
  // projected on the tangent plane).
  const glm::dvec3 g = mGrid.direction(cell, a, b);
  if (windCap && angleBetween(g, windCap->centre) > windCap->radiusRad)
  {
    return std::nullopt; // outside the query's cap, so outside its region
  }
  const glm::dvec3& u = CubeSphereGrid::faceAxes(cell.face)[1];
  const glm::dvec3 e1 = glm::normalize(u - glm::dot(u, g) * g);
  const glm::dvec3 e2 = glm::cross(g, e1);
  const glm::dvec3 xWind = yawCos * e1 + yawSin * e2;

  const glm::dvec3 up = glm::normalize(toEarth * g);
  glm::dvec3 x = toEarth * xWind;
  x = glm::normalize(x - glm::dot(x, up) * up);
  const glm::dvec3 y = glm::cross(up, x);

  FieldCloud cloud;
  cloud.cellId = cellId;
  cloud.build.type = mLayer.type;
  cloud.build.seed = builderSeed;
  cloud.build.sizeScale = mLayer.sizeScale;
  cloud.build.densityScale = mLayer.densityScale;
  cloud.build.particleSizeScale = mLayer.particleSizeScale;
  cloud.position = normalToGeodetic(up);
  cloud.position.heightM =
    mLayer.baseMslM + BASE_SPREAD * (mLayer.topMslM - mLayer.baseMslM) * baseU;
  cloud.ecefM = geodeticToEcef(cloud.position);
  cloud.cloudToEcef = glm::dmat3(x, y, up);
  // Local east and north at the cloud (GeographicLib's limit at a pole, along the longitude).
  const double lambda = cloud.position.longitudeDeg * DEG;
  const glm::dvec3 east(-std::sin(lambda), std::cos(lambda), 0.0);
  const glm::dvec3 north = glm::cross(up, east);
  cloud.yawDeg = std::atan2(glm::dot(x, north), glm::dot(x, east)) / DEG;
  return cloud;
}

bool CloudField::regionContains(const GeodeticPosition& position,
  const std::optional<GeodeticPosition>& observer) const
{
  if (const auto* box = std::get_if<LatLonBox>(&mLayer.region))
  {
    return boxContains(*box, position.latitudeDeg, position.longitudeDeg);
  }
  if (const auto* circle = std::get_if<GeoCircle>(&mLayer.region))
  {
    return geodesicDistanceM(circle->centreLatDeg,
             circle->centreLonDeg,
             position.latitudeDeg,
             position.longitudeDeg) <= circle->radiusM;
  }
  if (!observer)
  {
    return false;
  }
  return geodesicDistanceM(observer->latitudeDeg,
           observer->longitudeDeg,
           position.latitudeDeg,
           position.longitudeDeg) <= std::get<AroundObserver>(mLayer.region).radiusM;
}

SphericalCap CloudField::regionCap(const std::optional<GeodeticPosition>& observer) const
{
  if (const auto* box = std::get_if<LatLonBox>(&mLayer.region))
  {
    return capAroundBox(*box);
  }
  if (const auto* circle = std::get_if<GeoCircle>(&mLayer.region))
  {
    return capAround(circle->centreLatDeg, circle->centreLonDeg, circle->radiusM);
  }
  if (!observer)
  {
    throw InputError("cloud layer: region: a region around the observer needs the observer's "
                     "position for a query");
  }
  return capAround(
    observer->latitudeDeg, observer->longitudeDeg, std::get<AroundObserver>(mLayer.region).radiusM);
}

std::vector<FieldCloud> CloudField::query(const SphericalCap& earthCap,
  double timeS,
  const std::optional<GeodeticPosition>& observer,
  const std::optional<std::pair<GeodeticPosition, double>>& near) const
{
  if (!std::isfinite(timeS))
  {
    fail("time (seconds since the layer's epoch)", "a finite number", timeS);
  }
  // The cap in the wind frame: the inverse rotation is the transpose.
  const glm::dmat3 toEarth = mDrift.toEarth(timeS);
  SphericalCap cap = earthCap;
  cap.centre = glm::normalize(glm::transpose(toEarth) * earthCap.centre);
  const std::int64_t cells = mGrid.countCellsNear(cap);
  if (cells > MAX_QUERY_CELLS)
  {
    char buffer[240];
    std::snprintf(buffer,
      sizeof buffer,
      "cloud layer: query: expected a region of at most %lld cells of %.0f m, found %lld cells "
      "(narrow the region or query near the observer)",
      static_cast<long long>(MAX_QUERY_CELLS),
      mCellSizeM,
      static_cast<long long>(cells));
    throw InputError(buffer);
  }
  std::vector<FieldCloud> clouds;
  const double step = mGrid.stepRad();
  std::optional<double> aroundRadius;
  if (const auto* around = std::get_if<AroundObserver>(&mLayer.region);
      around && near && observer && near->first.latitudeDeg == observer->latitudeDeg &&
      near->first.longitudeDeg == observer->longitudeDeg)
  {
    aroundRadius = around->radiusM;
  }
  mGrid.forEachCellNear(cap,
    [&](const CubeSphereCell& cell)
    {
      // Cheap tests first: a cell wholly outside the cap (every point of a cell is within one
      // step of its centre: the grid's scale factors are at most 1), then the cloud's own
      // place before the geodesic distances.
      if (angleBetween(mGrid.direction(cell, 0.5, 0.5), cap.centre) > cap.radiusRad + step)
      {
        return;
      }
      std::optional<FieldCloud> cloud = place(cell, toEarth, &cap);
      if (!cloud)
      {
        return;
      }
      if (near)
      {
        const double d = geodesicDistanceM(near->first.latitudeDeg,
          near->first.longitudeDeg,
          cloud->position.latitudeDeg,
          cloud->position.longitudeDeg);
        if (d > near->second)
        {
          return;
        }
        // Around the observer the region is a circle about the same point: one distance does.
        if (aroundRadius && *aroundRadius < d)
        {
          return;
        }
      }
      if (!(near && aroundRadius) && !regionContains(cloud->position, observer))
      {
        return;
      }
      clouds.push_back(*cloud);
    });
  std::sort(clouds.begin(),
    clouds.end(),
    [](const FieldCloud& l, const FieldCloud& r) { return l.cellId < r.cellId; });
  return clouds;
}

std::vector<FieldCloud> CloudField::cloudsInRegion(double timeS,
  const std::optional<GeodeticPosition>& observer) const
{
  if (observer)
  {
    static_cast<void>(GeoFrame(*observer)); // throws on an out-of-range observer
  }
  return query(regionCap(observer), timeS, observer, std::nullopt);
}

std::vector<FieldCloud> CloudField::cloudsNear(const GeodeticPosition& observer,
  double radiusM,
  double timeS) const
{
  static_cast<void>(GeoFrame(observer)); // throws on an out-of-range observer
  checkRadius("query radius", radiusM);
  SphericalCap cap = capAround(observer.latitudeDeg, observer.longitudeDeg, radiusM);
  // The smaller of the two caps bounds the cells (both must hold the cloud).
  const SphericalCap region = regionCap(observer);
  if (region.radiusRad < cap.radiusRad)
  {
    cap = region;
  }
  return query(cap, timeS, observer, std::make_pair(observer, radiusM));
}

} // namespace cloudlayer
