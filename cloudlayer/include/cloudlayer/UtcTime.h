#pragma once
// A UTC instant as a calendar date and time of day (CONTRACTS.md §1: `sim_demo sun --utc`), and
// its strict ISO 8601 parser `YYYY-MM-DDTHH:MM:SS[.fff]Z`. Inputs are passed in, never read from
// the clock, so that every run and every display channel sees the same sun.
#include <string>
#include <string_view>

namespace cloudlayer
{

/// Years accepted (inclusive). The ephemeris (ERFA's eraEpv00/eraMoon98) is fitted to 1900-2100
/// and degrades slowly outside; beyond these years ΔT itself is uncertain by minutes.
inline constexpr int UTC_YEAR_MIN = 1800;
inline constexpr int UTC_YEAR_MAX = 2200;

/// A UTC calendar date and time (proleptic Gregorian calendar).
struct UtcTime
{
  int year = 2000;   ///< in [UTC_YEAR_MIN, UTC_YEAR_MAX]
  int month = 1;     ///< in [1, 12]
  int day = 1;       ///< in [1, days in the month]
  int hour = 0;      ///< in [0, 23]
  int minute = 0;    ///< in [0, 59]
  double second = 0; ///< in [0, 60); [60, 61) only at 23:59 on a day that ends in a leap second

  /// Seconds since the start of the UTC day, in [0, 86401).
  double secondsOfDay() const { return hour * 3600.0 + minute * 60.0 + second; }
};

/// Parses exactly `YYYY-MM-DDTHH:MM:SS[.f...]Z` (1 to 9 fraction digits, upper-case `T` and `Z`,
/// no other offset, no spaces). Throws cloudlayer::InputError with the message
/// `CONTEXT: expected ..., found 'TEXT'` (plus the reason: "month 13 is not in [1, 12]") on
/// anything else: a missing `Z`, month 13, Feb 30, 25:00, a year outside
/// [UTC_YEAR_MIN, UTC_YEAR_MAX], second 60 where no leap second was inserted, garbage.
UtcTime parseUtcTime(std::string_view text, std::string_view context = "UTC time");

/// Throws cloudlayer::InputError (prefixed with `context`) unless every field of `time` is in its
/// documented range (NaN fails). parseUtcTime applies it; the ephemeris applies it to times built
/// in code.
void checkUtcTime(const UtcTime& time, std::string_view context = "UTC time");

/// `YYYY-MM-DDTHH:MM:SS.sssZ` (milliseconds, rounded down so that 59.9996 stays in its minute).
std::string formatUtcTime(const UtcTime& time);

/// `time` plus `seconds` (finite, any sign) of UTC clock time, the date rolled over months and
/// years: for stepping a scene's time of day (`sim_demo view`'s [ and ]). Days count 86,400 s:
/// a leap second on the way is not counted (an error of at most one second a leap second), and
/// a time inside one (23:59:60.x) rolls into the next day. Throws InputError (prefixed with
/// `context`) for a non-finite step or a result outside [UTC_YEAR_MIN, UTC_YEAR_MAX].
UtcTime addUtcSeconds(const UtcTime& time, double seconds, std::string_view context = "UTC time");

/// Days in a month of the proleptic Gregorian calendar (month in [1, 12]).
int daysInMonth(int year, int month);

/// True when UTC day `year-month-day` ends with a positive leap second (23:59:60), from ERFA's
/// leap-second table (eraDat). Always false before 1972.
bool endsWithLeapSecond(int year, int month, int day);

} // namespace cloudlayer
