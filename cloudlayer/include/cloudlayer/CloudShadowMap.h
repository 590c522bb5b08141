#pragma once
// Clouds shading each other (DESIGN.md §3; issue #5 item 4): a coarse optical-depth map over a
// whole field along the sun direction, so that each cloud gets its own I_0 and a layer under an
// overcast is not fully sunlit. The forward pass of each cloud (ForwardScattering.h) handles the
// cloud's self-shadowing; this map only answers "how much optical depth of OTHER clouds lies
// between this point and the sun".
//
// Geometry: an orthographic raster in the plane perpendicular to the sun (LightFrame.h, light
// travelling from the sun), fitted to the union of every particle's projected 3 s disc, with
// square cells of `cellSizeM`. Depth is measured along the direction the light travels, so
// "upstream" (towards the sun) is smaller depth.
//
// What a cell holds: for each cloud whose particles reach it, one entry with
//   - tau: the cell-average of the cloud's column optical depth. A particle's column optical
//     depth at distance rho from its centre, across the beam, is the projected integral of its
//     Gaussian (Cloud.h): tau_k exp(-rho^2 / (2 s_k^2)). It is splatted by sampling that at the
//     centres of the cells within 3 s_k and renormalising the samples so that their sum times the
//     cell area is the exact integral 2 pi s_k^2 tau_k: the particle's total "shadow" is kept
//     however small it is next to a cell (a cumulus mediocris of CloudBuilder has s of 17-43 m,
//     5th to 95th percentile, under a cell), and one wider than a cell is sampled as it is;
//   - the tau-weighted mean and standard deviation of the depth of that material along the
//     light (each particle's own spread s_k along the beam included).
// So a cloud is excluded from its own shadow by its id: a query for cloud i skips cell entries
// of cloud i. Another cloud's column in the cell is taken as a Gaussian in depth, and the part of
// it upstream of a point at depth d is tau * Phi((d - mean) / sd): a cloud entirely downstream
// of the point contributes nothing, one entirely upstream its whole column, and one that
// straddles the point (a cumulus poking into a sheet) the part above.
//
// Each cloud's transmittance is the mean over the cells it covers of exp(-tau_other), weighted
// by the cloud's own opacity in the cell (1 - exp(-tau_self)) — where the cloud intercepts the
// light is where its I_0 matters — with tau_other evaluated at the cloud's entry depth in that
// cell (its mean depth minus two standard deviations: where the sunlight meets it). Then
// I_0 = sunlight * T.
//
// Known biases, stated:
//   - exp(-tau) counts every photon scattered by another cloud as lost. Cloud droplets scatter
//     forward (g about 0.85), so the light coming through a thick cloud is much more than
//     exp(-tau): this is an underestimate of I_0 under thick clouds (dark shadows). The setting
//     `extinctionScale` scales the optical depth of the shadowing clouds; 1 (the default) is the
//     plain exponential, a delta-Eddington-like allowance would be 1 - a g^2 (about 0.28 for
//     a = 1, g = 0.85), which is not validated here and therefore not the default;
//   - a cell-average tau put through exp overestimates the attenuation of a broken column
//     (Jensen: mean exp(-tau) >= exp(-mean tau)); finer cells reduce it;
//   - the light arriving from the sky, and light reflected by other clouds, are not counted.
//
// Cost: building visits each particle's 3 s stencil once (a few cells for cumulus at 100 m
// cells); a lookup reads the entries of four cells. Measured (one thread, shared 2-core
// machine, medians of 5): 226 cumulus mediocris of a CloudField, 1.36 M particles, 145 ms to
// build at 100 m at load average 2 (150-440 ms at load 6-9), 220 ms at 50 m, whatever the sun's
// elevation; from CloudInstances 8 % slower than from ready render particles (whose copy costs
// 26 ms more); a point lookup 0.11 us with the sun 60 degrees up, 0.48 us at 5 degrees (longer
// columns cross more clouds); transmittance() is precomputed. Rebuild it when the sun has
// moved past the re-shade threshold (off the render thread), not per frame.
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include <glm/vec3.hpp>

#include "cloudlayer/Cloud.h"
#include "cloudlayer/CloudInstance.h"
#include "cloudlayer/LightFrame.h"

namespace cloudlayer
{

struct CloudShadowMapSettings
{
  /// Edge of a square cell (metres), in [1, 10000]. 100 m: a cumulus mediocris (about 1 km
  /// across) spans about 10 x 10 cells, enough to put half a cloud in another's shadow, and a
  /// field 25 km across needs 6e4 cells (0.6 MB with its entries). Measured on a CloudField of
  /// 226 cumulus mediocris: going to 50 m changes a cloud's transmittance by 0.003-0.006 on
  /// average and 0.03 at most (sun 60, 20, 5 degrees up) for 1.4-1.5x the build time; a smooth
  /// case (tests) changes by 0.002.
  double cellSizeM = 100.0;
  /// Most cells the map may have (1 to 10^8; 4 bytes of offsets each); a field too wide for
  /// the cell size throws InputError rather than exhausting memory.
  std::size_t maxCells = 4'000'000;
  /// Scales the optical depth of the shadowing clouds, in (0, 1]; see the header comment.
  double extinctionScale = 1.0;
};

/// Throws InputError naming the bad setting and the value found.
void validateCloudShadowMapSettings(const CloudShadowMapSettings& settings);

class CloudShadowMap
{
public:
  /// No cloud: the index a point query uses to mean "exclude nothing".
  static constexpr std::size_t NO_CLOUD = static_cast<std::size_t>(-1);

  /// One entry: cloud `cloud`'s material in one cell.
  struct Entry
  {
    std::uint32_t cloud = 0;
    float tau = 0.0f;        ///< cell-average column optical depth (extinctionScale not applied)
    float meanDepthM = 0.0f; ///< along the light, relative to the map's depth origin
    float depthSdM = 0.0f;   ///< > 0
  };

  /// Builds the map for `clouds` (each one cloud's particles, all in the same local frame,
  /// metres) lit from `directionToSun` (finite, non-zero; normalised here; it may point below
  /// the horizon — the map is geometry only, the sunlight passed to `sunlight` says how much
  /// light there is). Cloud i of the span is cloud i of the queries. No clouds gives an empty
  /// map (every transmittance 1). Throws InputError for bad settings, a bad direction, a bad
  /// particle (validateParticles, the message naming the cloud) or too many cells.
  CloudShadowMap(std::span<const Particles> clouds,
    const glm::dvec3& directionToSun,
    const CloudShadowMapSettings& settings = {});

  /// The same for a field's instances (CloudInstance.h), in the render frame: each instance's
  /// particles are put through its transform on the fly (no copy of renderParticles), so
  /// `directionToSun` is in the render frame's east-north-up axes. Cloud i is instances[i].
  CloudShadowMap(std::span<const CloudInstance> instances,
    const glm::dvec3& directionToSun,
    const CloudShadowMapSettings& settings = {});

  /// Optical depth of the clouds other than `excludeCloud` (NO_CLOUD: of every cloud) between
  /// `point` (the local frame) and the sun, bilinear between cell centres, extinctionScale
  /// applied. 0 outside the map. Throws InputError for a non-finite point or an index that is
  /// neither a cloud nor NO_CLOUD.
  double opticalDepthToSun(const glm::dvec3& point, std::size_t excludeCloud = NO_CLOUD) const;

  /// The fraction of sunlight that reaches cloud `cloud` past the other clouds, in [0, 1]: see
  /// the header comment. 1 for a cloud with no particles. Throws InputError for a bad index.
  double transmittance(std::size_t cloud) const;

  /// I_0 for cloud `cloud`: sunlight * transmittance(cloud) (ForwardScatteringSettings::sunlight).
  /// Throws InputError for a bad index or a sunlight colour that is negative or not finite.
  glm::dvec3 sunlight(std::size_t cloud, const glm::dvec3& sunlightAboveClouds) const;

  std::size_t cloudCount() const { return mCloudCount; }
  const LightFrame& frame() const { return mFrame; }
  const CloudShadowMapSettings& settings() const { return mSettings; }
  int width() const { return mWidth; }
  int height() const { return mHeight; }
  /// Entries held (summed over cells) and bytes held by the map.
  std::size_t entryCount() const { return mEntries.size(); }
  std::size_t bytes() const;
  /// The entries of cell (x, y), 0 <= x < width, 0 <= y < height.
  std::span<const Entry> cell(int x, int y) const;

private:
  void build(std::span<const Particles* const> clouds,
    std::span<const CloudRenderTransform> transforms,
    const glm::dvec3& directionToSun,
    const CloudShadowMapSettings& settings);
  double upstreamTauInCell(int x, int y, double depthM, std::size_t excludeCloud) const;

  CloudShadowMapSettings mSettings;
  LightFrame mFrame;
  std::size_t mCloudCount = 0;
  double mU0 = 0.0; ///< light-space u of the left edge of cell column 0
  double mV0 = 0.0;
  double mDepth0 = 0.0; ///< depth (along the light) of the entries' origin
  int mWidth = 0;
  int mHeight = 0;
  std::vector<std::uint32_t> mCellStart; ///< width * height + 1 offsets into mEntries
  std::vector<Entry> mEntries;
  std::vector<double> mTransmittance; ///< per cloud
};

} // namespace cloudlayer
