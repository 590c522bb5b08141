#include "cloudlayer/ReferenceRenderer.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include <glm/geometric.hpp>

#include "cloudlayer/Errors.h"
#include "cloudlayer/Parallel.h"

namespace cloudlayer
{

namespace
{
/// Each particle's Gaussian is cut at this many sigmas (exp(-8) of its peak density).
constexpr double CUTOFF_SIGMAS = 4.0;
/// A camera ray stops once its transmittance is below this.
constexpr double MIN_TRANSMITTANCE = 1e-6;

bool finite(const glm::dvec3& v)
{
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

void validateSettings(const ReferenceSettings& s)
{
  if (!(s.gammaSr >= 0.0 && s.gammaSr <= 4.0 * std::numbers::pi))
  {
    throw InputError("reference: gamma: expected a solid angle in [0, 4 pi] sr, found " +
      std::to_string(s.gammaSr));
  }
  if (!(s.stepFraction >= 0.01 && s.stepFraction <= 4.0))
  {
    throw InputError("reference: step fraction: expected a number in [0.01, 4], found " +
      std::to_string(s.stepFraction));
  }
  if (!(s.maxVoxels >= 1000 && s.maxVoxels <= (std::size_t(1) << 28)))
  {
    throw InputError("reference: max voxels: expected 1000..2^28, found " +
      std::to_string(s.maxVoxels));
  }
  for (int c = 0; c < 3; ++c)
  {
    const float v = s.sunlight[c];
    if (!(std::isfinite(v) && v >= 0.0f))
    {
      throw InputError("reference: sunlight: expected finite components >= 0, found " +
        std::to_string(v));
    }
  }
}

struct Source
{
  glm::dvec3 centre; // grid frame (u, v, l), metres, relative to the grid origin
  double s;
  double amplitude; // tau / (s sqrt(2 pi))
  glm::dvec3 tint;  // a_k colour_k
};
} // namespace

ReferenceVolume::ReferenceVolume(
  const Particles& particles, const glm::dvec3& directionToSun, const ReferenceSettings& settings)
  : mSettings(settings)
{
  validateParticles(particles);
  validateSettings(settings);
  const double lenSun = glm::length(directionToSun);
  if (!(finite(directionToSun) && lenSun > 0.0 && std::isfinite(lenSun)))
  {
    throw InputError("reference: sun direction: expected a finite, non-zero vector");
  }
  mLight = -directionToSun / lenSun;
  // A right-handed frame (u, v, l): u from the world axis least along l.
  const glm::dvec3 a = std::abs(mLight.x) <= std::abs(mLight.y) && std::abs(mLight.x) <= std::abs(mLight.z)
    ? glm::dvec3(1.0, 0.0, 0.0)
    : (std::abs(mLight.y) <= std::abs(mLight.z) ? glm::dvec3(0.0, 1.0, 0.0) : glm::dvec3(0.0, 0.0, 1.0));
  mAxisU = glm::normalize(glm::cross(a, mLight));
  mAxisV = glm::cross(mLight, mAxisU);

  const double fGamma =
    settings.forwardScattering ? settings.phase.forwardConeFraction(settings.gammaSr) : 0.0;

  // Particles that carry density, in the grid frame.
  std::vector<Source> sources;
  std::vector<double> sigmas;
  glm::dvec3 lo(INFINITY);
  glm::dvec3 hi(-INFINITY);
  for (std::size_t k = 0; k < particles.size(); ++k)
  {
    if (!(particles.tau[k] > 0.0f))
    {
      continue;
    }
    const glm::dvec3 c(particles.centre[k]);
    Source src;
    src.centre = { glm::dot(c, mAxisU), glm::dot(c, mAxisV), glm::dot(c, mLight) };
    src.s = double(particles.radiusM[k]) * double(SIGMA_PER_RADIUS);
    src.amplitude = double(particles.tau[k]) / (src.s * std::sqrt(2.0 * std::numbers::pi));
    src.tint = double(particles.albedo[k]) * glm::dvec3(particles.colour[k]);
    lo = glm::min(lo, src.centre - CUTOFF_SIGMAS * src.s);
    hi = glm::max(hi, src.centre + CUTOFF_SIGMAS * src.s);
    sources.push_back(src);
    sigmas.push_back(src.s);
  }
  if (sources.empty())
  {
    return; // nothing to see: render() gives black
  }
  std::nth_element(sigmas.begin(), sigmas.begin() + std::ptrdiff_t(sigmas.size() / 2), sigmas.end());
  double h = settings.stepFraction * sigmas[sigmas.size() / 2];
  const glm::dvec3 extent = hi - lo;
  double dims[3];
  for (int pass = 0; pass < 64; ++pass)
  {
    double count = 1.0;
    for (int i = 0; i < 3; ++i)
    {
      dims[i] = std::ceil(extent[i] / h) + 1.0;
      count *= dims[i];
    }
    if (count <= double(settings.maxVoxels))
    {
      break;
    }
    h *= std::cbrt(count / double(settings.maxVoxels)) * 1.001;
  }
  mSpacing = h;
  mOrigin = lo;
  for (int i = 0; i < 3; ++i)
  {
    mDims[i] = std::size_t(dims[i]);
  }
  const std::size_t nx = mDims[0];
  const std::size_t ny = mDims[1];
  const std::size_t nz = mDims[2];
  mNodes.assign(nx * ny * nz, Node{ 0.0f, { 0.0f, 0.0f, 0.0f } });
  for (Source& src : sources)
  {
    src.centre -= lo;
  }

  // Sample the field at the nodes, column by column (a column runs along l); each node sums
  // the particles in index order. The Gaussian is separable: exp(-dx^2) exp(-dy^2) exp(-dz^2).
  const auto range = [&](double c, double s, std::size_t n, std::size_t& first, std::size_t& last) {
    const double a0 = std::ceil((c - CUTOFF_SIGMAS * s) / h);
    const double a1 = std::floor((c + CUTOFF_SIGMAS * s) / h);
    const double b0 = std::max(a0, 0.0);
    const double b1 = std::min(a1, double(n - 1));
    if (b0 > b1)
    {
      return false;
    }
    first = std::size_t(b0);
    last = std::size_t(b1);
    return true;
  };
  parallelFor(nx * ny, [&](std::size_t begin, std::size_t end) {
    std::vector<double> ey;
    std::vector<double> ez;
    const std::size_t iBegin = begin / ny;
    const std::size_t iEnd = (end - 1) / ny; // inclusive
    for (const Source& src : sources)
    {
      std::size_t i0 = 0, i1 = 0, j0 = 0, j1 = 0, k0 = 0, k1 = 0;
      if (!range(src.centre.x, src.s, nx, i0, i1) || !range(src.centre.y, src.s, ny, j0, j1) ||
        !range(src.centre.z, src.s, nz, k0, k1))
      {
        continue;
      }
      i0 = std::max(i0, iBegin);
      i1 = std::min(i1, iEnd);
      if (i0 > i1)
      {
        continue;
      }
      const double inv2s2 = 1.0 / (2.0 * src.s * src.s);
      ey.resize(j1 - j0 + 1);
      for (std::size_t j = j0; j <= j1; ++j)
      {
        const double d = double(j) * h - src.centre.y;
        ey[j - j0] = std::exp(-d * d * inv2s2);
      }
      ez.resize(k1 - k0 + 1);
      for (std::size_t k = k0; k <= k1; ++k)
      {
        const double d = double(k) * h - src.centre.z;
        ez[k - k0] = std::exp(-d * d * inv2s2);
      }
      for (std::size_t i = i0; i <= i1; ++i)
      {
        const double dx = double(i) * h - src.centre.x;
        const double ex = src.amplitude * std::exp(-dx * dx * inv2s2);
        for (std::size_t j = j0; j <= j1; ++j)
        {
          const std::size_t column = i * ny + j;
          if (column < begin || column >= end)
          {
            continue;
          }
          const double exy = ex * ey[j - j0];
          Node* node = mNodes.data() + column * nz;
          for (std::size_t k = k0; k <= k1; ++k)
          {
            const double v = exy * ez[k - k0];
            Node& n = node[k];
            n.sigma += float(v);
            n.source[0] += float(v * src.tint.x);
            n.source[1] += float(v * src.tint.y);
            n.source[2] += float(v * src.tint.z);
          }
        }
      }
    }
  });

  // Sunlight down each column from the sun's side (trapezoid rule); the extinction for
  // channel c is sigma - f_gamma beta_c, and the node keeps beta_c I_c.
  const glm::dvec3 sun(settings.sunlight);
  parallelFor(nx * ny, [&](std::size_t begin, std::size_t end) {
    for (std::size_t column = begin; column < end; ++column)
    {
      Node* node = mNodes.data() + column * nz;
      glm::dvec3 depth(0.0);
      glm::dvec3 previous(0.0);
      for (std::size_t k = 0; k < nz; ++k)
      {
        Node& n = node[k];
        const glm::dvec3 beta(n.source[0], n.source[1], n.source[2]);
        const glm::dvec3 extinction = glm::max(glm::dvec3(double(n.sigma)) - fGamma * beta, 0.0);
        if (k > 0)
        {
          depth += 0.5 * h * (previous + extinction);
        }
        previous = extinction;
        for (int c = 0; c < 3; ++c)
        {
          n.source[c] = beta[c] > 0.0 ? float(beta[c] * sun[c] * std::exp(-depth[c])) : 0.0f;
        }
      }
    }
  });
}

bool ReferenceVolume::clip(const glm::dvec3& o, const glm::dvec3& d, double& t0, double& t1) const
{
  t0 = 0.0;
  t1 = INFINITY;
  for (int a = 0; a < 3; ++a)
  {
    const double size = double(mDims[a] - 1) * mSpacing;
    if (d[a] == 0.0)
    {
      if (o[a] < 0.0 || o[a] > size)
      {
        return false;
      }
      continue;
    }
    double ta = (0.0 - o[a]) / d[a];
    double tb = (size - o[a]) / d[a];
    if (ta > tb)
    {
      std::swap(ta, tb);
    }
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
  }
  return t0 < t1;
}

bool ReferenceVolume::sample(const glm::dvec3& gridPos, double& sigma, glm::dvec3& source) const
{
  std::size_t idx[3];
  double frac[3];
  for (int a = 0; a < 3; ++a)
  {
    const double g = std::clamp(gridPos[a], 0.0, double(mDims[a] - 1));
    const double f = std::min(std::floor(g), double(mDims[a] - 2));
    idx[a] = std::size_t(f);
    frac[a] = g - f;
  }
  const std::size_t ny = mDims[1];
  const std::size_t nz = mDims[2];
  const Node* base = mNodes.data() + (idx[0] * ny + idx[1]) * nz + idx[2];
  const std::size_t strideI = ny * nz;
  double s = 0.0;
  double r = 0.0;
  double g = 0.0;
  double b = 0.0;
  for (int corner = 0; corner < 8; ++corner)
  {
    const int ci = corner >> 2;
    const int cj = (corner >> 1) & 1;
    const int ck = corner & 1;
    const double w = (ci ? frac[0] : 1.0 - frac[0]) * (cj ? frac[1] : 1.0 - frac[1]) *
      (ck ? frac[2] : 1.0 - frac[2]);
    const Node& n = base[std::size_t(ci) * strideI + std::size_t(cj) * nz + std::size_t(ck)];
    s += w * double(n.sigma);
    r += w * double(n.source[0]);
    g += w * double(n.source[1]);
    b += w * double(n.source[2]);
  }
  sigma = s;
  source = { r, g, b };
  return true;
}

double ReferenceVolume::opticalDepth(const glm::dvec3& origin, const glm::dvec3& direction) const
{
  const double len = glm::length(direction);
  if (!(finite(origin) && finite(direction) && len > 0.0))
  {
    throw InputError("reference: ray: expected a finite origin and a finite, non-zero direction");
  }
  if (mNodes.empty())
  {
    return 0.0;
  }
  const glm::dvec3 d = direction / len;
  const glm::dvec3 o = glm::dvec3(glm::dot(origin, mAxisU), glm::dot(origin, mAxisV),
                         glm::dot(origin, mLight)) - mOrigin;
  const glm::dvec3 dq(glm::dot(d, mAxisU), glm::dot(d, mAxisV), glm::dot(d, mLight));
  double t0 = 0.0;
  double t1 = 0.0;
  if (!clip(o, dq, t0, t1))
  {
    return 0.0;
  }
  const double steps = std::max(1.0, std::ceil((t1 - t0) / mSpacing));
  const double dt = (t1 - t0) / steps;
  double depth = 0.0;
  glm::dvec3 source;
  double sigma = 0.0;
  for (double s = 0.0; s < steps; s += 1.0)
  {
    sample((o + dq * (t0 + (s + 0.5) * dt)) / mSpacing, sigma, source);
    depth += sigma * dt;
  }
  return depth;
}

LinearImage ReferenceVolume::render(const PinholeCamera& camera) const
{
  const CameraBasis basis = cameraBasis(camera);
  if (!finite(camera.eye))
  {
    throw InputError("camera: expected a finite eye");
  }
  LinearImage image;
  image.width = camera.width;
  image.height = camera.height;
  const std::size_t w = std::size_t(camera.width);
  const std::size_t pixels = w * std::size_t(camera.height);
  image.rgb.assign(pixels * 3, 0.0f);
  if (mNodes.empty())
  {
    return image;
  }
  const glm::dvec3 eyeQ = glm::dvec3(glm::dot(camera.eye, mAxisU), glm::dot(camera.eye, mAxisV),
                            glm::dot(camera.eye, mLight)) - mOrigin;
  const double cx = 0.5 * camera.width;
  const double cy = 0.5 * camera.height;
  const double invSpacing = 1.0 / mSpacing;
  parallelFor(pixels, [&](std::size_t begin, std::size_t end) {
    for (std::size_t p = begin; p < end; ++p)
    {
      const double px = double(p % w) + 0.5 - cx;
      const double py = double(p / w) + 0.5 - cy;
      const glm::dvec3 d =
        glm::normalize(basis.forward * basis.focalPx + basis.right * px + basis.up * py);
      const glm::dvec3 dq(glm::dot(d, mAxisU), glm::dot(d, mAxisV), glm::dot(d, mLight));
      double t0 = 0.0;
      double t1 = 0.0;
      if (!clip(eyeQ, dq, t0, t1))
      {
        continue;
      }
      const double phase = mSettings.phase(glm::dot(mLight, -d)) / (4.0 * std::numbers::pi);
      const double steps = std::max(1.0, std::ceil((t1 - t0) / mSpacing));
      const double dt = (t1 - t0) / steps;
      double transmittance = 1.0;
      glm::dvec3 radiance(0.0);
      glm::dvec3 source;
      double sigma = 0.0;
      for (double s = 0.0; s < steps; s += 1.0)
      {
        sample((eyeQ + dq * (t0 + (s + 0.5) * dt)) * invSpacing, sigma, source);
        const double od = sigma * dt;
        // integral over the step of T exp(-sigma t') dt' with the medium homogeneous in it
        const double weight = od > 1e-9 ? -std::expm1(-od) / sigma : dt;
        radiance += transmittance * weight * source;
        transmittance *= std::exp(-od);
        if (transmittance < MIN_TRANSMITTANCE)
        {
          break;
        }
      }
      float* out = image.rgb.data() + p * 3;
      for (int c = 0; c < 3; ++c)
      {
        out[c] = float(radiance[c] * phase);
      }
    }
  });
  return image;
}

LinearImage renderReference(const Particles& particles, const glm::dvec3& directionToSun,
  const PinholeCamera& camera, const ReferenceSettings& settings)
{
  cameraBasis(camera); // a bad camera fails before the volume is built
  return ReferenceVolume(particles, directionToSun, settings).render(camera);
}

} // namespace cloudlayer
