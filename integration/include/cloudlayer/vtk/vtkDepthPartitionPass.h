#pragma once
// vtkDepthPartitionPass: orders clouds 100 km away against terrain and against each other with a
// near plane of about 1 m (issue #7 item 6), by depth partitions (DepthPartitions.h).
//
// It wraps the renderer's vtkRenderStepsPass (becoming the renderer's pass). Each frame it takes
// the camera's clipping range [near, far] and splits it with cloudlayer::computeDepthPartitions
// (each partition within the relative depth tolerance for the buffer's bits, boundaries moved
// off the clouds' extents). When one partition suffices (a near scene) it renders the steps pass
// once, as if it were not there. Otherwise, for each partition from the farthest to the nearest:
// the camera's clipping range set to the partition, the steps pass rendered (the farthest
// partition clears colour and depth and draws the background and every prop; the nearer ones
// keep the colour, clear the depth, and skip the props at infinity — vtkSkybox — which would
// paint over the farther partitions; the overlay and post-process steps run with the nearest
// partition only), and the cloud pass drawing only the clouds assigned to that partition
// (vtkCloudLayerPass::SetDepthPartitions). Opaque props are drawn in each partition their
// extent reaches, clipped by its planes. The camera's clipping range, the renderer's
// preserve-buffer flags and the steps are put back afterwards.
// Only a vtkCloudLayerPass can be told its partition: a vtkCloudSplatPass (or VTK translucent
// geometry) among the steps is drawn whole in every partition, clipped by each partition's planes.
// A frame costs one Render of the steps per partition: opaque geometry is drawn (clipped) once
// per partition it reaches; the clouds once in all.
//
//   vtkNew<vtkCloudLayerPass> clouds;
//   clouds->InstallInto(renderer);      // first: the cloud pass as the translucent step
//   vtkNew<vtkDepthPartitionPass> depth;
//   depth->SetCloudLayer(clouds);
//   depth->InstallInto(renderer);       // then the partitions around the steps
#include <cstddef>
#include <vector>

#include <vtkRenderPass.h>

#include "cloudlayer/DepthPartitions.h"

class vtkCloudLayerPass;
class vtkRenderStepsPass;
class vtkRenderer;

class vtkDepthPartitionPass : public vtkRenderPass
{
public:
  static vtkDepthPartitionPass* New();
  vtkTypeMacro(vtkDepthPartitionPass, vtkRenderPass);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// Renders the delegate once per partition (see above). Reports errors with vtkErrorMacro;
  /// when the settings cannot cover the range (more partitions needed than allowed) it reports
  /// that and renders the delegate once.
  void Render(const vtkRenderState* s) override;
  void ReleaseGraphicsResources(vtkWindow* w) override;

  ///@{
  /// The renderer's steps (default nullptr: nothing is rendered).
  vtkGetObjectMacro(DelegatePass, vtkRenderStepsPass);
  virtual void SetDelegatePass(vtkRenderStepsPass* pass);
  ///@}

  ///@{
  /// The cloud pass among the steps (its clouds move the boundaries and are drawn per
  /// partition). Default nullptr: no clouds.
  vtkGetObjectMacro(CloudLayer, vtkCloudLayerPass);
  virtual void SetCloudLayer(vtkCloudLayerPass* pass);
  ///@}

  /// Makes this pass the renderer's pass around its vtkRenderStepsPass (one is created if the
  /// renderer has no pass). Reports an error if the renderer's pass is another kind. Install the
  /// cloud pass first (its InstallInto needs the steps pass as the renderer's pass).
  void InstallInto(vtkRenderer* renderer);

  ///@{
  /// The partition settings: relativeTolerance, bits and maxPartitions are used; nearM and farM
  /// are replaced by the camera's clipping range each frame. Validated (throws
  /// cloudlayer::InputError, nothing changed). Default: DepthPartitionSettings{}.
  void SetSettings(const cloudlayer::DepthPartitionSettings& settings);
  cloudlayer::DepthPartitionSettings GetSettings() const { return this->Settings; }
  ///@}

  ///@{
  /// Off: the steps pass is rendered once with the camera's range (for comparisons). Default on.
  vtkSetMacro(Enabled, bool);
  vtkGetMacro(Enabled, bool);
  vtkBooleanMacro(Enabled, bool);
  ///@}

  /// The partitions of the last Render, nearest first (one: the camera's range).
  const std::vector<cloudlayer::DepthPartition>& GetPartitions() const { return this->Partitions; }
  /// Clouds of the last Render that cross their partition's planes (their splats beyond are lost).
  std::size_t GetNumberOfClippedClouds() const { return this->ClippedClouds; }

protected:
  vtkDepthPartitionPass();
  ~vtkDepthPartitionPass() override;

  vtkRenderStepsPass* DelegatePass = nullptr;
  vtkCloudLayerPass* CloudLayer = nullptr;
  cloudlayer::DepthPartitionSettings Settings;
  bool Enabled = true;
  std::vector<cloudlayer::DepthPartition> Partitions;
  std::size_t ClippedClouds = 0;

private:
  vtkDepthPartitionPass(const vtkDepthPartitionPass&) = delete;
  void operator=(const vtkDepthPartitionPass&) = delete;
};
