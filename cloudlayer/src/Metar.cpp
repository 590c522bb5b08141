#include "cloudlayer/Metar.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace cloudlayer
{

namespace
{
// `'TOKEN' (word N, column C)`, or `nothing` for an empty report.
std::string foundTextOf(const std::string& token, std::size_t word, std::size_t column)
{
  if (token.empty())
  {
    return "nothing";
  }
  return "'" + token + "' (word " + std::to_string(word) + ", column " + std::to_string(column) +
         ")";
}
} // namespace

MetarSyntaxError::MetarSyntaxError(std::string token,
  std::size_t word,
  std::size_t column,
  std::string expected)
  : InputError("METAR: expected " + expected + ", found " + foundTextOf(token, word, column))
  , mToken(std::move(token))
  , mWord(word)
  , mColumn(column)
  , mExpected(std::move(expected))
{
}

std::string MetarSyntaxError::foundText() const
{
  return foundTextOf(mToken, mWord, mColumn);
}

namespace
{

struct Token
{
  std::string text;
  std::size_t word = 0;   ///< from 1
  std::size_t column = 0; ///< from 1
};

std::vector<Token> splitWords(std::string_view report)
{
  std::vector<Token> tokens;
  std::size_t i = 0;
  while (i < report.size())
  {
    while (i < report.size() &&
           (report[i] == ' ' || report[i] == '\t' || report[i] == '\n' || report[i] == '\r'))
    {
      ++i;
    }
    const std::size_t start = i;
    while (i < report.size() &&
           !(report[i] == ' ' || report[i] == '\t' || report[i] == '\n' || report[i] == '\r'))
    {
      ++i;
    }
    if (i > start)
    {
      tokens.push_back(
        Token{ std::string(report.substr(start, i - start)), tokens.size() + 1, start + 1 });
    }
  }
  // The end-of-message marker of bulletins: "... Q1013=".
  if (!tokens.empty() && tokens.back().text.size() > 1 && tokens.back().text.back() == '=')
  {
    tokens.back().text.pop_back();
  }
  else if (!tokens.empty() && tokens.back().text == "=")
  {
    tokens.pop_back();
  }
  return tokens;
}

bool isDigit(char c)
{
  return c >= '0' && c <= '9';
}

bool isUpper(char c)
{
  return c >= 'A' && c <= 'Z';
}

bool allDigits(std::string_view s)
{
  return !s.empty() && std::all_of(s.begin(), s.end(), isDigit);
}

int toInt(std::string_view digits)
{
  int value = 0;
  for (char c : digits)
  {
    value = value * 10 + (c - '0');
  }
  return value;
}

bool startsWith(std::string_view s, std::string_view prefix)
{
  return s.substr(0, prefix.size()) == prefix;
}

bool endsWith(std::string_view s, std::string_view suffix)
{
  return s.size() >= suffix.size() && s.substr(s.size() - suffix.size()) == suffix;
}

// Present weather: [+|-|VC] then one or more two-letter codes (descriptors, precipitation,
// obscurations, other): +TSRA, -SHRASN, VCFG, BCFG, FZDZ. Also "//" (not observed) and NSW.
bool isWeatherPhenomenon(std::string_view s)
{
  if (s == "//" || s == "NSW")
  {
    return true;
  }
  if (startsWith(s, "+") || startsWith(s, "-"))
  {
    s.remove_prefix(1);
  }
  else if (startsWith(s, "VC"))
  {
    s.remove_prefix(2);
  }
  static constexpr std::array<std::string_view, 31> CODES{ "MI",
    "BC",
    "PR",
    "DR",
    "BL",
    "SH",
    "TS",
    "FZ",
    "DZ",
    "RA",
    "SN",
    "SG",
    "IC",
    "PL",
    "GR",
    "GS",
    "UP",
    "BR",
    "FG",
    "FU",
    "VA",
    "DU",
    "SA",
    "HZ",
    "PY",
    "PO",
    "SQ",
    "FC",
    "SS",
    "DS",
    "TS" };
  if (s.empty() || s.size() % 2 != 0 || s.size() > 8)
  {
    return false;
  }
  for (std::size_t i = 0; i < s.size(); i += 2)
  {
    if (std::find(CODES.begin(), CODES.end(), s.substr(i, 2)) == CODES.end())
    {
      return false;
    }
  }
  return true;
}

bool isStation(std::string_view s)
{
  return s.size() == 4 && isUpper(s[0]) &&
         std::all_of(s.begin() + 1, s.end(), [](char c) { return isUpper(c) || isDigit(c); }) &&
         s != "AUTO" && !isWeatherPhenomenon(s);
}

bool isTrendOrRemark(std::string_view s)
{
  return s == "RMK" || s == "NOSIG" || s == "BECMG" || s == "TEMPO" || s == "PROB30" ||
         s == "PROB40";
}

// Runway visual range R24/P2000N, R06L/0800V1200U, runway state R24/290050, R/SNOCLO.
bool isRunwayGroup(std::string_view s)
{
  if (s == "R/SNOCLO")
  {
    return true;
  }
  if (s.size() < 5 || s[0] != 'R' || !isDigit(s[1]) || !isDigit(s[2]))
  {
    return false;
  }
  std::size_t i = 3;
  if (s[i] == 'L' || s[i] == 'C' || s[i] == 'R')
  {
    ++i;
  }
  return i < s.size() && s[i] == '/' && i + 1 < s.size();
}

// Sea surface temperature and state: W15/S2, W12/H75, WM01/S4.
bool isSeaGroup(std::string_view s)
{
  const std::size_t slash = s.find('/');
  return s.size() >= 5 && s[0] == 'W' && slash != std::string_view::npos && slash + 1 < s.size() &&
         (s[slash + 1] == 'S' || s[slash + 1] == 'H');
}

[[noreturn]] void garbled(const Token& t, const std::string& expected)
{
  throw MetarSyntaxError(t.text, t.word, t.column, expected);
}

// What a token that is none of the groups looks like it tried to be.
std::string expectedFor(std::string_view s)
{
  if (startsWith(s, "FEW") || startsWith(s, "SCT") || startsWith(s, "BKN") || startsWith(s, "OVC"))
  {
    return "a cloud group: FEW, SCT, BKN or OVC, the base in hundreds of feet (3 digits or ///), "
           "optionally CB or TCU (e.g. BKN030, SCT025CB)";
  }
  if (startsWith(s, "VV"))
  {
    return "a vertical visibility VVhhh (hundreds of feet, e.g. VV002)";
  }
  if (endsWith(s, "KT") || endsWith(s, "MPS") || endsWith(s, "KMH"))
  {
    return "a wind group dddff[Gff]KT (e.g. 27015G25KT, VRB03KT, 00000KT; or MPS, KMH)";
  }
  if (endsWith(s, "SM"))
  {
    return "a visibility in statute miles (e.g. 10SM, 3/4SM, 1 1/2SM, M1/4SM, P6SM)";
  }
  if (s.find('/') != std::string_view::npos && !s.empty() && (isDigit(s[0]) || s[0] == 'M'))
  {
    return "a temperature and dew point group TT/DD in whole degrees C, M for minus (e.g. 18/12, "
           "M05/M10)";
  }
  if (!s.empty() && (s[0] == 'Q' || s[0] == 'A') && s.size() == 5)
  {
    return "an altimeter setting Qhhhh (hPa) or Aiiii (hundredths of an inch of mercury)";
  }
  if (allDigits(s))
  {
    return "a visibility of 4 digits in metres (e.g. 9999, 0800), a time DDHHMMZ or a wind group";
  }
  return "a METAR group (station, DDHHMMZ, wind, visibility, weather, clouds, TT/DD, Qhhhh, or "
         "RMK/NOSIG/BECMG/TEMPO)";
}

// Speed of a wind group: 2 or 3 digits, an optional leading P (above): "15", "105", "P99".
bool readSpeed(std::string_view s, double& value)
{
  if (startsWith(s, "P"))
  {
    s.remove_prefix(1);
  }
  if (!allDigits(s) || s.size() < 2 || s.size() > 3)
  {
    return false;
  }
  value = toInt(s);
  return true;
}

// dddff[Gff](KT|MPS|KMH), VRBff..., /////KT (wind not measured: returns true, `wind` empty).
bool readWind(const Token& t, std::optional<SurfaceWind>& wind)
{
  std::string_view s = t.text;
  double toMps = 0.0;
  if (endsWith(s, "KT"))
  {
    toMps = METRES_PER_SECOND_PER_KNOT;
    s.remove_suffix(2);
  }
  else if (endsWith(s, "MPS"))
  {
    toMps = 1.0;
    s.remove_suffix(3);
  }
  else if (endsWith(s, "KMH"))
  {
    toMps = 1000.0 / 3600.0;
    s.remove_suffix(3);
  }
  else
  {
    return false;
  }
  if (s == "/////")
  {
    wind.reset();
    return true;
  }
  if (s.size() < 5)
  {
    return false;
  }
  SurfaceWind w;
  const std::string_view direction = s.substr(0, 3);
  if (direction != "VRB")
  {
    if (!allDigits(direction))
    {
      return false;
    }
    const int deg = toInt(direction);
    if (deg > 360)
    {
      garbled(t, "a wind direction in [0, 360] degrees");
    }
    w.fromDeg = deg;
  }
  s.remove_prefix(3);
  const std::size_t g = s.find('G');
  double speed = 0.0;
  if (!readSpeed(s.substr(0, g), speed))
  {
    return false;
  }
  w.speedMps = speed * toMps;
  if (g != std::string_view::npos)
  {
    double gust = 0.0;
    if (!readSpeed(s.substr(g + 1), gust))
    {
      return false;
    }
    w.gustMps = gust * toMps;
  }
  if (w.speedMps == 0.0 && !w.gustMps)
  {
    w.fromDeg.reset(); // calm: 00000KT
  }
  wind = w;
  return true;
}

// dddVddd after a wind group.
bool isVariableSector(std::string_view s)
{
  return s.size() == 7 && allDigits(s.substr(0, 3)) && s[3] == 'V' && allDigits(s.substr(4, 3));
}

bool isCompassDirection(std::string_view s)
{
  return s == "N" || s == "NE" || s == "E" || s == "SE" || s == "S" || s == "SW" || s == "W" ||
         s == "NW" || s == "NDV";
}

// "1/2", "3/4", "5/16": a proper fraction with a denominator of 2, 4, 8 or 16.
bool readFraction(std::string_view s, double& value)
{
  const std::size_t slash = s.find('/');
  if (slash == std::string_view::npos || !allDigits(s.substr(0, slash)) ||
      !allDigits(s.substr(slash + 1)) || slash > 2 || s.size() - slash - 1 > 2)
  {
    return false;
  }
  const int numerator = toInt(s.substr(0, slash));
  const int denominator = toInt(s.substr(slash + 1));
  if (!(denominator == 2 || denominator == 4 || denominator == 8 || denominator == 16) ||
      numerator <= 0 || numerator >= denominator)
  {
    return false;
  }
  value = double(numerator) / denominator;
  return true;
}

// Statute miles: [M|P](whole|fraction)SM; returns miles.
bool readStatuteMiles(std::string_view s, double& miles)
{
  if (!endsWith(s, "SM"))
  {
    return false;
  }
  s.remove_suffix(2);
  if (startsWith(s, "M") || startsWith(s, "P"))
  {
    s.remove_prefix(1);
  }
  if (allDigits(s) && s.size() <= 2)
  {
    miles = toInt(s);
    return true;
  }
  return readFraction(s, miles);
}

// TT/DD with M for minus, either may be missing (//), the dew point may be absent ("05/").
bool readTemperature(std::string_view s, std::optional<double>& value)
{
  if (s == "//" || s == "")
  {
    value.reset();
    return true;
  }
  bool minus = false;
  if (startsWith(s, "M"))
  {
    minus = true;
    s.remove_prefix(1);
  }
  if (s.size() != 2 || !allDigits(s))
  {
    return false;
  }
  value = minus ? -double(toInt(s)) : double(toInt(s));
  return true;
}

bool readCloudGroup(const Token& t, MetarCloudGroup& group)
{
  std::string_view s = t.text;
  if (startsWith(s, "VV"))
  {
    s.remove_prefix(2);
    group = MetarCloudGroup{};
    group.cover = CloudCover::VerticalVisibility;
    if (s == "///")
    {
      return true;
    }
    if (s.size() != 3 || !allDigits(s))
    {
      return false;
    }
    group.heightHundredsFt = toInt(s);
    return true;
  }
  group = MetarCloudGroup{};
  if (startsWith(s, "//////"))
  {
    s.remove_prefix(6);
  }
  else
  {
    if (s.size() < 6)
    {
      return false;
    }
    group.cover = parseCloudCoverCode(s.substr(0, 3));
    if (!group.cover || *group.cover == CloudCover::VerticalVisibility)
    {
      return false;
    }
    const std::string_view height = s.substr(3, 3);
    if (height != "///")
    {
      if (!allDigits(height))
      {
        return false;
      }
      group.heightHundredsFt = toInt(height);
    }
    s.remove_prefix(6);
  }
  if (s == "CB")
  {
    group.convective = Convective::Cumulonimbus;
  }
  else if (s == "TCU")
  {
    group.convective = Convective::ToweringCumulus;
  }
  else if (!(s.empty() || s == "///"))
  {
    return false;
  }
  return true;
}

bool isTime(std::string_view s)
{
  if (s.size() != 7 || s[6] != 'Z' || !allDigits(s.substr(0, 6)))
  {
    return false;
  }
  const int day = toInt(s.substr(0, 2));
  const int hour = toInt(s.substr(2, 2));
  const int minute = toInt(s.substr(4, 2));
  return day >= 1 && day <= 31 && hour <= 24 && minute <= 59;
}

constexpr double HPA_PER_INCH_HG = 33.8638866667;

} // namespace

MetarReport parseMetar(std::string_view text)
{
  const std::vector<Token> tokens = splitWords(text);
  if (tokens.empty())
  {
    throw MetarSyntaxError(
      "", 0, 0, "a METAR report (e.g. 'KJFK 141751Z 27010KT 10SM FEW040 18/12 A3001')");
  }
  MetarReport report;
  std::size_t i = 0;
  if (tokens[i].text == "METAR" || tokens[i].text == "SPECI")
  {
    ++i;
  }
  if (i < tokens.size() && tokens[i].text == "COR")
  {
    report.corrected = true;
    ++i;
  }
  if (i < tokens.size() && isStation(tokens[i].text))
  {
    report.station = tokens[i].text;
    ++i;
  }
  bool haveWind = false;
  std::size_t windIndex = 0;
  bool haveTemperature = false;
  bool haveAltimeter = false;
  bool haveVisibility = false;
  const Token* clearToken = nullptr;
  const Token* cloudToken = nullptr;
  for (; i < tokens.size(); ++i)
  {
    const Token& t = tokens[i];
    const std::string_view s = t.text;
    if (isTrendOrRemark(s))
    {
      break;
    }
    if (s == "NIL")
    {
      garbled(t, "a report (NIL: the report is missing)");
    }
    if (s == "AUTO")
    {
      report.automatic = true;
      continue;
    }
    if (s == "COR")
    {
      report.corrected = true;
      continue;
    }
    if (isTime(s))
    {
      if (report.time)
      {
        garbled(t, "one time group");
      }
      report.time = std::string(s);
      continue;
    }
    {
      std::optional<SurfaceWind> wind;
      if (readWind(t, wind))
      {
        if (haveWind)
        {
          garbled(t, "one wind group");
        }
        haveWind = true;
        windIndex = i;
        report.wind = wind;
        continue;
      }
    }
    if (isVariableSector(s))
    {
      const int from = toInt(s.substr(0, 3));
      const int to = toInt(s.substr(4, 3));
      if (!haveWind || windIndex + 1 != i || !report.wind)
      {
        garbled(t, "a variable wind sector dddVddd right after the wind group");
      }
      if (from > 360 || to > 360)
      {
        garbled(t, "a variable wind sector with directions in [0, 360] degrees");
      }
      report.wind->variableFromDeg = from;
      report.wind->variableToDeg = to;
      continue;
    }
    if (s == "CAVOK")
    {
      if (haveVisibility || cloudToken)
      {
        garbled(t, "CAVOK instead of the visibility and cloud groups, not with them");
      }
      report.cavok = true;
      report.clearSky = true;
      report.visibilityM = 10000.0;
      haveVisibility = true;
      clearToken = &t;
      continue;
    }
    if (s.size() == 4 && (allDigits(s) || s == "////"))
    {
      if (haveVisibility)
      {
        garbled(t, "one prevailing visibility (a second one needs a direction, e.g. 1500SW)");
      }
      haveVisibility = true;
      if (s != "////")
      {
        const int metres = toInt(s);
        report.visibilityM = metres == 9999 ? 10000.0 : double(metres);
      }
      continue;
    }
    if (s.size() > 4 && allDigits(s.substr(0, 4)) && isCompassDirection(s.substr(4)))
    {
      // 4000NE, 9999NDV: with NDV the prevailing visibility; with a direction the minimum one
      // (after the prevailing) or the prevailing when it is first.
      if (!haveVisibility)
      {
        const int metres = toInt(s.substr(0, 4));
        report.visibilityM = metres == 9999 ? 10000.0 : double(metres);
        haveVisibility = true;
      }
      continue;
    }
    {
      double miles = 0.0;
      // "1 1/2SM": a whole number of miles, then the fraction.
      if (allDigits(s) && s.size() <= 2 && i + 1 < tokens.size() &&
          endsWith(tokens[i + 1].text, "SM") && !startsWith(tokens[i + 1].text, "M") &&
          !startsWith(tokens[i + 1].text, "P") &&
          tokens[i + 1].text.find('/') != std::string::npos &&
          readStatuteMiles(tokens[i + 1].text, miles))
      {
        miles += toInt(s);
        ++i;
      }
      else if (!readStatuteMiles(s, miles))
      {
        miles = -1.0;
      }
      if (miles >= 0.0)
      {
        if (haveVisibility)
        {
          garbled(tokens[i], "one prevailing visibility");
        }
        haveVisibility = true;
        report.visibilityM = miles * METRES_PER_STATUTE_MILE;
        continue;
      }
    }
    if (isRunwayGroup(s) || isSeaGroup(s) || (s.size() == 8 && allDigits(s)))
    {
      continue;
    }
    if (isWeatherPhenomenon(s) ||
        (startsWith(s, "RE") && s.size() > 2 && isWeatherPhenomenon(s.substr(2))))
    {
      continue;
    }
    if (s == "WS")
    {
      // Wind shear: WS R24, WS RWY24, WS ALL RWY.
      while (i + 1 < tokens.size() &&
             (startsWith(tokens[i + 1].text, "R") || tokens[i + 1].text == "ALL"))
      {
        ++i;
      }
      continue;
    }
    if (s == "SKC" || s == "CLR" || s == "NSC" || s == "NCD")
    {
      if (cloudToken || clearToken)
      {
        garbled(t, "one sky condition: no clear-sky code with cloud groups or another one");
      }
      report.clearSky = true;
      clearToken = &t;
      continue;
    }
    {
      MetarCloudGroup group;
      if (readCloudGroup(t, group))
      {
        if (clearToken)
        {
          garbled(t, "no cloud group after " + clearToken->text);
        }
        const bool vv = group.cover == CloudCover::VerticalVisibility;
        const bool hadVv =
          !report.clouds.empty() && report.clouds.front().cover == CloudCover::VerticalVisibility;
        if ((vv && !report.clouds.empty()) || hadVv)
        {
          garbled(t, "a vertical visibility VVhhh alone, without other cloud groups");
        }
        report.clouds.push_back(group);
        cloudToken = &t;
        continue;
      }
    }
    if (const std::size_t slash = s.find('/'); slash != std::string_view::npos && s.size() > 1 &&
                                               s.size() <= 7 &&
                                               s.find('/', slash + 1) == std::string_view::npos)
    {
      std::optional<double> temperature;
      std::optional<double> dewPoint;
      if (readTemperature(s.substr(0, slash), temperature) &&
          readTemperature(s.substr(slash + 1), dewPoint))
      {
        if (haveTemperature)
        {
          garbled(t, "one temperature and dew point group");
        }
        if (temperature && dewPoint && *dewPoint > *temperature)
        {
          garbled(t, "a dew point at or below the temperature");
        }
        haveTemperature = true;
        report.temperatureC = temperature;
        report.dewPointC = dewPoint;
        continue;
      }
    }
    if (s.size() == 5 && (s[0] == 'Q' || s[0] == 'A') &&
        (allDigits(s.substr(1)) || s.substr(1) == "////"))
    {
      if (haveAltimeter)
      {
        garbled(t, "one altimeter setting");
      }
      haveAltimeter = true;
      if (s.substr(1) != "////")
      {
        const int value = toInt(s.substr(1));
        report.altimeterHpa = s[0] == 'Q' ? double(value) : value / 100.0 * HPA_PER_INCH_HG;
      }
      continue;
    }
    garbled(t, expectedFor(s));
  }
  return report;
}

CloudType metarCloudType(CloudCover cover,
  std::optional<double> baseAglFt,
  Convective convective,
  std::optional<double> depthAvailableFt)
{
  if (convective == Convective::Cumulonimbus)
  {
    return CloudType::Cumulonimbus;
  }
  if (convective == Convective::ToweringCumulus)
  {
    return CloudType::CumulusCongestus;
  }
  if (cover == CloudCover::VerticalVisibility)
  {
    return CloudType::Stratus;
  }
  if (baseAglFt && *baseAglFt >= CIRRUS_MIN_BASE_FT)
  {
    return CloudType::Cirrus;
  }
  if (baseAglFt && *baseAglFt >= ALTOCUMULUS_MIN_BASE_FT)
  {
    return CloudType::Altocumulus;
  }
  if (cover == CloudCover::Overcast)
  {
    return CloudType::Stratus;
  }
  if (cover == CloudCover::Broken)
  {
    return CloudType::Stratocumulus;
  }
  if (depthAvailableFt && *depthAvailableFt < CUMULUS_HUMILIS_MAX_DEPTH_FT)
  {
    return CloudType::CumulusHumilis;
  }
  return CloudType::CumulusMediocris;
}

std::optional<double> cumulusBaseFromDewPointM(double temperatureC, double dewPointC)
{
  if (!(dewPointC <= temperatureC))
  {
    return std::nullopt;
  }
  return CUMULUS_BASE_M_PER_DEG_C * (temperatureC - dewPointC);
}

Weather weatherFromMetar(const MetarReport& report,
  std::optional<double> elevationM,
  std::uint64_t seed)
{
  Weather weather;
  weather.station = report.station;
  weather.elevationM = elevationM;
  weather.visibilityM = report.visibilityM;
  weather.surfaceWind = report.wind;
  weather.temperatureC = report.temperatureC;
  weather.dewPointC = report.dewPointC;
  std::optional<double> estimateM;
  if (report.temperatureC && report.dewPointC)
  {
    estimateM = cumulusBaseFromDewPointM(*report.temperatureC, *report.dewPointC);
  }
  for (const MetarCloudGroup& group : report.clouds)
  {
    if (!group.cover)
    {
      ++weather.unreportedCloudGroups;
      continue;
    }
    CloudLayer layer;
    layer.cover = *group.cover;
    layer.oktas = oktaRange(layer.cover);
    layer.coverage = coverageOf(layer.cover);
    layer.convective = group.convective;
    if (group.heightHundredsFt)
    {
      layer.base = LayerHeight{ *group.heightHundredsFt * 100.0 * METRES_PER_FOOT, true };
    }
    else if (layer.cover != CloudCover::VerticalVisibility)
    {
      layer.estimatedBaseAglM = estimateM;
    }
    weather.layers.push_back(layer);
  }
  // Lowest first; unknown bases last, in report order.
  std::stable_sort(weather.layers.begin(),
    weather.layers.end(),
    [](const CloudLayer& a, const CloudLayer& b)
    {
      const double ha = a.base ? a.base->metres : std::numeric_limits<double>::infinity();
      const double hb = b.base ? b.base->metres : std::numeric_limits<double>::infinity();
      return ha < hb;
    });
  for (std::size_t k = 0; k < weather.layers.size(); ++k)
  {
    CloudLayer& layer = weather.layers[k];
    std::optional<double> baseM =
      layer.base ? std::optional<double>(layer.base->metres) : layer.estimatedBaseAglM;
    std::optional<double> depthFt;
    if (baseM)
    {
      for (std::size_t above = k + 1; above < weather.layers.size(); ++above)
      {
        const CloudLayer& next = weather.layers[above];
        if (next.base && next.base->metres > *baseM)
        {
          depthFt = (next.base->metres - *baseM) / METRES_PER_FOOT;
          break;
        }
      }
    }
    // Feet rounded to a micrometre's worth, so that 65 hundred feet is exactly 6,500 at the
    // rule's thresholds after the trip through metres.
    const std::optional<double> baseFt =
      baseM ? std::optional<double>(std::round(*baseM / METRES_PER_FOOT * 1e6) / 1e6)
            : std::nullopt;
    layer.type = metarCloudType(layer.cover, baseFt, layer.convective, depthFt);
    layer.seed = seed + k;
  }
  if (!weather.layers.empty() && weather.layers.front().cover == CloudCover::VerticalVisibility)
  {
    weather.sky = Sky::Obscured;
  }
  else if (!weather.layers.empty() || weather.unreportedCloudGroups > 0)
  {
    weather.sky = Sky::Clouds;
  }
  else
  {
    weather.sky = Sky::Clear;
  }
  return weather;
}

} // namespace cloudlayer
