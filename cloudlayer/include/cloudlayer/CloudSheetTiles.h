#pragma once
// Cloud sheet tiles (issue #7 item 5): a stratus or overcast layer is one "cloud" many
// kilometres wide (CloudBuilder's stratus: about 8 x 7 km, 300 m thick), so it cannot switch
// between impostor and splats as a whole: the camera in it would splat the whole sheet. The
// sheet is cut into tiles on a ground grid, each tile a cloud for the pass with its own bounds,
// so the pass switches tile by tile (CloudDrawMode's distance to each tile's bounds).
//
// Tiles: particle k goes to the tile (floor((x_k - x0) / T), floor((y_k - y0) / T)) of its
// centre (T the tile size, (x0, y0) the grid origin, both in the frame of the particles; the
// grid is fixed in that frame, so a tile's membership never changes as the camera moves). Each
// tile's bounds are the axis-aligned box (in that frame) holding every member's sphere of radius
// r_k, so it reaches a little past its ground cell. Default T = 1 km: a camera is within the
// fly-through switch distance (200 m, FlightSegments.h, plus CloudDrawMode's 50 m hysteresis) of
// at most 2 x 2 tiles as long as T / 2 exceeds that plus the largest particle radius (a
// stratus's is at most half its thickness, about 190 m: 440 m < 500 m), so about 4 km^2 of
// sheet is splatted, not the whole 56 (CloudBuilder's 8 x 7 km stratus: 65 to 68 tiles).
//
// In-cloud fog: while the camera is inside the layer (between its base and top) the view is
// fog at the layer's in-cloud visibility V. With the contrast threshold C (the smallest contrast
// the eye sees), the extinction is beta = -ln(C) / V (Koschmieder's relation): C = 0.02 gives
// Koschmieder's 3.912 / V; C = 0.05 gives the WMO's meteorological optical range 2.996 / V,
// the definition behind reported visibilities (METAR), which is the default here. A surface at
// distance d, seen along a path of length l_in inside the layer, keeps the transmittance
// T = exp(-beta l_in) of its radiance and takes (1 - T) of the fog colour:
//   L = T L_surface + (1 - T) L_fog                (the fog factor is 1 - T)
// so at d = V wholly inside the layer the contrast left is exactly C. The fog colour is the
// radiance deep inside the medium: for splats whose eye-pass source is S_k = a_k (1 - T_k) p
// I_k / 4 pi, the source per unit opacity S_k / (1 - T_k); sheetFogColour takes the
// opacity-weighted mean of it, sum S_k / sum (1 - T_k), over the particles the caller passes
// (e.g. the tile the camera is in). The visibility can come from the particles themselves
// (inCloudVisibilityM: the mean extinction sum_k tau_k 2 pi s_k^2 / volume, each Gaussian's
// integral over space), so fog and splats show the same cloud.
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include <glm/mat3x3.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "cloudlayer/Cloud.h"

namespace cloudlayer
{

/// Default tile size (metres): see the header comment.
inline constexpr double DEFAULT_SHEET_TILE_SIZE_M = 1000.0;
/// Contrast threshold of the meteorological optical range (WMO): 5 %; extinction 2.996 / V.
inline constexpr double MOR_CONTRAST_THRESHOLD = 0.05;
/// Koschmieder's contrast threshold: 2 %; extinction 3.912 / V.
inline constexpr double KOSCHMIEDER_CONTRAST_THRESHOLD = 0.02;

struct SheetTile
{
  int ix = 0;                           ///< grid column
  int iy = 0;                           ///< grid row
  std::vector<std::uint32_t> particles; ///< indices into the sheet's particles, increasing
  OrientedBox bounds; ///< axis-aligned in the particles' frame, holding every member's sphere
};

/// The tiles of a sheet's particles (any frame with z up: the cloud's own or the render frame),
/// non-empty ones, by (iy, ix). Every particle is in exactly one tile. Throws InputError for a
/// tile size not in [10, 1e6] m or a non-finite grid origin; particles as validateParticles.
std::vector<SheetTile> tileSheet(const Particles& particles,
  double tileSizeM = DEFAULT_SHEET_TILE_SIZE_M,
  const glm::dvec2& gridOriginM = glm::dvec2(0.0));

/// `box` after the rigid motion x -> rotation x + translationM (rotation orthonormal): the
/// centre moved, the axes turned, the half extents kept. Tile the sheet in its own frame (the
/// grid then stays fixed when the floating origin re-centres) and carry each tile's bounds into
/// the render frame with the cloud's CloudRenderTransform (CloudInstance.h).
OrientedBox rigidlyMoved(const OrientedBox& box,
  const glm::dmat3& rotation,
  const glm::dvec3& translationM);

/// The particles of one tile, in index order (for the pass, which takes a cloud's Particles).
Particles tileParticles(const Particles& particles, const SheetTile& tile);

/// A layer's vertical band (heights along the frame's z, metres) and its in-cloud visibility.
struct SheetLayerBand
{
  double baseM = 0.0;
  double topM = 0.0;                 ///< > baseM
  double inCloudVisibilityM = 100.0; ///< > 0
};

/// Throws InputError naming the bad field (`error: sheet layer: topM: expected ...`).
void validateSheetLayerBand(const SheetLayerBand& band);

/// Extinction (per metre) for visibility V (metres, > 0): -ln(contrast) / V. Throws InputError
/// for V not > 0 or a contrast not in (0, 1).
double extinctionForVisibility(double visibilityM,
  double contrastThreshold = MOR_CONTRAST_THRESHOLD);

/// True when the camera height is in [base, top].
bool cameraInsideLayer(double cameraZM, const SheetLayerBand& band);

/// Length (metres) of the part of the segment from height `cameraZM`, along a unit direction
/// whose z component is `directionZ`, over `distanceM` (>= 0), that lies in [base, top].
double inLayerPathLengthM(double cameraZM,
  double directionZ,
  double distanceM,
  const SheetLayerBand& band);

/// The fog the pass applies this frame.
struct SheetFog
{
  bool active = false;         ///< the camera is inside the layer
  double extinctionPerM = 0.0; ///< from the band's visibility and the contrast threshold
  glm::dvec3 colour{ 0.0 };    ///< L_fog (linear radiance)
};

/// The fog for a camera at height `cameraZM`: active only inside the band. Throws InputError
/// for a bad band or contrast.
SheetFog sheetFog(double cameraZM,
  const SheetLayerBand& band,
  const glm::dvec3& fogColour,
  double contrastThreshold = MOR_CONTRAST_THRESHOLD);

/// Transmittance exp(-beta l) over a path of `pathLengthM` in fog of extinction beta; the fog
/// factor is 1 minus it. Does not throw (per pixel).
double fogTransmittance(double pathLengthM, double extinctionPerM);

/// T L + (1 - T) L_fog for a surface of radiance `radiance` at `distanceM` along a unit
/// direction with z component `directionZ` from a camera at `cameraZM` (the in-layer part of
/// the path is fogged; nothing when the fog is not active).
glm::dvec3 applySheetFog(const glm::dvec3& radiance,
  const SheetFog& fog,
  const SheetLayerBand& band,
  double cameraZM,
  double directionZ,
  double distanceM);

/// sum S_k / sum (1 - exp(-tau_k)) over `indices` (all particles when empty): the radiance deep
/// in a medium of these particles. Throws InputError for mismatched sizes or no opacity at all.
glm::dvec3 sheetFogColour(const Particles& particles,
  std::span<const glm::vec3> eyeSources,
  std::span<const std::uint32_t> indices = {});

/// The mean extinction (per metre) of the particles over `volume`: sum tau_k 2 pi s_k^2 / V
/// (the box's volume; every particle's whole mass counted, so pass the box that holds them).
/// Throws InputError for a box of zero volume.
double meanExtinctionPerM(const Particles& particles, const OrientedBox& volume);

/// -ln(contrast) / meanExtinctionPerM: the in-cloud visibility the splats imply (metres).
/// Throws InputError as meanExtinctionPerM, or when the extinction is 0.
double inCloudVisibilityM(const Particles& particles,
  const OrientedBox& volume,
  double contrastThreshold = MOR_CONTRAST_THRESHOLD);

/// True when the camera is in the sheet: its height in [base, top] (cameraInsideLayer) and its
/// ground position (x, y) over the footprint of one of `tileBounds` (each box's projection along
/// its own z axis, which must be the frame's z: the tiles' boxes are axis-aligned), so a camera
/// level with the band but beside the sheet gets no fog. Band and boxes in one frame (the
/// camera's). No tiles: false. Throws InputError for a bad band.
bool cameraInSheet(const glm::dvec3& cameraM,
  const SheetLayerBand& band,
  std::span<const OrientedBox> tileBounds);

/// The band and in-cloud visibility of a sheet's own particles (a CloudBuilder stratus in any
/// frame with z up): base and top the lowest and highest particle centre (the medium's core: a
/// particle's Gaussian has fallen to exp(-2) of its peak density at its radius, and the box of
/// fitBounds, which holds every sphere, would reach a stratus's largest radius, about 190 m,
/// beyond the sheet on both sides), the visibility inCloudVisibilityM over fitBounds (every
/// particle's whole mass), so the fog shows the same cloud as the splats. Throws InputError
/// for fewer than one particle, centres all at one height, or no extinction.
SheetLayerBand sheetLayerBandOf(const Particles& particles,
  double contrastThreshold = MOR_CONTRAST_THRESHOLD);

/// Default for sheetTileSizeM: at least 25 particles a tile on average. Measured with the
/// shipped overcast_climb scene (12 stratus sheets of 600 particles, 320x180, llvmpipe, p50 of 90
/// frames, two runs each): 1 km tiles (about 9 particles each, about 700 impostor quads a frame)
/// 1.38 to 1.65 times the frame time of one cloud a sheet, 2 km tiles (about 30 each) 0.81 to
/// 0.97 times: an impostor of a handful of particles costs more than splatting them.
inline constexpr double DEFAULT_MIN_PARTICLES_PER_TILE = 25.0;

/// The tile size for a sheet: `baseTileSizeM` (in [10, 1e6]) doubled until the non-empty tiles
/// of tileSheet hold on average at least `minParticlesPerTile` (> 0) particles, or one tile holds
/// them all, or the next size would pass 1e6 m. A dense sheet keeps the base size (and with it
/// the 2 x 2 tiles near the camera of the header); a sparse one gets fewer, fuller tiles. Throws
/// InputError for a bad size or minimum, or no particles.
double sheetTileSizeM(const Particles& particles,
  double minParticlesPerTile = DEFAULT_MIN_PARTICLES_PER_TILE,
  double baseTileSizeM = DEFAULT_SHEET_TILE_SIZE_M);

} // namespace cloudlayer
