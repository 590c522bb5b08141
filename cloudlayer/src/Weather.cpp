#include "cloudlayer/Weather.h"

#include <cmath>

#include <GeographicLib/Geodesic.hpp>

namespace cloudlayer
{

std::string_view cloudCoverCode(CloudCover cover)
{
  switch (cover)
  {
    case CloudCover::Few:
      return "FEW";
    case CloudCover::Scattered:
      return "SCT";
    case CloudCover::Broken:
      return "BKN";
    case CloudCover::Overcast:
      return "OVC";
    case CloudCover::VerticalVisibility:
      return "VV";
  }
  return "SCT";
}

std::optional<CloudCover> parseCloudCoverCode(std::string_view code)
{
  for (CloudCover cover : { CloudCover::Few,
         CloudCover::Scattered,
         CloudCover::Broken,
         CloudCover::Overcast,
         CloudCover::VerticalVisibility })
  {
    if (code == cloudCoverCode(cover))
    {
      return cover;
    }
  }
  return std::nullopt;
}

OktaRange oktaRange(CloudCover cover)
{
  switch (cover)
  {
    case CloudCover::Few:
      return { 1, 2 };
    case CloudCover::Scattered:
      return { 3, 4 };
    case CloudCover::Broken:
      return { 5, 7 };
    case CloudCover::Overcast:
    case CloudCover::VerticalVisibility:
      break;
  }
  return { 8, 8 };
}

CloudCover coverForOktas(int oktas)
{
  if (oktas <= 2)
  {
    return CloudCover::Few;
  }
  if (oktas <= 4)
  {
    return CloudCover::Scattered;
  }
  if (oktas <= 7)
  {
    return CloudCover::Broken;
  }
  return CloudCover::Overcast;
}

double coverageOf(CloudCover cover)
{
  const OktaRange range = oktaRange(cover);
  return 0.5 * (range.min + range.max) / 8.0;
}

std::string_view skyName(Sky sky)
{
  switch (sky)
  {
    case Sky::Clouds:
      return "clouds";
    case Sky::Clear:
      return "clear";
    case Sky::Obscured:
      return "obscured";
  }
  return "clear";
}

namespace
{
// Longitude difference east of `from`, in [0, 360).
double degreesEastOf(double from, double lon)
{
  double d = std::fmod(lon - from, 360.0);
  return d < 0 ? d + 360.0 : d;
}
} // namespace

bool LayerRegion::contains(double latDeg, double lonDeg) const
{
  switch (shape)
  {
    case Shape::Everywhere:
      return true;
    case Shape::Box:
    {
      if (!(latDeg >= latSouthDeg && latDeg <= latNorthDeg))
      {
        return false;
      }
      // Width of the box eastwards from its west edge: 20 degrees for 170 .. -170, 360 for
      // -180 .. 180.
      const double width =
        lonWestDeg <= lonEastDeg ? lonEastDeg - lonWestDeg : lonEastDeg - lonWestDeg + 360.0;
      return degreesEastOf(lonWestDeg, lonDeg) <= width;
    }
    case Shape::Circle:
    {
      double distanceM = 0.0;
      GeographicLib::Geodesic::WGS84().Inverse(
        centreLatDeg, centreLonDeg, latDeg, lonDeg, distanceM);
      return distanceM <= radiusM;
    }
  }
  return false;
}

std::optional<double> heightMslM(const LayerHeight& height, std::optional<double> elevationM)
{
  if (!height.aboveGround)
  {
    return height.metres;
  }
  if (!elevationM)
  {
    return std::nullopt;
  }
  return height.metres + *elevationM;
}

std::optional<double> heightAglM(const LayerHeight& height, std::optional<double> elevationM)
{
  if (height.aboveGround)
  {
    return height.metres;
  }
  if (!elevationM)
  {
    return std::nullopt;
  }
  return height.metres - *elevationM;
}

} // namespace cloudlayer
