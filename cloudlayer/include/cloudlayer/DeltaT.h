#pragma once
// ΔT = TT - UT1, the offset between the uniform time scale of the ephemeris (Terrestrial Time)
// and the Earth's rotation (UT1), for the sun and moon ephemeris when the caller gives none.
//
// Within ERFA's leap-second table (UTC from 1960-01-01 to the table's last valid year, 2026 for
// ERFA 2.0.0), TT is known exactly from UTC: TT = UTC + (TAI - UTC) + 32.184 s, so
// ΔT = 32.184 + (TAI - UTC) - (UT1 - UTC). Outside it, the polynomials of Espenak & Meeus (2006),
// "Five Millennium Canon of Solar Eclipses", NASA/TP-2006-214141, section 2.6 (also
// eclipse.gsfc.nasa.gov/SEcat5/deltatpoly.html). The switch in 2027 is a step of about 7 s:
// 0.0001 degrees of the sun's path, 4 arcseconds of the moon's.
#include <optional>

#include "cloudlayer/UtcTime.h"

namespace cloudlayer
{

/// ΔT (seconds) from the Espenak & Meeus (2006) polynomials at decimal year `year`
/// (the year plus (month - 0.5) / 12, as they define it). Valid for years in [1800, 2201);
/// NaN outside.
double espenakMeeusDeltaTS(double year);

/// TAI - UTC (seconds) at `utc` from ERFA's leap-second table (eraDat), including the drifting
/// UTC of 1960-1971; nothing before 1960 or past the table's last valid year.
std::optional<double> taiMinusUtcS(const UtcTime& utc);

/// The default ΔT (seconds) at `utc` for a given UT1 - UTC (`dut1S`, seconds): from the
/// leap-second table where it holds (see the file comment), else espenakMeeusDeltaTS.
/// `utc` must pass checkUtcTime.
double defaultDeltaTS(const UtcTime& utc, double dut1S);

} // namespace cloudlayer
