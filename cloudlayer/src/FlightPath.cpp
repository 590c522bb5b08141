#include "cloudlayer/FlightPath.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <utility>

#include <GeographicLib/Geodesic.hpp>
#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>

#include "cloudlayer/Errors.h"

namespace cloudlayer
{

namespace
{
constexpr double DEG = std::numbers::pi / 180.0;

std::string number(double value)
{
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.10g", value);
  return buffer;
}

// The heading jump `angleDeg` reduced to (-180, 180].
double wrapTurnDeg(double angleDeg)
{
  const double r = std::remainder(angleDeg, 360.0);
  return r == -180.0 ? 180.0 : r;
}

double wrapHeadingDeg(double headingDeg)
{
  const double r = std::fmod(headingDeg, 360.0);
  const double w = r < 0.0 ? r + 360.0 : r;
  return w >= 360.0 ? 0.0 : w;
}

// Monotone cubic Hermite tangents (Fritsch-Butland weighted harmonic mean); the end tangents are
// the end intervals' secant slopes. With slopes in [0, 3] times the secant on every interval the
// Hermite stays monotone (Fritsch & Carlson 1980), so it never leaves [y_k, y_k+1].
std::vector<double> monotoneTangents(const std::vector<double>& t, const std::vector<double>& y)
{
  const std::size_t n = t.size();
  std::vector<double> slope(n - 1);
  for (std::size_t k = 0; k + 1 < n; ++k)
  {
    slope[k] = (y[k + 1] - y[k]) / (t[k + 1] - t[k]);
  }
  std::vector<double> m(n);
  m.front() = slope.front();
  m.back() = slope.back();
  for (std::size_t k = 1; k + 1 < n; ++k)
  {
    const double d0 = slope[k - 1];
    const double d1 = slope[k];
    if (!(d0 * d1 > 0.0))
    {
      m[k] = 0.0; // a local extremum (or a flat side): no overshoot
      continue;
    }
    const double h0 = t[k] - t[k - 1];
    const double h1 = t[k + 1] - t[k];
    const double w1 = 2.0 * h1 + h0;
    const double w2 = h1 + 2.0 * h0;
    m[k] = (w1 + w2) / (w1 / d0 + w2 / d1);
  }
  return m;
}

// Cubic Hermite on [t0, t1] and its time derivative.
double
hermite(double t, double t0, double t1, double y0, double y1, double m0, double m1, double* rate)
{
  const double h = t1 - t0;
  const double u = std::clamp((t - t0) / h, 0.0, 1.0);
  const double u2 = u * u;
  const double u3 = u2 * u;
  const double value = (2.0 * u3 - 3.0 * u2 + 1.0) * y0 + (u3 - 2.0 * u2 + u) * h * m0 +
                       (-2.0 * u3 + 3.0 * u2) * y1 + (u3 - u2) * h * m1;
  if (rate != nullptr)
  {
    *rate = ((6.0 * u2 - 6.0 * u) * y0 + (3.0 * u2 - 4.0 * u + 1.0) * h * m0 +
              (-6.0 * u2 + 6.0 * u) * y1 + (3.0 * u2 - 2.0 * u) * h * m1) /
            h;
  }
  return value;
}

// Body axes (x forward, y right, z down) as columns, in ENU, from heading, pitch, roll (radians).
glm::dmat3 bodyToEnu(double heading, double pitch, double roll)
{
  const glm::dvec3 forward(
    std::sin(heading) * std::cos(pitch), std::cos(heading) * std::cos(pitch), std::sin(pitch));
  const glm::dvec3 right0(std::cos(heading), -std::sin(heading), 0.0);
  const glm::dvec3 up0 = glm::cross(right0, forward);
  const glm::dvec3 right = right0 * std::cos(roll) - up0 * std::sin(roll);
  const glm::dvec3 up = up0 * std::cos(roll) + right0 * std::sin(roll);
  return glm::dmat3(forward, right, -up);
}

// Body axes in ENU from a forward direction and an up direction across it (both unit).
glm::dmat3 bodyFromForwardUp(const glm::dvec3& forward, const glm::dvec3& up)
{
  return glm::dmat3(forward, glm::cross(forward, up), -up);
}

bool sameAttitude(const WaypointAttitude& a, const WaypointAttitude& b)
{
  if (a.mode != b.mode)
  {
    return false;
  }
  switch (a.mode)
  {
    case AttitudeMode::AlongPath:
      return true;
    case AttitudeMode::Explicit:
      return a.headingDeg == b.headingDeg && a.pitchDeg == b.pitchDeg && a.rollDeg == b.rollDeg;
    case AttitudeMode::LookAt:
      return a.target.latitudeDeg == b.target.latitudeDeg &&
             a.target.longitudeDeg == b.target.longitudeDeg && a.target.heightM == b.target.heightM;
  }
  return false;
}

// Checks written so that NaN fails.
bool inRange(double v, double lo, double hi)
{
  return v >= lo && v <= hi;
}

std::optional<WaypointProblem> positionProblem(std::size_t index,
  const std::string& prefix,
  double latitudeDeg,
  double longitudeDeg,
  double heightM)
{
  if (!inRange(latitudeDeg, -90.0, 90.0))
  {
    return WaypointProblem{
      index, prefix + "lat_deg", "degrees in [-90, 90]", number(latitudeDeg)
    };
  }
  if (!std::isfinite(longitudeDeg))
  {
    return WaypointProblem{
      index, prefix + "lon_deg", "a finite number of degrees", number(longitudeDeg)
    };
  }
  if (!inRange(heightM, GEODETIC_MIN_HEIGHT_M, GEODETIC_MAX_HEIGHT_M))
  {
    return WaypointProblem{ index,
      prefix + "alt_msl_m",
      "metres in [" + number(GEODETIC_MIN_HEIGHT_M) + ", " + number(GEODETIC_MAX_HEIGHT_M) + "]",
      number(heightM) };
  }
  return std::nullopt;
}
} // namespace

std::string WaypointProblem::message() const
{
  std::string out = "flight path: ";
  if (key.empty())
  {
    out += "waypoints: ";
  }
  else
  {
    out += "waypoint " + std::to_string(index) + ": " + key + ": ";
  }
  return out + "expected " + expected + ", found " + found;
}

std::optional<WaypointProblem> findWaypointProblem(const std::vector<Waypoint>& waypoints)
{
  if (waypoints.size() < 2)
  {
    return WaypointProblem{ 0, "", "at least 2 waypoints", std::to_string(waypoints.size()) };
  }
  for (std::size_t i = 0; i < waypoints.size(); ++i)
  {
    const Waypoint& w = waypoints[i];
    if (!std::isfinite(w.timeS))
    {
      return WaypointProblem{ i, "time_s", "a finite number of seconds", number(w.timeS) };
    }
    if (i > 0 && !(w.timeS > waypoints[i - 1].timeS))
    {
      return WaypointProblem{ i,
        "time_s",
        "a time after waypoint " + std::to_string(i - 1) + "'s (" + number(waypoints[i - 1].timeS) +
          " s)",
        number(w.timeS) };
    }
    if (auto p = positionProblem(i, "", w.latitudeDeg, w.longitudeDeg, w.altitudeMslM))
    {
      return p;
    }
    const WaypointAttitude& a = w.attitude;
    switch (a.mode)
    {
      case AttitudeMode::AlongPath:
        break;
      case AttitudeMode::Explicit:
        if (!std::isfinite(a.headingDeg))
        {
          return WaypointProblem{
            i, "heading_deg", "a finite number of degrees", number(a.headingDeg)
          };
        }
        if (!inRange(a.pitchDeg, -90.0, 90.0))
        {
          return WaypointProblem{ i, "pitch_deg", "degrees in [-90, 90]", number(a.pitchDeg) };
        }
        if (!inRange(a.rollDeg, -180.0, 180.0))
        {
          return WaypointProblem{ i, "roll_deg", "degrees in [-180, 180]", number(a.rollDeg) };
        }
        break;
      case AttitudeMode::LookAt:
      {
        if (auto p = positionProblem(
              i, "look_at.", a.target.latitudeDeg, a.target.longitudeDeg, a.target.heightM))
        {
          return p;
        }
        const double d = glm::distance(geodeticToEcef(a.target),
          geodeticToEcef({ w.latitudeDeg, w.longitudeDeg, w.altitudeMslM }));
        if (!(d >= PATH_MIN_LOOK_AT_DISTANCE_M))
        {
          return WaypointProblem{ i,
            "look_at",
            "a target at least " + number(PATH_MIN_LOOK_AT_DISTANCE_M) + " m from the waypoint",
            number(d) + " m" };
        }
        break;
      }
    }
  }
  return std::nullopt;
}

FlightPath::FlightPath(std::vector<Waypoint> waypoints)
  : mWaypoints(std::move(waypoints))
{
  if (const auto problem = findWaypointProblem(mWaypoints))
  {
    throw InputError(problem->message());
  }
  const GeographicLib::Geodesic& geodesic = GeographicLib::Geodesic::WGS84();
  const std::size_t n = mWaypoints.size();
  std::vector<double> times(n);
  std::vector<double> altitudes(n);
  std::vector<double> arrivalAzimuthDeg(n - 1);
  mCumulativeM.assign(n, 0.0);
  for (std::size_t i = 0; i < n; ++i)
  {
    times[i] = mWaypoints[i].timeS;
    altitudes[i] = mWaypoints[i].altitudeMslM;
  }
  for (std::size_t k = 0; k + 1 < n; ++k)
  {
    const Waypoint& a = mWaypoints[k];
    const Waypoint& b = mWaypoints[k + 1];
    Leg leg;
    double azi2 = 0.0;
    geodesic.Inverse(a.latitudeDeg,
      a.longitudeDeg,
      b.latitudeDeg,
      b.longitudeDeg,
      leg.lengthM,
      leg.startAzimuthDeg,
      azi2);
    arrivalAzimuthDeg[k] = azi2;
    mLegs.push_back(leg);
    mCumulativeM[k + 1] = mCumulativeM[k] + leg.lengthM;
  }
  mDistanceSlope = monotoneTangents(times, mCumulativeM);
  mAltitudeSlope = monotoneTangents(times, altitudes);

  for (std::size_t i = 1; i + 1 < n; ++i)
  {
    const double angle = wrapTurnDeg(mLegs[i].startAzimuthDeg - arrivalAzimuthDeg[i - 1]);
    if (angle == 0.0)
    {
      continue;
    }
    const double window = std::min({ std::abs(angle) / PATH_TURN_RATE_DEG_PER_S,
      times[i] - times[i - 1],
      times[i + 1] - times[i] });
    mTurns.push_back({ times[i], angle, window });
  }
}

double FlightPath::legLengthM(std::size_t leg) const
{
  return mLegs.at(leg).lengthM;
}

double FlightPath::clampTime(double timeS) const
{
  return std::clamp(timeS, startTimeS(), endTimeS());
}

std::size_t FlightPath::legAt(double timeS) const
{
  // The leg k with t_k <= t < t_k+1; the last time belongs to the last leg.
  const auto it = std::upper_bound(mWaypoints.begin(),
    mWaypoints.end(),
    timeS,
    [](double t, const Waypoint& w) { return t < w.timeS; });
  const std::size_t after = static_cast<std::size_t>(it - mWaypoints.begin());
  return std::min(after == 0 ? 0 : after - 1, mLegs.size() - 1);
}

double FlightPath::distanceAt(double timeS, std::size_t leg, double* rate) const
{
  return hermite(timeS,
    mWaypoints[leg].timeS,
    mWaypoints[leg + 1].timeS,
    mCumulativeM[leg],
    mCumulativeM[leg + 1],
    mDistanceSlope[leg],
    mDistanceSlope[leg + 1],
    rate);
}

double FlightPath::altitudeAt(double timeS, std::size_t leg, double* rate) const
{
  return hermite(timeS,
    mWaypoints[leg].timeS,
    mWaypoints[leg + 1].timeS,
    mWaypoints[leg].altitudeMslM,
    mWaypoints[leg + 1].altitudeMslM,
    mAltitudeSlope[leg],
    mAltitudeSlope[leg + 1],
    rate);
}

double FlightPath::distanceAtM(double timeS) const
{
  const double t = clampTime(timeS);
  return distanceAt(t, legAt(t), nullptr);
}

double FlightPath::turnCorrectionDeg(double timeS, double* rateDegPerS) const
{
  // The raw azimuth jumps by the turn angle at the waypoint; the correction removes that jump and
  // adds a smootherstep S(u) = u^3 (10 - 15 u + 6 u^2) over the window instead.
  double correction = 0.0;
  double rate = 0.0;
  for (const Turn& turn : mTurns)
  {
    const double u = (timeS - (turn.timeS - 0.5 * turn.windowS)) / turn.windowS;
    if (!(u > 0.0 && u < 1.0))
    {
      continue;
    }
    const double smooth = u * u * u * (10.0 + u * (-15.0 + 6.0 * u));
    const double jumped = timeS >= turn.timeS ? 1.0 : 0.0;
    correction += turn.angleDeg * (smooth - jumped);
    rate += turn.angleDeg * 30.0 * u * u * (1.0 - u) * (1.0 - u) / turn.windowS;
  }
  if (rateDegPerS != nullptr)
  {
    *rateDegPerS = rate;
  }
  return correction;
}

FlightPose FlightPath::sample(double timeS) const
{
  if (!std::isfinite(timeS))
  {
    throw InputError(
      "flight path: sample time: expected a finite number of seconds, found " + number(timeS));
  }
  FlightPose pose;
  pose.timeS = clampTime(timeS);
  const std::size_t k = legAt(pose.timeS);
  pose.leg = k;

  const double distance = distanceAt(pose.timeS, k, &pose.groundSpeedMps);
  const double along = std::clamp(distance - mCumulativeM[k], 0.0, mLegs[k].lengthM);
  double latitudeDeg = 0.0;
  double longitudeDeg = 0.0;
  double azimuthDeg = 0.0;
  GeographicLib::Geodesic::WGS84().Direct(mWaypoints[k].latitudeDeg,
    mWaypoints[k].longitudeDeg,
    mLegs[k].startAzimuthDeg,
    along,
    latitudeDeg,
    longitudeDeg,
    azimuthDeg);
  const double altitude = altitudeAt(pose.timeS, k, &pose.climbRateMps);
  pose.position = { latitudeDeg, normalizeLongitudeDeg(longitudeDeg), altitude };
  const GeoFrame frame(pose.position);
  pose.positionEcefM = frame.originEcefM();

  // Along-path attitude (also the fallback of a degenerate look-at).
  auto alongPath = [&]()
  {
    double turnRate = 0.0;
    const double heading = azimuthDeg + turnCorrectionDeg(pose.timeS, &turnRate);
    const double pitch = std::atan2(pose.climbRateMps, pose.groundSpeedMps);
    const double bankLimit = PATH_MAX_BANK_DEG * DEG;
    const double bank =
      std::clamp(std::atan(pose.groundSpeedMps * turnRate * DEG / STANDARD_GRAVITY_MPS2),
        -bankLimit,
        bankLimit);
    return bodyToEnu(heading * DEG, pitch, bank);
  };
  auto attitudeOf = [&](const WaypointAttitude& a) -> glm::dmat3
  {
    switch (a.mode)
    {
      case AttitudeMode::AlongPath:
        break;
      case AttitudeMode::Explicit:
        return bodyToEnu(a.headingDeg * DEG, a.pitchDeg * DEG, a.rollDeg * DEG);
      case AttitudeMode::LookAt:
      {
        const glm::dvec3 toTarget = frame.ecefToEnu(geodeticToEcef(a.target));
        const double length = glm::length(toTarget);
        if (!(length > 1e-6))
        {
          break;
        }
        const glm::dvec3 forward = toTarget / length;
        glm::dvec3 up = glm::dvec3(0.0, 0.0, 1.0) - forward.z * forward;
        if (glm::length(up) < 1e-9)
        {
          // Straight up or down: the top of the image towards the along-path heading.
          const glm::dvec3 travel = alongPath()[0];
          up = glm::dvec3(travel.x, travel.y, 0.0);
          if (glm::length(up) < 1e-9)
          {
            up = glm::dvec3(0.0, 1.0, 0.0);
          }
          up -= glm::dot(up, forward) * forward;
        }
        return bodyFromForwardUp(forward, glm::normalize(up));
      }
    }
    return alongPath();
  };

  const glm::dmat3& enuToEcef = frame.enuToEcefRotation();
  const WaypointAttitude& first = mWaypoints[k].attitude;
  const WaypointAttitude& second = mWaypoints[k + 1].attitude;
  glm::dquat q = glm::normalize(glm::quat_cast(enuToEcef * attitudeOf(first)));
  if (!sameAttitude(first, second))
  {
    glm::dquat q1 = glm::normalize(glm::quat_cast(enuToEcef * attitudeOf(second)));
    if (glm::dot(q, q1) < 0.0)
    {
      q1 = -q1; // the shortest arc
    }
    const double w =
      (pose.timeS - mWaypoints[k].timeS) / (mWaypoints[k + 1].timeS - mWaypoints[k].timeS);
    q = glm::normalize(glm::slerp(q, q1, w));
  }
  pose.cameraToEcef = q;

  pose.forwardEcef = glm::normalize(q * glm::dvec3(1.0, 0.0, 0.0));
  pose.upEcef = glm::normalize(-(q * glm::dvec3(0.0, 0.0, 1.0)));
  pose.forwardEnu = frame.ecefToEnuDirection(pose.forwardEcef);
  pose.upEnu = frame.ecefToEnuDirection(pose.upEcef);

  const glm::dvec3& f = pose.forwardEnu;
  const glm::dvec3& u = pose.upEnu;
  pose.pitchDeg = std::asin(std::clamp(f.z, -1.0, 1.0)) / DEG;
  const double horizontal = std::hypot(f.x, f.y);
  if (horizontal < 1e-12)
  {
    // Nose straight up or down: the heading is where the camera's top (down: bottom) points.
    const double s = f.z > 0.0 ? -1.0 : 1.0;
    pose.headingDeg = wrapHeadingDeg(std::atan2(s * u.x, s * u.y) / DEG);
    pose.rollDeg = 0.0;
  }
  else
  {
    const double heading = std::atan2(f.x, f.y);
    pose.headingDeg = wrapHeadingDeg(heading / DEG);
    const glm::dvec3 right0(std::cos(heading), -std::sin(heading), 0.0);
    const glm::dvec3 up0 = glm::cross(right0, f);
    pose.rollDeg = std::atan2(glm::dot(u, right0), glm::dot(u, up0)) / DEG;
    if (pose.rollDeg == -180.0)
    {
      pose.rollDeg = 180.0;
    }
  }
  return pose;
}

} // namespace cloudlayer
