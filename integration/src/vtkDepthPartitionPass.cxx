#include "cloudlayer/vtk/vtkDepthPartitionPass.h"

#include <algorithm>
#include <cmath>
#include <exception>

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include <vtkCamera.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkProp.h>
#include <vtkRenderState.h>
#include <vtkRenderStepsPass.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>

#include "cloudlayer/vtk/vtkCloudLayerPass.h"

vtkStandardNewMacro(vtkDepthPartitionPass);
vtkCxxSetObjectMacro(vtkDepthPartitionPass, DelegatePass, vtkRenderStepsPass);
vtkCxxSetObjectMacro(vtkDepthPartitionPass, CloudLayer, vtkCloudLayerPass);

vtkDepthPartitionPass::vtkDepthPartitionPass() = default;

vtkDepthPartitionPass::~vtkDepthPartitionPass()
{
  this->SetDelegatePass(nullptr);
  this->SetCloudLayer(nullptr);
}

void vtkDepthPartitionPass::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "DelegatePass: " << (this->DelegatePass ? "set" : "(none)") << "\n";
  os << indent << "CloudLayer: " << (this->CloudLayer ? "set" : "(none)") << "\n";
  os << indent << "Enabled: " << this->Enabled << "\n";
  os << indent << "RelativeTolerance: " << this->Settings.relativeTolerance << "\n";
  os << indent << "Bits: " << this->Settings.bits << "\n";
  os << indent << "Partitions: " << this->Partitions.size() << "\n";
}

void vtkDepthPartitionPass::SetSettings(const cloudlayer::DepthPartitionSettings& settings)
{
  cloudlayer::validateDepthPartitionSettings(settings);
  this->Settings = settings;
  this->Modified();
}

void vtkDepthPartitionPass::InstallInto(vtkRenderer* renderer)
{
  if (!renderer)
  {
    vtkErrorMacro(<< "InstallInto: no renderer");
    return;
  }
  vtkRenderPass* current = renderer->GetPass();
  if (current == this)
  {
    return;
  }
  vtkRenderStepsPass* steps = vtkRenderStepsPass::SafeDownCast(current);
  if (!steps && current)
  {
    vtkErrorMacro(<< "InstallInto: the renderer's pass is a " << current->GetClassName()
                  << ", not a vtkRenderStepsPass");
    return;
  }
  if (!steps)
  {
    vtkNew<vtkRenderStepsPass> created;
    this->SetDelegatePass(created);
  }
  else
  {
    this->SetDelegatePass(steps);
  }
  renderer->SetPass(this);
}

void vtkDepthPartitionPass::ReleaseGraphicsResources(vtkWindow* w)
{
  if (this->DelegatePass)
  {
    this->DelegatePass->ReleaseGraphicsResources(w);
  }
}

void vtkDepthPartitionPass::Render(const vtkRenderState* s)
{
  this->NumberOfRenderedProps = 0;
  this->ClippedClouds = 0;
  if (!this->DelegatePass)
  {
    vtkErrorMacro(<< "no delegate pass (InstallInto a renderer first)");
    return;
  }
  vtkRenderer* ren = s->GetRenderer();
  vtkCamera* camera = ren->GetActiveCamera();
  double range[2] = { 0.0, 0.0 };
  camera->GetClippingRange(range);
  this->Partitions.assign(1, cloudlayer::DepthPartition{ range[0], range[1] });
  const auto renderOnce = [&]() {
    if (this->CloudLayer)
    {
      this->CloudLayer->ClearDepthPartitions();
    }
    this->DelegatePass->Render(s);
    this->NumberOfRenderedProps += this->DelegatePass->GetNumberOfRenderedProps();
  };
  // One partition suffices (formula (3)): exactly the steps pass, nothing else per frame.
  if (!this->Enabled || camera->GetParallelProjection() || !(range[0] > 0.0) ||
    !(range[1] > range[0]) ||
    range[1] / range[0] <=
      cloudlayer::maxPartitionRatio(this->Settings.relativeTolerance, this->Settings.bits))
  {
    renderOnce();
    return;
  }
  double position[3];
  double direction[3];
  camera->GetPosition(position);
  camera->GetDirectionOfProjection(direction);
  const glm::dvec3 eye(position[0], position[1], position[2]);
  const glm::dvec3 forward = glm::normalize(glm::dvec3(direction[0], direction[1], direction[2]));
  const std::vector<cloudlayer::DepthItem> items = this->CloudLayer
    ? this->CloudLayer->GetCloudDepthItems(eye, forward)
    : std::vector<cloudlayer::DepthItem>{};
  cloudlayer::DepthPartitionSettings settings = this->Settings;
  settings.nearM = range[0];
  settings.farM = range[1];
  std::vector<cloudlayer::DepthPartition> partitions;
  try
  {
    partitions = cloudlayer::computeDepthPartitions(settings, items);
  }
  catch (const std::exception& e)
  {
    vtkErrorMacro(<< e.what());
    renderOnce();
    return;
  }
  if (partitions.size() < 2)
  {
    renderOnce();
    return;
  }
  this->Partitions = partitions;
  for (const cloudlayer::DepthItem& item : items)
  {
    const cloudlayer::DepthAssignment a = cloudlayer::assignDepthItem(partitions, item);
    if (a.visible && a.clipped)
    {
      ++this->ClippedClouds;
    }
  }

  // The nearer partitions' props: all but those drawn at infinity (a skybox at the far plane
  // would cover what the farther partitions drew).
  std::vector<vtkProp*> nearerProps;
  nearerProps.reserve(std::size_t(std::max(0, s->GetPropArrayCount())));
  for (int k = 0; k < s->GetPropArrayCount(); ++k)
  {
    vtkProp* prop = s->GetPropArray()[k];
    if (!prop->IsA("vtkSkybox"))
    {
      nearerProps.push_back(prop);
    }
  }
  vtkRenderState nearerState(ren);
  nearerState.SetPropArrayAndCount(nearerProps.data(), int(nearerProps.size()));
  nearerState.SetFrameBuffer(s->GetFrameBuffer());
  nearerState.SetRequiredKeys(s->GetRequiredKeys());

  const vtkTypeBool preserveColour = ren->GetPreserveColorBuffer();
  const vtkTypeBool preserveDepth = ren->GetPreserveDepthBuffer();
  const vtkSmartPointer<vtkRenderPass> overlay = this->DelegatePass->GetOverlayPass();
  const vtkSmartPointer<vtkRenderPass> postProcess = this->DelegatePass->GetPostProcessPass();
  try
  {
    for (std::size_t i = partitions.size(); i-- > 0;)
    {
      const bool farthest = i + 1 == partitions.size();
      const bool nearest = i == 0;
      camera->SetClippingRange(partitions[i].nearM, partitions[i].farM);
      if (!farthest)
      {
        ren->SetPreserveColorBuffer(1);
        ren->SetPreserveDepthBuffer(0);
      }
      this->DelegatePass->SetOverlayPass(nearest ? overlay.Get() : nullptr);
      this->DelegatePass->SetPostProcessPass(nearest ? postProcess.Get() : nullptr);
      if (this->CloudLayer)
      {
        this->CloudLayer->SetDepthPartitions(partitions, i);
      }
      this->DelegatePass->Render(farthest ? s : &nearerState);
      this->NumberOfRenderedProps += this->DelegatePass->GetNumberOfRenderedProps();
    }
  }
  catch (const std::exception& e)
  {
    vtkErrorMacro(<< e.what());
  }
  this->DelegatePass->SetOverlayPass(overlay);
  this->DelegatePass->SetPostProcessPass(postProcess);
  ren->SetPreserveColorBuffer(preserveColour);
  ren->SetPreserveDepthBuffer(preserveDepth);
  camera->SetClippingRange(range);
  if (this->CloudLayer)
  {
    this->CloudLayer->ClearDepthPartitions();
  }
}
