#include "cloudlayer/CloudSplit.h"

#include <algorithm>
#include <array>
#include <cmath>

#include <glm/geometric.hpp>

#include "cloudlayer/Errors.h"

namespace cloudlayer
{

namespace
{
// Half the box's extent along unit-or-not axis `l`: sum_i |axis_i . l| h_i.
double projectedRadius(const OrientedBox& box, const glm::dvec3& l)
{
  return std::abs(glm::dot(box.axes[0], l)) * box.halfExtentsM.x +
         std::abs(glm::dot(box.axes[1], l)) * box.halfExtentsM.y +
         std::abs(glm::dot(box.axes[2], l)) * box.halfExtentsM.z;
}

int kindRank(SplitDrawKind k)
{
  switch (k)
  {
    case SplitDrawKind::FarPart:
      return 0;
    case SplitDrawKind::Object:
      return 1;
    case SplitDrawKind::NearPart:
      return 2;
    case SplitDrawKind::Cloud:
      break;
  }
  return 3;
}
} // namespace

bool orientedBoxesOverlap(const OrientedBox& a, const OrientedBox& b)
{
  const glm::dvec3 t = b.centre - a.centre;
  std::array<glm::dvec3, 15> axes;
  std::size_t n = 0;
  for (int i = 0; i < 3; ++i)
  {
    axes[n++] = a.axes[i];
    axes[n++] = b.axes[i];
  }
  for (int i = 0; i < 3; ++i)
  {
    for (int j = 0; j < 3; ++j)
    {
      const glm::dvec3 c = glm::cross(a.axes[i], b.axes[j]);
      // Parallel edges give no new axis (the face axes already cover that case).
      if (glm::dot(c, c) > 1e-18)
      {
        axes[n++] = c;
      }
    }
  }
  for (std::size_t k = 0; k < n; ++k)
  {
    const glm::dvec3& l = axes[k];
    if (std::abs(glm::dot(t, l)) > projectedRadius(a, l) + projectedRadius(b, l))
    {
      return false;
    }
  }
  return true;
}

ObjectInCloud objectInCloud(const OrientedBox& object, const OrientedBox& cloud)
{
  if (!orientedBoxesOverlap(object, cloud))
  {
    return ObjectInCloud::Apart;
  }
  for (int corner = 0; corner < 8; ++corner)
  {
    const glm::dvec3 sign(
      (corner & 1) ? 1.0 : -1.0, (corner & 2) ? 1.0 : -1.0, (corner & 4) ? 1.0 : -1.0);
    const glm::dvec3 p = object.centre + object.axes * (sign * object.halfExtentsM);
    if (!cloud.contains(p))
    {
      return ObjectInCloud::Overlaps;
    }
  }
  return ObjectInCloud::Inside;
}

std::vector<std::size_t> cloudsHoldingObject(const OrientedBox& object,
  std::span<const OrientedBox> clouds)
{
  std::vector<std::size_t> out;
  for (std::size_t i = 0; i < clouds.size(); ++i)
  {
    if (orientedBoxesOverlap(object, clouds[i]))
    {
      out.push_back(i);
    }
  }
  return out;
}

DepthExtent depthExtent(const OrientedBox& box, const glm::dvec3& eye, const glm::dvec3& forward)
{
  const double c = glm::dot(box.centre - eye, forward);
  const double r = projectedRadius(box, forward);
  return { c - r, c, c + r };
}

CloudSplitParts splitCloudParticles(const Particles& particles,
  const glm::dvec3& eye,
  const glm::dvec3& forward,
  double splitDepthM)
{
  CloudSplitParts parts;
  for (std::size_t i = 0; i < particles.size(); ++i)
  {
    const double depth = glm::dot(glm::dvec3(particles.centre[i]) - eye, forward);
    (depth < splitDepthM ? parts.near : parts.far).push_back(std::uint32_t(i));
  }
  return parts;
}

CloudSplitPlan planCloudSplit(const OrientedBox& object,
  std::span<const OrientedBox> clouds,
  const glm::dvec3& eye,
  const glm::dvec3& forwardIn)
{
  const double len = glm::length(forwardIn);
  if (!(len > 0.0 && std::isfinite(len)) || !std::isfinite(glm::dot(eye, eye)))
  {
    throw InputError("cloud split: expected a finite eye and a finite non-zero view direction");
  }
  const glm::dvec3 forward = forwardIn / len;
  CloudSplitPlan plan;
  plan.splitClouds = cloudsHoldingObject(object, clouds);
  plan.object = depthExtent(object, eye, forward);
  plan.splitDepthM = plan.object.centreM;
  std::size_t next = 0;
  for (std::size_t i = 0; i < clouds.size(); ++i)
  {
    const DepthExtent e = depthExtent(clouds[i], eye, forward);
    if (next < plan.splitClouds.size() && plan.splitClouds[next] == i)
    {
      ++next;
      plan.order.push_back({ SplitDrawKind::FarPart,
        i,
        0.5 * (std::max(e.farM, plan.splitDepthM) + plan.splitDepthM) });
      // The near part's key stays below the split even when the cloud's near face is beyond it
      // (the object overlapping the cloud's far face): the middle of [min(near, split), split],
      // nudged below the split when that interval is empty.
      const double nearKey = 0.5 * (std::min(e.nearM, plan.splitDepthM) + plan.splitDepthM);
      plan.order.push_back({ SplitDrawKind::NearPart,
        i,
        nearKey < plan.splitDepthM ? nearKey : std::nextafter(plan.splitDepthM, -HUGE_VAL) });
    }
    else
    {
      plan.order.push_back({ SplitDrawKind::Cloud, i, e.centreM });
    }
  }
  plan.order.push_back({ SplitDrawKind::Object, 0, plan.splitDepthM });
  std::stable_sort(plan.order.begin(),
    plan.order.end(),
    [](const SplitDrawItem& a, const SplitDrawItem& b)
    {
      if (a.keyM != b.keyM)
      {
        return a.keyM > b.keyM;
      }
      if (kindRank(a.kind) != kindRank(b.kind))
      {
        return kindRank(a.kind) < kindRank(b.kind);
      }
      return a.cloud < b.cloud;
    });
  return plan;
}

} // namespace cloudlayer
