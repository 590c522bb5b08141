#include "cloudlayer/DepthPartitions.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>

#include <glm/geometric.hpp>

#include "cloudlayer/Errors.h"

namespace cloudlayer
{

namespace
{
std::string numberText(double v)
{
  std::ostringstream out;
  out.precision(10);
  out << v;
  return out.str();
}

[[noreturn]] void badSetting(const char* field, const char* expected, double found)
{
  throw InputError(std::string("depth partitions: ") + field + ": expected " + expected +
                   ", found " + numberText(found));
}

double steps(int bits)
{
  return std::ldexp(1.0, bits) - 1.0;
}
} // namespace

double windowDepth(double zM, double nearM, double farM)
{
  return farM * (zM - nearM) / ((farM - nearM) * zM);
}

double depthFromWindow(double w, double nearM, double farM)
{
  return farM * nearM / (farM - w * (farM - nearM));
}

std::uint32_t quantizedDepth(double zM, double nearM, double farM, int bits)
{
  const double w = std::clamp(windowDepth(zM, nearM, farM), 0.0, 1.0);
  return std::uint32_t(std::llround(w * steps(bits)));
}

double depthResolutionM(double zM, double nearM, double farM, int bits)
{
  return zM * zM * (farM - nearM) / (farM * nearM * steps(bits));
}

double maxPartitionRatio(double relativeTolerance, int bits)
{
  return 1.0 + relativeTolerance * steps(bits);
}

void validateDepthPartitionSettings(const DepthPartitionSettings& s)
{
  if (!(s.nearM > 0.0 && std::isfinite(s.nearM)))
  {
    badSetting("nearM", "a finite number of metres > 0", s.nearM);
  }
  if (!(s.farM > s.nearM && std::isfinite(s.farM)))
  {
    badSetting("farM", "a finite number of metres > nearM", s.farM);
  }
  if (!(s.relativeTolerance >= 1e-7 && s.relativeTolerance <= 1.0))
  {
    badSetting("relativeTolerance", "a number in [1e-7, 1]", s.relativeTolerance);
  }
  if (!(s.bits >= 8 && s.bits <= 32))
  {
    badSetting("bits", "an integer in [8, 32]", s.bits);
  }
  if (!(s.maxPartitions >= 1 && s.maxPartitions <= 64))
  {
    badSetting("maxPartitions", "an integer in [1, 64]", double(s.maxPartitions));
  }
}

DepthItem depthItemForBox(const OrientedBox& box,
  const glm::dvec3& eye,
  const glm::dvec3& forward,
  bool translucent)
{
  const double c = glm::dot(box.centre - eye, forward);
  double r = 0.0;
  for (int i = 0; i < 3; ++i)
  {
    r += std::abs(glm::dot(box.axes[i], forward)) * box.halfExtentsM[i];
  }
  return { c - r, c + r, c, translucent };
}

std::vector<DepthPartition> computeDepthPartitions(const DepthPartitionSettings& s,
  std::span<const DepthItem> items)
{
  validateDepthPartitionSettings(s);
  const double ratio = maxPartitionRatio(s.relativeTolerance, s.bits);
  const double total = s.farM / s.nearM;
  // The fewest partitions (3) allows; the 1e-12 keeps an exact power from asking for one more.
  const double needed = std::ceil(std::log(total) / std::log(ratio) - 1e-12);
  const std::size_t k = std::size_t(std::max(1.0, needed));
  if (k > s.maxPartitions)
  {
    throw InputError("depth partitions: [" + numberText(s.nearM) + ", " + numberText(s.farM) +
                     "] m at a relative tolerance of " + numberText(s.relativeTolerance) +
                     " needs " + std::to_string(k) + " partitions, more than maxPartitions " +
                     std::to_string(s.maxPartitions));
  }
  // Boundaries b_0 = near < b_1 < ... < b_k = far, equal ratios.
  std::vector<double> b(k + 1);
  for (std::size_t i = 0; i <= k; ++i)
  {
    b[i] = s.nearM * std::pow(total, double(i) / double(k));
  }
  b[0] = s.nearM;
  b[k] = s.farM;
  // Move each inner boundary off the translucent items it cuts, where (3) allows. Each move
  // goes to an item's near or far depth, so a boundary moves at most 2 N times; the loop stops
  // when a pass moves nothing. The (3) check uses the ratio with a 1e-12 allowance for rounding.
  const double limit = ratio * (1.0 + 1e-12);
  for (std::size_t i = 1; i < k; ++i)
  {
    for (std::size_t pass = 0; pass <= 2 * items.size(); ++pass)
    {
      bool moved = false;
      for (const DepthItem& item : items)
      {
        if (!item.translucent || !(item.nearM < b[i] && b[i] < item.farM))
        {
          continue;
        }
        if (item.nearM > b[i - 1] && b[i + 1] / item.nearM <= limit)
        {
          b[i] = item.nearM; // the item goes wholly into the partition beyond
          moved = true;
        }
        else if (item.farM < b[i + 1] && item.farM / b[i - 1] <= limit)
        {
          b[i] = item.farM; // wholly into the partition before
          moved = true;
        }
      }
      if (!moved)
      {
        break;
      }
    }
  }
  std::vector<DepthPartition> out(k);
  for (std::size_t i = 0; i < k; ++i)
  {
    out[i] = { b[i], b[i + 1] };
  }
  return out;
}

DepthAssignment assignDepthItem(std::span<const DepthPartition> partitions, const DepthItem& item)
{
  DepthAssignment a;
  const std::size_t n = partitions.size();
  if (n == 0 || !(item.farM >= partitions.front().nearM && item.nearM <= partitions.back().farM))
  {
    a.visible = false;
    a.clipped = true;
    return a;
  }
  // The partition holding depth z: the last one whose near is <= z (clamped to the range).
  auto holding = [&](double z)
  {
    std::size_t i = 0;
    while (i + 1 < n && partitions[i + 1].nearM <= z)
    {
      ++i;
    }
    return i;
  };
  if (item.translucent)
  {
    a.first = a.last = holding(item.referenceM);
  }
  else
  {
    a.first = holding(item.nearM);
    a.last = holding(item.farM);
    // An extent ending exactly on a boundary does not reach into the next partition.
    if (a.last > a.first && partitions[a.last].nearM >= item.farM)
    {
      --a.last;
    }
  }
  a.clipped = item.nearM < partitions[a.first].nearM || item.farM > partitions[a.last].farM;
  return a;
}

} // namespace cloudlayer
