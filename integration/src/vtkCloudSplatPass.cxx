#include "cloudlayer/vtk/vtkCloudSplatPass.h"

#include <chrono>
#include <exception>
#include <optional>
#include <string>
#include <vector>

#include <glm/geometric.hpp>

#include <vtkCamera.h>
#include <vtkMatrix3x3.h>
#include <vtkMatrix4x4.h>
#include <vtkObjectFactory.h>
#include <vtkOpenGLBufferObject.h>
#include <vtkOpenGLCamera.h>
#include <vtkOpenGLError.h>
#include <vtkOpenGLRenderWindow.h>
#include <vtkOpenGLRenderer.h>
#include <vtkOpenGLShaderCache.h>
#include <vtkOpenGLState.h>
#include <vtkOpenGLVertexArrayObject.h>
#include <vtkRenderState.h>
#include <vtkRenderStepsPass.h>
#include <vtkShaderProgram.h>
#include <vtkSmartPointer.h>
#include <vtk_glew.h>

#include "cloudlayer/Errors.h"
#include "cloudlayer/EyeScattering.h"
#include "cloudlayer/FrameExposure.h"
#include "cloudlayer/SplatInstances.h"

#include "PassState.h"
#include "SplatDrawer.h"

namespace
{
struct Cloud
{
  cloudlayer::Particles particles; // cloud frame
  std::vector<glm::vec3> incident;
  cloudlayer::EyeScatteringSettings eye;
  glm::dvec3 directionToSun{ 0.0, 0.0, 1.0 };
  glm::dvec3 originM{ 0.0 };
  std::size_t first = 0; // index of its first particle in the merged arrays
};
} // namespace

struct vtkCloudSplatPass::Internals
{
  std::vector<Cloud> clouds;
  cloudlayer::Particles world; // every cloud's particles, centres in the world frame
  std::vector<glm::vec3> colours; // this frame's S_k, merged order
  std::vector<std::uint32_t> order;
  std::optional<cloudlayer::SortViewpoint> lastSort;
  cloudlayer::ResortRule rule;
  std::vector<cloudlayer::SplatInstance> instances;

  cloudlayer::vtk::SplatDrawer drawer;
};

vtkStandardNewMacro(vtkCloudSplatPass);

vtkCloudSplatPass::vtkCloudSplatPass()
  : Internal(std::make_unique<Internals>())
{
  this->Exposure = cloudlayer::DEFAULT_EXPOSURE;
}

vtkCloudSplatPass::~vtkCloudSplatPass()
{
  this->SetTranslucentPass(nullptr);
}

vtkCxxSetObjectMacro(vtkCloudSplatPass, TranslucentPass, vtkRenderPass);

void vtkCloudSplatPass::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "TranslucentPass: ";
  if (this->TranslucentPass)
  {
    this->TranslucentPass->PrintSelf(os, indent.GetNextIndent());
  }
  else
  {
    os << "(none)\n";
  }
  os << indent << "Exposure: " << this->Exposure << "\n";
  os << indent << "Clouds: " << this->Internal->clouds.size() << "\n";
  os << indent << "Particles: " << this->Internal->world.size() << "\n";
  os << indent << "ResortRule: cos " << this->Internal->rule.minViewCosine << ", "
     << this->Internal->rule.maxEyeMoveM << " m\n";
  os << indent << "ParticlesSplatted: " << this->ParticlesSplatted << "\n";
  os << indent << "Sorts: " << this->Sorts << "\n";
}

void vtkCloudSplatPass::InstallInto(vtkRenderer* renderer)
{
  const std::string problem = cloudlayer::vtk::installAsTranslucentStep(
    renderer, this, [this](vtkRenderPass* previous) { this->SetTranslucentPass(previous); });
  if (!problem.empty())
  {
    vtkErrorMacro(<< problem);
  }
}

int vtkCloudSplatPass::AddCloud(const cloudlayer::Particles& particles,
  std::span<const glm::vec3> incident, const cloudlayer::PhaseFunction& phase,
  const glm::dvec3& directionToSun, const glm::dvec3& originM)
{
  cloudlayer::validateParticles(particles);
  if (incident.size() != particles.size())
  {
    throw cloudlayer::InputError("cloud splats: expected one incident light per particle (" +
      std::to_string(particles.size()) + "), found " + std::to_string(incident.size()));
  }
  const double length = glm::length(directionToSun);
  if (!(length > 0.0 && std::isfinite(length)) ||
    !(std::isfinite(originM.x) && std::isfinite(originM.y) && std::isfinite(originM.z)))
  {
    throw cloudlayer::InputError(
      "cloud splats: expected a finite non-zero sun direction and a finite origin");
  }
  Internals& in = *this->Internal;
  Cloud cloud;
  cloud.particles = particles;
  cloud.incident.assign(incident.begin(), incident.end());
  cloud.eye.phase = phase;
  cloud.directionToSun = directionToSun;
  cloud.originM = originM;
  cloud.first = in.world.size();
  for (std::size_t k = 0; k < particles.size(); ++k)
  {
    cloudlayer::Particle p = particles[k];
    p.centre = glm::vec3(glm::dvec3(p.centre) + originM);
    in.world.push_back(p);
  }
  in.clouds.push_back(std::move(cloud));
  in.lastSort.reset(); // new particles: the kept order is incomplete
  this->Modified();
  return int(in.clouds.size()) - 1;
}

void vtkCloudSplatPass::SetCloudEyeSettings(
  int index, const cloudlayer::EyeScatteringSettings& settings)
{
  Internals& in = *this->Internal;
  if (index < 0 || std::size_t(index) >= in.clouds.size())
  {
    throw cloudlayer::InputError("cloud splats: cloud index " + std::to_string(index) +
      ": expected one in [0, " + std::to_string(in.clouds.size()) + ")");
  }
  // Validate now (not inside a VTK callback): an empty cloud shades nothing but checks them.
  (void)cloudlayer::computeEyeScatteringForDirection(
    cloudlayer::Particles{}, std::span<const glm::vec3>{}, glm::dvec3(0, 0, 1),
    glm::dvec3(0, 0, 1), settings);
  in.clouds[std::size_t(index)].eye = settings;
  this->Modified();
}

void vtkCloudSplatPass::RemoveAllClouds()
{
  Internals& in = *this->Internal;
  in.clouds.clear();
  in.world = {};
  in.colours.clear();
  in.order.clear();
  in.instances.clear();
  in.lastSort.reset();
  this->Modified();
}

int vtkCloudSplatPass::GetNumberOfClouds() const
{
  return int(this->Internal->clouds.size());
}

std::size_t vtkCloudSplatPass::GetNumberOfParticles() const
{
  return this->Internal->world.size();
}

void vtkCloudSplatPass::SetResortRule(const cloudlayer::ResortRule& rule)
{
  this->Internal->rule = rule;
  this->Internal->lastSort.reset();
  this->Modified();
}

cloudlayer::ResortRule vtkCloudSplatPass::GetResortRule() const
{
  return this->Internal->rule;
}

void vtkCloudSplatPass::ReleaseGraphicsResources(vtkWindow* w)
{
  this->Internal->drawer.releaseGraphicsResources();
  if (this->TranslucentPass)
  {
    this->TranslucentPass->ReleaseGraphicsResources(w);
  }
}

void vtkCloudSplatPass::Render(const vtkRenderState* s)
{
  vtkOpenGLClearErrorMacro();
  this->NumberOfRenderedProps = 0;
  this->ParticlesSplatted = 0;
  this->CloudPassMs = 0.0;
  if (this->TranslucentPass)
  {
    this->TranslucentPass->Render(s);
    this->NumberOfRenderedProps += this->TranslucentPass->GetNumberOfRenderedProps();
  }
  Internals& in = *this->Internal;
  if (in.world.empty())
  {
    return;
  }
  const auto start = std::chrono::steady_clock::now();
  vtkOpenGLRenderer* ren = vtkOpenGLRenderer::SafeDownCast(s->GetRenderer());
  vtkOpenGLRenderWindow* win =
    ren ? vtkOpenGLRenderWindow::SafeDownCast(ren->GetRenderWindow()) : nullptr;
  vtkOpenGLCamera* camera = ren ? vtkOpenGLCamera::SafeDownCast(ren->GetActiveCamera()) : nullptr;
  if (!win || !camera)
  {
    vtkErrorMacro(<< "needs a vtkOpenGLRenderer in a vtkOpenGLRenderWindow with a camera");
    return;
  }

  // The decisions, on the CPU: order (kept until stale), colours for this eye, instances.
  try
  {
    double position[3];
    double direction[3];
    camera->GetPosition(position);
    camera->GetDirectionOfProjection(direction);
    const cloudlayer::SortViewpoint now{ { position[0], position[1], position[2] },
      { direction[0], direction[1], direction[2] } };
    if (cloudlayer::needsResort(in.lastSort, now, in.rule))
    {
      in.order = cloudlayer::backToFrontOrder(in.world.centre, now.eye);
      in.lastSort = now;
      ++this->Sorts;
    }
    in.colours.resize(in.world.size());
    for (const Cloud& cloud : in.clouds)
    {
      const std::vector<glm::vec3> colours = cloudlayer::computeEyeScattering(cloud.particles,
        cloud.incident, cloud.directionToSun, now.eye - cloud.originM, cloud.eye);
      std::copy(colours.begin(), colours.end(), in.colours.begin() + std::ptrdiff_t(cloud.first));
    }
    in.instances.clear();
    cloudlayer::appendSplatInstances(in.world, in.colours, in.order, glm::dvec3(0.0), in.instances);
  }
  catch (const std::exception& e)
  {
    vtkErrorMacro(<< e.what());
    return;
  }

  vtkOpenGLState* state = win->GetState();
  GLint savedEquationRgb = GL_FUNC_ADD;
  GLint savedEquationAlpha = GL_FUNC_ADD;
  state->vtkglGetIntegerv(GL_BLEND_EQUATION_RGB, &savedEquationRgb);
  state->vtkglGetIntegerv(GL_BLEND_EQUATION_ALPHA, &savedEquationAlpha);
  {
    vtkOpenGLState::ScopedglEnableDisable blendSaver(state, GL_BLEND);
    vtkOpenGLState::ScopedglEnableDisable depthTestSaver(state, GL_DEPTH_TEST);
    vtkOpenGLState::ScopedglEnableDisable cullSaver(state, GL_CULL_FACE);
    vtkOpenGLState::ScopedglBlendFuncSeparate blendFuncSaver(state);
    vtkOpenGLState::ScopedglDepthMask depthMaskSaver(state);
    vtkOpenGLState::ScopedglDepthFunc depthFuncSaver(state);
    state->vtkglEnable(GL_BLEND);
    state->vtkglBlendEquation(GL_FUNC_ADD);
    state->vtkglBlendFuncSeparate(GL_ONE, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
    state->vtkglEnable(GL_DEPTH_TEST);
    state->vtkglDepthFunc(GL_LEQUAL);
    state->vtkglDepthMask(GL_FALSE);
    state->vtkglDisable(GL_CULL_FACE);
    vtkMatrix4x4* wcvc = nullptr;
    vtkMatrix3x3* normals = nullptr;
    vtkMatrix4x4* vcdc = nullptr;
    vtkMatrix4x4* wcdc = nullptr;
    camera->GetKeyMatrices(ren, wcvc, normals, vcdc, wcdc);
    std::string error;
    if (in.drawer.draw(win, in.instances, {}, cloudlayer::vtk::SplatDrawer::fromVtkKeyMatrix(wcvc),
          cloudlayer::vtk::SplatDrawer::fromVtkKeyMatrix(vcdc), float(this->Exposure), 1.0f, error))
    {
      this->ParticlesSplatted = in.instances.size();
    }
    else
    {
      vtkErrorMacro(<< error);
    }
    state->vtkglBlendEquationSeparate(GLenum(savedEquationRgb), GLenum(savedEquationAlpha));
  } // the scoped savers restore blend, depth and culling here

  this->CloudPassMs =
    std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  vtkOpenGLCheckErrorMacro("failed after Render");
}
