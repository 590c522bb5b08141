// METAR reports: real-looking reports from around the world parsed group by group, the layers
// they give (CONTRACTS.md §4: coverage, type rule, lowest first), and garbled reports with their
// exact messages.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "cloudlayer/Metar.h"
#include "cloudlayer/Weather.h"

namespace
{

using cloudlayer::CloudCover;
using cloudlayer::CloudType;
using cloudlayer::Convective;
using cloudlayer::MetarReport;
using cloudlayer::MetarSyntaxError;
using cloudlayer::parseMetar;
using cloudlayer::Sky;
using cloudlayer::Weather;
using cloudlayer::weatherFromMetar;

constexpr double FT = cloudlayer::METRES_PER_FOOT;
constexpr double KT = cloudlayer::METRES_PER_SECOND_PER_KNOT;
constexpr double SM = cloudlayer::METRES_PER_STATUTE_MILE;
// Conversions are products of exact decimal constants: a few ulps at most.
constexpr double EPS = 1e-9;

TEST(Metar, UsReportWithRemarks)
{
  const MetarReport r =
    parseMetar("KJFK 141751Z 27010KT 10SM FEW040 SCT250 18/12 A3001 RMK AO2 SLP163 T01830122");
  EXPECT_EQ(r.station, "KJFK");
  EXPECT_EQ(r.time, "141751Z");
  ASSERT_TRUE(r.wind.has_value());
  EXPECT_EQ(r.wind->fromDeg, 270.0);
  EXPECT_NEAR(r.wind->speedMps, 10 * KT, EPS);
  EXPECT_FALSE(r.wind->gustMps.has_value());
  EXPECT_NEAR(*r.visibilityM, 10 * SM, EPS);
  ASSERT_EQ(r.clouds.size(), 2u);
  EXPECT_EQ(r.clouds[0].cover, CloudCover::Few);
  EXPECT_EQ(r.clouds[0].heightHundredsFt, 40);
  EXPECT_EQ(r.clouds[1].cover, CloudCover::Scattered);
  EXPECT_EQ(r.clouds[1].heightHundredsFt, 250);
  EXPECT_EQ(r.temperatureC, 18.0);
  EXPECT_EQ(r.dewPointC, 12.0);
  // 30.01 inHg; 1 inHg = 33.8639 hPa (NIST): 1016.26 hPa.
  EXPECT_NEAR(*r.altimeterHpa, 1016.26, 0.01);

  const Weather w = weatherFromMetar(r, 4.0);
  EXPECT_EQ(w.sky, Sky::Clouds);
  ASSERT_EQ(w.layers.size(), 2u);
  EXPECT_EQ(w.layers[0].type, CloudType::CumulusMediocris); // 21,000 ft free above
  EXPECT_EQ(w.layers[0].coverage, 0.1875);
  EXPECT_NEAR(w.layers[0].base->metres, 4000 * FT, EPS);
  EXPECT_TRUE(w.layers[0].base->aboveGround);
  EXPECT_EQ(w.layers[1].type, CloudType::Cirrus);
  EXPECT_EQ(w.layers[1].coverage, 0.4375);
  EXPECT_EQ(w.elevationM, 4.0);
  EXPECT_EQ(w.layers[0].seed, 1u);
  EXPECT_EQ(w.layers[1].seed, 2u);
}

TEST(Metar, EuropeanAutoReportWithGustsSectorAndTrend)
{
  const MetarReport r = parseMetar(
    "EGLL 141720Z AUTO 24015G28KT 210V280 9999 -RA BKN012 OVC030 12/10 Q0998 TEMPO 4000 RA BKN008");
  EXPECT_TRUE(r.automatic);
  EXPECT_EQ(r.wind->fromDeg, 240.0);
  EXPECT_NEAR(r.wind->speedMps, 15 * KT, EPS);
  EXPECT_NEAR(*r.wind->gustMps, 28 * KT, EPS);
  EXPECT_EQ(r.wind->variableFromDeg, 210.0);
  EXPECT_EQ(r.wind->variableToDeg, 280.0);
  EXPECT_EQ(r.visibilityM, 10000.0); // 9999: 10 km or more
  EXPECT_EQ(r.altimeterHpa, 998.0);
  ASSERT_EQ(r.clouds.size(), 2u); // the TEMPO group's BKN008 is a forecast, not the sky now
  const Weather w = weatherFromMetar(r, std::nullopt);
  EXPECT_EQ(w.layers[0].type, CloudType::Stratocumulus);
  EXPECT_EQ(w.layers[0].coverage, 0.75);
  EXPECT_EQ(w.layers[1].type, CloudType::Stratus);
  EXPECT_EQ(w.layers[1].coverage, 1.0);
  EXPECT_FALSE(w.elevationM.has_value());
}

TEST(Metar, CavokIsAClearSky)
{
  const MetarReport r = parseMetar("LFPG 141730Z 00000KT CAVOK M02/M05 Q1030 NOSIG");
  EXPECT_TRUE(r.cavok);
  EXPECT_TRUE(r.clearSky);
  EXPECT_EQ(r.visibilityM, 10000.0);
  EXPECT_EQ(r.wind->speedMps, 0.0);
  EXPECT_FALSE(r.wind->fromDeg.has_value()); // calm
  EXPECT_EQ(r.temperatureC, -2.0);
  EXPECT_EQ(r.dewPointC, -5.0);
  const Weather w = weatherFromMetar(r, 119.0);
  EXPECT_EQ(w.sky, Sky::Clear);
  EXPECT_TRUE(w.layers.empty());
}

TEST(Metar, ClearSkyCodes)
{
  for (const char* code : { "SKC", "CLR", "NSC", "NCD" })
  {
    const Weather w = weatherFromMetar(
      parseMetar(std::string("KORD 141751Z 31015KT P6SM ") + code + " 05/M03 A3022"), std::nullopt);
    EXPECT_EQ(w.sky, Sky::Clear) << code;
    EXPECT_TRUE(w.layers.empty()) << code;
    EXPECT_NEAR(*w.visibilityM, 6 * SM, EPS) << code;
  }
}

TEST(Metar, MixedFractionStatuteMiles)
{
  const MetarReport r = parseMetar("KSFO 141756Z 29012KT 1 1/2SM BR OVC004 12/11 A2998");
  EXPECT_NEAR(*r.visibilityM, 1.5 * SM, EPS);
  const Weather w = weatherFromMetar(r, 4.0);
  ASSERT_EQ(w.layers.size(), 1u);
  EXPECT_EQ(w.layers[0].type, CloudType::Stratus);
  EXPECT_NEAR(w.layers[0].base->metres, 400 * FT, EPS);
}

TEST(Metar, StatuteMileForms)
{
  EXPECT_NEAR(*parseMetar("3/4SM").visibilityM, 0.75 * SM, EPS);
  EXPECT_NEAR(*parseMetar("M1/4SM").visibilityM, 0.25 * SM, EPS);
  EXPECT_NEAR(*parseMetar("2 1/4SM").visibilityM, 2.25 * SM, EPS);
  EXPECT_NEAR(*parseMetar("5/16SM").visibilityM, 5.0 / 16.0 * SM, EPS);
  EXPECT_NEAR(*parseMetar("15SM").visibilityM, 15 * SM, EPS);
}

TEST(Metar, VerticalVisibilityObscuresTheSky)
{
  const MetarReport r = parseMetar("KDEN 141753Z VRB03KT 1/4SM FG VV001 M01/M01 A3012");
  EXPECT_FALSE(r.wind->fromDeg.has_value()); // VRB
  EXPECT_NEAR(r.wind->speedMps, 3 * KT, EPS);
  const Weather w = weatherFromMetar(r, 1656.0);
  EXPECT_EQ(w.sky, Sky::Obscured);
  ASSERT_EQ(w.layers.size(), 1u);
  EXPECT_EQ(w.layers[0].cover, CloudCover::VerticalVisibility);
  EXPECT_EQ(w.layers[0].coverage, 1.0);
  EXPECT_EQ(w.layers[0].oktas.min, 8);
  EXPECT_NEAR(w.layers[0].base->metres, 100 * FT, EPS);
  EXPECT_EQ(w.layers[0].type, CloudType::Stratus);

  const Weather unknown = weatherFromMetar(
    parseMetar("SPECI KXYZ 141805Z 00000KT 0000 FG VV/// 05/05 A3000"), std::nullopt);
  EXPECT_EQ(unknown.sky, Sky::Obscured);
  EXPECT_FALSE(unknown.layers[0].base.has_value());
  EXPECT_FALSE(unknown.layers[0].estimatedBaseAglM.has_value()); // fog: no convective base
}

TEST(Metar, ConvectiveGroups)
{
  const MetarReport r =
    parseMetar("KMIA 141753Z 09012KT 10SM FEW025CB SCT030TCU BKN080 31/24 A2995");
  EXPECT_EQ(r.clouds[0].convective, Convective::Cumulonimbus);
  EXPECT_EQ(r.clouds[1].convective, Convective::ToweringCumulus);
  const Weather w = weatherFromMetar(r, std::nullopt);
  ASSERT_EQ(w.layers.size(), 3u);
  EXPECT_EQ(w.layers[0].type, CloudType::Cumulonimbus);
  EXPECT_EQ(w.layers[0].convective, Convective::Cumulonimbus);
  EXPECT_EQ(w.layers[1].type, CloudType::CumulusCongestus);
  EXPECT_EQ(w.layers[2].type, CloudType::Altocumulus);
}

TEST(Metar, UnmeasuredGroupsAreCountedNotBuilt)
{
  const MetarReport r = parseMetar("EDDF 141750Z AUTO 25008KT 9999 //////CB BKN040/// 08/03 Q1015");
  ASSERT_EQ(r.clouds.size(), 2u);
  EXPECT_FALSE(r.clouds[0].cover.has_value());
  EXPECT_EQ(r.clouds[0].convective, Convective::Cumulonimbus);
  EXPECT_EQ(r.clouds[1].convective, Convective::None); // "///": type not determined
  const Weather w = weatherFromMetar(r, std::nullopt);
  EXPECT_EQ(w.unreportedCloudGroups, 1);
  ASSERT_EQ(w.layers.size(), 1u);
  EXPECT_EQ(w.layers[0].type, CloudType::Stratocumulus);
}

TEST(Metar, UnknownBaseGetsTheDewPointEstimate)
{
  const Weather w =
    weatherFromMetar(parseMetar("LEMD 141800Z 03005KT 9999 SCT/// 20/08 Q1020"), 610.0);
  ASSERT_EQ(w.layers.size(), 1u);
  EXPECT_FALSE(w.layers[0].base.has_value());
  // 12 degrees of spread at 125 m per degree.
  EXPECT_DOUBLE_EQ(*w.layers[0].estimatedBaseAglM, 1500.0);
  EXPECT_EQ(w.layers[0].type, CloudType::CumulusMediocris);
  // Without temperatures there is no estimate.
  const Weather none = weatherFromMetar(parseMetar("SCT///"), std::nullopt);
  EXPECT_FALSE(none.layers[0].estimatedBaseAglM.has_value());
}

TEST(Metar, UnknownBasesGoLast)
{
  const Weather w = weatherFromMetar(parseMetar("BKN/// FEW020 OVC100"), std::nullopt);
  ASSERT_EQ(w.layers.size(), 3u);
  EXPECT_EQ(w.layers[0].cover, CloudCover::Few);
  EXPECT_EQ(w.layers[1].cover, CloudCover::Overcast);
  EXPECT_EQ(w.layers[2].cover, CloudCover::Broken);
  EXPECT_EQ(w.layers[2].type, CloudType::Stratocumulus); // unknown base: by cover
}

TEST(Metar, LayersSortedLowestFirst)
{
  const Weather w = weatherFromMetar(parseMetar("SCT045 FEW020"), std::nullopt);
  EXPECT_NEAR(w.layers[0].base->metres, 2000 * FT, EPS);
  // FEW020 has only 2,500 ft up to the next layer: a humilis; SCT045 has the sky free above.
  EXPECT_EQ(w.layers[0].type, CloudType::CumulusHumilis);
  EXPECT_EQ(w.layers[1].type, CloudType::CumulusMediocris);
}

TEST(Metar, MetresPerSecondWindRunwayStateAndBulletinEnd)
{
  const MetarReport r =
    parseMetar("UUEE 141800Z 18005MPS 6000 -SN OVC010 M05/M07 Q1002 R24/290050=");
  EXPECT_EQ(r.wind->speedMps, 5.0);
  EXPECT_EQ(r.visibilityM, 6000.0);
  EXPECT_EQ(r.temperatureC, -5.0);
  EXPECT_EQ(r.dewPointC, -7.0);
  EXPECT_EQ(r.altimeterHpa, 1002.0);
}

TEST(Metar, KilometresPerHourAndThreeDigitSpeeds)
{
  EXPECT_NEAR(parseMetar("22036KMH").wind->speedMps, 10.0, EPS);
  EXPECT_NEAR(parseMetar("270105G130KT").wind->speedMps, 105 * KT, EPS);
  EXPECT_NEAR(*parseMetar("270105G130KT").wind->gustMps, 130 * KT, EPS);
  EXPECT_FALSE(parseMetar("/////KT").wind.has_value());
}

TEST(Metar, CorrectionRunwayVisualRangeAndWeatherAreSkipped)
{
  const MetarReport r = parseMetar("METAR KBOS 141754Z COR 05010KT 3/4SM R04R/4000VP6000FT -SN BR "
                                   "BKN007 OVC015 M01/M02 A2990 RMK AO2 P0001");
  EXPECT_EQ(r.station, "KBOS");
  EXPECT_TRUE(r.corrected);
  EXPECT_EQ(r.clouds.size(), 2u);
  const MetarReport s =
    parseMetar("RJTT 141800Z 34012KT 4000 1500SW +TSRA VCSH RERA WS R34L FEW015CB "
               "BKN020 25/22 Q1008 W25/S4");
  EXPECT_EQ(s.visibilityM, 4000.0); // 1500SW is the minimum towards the south-west
  EXPECT_EQ(s.clouds.size(), 2u);
}

TEST(Metar, NoStationAndDirectionalVisibility)
{
  const MetarReport r = parseMetar("BKN030 OVC100");
  EXPECT_FALSE(r.station.has_value());
  EXPECT_EQ(r.clouds.size(), 2u);
  EXPECT_EQ(parseMetar("ZBAA 141800Z 36004MPS 9999NDV NSC 02/M12 Q1031").visibilityM, 10000.0);
}

TEST(Metar, NoCloudGroupIsAClearSky)
{
  const Weather w = weatherFromMetar(parseMetar("KLAX 141753Z 25010KT 10SM 20/10 A2995"), 38.0);
  EXPECT_EQ(w.sky, Sky::Clear);
  EXPECT_TRUE(w.layers.empty());
}

TEST(MetarCloudType, ThresholdsOfTheRule)
{
  using cloudlayer::metarCloudType;
  EXPECT_EQ(
    metarCloudType(CloudCover::Few, 16500.0, Convective::None, std::nullopt), CloudType::Cirrus);
  EXPECT_EQ(metarCloudType(CloudCover::Overcast, 16499.0, Convective::None, std::nullopt),
    CloudType::Altocumulus);
  EXPECT_EQ(metarCloudType(CloudCover::Broken, 6500.0, Convective::None, std::nullopt),
    CloudType::Altocumulus);
  EXPECT_EQ(metarCloudType(CloudCover::Broken, 6499.0, Convective::None, std::nullopt),
    CloudType::Stratocumulus);
  EXPECT_EQ(metarCloudType(CloudCover::Overcast, 500.0, Convective::None, std::nullopt),
    CloudType::Stratus);
  EXPECT_EQ(metarCloudType(CloudCover::Scattered, 3000.0, Convective::None, 2999.0),
    CloudType::CumulusHumilis);
  EXPECT_EQ(metarCloudType(CloudCover::Scattered, 3000.0, Convective::None, 3000.0),
    CloudType::CumulusMediocris);
  EXPECT_EQ(metarCloudType(CloudCover::Few, 3000.0, Convective::None, std::nullopt),
    CloudType::CumulusMediocris);
  // CB and TCU win over height.
  EXPECT_EQ(metarCloudType(CloudCover::Overcast, 20000.0, Convective::Cumulonimbus, std::nullopt),
    CloudType::Cumulonimbus);
  EXPECT_EQ(metarCloudType(CloudCover::Few, 8000.0, Convective::ToweringCumulus, std::nullopt),
    CloudType::CumulusCongestus);
  EXPECT_EQ(metarCloudType(CloudCover::VerticalVisibility, 100.0, Convective::None, std::nullopt),
    CloudType::Stratus);
}

TEST(MetarCloudType, HeightsThroughMetresHitTheThresholdsExactly)
{
  // 65 and 165 hundred feet are exactly at the thresholds after the trip through metres.
  const Weather w = weatherFromMetar(parseMetar("BKN065 BKN165"), std::nullopt);
  EXPECT_EQ(w.layers[0].type, CloudType::Altocumulus);
  EXPECT_EQ(w.layers[1].type, CloudType::Cirrus);
}

TEST(Metar, DewPointBaseRule)
{
  EXPECT_DOUBLE_EQ(*cloudlayer::cumulusBaseFromDewPointM(25.0, 17.0), 1000.0);
  EXPECT_DOUBLE_EQ(*cloudlayer::cumulusBaseFromDewPointM(-3.0, -3.0), 0.0);
  EXPECT_FALSE(cloudlayer::cumulusBaseFromDewPointM(5.0, 6.0).has_value());
}

TEST(Metar, CoverageIsTheOktaMidpoint)
{
  EXPECT_EQ(cloudlayer::coverageOf(CloudCover::Few), 1.5 / 8);
  EXPECT_EQ(cloudlayer::coverageOf(CloudCover::Scattered), 3.5 / 8);
  EXPECT_EQ(cloudlayer::coverageOf(CloudCover::Broken), 6.0 / 8);
  EXPECT_EQ(cloudlayer::coverageOf(CloudCover::Overcast), 1.0);
  EXPECT_EQ(cloudlayer::coverageOf(CloudCover::VerticalVisibility), 1.0);
}

struct Garbled
{
  const char* name;
  std::string report;
  const char* message;
};

void PrintTo(const Garbled& c, std::ostream* os)
{
  *os << c.name;
}

class MetarGarbled : public testing::TestWithParam<Garbled>
{
};

INSTANTIATE_TEST_SUITE_P(Metar,
  MetarGarbled,
  testing::Values(
    Garbled{ "badCloudHeight",
      "KJFK 141751Z 27010KT 10SM BKN0X0 18/12",
      "error: METAR: expected a cloud group: FEW, SCT, BKN or OVC, the base in hundreds of feet (3 "
      "digits or ///), optionally CB or TCU (e.g. BKN030, SCT025CB), found 'BKN0X0' (word 5, "
      "column 27)" },
    Garbled{ "empty",
      "  ",
      "error: METAR: expected a METAR report (e.g. 'KJFK 141751Z 27010KT 10SM FEW040 18/12 "
      "A3001'), found nothing" },
    Garbled{ "windDirection",
      "KJFK 141751Z 37010KT",
      "error: METAR: expected a wind direction in [0, 360] degrees, found '37010KT' (word 3, "
      "column 14)" },
    Garbled{ "twoWinds",
      "KJFK 141751Z 27010KT 27012KT",
      "error: METAR: expected one wind group, found '27012KT' (word 4, column 22)" },
    Garbled{ "nil",
      "KJFK 141751Z NIL",
      "error: METAR: expected a report (NIL: the report is missing), found 'NIL' (word 3, column "
      "14)" },
    Garbled{ "dewAboveTemperature",
      "KJFK 141751Z 18/22",
      "error: METAR: expected a dew point at or below the temperature, found '18/22' (word 3, "
      "column 14)" },
    Garbled{ "cloudAfterClear",
      "SKC BKN030",
      "error: METAR: expected no cloud group after SKC, found 'BKN030' (word 2, column 5)" },
    Garbled{ "unknownGroup",
      "KJFK 141751Z 27010KT 10SM FEW040 18/12 A3001 XYZ",
      "error: METAR: expected a METAR group (station, DDHHMMZ, wind, visibility, weather, clouds, "
      "TT/DD, Qhhhh, or RMK/NOSIG/BECMG/TEMPO), found 'XYZ' (word 8, column 46)" },
    Garbled{ "sectorWithoutWind",
      "KJFK 141751Z 210V280",
      "error: METAR: expected a variable wind sector dddVddd right after the wind group, found "
      "'210V280' (word 3, column 14)" },
    Garbled{ "vvWithClouds",
      "FEW040 VV002",
      "error: METAR: expected a vertical visibility VVhhh alone, without other cloud groups, found "
      "'VV002' (word 2, column 8)" },
    Garbled{ "controlByte",
      "KJFK \x01",
      "error: METAR: expected a METAR group (station, DDHHMMZ, wind, visibility, weather, clouds, "
      "TT/DD, Qhhhh, or RMK/NOSIG/BECMG/TEMPO), found '\\x01' (word 2, column 6)" },
    Garbled{ "badFraction",
      "3/5SM",
      "error: METAR: expected a visibility in statute miles (e.g. 10SM, 3/4SM, 1 1/2SM, M1/4SM, "
      "P6SM), found '3/5SM' (word 1, column 1)" },
    Garbled{ "badTemperature",
      "M05/M1",
      "error: METAR: expected a temperature and dew point group TT/DD in whole degrees C, M for "
      "minus (e.g. 18/12, M05/M10), found 'M05/M1' (word 1, column 1)" },
    Garbled{ "twoVisibilities",
      "9999 8000",
      "error: METAR: expected one prevailing visibility (a second one needs a direction, e.g. "
      "1500SW), found '8000' (word 2, column 6)" },
    Garbled{ "latin1",
      "LFPG CAVOK \xe9t\xe9",
      "error: METAR: expected a METAR group (station, DDHHMMZ, wind, visibility, weather, clouds, "
      "TT/DD, Qhhhh, or RMK/NOSIG/BECMG/TEMPO), found '\\xe9t\\xe9' (word 3, column 12)" }),
  [](const testing::TestParamInfo<Garbled>& param) { return std::string(param.param.name); });

TEST_P(MetarGarbled, ThrowsMetarSyntaxErrorWithTheExactMessage)
{
  try
  {
    parseMetar(GetParam().report);
    FAIL() << "no exception";
  }
  catch (const MetarSyntaxError& e)
  {
    EXPECT_EQ(std::string(e.what()), GetParam().message);
  }
}

TEST(Metar, SyntaxErrorCarriesTheToken)
{
  try
  {
    parseMetar("KJFK 141751Z 27010KT 10SM BKN0X0");
    FAIL() << "no exception";
  }
  catch (const MetarSyntaxError& e)
  {
    EXPECT_EQ(e.token(), "BKN0X0");
    EXPECT_EQ(e.word(), 5u);
    EXPECT_EQ(e.column(), 27u);
    EXPECT_EQ(e.foundText(), "'BKN0X0' (word 5, column 27)");
  }
}

} // namespace
