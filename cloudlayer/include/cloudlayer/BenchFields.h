#pragma once
// The cloud fields the benchmark flies (CONTRACTS.md §8 and issue #7's far field), as weather
// layers for CloudField (CloudField.h), so that the benchmark's clouds come from the same path
// as a scene's: a layer, its field, CloudBuilder per cloud, the shading of SceneClouds.h.
//
// - The standard flyby's field: cumulus humilis at coverage 0.2 (about 2/8) over a 20 km square
//   (a latitude/longitude box whose corners are +-10 km east and north of the origin, so within
//   metres of a square), bases 1,200 to 1,300 m MSL (CloudField puts bases in the lowest tenth of
//   the layer; CloudBuilder makes humilis about 500 m tall), calm air, a fixed seed, 800
//   particles a cloud. With the seed below it holds 213 clouds (expected: coverage * area /
//   footprint = 0.2 * 400 km^2 / 0.378 km^2 = 212), 170,400 particles: past the contract's 150
//   clouds and 150k particles (BenchFieldsTest checks both). Why humilis: the flight passes
//   through two clouds in 20 s at 80 m/s, 1,600 m, with the switch distance (200 m) to spare at
//   each end, so the two clouds together must span at most 1,200 m along the line through their
//   centres (StandardFlyby.h). Humilis are 650-900 m across (10th-90th percentile at 800
//   particles), so an overlapping pair fits; mediocris are 950-1,230 m across and no pair of a
//   3/8 mediocris field admits the plan (measured on seeds 2026-2028).
// - The far field: cumulus mediocris at coverage 0.25 (2/8) within 50 km of the origin: 2,539
//   clouds, past issue #7's 2,000; 250 particles a cloud (a cloud 10 km away spans about 100
//   pixels at 1280x720). Shading costs about 9 ms a cloud whatever its particles (the light
//   raster): 4/8 (5,089 clouds) took 47 s to shade on the shared 2-core machine at load 11,
//   2/8 24 s. The same bases; flown by farFieldFlight: level above the layer's tops, looking a
//   little down across it, so that the field to 50 km is in view.
//
// Both origins are at mean sea level (ground at 0 m MSL). Pure and deterministic: the layers are
// constants of the benchmark; every run and machine gets the same clouds (CloudField.h's
// determinism).
#include <cstddef>
#include <cstdint>
#include <vector>

#include "cloudlayer/CloudField.h"
#include "cloudlayer/FlightPath.h"
#include "cloudlayer/GeoFrame.h"

namespace cloudlayer
{

/// The origin of both benchmark fields (its local frame is the scene's ENU frame; height 0 MSL).
inline constexpr GeodeticPosition BENCH_FIELD_ORIGIN{ 47.45, 8.56, 0.0 };

/// Half the side (metres) of the standard flyby's square.
inline constexpr double STANDARD_FLYBY_HALF_SIDE_M = 10000.0;
/// Half the side (metres) of the smoke suite's square: the middle 8 km of the same weather (the
/// same cells, so the same clouds there), 31 clouds; 6 km holds no pair the plan can fly.
inline constexpr double SMOKE_FLYBY_HALF_SIDE_M = 4000.0;
/// The layer's base (metres MSL) and the coverage of the standard flyby's field.
inline constexpr double STANDARD_FLYBY_BASE_MSL_M = 1200.0;
inline constexpr CloudType STANDARD_FLYBY_CLOUD_TYPE = CloudType::CumulusHumilis;
inline constexpr double STANDARD_FLYBY_COVERAGE = 0.2;
inline constexpr std::uint64_t STANDARD_FLYBY_SEED = 2026;
/// CloudBuilder particle count of each of the standard flyby's clouds.
inline constexpr std::size_t STANDARD_FLYBY_PARTICLES_PER_CLOUD = 800;

/// The far field: its radius (metres), coverage, seed and particles a cloud.
inline constexpr double FAR_FIELD_RADIUS_M = 50000.0;
inline constexpr CloudType FAR_FIELD_CLOUD_TYPE = CloudType::CumulusMediocris;
inline constexpr double FAR_FIELD_COVERAGE = 0.25;
inline constexpr std::uint64_t FAR_FIELD_SEED = 2027;
inline constexpr std::size_t FAR_FIELD_PARTICLES_PER_CLOUD = 250;
/// Altitude (metres MSL) and speed (m/s) of the far-field flight, and the view's pitch
/// (degrees, nose down negative).
inline constexpr double FAR_FIELD_FLIGHT_ALTITUDE_M = 2800.0;
inline constexpr double FAR_FIELD_FLIGHT_PITCH_DEG = -6.0;

/// The standard flyby's weather layer at `origin` (BENCH_FIELD_ORIGIN by default): a LatLonBox
/// whose south-west and north-east corners are the ENU points (-h, -h) and (h, h) of `origin`
/// at the layer's base, h = `halfSideM` (STANDARD_FLYBY_HALF_SIDE_M; the smoke suite flies a
/// smaller square of the same weather). Throws InputError for an origin out of range, a half
/// side not in [1 km, 100 km], or a box that would reach a pole.
CloudFieldLayer standardFlybyLayer(const GeodeticPosition& origin = BENCH_FIELD_ORIGIN,
  double halfSideM = STANDARD_FLYBY_HALF_SIDE_M);

/// The far field's weather layer: a GeoCircle of FAR_FIELD_RADIUS_M around `origin`. Throws
/// InputError for an origin out of range.
CloudFieldLayer farFieldLayer(const GeodeticPosition& origin = BENCH_FIELD_ORIGIN);

/// The far-field flight: `durationS` (> 0, finite) seconds at FLYBY_SPEED_MPS due east from
/// `origin` at FAR_FIELD_FLIGHT_ALTITUDE_M, attitude explicit (heading 90, pitch
/// FAR_FIELD_FLIGHT_PITCH_DEG, no roll). Throws InputError for a bad duration or origin.
std::vector<Waypoint> farFieldFlight(double durationS,
  const GeodeticPosition& origin = BENCH_FIELD_ORIGIN);

} // namespace cloudlayer
