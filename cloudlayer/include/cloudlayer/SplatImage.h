#pragma once
// Splatting on the CPU (pass 2's compositing, DESIGN.md §2): every particle drawn as a
// camera-facing footprint with the exact per-pixel opacity alpha(rho) = 1 - exp(-tau G(rho)),
// back to front, E = S alpha + (1 - alpha) E, into a linear-radiance image. The reference the GL
// splat renderer (issue #4) is compared with, and a picture of a shaded cloud without a GL
// context.
#include <span>
#include <vector>

#include <glm/vec3.hpp>

#include "cloudlayer/Cloud.h"
#include "cloudlayer/ForwardScattering.h"
#include "cloudlayer/ImageMetrics.h"

namespace cloudlayer
{

/// A pinhole camera. Image +x to the right, +y along the up vector; rows bottom to top.
struct PinholeCamera
{
  glm::dvec3 eye{ 0.0, -1000.0, 0.0 };
  glm::dvec3 target{ 0.0 };
  glm::dvec3 up{ 0.0, 0.0, 1.0 };
  double fovYDeg = 40.0; ///< vertical field of view (degrees), in (0, 179]
  int width = 512;       ///< pixels, in [1, 16384]
  int height = 512;
};

/// The camera's orthonormal view axes and its focal length in pixels: the one pixel mapping that
/// the splats and the reference renderer share. A point d = p - eye maps to pixel
/// (W/2 + dot(d, right) f / depth, H/2 + dot(d, up) f / depth), depth = dot(d, forward).
struct CameraBasis
{
  glm::dvec3 forward{ 0.0, 1.0, 0.0 };
  glm::dvec3 right{ 1.0, 0.0, 0.0 };
  glm::dvec3 up{ 0.0, 0.0, 1.0 };
  double focalPx = 1.0; ///< 0.5 H / tan(fovY / 2)
};

/// Validates `camera` and returns its basis. Throws InputError for a size outside 1..16384, a
/// field of view outside (0, 179], a non-finite or coincident eye and target, or an up vector
/// along the view.
CameraBasis cameraBasis(const PinholeCamera& camera);

/// A linear RGB float image, rows bottom to top.
struct LinearImage
{
  int width = 0;
  int height = 0;
  std::vector<float> rgb;

  ImageViewF view() const { return { rgb, width, height, 3 }; }
};

/// Composites the particles as splats. `colours` are pass 2's per-particle colours (S_k), one per
/// particle; with ScatteringMode::Paper the footprint uses the paper's (1 - exp(-tau)) G(rho)
/// opacity and G(rho) colour. Particles behind the eye, or closer to it than a hundredth of their
/// own sigma, are skipped (a splat cannot show a particle around the eye). Background 0.
/// Throws InputError for mismatched sizes, invalid particles or an invalid camera.
LinearImage compositeSplats(const Particles& particles, std::span<const glm::vec3> colours,
  const PinholeCamera& camera, ScatteringMode mode = ScatteringMode::Bounded);

/// A camera that frames `bounds` from the direction `fromDirection` (pointing from the cloud to
/// the eye), with the whole bounding sphere in view.
PinholeCamera framingCamera(const OrientedBox& bounds, const glm::dvec3& fromDirection,
  double fovYDeg = 40.0, int width = 512, int height = 512);

} // namespace cloudlayer
