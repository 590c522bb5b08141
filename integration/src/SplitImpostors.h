#pragma once
// Internal to cloudlayer_vtk: split impostors for vtkCloudLayerPass (issue #7 item 4; the
// decisions in cloudlayer/SplitImpostor.h and CloudSplit.h). A cloud drawn as an impostor that
// holds an object is captured as two textures from the current eye with the whole cloud's
// frustum: its far part (particles behind the split plane through the object's centre) and its
// near part; each drawn on a quad perpendicular to the capture axis, the far one just behind
// the object's box and the near one just in front of it, so the depth test against the opaque
// object (drawn before the clouds) hides the far part behind the object and the near part veils
// it. A pair is captured again when SplitImpostor.h says so (the whole-cloud reasons, or the
// object off the captured split plane by more than the tolerance); its textures are deleted at
// the end of a frame in which the cloud was not split. Captures are not under the pass's pixel
// budget nor its texture pool: one pair per split cloud, held only while it is split.
#include <cstddef>
#include <cstdint>
#include <map>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include <glm/vec3.hpp>
#include <vtk_glew.h>

#include "cloudlayer/Cloud.h"
#include "cloudlayer/CloudPassCounters.h"
#include "cloudlayer/EyeScattering.h"
#include "cloudlayer/SplitImpostor.h"

class vtkOpenGLRenderWindow;

namespace cloudlayer::vtk
{

class SplatDrawer;

/// What a capture needs of one cloud (the pass's cloud record, by reference for the call).
struct SplitCloudView
{
  const Particles& particles; ///< cloud frame
  std::span<const glm::vec3> incident;
  const EyeScatteringSettings& eye;
  glm::dvec3 directionToSun{ 0.0, 0.0, 1.0 };
  glm::dvec3 originM{ 0.0 };
  std::span<const glm::vec3> centresWorld; ///< particle centres, world frame
  glm::dvec3 centreWorld{ 0.0 };           ///< of the bounding sphere framed by the capture
  double radiusM = 1.0;
  std::uint64_t shadingVersion = 0;
};

/// The two quads of a split cloud for this frame, back (far) first.
struct SplitQuadPair
{
  glm::dvec3 farCorners[4]; ///< (-r -u), (+r -u), (-r +u), (+r +u): texture (0,0) (1,0) (0,1) (1,1)
  glm::dvec3 nearCorners[4];
  GLuint farTexture = 0;
  GLuint nearTexture = 0;
};

class SplitImpostors
{
public:
  SplitImpostors() = default;
  SplitImpostors(const SplitImpostors&) = delete;
  SplitImpostors& operator=(const SplitImpostors&) = delete;

  /// Brings cloud `cloud`'s split pair up to date for `object` seen from `eye` at `resolution`
  /// texels: captures both parts when decideSplitImpostor says so (counting two captures and
  /// two sorts in `counters`, the eye colours' time in `shadingMs`). Call with a GL context
  /// current, blending set to premultiplied over (ONE, ONE_MINUS_SRC_ALPHA); it changes the
  /// depth test (off), scissor (off) and the bound texture. Returns false with `error` set when
  /// a capture failed (the cloud's pair is then dropped). Throws cloudlayer::InputError for bad
  /// input (decisions).
  bool update(vtkOpenGLRenderWindow* window,
    SplatDrawer& drawer,
    std::size_t cloud,
    const SplitCloudView& view,
    const OrientedBox& object,
    const glm::dvec3& eye,
    const glm::dvec3& upHint,
    int resolution,
    double toleranceDeg,
    double splitToleranceM,
    double exposure,
    CloudPassCounters& counters,
    double& shadingMs,
    std::string& error);

  /// The quads of cloud `cloud` for the object's current box from the current eye (`minAheadM`:
  /// the near quad at least that far ahead of the eye, e.g. the camera's near distance); empty
  /// when the cloud has no pair.
  std::optional<SplitQuadPair> quads(std::size_t cloud,
    const OrientedBox& object,
    const glm::dvec3& eye,
    double minAheadM) const;

  /// Whether cloud `cloud` has a captured pair.
  bool has(std::size_t cloud) const;

  /// Deletes the pairs of clouds not updated since the last endFrame (context current).
  void endFrame();
  /// Forgets every pair (the clouds were removed); their textures are deleted at the next
  /// update, endFrame or releaseGraphicsResources (a context is current there).
  void forget();
  void releaseGraphicsResources();

  std::uint64_t bytes() const;
  std::size_t textures() const;

private:
  struct Pair
  {
    SplitImpostorCapture capture;
    glm::dvec3 right{ 1.0, 0.0, 0.0 }; ///< the capture frustum's axes (unit)
    glm::dvec3 up{ 0.0, 0.0, 1.0 };
    double tanHalf = 0.0; ///< tan of the frustum's half angle
    GLuint farTexture = 0;
    GLuint nearTexture = 0;
    int resolution = 0;
    bool used = false;
  };
  bool capture(vtkOpenGLRenderWindow* window,
    SplatDrawer& drawer,
    Pair& pair,
    const SplitCloudView& view,
    const OrientedBox& object,
    const glm::dvec3& eye,
    const glm::dvec3& upHint,
    int resolution,
    double exposure,
    CloudPassCounters& counters,
    double& shadingMs,
    std::string& error);
  void deletePending();

  std::map<std::size_t, Pair> pairs;
  std::vector<GLuint> pendingDelete;
  GLuint fbo = 0;
};

} // namespace cloudlayer::vtk
