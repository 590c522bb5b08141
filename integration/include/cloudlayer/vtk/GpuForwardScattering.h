#pragma once
// Pass 1 (multiple forward scattering, DESIGN.md §2) the paper's way, on the GPU: an offscreen
// light-space framebuffer from the sun, cleared to I_0; for each particle, upstream first, read
// back the pixels of its footprint (glReadPixels: one read-back, one pipeline stall, per
// particle), average them with the particle's Gaussian weights into I_k, then draw its quad with
// the exact per-pixel opacity alpha(rho) = 1 - exp(-tau G(rho)), source a_k f_gamma I_k alpha(rho)
// and blending src * 1 + dst * (1 - src_alpha). Each read-back waits for the draws before it:
// about 35-50 us a particle on llvmpipe on this project's 2-core machines (measured; 4.5 s per
// 100k particles, where the CPU path takes 0.06-0.15 s).
//
// Every decision (light frame, raster fit, order, footprint, weights, f_gamma, write terms) is
// cloudlayer's planForwardScattering & co (ForwardScatteringPlan.h), the same the CPU path uses;
// this file only turns them into GL. With the float target the result equals the CPU path's up
// to float rounding of the shader's exp; the 8-bit target (as in 2001) quantises every blend to
// 1/255 and clamps at 1, so its I_k drift from the float ones as particles pile up.
//
// Differences from the CPU path, by construction:
// - the raster holds the sunlight divided by its brightest component (white for white sunlight,
//   as the paper's cleared buffer) and the read-back is scaled back: the recurrence is linear,
//   and an 8-bit target could not hold a sunlight above 1;
// - paper mode: the CPU clamps each pixel at PAPER_MODE_LIMIT after each write; the blender
//   cannot, so the shader clamps the source term at it and only the read-back is clamped (the 8-bit
//   target clamps at 1, which is the paper's behaviour).
#include <cstdint>

#include <glm/vec3.hpp>

#include "cloudlayer/Cloud.h"
#include "cloudlayer/ForwardScattering.h"

class vtkRenderWindow;

namespace cloudlayer::vtk
{

/// The colour target of the light raster.
enum class LightRasterFormat
{
  Rgba8,   ///< 8 bits a channel, as in 2001 (name "u8")
  Rgba32F, ///< 32-bit float (name "f32")
};

/// "u8" or "f32".
const char* lightRasterFormatName(LightRasterFormat format);

/// What one run cost.
struct GpuForwardScatteringStats
{
  double totalMs = 0.0;      ///< the whole call, set-up and tear-down included
  double readbackMs = 0.0;   ///< time inside glReadPixels (each waits for the draws before it)
  std::int64_t readbacks = 0;   ///< glReadPixels calls: one per particle
  std::int64_t pixelsRead = 0;  ///< footprint pixels read back, all particles together
  double readbackUsPerParticle() const { return readbacks > 0 ? 1e3 * readbackMs / double(readbacks) : 0.0; }
};

/// Shades `particles` like cloudlayer::computeForwardScattering (same inputs, same result type,
/// I_k times the sunlight colour per particle in the input order) on the GPU of `window`, a
/// vtkOpenGLRenderWindow whose GL is initialised (RenderContext::open does it). Makes the window's
/// context current; leaves VTK's GL state as it found it (framebuffer bindings, viewport, blend,
/// depth, scissor, cull, colour mask, clear colour, program, vertex array, pack state).
/// Throws InputError as computeForwardScattering, RuntimeFailure when the window is not an
/// initialised OpenGL window, the format is not renderable, or GL reports an error.
ForwardScatteringResult computeForwardScatteringGpu(vtkRenderWindow* window,
  const Particles& particles, const glm::dvec3& directionToSun,
  const ForwardScatteringSettings& settings, LightRasterFormat format,
  GpuForwardScatteringStats* stats = nullptr);

} // namespace cloudlayer::vtk
