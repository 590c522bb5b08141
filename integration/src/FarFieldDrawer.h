#pragma once
// Internal to cloudlayer_vtk: vtkCloudLayerPass's far field (issue #7 item 5; the decisions in
// cloudlayer/FarFieldImpostors.h and FarFieldCaptures.h). Clouds beyond the far-field distance
// are merged into shared sector impostors, one per sector of a ring around the eye (Flight
// Simulator 2004's ring of impostors):
//  - update(): lays the clouds out around an anchor (layoutFarField, again with hysteresis when
//    needsFarFieldReanchor says so) and says which clouds the sectors hold this frame (the pass
//    skips them). A sector the eye is (nearly) inside of, whose sphere cannot be framed, leaves
//    its members to the pass (drawn alone).
//  - requests(): for each sector in view, decideSectorImpostor plus the resolution, shading and
//    exposure state (makeSectorRequest).
//  - capture(): a served sector's members rendered into one texture (the pass's capture path
//    for several clouds: each member's eye-pass colours for this eye, all their particles sorted
//    back to front together, the splat shader, a symmetric frustum framing the sector's bounding
//    sphere from the eye); the texture comes from the pass's pool (acquire callback).
//  - drawnBackToFront(): the sectors to draw this frame, farthest first (the pass draws them
//    before its near clouds, with its impostor quad shader).
// GL state: capture() binds its framebuffer (pushed and popped), viewport, clear colour, colour
// mask and depth test, and restores them; the caller has set blending (premultiplied).
#include <cstddef>
#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <span>
#include <string>
#include <tuple>
#include <vector>

#include <glm/vec3.hpp>
#include <vtk_glew.h>

#include "cloudlayer/Cloud.h"
#include "cloudlayer/EyeScattering.h"
#include "cloudlayer/FarFieldCaptures.h"
#include "cloudlayer/FarFieldImpostors.h"

class vtkOpenGLRenderWindow;

namespace cloudlayer::vtk
{
class SplatDrawer;

/// What the far field needs of one of the pass's clouds (pointers into the pass's own data,
/// valid for the frame).
struct FarFieldCloudView
{
  const Particles* particles = nullptr;
  const std::vector<glm::vec3>* incident = nullptr;
  const EyeScatteringSettings* eye = nullptr;
  const std::vector<glm::vec3>* centresWorld = nullptr;
  glm::dvec3 directionToSun{ 0.0, 0.0, 1.0 };
  glm::dvec3 originM{ 0.0 };
  glm::dvec3 centreWorld{ 0.0 };
  double radiusM = 1.0;
  std::uint64_t shadingVersion = 0;
};

/// A sector's quad: in the plane through the sector's centre facing the capture eye, the
/// rectangle of its framing (FarFieldCaptures.h); corners in texture order (0,0) (1,0) (0,1)
/// (1,1).
struct SectorQuad
{
  glm::dvec3 corners[4]{};
  float texU = 1.0f; ///< the texture coordinates the capture covers: [0, texU] x [0, texV]
  float texV = 1.0f;
};

/// A sector to draw: its texture, quad, the exposure it was captured at and its pool key.
struct SectorDraw
{
  GLuint texture = 0;
  SectorQuad quad;
  double captureExposure = 0.0;
  std::size_t poolKey = 0;
  double distanceM = 0.0;
};

class FarFieldDrawer
{
public:
  /// Pool keys of sectors start here (cloud indices are below it).
  static constexpr std::size_t POOL_KEY_BASE = std::size_t(1) << 48;
  static bool isSectorKey(std::size_t key) { return key >= POOL_KEY_BASE; }

  FarFieldDrawer() = default;
  ~FarFieldDrawer();
  FarFieldDrawer(const FarFieldDrawer&) = delete;
  FarFieldDrawer& operator=(const FarFieldDrawer&) = delete;

  /// Forgets the layout and every capture (the textures belong to the caller's pool).
  void reset();
  /// The sector with pool key `key` lost its texture (pool eviction or out of view).
  void dropKey(std::size_t key);

  /// The mask of the last update (empty before the first).
  const std::vector<char>& mask() const { return this->farMask; }
  /// Lays out (or keeps) the far field for `eyeM`; returns per cloud whether a sector holds it
  /// this frame. Throws InputError for bad settings.
  const std::vector<char>& update(std::span<const FarFieldCloudView> clouds,
    const FarFieldSettings& settings, const glm::dvec3& eyeM);

  /// The requests of the sectors in view (`visible(centre, radius)`); request.sector indexes
  /// this frame's view list. `exposureOk(captureExposure)` says whether a capture can be drawn
  /// at the pass's exposure now.
  std::vector<SectorRequest> requests(std::span<const FarFieldCloudView> clouds,
    const glm::dvec3& eyeM, const glm::dvec3& upHint,
    const std::function<bool(const glm::dvec3&, double)>& visible, int viewportHeightPx,
    double fovyDeg, int minResolution, int maxResolution,
    const std::function<bool(double)>& exposureOk);

  /// Captures the requests `served` (indices into the last requests()) from `eyeM`, textures
  /// from `acquire(poolKey, resolution)` (0: none, the sector is not drawn this frame). Returns
  /// the number captured; `shadingMs` grows by the eye-pass time; an error sets `error` and
  /// stops.
  int capture(vtkOpenGLRenderWindow* window, SplatDrawer& drawer,
    std::span<const FarFieldCloudView> clouds, std::span<const SectorRequest> requests,
    std::span<const std::size_t> served, const glm::dvec3& eyeM, double exposure, const std::function<GLuint(std::size_t, int)>& acquire, double& shadingMs,
    std::string& error);

  /// The sectors in view with a capture, farthest first.
  std::vector<SectorDraw> drawnBackToFront() const;

  /// Every pool key a sector was given (to release them all when the far field goes).
  std::vector<std::size_t> poolKeys() const;
  /// Clouds the sectors hold this frame.
  std::size_t farClouds() const { return this->farCount; }
  void releaseGraphicsResources();

private:
  using Key = std::tuple<std::uint32_t, int, int>; // group, ring, azimuth
  struct Slot
  {
    std::size_t poolKey = 0;
    std::optional<SectorCapture> capture;
    int resolution = 0;
    SectorQuad quad;
    GLuint texture = 0;
    double captureExposure = 0.0;
    std::uint64_t shadingSum = 0;
  };
  struct InView
  {
    std::size_t sector = 0; // index into layout.sectors
    Slot* slot = nullptr;
    double distanceM = 0.0;
    SectorFraming framing;
  };

  std::optional<FarFieldLayout> layout;
  std::vector<FarFieldCloud> farClouds_;
  FarFieldSettings settings;
  std::size_t cloudCount = 0;
  std::map<Key, Slot> slots;
  std::map<std::size_t, Key> keyOfPoolKey;
  std::size_t nextPoolKey = POOL_KEY_BASE;
  std::vector<char> farMask;
  std::size_t farCount = 0;
  std::vector<InView> inView;
  GLuint fbo = 0;
  int lastViewportHeightPx = 1; // of the last requests()
  double lastFovyDeg = 30.0;
};

} // namespace cloudlayer::vtk
