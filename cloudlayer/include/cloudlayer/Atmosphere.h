#pragma once
// The clear-sky atmosphere (DESIGN.md §3: "sunlight colour and sky ambient by air mass; twilight
// and night handled"): a spherical Earth wrapped in a shell of air with exponential Rayleigh
// (molecules) and Mie (aerosol) profiles and a tent-shaped ozone layer, in three wavelengths that
// stand for the red, green and blue channels. It answers how much light survives a straight path:
// optical depth by numerical integration, transmittance toward the top of the atmosphere (through
// a precomputed table), and the transmittance of the sun's disc with the Earth's shadow.
//
// Geometry. The Earth is a sphere of radius EARTH_MEAN_RADIUS_M (the IUGG mean radius R1 of the
// WGS84 ellipsoid, 6371.0088 km; the local radius of curvature differs by up to 0.5 %, which
// moves the sea-level horizon dip at 10 km by under 0.01 degrees). The ground is the sea-level
// sphere; a ray that reaches it is blocked (the Earth's shadow). Rays are straight: refraction
// (about 0.57 degrees at the horizon, Refraction.h) is not modelled, so the sun sets on a point
// about half a degree of solar depression early; pass the apparent (refracted) direction if that
// matters. Air ends at topAltitudeM (default 100 km, where the Rayleigh density is e^-12.5 of
// sea level).
//
// Directions are in the point's local frame: z is up (the zenith). Altitudes are metres above
// the sea-level sphere; altitudes below 0 are clamped to 0 and above the top to the top (so a
// point under the ground behaves as one on it). cosZenith is clamped to [-1, 1]. NaN gives NaN.
//
// Coefficients (channel order R, G, B at 680, 550, 440 nm; AtmosphereParameters::earth() derives
// them and says where each comes from and how sure it is).
#include <glm/vec3.hpp>

#include <vector>

namespace cloudlayer
{

/// IUGG mean Earth radius R1 = (2a + b) / 3 of WGS84 (metres).
inline constexpr double EARTH_MEAN_RADIUS_M = 6371008.8;

/// Mean angular radius of the sun's disc (degrees): 959.63 arcseconds at 1 au.
inline constexpr double SUN_ANGULAR_RADIUS_DEG = 0.26656;
/// Mean angular radius of the moon's disc seen from the Earth's centre (degrees).
inline constexpr double MOON_ANGULAR_RADIUS_DEG = 0.2590;

/// Everything that defines the atmosphere. Coefficients are per metre at sea level (Rayleigh,
/// Mie) or at the peak of the ozone layer; each component is one channel (R, G, B).
struct AtmosphereParameters
{
  double earthRadiusM = EARTH_MEAN_RADIUS_M;
  double topAltitudeM = 100000.0;
  glm::dvec3 wavelengthNm{ 680.0, 550.0, 440.0 };

  glm::dvec3 rayleighScatteringPerM{ 0.0 };
  double rayleighScaleHeightM = 8000.0;

  glm::dvec3 mieScatteringPerM{ 0.0 };
  glm::dvec3 mieExtinctionPerM{ 0.0 };
  double mieScaleHeightM = 1200.0;
  /// Cornette-Shanks asymmetry parameter of the aerosol phase function, in (-1, 1).
  double mieG = 0.76;

  /// Ozone absorption at the peak of its tent profile: the density falls linearly from the peak
  /// to zero at peak +- halfWidth.
  glm::dvec3 ozoneAbsorptionPerM{ 0.0 };
  double ozonePeakAltitudeM = 25000.0;
  double ozoneHalfWidthM = 15000.0;

  /// The default clear atmosphere (documented in Atmosphere.cpp): Rayleigh from Hansen & Travis
  /// (1974), aerosol optical depth 0.1 at 550 nm, ozone 300 Dobson units.
  static AtmosphereParameters earth();
};

/// Where a ray from a point leaves the air.
struct RayExit
{
  bool hitsGround = false; ///< the ray meets the sea-level sphere before leaving the atmosphere
  double distanceM = 0.0;  ///< to the ground (if it hits) or to the top of the atmosphere
};

/// The clear-sky atmosphere: parameters plus a transmittance table built at construction
/// (0.2 s measured on the shared 2-core machine; Atmosphere::earth() is built once per
/// process and shared).
class Atmosphere
{
public:
  /// Throws cloudlayer::InputError if a parameter is out of range (negative or NaN
  /// coefficients, non-positive radius, heights or widths, Mie extinction below scattering).
  explicit Atmosphere(const AtmosphereParameters& parameters = AtmosphereParameters::earth());

  /// The shared default atmosphere (AtmosphereParameters::earth()), built on first use.
  static const Atmosphere& earth();

  const AtmosphereParameters& parameters() const { return mParameters; }

  /// Altitude clamped to [0, topAltitudeM].
  double clampAltitude(double altitudeM) const;

  /// Scattering and extinction coefficients (per metre, per channel) at an altitude.
  glm::dvec3 rayleighScatteringPerM(double altitudeM) const;
  glm::dvec3 mieScatteringPerM(double altitudeM) const;
  glm::dvec3 extinctionPerM(double altitudeM) const;
  /// All three at once (one evaluation of the profiles).
  struct Coefficients
  {
    glm::dvec3 rayleighScattering{ 0.0 };
    glm::dvec3 mieScattering{ 0.0 };
    glm::dvec3 extinction{ 0.0 };
  };
  Coefficients coefficients(double altitudeM) const;

  /// Where the ray from altitude `altitudeM` in the direction of zenith cosine `cosZenith` leaves
  /// the air: the ground (below the horizon) or the top.
  RayExit rayExit(double altitudeM, double cosZenith) const;

  /// Optical depth (per channel) along that ray up to its exit (the ground or the top), by
  /// Simpson's rule over `stepsPerSegment` steps on each side of the tangent point (a substitution
  /// puts the samples where the air is dense). Always finite; 0 at the top looking up.
  glm::dvec3 opticalDepth(double altitudeM,
    double cosZenith,
    int stepsPerSegment = DEFAULT_STEPS) const;

  /// The same split by constituent: {Rayleigh, Mie extinction, ozone}, each per channel.
  struct OpticalDepths
  {
    glm::dvec3 rayleigh{ 0.0 };
    glm::dvec3 mie{ 0.0 };
    glm::dvec3 ozone{ 0.0 };
  };
  OpticalDepths opticalDepthByConstituent(double altitudeM,
    double cosZenith,
    int stepsPerSegment = DEFAULT_STEPS) const;

  /// Transmittance to the top of the atmosphere for a point direction, exp(-opticalDepth), 0 if the
  /// ray hits the ground, interpolated from the table (error against opticalDepth: see the test).
  glm::dvec3 transmittanceToTop(double altitudeM, double cosZenith) const;

  /// The same by direct integration (no table; slow, for tests and references).
  glm::dvec3 transmittanceToTopDirect(double altitudeM, double cosZenith) const;

  /// Transmittance of a disc of angular radius `discRadiusDeg` (the sun's by default) centred at
  /// zenith cosine `cosZenith`: the mean of transmittanceToTop over the disc (Gauss-Chebyshev
  /// strips weighted by their chord: 12 within 5 radii of the horizon, 3 elsewhere), so the Earth's
  /// shadow has a soft edge as wide as the disc instead of a step. Falls continuously to 0 as the
  /// disc sinks below the point's horizon.
  glm::dvec3 discTransmittance(double altitudeM,
    double cosZenith,
    double discRadiusDeg = SUN_ANGULAR_RADIUS_DEG) const;

  /// Cosine of the zenith angle of the horizon (the ray tangent to the ground) from an altitude:
  /// -sqrt(1 - (R / (R + h))^2); 0 at sea level.
  double horizonCosZenith(double altitudeM) const;

  static constexpr int DEFAULT_STEPS = 256;
  /// Transmittance table size: nodes in altitude and in direction (above the horizon).
  static constexpr int TABLE_ALTITUDES = 128;
  static constexpr int TABLE_DIRECTIONS = 256;

private:
  double topRadius() const { return mParameters.earthRadiusM + mParameters.topAltitudeM; }
  void buildTable();

  AtmosphereParameters mParameters;
  std::vector<glm::dvec3> mOpticalDepthTable; // [altitude node][direction node]
};

} // namespace cloudlayer
