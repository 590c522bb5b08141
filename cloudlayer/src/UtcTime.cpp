#include "cloudlayer/UtcTime.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>

#include <erfa.h>

#include "cloudlayer/Errors.h"

namespace cloudlayer
{

namespace
{
constexpr std::string_view EXPECTED_FORMAT =
  "an ISO 8601 UTC time YYYY-MM-DDTHH:MM:SS[.fff]Z";

std::string rangeProblem(std::string_view field, long long value, long long min, long long max)
{
  return std::string(field) + " " + std::to_string(value) + " is not in [" +
    std::to_string(min) + ", " + std::to_string(max) + "]";
}

// What is wrong with a time's fields, or nothing when it is valid.
std::optional<std::string> utcTimeProblem(const UtcTime& t)
{
  if (t.year < UTC_YEAR_MIN || t.year > UTC_YEAR_MAX)
  {
    return rangeProblem("year", t.year, UTC_YEAR_MIN, UTC_YEAR_MAX);
  }
  if (t.month < 1 || t.month > 12)
  {
    return rangeProblem("month", t.month, 1, 12);
  }
  if (const int days = daysInMonth(t.year, t.month); t.day < 1 || t.day > days)
  {
    char month[16];
    std::snprintf(month, sizeof month, "%04d-%02d", t.year, t.month);
    return rangeProblem("day", t.day, 1, days) + " for " + month;
  }
  if (t.hour < 0 || t.hour > 23)
  {
    return rangeProblem("hour", t.hour, 0, 23);
  }
  if (t.minute < 0 || t.minute > 59)
  {
    return rangeProblem("minute", t.minute, 0, 59);
  }
  if (!(t.second >= 0.0 && t.second < 61.0))
  {
    char second[32];
    std::snprintf(second, sizeof second, "%g", t.second);
    return std::string("second ") + second + " is not in [0, 60)";
  }
  if (t.second >= 60.0 &&
    !(t.hour == 23 && t.minute == 59 && endsWithLeapSecond(t.year, t.month, t.day)))
  {
    return std::string("second 60 exists only at 23:59:60 on a day that ends in a leap second");
  }
  return std::nullopt;
}

// Parses `count` decimal digits at text[pos], or nothing if any is not a digit.
std::optional<int> digits(std::string_view text, std::size_t pos, std::size_t count)
{
  if (pos + count > text.size())
  {
    return std::nullopt;
  }
  int value = 0;
  for (std::size_t i = pos; i < pos + count; ++i)
  {
    if (text[i] < '0' || text[i] > '9')
    {
      return std::nullopt;
    }
    value = value * 10 + (text[i] - '0');
  }
  return value;
}

std::string quoted(std::string_view text)
{
  constexpr std::size_t MAX_SHOWN = 64;
  if (text.size() > MAX_SHOWN)
  {
    return "'" + std::string(text.substr(0, MAX_SHOWN)) + "...'";
  }
  return "'" + std::string(text) + "'";
}

[[noreturn]] void throwFormat(std::string_view context, std::string_view text, std::string_view why)
{
  std::string message = std::string(context) + ": expected " + std::string(EXPECTED_FORMAT) +
    ", found " + (text.empty() ? std::string("nothing") : quoted(text));
  if (!why.empty())
  {
    message += " (" + std::string(why) + ")";
  }
  throw InputError(message);
}
} // namespace

int daysInMonth(int year, int month)
{
  static constexpr int DAYS[12] = { 31, 28, 31, 30, 31, 30, 31, 31, 30, 31, 30, 31 };
  if (month < 1 || month > 12)
  {
    return 0;
  }
  const bool leap = (year % 4 == 0 && year % 100 != 0) || year % 400 == 0;
  return DAYS[month - 1] + (month == 2 && leap ? 1 : 0);
}

bool endsWithLeapSecond(int year, int month, int day)
{
  if (year < 1972 || month < 1 || month > 12 || day < 1 || day > daysInMonth(year, month))
  {
    return false;
  }
  int nextYear = year;
  int nextMonth = month;
  int nextDay = day + 1;
  if (nextDay > daysInMonth(year, month))
  {
    nextDay = 1;
    if (++nextMonth > 12)
    {
      nextMonth = 1;
      ++nextYear;
    }
  }
  double before = 0.0;
  double after = 0.0;
  // Status 0 only: a "dubious year" past the table's end has no announced leap seconds.
  if (eraDat(year, month, day, 0.0, &before) != 0 ||
    eraDat(nextYear, nextMonth, nextDay, 0.0, &after) != 0)
  {
    return false;
  }
  return after - before > 0.5;
}

void checkUtcTime(const UtcTime& time, std::string_view context)
{
  if (const auto problem = utcTimeProblem(time))
  {
    throw InputError(std::string(context) + ": expected a valid UTC date and time, found " +
      formatUtcTime(time) + " (" + *problem + ")");
  }
}

UtcTime parseUtcTime(std::string_view text, std::string_view context)
{
  // Fixed layout: YYYY-MM-DDTHH:MM:SS, then an optional fraction, then Z.
  constexpr std::size_t FIXED = 19;
  if (text.size() < FIXED)
  {
    throwFormat(context, text, text.empty() ? "" : "too short");
  }
  const auto year = digits(text, 0, 4);
  const auto month = digits(text, 5, 2);
  const auto day = digits(text, 8, 2);
  const auto hour = digits(text, 11, 2);
  const auto minute = digits(text, 14, 2);
  const auto second = digits(text, 17, 2);
  if (!year || !month || !day || !hour || !minute || !second || text[4] != '-' ||
    text[7] != '-' || text[10] != 'T' || text[13] != ':' || text[16] != ':')
  {
    throwFormat(context, text, "");
  }
  std::size_t pos = FIXED;
  double fraction = 0.0;
  if (pos < text.size() && text[pos] == '.')
  {
    double scale = 0.1;
    std::size_t count = 0;
    for (++pos; pos < text.size() && text[pos] >= '0' && text[pos] <= '9'; ++pos, ++count)
    {
      fraction += (text[pos] - '0') * scale;
      scale *= 0.1;
    }
    if (count == 0 || count > 9)
    {
      throwFormat(context, text, "1 to 9 digits after the decimal point");
    }
  }
  if (pos + 1 != text.size() || text[pos] != 'Z')
  {
    const bool noZ = text.back() != 'Z';
    throwFormat(context, text, noZ ? "the time must end in Z: UTC only, no offset" : "");
  }
  UtcTime t;
  t.year = *year;
  t.month = *month;
  t.day = *day;
  t.hour = *hour;
  t.minute = *minute;
  // Keep the sum below the next integer: 59.999999999 must not round up to 60.
  t.second = std::min(*second + fraction, std::nextafter(*second + 1.0, 0.0));
  if (const auto problem = utcTimeProblem(t))
  {
    throwFormat(context, text, *problem);
  }
  return t;
}

std::string formatUtcTime(const UtcTime& t)
{
  const double ms = std::isfinite(t.second) ? std::floor(t.second * 1000.0) : 0.0;
  const long long total = static_cast<long long>(ms);
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%04d-%02d-%02dT%02d:%02d:%02lld.%03lldZ", t.year, t.month,
    t.day, t.hour, t.minute, total / 1000, total % 1000);
  return buffer;
}

namespace
{
// Days from 1970-01-01 to year-month-day of the proleptic Gregorian calendar, and back, by
// counting 400-year eras of 146,097 days from 0000-03-01 (a year starting in March puts the leap
// day at its end).
long long daysFromCivil(long long y, int m, int d)
{
  y -= m <= 2 ? 1 : 0;
  const long long era = (y >= 0 ? y : y - 399) / 400;
  const long long yearOfEra = y - era * 400;
  const long long dayOfYear = (153 * (m + (m > 2 ? -3 : 9)) + 2) / 5 + d - 1;
  const long long dayOfEra = yearOfEra * 365 + yearOfEra / 4 - yearOfEra / 100 + dayOfYear;
  return era * 146097 + dayOfEra - 719468;
}

void civilFromDays(long long z, long long& y, int& m, int& d)
{
  z += 719468;
  const long long era = (z >= 0 ? z : z - 146096) / 146097;
  const long long dayOfEra = z - era * 146097;
  const long long yearOfEra =
    (dayOfEra - dayOfEra / 1460 + dayOfEra / 36524 - dayOfEra / 146096) / 365;
  const long long dayOfYear = dayOfEra - (365 * yearOfEra + yearOfEra / 4 - yearOfEra / 100);
  const long long mp = (5 * dayOfYear + 2) / 153;
  d = static_cast<int>(dayOfYear - (153 * mp + 2) / 5 + 1);
  m = static_cast<int>(mp < 10 ? mp + 3 : mp - 9);
  y = yearOfEra + era * 400 + (m <= 2 ? 1 : 0);
}
} // namespace

UtcTime addUtcSeconds(const UtcTime& time, double seconds, std::string_view context)
{
  checkUtcTime(time, context);
  // 1e12 s is 30,000 years: far outside the year range, and small enough for exact days.
  if (!std::isfinite(seconds) || std::abs(seconds) > 1e12)
  {
    throw InputError(std::string(context) + ": expected a finite step of seconds, found " +
      std::to_string(seconds));
  }
  const double total = time.secondsOfDay() + seconds;
  const double dayShift = std::floor(total / 86400.0);
  double inDay = total - dayShift * 86400.0;
  if (!(inDay < 86400.0))
  {
    inDay = std::nextafter(86400.0, 0.0);
  }
  long long year = 0;
  int month = 1;
  int day = 1;
  civilFromDays(daysFromCivil(time.year, time.month, time.day) + static_cast<long long>(dayShift),
    year, month, day);
  if (year < UTC_YEAR_MIN || year > UTC_YEAR_MAX)
  {
    throw InputError(std::string(context) + ": expected a time in the years [" +
      std::to_string(UTC_YEAR_MIN) + ", " + std::to_string(UTC_YEAR_MAX) + "], found year " +
      std::to_string(year));
  }
  UtcTime out;
  out.year = static_cast<int>(year);
  out.month = month;
  out.day = day;
  out.hour = std::min(23, static_cast<int>(inDay / 3600.0));
  out.minute = std::min(59, static_cast<int>((inDay - out.hour * 3600.0) / 60.0));
  out.second = inDay - out.hour * 3600.0 - out.minute * 60.0;
  if (out.second >= 60.0)
  {
    out.second = std::nextafter(60.0, 0.0);
  }
  return out;
}

} // namespace cloudlayer
