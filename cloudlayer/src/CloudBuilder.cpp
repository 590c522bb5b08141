#include "cloudlayer/CloudBuilder.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "cloudlayer/Random.h"

// Bit-identical results on every platform need every operation to round the same way: only
// +, -, *, / and sqrt (IEEE-754, correctly rounded) on doubles, never exp/log/pow/sin (libm
// differs by an ulp between platforms), and no fused multiply-add contraction. And every random
// draw in a statement of its own: the order in which function arguments are evaluated is
// unspecified (GCC and Clang differ), so two draws in one call would swap between compilers.
#if defined(__clang__)
#pragma STDC FP_CONTRACT OFF
#endif

namespace cloudlayer
{

namespace
{

// The shape model. A cloud type builds an envelope: a union of ellipsoids ("blobs", each
// rotated about z), or for stratus a sheet. Particles are placed uniformly in the envelope;
// each gets a profile in (0, 1] (1 in the core, low at the edges and, for cumuliform clouds,
// low near the base, since liquid water grows with height above the condensation level), and
// from it its radius (smaller at the edges) and its optical depth (thinner at the edges).
// Optical depths are calibrated so that the core's extinction is a real cloud's
// (coreExtinctionPerM): the volume integral of particle k's density is tau_k * 2 pi s_k^2, and
// the particles share the envelope's volume V, so n * tau * 2 pi s^2 = extinction.

constexpr double PI = 3.14159265358979323846;
constexpr std::size_t MAX_PARTICLES = 5000000;

// Streams of one seed: the shape, the particles, and the pilot that measures the volume.
constexpr std::uint64_t SHAPE_STREAM = 1;
constexpr std::uint64_t PARTICLE_STREAM = 2;
constexpr std::uint64_t VOLUME_STREAM = 3;
constexpr int VOLUME_SAMPLES = 8192; // the volume to about 1.5%

// Mean particle radius in units of the mean particle spacing (V / N)^(1/3): s = 0.8 spacing
// overlaps neighbours enough for a smooth field, yet keeps the lumps of the envelope.
constexpr double RADIUS_PER_SPACING = 1.6;

// Single-scattering albedo (visible) of the particles: water droplets and ice crystals. Below
// the real ~0.9999 on purpose (the paper's model has no higher orders of scattering).
constexpr double WATER_ALBEDO = 0.955;
constexpr double ICE_ALBEDO = 0.975;
constexpr double ALBEDO_JITTER = 0.02;

struct Blob
{
  glm::dvec3 centre{ 0.0 };
  glm::dvec3 semiAxesM{ 1.0 }; ///< along the heading, across it, up
  double cosHeading = 1.0;
  double sinHeading = 0.0;
  double weight = 1.0; ///< peak profile (core 1)
  double albedo = WATER_ALBEDO;
};

// The stratus sheet: a superellipse outline |x/a|^4 + |y/b|^4 <= 1, a flat base at z = 0 and a
// gently undulating top (radial bumps) that thins to nothing at the outline.
struct Bump
{
  double x = 0.0;
  double y = 0.0;
  double radiusM = 1.0;
  double amplitude = 0.0; ///< relative change of the thickness at the bump's centre
};

struct Sheet
{
  double halfLengthM = 1.0;
  double halfWidthM = 1.0;
  double thicknessM = 1.0;
  std::vector<Bump> bumps;
};

struct Sample
{
  glm::dvec3 p{ 0.0 };
  double profile = 1.0; ///< in (0, 1]: the envelope's falloff (core 1, edge ~0.2)
  double albedo = WATER_ALBEDO;
};

double sq(double x)
{
  return x * x;
}

// Cube root by Newton's method (std::cbrt is not correctly rounded everywhere). v > 0.
double portableCbrt(double v)
{
  int exponent = 0;
  std::frexp(v, &exponent);                 // exact
  double x = std::ldexp(1.0, exponent / 3); // within a factor 4 of the root
  for (int i = 0; i < 100; ++i)
  {
    const double next = (2.0 * x + v / (x * x)) / 3.0;
    if (next == x)
    {
      break;
    }
    x = next;
  }
  return x;
}

class Shape
{
public:
  std::vector<Blob> blobs;
  bool isSheet = false;
  Sheet sheet;
  double coreExtinctionPerM = 0.05;
  bool flatBase = true;         ///< no particle centre below z = 0, radii shrink near it
  double gradientHeightM = 0.0; ///< > 0: profile grows from 0.55 at the base to 1 at this height
  double maxRadiusM = 1e9;
  double cosHeading = 1.0; ///< of the whole cloud (the sheet's rotation)
  double sinHeading = 0.0;

  void addBlob(const glm::dvec3& centre,
    const glm::dvec3& semiAxesM,
    double weight,
    double albedo = WATER_ALBEDO,
    double blobCos = 1.0,
    double blobSin = 0.0)
  {
    Blob b;
    b.centre = centre;
    b.semiAxesM = semiAxesM;
    b.weight = weight;
    b.albedo = albedo;
    b.cosHeading = blobCos;
    b.sinHeading = blobSin;
    blobs.push_back(b);
  }

  /// Rotates the whole cloud about z (the wind direction).
  void rotate(double c, double s)
  {
    for (Blob& b : blobs)
    {
      const double x = c * b.centre.x - s * b.centre.y;
      const double y = s * b.centre.x + c * b.centre.y;
      b.centre.x = x;
      b.centre.y = y;
      const double bc = c * b.cosHeading - s * b.sinHeading;
      const double bs = s * b.cosHeading + c * b.sinHeading;
      b.cosHeading = bc;
      b.sinHeading = bs;
    }
    const double hc = c * cosHeading - s * sinHeading;
    const double hs = s * cosHeading + c * sinHeading;
    cosHeading = hc;
    sinHeading = hs;
  }

  void prepare();
  double proposalVolume() const { return mProposalVolume; }
  /// Proposes a point uniform in the envelope; false when this proposal was rejected.
  bool propose(Random& rng, Sample& out) const;

private:
  bool proposeBlobs(Random& rng, Sample& out) const;
  bool proposeSheet(Random& rng, Sample& out) const;
  double sheetTopM(double x, double y, double e) const;

  std::vector<double> mCumulativeVolume;
  std::vector<glm::dvec3> mInverseSemiAxes;
  double mProposalVolume = 0.0;
  // A grid of cubic cells over the blobs' bounds, listing the blobs whose box overlaps each.
  glm::dvec3 mGridOrigin{ 0.0 };
  int mGridCount[3] = { 1, 1, 1 };
  double mGridInverseCell = 1.0;
  std::size_t cellIndex(const glm::dvec3& p) const
  {
    std::size_t index = 0;
    for (int a = 2; a >= 0; --a)
    {
      const int c = std::clamp(
        static_cast<int>((p[a] - mGridOrigin[a]) * mGridInverseCell), 0, mGridCount[a] - 1);
      index = index * std::size_t(mGridCount[a]) + std::size_t(c);
    }
    return index;
  }
  std::vector<std::vector<std::uint32_t>> mCells;
};

void Shape::prepare()
{
  if (isSheet)
  {
    mProposalVolume = 4.0 * sheet.halfLengthM * sheet.halfWidthM * 1.5 * sheet.thicknessM;
    return;
  }
  mCumulativeVolume.clear();
  mInverseSemiAxes.clear();
  double total = 0.0;
  glm::dvec3 lo(1e300);
  glm::dvec3 hi(-1e300);
  std::vector<glm::dvec3> boxLo;
  std::vector<glm::dvec3> boxHi;
  for (const Blob& b : blobs)
  {
    total += 4.0 / 3.0 * PI * b.semiAxesM.x * b.semiAxesM.y * b.semiAxesM.z;
    mCumulativeVolume.push_back(total);
    mInverseSemiAxes.push_back(1.0 / b.semiAxesM);
    // Half extents of the blob's bounding box (rotated about z only).
    const glm::dvec3 e(
      std::sqrt(sq(b.semiAxesM.x * b.cosHeading) + sq(b.semiAxesM.y * b.sinHeading)),
      std::sqrt(sq(b.semiAxesM.x * b.sinHeading) + sq(b.semiAxesM.y * b.cosHeading)),
      b.semiAxesM.z);
    boxLo.push_back(b.centre - e);
    boxHi.push_back(b.centre + e);
    lo = glm::min(lo, b.centre - e);
    hi = glm::max(hi, b.centre + e);
  }
  mProposalVolume = total;
  // About four cells per blob, at most 64 along an axis.
  const glm::dvec3 size = hi - lo + glm::dvec3(1e-6);
  const double cell =
    std::max(portableCbrt(size.x * size.y * size.z / (4.0 * double(blobs.size()))),
      std::max(size.x, std::max(size.y, size.z)) / 64.0);
  mGridOrigin = lo;
  mGridInverseCell = 1.0 / cell;
  std::size_t cells = 1;
  for (int a = 0; a < 3; ++a)
  {
    mGridCount[a] = std::clamp(static_cast<int>(size[a] / cell) + 1, 1, 64);
    cells *= std::size_t(mGridCount[a]);
  }
  mCells.assign(cells, {});
  for (std::size_t i = 0; i < blobs.size(); ++i)
  {
    int c0[3];
    int c1[3];
    for (int a = 0; a < 3; ++a)
    {
      c0[a] = std::clamp(
        static_cast<int>((boxLo[i][a] - lo[a]) * mGridInverseCell), 0, mGridCount[a] - 1);
      c1[a] = std::clamp(
        static_cast<int>((boxHi[i][a] - lo[a]) * mGridInverseCell), 0, mGridCount[a] - 1);
    }
    for (int cz = c0[2]; cz <= c1[2]; ++cz)
    {
      for (int cy = c0[1]; cy <= c1[1]; ++cy)
      {
        for (int cx = c0[0]; cx <= c1[0]; ++cx)
        {
          const std::size_t index =
            (std::size_t(cz) * std::size_t(mGridCount[1]) + std::size_t(cy)) *
              std::size_t(mGridCount[0]) +
            std::size_t(cx);
          mCells[index].push_back(static_cast<std::uint32_t>(i));
        }
      }
    }
  }
}

bool Shape::propose(Random& rng, Sample& out) const
{
  return isSheet ? proposeSheet(rng, out) : proposeBlobs(rng, out);
}

bool Shape::proposeBlobs(Random& rng, Sample& out) const
{
  // Pick a blob by volume, a point uniform in it, and keep it with probability 1 / (number of
  // blobs holding it): uniform over the union.
  const double u = rng.uniform() * mProposalVolume;
  const auto it = std::upper_bound(mCumulativeVolume.begin(), mCumulativeVolume.end(), u);
  const std::size_t index =
    std::min(std::size_t(it - mCumulativeVolume.begin()), mCumulativeVolume.size() - 1);
  const Blob& picked = blobs[index];
  double bx = 0.0;
  double by = 0.0;
  double bz = 0.0;
  rng.unitBall(bx, by, bz);
  bx *= picked.semiAxesM.x;
  by *= picked.semiAxesM.y;
  bz *= picked.semiAxesM.z;
  const glm::dvec3 p(picked.centre.x + picked.cosHeading * bx - picked.sinHeading * by,
    picked.centre.y + picked.sinHeading * bx + picked.cosHeading * by,
    picked.centre.z + bz);
  const double accept = rng.uniform();
  if (flatBase && p.z < 0.0)
  {
    return false;
  }
  const std::vector<std::uint32_t>& cell = mCells[cellIndex(p)];
  int holding = 0;
  double best = 0.0;
  double albedo = picked.albedo;
  for (const std::uint32_t i : cell)
  {
    const Blob& b = blobs[i];
    const glm::dvec3 d = p - b.centre;
    const double lx = (b.cosHeading * d.x + b.sinHeading * d.y) * mInverseSemiAxes[i].x;
    const double ly = (b.cosHeading * d.y - b.sinHeading * d.x) * mInverseSemiAxes[i].y;
    const double lz = d.z * mInverseSemiAxes[i].z;
    const double q2 = lx * lx + ly * ly + lz * lz;
    if (q2 <= 1.0)
    {
      ++holding;
      const double profile = b.weight * (1.0 - 0.8 * q2);
      if (profile > best)
      {
        best = profile;
        albedo = b.albedo;
      }
    }
  }
  if (holding > 1 && accept * double(holding) >= 1.0)
  {
    return false;
  }
  out.p = p;
  out.profile = std::max(best, 0.05);
  out.albedo = albedo;
  return true;
}

double Shape::sheetTopM(double x, double y, double e) const
{
  double relative = 1.0;
  for (const Bump& b : sheet.bumps)
  {
    const double d2 = (sq(x - b.x) + sq(y - b.y)) / sq(b.radiusM);
    if (d2 < 1.0)
    {
      relative += b.amplitude * sq(1.0 - d2);
    }
  }
  // Thins to nothing over the outermost part of the outline.
  const double taper = std::min(1.0, std::sqrt(3.0 * (1.0 - e)));
  return sheet.thicknessM * relative * taper;
}

bool Shape::proposeSheet(Random& rng, Sample& out) const
{
  const double x = rng.uniform(-sheet.halfLengthM, sheet.halfLengthM);
  const double y = rng.uniform(-sheet.halfWidthM, sheet.halfWidthM);
  const double z = rng.uniform(0.0, 1.5 * sheet.thicknessM);
  const double e = sq(sq(x / sheet.halfLengthM)) + sq(sq(y / sheet.halfWidthM));
  if (!(e < 1.0))
  {
    return false;
  }
  const double top = sheetTopM(x, y, e);
  if (!(z < top))
  {
    return false;
  }
  out.p = glm::dvec3(cosHeading * x - sinHeading * y, sinHeading * x + cosHeading * y, z);
  // Uniform inside, a little thinner towards the top and at the outline.
  out.profile = std::max(0.05, std::min(1.0, 5.0 * (1.0 - e)) * (1.0 - 0.3 * sq(z / top)));
  out.albedo = WATER_ALBEDO;
  return true;
}

// ---- the cloud types -------------------------------------------------------------------------

// A point on the upper part of an ellipsoid's surface (dir.z >= minZ of the unit direction).
glm::dvec3 onUpperSurface(Random& rng,
  const glm::dvec3& centre,
  const glm::dvec3& semi,
  double minZ)
{
  for (;;)
  {
    double x = 0.0;
    double y = 0.0;
    double z = 0.0;
    rng.unitBall(x, y, z);
    const double r2 = x * x + y * y + z * z;
    if (r2 < 1e-4)
    {
      continue;
    }
    const double r = std::sqrt(r2);
    if (z / r >= minZ)
    {
      return centre + glm::dvec3(x / r, y / r, z / r) * semi;
    }
  }
}

// Cauliflower turrets: `count` rounded blobs on the upper surface of `dome`, each with a few
// smaller bumps on its own top (two generations of metaballs).
void addCauliflower(Shape& shape,
  Random& rng,
  const glm::dvec3& domeCentre,
  const glm::dvec3& domeSemi,
  int count,
  double radiusLo,
  double radiusHi,
  double minZ,
  double weight,
  double albedo = WATER_ALBEDO)
{
  for (int i = 0; i < count; ++i)
  {
    const glm::dvec3 c = onUpperSurface(rng, domeCentre, domeSemi, minZ);
    const double rho = rng.uniform(radiusLo, radiusHi);
    const glm::dvec3 semi(rho, rho, rho * rng.uniform(0.85, 1.1));
    shape.addBlob(c, semi, weight, albedo);
    const int children = 2 + int(rng.below(2));
    for (int k = 0; k < children; ++k)
    {
      const glm::dvec3 cc = onUpperSurface(rng, c, semi * 0.85, 0.2);
      const double rc = rho * rng.uniform(0.4, 0.55);
      shape.addBlob(cc, glm::dvec3(rc, rc, rc * rng.uniform(0.85, 1.1)), weight * 0.9, albedo);
    }
  }
}

// Side turrets around a vertical tower whose horizontal semi-axis at height z is towerSemi(z).
template<typename F>
void addSideTurrets(Shape& shape,
  Random& rng,
  int count,
  double zLo,
  double zHi,
  double radiusLo,
  double radiusHi,
  F towerSemi,
  double weight)
{
  for (int i = 0; i < count; ++i)
  {
    const double z = rng.uniform(zLo, zHi);
    double c = 1.0;
    double s = 0.0;
    rng.unitCircle(c, s);
    const glm::dvec2 semi = towerSemi(z);
    const double rho = rng.uniform(radiusLo, radiusHi);
    shape.addBlob(glm::dvec3(c * semi.x * 0.8, s * semi.y * 0.8, z),
      glm::dvec3(rho, rho, rho * rng.uniform(0.9, 1.3)),
      weight);
  }
}

// Leans the cloud downwind (+x before the heading is applied): x += shear * z.
void applyShear(Shape& shape, double shear)
{
  for (Blob& b : shape.blobs)
  {
    b.centre.x += shear * b.centre.z;
  }
}

// Cumulus humilis: fair-weather cumulus, wider than tall (~0.6-1 km wide, 0.2-0.45 km tall), a
// flat base and a low dome with a few bumps.
void buildHumilis(Shape& shape, Random& rng)
{
  const double w = 700.0 * rng.uniform(0.8, 1.2);
  const double d = w * rng.uniform(0.7, 0.9);
  const double h = w * rng.uniform(0.35, 0.5);
  shape.addBlob({ 0.0, 0.0, 0.05 * h }, { 0.5 * w, 0.5 * d, 0.8 * h }, 1.0);
  const int bumps = 3 + int(rng.below(3));
  for (int i = 0; i < bumps; ++i)
  {
    const double x = rng.uniform(-0.25, 0.25) * w;
    const double y = rng.uniform(-0.2, 0.2) * d;
    const double rh = rng.uniform(0.18, 0.3) * w;
    const double rv = rng.uniform(0.35, 0.5) * h;
    const double top = h * rng.uniform(0.85, 1.0);
    const double depth = rh * rng.uniform(0.8, 1.0);
    shape.addBlob({ x, y, top - rv }, { rh, depth, rv }, 0.9);
  }
  shape.coreExtinctionPerM = 0.04;
  shape.gradientHeightM = 0.6 * h;
  shape.maxRadiusM = 0.35 * h;
  const double shear = rng.uniform(0.0, 0.1);
  applyShear(shape, shear);
}

// Cumulus mediocris: ~1 km across and about as tall, a flat base, a domed cauliflower top
// (turrets, each with smaller bumps, over a central body).
void buildMediocris(Shape& shape, Random& rng)
{
  const double w = 1000.0 * rng.uniform(0.85, 1.15);
  const double d = w * rng.uniform(0.8, 0.95);
  const double h = w * rng.uniform(0.85, 1.1);
  shape.addBlob({ 0.0, 0.0, 0.12 * h }, { 0.45 * w, 0.45 * d, 0.32 * h }, 1.0);
  shape.addBlob({ 0.0, 0.0, 0.42 * h }, { 0.34 * w, 0.34 * d, 0.36 * h }, 1.0);
  const int turrets = 7 + int(rng.below(4));
  addCauliflower(shape,
    rng,
    { 0.0, 0.0, 0.4 * h },
    { 0.27 * w, 0.27 * d, 0.35 * h },
    turrets,
    0.15 * w,
    0.24 * w,
    -0.1,
    0.9);
  shape.coreExtinctionPerM = 0.05;
  shape.gradientHeightM = 0.5 * h;
  shape.maxRadiusM = 0.12 * w;
  const double shear = rng.uniform(0.0, 0.15);
  applyShear(shape, shear);
}

// Cumulus congestus: towering, 2.3-3.6 km tall and 1.1-2.2 km wide: a tower of stacked
// ellipsoids tapering upwards, side turrets, a cauliflower top, leaning with the shear.
void buildCongestus(Shape& shape, Random& rng)
{
  const double h = 2800.0 * rng.uniform(0.8, 1.2);
  const double w = h * rng.uniform(0.5, 0.65);
  const double d = w * rng.uniform(0.8, 0.95);
  shape.addBlob({ 0.0, 0.0, 0.05 * h }, { 0.5 * w, 0.5 * d, 0.15 * h }, 1.0);
  for (int j = 0; j < 5; ++j)
  {
    const double f = (0.42 - 0.04 * j) * rng.uniform(0.9, 1.05);
    shape.addBlob({ 0.0, 0.0, (0.12 + 0.13 * j) * h }, { f * w, f * d, 0.16 * h }, 1.0);
  }
  const int sideTurrets = 10 + int(rng.below(5));
  addSideTurrets(
    shape,
    rng,
    sideTurrets,
    0.2 * h,
    0.7 * h,
    0.12 * w,
    0.2 * w,
    [&](double z)
    {
      const double f = 0.42 - 0.04 * std::clamp((z / h - 0.12) / 0.13, 0.0, 4.0);
      return glm::dvec2(f * w, f * d);
    },
    0.9);
  const int turrets = 8 + int(rng.below(4));
  addCauliflower(shape,
    rng,
    { 0.0, 0.0, 0.72 * h },
    { 0.27 * w, 0.27 * d, 0.14 * h },
    turrets,
    0.12 * w,
    0.2 * w,
    0.0,
    0.9);
  shape.coreExtinctionPerM = 0.06;
  shape.gradientHeightM = 0.5 * h;
  shape.maxRadiusM = 0.1 * w;
  const double shear = rng.uniform(0.1, 0.25);
  applyShear(shape, shear);
}

// Cumulonimbus (capillatus incus): 8.5-12 km tall, a tower 4-6 km wide with side turrets, and
// an ice anvil 1-2 km thick spreading 10-15 km downwind at the tropopause, with an overshooting
// top above it.
void buildCumulonimbus(Shape& shape, Random& rng)
{
  const double h = 10000.0 * rng.uniform(0.85, 1.2);
  const double w = rng.uniform(4000.0, 6000.0);
  const double d = w * rng.uniform(0.8, 0.95);
  shape.addBlob({ 0.0, 0.0, 0.03 * h }, { 0.55 * w, 0.55 * d, 0.1 * h }, 1.0);
  for (int j = 0; j < 7; ++j)
  {
    const double f = (0.42 - 0.02 * j) * rng.uniform(0.9, 1.05);
    shape.addBlob({ 0.0, 0.0, (0.08 + 0.1 * j) * h },
      { f * w, f * d, 0.1 * h },
      1.0,
      j >= 5 ? ICE_ALBEDO : WATER_ALBEDO);
  }
  const int sideTurrets = 14 + int(rng.below(7));
  addSideTurrets(
    shape,
    rng,
    sideTurrets,
    0.1 * h,
    0.7 * h,
    0.1 * w,
    0.16 * w,
    [&](double z)
    {
      const double f = 0.42 - 0.02 * std::clamp((z / h - 0.08) / 0.1, 0.0, 6.0);
      return glm::dvec2(f * w, f * d);
    },
    0.9);
  // The neck below the anvil, the anvil and its lobes, the overshooting top.
  shape.addBlob({ 0.0, 0.0, 0.76 * h }, { 0.35 * w, 0.35 * d, 0.12 * h }, 0.8, ICE_ALBEDO);
  const double anvilZ = 0.85 * h;
  const double anvilHalfThickness = rng.uniform(0.06, 0.09) * h;
  const double anvilLength = rng.uniform(5000.0, 7500.0);
  const double anvilWidth = rng.uniform(3500.0, 5000.0);
  const double anvilOffset = 0.45 * anvilLength;
  // Thickest near the tower, thinning downwind.
  shape.addBlob({ 0.15 * anvilLength, 0.0, anvilZ },
    { 0.55 * anvilLength, 0.8 * anvilWidth, 1.3 * anvilHalfThickness },
    0.3,
    ICE_ALBEDO);
  shape.addBlob({ anvilOffset, 0.0, anvilZ + 0.2 * anvilHalfThickness },
    { anvilLength, anvilWidth, 0.7 * anvilHalfThickness },
    0.2,
    ICE_ALBEDO);
  const int lobes = 6 + int(rng.below(4));
  for (int i = 0; i < lobes; ++i)
  {
    double c = 1.0;
    double s = 0.0;
    rng.unitCircle(c, s);
    const double reach = rng.uniform(0.5, 0.85);
    const double rh = rng.uniform(0.2, 0.35) * anvilLength;
    const double sag = rng.uniform(0.0, 0.3) * anvilHalfThickness;
    const double across = rh * rng.uniform(0.6, 0.9);
    const double thickness = anvilHalfThickness * rng.uniform(0.6, 1.0);
    shape.addBlob({ anvilOffset + c * reach * anvilLength, s * reach * anvilWidth, anvilZ - sag },
      { rh, across, thickness },
      0.2,
      ICE_ALBEDO,
      c,
      s);
  }
  shape.addBlob({ 0.0, 0.0, 0.9 * h }, { 0.25 * w, 0.25 * d, 0.1 * h }, 0.6, ICE_ALBEDO);
  shape.coreExtinctionPerM = 0.06;
  shape.gradientHeightM = 0.3 * h;
  shape.maxRadiusM = 0.06 * w;
}

// Stratocumulus: a layer 0.26-0.44 km thick and ~5 x 4 km of lumpy parallel rolls (each a chain
// of flattened blobs), thin bridges between the rolls, a few breaks, a flat base.
void buildStratocumulus(Shape& shape, Random& rng)
{
  const double length = 5000.0 * rng.uniform(0.9, 1.1);
  const double width = 4000.0 * rng.uniform(0.9, 1.1);
  const double t = 350.0 * rng.uniform(0.75, 1.25);
  const double spacing = t * rng.uniform(2.0, 2.6);
  const int rolls = std::max(1, static_cast<int>(width / spacing + 0.5));
  const auto inside = [&](double x, double y)
  { return sq(sq(2.0 * x / length)) + sq(sq(2.0 * y / width)) <= 1.0; };
  for (int j = 0; j < rolls; ++j)
  {
    const double y = -0.5 * width + spacing * (j + 0.5) + rng.uniform(-0.1, 0.1) * spacing;
    double x = -0.5 * length + rng.uniform(0.0, 0.3) * spacing;
    while (x < 0.5 * length)
    {
      const double a = spacing * rng.uniform(0.45, 0.7);
      const double yj = y + rng.uniform(-0.08, 0.08) * spacing;
      const bool gap = rng.uniform() < 0.08;
      const double across = spacing * rng.uniform(0.3, 0.42);
      const double up = t * rng.uniform(0.45, 0.6);
      const double weight = rng.uniform(0.7, 1.0);
      if (!gap && inside(x, yj))
      {
        shape.addBlob({ x, yj, 0.45 * t }, { a, across, up }, weight);
      }
      if (j + 1 < rolls && rng.uniform() < 0.4 && inside(x, y + 0.5 * spacing))
      {
        shape.addBlob({ x, y + 0.5 * spacing, 0.25 * t },
          { a, 0.35 * spacing, 0.3 * t * rng.uniform(0.8, 1.2) },
          0.35);
      }
      x += a * rng.uniform(1.0, 1.4);
    }
  }
  shape.coreExtinctionPerM = 0.04;
  shape.gradientHeightM = 0.8 * t;
  shape.maxRadiusM = 0.45 * t;
}

// Stratus: a flat, uniform sheet 0.22-0.38 km thick and ~8 x 7 km, a flat base, a gently
// undulating top thinning at the rounded outline.
void buildStratus(Shape& shape, Random& rng)
{
  shape.isSheet = true;
  shape.sheet.halfLengthM = 4000.0 * rng.uniform(0.9, 1.1);
  shape.sheet.halfWidthM = 3500.0 * rng.uniform(0.9, 1.1);
  shape.sheet.thicknessM = 300.0 * rng.uniform(0.75, 1.25);
  for (int i = 0; i < 8; ++i)
  {
    Bump b;
    b.x = rng.uniform(-1.0, 1.0) * shape.sheet.halfLengthM;
    b.y = rng.uniform(-1.0, 1.0) * shape.sheet.halfWidthM;
    b.radiusM = rng.uniform(800.0, 2000.0);
    b.amplitude = rng.uniform(-0.12, 0.12);
    shape.sheet.bumps.push_back(b);
  }
  shape.coreExtinctionPerM = 0.03;
  shape.maxRadiusM = 0.5 * shape.sheet.thicknessM;
}

// Altocumulus: a patch ~3 x 2.4 km of small cloudlets (90-220 m wide, roughly half as thick) on
// a jittered grid, sparser towards the patch's edge.
void buildAltocumulus(Shape& shape, Random& rng)
{
  const double length = 3000.0 * rng.uniform(0.85, 1.15);
  const double width = 2400.0 * rng.uniform(0.85, 1.15);
  const double g = rng.uniform(220.0, 320.0);
  const int nx = std::max(1, static_cast<int>(length / g));
  const int ny = std::max(1, static_cast<int>(width / g));
  for (int iy = 0; iy < ny; ++iy)
  {
    for (int ix = 0; ix < nx; ++ix)
    {
      const double x = (ix + 0.5 - 0.5 * nx) * g + rng.uniform(-0.25, 0.25) * g;
      const double y = (iy + 0.5 - 0.5 * ny) * g + rng.uniform(-0.25, 0.25) * g;
      const double e = sq(sq(2.0 * x / length)) + sq(sq(2.0 * y / width));
      const double keep = rng.uniform();
      const double cw = g * rng.uniform(0.45, 0.7) * (0.7 + 0.3 * std::max(0.0, 1.0 - e));
      const double ct = cw * rng.uniform(0.45, 0.7);
      const double base = rng.uniform(0.0, 40.0);
      const double weight = rng.uniform(0.7, 1.0);
      const int extra = int(rng.below(3));
      if (!(e < 1.0) || keep > 0.85 * (1.0 - e) + 0.1)
      {
        continue;
      }
      shape.addBlob({ x, y, base + 0.45 * ct },
        { 0.5 * cw, 0.5 * cw * rng.uniform(0.75, 1.0), 0.5 * ct },
        weight);
      for (int k = 0; k < extra; ++k)
      {
        double c = 1.0;
        double s = 0.0;
        rng.unitCircle(c, s);
        const double r = 0.5 * cw * rng.uniform(0.5, 0.7);
        shape.addBlob({ x + c * 0.3 * cw, y + s * 0.3 * cw, base + 0.45 * ct + 0.1 * ct },
          { r, r, 0.5 * ct * rng.uniform(0.6, 0.9) },
          weight * 0.9);
      }
    }
  }
  if (shape.blobs.empty())
  {
    shape.addBlob({ 0.0, 0.0, 0.45 * 0.3 * g }, { 0.3 * g, 0.3 * g, 0.15 * g }, 1.0);
  }
  shape.coreExtinctionPerM = 0.025;
  shape.maxRadiusM = 0.16 * g;
}

// Cirrus (fibratus / uncinus): 10-16 thin fallstreaks over a patch ~6 x 3 km and ~0.8 km deep,
// each a tuft (the head) and a curved fibre tapering as it falls downwind, with a fainter
// companion fibre beside it. Ice: low extinction, high albedo.
void buildCirrus(Shape& shape, Random& rng)
{
  const double length = 6000.0 * rng.uniform(0.8, 1.2);
  const double width = 3000.0 * rng.uniform(0.8, 1.2);
  const double depth = 800.0;
  const int streaks = 10 + int(rng.below(7));
  for (int i = 0; i < streaks; ++i)
  {
    const double dy0 = rng.uniform(-0.25, 0.25);
    const double norm = std::sqrt(1.0 + dy0 * dy0);
    const glm::dvec2 dir(1.0 / norm, dy0 / norm);
    const glm::dvec2 perp(-dir.y, dir.x);
    const double streakLength = rng.uniform(1500.0, 3500.0);
    const double x0 = rng.uniform(-0.5, 0.5 - 0.3) * length;
    const double y0 = rng.uniform(-0.5, 0.5) * width;
    const double z0 = depth * rng.uniform(0.6, 1.0);
    const glm::dvec3 p0(x0, y0, z0);
    const double bend = rng.uniform(-0.2, 0.2) * streakLength;
    const glm::dvec3 p2 = p0 + glm::dvec3(dir * streakLength, -depth * rng.uniform(0.3, 0.6));
    const glm::dvec3 p1 = p0 + glm::dvec3(dir * (0.5 * streakLength) + perp * bend, -0.1 * depth);
    const double tuftAlong = rng.uniform(120.0, 200.0);
    const double tuftAcross = rng.uniform(60.0, 100.0);
    const double tuftUp = rng.uniform(40.0, 70.0);
    shape.addBlob(p0, { tuftAlong, tuftAcross, tuftUp }, 1.0, ICE_ALBEDO, dir.x, dir.y);
    for (int fibre = 0; fibre < 2; ++fibre)
    {
      const double offset = fibre == 0 ? 0.0 : rng.uniform(40.0, 100.0);
      const double sign = rng.uniform() < 0.5 ? -1.0 : 1.0;
      const double fibreWeight = fibre == 0 ? 1.0 : 0.6;
      double t = 0.0;
      while (t < 1.0)
      {
        // Quadratic Bezier point and tangent.
        const glm::dvec3 p = (1.0 - t) * (1.0 - t) * p0 + 2.0 * (1.0 - t) * t * p1 + t * t * p2;
        const glm::dvec3 tangent = 2.0 * (1.0 - t) * (p1 - p0) + 2.0 * t * (p2 - p1);
        const double tl = std::sqrt(tangent.x * tangent.x + tangent.y * tangent.y);
        const double c = tangent.x / tl;
        const double s = tangent.y / tl;
        const double a = rng.uniform(150.0, 250.0);
        const double b = rng.uniform(25.0, 50.0) * (1.0 - 0.5 * t);
        const double v = rng.uniform(15.0, 35.0) * (1.0 - 0.4 * t);
        const glm::dvec3 centre = p + glm::dvec3(-s, c, 0.0) * (sign * offset);
        shape.addBlob(centre,
          { a, b, v },
          fibreWeight * (1.0 - 0.6 * t) * rng.uniform(0.7, 1.0),
          ICE_ALBEDO,
          c,
          s);
        t += 0.7 * a / streakLength;
      }
    }
  }
  // Origin at the centre of the lowest point's level.
  double lowest = 1e300;
  for (const Blob& b : shape.blobs)
  {
    lowest = std::min(lowest, b.centre.z - b.semiAxesM.z);
  }
  for (Blob& b : shape.blobs)
  {
    b.centre.z -= lowest;
  }
  shape.flatBase = false;
  shape.coreExtinctionPerM = 0.0015;
  shape.maxRadiusM = 40.0;
}

std::string numberText(double v)
{
  char buffer[64];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, v);
  return std::string(buffer, result.ptr);
}

void checkScale(const char* name, double v)
{
  if (!(v > 0.0 && v <= 100.0))
  {
    throw std::invalid_argument(
      std::string("buildCloud: ") + name + ": expected (0, 100], found " + numberText(v));
  }
}

} // namespace

std::size_t defaultParticleCount(CloudType type)
{
  switch (type)
  {
    case CloudType::CumulusHumilis:
      return 2500;
    case CloudType::CumulusMediocris:
      return 6000;
    case CloudType::CumulusCongestus:
      return 20000;
    case CloudType::Cumulonimbus:
      return 80000;
    case CloudType::Stratocumulus:
      return 30000;
    case CloudType::Stratus:
      return 60000;
    case CloudType::Altocumulus:
      return 12000;
    case CloudType::Cirrus:
      return 8000;
  }
  return 6000;
}

Particles buildCloud(const CloudBuildOptions& options)
{
  checkScale("sizeScale", options.sizeScale);
  checkScale("densityScale", options.densityScale);
  checkScale("particleSizeScale", options.particleSizeScale);
  if (options.particleCount > MAX_PARTICLES)
  {
    throw std::invalid_argument("buildCloud: particleCount: expected at most 5000000 (0 for the "
                                "type's default), found " +
                                std::to_string(options.particleCount));
  }
  bool knownType = false;
  for (CloudType t : ALL_CLOUD_TYPES)
  {
    knownType = knownType || t == options.type;
  }
  if (!knownType)
  {
    throw std::invalid_argument("buildCloud: type: expected a CloudType, found " +
                                std::to_string(static_cast<int>(options.type)));
  }

  Shape shape;
  Random shapeRng = Random::stream(options.seed, SHAPE_STREAM);
  switch (options.type)
  {
    case CloudType::CumulusHumilis:
      buildHumilis(shape, shapeRng);
      break;
    case CloudType::CumulusMediocris:
      buildMediocris(shape, shapeRng);
      break;
    case CloudType::CumulusCongestus:
      buildCongestus(shape, shapeRng);
      break;
    case CloudType::Cumulonimbus:
      buildCumulonimbus(shape, shapeRng);
      break;
    case CloudType::Stratocumulus:
      buildStratocumulus(shape, shapeRng);
      break;
    case CloudType::Stratus:
      buildStratus(shape, shapeRng);
      break;
    case CloudType::Altocumulus:
      buildAltocumulus(shape, shapeRng);
      break;
    case CloudType::Cirrus:
      buildCirrus(shape, shapeRng);
      break;
  }
  double hc = 1.0;
  double hs = 0.0;
  shapeRng.unitCircle(hc, hs);
  shape.rotate(hc, hs);
  shape.prepare();

  // The envelope's volume (unscaled), from the acceptance rate of a fixed pilot.
  Random volumeRng = Random::stream(options.seed, VOLUME_STREAM);
  int accepted = 0;
  Sample sample;
  for (int i = 0; i < VOLUME_SAMPLES; ++i)
  {
    accepted += shape.propose(volumeRng, sample) ? 1 : 0;
  }
  // sizeScale makes a bigger cloud of the same air: positions and radii scale by k, the
  // extinction per metre stays, so every tau (and the optical depth through the cloud) scales
  // by k too. particleSizeScale and densityScale act after the calibration, on radii and taus.
  const double k = options.sizeScale;
  const double volume =
    shape.proposalVolume() * double(std::max(accepted, 1)) / double(VOLUME_SAMPLES) * k * k * k;

  const std::size_t n =
    options.particleCount > 0 ? options.particleCount : defaultParticleCount(options.type);
  const double spacing = portableCbrt(volume / double(n));
  const double meanRadius = RADIUS_PER_SPACING * spacing;
  const double maxRadius = shape.maxRadiusM * k;

  Particles particles;
  particles.reserve(n);
  Random rng = Random::stream(options.seed, PARTICLE_STREAM);
  double weightSum = 0.0;
  double weightedArea = 0.0;
  std::size_t rejectedInARow = 0;
  while (particles.size() < n)
  {
    if (!shape.propose(rng, sample))
    {
      if (++rejectedInARow > 1000000)
      {
        throw std::logic_error("buildCloud: the cloud's envelope rejects every point");
      }
      continue;
    }
    rejectedInARow = 0;
    double profile = sample.profile;
    const double edge = std::min(1.0, profile);
    double r = meanRadius * rng.uniform(0.55, 1.45) * (0.6 + 0.4 * edge);
    r = std::min(r, maxRadius);
    glm::dvec3 p = sample.p * k;
    if (shape.flatBase)
    {
      // A sharp base at the condensation level: s <= height above it.
      r = std::min(r, std::max(2.0 * p.z, 0.5 * r));
      p.z = std::max(p.z, 0.5 * r);
    }
    if (shape.gradientHeightM > 0.0)
    {
      profile *= 0.55 + 0.45 * std::min(1.0, sample.p.z / shape.gradientHeightM);
    }
    const double w = profile * rng.uniform(0.7, 1.3);
    const double albedo =
      std::clamp(sample.albedo + rng.uniform(-ALBEDO_JITTER, ALBEDO_JITTER), 0.0, 1.0);
    const double s = r * double(SIGMA_PER_RADIUS);
    weightSum += w;
    weightedArea += w * 2.0 * PI * s * s;
    Particle particle;
    particle.centre =
      glm::vec3(static_cast<float>(p.x), static_cast<float>(p.y), static_cast<float>(p.z));
    particle.radiusM = static_cast<float>(r * options.particleSizeScale);
    particle.tau = static_cast<float>(w); // calibrated below
    particle.albedo = static_cast<float>(albedo);
    particle.colour = glm::vec3(1.0f);
    particles.push_back(particle);
  }
  // tau_k = c w_k with sum(tau_k 2 pi s_k^2) = extinction * (V / N) * sum(w_k).
  const double c = weightedArea > 0.0
                     ? shape.coreExtinctionPerM * (volume / double(n)) * weightSum / weightedArea
                     : 0.0;
  const double tauScale = c * options.densityScale;
  for (float& t : particles.tau)
  {
    t = static_cast<float>(double(t) * tauScale);
  }
  return particles;
}

} // namespace cloudlayer
