#include "cloudlayer/DensityField.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <string>

#include <glm/geometric.hpp>

#include "cloudlayer/Errors.h"

namespace cloudlayer
{

namespace
{
void validateSettings(const DensityFieldSettings& s)
{
  if (!(s.cutoffSigmas >= 3.0 && s.cutoffSigmas <= 8.0))
  {
    throw InputError("density field: cutoff: expected a number of sigmas in [3, 8], found " +
                     std::to_string(s.cutoffSigmas));
  }
  if (!(s.cellFraction >= 0.25 && s.cellFraction <= 64.0))
  {
    throw InputError("density field: cell fraction: expected a number in [0.25, 64], found " +
                     std::to_string(s.cellFraction));
  }
  if (!(s.maxCells >= 1 && s.maxCells <= (std::size_t(1) << 28)))
  {
    throw InputError(
      "density field: max cells: expected 1..2^28, found " + std::to_string(s.maxCells));
  }
  if (!(s.maxEntries >= 1 && s.maxEntries <= (std::size_t(1) << 31)))
  {
    throw InputError(
      "density field: max entries: expected 1..2^31, found " + std::to_string(s.maxEntries));
  }
}

// Cell index range [first, last] along one axis that the interval [a, b] (grid units) touches.
void cellRange(double a, double b, std::size_t n, std::size_t& first, std::size_t& last)
{
  const double top = double(n - 1);
  first = std::size_t(std::clamp(std::floor(a), 0.0, top));
  last = std::size_t(std::clamp(std::floor(b), 0.0, top));
}

// The float at or above v (majorants must not round down).
float roundUp(double v)
{
  float f = float(v);
  if (double(f) < v)
  {
    f = std::nextafter(f, std::numeric_limits<float>::infinity());
  }
  return f;
}
} // namespace

DensityField::DensityField(const Particles& particles, const DensityFieldSettings& settings)
  : mSettings(settings)
{
  validateParticles(particles);
  validateSettings(settings);
  const double c = settings.cutoffSigmas;
  std::vector<double> sigmas;
  glm::dvec3 lo(INFINITY);
  glm::dvec3 hi(-INFINITY);
  for (std::size_t k = 0; k < particles.size(); ++k)
  {
    if (!(particles.tau[k] > 0.0f))
    {
      continue;
    }
    const double s = double(particles.radiusM[k]) * double(SIGMA_PER_RADIUS);
    const double r = c * s;
    Packed p;
    p.cx = particles.centre[k].x;
    p.cy = particles.centre[k].y;
    p.cz = particles.centre[k].z;
    p.cut2 = float(r * r);
    p.inv2s2 = 1.0 / (2.0 * s * s);
    p.amplitude = double(particles.tau[k]) / (s * std::sqrt(2.0 * std::numbers::pi));
    for (int ch = 0; ch < 3; ++ch)
    {
      p.tint[ch] = particles.albedo[k] * particles.colour[k][ch];
    }
    const glm::dvec3 centre(particles.centre[k]);
    lo = glm::min(lo, centre - r);
    hi = glm::max(hi, centre + r);
    mParticles.push_back(p);
    sigmas.push_back(s);
  }
  if (mParticles.empty())
  {
    return;
  }
  if (mParticles.size() >= std::numeric_limits<std::uint32_t>::max())
  {
    throw InputError("density field: expected fewer than 2^32 particles");
  }
  std::nth_element(
    sigmas.begin(), sigmas.begin() + std::ptrdiff_t(sigmas.size() / 2), sigmas.end());
  double h = settings.cellFraction * sigmas[sigmas.size() / 2];
  const glm::dvec3 extent = hi - lo;
  // Grow h until the cells and the references fit.
  for (int pass = 0; pass < 200; ++pass)
  {
    double count = 1.0;
    for (int i = 0; i < 3; ++i)
    {
      mDims[i] = std::size_t(std::max(1.0, std::ceil(extent[i] / h)));
      count *= double(mDims[i]);
    }
    if (count > double(settings.maxCells))
    {
      h *= std::cbrt(count / double(settings.maxCells)) * 1.001;
      continue;
    }
    double refs = 0.0;
    for (const Packed& p : mParticles)
    {
      const double r = std::sqrt(double(p.cut2));
      const glm::dvec3 pc(p.cx, p.cy, p.cz);
      double n = 1.0;
      for (int i = 0; i < 3; ++i)
      {
        std::size_t a = 0, b = 0;
        cellRange((pc[i] - r - lo[i]) / h, (pc[i] + r - lo[i]) / h, mDims[i], a, b);
        n *= double(b - a + 1);
      }
      refs += n; // an upper bound: the sphere test below drops corner cells
    }
    if (refs > double(settings.maxEntries))
    {
      h *= 1.26;
      continue;
    }
    break;
  }
  mLo = lo;
  mCell = h;
  const std::size_t nx = mDims[0];
  const std::size_t ny = mDims[1];
  const std::size_t nz = mDims[2];
  const std::size_t cellCount = nx * ny * nz;

  // Visits every cell whose box the cut sphere of p reaches, with the squared distance from c_k
  // to the box.
  const auto forCells = [&](const Packed& p, auto&& visit)
  {
    const double r = std::sqrt(double(p.cut2));
    const glm::dvec3 pc(p.cx, p.cy, p.cz);
    std::size_t a[3], b[3];
    for (int i = 0; i < 3; ++i)
    {
      cellRange((pc[i] - r - lo[i]) / h, (pc[i] + r - lo[i]) / h, mDims[i], a[i], b[i]);
    }
    const auto axisGap = [&](int axis, std::size_t cell)
    {
      const double c0 = lo[axis] + double(cell) * h;
      const double c1 = c0 + h;
      const double d = pc[axis] < c0 ? c0 - pc[axis] : (pc[axis] > c1 ? pc[axis] - c1 : 0.0);
      return d * d;
    };
    for (std::size_t i = a[0]; i <= b[0]; ++i)
    {
      const double gx = axisGap(0, i);
      for (std::size_t j = a[1]; j <= b[1]; ++j)
      {
        const double gxy = gx + axisGap(1, j);
        if (gxy > double(p.cut2))
        {
          continue;
        }
        for (std::size_t k = a[2]; k <= b[2]; ++k)
        {
          const double g = gxy + axisGap(2, k);
          if (g <= double(p.cut2))
          {
            visit((i * ny + j) * nz + k, g);
          }
        }
      }
    }
  };

  std::vector<std::uint32_t> counts(cellCount + 1, 0);
  for (const Packed& p : mParticles)
  {
    forCells(p, [&](std::size_t cell, double) { ++counts[cell + 1]; });
  }
  mStart.assign(cellCount + 1, 0);
  for (std::size_t i = 0; i < cellCount; ++i)
  {
    mStart[i + 1] = mStart[i] + counts[i + 1];
  }
  mEntries.assign(mStart[cellCount], 0);
  std::vector<double> majorant(cellCount, 0.0);
  std::vector<std::uint32_t> fill(mStart.begin(), mStart.end() - 1);
  for (std::size_t k = 0; k < mParticles.size(); ++k)
  {
    const Packed& p = mParticles[k];
    forCells(p,
      [&](std::size_t cell, double gap2)
      {
        mEntries[fill[cell]++] = std::uint32_t(k);
        majorant[cell] += p.amplitude * std::exp(-gap2 * p.inv2s2);
      });
  }
  mMajorant.resize(cellCount);
  for (std::size_t i = 0; i < cellCount; ++i)
  {
    // 1e-9 covers the rounding of the sums; roundUp the conversion to float.
    mMajorant[i] = roundUp(majorant[i] * (1.0 + 1e-9));
    mMaxMajorant = std::max(mMaxMajorant, double(mMajorant[i]));
  }
}

glm::dvec3 DensityField::hi() const
{
  return mLo + mCell * glm::dvec3(double(mDims[0]), double(mDims[1]), double(mDims[2]));
}

std::size_t DensityField::cellIndex(const glm::dvec3& x, bool& inside) const
{
  inside = false;
  if (mParticles.empty())
  {
    return 0;
  }
  std::size_t idx[3];
  for (int a = 0; a < 3; ++a)
  {
    const double g = (x[a] - mLo[a]) / mCell;
    const double n = double(mDims[a]);
    if (!(g >= 0.0 && g <= n))
    {
      return 0;
    }
    idx[a] = std::min(std::size_t(g), mDims[a] - 1);
  }
  inside = true;
  return (idx[0] * mDims[1] + idx[1]) * mDims[2] + idx[2];
}

double DensityField::sigma(const glm::dvec3& x) const
{
  return sample(x).sigma;
}

DensitySample DensityField::sample(const glm::dvec3& x) const
{
  DensitySample out;
  bool inside = false;
  const std::size_t cell = cellIndex(x, inside);
  if (!inside)
  {
    return out;
  }
  double sigma = 0.0;
  double r = 0.0;
  double g = 0.0;
  double b = 0.0;
  for (std::uint32_t e = mStart[cell]; e < mStart[cell + 1]; ++e)
  {
    const Packed& p = mParticles[mEntries[e]];
    const double dx = x.x - double(p.cx);
    const double dy = x.y - double(p.cy);
    const double dz = x.z - double(p.cz);
    const double r2 = dx * dx + dy * dy + dz * dz;
    if (r2 >= double(p.cut2))
    {
      continue;
    }
    const double v = p.amplitude * std::exp(-r2 * p.inv2s2);
    sigma += v;
    r += v * double(p.tint[0]);
    g += v * double(p.tint[1]);
    b += v * double(p.tint[2]);
  }
  out.sigma = sigma;
  out.scattering = { r, g, b };
  return out;
}

double DensityField::majorant(const glm::dvec3& x) const
{
  bool inside = false;
  const std::size_t cell = cellIndex(x, inside);
  return inside ? double(mMajorant[cell]) : 0.0;
}

bool DensityField::clip(const glm::dvec3& o, const glm::dvec3& d, double& t0, double& t1) const
{
  t0 = 0.0;
  t1 = INFINITY;
  if (mParticles.empty())
  {
    return false;
  }
  const glm::dvec3 top = hi();
  for (int a = 0; a < 3; ++a)
  {
    if (d[a] == 0.0)
    {
      if (o[a] < mLo[a] || o[a] > top[a])
      {
        return false;
      }
      continue;
    }
    double ta = (mLo[a] - o[a]) / d[a];
    double tb = (top[a] - o[a]) / d[a];
    if (ta > tb)
    {
      std::swap(ta, tb);
    }
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
  }
  return t0 < t1;
}

MajorantWalk::MajorantWalk(const DensityField& field,
  const glm::dvec3& origin,
  const glm::dvec3& direction,
  double tMax)
  : mField(&field)
{
  double t0 = 0.0;
  double t1 = 0.0;
  if (!field.clip(origin, direction, t0, t1))
  {
    return;
  }
  t1 = std::min(t1, tMax);
  if (!(t0 < t1))
  {
    return;
  }
  mActive = true;
  mT = t0;
  mTEnd = t1;
  const double h = field.mCell;
  // The cell holding the ray's point in the middle of its first stretch inside the grid is found
  // from the entry point nudged along the ray (clamped, so that rounding cannot leave the grid).
  const glm::dvec3 p = origin + direction * (t0 + 1e-9 * std::min(h, t1 - t0));
  for (int a = 0; a < 3; ++a)
  {
    const double g = std::clamp((p[a] - field.mLo[a]) / h, 0.0, double(field.mDims[a]) - 0.5);
    mCell[a] = (long long)(g);
    const double d = direction[a];
    if (d > 0.0)
    {
      mStep[a] = 1;
      mTNext[a] = (field.mLo[a] + double(mCell[a] + 1) * h - origin[a]) / d;
      mTDelta[a] = h / d;
    }
    else if (d < 0.0)
    {
      mStep[a] = -1;
      mTNext[a] = (field.mLo[a] + double(mCell[a]) * h - origin[a]) / d;
      mTDelta[a] = -h / d;
    }
    else
    {
      mStep[a] = 0;
      mTNext[a] = INFINITY;
      mTDelta[a] = INFINITY;
    }
  }
}

bool MajorantWalk::next(double& t0, double& t1, double& majorant)
{
  if (!mActive)
  {
    return false;
  }
  int axis = 0;
  if (mTNext[1] < mTNext[axis])
  {
    axis = 1;
  }
  if (mTNext[2] < mTNext[axis])
  {
    axis = 2;
  }
  t0 = mT;
  t1 = std::max(t0, std::min(mTNext[axis], mTEnd));
  const std::size_t cell =
    (std::size_t(mCell[0]) * mField->mDims[1] + std::size_t(mCell[1])) * mField->mDims[2] +
    std::size_t(mCell[2]);
  majorant = double(mField->mMajorant[cell]);
  mT = t1;
  if (t1 >= mTEnd)
  {
    mActive = false;
    return true;
  }
  mCell[axis] += mStep[axis];
  mTNext[axis] += mTDelta[axis];
  if (mCell[axis] < 0 || mCell[axis] >= (long long)(mField->mDims[axis]))
  {
    mActive = false;
  }
  return true;
}

} // namespace cloudlayer
