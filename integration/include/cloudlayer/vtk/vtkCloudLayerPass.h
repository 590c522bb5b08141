#pragma once
// vtkCloudLayerPass: draws clouds into VTK's frame as impostors (SkyWorks, Harris 2002;
// DESIGN.md §2), switching per cloud to direct particle splats when the camera is inside or near
// it (fly-through), all sorted back to front together.
//
// A translucent render pass like vtkCloudSplatPass (same cloud API): it renders its delegate
// (VTK's translucent pass), then the clouds on top of the opaque scene, depth-tested against it
// (GL_LEQUAL, no depth writes), and puts back the GL state it changed.
//  - Impostor: the cloud's own particles rendered, sorted back to front, into a texture
//    (premultiplied RGBA8) with a projection framing its bounding sphere from the current eye,
//    with the eye colours for that eye and the pass's exposure; then drawn for many frames on a
//    quad through the cloud's centre facing the capture eye. It is captured again only when
//    ImpostorRule.h says so (angular error above the tolerance, resolution rose, shading
//    changed), within the per-frame pixel budget (ImpostorBudget.h, most urgent first), with
//    textures from a pool under a memory cap (ImpostorPool.h). A cloud with no impostor that is
//    not served by the budget (or for which the pool has no room) is drawn as splats that frame.
//  - Splats: when the camera is within the switch distance of the cloud's own bounds
//    (CloudDrawMode.h, with hysteresis), the particles are drawn directly as vtkCloudSplatPass
//    draws them (colours for the current eye every frame). A switch is cross-faded over
//    crossFadeSeconds (the outgoing form's weight falls as the incoming one's rises).
//    With nearOffscreenScale < 1 the splats go into an offscreen target of that scale (the
//    frame's depth copied into it, nearest) composited back over the frame (bilinear); with
//    nearFadeDistanceM > 0 particles near the camera fade out (NearSplatFade.h).
//  - Order: impostor quads and splat clouds back to front by the distance of the cloud's centre
//    from the eye; consecutive splat clouds are merged and their particles sorted together.
//  - Objects (SetObjects, AddObject): a cloud drawn as an impostor that holds one is split into
//    a far-part and a near-part impostor around it (split_clouds counts them).
//  - Sheets (AddSheet): a stratus or overcast layer cut into tiles, each a cloud above, plus
//    the in-cloud fog (SheetFog.cxx) over the whole frame while the camera is in the sheet.
//  - Far field (farFieldDistanceM > 0; 0 = off, exactly the pass without it): clouds beyond the
//    distance (horizontally from an anchor near the eye) are merged into shared sector
//    impostors, one per sector of a ring around the eye (FarFieldImpostors.h), each captured
//    with its members' particles sorted together into one texture and drawn farthest first,
//    behind the near clouds. A sector with no capture (or whose members changed) is captured
//    that frame whatever the budget; a stale one within what the near clouds left of it
//    (FarFieldCaptures.h). impostors_drawn and impostors_regenerated count sectors too;
//    far_field_* counters give their shares.
// Settings: cloudlayer::CloudPassSettings (mode auto | splats | impostors, ...). Counters of the
// last frame: GetCounters() (CONTRACTS.md §7).
//
//   vtkNew<vtkCloudLayerPass> clouds;
//   clouds->AddCloud(particles, shading.incident, phase, directionToSun, originM);
//   clouds->InstallInto(renderer);
#include <cstddef>
#include <memory>
#include <span>
#include <vector>
#include <vector>

#include <glm/vec3.hpp>
#include <vtkRenderPass.h>

#include "cloudlayer/Cloud.h"
#include "cloudlayer/CloudDrawMode.h"
#include "cloudlayer/CloudPassCounters.h"
#include "cloudlayer/CloudPassSettings.h"
#include "cloudlayer/DepthPartitions.h"
#include "cloudlayer/CloudSheetTiles.h"
#include "cloudlayer/EyeScattering.h"
#include "cloudlayer/FloatingOrigin.h"
#include "cloudlayer/PhaseFunction.h"
#include "cloudlayer/SplatOrder.h"

class vtkProp3D;
class vtkRenderer;

class vtkCloudLayerPass : public vtkRenderPass
{
public:
  static vtkCloudLayerPass* New();
  vtkTypeMacro(vtkCloudLayerPass, vtkRenderPass);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// Renders the delegate, then the clouds. Reports GL failures with vtkErrorMacro.
  void Render(const vtkRenderState* s) override;
  void ReleaseGraphicsResources(vtkWindow* w) override;

  ///@{
  /// The pass rendered before the clouds (VTK's translucent pass). Default nullptr.
  vtkGetObjectMacro(TranslucentPass, vtkRenderPass);
  virtual void SetTranslucentPass(vtkRenderPass* pass);
  ///@}

  /// Makes this pass the translucent step of `renderer`'s vtkRenderStepsPass, as
  /// vtkCloudSplatPass::InstallInto does.
  void InstallInto(vtkRenderer* renderer);

  ///@{
  /// Factor from linear radiance (sun irradiance 1) to the frame's [0, 1] values, clamped to
  /// [0, 1e6]. Default 1. A change invalidates every impostor (its shading changed).
  void SetExposure(double exposure);
  double GetExposure() const { return this->Exposure; }
  ///@}

  /// As vtkCloudSplatPass::AddCloud. Returns the cloud's index.
  int AddCloud(const cloudlayer::Particles& particles, std::span<const glm::vec3> incident,
    const cloudlayer::PhaseFunction& phase, const glm::dvec3& directionToSun,
    const glm::dvec3& originM = glm::dvec3(0.0));
  /// As vtkCloudSplatPass::SetCloudEyeSettings; invalidates the cloud's impostor.
  void SetCloudEyeSettings(int index, const cloudlayer::EyeScatteringSettings& settings);
  /// Replaces cloud `index`'s pass 1 light (one per particle) after a re-shade; invalidates its
  /// impostor and counts a reshade. Throws cloudlayer::InputError for a bad index or size.
  void SetCloudIncident(int index, std::span<const glm::vec3> incident);
  /// The cloud's shading changed some other way: its impostor is captured again. Counts a
  /// reshade. Throws cloudlayer::InputError for a bad index.
  void MarkCloudShadingChanged(int index);
  void RemoveAllClouds();
  int GetNumberOfClouds() const;
  std::size_t GetNumberOfParticles() const;

  ///@{
  /// Every setting of the pass (validated: throws cloudlayer::InputError, nothing changed).
  void SetSettings(const cloudlayer::CloudPassSettings& settings);
  cloudlayer::CloudPassSettings GetSettings() const;
  ///@}

  ///@{
  /// When a kept particle order of splat clouds goes stale. Default: cloudlayer::ResortRule{}.
  void SetResortRule(const cloudlayer::ResortRule& rule);
  cloudlayer::ResortRule GetResortRule() const;
  ///@}

  ///@{
  /// The time step of one Render for the cross-fades (seconds, >= 0): 0 (the default) uses the
  /// wall clock between Renders; a fixed step makes a run reproducible (benchmarks, tests).
  vtkSetClampMacro(FrameSeconds, double, 0.0, 10.0);
  vtkGetMacro(FrameSeconds, double);
  ///@}

  /// The floating origin re-centred (FloatingOrigin.h): carries every cloud into the new render
  /// frame (its particles turned about its origin, the origin, sun direction and bounds moved;
  /// CloudRebase.h). Impostors stay valid (their capture records and quads are carried too:
  /// nothing moved in the world), and so are the kept particle orders. The far field is laid out
  /// afresh around the eye (its sectors captured again) and split pairs are captured again.
  /// Throws cloudlayer::InputError while the pass holds sheets (AddSheet: their bands are not
  /// carried yet).
  void RebaseClouds(const cloudlayer::RenderRebase& rebase);
  /// Removes cloud `index` (its impostor texture goes back to the pool); the clouds after it
  /// move down one index. Throws cloudlayer::InputError for a bad index, or while the pass holds
  /// sheets (their tiles' indices would move).
  void RemoveCloud(int index);
  /// Scales cloud `index`'s drawing (impostor and splats, opacity and colour together) by `fade`
  /// in [0, 1] (default 1): streamed clouds fade in and out (CloudStreaming.h). Nothing is
  /// captured again. Throws cloudlayer::InputError for a bad index or a fade outside [0, 1].
  void SetCloudFade(int index, double fade);
  double GetCloudFade(int index) const;

  /// What the last Render did (CONTRACTS.md §7).
  cloudlayer::CloudPassCounters GetCounters() const;
  /// How cloud `index` was drawn by the last Render (its mode after the fly-through rule; during
  /// a cross-fade the incoming mode). Throws cloudlayer::InputError for a bad index.
  cloudlayer::CloudDrawMode GetCloudDrawMode(int index) const;
  /// The side of cloud `index`'s impostor texture (0 for none).
  int GetCloudImpostorResolution(int index) const;
  /// GL textures the pass holds now (impostors, held and free): bounded by the pool's cap.
  std::size_t GetNumberOfTextures() const;

  ///@{
  /// Depth partitions (vtkDepthPartitionPass, DepthPartitions.h). While set, a Render draws only
  /// the clouds that cloudlayer::assignDepthItem puts into partition `current` of `partitions`
  /// (their items as GetCloudDepthItems makes them for the camera of that Render). One frame is
  /// the Renders from the farthest partition (current = size - 1, which starts the frame: clock,
  /// frame count, counters and regeneration budget start anew) to the nearest (current = 0);
  /// the counters add up over them. Throws cloudlayer::InputError for current >= size.
  void SetDepthPartitions(std::span<const cloudlayer::DepthPartition> partitions, std::size_t current);
  /// Back to one Render per frame drawing every cloud (the default).
  void ClearDepthPartitions();
  /// Each cloud's depth item seen from `eye` along unit `forward`: translucent, its bounding
  /// sphere's extent (every splat quad inside it), the reference depth its centre's (where its
  /// impostor quad and its sort distance are).
  std::vector<cloudlayer::DepthItem> GetCloudDepthItems(
    const glm::dvec3& eye, const glm::dvec3& forward) const;
  ///@}

  ///@{
  /// Objects (aircraft) the clouds are split around (DESIGN.md §2 "Objects in clouds";
  /// SplitImpostor.h): a cloud drawn as an impostor whose bounds meet an object's box
  /// (CloudSplit.h) is drawn as a far part behind the object and a near part in front of it,
  /// each its own impostor, so that the opaque object is veiled by the cloud in front of it and
  /// hides the cloud behind it. Clouds drawn as splats need no split (each particle is depth
  /// tested). SetObjects replaces the explicit boxes (world frame, metres: the frame of the
  /// camera) and keeps them until changed; AddObject adds a prop whose world bounds
  /// (vtkProp3D::GetBounds, an axis-aligned box) are read at every Render while it is visible.
  /// A cloud meeting several objects is split around the first (the boxes, then the props, in
  /// the order given). Throws cloudlayer::InputError for a box with a non-finite or negative
  /// extent.
  void SetObjects(std::span<const cloudlayer::OrientedBox> boxes);
  void AddObject(vtkProp3D* prop);
  void RemoveAllObjects();
  ///@}

  ///@{
  /// Sheets (issue #7 item 5; CloudSheetTiles.h): a stratus or overcast layer's particles (its
  /// own frame, z up, moved by originM like AddCloud's) cut into tiles of `tileSizeM` on a grid
  /// fixed in that frame (tileSheet), each tile added as a cloud of its own (AddCloud with the
  /// tile's particles and incident light), so the fly-through switch, the impostor budget, the
  /// sort and the counters work tile by tile. `band` is the layer's base and top in the same
  /// frame as the particles (world z = band + originM.z) with its in-cloud visibility. While the
  /// camera is in the sheet (cameraInSheet: in the band and over a tile) and the setting
  /// sheetFog is on, the pass draws the in-cloud fog after the clouds: a full-screen quad over
  /// the opaque scene and the clouds from the scene's depth, transmittance
  /// fogTransmittance(inLayerPathLengthM, extinctionForVisibility(V)) (the WMO's 5 % contrast
  /// left at V), colour sheetFogColour of the tile under the camera for the current eye, times
  /// the exposure. Outside every sheet no fog work at all. Returns the sheet's index; throws
  /// cloudlayer::InputError for a bad band or tile size, or as AddCloud.
  int AddSheet(const cloudlayer::Particles& particles, std::span<const glm::vec3> incident,
    const cloudlayer::PhaseFunction& phase, const glm::dvec3& directionToSun,
    const cloudlayer::SheetLayerBand& band, const glm::dvec3& originM = glm::dvec3(0.0),
    double tileSizeM = cloudlayer::DEFAULT_SHEET_TILE_SIZE_M);
  int GetNumberOfSheets() const;
  /// The cloud indices of sheet `index`'s tiles (for SetCloudEyeSettings, GetCloudDrawMode).
  /// Throws cloudlayer::InputError for a bad index.
  std::vector<int> GetSheetClouds(int index) const;
  /// Fog quads the last Render drew (0 or 1: the first sheet, in AddSheet order, the camera is
  /// in). Not a CONTRACTS.md §7 counter (those names are fixed).
  int GetSheetFogDraws() const;
  /// The fog of the last Render (active false when none was drawn): extinction and linear colour.
  cloudlayer::SheetFog GetLastSheetFog() const;
  ///@}

protected:
  vtkCloudLayerPass();
  ~vtkCloudLayerPass() override;

  vtkRenderPass* TranslucentPass = nullptr;
  double Exposure = 1.0;
  double FrameSeconds = 0.0;

private:
  vtkCloudLayerPass(const vtkCloudLayerPass&) = delete;
  void operator=(const vtkCloudLayerPass&) = delete;

  struct Internals;
  std::unique_ptr<Internals> Internal;
};
