#include "cloudlayer/ToneMapping.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "cloudlayer/CloudLight.h"

namespace cloudlayer
{

double acesFitWhite()
{
  // 2.51 x^2 + 0.03 x = 2.43 x^2 + 0.59 x + 0.14  <=>  0.08 x^2 - 0.56 x - 0.14 = 0.
  return (0.56 + std::sqrt(0.56 * 0.56 + 4.0 * 0.08 * 0.14)) / (2.0 * 0.08);
}

double exposureFromEv100(double ev100)
{
  return SOLAR_ILLUMINANCE_TOA_LUX / (1.2 * std::exp2(ev100));
}

double autoExposure(const glm::dvec3& direct,
  double lightCosZenith,
  const glm::dvec3& skyFromAbove,
  double key,
  double minLuminance)
{
  const double mu = std::max(lightCosZenith, 0.0);
  const double white = relativeLuminance(direct * mu + skyFromAbove) / std::numbers::pi;
  return key / std::max(white, minLuminance);
}

double toneMap(double x, ToneCurve curve, double whitePoint)
{
  if (!(x > 0.0))
    return 0.0;
  switch (curve)
  {
    case ToneCurve::AcesFit:
      if (x >= acesFitWhite())
        return 1.0;
      return std::clamp(x * (2.51 * x + 0.03) / (x * (2.43 * x + 0.59) + 0.14), 0.0, 1.0);
    case ToneCurve::Reinhard:
    {
      const double lw = whitePoint > 0.0 ? whitePoint : 1.0;
      if (x >= lw)
        return 1.0;
      return std::min(1.0, x * (1.0 + x / (lw * lw)) / (1.0 + x));
    }
    case ToneCurve::Clamp:
      break;
  }
  return std::min(x, 1.0);
}

glm::dvec3 toneMap(const glm::dvec3& radiance, double exposure, ToneCurve curve, double whitePoint)
{
  return { toneMap(radiance.x * exposure, curve, whitePoint),
    toneMap(radiance.y * exposure, curve, whitePoint),
    toneMap(radiance.z * exposure, curve, whitePoint) };
}

} // namespace cloudlayer
