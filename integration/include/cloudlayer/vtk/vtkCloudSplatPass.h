#pragma once
// vtkCloudSplatPass: draws clouds as particle splats into VTK's frame — pass 2 of Harris &
// Lastra (2001, §2.1; DESIGN.md §2), single scattering toward the eye, every frame.
//
// A translucent render pass: it renders its delegate (VTK's translucent pass) first, then the
// clouds on top of the opaque scene, as one instanced draw of camera-facing quads (one instance
// per particle) sorted back to front across all clouds. Per pixel the quad has the exact column
// opacity alpha(rho) = 1 - exp(-tau exp(-rho^2 / (2 s^2))) and the premultiplied colour
// exposure * S_k * alpha, blended ONE, ONE_MINUS_SRC_ALPHA; depth is tested against the opaque
// scene (GL_LEQUAL) and never written. The GL state it changes is put back as found.
//
// What the frame holds: exposure x linear radiance (sun irradiance 1), clamped to [0, 1] by the
// 8-bit target, with no sRGB encoding and no tone curve (cloudlayer/FrameExposure.h): the clouds
// are composited in the frame's own values, as VTK composites its translucent geometry. The sky
// and tone-mapping work will move this to a float target with an encode.
//
// The decisions are in cloudlayer/: the order (SplatOrder.h: distance from the eye, re-sorted
// only when the view turns past cos 0.8 or the eye moves more than 10 m), the colours
// (EyeScattering.h, recomputed every frame for the current eye), the quads (SplatInstances.h).
//
//   vtkNew<vtkCloudSplatPass> clouds;
//   clouds->AddCloud(particles, shading.incident, phase, directionToSun, originM);
//   clouds->InstallInto(renderer); // or: clouds->SetTranslucentPass(steps->GetTranslucentPass());
//                                  //     steps->SetTranslucentPass(clouds);
#include <cstddef>
#include <memory>
#include <span>

#include <glm/vec3.hpp>
#include <vtkRenderPass.h>

#include "cloudlayer/Cloud.h"
#include "cloudlayer/EyeScattering.h"
#include "cloudlayer/PhaseFunction.h"
#include "cloudlayer/SplatOrder.h"

class vtkRenderer;

class vtkCloudSplatPass : public vtkRenderPass
{
public:
  static vtkCloudSplatPass* New();
  vtkTypeMacro(vtkCloudSplatPass, vtkRenderPass);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// Renders the delegate, then the clouds. Reports GL failures with vtkErrorMacro.
  void Render(const vtkRenderState* s) override;
  void ReleaseGraphicsResources(vtkWindow* w) override;

  ///@{
  /// The pass rendered before the clouds: VTK's translucent pass (take it from the
  /// vtkRenderStepsPass this pass replaces). Default nullptr: clouds only.
  vtkGetObjectMacro(TranslucentPass, vtkRenderPass);
  virtual void SetTranslucentPass(vtkRenderPass* pass);
  ///@}

  /// Makes this pass the translucent step of `renderer`'s vtkRenderStepsPass (creating one and
  /// setting it as the renderer's pass when it has none), with the step's previous translucent
  /// pass as delegate. Calling it twice changes nothing. A renderer whose pass is of another
  /// kind is left alone (vtkErrorMacro). Note that a renderer with a vtkRenderStepsPass draws VTK's
  /// translucent props with vtkTranslucentPass (no depth peeling): to keep peeling, make a
  /// vtkDualDepthPeelingPass the delegate by hand.
  void InstallInto(vtkRenderer* renderer);

  ///@{
  /// Factor from linear radiance (sun irradiance 1) to the frame's [0, 1] values. Default 1
  /// (cloudlayer::DEFAULT_EXPOSURE), clamped to [0, 1e6].
  vtkSetClampMacro(Exposure, double, 0.0, 1.0e6);
  vtkGetMacro(Exposure, double);
  ///@}

  /// Adds a cloud: its particles (cloud frame, metres), pass 1's I_k per particle
  /// (ForwardScatteringResult::incident), the phase function for the eye pass, the direction
  /// from the cloud to the sun (finite, non-zero) and the cloud frame's origin in VTK's world
  /// frame (metres). Returns the cloud's index. Throws cloudlayer::InputError for invalid
  /// particles, a size mismatch or a bad direction (not called from a VTK callback).
  int AddCloud(const cloudlayer::Particles& particles, std::span<const glm::vec3> incident,
    const cloudlayer::PhaseFunction& phase, const glm::dvec3& directionToSun,
    const glm::dvec3& originM = glm::dvec3(0.0));
  /// Replaces cloud `index`'s eye-pass settings (its phase function included): e.g. the
  /// octaves (multipleScattering, with `sunlight` = pass 1's I_0) and the sky ambient
  /// (ambientRadiance). AddCloud's default is EyeScatteringSettings{} with its phase, the two
  /// passes alone. Throws cloudlayer::InputError for an index out of range (the settings are
  /// validated here, by computeEyeScattering on an empty cloud).
  void SetCloudEyeSettings(int index, const cloudlayer::EyeScatteringSettings& settings);
  void RemoveAllClouds();
  int GetNumberOfClouds() const;
  std::size_t GetNumberOfParticles() const;

  ///@{
  /// When the kept back-to-front order goes stale. Default: cloudlayer::ResortRule{}.
  void SetResortRule(const cloudlayer::ResortRule& rule);
  cloudlayer::ResortRule GetResortRule() const;
  ///@}

  ///@{
  /// Counters (CONTRACTS.md §7): particles drawn by the last Render, sorts since construction,
  /// wall time of the last Render's cloud part (ms: order, colours, upload, the draw call and
  /// what the driver does inside it — on llvmpipe vertex shading and binning, about 90 % of it
  /// for 6,400 particles; the rasterisation finishes later, at glFinish).
  vtkGetMacro(ParticlesSplatted, std::size_t);
  vtkGetMacro(Sorts, std::size_t);
  vtkGetMacro(CloudPassMs, double);
  ///@}

protected:
  vtkCloudSplatPass();
  ~vtkCloudSplatPass() override;

  vtkRenderPass* TranslucentPass = nullptr;
  double Exposure = 1.0;
  std::size_t ParticlesSplatted = 0;
  std::size_t Sorts = 0;
  double CloudPassMs = 0.0;

private:
  vtkCloudSplatPass(const vtkCloudSplatPass&) = delete;
  void operator=(const vtkCloudSplatPass&) = delete;

  struct Internals;
  std::unique_ptr<Internals> Internal;
};
