#include "cloudlayer/MonteCarloRenderer.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <numbers>
#include <string>
#include <vector>

#include <glm/geometric.hpp>

#include "cloudlayer/Errors.h"
#include "cloudlayer/Parallel.h"
#include "cloudlayer/Random.h"

namespace cloudlayer
{

namespace
{
constexpr double INV_FOUR_PI = 1.0 / (4.0 * std::numbers::pi);
/// Below this weight a shadow ray plays Russian roulette (continue with 1/2, weight doubled).
constexpr double SHADOW_ROULETTE_WEIGHT = 0.1;
/// Least survival probability of a path's Russian roulette.
constexpr double MIN_SURVIVAL = 0.05;

bool finite(const glm::dvec3& v)
{
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

void validateSettings(const MonteCarloSettings& s)
{
  if (!(s.samplesPerPixel >= 1 && s.samplesPerPixel <= (1 << 24)))
  {
    throw InputError("montecarlo: samples per pixel: expected 1..2^24, found " +
                     std::to_string(s.samplesPerPixel));
  }
  if (!(s.maxOrder >= 1 && s.maxOrder <= 100000))
  {
    throw InputError(
      "montecarlo: max order: expected 1..100000, found " + std::to_string(s.maxOrder));
  }
  if (!(s.rouletteOrder >= 1 && s.rouletteOrder <= 100000))
  {
    throw InputError(
      "montecarlo: roulette order: expected 1..100000, found " + std::to_string(s.rouletteOrder));
  }
  for (int c = 0; c < 3; ++c)
  {
    const float v = s.sunlight[c];
    if (!(std::isfinite(v) && v >= 0.0f))
    {
      throw InputError(
        "montecarlo: sunlight: expected finite components >= 0, found " + std::to_string(v));
    }
  }
}

double maxComponent(const glm::dvec3& v)
{
  return std::max(v.x, std::max(v.y, v.z));
}

// One path tracer over one field; counts its density queries.
struct Tracer
{
  const DensityField& field;
  const MonteCarloSettings& settings;
  glm::dvec3 toSun;
  std::uint64_t queries = 0;
  std::uint64_t collisions = 0;

  // The tentative collisions of o + t d with the majorant: exponential steps of rate m through
  // each cell of the walk. `visit(t, m)` is called at each; it returns true to stop the walk.
  // Returns whether a visit stopped it (false: the ray left the field). Delta and ratio
  // tracking differ only in what they do at a tentative collision.
  template <class Visit> bool walkTentativeCollisions(const glm::dvec3& o,
    const glm::dvec3& d,
    Random& rng,
    Visit&& visit)
  {
    MajorantWalk walk(field, o, d);
    double t0 = 0.0;
    double t1 = 0.0;
    double m = 0.0;
    while (walk.next(t0, t1, m))
    {
      if (!(m > 0.0))
      {
        continue;
      }
      for (double t = t0;;)
      {
        t -= std::log1p(-rng.uniform()) / m;
        if (t >= t1)
        {
          break;
        }
        ++queries;
        if (visit(t, m))
        {
          return true;
        }
      }
    }
    return false;
  }

  // Delta tracking: the distance to the next real collision along o + t d, false if the ray
  // leaves the field first.
  bool track(const glm::dvec3& o,
    const glm::dvec3& d,
    Random& rng,
    double& tHit,
    DensitySample& hit)
  {
    return walkTentativeCollisions(o, d, rng,
      [&](double t, double m)
      {
        hit = field.sample(o + d * t);
        if (rng.uniform() * m < hit.sigma)
        {
          tHit = t;
          return true;
        }
        return false;
      });
  }

  // Ratio tracking: an unbiased estimate of the transmittance from o along d out of the field.
  double transmittance(const glm::dvec3& o, const glm::dvec3& d, Random& rng)
  {
    double weight = 1.0;
    const bool absorbed = walkTentativeCollisions(o, d, rng,
      [&](double t, double m)
      {
        weight *= std::max(0.0, 1.0 - field.sigma(o + d * t) / m);
        if (weight < SHADOW_ROULETTE_WEIGHT)
        {
          if (rng.uniform() < 0.5)
          {
            return true; // Russian roulette ended the shadow ray
          }
          weight *= 2.0;
        }
        return false;
      });
    return absorbed ? 0.0 : weight;
  }

  // One path from `eye` along `d`: the radiance estimate per channel.
  glm::dvec3 path(glm::dvec3 x, glm::dvec3 d, Random& rng)
  {
    const glm::dvec3 sun(settings.sunlight);
    glm::dvec3 throughput(1.0);
    glm::dvec3 radiance(0.0);
    for (int order = 1; order <= settings.maxOrder; ++order)
    {
      double t = 0.0;
      DensitySample hit;
      if (!track(x, d, rng, t, hit))
      {
        break;
      }
      ++collisions;
      x += d * t;
      throughput *= hit.albedo();
      if (!(maxComponent(throughput) > 0.0))
      {
        break;
      }
      // The sun, travelling l = -toSun, scattered into -d: cos theta = dot(l, -d).
      const double phase = settings.phase(glm::dot(toSun, d)) * INV_FOUR_PI;
      if (phase > 0.0 && maxComponent(sun) > 0.0)
      {
        radiance += throughput * sun * (phase * transmittance(x, toSun, rng));
      }
      if (order == settings.maxOrder)
      {
        break;
      }
      if (order >= settings.rouletteOrder)
      {
        const double survive = std::clamp(maxComponent(throughput), MIN_SURVIVAL, 1.0);
        if (survive < 1.0)
        {
          if (rng.uniform() >= survive)
          {
            break;
          }
          throughput /= survive;
        }
      }
      // Light reaching x from -d' and scattered into -d: cos theta = dot(-d', -d) = dot(d', d).
      d = settings.phase.sample(d, rng);
    }
    return radiance;
  }
};

// A multiplier coprime with n near 0.618 n: a permutation of [0, n) that spreads neighbouring
// pixels over the threads' contiguous chunks (cloud pixels cost more than sky pixels).
std::size_t coprimeStride(std::size_t n)
{
  std::size_t a = std::max<std::size_t>(1, std::size_t(0.6180339887 * double(n)));
  while (std::gcd(a, n) != 1)
  {
    ++a;
  }
  return a;
}
} // namespace

MonteCarloRenderer::MonteCarloRenderer(const Particles& particles,
  const glm::dvec3& directionToSun,
  const MonteCarloSettings& settings)
  : mSettings(settings)
  , mField((validateSettings(settings), particles), settings.field)
{
  const double len = glm::length(directionToSun);
  if (!(finite(directionToSun) && len > 0.0 && std::isfinite(len)))
  {
    throw InputError("montecarlo: sun direction: expected a finite, non-zero vector");
  }
  mToSun = directionToSun / len;
}

MonteCarloImage MonteCarloRenderer::render(const PinholeCamera& camera) const
{
  const CameraBasis basis = cameraBasis(camera);
  if (!finite(camera.eye))
  {
    throw InputError("camera: expected a finite eye");
  }
  MonteCarloImage out;
  out.image.width = out.standardError.width = camera.width;
  out.image.height = out.standardError.height = camera.height;
  const std::size_t w = std::size_t(camera.width);
  const std::size_t pixels = w * std::size_t(camera.height);
  out.image.rgb.assign(pixels * 3, 0.0f);
  out.standardError.rgb.assign(pixels * 3, 0.0f);
  if (mField.empty())
  {
    return out;
  }
  const std::size_t spp = std::size_t(mSettings.samplesPerPixel);
  // Items (pixel, replica): replica r takes samples r, r + R, ...; enough items that
  // parallelFor uses every core even for small images.
  const std::size_t replicas =
    std::min(spp, std::max<std::size_t>(1, (PARALLEL_MIN_ITEMS + pixels - 1) / pixels));
  const std::size_t items = pixels * replicas;
  const std::size_t stride = coprimeStride(pixels);
  struct Sums
  {
    glm::dvec3 sum{ 0.0 };
    glm::dvec3 sumSq{ 0.0 };
    std::uint64_t queries = 0;
    std::uint64_t collisions = 0;
  };
  std::vector<Sums> sums(items);
  const double cx = 0.5 * camera.width;
  const double cy = 0.5 * camera.height;
  parallelFor(items,
    [&](std::size_t begin, std::size_t end)
    {
      Tracer tracer{ mField, mSettings, mToSun };
      for (std::size_t item = begin; item < end; ++item)
      {
        const std::size_t q = item / replicas;
        const std::size_t replica = item % replicas;
        const std::size_t p = (q * stride) % pixels;
        const double px = double(p % w) + 0.5 - cx;
        const double py = double(p / w) + 0.5 - cy;
        const glm::dvec3 d =
          glm::normalize(basis.forward * basis.focalPx + basis.right * px + basis.up * py);
        Sums& s = sums[p * replicas + replica];
        tracer.queries = 0;
        tracer.collisions = 0;
        for (std::size_t k = replica; k < spp; k += replicas)
        {
          Random rng = Random::stream(mSettings.seed, std::uint64_t(p) * spp + k);
          const glm::dvec3 v = tracer.path(camera.eye, d, rng);
          s.sum += v;
          s.sumSq += v * v;
        }
        s.queries = tracer.queries;
        s.collisions = tracer.collisions;
      }
    });
  const double n = double(spp);
  for (std::size_t p = 0; p < pixels; ++p)
  {
    glm::dvec3 sum(0.0);
    glm::dvec3 sumSq(0.0);
    for (std::size_t r = 0; r < replicas; ++r)
    {
      const Sums& s = sums[p * replicas + r];
      sum += s.sum;
      sumSq += s.sumSq;
      out.densityQueries += s.queries;
      out.collisions += s.collisions;
    }
    const glm::dvec3 mean = sum / n;
    for (int c = 0; c < 3; ++c)
    {
      out.image.rgb[p * 3 + std::size_t(c)] = float(mean[c]);
      const double variance =
        spp > 1 ? std::max(0.0, (sumSq[c] - n * mean[c] * mean[c]) / (n - 1.0)) : 0.0;
      out.standardError.rgb[p * 3 + std::size_t(c)] = float(std::sqrt(variance / n));
    }
  }
  out.paths = std::uint64_t(pixels) * spp;
  return out;
}

MonteCarloRenderer::Transmittance MonteCarloRenderer::estimateTransmittance(
  const glm::dvec3& origin,
  const glm::dvec3& direction,
  int samples,
  std::uint64_t seed) const
{
  Tracer tracer{ mField, mSettings, mToSun };
  Transmittance out;
  for (int i = 0; i < samples; ++i)
  {
    Random rng = Random::stream(seed, std::uint64_t(i));
    out.ratioTracking += tracer.transmittance(origin, direction, rng);
    double t = 0.0;
    DensitySample hit;
    out.deltaTracking += tracer.track(origin, direction, rng, t, hit) ? 0.0 : 1.0;
  }
  out.ratioTracking /= double(std::max(1, samples));
  out.deltaTracking /= double(std::max(1, samples));
  return out;
}

LinearImage renderMonteCarlo(const Particles& particles,
  const glm::dvec3& directionToSun,
  const PinholeCamera& camera,
  const MonteCarloSettings& settings)
{
  cameraBasis(camera); // a bad camera fails before the field is built
  return MonteCarloRenderer(particles, directionToSun, settings).render(camera).image;
}

} // namespace cloudlayer
