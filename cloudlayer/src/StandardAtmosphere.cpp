#include "cloudlayer/StandardAtmosphere.h"

#include <algorithm>
#include <cmath>
#include <iterator>

namespace cloudlayer
{

namespace
{
constexpr double G0 = 9.80665;            // standard gravity (m/s^2)
constexpr double R_AIR = 287.05287;       // specific gas constant of dry air (J/(kg K))
constexpr double EARTH_RADIUS_M = 6356766.0;
constexpr double KELVIN = 273.15;

struct Layer
{
  double baseHeightM; // geopotential
  double baseTemperatureK;
  double lapseKPerM;
};

// ISO 2533 layers up to 51 km geopotential; base pressures follow from integrating up from
// 1013.25 hPa, so that the profile is continuous.
constexpr Layer LAYERS[] = {
  { 0.0, 288.15, -0.0065 },
  { 11000.0, 216.65, 0.0 },
  { 20000.0, 216.65, 0.001 },
  { 32000.0, 228.65, 0.0028 },
  { 47000.0, 270.65, 0.0 },
};

// Pressure ratio p/p_base at `dh` above a layer's base.
double pressureRatio(const Layer& layer, double dh)
{
  if (layer.lapseKPerM == 0.0)
  {
    return std::exp(-G0 * dh / (R_AIR * layer.baseTemperatureK));
  }
  const double t = layer.baseTemperatureK + layer.lapseKPerM * dh;
  return std::pow(t / layer.baseTemperatureK, -G0 / (R_AIR * layer.lapseKPerM));
}
} // namespace

double geopotentialHeightM(double geometricHeightM)
{
  return EARTH_RADIUS_M * geometricHeightM / (EARTH_RADIUS_M + geometricHeightM);
}

AtmosphereState standardAtmosphere(double heightM)
{
  if (std::isnan(heightM))
  {
    return { heightM, heightM };
  }
  const double h = geopotentialHeightM(
    std::clamp(heightM, STANDARD_ATMOSPHERE_MIN_HEIGHT_M, STANDARD_ATMOSPHERE_MAX_HEIGHT_M));
  double pressurePa = 101325.0;
  std::size_t i = 0;
  for (; i + 1 < std::size(LAYERS) && h >= LAYERS[i + 1].baseHeightM; ++i)
  {
    pressurePa *= pressureRatio(LAYERS[i], LAYERS[i + 1].baseHeightM - LAYERS[i].baseHeightM);
  }
  const Layer& layer = LAYERS[i];
  const double dh = h - layer.baseHeightM;
  pressurePa *= pressureRatio(layer, dh);
  const double temperatureK = layer.baseTemperatureK + layer.lapseKPerM * dh;
  return { temperatureK - KELVIN, pressurePa / 100.0 };
}

} // namespace cloudlayer
