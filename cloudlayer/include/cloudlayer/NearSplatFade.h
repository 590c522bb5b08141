#pragma once
// Near splat fade (issue #7 item 3, fly-through): splats close to the camera fade out, so that a
// cloud the camera is inside does not cover the screen with hundreds of full-screen particles.
//
// Why: a splat is a camera-facing quad of half-size h = splatHalfSize(s, tau) (Splat.h; about
// 2 r for tau 5, r the particle radius). At view depth d its quad covers
//
//   h / (d tan(fovy / 2))                                                     (1)
//
// of the screen height (the screen spans 2 d tan(fovy / 2) there). A particle whose quad covers
// the whole screen costs a full-screen fill and, seen from that close, shows its Gaussian as a
// featureless veil. The weight w in [0, 1] below removes such particles smoothly.
//
// The rule, per particle k at distance d from the camera (its centre, metres):
//   D_k = max(nearDistanceM, h_k / (tan(fovy / 2) * maxScreenFraction))      fade end
//   t   = (d - startFraction * D_k) / ((1 - startFraction) * D_k), clamped to [0, 1]
//   w   = 3 t^2 - 2 t^3                                                       (smoothstep)
// so w is 0 within startFraction * D_k, 1 beyond D_k, and C1 in d (its derivative is 0 at both
// ends: no visible kink as the camera flies through). By (1), a particle drawn at full weight
// never covers more than maxScreenFraction of the screen height, whatever its size, and one
// drawn at all covers at most maxScreenFraction / startFraction. d is the distance, not the
// view depth, so that a weight does not change when the camera only turns (no shimmer while
// looking around); off the view axis, at angle a, the view depth is d cos a and a quad covers
// up to 1 / cos a times more (14 % at the corner of a 1280x720 view at fovy 30 degrees).
//
// How the pass applies it: multiply the splat's premultiplied source and its alpha by w
// (E = w S alpha + (1 - w alpha) E), i.e. blend between no particle and the full particle; a
// particle with w = 0 is not drawn at all (that is where the fill is saved).
//
// Defaults and why:
//   - nearDistanceM 100 m: a floor that does not depend on the particle size or the field of
//     view. A cumulus of the scene budget (600 particles, SceneClouds.h) has particles of median
//     radius 89 to 117 m and median quad half-size 151 to 202 m (measured over 5 seeds,
//     NearSplatFadeTest); at 100 m such a quad is taller than the screen for any fovy below
//     2 atan(1.51) = 113 degrees, so nothing is lost by fading it;
//   - maxScreenFraction 1: a full-weight quad at most as tall as the screen (one full-screen
//     fill at most per particle). With fovy 30 degrees (tan 15 deg = 0.268) a particle of radius
//     60 m (h about 120 m) fades between 224 and 448 m, one of 150 m between 560 and 1120 m;
//   - startFraction 0.5: particles closer than half the fade end are skipped (each would cover
//     more than 2 screen heights).
// The fade does remove the near part of a cloud the camera is in; the pass adds the in-cloud
// fog (CloudSheetTiles.h) or relies on the far particles for what the eye sees.
#include <cstddef>
#include <optional>
#include <vector>

#include <glm/vec3.hpp>

#include "cloudlayer/Cloud.h"
#include "cloudlayer/SplatImage.h"

namespace cloudlayer
{

/// Default near fade distance (metres): the fade end's floor, see the header comment.
inline constexpr double DEFAULT_NEAR_FADE_DISTANCE_M = 100.0;
/// Default largest fraction of the screen height a full-weight splat may cover.
inline constexpr double DEFAULT_NEAR_FADE_MAX_SCREEN_FRACTION = 1.0;
/// Default fraction of the fade end below which a splat has weight 0.
inline constexpr double DEFAULT_NEAR_FADE_START_FRACTION = 0.5;

struct NearSplatFadeSettings
{
  double nearDistanceM = DEFAULT_NEAR_FADE_DISTANCE_M;              ///< metres, in [0, 1e6], finite
  double maxScreenFraction = DEFAULT_NEAR_FADE_MAX_SCREEN_FRACTION; ///< in (0, 100]
  double startFraction = DEFAULT_NEAR_FADE_START_FRACTION;          ///< in [0, 1)
};

/// Throws InputError naming the bad field (`error: near splat fade: nearDistanceM: expected a
/// number in [0, 1e6], found -1`).
void validateNearSplatFadeSettings(const NearSplatFadeSettings& settings);

/// The fade end D_k (metres) of a particle whose quad half-size is `quadHalfSizeM` (metres,
/// >= 0), for a camera whose tan(fovy / 2) is `tanHalfFovY` (> 0). Does not validate (per
/// frame); settings as validateNearSplatFadeSettings accepts.
double nearFadeEndM(double quadHalfSizeM,
  double tanHalfFovY,
  const NearSplatFadeSettings& settings);

/// The weight w in [0, 1] of a particle at `distanceM` (metres, >= 0; NaN gives 0) from the
/// camera with quad half-size `quadHalfSizeM`. Pure, per frame, does not throw.
double nearSplatFadeWeight(double distanceM,
  double quadHalfSizeM,
  double tanHalfFovY,
  const NearSplatFadeSettings& settings = {});

/// The quad half-size of particle `i` of `particles` (splatHalfSize of s = r / 2 and tau).
double particleQuadHalfSizeM(const Particles& particles, std::size_t i);

/// The weights of every particle (positions in the camera's frame, e.g. render coordinates)
/// seen from `eye`. Throws InputError for bad settings or tanHalfFovY not in (0, 1e6).
std::vector<float> nearSplatFadeWeights(const Particles& particles,
  const glm::dvec3& eye,
  double tanHalfFovY,
  const NearSplatFadeSettings& settings = {});

/// The fill cost of a set of splats for a camera.
struct SplatFillCost
{
  double pixels = 0.0;              ///< sum over drawn splats of their quads' on-screen area (px)
  std::size_t drawnSplats = 0;      ///< splats with some area on screen (and weight > 0)
  std::size_t fullScreenSplats = 0; ///< of them, quads that cover the whole viewport
  double screenFills = 0.0;         ///< pixels / (width * height): full-screen fills per frame
};

/// Estimates the pixels the GPU fills drawing `particles` as splats with `camera`: each quad
/// (half-size splatHalfSize, in pixels focalPx * h / depth) clipped to the viewport, for
/// particles in front of `nearPlaneM` (metres > 0: a quad nearer than it is clipped away);
/// with `fade`, particles whose near fade weight is 0 are not drawn. Overlap is counted each
/// time (it is overdraw). The pass can compare `pixels` with the screen's to choose the
/// reduced-resolution offscreen target for a near cloud. Throws InputError for an invalid
/// camera (cameraBasis), nearPlaneM not > 0 or bad fade settings.
SplatFillCost estimateSplatFillCost(const Particles& particles,
  const PinholeCamera& camera,
  double nearPlaneM,
  const std::optional<NearSplatFadeSettings>& fade = std::nullopt);

} // namespace cloudlayer
