#include "cloudlayer/SplatImage.h"

#include <algorithm>
#include <cmath>
#include <string>

#include <glm/geometric.hpp>

#include "cloudlayer/Errors.h"
#include "cloudlayer/Splat.h"
#include "cloudlayer/SplatOrder.h"

namespace cloudlayer
{

CameraBasis cameraBasis(const PinholeCamera& c)
{
  if (!(c.width >= 1 && c.width <= 16384 && c.height >= 1 && c.height <= 16384))
  {
    throw InputError("camera: image size: expected 1..16384 pixels each way, found " +
      std::to_string(c.width) + "x" + std::to_string(c.height));
  }
  if (!(c.fovYDeg > 0.0 && c.fovYDeg <= 179.0))
  {
    throw InputError("camera: fov: expected (0, 179] degrees, found " + std::to_string(c.fovYDeg));
  }
  const glm::dvec3 f = c.target - c.eye;
  const glm::dvec3 r = glm::cross(f, c.up);
  const double lf = glm::length(f);
  const double lr = glm::length(r);
  if (!(lf > 0.0 && std::isfinite(lf) && lr > 1e-12 * lf && std::isfinite(lr)))
  {
    throw InputError("camera: expected a finite eye and target apart, and an up vector not "
                     "along the view");
  }
  CameraBasis b;
  b.forward = f / lf;
  b.right = r / lr;
  b.up = glm::cross(b.right, b.forward);
  b.focalPx = 0.5 * c.height / std::tan(0.5 * c.fovYDeg * M_PI / 180.0);
  return b;
}

LinearImage compositeSplats(const Particles& particles, std::span<const glm::vec3> colours,
  const PinholeCamera& camera, ScatteringMode mode)
{
  validateParticles(particles);
  if (colours.size() != particles.size())
  {
    throw InputError("splats: expected one colour per particle (" +
      std::to_string(particles.size()) + "), found " + std::to_string(colours.size()));
  }
  const CameraBasis basis = cameraBasis(camera);
  LinearImage image;
  image.width = camera.width;
  image.height = camera.height;
  image.rgb.assign(std::size_t(image.width) * std::size_t(image.height) * 3, 0.0f);

  // Back to front by distance from the eye; ties by index (the GL splats use the same order).
  const std::vector<std::uint32_t> order = backToFrontOrder(particles.centre, camera.eye);

  const bool paper = mode == ScatteringMode::Paper;
  const double cx = 0.5 * camera.width;
  const double cy = 0.5 * camera.height;
  for (std::uint32_t k : order)
  {
    const glm::dvec3 d = glm::dvec3(particles.centre[k]) - camera.eye;
    const double depth = glm::dot(d, basis.forward);
    const double sigma = double(particles.radiusM[k]) * SIGMA_PER_RADIUS;
    if (!(depth > 0.01 * sigma))
    {
      continue;
    }
    const double tau = particles.tau[k];
    const double scale = basis.focalPx / depth; // pixels per metre at the particle
    const double x = cx + glm::dot(d, basis.right) * scale;
    const double y = cy + glm::dot(d, basis.up) * scale;
    const double reach = splatHalfSize(sigma, tau) * scale;
    // Clamped in double before the conversion: a particle close to the eye of a narrow camera
    // reaches billions of pixels, beyond int (the conversion would be undefined, and on x86
    // gave INT_MIN for both ends, dropping a splat that covers the whole view).
    const auto pixel = [](double v, int size) {
      return int(std::clamp(std::floor(v), -1.0, double(size)));
    };
    const int x0 = std::max(0, pixel(x - reach, camera.width));
    const int x1 = std::min(camera.width - 1, pixel(x + reach, camera.width));
    const int y0 = std::max(0, pixel(y - reach, camera.height));
    const int y1 = std::min(camera.height - 1, pixel(y + reach, camera.height));
    if (x0 > x1 || y0 > y1)
    {
      continue;
    }
    const glm::vec3 colour = colours[k];
    const double paperOpacity = -std::expm1(-tau);
    const double invTwoSigmaPx2 = 1.0 / (2.0 * sigma * sigma * scale * scale);
    for (int py = y0; py <= y1; ++py)
    {
      const double dy = py + 0.5 - y;
      for (int px = x0; px <= x1; ++px)
      {
        const double dx = px + 0.5 - x;
        const double g = std::exp(-(dx * dx + dy * dy) * invTwoSigmaPx2);
        const float alpha = float(paper ? paperOpacity * g : -std::expm1(-tau * g));
        const float weight = paper ? float(g) : alpha;
        float* dst = image.rgb.data() + (std::size_t(py) * std::size_t(camera.width) + std::size_t(px)) * 3;
        for (int c = 0; c < 3; ++c)
        {
          dst[c] = colour[c] * weight + (1.0f - alpha) * dst[c];
        }
      }
    }
  }
  return image;
}

PinholeCamera framingCamera(const OrientedBox& bounds, const glm::dvec3& fromDirection,
  double fovYDeg, int width, int height)
{
  const double length = glm::length(fromDirection);
  if (!(length > 0.0 && std::isfinite(length)))
  {
    throw InputError("camera: view direction: expected a finite non-zero vector");
  }
  PinholeCamera camera;
  camera.fovYDeg = fovYDeg;
  camera.width = width;
  camera.height = height;
  camera.target = bounds.centre;
  const double radius = std::max(bounds.boundingRadiusM(), 1e-3);
  const double halfFov = 0.5 * std::min(fovYDeg, 179.0) * M_PI / 180.0;
  // The bounding sphere fits the narrower image side, with a 10 % margin.
  const double aspect = std::min(1.0, double(width) / double(height));
  const double distance = 1.1 * radius / std::sin(std::atan(std::tan(halfFov) * aspect));
  camera.eye = bounds.centre + fromDirection / length * distance;
  const glm::dvec3 view = glm::normalize(camera.target - camera.eye);
  camera.up = std::abs(view.z) > 0.99 ? glm::dvec3(0.0, 1.0, 0.0) : glm::dvec3(0.0, 0.0, 1.0);
  return camera;
}

} // namespace cloudlayer
