#include <cmath>
#include <limits>
#include <string>

#include <gtest/gtest.h>

#include "cloudlayer/Errors.h"
#include "cloudlayer/UtcTime.h"

using cloudlayer::InputError;
using cloudlayer::parseUtcTime;
using cloudlayer::UtcTime;

namespace
{
// The message of the InputError that parsing `text` throws, or "" if it parses.
std::string parseError(const std::string& text)
{
  try
  {
    parseUtcTime(text, "ctx");
  }
  catch (const InputError& e)
  {
    return e.what();
  }
  return "";
}
} // namespace

TEST(UtcTime, ParsesTheContractFormat)
{
  const UtcTime t = parseUtcTime("2003-10-17T19:30:30Z");
  EXPECT_EQ(t.year, 2003);
  EXPECT_EQ(t.month, 10);
  EXPECT_EQ(t.day, 17);
  EXPECT_EQ(t.hour, 19);
  EXPECT_EQ(t.minute, 30);
  EXPECT_EQ(t.second, 30.0);
  EXPECT_EQ(t.secondsOfDay(), 19 * 3600.0 + 30 * 60.0 + 30.0);
}

TEST(UtcTime, ParsesFractionsOfOneToNineDigits)
{
  EXPECT_NEAR(parseUtcTime("2024-01-01T00:00:00.5Z").second, 0.5, 1e-12);
  EXPECT_NEAR(parseUtcTime("2024-01-01T00:00:12.250Z").second, 12.25, 1e-12);
  EXPECT_NEAR(parseUtcTime("2024-01-01T00:00:59.123456789Z").second, 59.123456789, 1e-9);
  // Never rounds up into the next minute.
  EXPECT_LT(parseUtcTime("2024-01-01T00:00:59.999999999Z").second, 60.0);
}

TEST(UtcTime, CalendarEdges)
{
  EXPECT_EQ(parseUtcTime("2024-02-29T00:00:00Z").day, 29); // leap year
  EXPECT_EQ(parseUtcTime("2000-02-29T23:59:59Z").day, 29); // divisible by 400
  EXPECT_EQ(parseUtcTime("1800-01-01T00:00:00Z").year, 1800);
  EXPECT_EQ(parseUtcTime("2200-12-31T23:59:59.999Z").year, 2200);
  EXPECT_EQ(cloudlayer::daysInMonth(1900, 2), 28); // divisible by 100, not 400
  EXPECT_EQ(cloudlayer::daysInMonth(2023, 4), 30);
  EXPECT_EQ(cloudlayer::daysInMonth(2023, 13), 0);
}

TEST(UtcTime, LeapSecondOnlyWhereOneWasInserted)
{
  EXPECT_TRUE(cloudlayer::endsWithLeapSecond(2016, 12, 31));
  EXPECT_TRUE(cloudlayer::endsWithLeapSecond(1972, 6, 30));
  EXPECT_FALSE(cloudlayer::endsWithLeapSecond(2017, 12, 31));
  EXPECT_FALSE(cloudlayer::endsWithLeapSecond(1965, 12, 31)); // before 1972: none
  EXPECT_NEAR(parseUtcTime("2016-12-31T23:59:60.5Z").second, 60.5, 1e-12);
  EXPECT_NE(parseError("2017-12-31T23:59:60Z").find("leap second"), std::string::npos);
  EXPECT_NE(parseError("2016-12-31T23:58:60Z").find("leap second"), std::string::npos);
}

TEST(UtcTime, RejectsEverythingElseSayingWhatWasExpected)
{
  const char* bad[] = {
    "",                           // nothing
    "2024-01-01T00:00:00",        // missing Z
    "2024-01-01T00:00:00+00:00",  // offset instead of Z
    "2024-01-01T00:00:00z",       // lower-case z
    "2024-01-01t00:00:00Z",       // lower-case t
    "2024-01-01 00:00:00Z",       // space instead of T
    "2024-1-01T00:00:00Z",        // one-digit month
    "24-01-01T00:00:00Z",         // two-digit year
    "+2024-01-01T00:00:00Z",      // sign
    "2024-01-01T00:00Z",          // no seconds
    "2024-01-01T00:00:00.Z",      // no fraction digits
    "2024-01-01T00:00:00.1234567890Z", // ten fraction digits
    "2024-01-01T00:00:00ZZ",      // trailing garbage
    " 2024-01-01T00:00:00Z",      // leading space
    "2024-01-01T00:00:00Z ",      // trailing space
    "20240101T000000Z",           // ISO basic format
    "now",                        // garbage
    "2024-13-01T00:00:00Z",       // month 13
    "2024-00-01T00:00:00Z",       // month 0
    "2023-02-29T00:00:00Z",       // not a leap year
    "2024-02-30T00:00:00Z",       // Feb 30
    "2024-04-31T00:00:00Z",       // April 31
    "2024-01-00T00:00:00Z",       // day 0
    "2024-01-01T25:00:00Z",       // 25:00
    "2024-01-01T24:00:00Z",       // 24:00 (ISO's end of day: not accepted)
    "2024-01-01T00:60:00Z",       // minute 60
    "2024-01-01T00:00:61Z",       // second 61
    "1799-12-31T23:59:59Z",       // before 1800
    "2201-01-01T00:00:00Z",       // after 2200
  };
  for (const char* text : bad)
  {
    const std::string message = parseError(text);
    EXPECT_EQ(message.rfind("error: ctx: expected ", 0), 0u) << "'" << text << "' -> " << message;
    EXPECT_EQ(message.find('\n'), std::string::npos) << message;
  }
}

TEST(UtcTime, MessagesNameTheProblem)
{
  EXPECT_EQ(parseError("2024-13-01T00:00:00Z"),
    "error: ctx: expected an ISO 8601 UTC time YYYY-MM-DDTHH:MM:SS[.fff]Z, found "
    "'2024-13-01T00:00:00Z' (month 13 is not in [1, 12])");
  EXPECT_NE(parseError("2024-02-30T00:00:00Z").find("day 30 is not in [1, 29] for 2024-02"),
    std::string::npos);
  EXPECT_NE(parseError("2024-01-01T25:00:00Z").find("hour 25 is not in [0, 23]"),
    std::string::npos);
  EXPECT_NE(parseError("1700-01-01T00:00:00Z").find("year 1700 is not in [1800, 2200]"),
    std::string::npos);
  EXPECT_NE(parseError("2024-01-01T00:00:00").find("must end in Z"), std::string::npos);
  // Control bytes are escaped, never echoed raw.
  EXPECT_NE(parseError("2024\x01").find("\\x01"), std::string::npos);
}

TEST(UtcTime, CheckRejectsFieldsBuiltInCode)
{
  UtcTime t;
  EXPECT_NO_THROW(cloudlayer::checkUtcTime(t));
  t.second = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(cloudlayer::checkUtcTime(t), InputError);
  t.second = -0.5;
  EXPECT_THROW(cloudlayer::checkUtcTime(t), InputError);
  t = UtcTime{};
  t.month = 2;
  t.day = 30;
  EXPECT_THROW(cloudlayer::checkUtcTime(t), InputError);
}

TEST(UtcTime, FormatsMilliseconds)
{
  EXPECT_EQ(cloudlayer::formatUtcTime(parseUtcTime("2024-03-05T06:07:08.9996Z")),
    "2024-03-05T06:07:08.999Z");
  EXPECT_EQ(cloudlayer::formatUtcTime(parseUtcTime("1800-01-01T00:00:00Z")),
    "1800-01-01T00:00:00.000Z");
}

// addUtcSeconds: the time of day stepped by `sim_demo view`'s [ and ], rolled over days, months,
// leap years and years; exact for whole seconds (doubles hold them exactly).
namespace
{
TEST(UtcTimeAdd, RollsOverDaysMonthsAndYears)
{
  struct Case
  {
    const char* from;
    double seconds;
    const char* to;
  };
  const Case cases[] = {
    { "2024-06-20T12:00:00Z", 1800.0, "2024-06-20T12:30:00.000Z" },
    { "2024-06-20T23:45:00Z", 1800.0, "2024-06-21T00:15:00.000Z" },
    { "2024-06-20T00:15:00Z", -1800.0, "2024-06-19T23:45:00.000Z" },
    { "2024-02-28T23:30:00Z", 3600.0, "2024-02-29T00:30:00.000Z" }, // leap year
    { "2023-02-28T23:30:00Z", 3600.0, "2023-03-01T00:30:00.000Z" },
    { "2024-03-01T00:10:00Z", -1200.0, "2024-02-29T23:50:00.000Z" },
    { "2100-02-28T23:00:00Z", 7200.0, "2100-03-01T01:00:00.000Z" }, // 2100 is not a leap year
    { "2000-02-28T23:00:00Z", 7200.0, "2000-02-29T01:00:00.000Z" }, // 2000 is
    { "2024-12-31T23:00:00Z", 10800.0, "2025-01-01T02:00:00.000Z" },
    { "2025-01-01T01:00:00Z", -10800.0, "2024-12-31T22:00:00.000Z" },
    { "2024-06-20T12:00:00.250Z", 0.5, "2024-06-20T12:00:00.750Z" },
    { "2024-06-20T12:00:00Z", 86400.0 * 366, "2025-06-21T12:00:00.000Z" },
    { "1970-01-01T00:00:00Z", -1.0, "1969-12-31T23:59:59.000Z" },
  };
  for (const Case& c : cases)
  {
    const auto t = cloudlayer::addUtcSeconds(cloudlayer::parseUtcTime(c.from), c.seconds);
    EXPECT_EQ(cloudlayer::formatUtcTime(t), c.to) << c.from << " + " << c.seconds;
    EXPECT_NO_THROW(cloudlayer::checkUtcTime(t));
  }
}

TEST(UtcTimeAdd, StepsBackAndForthReturnExactly)
{
  const auto start = cloudlayer::parseUtcTime("2024-03-31T22:17:09.5Z");
  auto t = start;
  for (int i = 0; i < 100; ++i)
  {
    t = cloudlayer::addUtcSeconds(t, 1800.0);
  }
  for (int i = 0; i < 100; ++i)
  {
    t = cloudlayer::addUtcSeconds(t, -1800.0);
  }
  EXPECT_EQ(cloudlayer::formatUtcTime(t), cloudlayer::formatUtcTime(start));
  EXPECT_EQ(t.second, start.second);
}

TEST(UtcTimeAdd, RejectsStepsOutOfRange)
{
  const auto t = cloudlayer::parseUtcTime("2200-12-31T23:00:00Z");
  EXPECT_THROW(cloudlayer::addUtcSeconds(t, 7200.0), cloudlayer::InputError);
  EXPECT_THROW(cloudlayer::addUtcSeconds(t, NAN), cloudlayer::InputError);
  EXPECT_THROW(cloudlayer::addUtcSeconds(t, INFINITY), cloudlayer::InputError);
}
} // namespace
