#pragma once
// The weather a scene flies in: cloud layers (type, coverage, base and top, where they lie, their
// wind and seed), visibility, surface wind and temperatures. Plain structs; weather files
// (WeatherFile.h) and METAR reports (Metar.h) both produce them, and `sim_demo weather` prints
// them (CONTRACTS.md §4).
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "cloudlayer/CloudType.h"

namespace cloudlayer
{

inline constexpr double METRES_PER_FOOT = 0.3048;
inline constexpr double METRES_PER_STATUTE_MILE = 1609.344;
inline constexpr double METRES_PER_SECOND_PER_KNOT = 1852.0 / 3600.0;

/// How much of the sky a layer covers, by the METAR codes: FEW 1-2 oktas, SCT 3-4, BKN 5-7,
/// OVC 8; VV is an obscured sky (fog, snow): 8 oktas with a vertical visibility for a base.
enum class CloudCover
{
  Few,
  Scattered,
  Broken,
  Overcast,
  VerticalVisibility,
};

/// "FEW", "SCT", "BKN", "OVC", "VV".
std::string_view cloudCoverCode(CloudCover cover);
/// The METAR code (one of the five above); std::nullopt for anything else.
std::optional<CloudCover> parseCloudCoverCode(std::string_view code);
/// The okta range of a cover: {1, 2}, {3, 4}, {5, 7}, {8, 8}, {8, 8} (VV).
struct OktaRange
{
  int min = 0;
  int max = 0;
};
OktaRange oktaRange(CloudCover cover);
/// The cover whose okta range holds `oktas`, in [1, 8] (8 is OVC).
CloudCover coverForOktas(int oktas);
/// CONTRACTS.md §4: the okta range's midpoint over 8 (FEW 0.1875, SCT 0.4375, BKN 0.75, OVC and
/// VV 1), so every run and every display channel builds the same clouds.
double coverageOf(CloudCover cover);

/// A cumulonimbus (CB) or towering cumulus (TCU) marked on a METAR cloud group.
enum class Convective
{
  None,
  Cumulonimbus,
  ToweringCumulus,
};

/// A height with its reference stated: above mean sea level or above ground level (the
/// aerodrome or terrain elevation of the weather).
struct LayerHeight
{
  double metres = 0.0;
  bool aboveGround = false; ///< true: AGL; false: MSL
};

/// Where a layer's clouds lie. Everywhere: all around the aircraft, wherever it flies. Box: a
/// latitude/longitude box; when lonWestDeg > lonEastDeg the box crosses the antimeridian (from
/// 170 to -170 is 20 degrees wide). Circle: within radiusM (metres, along the ground) of a centre.
struct LayerRegion
{
  enum class Shape
  {
    Everywhere,
    Box,
    Circle,
  };
  Shape shape = Shape::Everywhere;
  double latSouthDeg = 0.0; ///< box, in [-90, 90], below latNorthDeg
  double latNorthDeg = 0.0;
  double lonWestDeg = 0.0; ///< box, in [-180, 180]
  double lonEastDeg = 0.0;
  double centreLatDeg = 0.0; ///< circle, in [-90, 90]
  double centreLonDeg = 0.0; ///< circle, in [-180, 180]
  double radiusM = 0.0;      ///< circle, > 0

  /// True when the point (degrees) lies in the region: box edges included, longitudes compared
  /// modulo 360 (so a box across the antimeridian works); circle by the geodesic distance on
  /// WGS84.
  bool contains(double latDeg, double lonDeg) const;
};

/// The wind a layer's clouds drift with.
struct LayerWind
{
  double fromDeg =
    0.0; ///< direction the wind blows from, degrees clockwise from true north, [0, 360]
  double speedMps = 0.0; ///< metres per second, >= 0
};

struct CloudLayer
{
  CloudType type = CloudType::CumulusMediocris;
  CloudCover cover = CloudCover::Scattered;
  OktaRange oktas{ 3, 4 };
  double coverage = 0.4375; ///< fraction of the sky, in (0, 1]
  /// Cloud base; std::nullopt when the report does not give it (METAR `///`).
  std::optional<LayerHeight> base;
  /// Cloud top; std::nullopt when not given (METAR layers have none).
  std::optional<LayerHeight> top;
  Convective convective = Convective::None;
  LayerRegion region;
  std::uint64_t seed = 1;
  double densityScale = 1.0;      ///< scales every particle's optical depth, in (0, 100]
  double particleSizeScale = 1.0; ///< scales every particle's radius, in (0, 100]
  std::optional<LayerWind> wind;
  /// For a layer without a reported base: the convective base estimated from the surface
  /// dew-point spread (Metar.h), metres above ground.
  std::optional<double> estimatedBaseAglM;
};

/// What the sky is, as §4 prints it: clouds, clear (SKC, CLR, NSC, NCD, CAVOK, or no layer) or
/// obscured (a VV group).
enum class Sky
{
  Clouds,
  Clear,
  Obscured,
};

/// "clouds", "clear", "obscured".
std::string_view skyName(Sky sky);

/// Surface wind of a report.
struct SurfaceWind
{
  std::optional<double> fromDeg; ///< std::nullopt for variable (VRB) or calm
  double speedMps = 0.0;
  std::optional<double> gustMps;
  /// Variable sector dddVddd: from `variableFromDeg` clockwise to `variableToDeg`.
  std::optional<double> variableFromDeg;
  std::optional<double> variableToDeg;
};

struct Weather
{
  std::optional<std::string> station; ///< ICAO code of a METAR, or the file's `station`
  Sky sky = Sky::Clear;
  std::vector<CloudLayer> layers; ///< lowest first
  /// Ground (aerodrome) elevation, metres MSL, when known: turns AGL heights into MSL.
  std::optional<double> elevationM;
  /// Prevailing visibility, metres; std::nullopt when not given. 10 km or more is reported as
  /// 10000 by METAR (9999, CAVOK).
  std::optional<double> visibilityM;
  std::optional<SurfaceWind> surfaceWind;
  std::optional<double> temperatureC;
  std::optional<double> dewPointC;
  /// METAR `//////` groups: cloud the station reported but could not measure; no layer is built.
  int unreportedCloudGroups = 0;
};

/// A height in metres above mean sea level, when it can be known: MSL heights as they are, AGL
/// ones plus the elevation (std::nullopt without an elevation).
std::optional<double> heightMslM(const LayerHeight& height, std::optional<double> elevationM);
/// A height in metres above ground level, when it can be known.
std::optional<double> heightAglM(const LayerHeight& height, std::optional<double> elevationM);

} // namespace cloudlayer
