#include "cloudlayer/Cloud.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <string>

#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>

#include "cloudlayer/Errors.h"

namespace cloudlayer
{

void Particles::reserve(std::size_t n)
{
  centre.reserve(n);
  radiusM.reserve(n);
  tau.reserve(n);
  albedo.reserve(n);
  colour.reserve(n);
}

void Particles::push_back(const Particle& p)
{
  centre.push_back(p.centre);
  radiusM.push_back(p.radiusM);
  tau.push_back(p.tau);
  albedo.push_back(p.albedo);
  colour.push_back(p.colour);
}

Particle Particles::operator[](std::size_t i) const
{
  return { centre[i], radiusM[i], tau[i], albedo[i], colour[i] };
}

std::size_t Particles::bytes() const
{
  return centre.capacity() * sizeof(glm::vec3) + radiusM.capacity() * sizeof(float) +
    tau.capacity() * sizeof(float) + albedo.capacity() * sizeof(float) +
    colour.capacity() * sizeof(glm::vec3);
}

static_assert(sizeof(glm::vec3) * 2 + sizeof(float) * 3 == PARTICLE_STATE_BYTES);

double OrientedBox::signedDistance(const glm::dvec3& point) const
{
  // In box coordinates: q = |local| - half extents (the standard box distance).
  const glm::dvec3 local = glm::transpose(axes) * (point - centre);
  const glm::dvec3 q = glm::abs(local) - halfExtentsM;
  const double outside = glm::length(glm::max(q, glm::dvec3(0.0)));
  const double inside = std::min(std::max(q.x, std::max(q.y, q.z)), 0.0);
  return outside + inside;
}

double OrientedBox::boundingRadiusM() const
{
  return glm::length(halfExtentsM);
}

double particleDensity(const Particle& p, const glm::dvec3& x)
{
  const double s = double(p.radiusM) * double(SIGMA_PER_RADIUS);
  const glm::dvec3 d = x - glm::dvec3(p.centre);
  const double r2 = glm::dot(d, d);
  return double(p.tau) * std::exp(-r2 / (2.0 * s * s)) / (s * std::sqrt(2.0 * M_PI));
}

double cloudDensity(const Particles& particles, const glm::dvec3& x)
{
  double sum = 0.0;
  for (std::size_t i = 0; i < particles.size(); ++i)
  {
    sum += particleDensity(particles[i], x);
  }
  return sum;
}

OrientedBox fitBounds(const Particles& particles)
{
  OrientedBox box;
  const std::size_t n = particles.size();
  if (n == 0)
  {
    return box;
  }
  glm::dvec3 mean(0.0);
  for (const glm::vec3& c : particles.centre)
  {
    mean += glm::dvec3(c);
  }
  mean /= double(n);
  // Clouds have a flat base and grow upward: the box keeps z vertical and turns about it to
  // the principal axis of the centres in the horizontal plane (a 2x2 eigenproblem in closed
  // form). A full 3D fit would tilt the box toward a cumulonimbus's anvil.
  double sxx = 0.0;
  double syy = 0.0;
  double sxy = 0.0;
  for (const glm::vec3& c : particles.centre)
  {
    const glm::dvec3 d = glm::dvec3(c) - mean;
    sxx += d.x * d.x;
    syy += d.y * d.y;
    sxy += d.x * d.y;
  }
  const double yaw = 0.5 * std::atan2(2.0 * sxy, sxx - syy);
  glm::dmat3 axes(1.0);
  axes[0] = glm::dvec3(std::cos(yaw), std::sin(yaw), 0.0);
  axes[1] = glm::dvec3(-std::sin(yaw), std::cos(yaw), 0.0);
  axes[2] = glm::dvec3(0.0, 0.0, 1.0);
  glm::dvec3 lo(std::numeric_limits<double>::infinity());
  glm::dvec3 hi(-std::numeric_limits<double>::infinity());
  for (std::size_t i = 0; i < n; ++i)
  {
    const glm::dvec3 local = glm::transpose(axes) * (glm::dvec3(particles.centre[i]) - mean);
    const double r = particles.radiusM[i];
    lo = glm::min(lo, local - glm::dvec3(r));
    hi = glm::max(hi, local + glm::dvec3(r));
  }
  box.axes = axes;
  box.centre = mean + axes * ((lo + hi) * 0.5);
  box.halfExtentsM = (hi - lo) * 0.5;
  return box;
}

namespace
{
std::string numberText(double v)
{
  std::ostringstream out;
  out << v;
  return out.str();
}

[[noreturn]] void badParticle(std::size_t i, const char* field, const char* expected, double found)
{
  throw InputError("particle " + std::to_string(i) + ": " + field + ": expected " + expected +
    ", found " + numberText(found));
}
} // namespace

void validateParticles(const Particles& particles)
{
  const std::size_t n = particles.size();
  if (particles.radiusM.size() != n || particles.tau.size() != n || particles.albedo.size() != n ||
    particles.colour.size() != n)
  {
    throw InputError("particles: arrays of different lengths");
  }
  for (std::size_t i = 0; i < n; ++i)
  {
    for (int a = 0; a < 3; ++a)
    {
      if (!std::isfinite(particles.centre[i][a]))
      {
        badParticle(i, a == 0 ? "x" : (a == 1 ? "y" : "z"), "a finite number (metres)",
          particles.centre[i][a]);
      }
    }
    const float r = particles.radiusM[i];
    if (!(r > 0.0f && std::isfinite(r)))
    {
      badParticle(i, "radius", "a finite number > 0 (metres)", r);
    }
    const float t = particles.tau[i];
    if (!(t >= 0.0f && std::isfinite(t)))
    {
      badParticle(i, "tau", "a finite number >= 0", t);
    }
    const float al = particles.albedo[i];
    if (!(al >= 0.0f && al <= 1.0f))
    {
      badParticle(i, "albedo", "a number in [0, 1]", al);
    }
    for (int c = 0; c < 3; ++c)
    {
      const float v = particles.colour[i][c];
      if (!(v >= 0.0f && v <= 1.0f))
      {
        badParticle(i, "colour", "components in [0, 1]", v);
      }
    }
  }
}

} // namespace cloudlayer
