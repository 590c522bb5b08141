#pragma once
// METAR (and SPECI) aviation weather reports, as a source of weather (CONTRACTS.md §4): the
// parser reads the groups that describe the sky and the air at the aerodrome and skips the rest;
// weatherFromMetar turns the cloud groups into cloud layers.
//
// Read: station, day/time (DDHHMMZ), AUTO/COR, wind (dddff[Gff]KT|MPS|KMH, VRB, calm 00000KT,
// variable sector dddVddd), visibility (metres 0000-9999, with a direction or NDV; statute miles
// 10SM, 1/2SM, 1 1/2SM, M1/4SM, P6SM; CAVOK), cloud groups (FEW/SCT/BKN/OVC + height in hundreds
// of feet or ///, optional CB/TCU////; ////// groups; VVhhh; SKC/CLR/NSC/NCD), temperature and
// dew point (M for minus), altimeter (Qhhhh, Aiiii).
// Skipped: runway visual range and runway state (R..), present and recent weather (+TSRA, VCSH,
// REDZ, //), wind shear (WS ...), sea state (W../S..), and everything from the first trend or
// remark group on (NOSIG, BECMG, TEMPO, PROB30/40, RMK): their groups forecast or annotate, they
// do not describe the sky now. A trailing '=' is dropped.
// Anything else is a garbled report: MetarSyntaxError names the token and where it is.
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "cloudlayer/CloudType.h"
#include "cloudlayer/Errors.h"
#include "cloudlayer/Weather.h"

namespace cloudlayer
{

/// One cloud group: FEW030, BKN025CB, SCT///, //////TCU, VV002.
struct MetarCloudGroup
{
  std::optional<CloudCover> cover;     ///< std::nullopt for `//////` (not measured)
  std::optional<int> heightHundredsFt; ///< std::nullopt for `///`
  Convective convective = Convective::None;
};

struct MetarReport
{
  std::optional<std::string> station; ///< ICAO location indicator, e.g. "KJFK"
  std::optional<std::string> time;    ///< "141751Z"
  bool automatic = false;             ///< AUTO
  bool corrected = false;             ///< COR
  std::optional<SurfaceWind> wind;
  std::optional<double> visibilityM; ///< prevailing; 9999 and CAVOK give 10000
  bool cavok = false;
  /// SKC, CLR, NSC, NCD or CAVOK: no cloud to build.
  bool clearSky = false;
  std::vector<MetarCloudGroup> clouds; ///< in report order; VV is a group with cover VV
  std::optional<double> temperatureC;
  std::optional<double> dewPointC;
  std::optional<double> altimeterHpa; ///< Qhhhh, or Aiiii converted (inches of mercury)
};

/// A garbled report. what() is `error: METAR: expected EXPECTED, found 'TOKEN' (word N, column
/// C)`: the token escaped, N counting words from 1, C the token's first character in the report
/// (from 1).
class MetarSyntaxError : public InputError
{
public:
  MetarSyntaxError(std::string token, std::size_t word, std::size_t column, std::string expected);

  const std::string& token() const { return mToken; }
  std::size_t word() const { return mWord; }
  std::size_t column() const { return mColumn; }
  const std::string& expected() const { return mExpected; }
  /// `'TOKEN' (word N, column C)`: the found part of the message.
  std::string foundText() const;

private:
  std::string mToken;
  std::size_t mWord = 0;
  std::size_t mColumn = 0;
  std::string mExpected;
};

/// Parses one report. Throws MetarSyntaxError on a token it cannot read, on a repeated group
/// (two winds, two temperature groups), on a NIL report and on an empty one (found 'nothing').
MetarReport parseMetar(std::string_view report);

/// The cloud type of a METAR layer (CONTRACTS.md §4): CB cumulonimbus, TCU cumulus_congestus,
/// VV stratus; else by base and cover: at or above 16,500 ft cirrus, at or above 6,500 ft
/// altocumulus; below, OVC stratus, BKN stratocumulus, and FEW/SCT cumulus by the depth
/// available above the base (up to the next layer's base): cumulus_humilis when less than
/// CUMULUS_HUMILIS_MAX_DEPTH_FT, else cumulus_mediocris (also when nothing lies above, or the
/// base is unknown).
CloudType metarCloudType(CloudCover cover,
  std::optional<double> baseAglFt,
  Convective convective,
  std::optional<double> depthAvailableFt);
inline constexpr double CIRRUS_MIN_BASE_FT = 16500.0;
inline constexpr double ALTOCUMULUS_MIN_BASE_FT = 6500.0;
/// A fair-weather cumulus (humilis) is wider than tall, a few hundred metres deep; a cumulus
/// capped by the next layer less than 3,000 ft (900 m) above its base cannot grow into a
/// mediocris.
inline constexpr double CUMULUS_HUMILIS_MAX_DEPTH_FT = 3000.0;

/// Height of the convective cloud base above ground from the surface temperature and dew point:
/// 125 m per degree of spread (a rising parcel's temperature falls by the dry adiabatic lapse,
/// 9.8 K/km, its dew point by about 1.8 K/km: they meet 1/8 km higher per degree). std::nullopt
/// when the dew point is above the temperature.
std::optional<double> cumulusBaseFromDewPointM(double temperatureC, double dewPointC);
inline constexpr double CUMULUS_BASE_M_PER_DEG_C = 125.0;

/// The weather of a report (CONTRACTS.md §4): SKC/CLR/NSC/NCD/CAVOK (or no cloud group at all)
/// give a clear sky and no layer; VV one layer, cover VV, an obscured sky; otherwise one layer
/// per cloud group with a cover (`//////` groups are counted, not built), lowest first (unknown
/// bases last, in report order), coverage the okta midpoint over 8, type by metarCloudType.
/// Layers without a reported base get estimatedBaseAglM from the dew-point spread when the
/// report has both temperatures, and that estimate stands in for the base in the type rule.
/// Bases are AGL (METAR heights are above the aerodrome); `elevationM` (metres MSL, e.g. from
/// --elevation-m or a scene) is stored so MSL heights follow. Layer i gets seed `seed + i`.
Weather weatherFromMetar(const MetarReport& report,
  std::optional<double> elevationM,
  std::uint64_t seed = 1);

} // namespace cloudlayer
