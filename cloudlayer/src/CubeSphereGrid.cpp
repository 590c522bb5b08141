#include "cloudlayer/CubeSphereGrid.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <glm/geometric.hpp>

#include "cloudlayer/Errors.h"

namespace cloudlayer
{

namespace
{
constexpr double PI = 3.14159265358979323846;
constexpr double QUARTER_PI = PI / 4.0;

const std::array<std::array<glm::dvec3, 3>, 6> FACE_AXES = { {
  // n, u, v
  { glm::dvec3(1, 0, 0), glm::dvec3(0, 1, 0), glm::dvec3(0, 0, 1) },
  { glm::dvec3(0, 1, 0), glm::dvec3(-1, 0, 0), glm::dvec3(0, 0, 1) },
  { glm::dvec3(-1, 0, 0), glm::dvec3(0, -1, 0), glm::dvec3(0, 0, 1) },
  { glm::dvec3(0, -1, 0), glm::dvec3(1, 0, 0), glm::dvec3(0, 0, 1) },
  { glm::dvec3(0, 0, 1), glm::dvec3(0, 1, 0), glm::dvec3(-1, 0, 0) },
  { glm::dvec3(0, 0, -1), glm::dvec3(0, 1, 0), glm::dvec3(1, 0, 0) },
} };

// The solid angle of the gnomonic rectangle [0, x] x [0, y] on a face at unit distance, signed.
double cornerSolidAngle(double x, double y)
{
  return std::atan(x * y / std::sqrt(1.0 + x * x + y * y));
}

// The range of azimuth about `axis` (measured as atan2(p.b, p.a), with a, b, axis orthonormal)
// of the cap, intersected with [-pi/4, pi/4], as a cell index range of `count` cells of
// `step`. Empty (lo > hi) when they do not meet.
void angleRange(const SphericalCap& cap,
  const glm::dvec3& axis,
  const glm::dvec3& a,
  const glm::dvec3& b,
  double step,
  std::int64_t count,
  std::int64_t& lo,
  std::int64_t& hi)
{
  // Latitude of the cap's centre above the plane perpendicular to `axis`.
  const double s = std::clamp(glm::dot(cap.centre, axis), -1.0, 1.0);
  const double latitude = std::asin(s);
  // Margin for rounding: a cell touched only within 1e-12 rad is visited anyway.
  constexpr double MARGIN = 1e-12;
  double from = -QUARTER_PI;
  double to = QUARTER_PI;
  if (std::abs(latitude) + cap.radiusRad < PI / 2.0 - MARGIN)
  {
    // The cap does not hold the axis: its azimuth spans centre +- asin(sin r / cos lat).
    const double half =
      std::asin(std::min(1.0, std::sin(cap.radiusRad) / std::cos(latitude))) + MARGIN;
    const double centre = std::atan2(glm::dot(cap.centre, b), glm::dot(cap.centre, a));
    bool met = false;
    for (int k = -1; k <= 1 && !met; ++k)
    {
      const double c = centre + 2.0 * PI * k;
      const double f = std::max(c - half, -QUARTER_PI);
      const double t = std::min(c + half, QUARTER_PI);
      if (f <= t)
      {
        from = f;
        to = t;
        met = true;
      }
    }
    if (!met)
    {
      lo = 0;
      hi = -1;
      return;
    }
  }
  lo = std::clamp(
    static_cast<std::int64_t>(std::floor((from + QUARTER_PI) / step)), std::int64_t(0), count - 1);
  hi = std::clamp(
    static_cast<std::int64_t>(std::floor((to + QUARTER_PI) / step)), std::int64_t(0), count - 1);
}
} // namespace

CubeSphereGrid::CubeSphereGrid(std::int64_t cellsPerEdge)
{
  if (!(cellsPerEdge >= 1 && cellsPerEdge <= MAX_CELLS_PER_EDGE))
  {
    throw InputError("cube-sphere grid: cells per face edge: expected an integer in [1, " +
                     std::to_string(MAX_CELLS_PER_EDGE) + "], found " +
                     std::to_string(cellsPerEdge));
  }
  mCellsPerEdge = cellsPerEdge;
  mStepRad = (PI / 2.0) / double(cellsPerEdge);
}

CubeSphereGrid CubeSphereGrid::withCellSize(double cellSizeM, double sphereRadiusM)
{
  char buffer[160];
  if (!(sphereRadiusM > 0.0 && std::isfinite(sphereRadiusM)))
  {
    std::snprintf(buffer,
      sizeof buffer,
      "cube-sphere grid: sphere radius: expected metres > 0, found %g",
      sphereRadiusM);
    throw InputError(buffer);
  }
  const double minCell = sphereRadiusM * (PI / 2.0) / double(MAX_CELLS_PER_EDGE);
  if (!(cellSizeM >= minCell && std::isfinite(cellSizeM)))
  {
    std::snprintf(buffer,
      sizeof buffer,
      "cube-sphere grid: cell size: expected metres >= %g, found %g",
      minCell,
      cellSizeM);
    throw InputError(buffer);
  }
  const double n = std::round(sphereRadiusM * (PI / 2.0) / cellSizeM);
  return CubeSphereGrid(std::max(std::int64_t(1), static_cast<std::int64_t>(n)));
}

CubeSphereCell CubeSphereGrid::cell(std::int64_t id) const
{
  CubeSphereCell c;
  c.i = id % mCellsPerEdge;
  const std::int64_t rest = id / mCellsPerEdge;
  c.j = rest % mCellsPerEdge;
  c.face = static_cast<int>(rest / mCellsPerEdge);
  return c;
}

const std::array<glm::dvec3, 3>& CubeSphereGrid::faceAxes(int face)
{
  return FACE_AXES[static_cast<std::size_t>(std::clamp(face, 0, 5))];
}

CubeSphereCell CubeSphereGrid::cellOf(const glm::dvec3& direction) const
{
  const glm::dvec3 a = glm::abs(direction);
  int face = 0;
  if (a.x >= a.y && a.x >= a.z)
  {
    face = direction.x >= 0.0 ? 0 : 2;
  }
  else if (a.y >= a.z)
  {
    face = direction.y >= 0.0 ? 1 : 3;
  }
  else
  {
    face = direction.z >= 0.0 ? 4 : 5;
  }
  const auto& axes = FACE_AXES[static_cast<std::size_t>(face)];
  const double pn = glm::dot(direction, axes[0]);
  const double alpha = std::atan2(glm::dot(direction, axes[1]), pn);
  const double beta = std::atan2(glm::dot(direction, axes[2]), pn);
  CubeSphereCell c;
  c.face = face;
  c.i = std::clamp(static_cast<std::int64_t>(std::floor((alpha + QUARTER_PI) / mStepRad)),
    std::int64_t(0),
    mCellsPerEdge - 1);
  c.j = std::clamp(static_cast<std::int64_t>(std::floor((beta + QUARTER_PI) / mStepRad)),
    std::int64_t(0),
    mCellsPerEdge - 1);
  return c;
}

glm::dvec3 CubeSphereGrid::direction(const CubeSphereCell& cell, double a, double b) const
{
  const auto& axes = FACE_AXES[static_cast<std::size_t>(std::clamp(cell.face, 0, 5))];
  const double alpha = -QUARTER_PI + (double(cell.i) + a) * mStepRad;
  const double beta = -QUARTER_PI + (double(cell.j) + b) * mStepRad;
  return glm::normalize(axes[0] + std::tan(alpha) * axes[1] + std::tan(beta) * axes[2]);
}

double CubeSphereGrid::cellSolidAngle(const CubeSphereCell& cell) const
{
  const double x0 = std::tan(-QUARTER_PI + double(cell.i) * mStepRad);
  const double x1 = std::tan(-QUARTER_PI + double(cell.i + 1) * mStepRad);
  const double y0 = std::tan(-QUARTER_PI + double(cell.j) * mStepRad);
  const double y1 = std::tan(-QUARTER_PI + double(cell.j + 1) * mStepRad);
  return cornerSolidAngle(x1, y1) - cornerSolidAngle(x0, y1) - cornerSolidAngle(x1, y0) +
         cornerSolidAngle(x0, y0);
}

CubeSphereGrid::FaceRange CubeSphereGrid::faceRange(int face, const SphericalCap& cap) const
{
  const auto& axes = FACE_AXES[static_cast<std::size_t>(face)];
  FaceRange r;
  // alpha is the azimuth about v (in the n, u plane); beta the azimuth about u (n, v plane).
  angleRange(cap, axes[2], axes[0], axes[1], mStepRad, mCellsPerEdge, r.i0, r.i1);
  if (r.i1 < r.i0)
  {
    return r;
  }
  angleRange(cap, axes[1], axes[0], axes[2], mStepRad, mCellsPerEdge, r.j0, r.j1);
  return r;
}

std::int64_t CubeSphereGrid::countCellsNear(const SphericalCap& cap) const
{
  std::int64_t total = 0;
  for (int face = 0; face < 6; ++face)
  {
    const FaceRange r = faceRange(face, cap);
    if (r.i1 >= r.i0 && r.j1 >= r.j0)
    {
      total += (r.i1 - r.i0 + 1) * (r.j1 - r.j0 + 1);
    }
  }
  return total;
}

void CubeSphereGrid::forEachCellNear(const SphericalCap& cap,
  const std::function<void(const CubeSphereCell&)>& visit) const
{
  for (int face = 0; face < 6; ++face)
  {
    const FaceRange r = faceRange(face, cap);
    for (std::int64_t j = r.j0; j <= r.j1; ++j)
    {
      for (std::int64_t i = r.i0; i <= r.i1; ++i)
      {
        visit(CubeSphereCell{ face, i, j });
      }
    }
  }
}

} // namespace cloudlayer
