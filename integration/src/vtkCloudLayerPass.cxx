#include "cloudlayer/vtk/vtkCloudLayerPass.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <exception>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>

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
#include <vtkProp3D.h>
#include <vtkRenderState.h>
#include <vtkRenderStepsPass.h>
#include <vtkShaderProgram.h>
#include <vtkSmartPointer.h>
#include <vtkTextureUnitManager.h>
#include <vtk_glew.h>

#include "cloudlayer/CloudSplit.h"
#include "cloudlayer/CloudSheetTiles.h"
#include "cloudlayer/Errors.h"
#include "cloudlayer/FarFieldCaptures.h"
#include "cloudlayer/FrameExposure.h"
#include "cloudlayer/ImpostorBudget.h"
#include "cloudlayer/ImpostorExposure.h"
#include "cloudlayer/ImpostorPool.h"
#include "cloudlayer/ImpostorReplacementFade.h"
#include "cloudlayer/ImpostorRule.h"
#include "cloudlayer/CloudRebase.h"
#include "cloudlayer/NearSplatFade.h"
#include "cloudlayer/SplatInstances.h"
#include "cloudlayer/SplitImpostor.h"

#include "CloudImpostorFS.h" // generated from integration/glsl/
#include "CloudImpostorVS.h"
#include "FarFieldDrawer.h"
#include "PassState.h"
#include "SoftDepthTexture.h"
#include "SheetFog.h"
#include "SplatDrawer.h"
#include "SplitImpostors.h"

namespace
{
using Clock = std::chrono::steady_clock;

double msSince(Clock::time_point t)
{
  return std::chrono::duration<double, std::milli>(Clock::now() - t).count();
}

// Where an impostor's quad lies: through the cloud's centre, facing the capture eye.
struct ImpostorQuad
{
  glm::dvec3 centre{ 0.0 };
  glm::dvec3 right{ 1.0, 0.0, 0.0 };
  glm::dvec3 up{ 0.0, 0.0, 1.0 };
  double halfSizeM = 0.0;
};

struct LayerCloud
{
  cloudlayer::Particles particles; // cloud frame
  std::vector<glm::vec3> incident;
  cloudlayer::EyeScatteringSettings eye;
  glm::dvec3 directionToSun{ 0.0, 0.0, 1.0 };
  glm::dvec3 originM{ 0.0 };
  cloudlayer::OrientedBox boundsWorld; // fitBounds, moved to the world frame
  glm::dvec3 centreWorld{ 0.0 };       // of the sphere holding every splat quad's disc
  double radiusM = 1.0;
  std::vector<glm::vec3> centresWorld; // particle centres, world frame (for sorting)
  std::uint64_t shadingVersion = 0;

  std::optional<cloudlayer::ImpostorCapture> capture;
  ImpostorQuad quad;
  GLuint texture = 0; // the GL texture behind the pool's handle (0: none)
  double captureExposure = 0.0; // the pass's exposure at capture (ImpostorExposure.h)

  cloudlayer::CloudDrawMode mode = cloudlayer::CloudDrawMode::Impostor;
  bool modeKnown = false;
  double switchTime = -1.0e9; // pass clock (s) of the last switch
  float fade = 1.0f;          // SetCloudFade: both forms' weights scaled by it

  // The replacement fade (ImpostorReplacementFade.h): the previous capture, detached from the
  // pool, drawn fading out under the new one.
  std::optional<cloudlayer::ImpostorPool::Handle> fadeHandle;
  GLuint fadeTexture = 0;
  ImpostorQuad fadeQuad;
  double fadeCaptureExposure = 0.0;
  double fadeStart = 0.0; // pass clock (s) of the new capture
};

// A splat run's kept order (clouds drawn as splats next to each other in the back-to-front
// order, their particles sorted together).
struct RunOrder
{
  std::vector<std::uint32_t> order; // indices into the run's merged particles
  cloudlayer::SortViewpoint viewpoint;
  bool used = false;
};

// The old capture drawn under a new one during its replacement fade.
struct FadingImpostor
{
  GLuint texture = 0;
  glm::vec3 texCoords[4]; // homogeneous (u q, v q, q) at the new quad's corners
  float newWeight = 1.0f;
  float colourScale = 1.0f;
};

struct DrawItem
{
  std::size_t cloud = 0;
  double distance = 0.0;
  float splatWeight = 0.0f;    // 0: no splats
  float impostorWeight = 0.0f; // 0: no impostor
  int splitObject = -1;        // the object it is split around (>= 0: drawn as a split pair)
  int splitResolution = 0;
};

bool finiteVec(const glm::dvec3& v)
{
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

// A cloud's depth item (GetCloudDepthItems): its bounding sphere along the view.
cloudlayer::DepthItem depthItemOf(
  const LayerCloud& c, const glm::dvec3& eye, const glm::dvec3& forward)
{
  const double z = glm::dot(c.centreWorld - eye, forward);
  return { z - c.radiusM, z + c.radiusM, z, true };
}

// A sheet (AddSheet): its tiles' cloud indices and world bounds, its band in the world frame.
struct LayerSheet
{
  cloudlayer::SheetLayerBand band;
  std::vector<std::size_t> clouds;
  std::vector<cloudlayer::OrientedBox> boundsWorld;
};
} // namespace

struct vtkCloudLayerPass::Internals
{
  std::vector<LayerCloud> clouds;
  std::size_t particleCount = 0;
  cloudlayer::CloudPassSettings settings;
  cloudlayer::ResortRule rule;
  cloudlayer::ImpostorPool pool{ cloudlayer::CloudPassSettings{}.textureMemoryCapBytes,
    cloudlayer::CloudPassSettings{}.outOfViewFrames };
  std::map<cloudlayer::ImpostorPool::Handle, GLuint> glTextures;
  std::map<std::vector<std::size_t>, RunOrder> runOrders;
  cloudlayer::CloudPassCounters counters;
  std::uint64_t reshades = 0;
  std::uint64_t frame = 0;
  double clock = 0.0;
  std::optional<Clock::time_point> lastRender;

  cloudlayer::vtk::SplatDrawer drawer;
  std::vector<LayerSheet> sheets;
  cloudlayer::vtk::SheetFogDrawer fogDrawer;
  int fogDraws = 0;
  cloudlayer::SheetFog lastFog;
  GLuint fbo = 0;
  vtkSmartPointer<vtkOpenGLBufferObject> quadBuffer;
  vtkSmartPointer<vtkOpenGLVertexArrayObject> quadVao;
  int quadAttributesForProgram = 0;
  std::vector<float> quadVertices;
  // The near offscreen target (nearOffscreenScale < 1).
  GLuint nearFbo = 0;
  GLuint nearColour = 0;
  GLuint nearDepth = 0;
  int nearW = 0;
  int nearH = 0;
  GLenum nearDepthFormat = GL_NONE;
  // Depth partitions (SetDepthPartitions): none when empty; the regeneration budget left in the
  // frame the partitions' Renders share.
  std::vector<cloudlayer::DepthPartition> partitions;
  std::size_t partition = 0;
  std::uint64_t budgetLeft = 0;
  // Soft depth (CloudPassSettings::softDepthDistanceM > 0): the opaque scene's depth.
  cloudlayer::vtk::SoftDepthTexture softDepthTexture;
  // Objects the clouds split around (SetObjects, AddObject) and the split pairs.
  std::vector<cloudlayer::OrientedBox> objectBoxes;
  std::vector<vtkSmartPointer<vtkProp3D>> objectProps;
  cloudlayer::vtk::SplitImpostors split;
  // The far field (FarFieldDrawer.h): sector impostors for the clouds beyond farFieldDistanceM.
  cloudlayer::vtk::FarFieldDrawer farField;
  std::vector<cloudlayer::vtk::FarFieldCloudView> farViews;

  // A pool key lost its texture: a cloud's impostor or a far-field sector's.
  void dropPoolKey(std::size_t key)
  {
    if (cloudlayer::vtk::FarFieldDrawer::isSectorKey(key))
    {
      this->farField.dropKey(key);
    }
    else if (key < this->clouds.size())
    {
      this->dropTexture(this->clouds[key]);
    }
  }

  // The far field goes (off, new settings): its textures return to the pool.
  void resetFarField()
  {
    for (const std::size_t key : this->farField.poolKeys())
    {
      this->pool.release(key);
    }
    this->farField.reset();
  }

  void releaseNear()
  {
    if (this->nearFbo)
    {
      glDeleteFramebuffers(1, &this->nearFbo);
    }
    if (this->nearColour)
    {
      glDeleteTextures(1, &this->nearColour);
    }
    if (this->nearDepth)
    {
      glDeleteRenderbuffers(1, &this->nearDepth);
    }
    this->nearFbo = this->nearColour = this->nearDepth = 0;
    this->nearW = this->nearH = 0;
    this->nearDepthFormat = GL_NONE;
  }

  void checkIndex(int index) const
  {
    if (index < 0 || std::size_t(index) >= this->clouds.size())
    {
      throw cloudlayer::InputError("cloud layer: cloud index " + std::to_string(index) +
        ": expected one in [0, " + std::to_string(this->clouds.size()) + ")");
    }
  }

  void dropTexture(LayerCloud& cloud)
  {
    cloud.capture.reset();
    cloud.texture = 0;
    this->endFade(cloud);
  }

  // The old texture of a replacement fade returns to the pool's free list.
  void endFade(LayerCloud& cloud)
  {
    if (cloud.fadeHandle)
    {
      this->pool.releaseDetached(*cloud.fadeHandle);
    }
    cloud.fadeHandle.reset();
    cloud.fadeTexture = 0;
  }

  void deleteGlTextures(const std::vector<cloudlayer::ImpostorPool::Handle>& handles)
  {
    for (const auto h : handles)
    {
      auto it = this->glTextures.find(h);
      if (it != this->glTextures.end())
      {
        glDeleteTextures(1, &it->second);
        this->glTextures.erase(it);
      }
    }
  }
};

vtkStandardNewMacro(vtkCloudLayerPass);

vtkCloudLayerPass::vtkCloudLayerPass()
  : Internal(std::make_unique<Internals>())
{
  this->Exposure = cloudlayer::DEFAULT_EXPOSURE;
}

vtkCloudLayerPass::~vtkCloudLayerPass()
{
  this->SetTranslucentPass(nullptr);
}

vtkCxxSetObjectMacro(vtkCloudLayerPass, TranslucentPass, vtkRenderPass);

void vtkCloudLayerPass::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "TranslucentPass: " << (this->TranslucentPass ? this->TranslucentPass->GetClassName() : "(none)")
     << "\n";
  os << indent << "Exposure: " << this->Exposure << "\n";
  os << indent << "Mode: " << cloudlayer::cloudPassModeName(this->Internal->settings.mode) << "\n";
  os << indent << "Clouds: " << this->Internal->clouds.size() << "\n";
  os << indent << "Particles: " << this->Internal->particleCount << "\n";
  os << indent << "TextureBytes: " << this->Internal->pool.bytes() << "\n";
}

void vtkCloudLayerPass::InstallInto(vtkRenderer* renderer)
{
  const std::string problem = cloudlayer::vtk::installAsTranslucentStep(
    renderer, this, [this](vtkRenderPass* previous) { this->SetTranslucentPass(previous); });
  if (!problem.empty())
  {
    vtkErrorMacro(<< problem);
  }
}

void vtkCloudLayerPass::SetExposure(double exposure)
{
  exposure = std::clamp(std::isnan(exposure) ? 0.0 : exposure, 0.0, 1.0e6);
  if (exposure == this->Exposure)
  {
    return;
  }
  this->Exposure = exposure;
  for (LayerCloud& c : this->Internal->clouds)
  {
    ++c.shadingVersion; // impostors hold the exposed colours
  }
  this->Modified();
}

int vtkCloudLayerPass::AddCloud(const cloudlayer::Particles& particles,
  std::span<const glm::vec3> incident, const cloudlayer::PhaseFunction& phase,
  const glm::dvec3& directionToSun, const glm::dvec3& originM)
{
  cloudlayer::validateParticles(particles);
  if (incident.size() != particles.size())
  {
    throw cloudlayer::InputError("cloud layer: expected one incident light per particle (" +
      std::to_string(particles.size()) + "), found " + std::to_string(incident.size()));
  }
  const double length = glm::length(directionToSun);
  if (!(length > 0.0 && std::isfinite(length)) || !finiteVec(originM))
  {
    throw cloudlayer::InputError(
      "cloud layer: expected a finite non-zero sun direction and a finite origin");
  }
  if (particles.empty())
  {
    throw cloudlayer::InputError("cloud layer: expected a cloud with at least one particle");
  }
  Internals& in = *this->Internal;
  LayerCloud cloud;
  cloud.particles = particles;
  cloud.incident.assign(incident.begin(), incident.end());
  cloud.eye.phase = phase;
  cloud.directionToSun = directionToSun;
  cloud.originM = originM;
  cloud.boundsWorld = cloudlayer::fitBounds(particles);
  cloud.boundsWorld.centre += originM;
  cloud.centreWorld = cloud.boundsWorld.centre;
  // The sphere must hold every splat quad's disc (the opacity falls below 1/512 at its edge),
  // which reaches past the particle's own radius.
  double radius = 0.0;
  cloud.centresWorld.reserve(particles.size());
  for (std::size_t k = 0; k < particles.size(); ++k)
  {
    const cloudlayer::SplatInstance s =
      cloudlayer::makeSplatInstance(particles, k, glm::vec3(0.0f), originM);
    cloud.centresWorld.push_back(s.centre);
    radius = std::max(radius, glm::length(glm::dvec3(s.centre) - cloud.centreWorld) + s.halfSizeM);
  }
  cloud.radiusM = std::max(radius, 1.0e-3);
  in.particleCount += particles.size();
  in.clouds.push_back(std::move(cloud));
  in.runOrders.clear();
  this->Modified();
  return int(in.clouds.size()) - 1;
}

void vtkCloudLayerPass::SetCloudEyeSettings(
  int index, const cloudlayer::EyeScatteringSettings& settings)
{
  Internals& in = *this->Internal;
  in.checkIndex(index);
  (void)cloudlayer::computeEyeScatteringForDirection(cloudlayer::Particles{},
    std::span<const glm::vec3>{}, glm::dvec3(0, 0, 1), glm::dvec3(0, 0, 1), settings);
  in.clouds[std::size_t(index)].eye = settings;
  ++in.clouds[std::size_t(index)].shadingVersion;
  this->Modified();
}

void vtkCloudLayerPass::SetCloudIncident(int index, std::span<const glm::vec3> incident)
{
  Internals& in = *this->Internal;
  in.checkIndex(index);
  LayerCloud& c = in.clouds[std::size_t(index)];
  if (incident.size() != c.particles.size())
  {
    throw cloudlayer::InputError("cloud layer: cloud " + std::to_string(index) +
      ": expected one incident light per particle (" + std::to_string(c.particles.size()) +
      "), found " + std::to_string(incident.size()));
  }
  c.incident.assign(incident.begin(), incident.end());
  ++c.shadingVersion;
  ++in.reshades;
  this->Modified();
}

void vtkCloudLayerPass::MarkCloudShadingChanged(int index)
{
  Internals& in = *this->Internal;
  in.checkIndex(index);
  ++in.clouds[std::size_t(index)].shadingVersion;
  ++in.reshades;
  this->Modified();
}

void vtkCloudLayerPass::RemoveAllClouds()
{
  Internals& in = *this->Internal;
  // The GL textures are deleted at the next Render or ReleaseGraphicsResources (a context is
  // current there); the pool forgets its handles now.
  for (const auto h : in.pool.clear())
  {
    (void)h;
  }
  in.clouds.clear();
  in.sheets.clear();
  in.particleCount = 0;
  in.runOrders.clear();
  in.split.forget();
  in.farField.reset();
  this->Modified();
}

int vtkCloudLayerPass::GetNumberOfClouds() const
{
  return int(this->Internal->clouds.size());
}

std::size_t vtkCloudLayerPass::GetNumberOfParticles() const
{
  return this->Internal->particleCount;
}

void vtkCloudLayerPass::SetSettings(const cloudlayer::CloudPassSettings& settings)
{
  cloudlayer::validateCloudPassSettings(settings);
  Internals& in = *this->Internal;
  const bool poolChanged = settings.textureMemoryCapBytes != in.settings.textureMemoryCapBytes ||
    settings.outOfViewFrames != in.settings.outOfViewFrames;
  if (!settings.farFieldSettings())
  {
    in.resetFarField(); // off: every cloud drawn alone, as without a far field
  }
  in.settings = settings;
  if (poolChanged)
  {
    // A new pool: every impostor is captured again (its GL textures deleted at the next Render).
    in.pool.clear();
    in.pool = cloudlayer::ImpostorPool(settings.textureMemoryCapBytes, settings.outOfViewFrames);
    for (LayerCloud& c : in.clouds)
    {
      in.dropTexture(c);
    }
    in.farField.reset();
  }
  this->Modified();
}

cloudlayer::CloudPassSettings vtkCloudLayerPass::GetSettings() const
{
  return this->Internal->settings;
}

void vtkCloudLayerPass::SetResortRule(const cloudlayer::ResortRule& rule)
{
  this->Internal->rule = rule;
  this->Internal->runOrders.clear();
  this->Modified();
}

cloudlayer::ResortRule vtkCloudLayerPass::GetResortRule() const
{
  return this->Internal->rule;
}

cloudlayer::CloudPassCounters vtkCloudLayerPass::GetCounters() const
{
  return this->Internal->counters;
}

cloudlayer::CloudDrawMode vtkCloudLayerPass::GetCloudDrawMode(int index) const
{
  this->Internal->checkIndex(index);
  return this->Internal->clouds[std::size_t(index)].mode;
}

int vtkCloudLayerPass::GetCloudImpostorResolution(int index) const
{
  this->Internal->checkIndex(index);
  const LayerCloud& c = this->Internal->clouds[std::size_t(index)];
  return c.capture ? c.capture->resolution : 0;
}

std::size_t vtkCloudLayerPass::GetNumberOfTextures() const
{
  return this->Internal->glTextures.size() + this->Internal->split.textures();
}

void vtkCloudLayerPass::SetObjects(std::span<const cloudlayer::OrientedBox> boxes)
{
  for (const cloudlayer::OrientedBox& b : boxes)
  {
    if (!finiteVec(b.centre) || !finiteVec(b.halfExtentsM) || b.halfExtentsM.x < 0.0 ||
      b.halfExtentsM.y < 0.0 || b.halfExtentsM.z < 0.0 || !finiteVec(b.axes[0]) ||
      !finiteVec(b.axes[1]) || !finiteVec(b.axes[2]))
    {
      throw cloudlayer::InputError(
        "cloud layer: object box: expected a finite centre, axes and half extents >= 0");
    }
  }
  this->Internal->objectBoxes.assign(boxes.begin(), boxes.end());
  this->Modified();
}

void vtkCloudLayerPass::AddObject(vtkProp3D* prop)
{
  if (prop)
  {
    this->Internal->objectProps.emplace_back(prop);
    this->Modified();
  }
}

void vtkCloudLayerPass::RemoveAllObjects()
{
  this->Internal->objectBoxes.clear();
  this->Internal->objectProps.clear();
  this->Modified();
}

void vtkCloudLayerPass::SetDepthPartitions(
  std::span<const cloudlayer::DepthPartition> partitions, std::size_t current)
{
  if (current >= partitions.size())
  {
    throw cloudlayer::InputError("cloud layer: depth partition " + std::to_string(current) +
      ": expected one in [0, " + std::to_string(partitions.size()) + ")");
  }
  this->Internal->partitions.assign(partitions.begin(), partitions.end());
  this->Internal->partition = current;
}

void vtkCloudLayerPass::ClearDepthPartitions()
{
  this->Internal->partitions.clear();
  this->Internal->partition = 0;
}

std::vector<cloudlayer::DepthItem> vtkCloudLayerPass::GetCloudDepthItems(
  const glm::dvec3& eye, const glm::dvec3& forward) const
{
  std::vector<cloudlayer::DepthItem> items;
  items.reserve(this->Internal->clouds.size());
  for (const LayerCloud& c : this->Internal->clouds)
  {
    items.push_back(depthItemOf(c, eye, forward));
  }
  return items;
}

int vtkCloudLayerPass::AddSheet(const cloudlayer::Particles& particles,
  std::span<const glm::vec3> incident, const cloudlayer::PhaseFunction& phase,
  const glm::dvec3& directionToSun, const cloudlayer::SheetLayerBand& band,
  const glm::dvec3& originM, double tileSizeM)
{
  cloudlayer::validateSheetLayerBand(band);
  cloudlayer::validateParticles(particles);
  if (incident.size() != particles.size())
  {
    throw cloudlayer::InputError("cloud layer: sheet: expected one incident light per particle (" +
      std::to_string(particles.size()) + "), found " + std::to_string(incident.size()));
  }
  if (!finiteVec(originM))
  {
    throw cloudlayer::InputError("cloud layer: sheet: expected a finite origin");
  }
  const std::vector<cloudlayer::SheetTile> tiles = cloudlayer::tileSheet(particles, tileSizeM);
  if (tiles.empty())
  {
    throw cloudlayer::InputError("cloud layer: expected a sheet with at least one particle");
  }
  LayerSheet sheet;
  sheet.band = band;
  sheet.band.baseM += originM.z;
  sheet.band.topM += originM.z;
  cloudlayer::validateSheetLayerBand(sheet.band);
  // All tiles are checked (AddCloud's checks) before the first is added.
  std::vector<cloudlayer::Particles> parts;
  std::vector<std::vector<glm::vec3>> lights;
  for (const cloudlayer::SheetTile& tile : tiles)
  {
    parts.push_back(cloudlayer::tileParticles(particles, tile));
    std::vector<glm::vec3>& light = lights.emplace_back();
    for (const std::uint32_t k : tile.particles)
    {
      light.push_back(incident[k]);
    }
  }
  for (std::size_t t = 0; t < tiles.size(); ++t)
  {
    const int index = this->AddCloud(parts[t], lights[t], phase, directionToSun, originM);
    sheet.clouds.push_back(std::size_t(index));
    cloudlayer::OrientedBox b = tiles[t].bounds;
    b.centre += originM;
    sheet.boundsWorld.push_back(b);
  }
  this->Internal->sheets.push_back(std::move(sheet));
  return int(this->Internal->sheets.size()) - 1;
}

int vtkCloudLayerPass::GetNumberOfSheets() const
{
  return int(this->Internal->sheets.size());
}

std::vector<int> vtkCloudLayerPass::GetSheetClouds(int index) const
{
  const Internals& in = *this->Internal;
  if (index < 0 || std::size_t(index) >= in.sheets.size())
  {
    throw cloudlayer::InputError("cloud layer: sheet index " + std::to_string(index) +
      ": expected one in [0, " + std::to_string(in.sheets.size()) + ")");
  }
  std::vector<int> clouds;
  for (const std::size_t c : in.sheets[std::size_t(index)].clouds)
  {
    clouds.push_back(int(c));
  }
  return clouds;
}

int vtkCloudLayerPass::GetSheetFogDraws() const
{
  return this->Internal->fogDraws;
}

cloudlayer::SheetFog vtkCloudLayerPass::GetLastSheetFog() const
{
  return this->Internal->lastFog;
}

void vtkCloudLayerPass::ReleaseGraphicsResources(vtkWindow* w)
{
  Internals& in = *this->Internal;
  in.drawer.releaseGraphicsResources();
  in.fogDrawer.releaseGraphicsResources(w);
  if (in.quadVao)
  {
    in.quadVao->ReleaseGraphicsResources();
    in.quadVao = nullptr;
  }
  if (in.quadBuffer)
  {
    in.quadBuffer->ReleaseGraphicsResources();
    in.quadBuffer = nullptr;
  }
  in.quadAttributesForProgram = 0;
  for (auto& [handle, texture] : in.glTextures)
  {
    glDeleteTextures(1, &texture);
  }
  in.glTextures.clear();
  in.pool.clear();
  for (LayerCloud& c : in.clouds)
  {
    in.dropTexture(c);
  }
  if (in.fbo)
  {
    glDeleteFramebuffers(1, &in.fbo);
    in.fbo = 0;
  }
  in.releaseNear();
  in.softDepthTexture.release();
  in.split.releaseGraphicsResources();
  in.farField.releaseGraphicsResources();
  in.farField.reset();
  if (this->TranslucentPass)
  {
    this->TranslucentPass->ReleaseGraphicsResources(w);
  }
}

namespace
{
// The six planes of clip = m * world, as (n, d) with n.x + d >= 0 inside (not normalised).
std::array<glm::dvec4, 6> frustumPlanes(const glm::dmat4& m)
{
  const glm::dvec4 r0(m[0][0], m[1][0], m[2][0], m[3][0]);
  const glm::dvec4 r1(m[0][1], m[1][1], m[2][1], m[3][1]);
  const glm::dvec4 r2(m[0][2], m[1][2], m[2][2], m[3][2]);
  const glm::dvec4 r3(m[0][3], m[1][3], m[2][3], m[3][3]);
  return { r3 + r0, r3 - r0, r3 + r1, r3 - r1, r3 + r2, r3 - r2 };
}

bool sphereVisible(
  const std::array<glm::dvec4, 6>& planes, const glm::dvec3& c, double r, std::size_t count = 6)
{
  for (std::size_t k = 0; k < count; ++k)
  {
    const glm::dvec4& p = planes[k];
    const double n = glm::length(glm::dvec3(p));
    if (n > 0.0 && (glm::dot(glm::dvec3(p), c) + p.w) / n < -r)
    {
      return false;
    }
  }
  return true;
}
} // namespace

namespace
{
struct SheetFogChoice
{
  cloudlayer::SheetLayerBand band;
  cloudlayer::SheetFog fog;
};

// The fog for an eye in a sheet (the first, in AddSheet order, cameraInSheet holds for): its
// colour from the eye-pass sources of the tile under the eye (the one whose footprint holds it;
// sheetFogColour), for this eye. None outside every sheet.
std::optional<SheetFogChoice> sheetFogAt(const std::vector<LayerCloud>& clouds,
  const std::vector<LayerSheet>& sheets, const glm::dvec3& eye)
{
  for (const LayerSheet& sheet : sheets)
  {
    if (!cloudlayer::cameraInSheet(eye, sheet.band, sheet.boundsWorld))
    {
      continue;
    }
    for (std::size_t t = 0; t < sheet.clouds.size(); ++t)
    {
      const cloudlayer::OrientedBox& b = sheet.boundsWorld[t];
      if (!b.contains(glm::dvec3(eye.x, eye.y, b.centre.z)))
      {
        continue;
      }
      const LayerCloud& c = clouds[sheet.clouds[t]];
      const std::vector<glm::vec3> sources = cloudlayer::computeEyeScattering(
        c.particles, c.incident, c.directionToSun, eye - c.originM, c.eye);
      SheetFogChoice choice;
      choice.band = sheet.band;
      choice.fog = cloudlayer::sheetFog(
        eye.z, sheet.band, cloudlayer::sheetFogColour(c.particles, sources));
      return choice;
    }
  }
  return std::nullopt;
}
} // namespace

void vtkCloudLayerPass::Render(const vtkRenderState* s)
{
  vtkOpenGLClearErrorMacro();
  this->NumberOfRenderedProps = 0;
  if (this->TranslucentPass)
  {
    this->TranslucentPass->Render(s);
    this->NumberOfRenderedProps += this->TranslucentPass->GetNumberOfRenderedProps();
  }
  Internals& in = *this->Internal;
  // Depth partitions: the Renders of one frame run farthest partition first, nearest last.
  const bool partitioned = !in.partitions.empty();
  const bool continuesFrame = partitioned && in.partition + 1 < in.partitions.size();
  const bool endsFrame = !partitioned || in.partition == 0;
  cloudlayer::CloudPassCounters counters =
    continuesFrame ? in.counters : cloudlayer::CloudPassCounters{};
  counters.reshades = in.reshades;
  const auto start = Clock::now();
  in.fogDraws = 0;
  in.lastFog = cloudlayer::SheetFog{};
  // Textures the pool no longer knows (RemoveAllClouds, a new pool): delete them now.
  {
    std::vector<cloudlayer::ImpostorPool::Handle> stale;
    for (const auto& [handle, texture] : in.glTextures)
    {
      if (in.pool.resolutionOf(handle) == 0)
      {
        stale.push_back(handle);
      }
    }
    in.deleteGlTextures(stale);
  }
  if (in.clouds.empty())
  {
    in.split.endFrame();
    counters.texture_bytes = in.pool.bytes();
    in.counters = counters;
    return;
  }
  vtkOpenGLRenderer* ren = vtkOpenGLRenderer::SafeDownCast(s->GetRenderer());
  vtkOpenGLRenderWindow* win =
    ren ? vtkOpenGLRenderWindow::SafeDownCast(ren->GetRenderWindow()) : nullptr;
  vtkOpenGLCamera* camera = ren ? vtkOpenGLCamera::SafeDownCast(ren->GetActiveCamera()) : nullptr;
  if (!win || !camera)
  {
    vtkErrorMacro(<< "needs a vtkOpenGLRenderer in a vtkOpenGLRenderWindow with a camera");
    return;
  }
  if (!continuesFrame)
  {
    ++in.frame;
    const auto now = Clock::now();
    if (this->FrameSeconds > 0.0)
    {
      in.clock += this->FrameSeconds;
    }
    else if (in.lastRender)
    {
      in.clock += std::chrono::duration<double>(now - *in.lastRender).count();
    }
    in.lastRender = now;
  }
  const cloudlayer::CloudPassSettings& set = in.settings;

  vtkMatrix4x4* wcvcKey = nullptr;
  vtkMatrix3x3* normals = nullptr;
  vtkMatrix4x4* vcdcKey = nullptr;
  vtkMatrix4x4* wcdcKey = nullptr;
  camera->GetKeyMatrices(ren, wcvcKey, normals, vcdcKey, wcdcKey);
  const glm::mat4 worldToView = cloudlayer::vtk::SplatDrawer::fromVtkKeyMatrix(wcvcKey);
  const glm::mat4 viewToClip = cloudlayer::vtk::SplatDrawer::fromVtkKeyMatrix(vcdcKey);
  const auto planes = frustumPlanes(glm::dmat4(viewToClip) * glm::dmat4(worldToView));
  int viewW = 0, viewH = 0, viewX = 0, viewY = 0;
  ren->GetTiledSizeAndOrigin(&viewW, &viewH, &viewX, &viewY);
  double position[3];
  double direction[3];
  double viewUp[3];
  camera->GetPosition(position);
  camera->GetDirectionOfProjection(direction);
  camera->GetViewUp(viewUp);
  const glm::dvec3 eye(position[0], position[1], position[2]);
  const glm::dvec3 upHint(viewUp[0], viewUp[1], viewUp[2]);
  const cloudlayer::SortViewpoint viewpoint{ eye, { direction[0], direction[1], direction[2] } };
  const glm::dvec3 forward = glm::normalize(glm::dvec3(direction[0], direction[1], direction[2]));
  const double fovy = camera->GetParallelProjection() ? 30.0 : camera->GetViewAngle();
  double shadingMs = 0.0;
  // The objects this frame: the explicit boxes, then the visible props' world bounds.
  std::vector<cloudlayer::OrientedBox> objects = in.objectBoxes;
  for (const vtkSmartPointer<vtkProp3D>& prop : in.objectProps)
  {
    const double* b = prop->GetVisibility() ? prop->GetBounds() : nullptr;
    if (b && b[0] <= b[1] && b[2] <= b[3] && b[4] <= b[5])
    {
      objects.push_back(cloudlayer::axisAlignedBox({ b[0], b[2], b[4] }, { b[1], b[3], b[5] }));
    }
  }
  double clippingRange[2] = { 0.0, 0.0 };
  camera->GetClippingRange(clippingRange);
  // The near split quad at least twice the near clipping distance ahead of the eye (along the
  // capture axis; the quad's corners off the view axis come nearer in view depth).
  const double splitMinAheadM = std::max(2.0 * clippingRange[0], 1.0e-3);

  std::vector<DrawItem> items;
  std::vector<cloudlayer::ImpostorRequest> requests;
  // The far field (off: farFieldDistanceM 0, nothing here runs and the pass is as without it).
  const std::optional<cloudlayer::FarFieldSettings> farSettings = set.farFieldSettings();
  const std::vector<char>* farMask = nullptr;
  std::vector<cloudlayer::SectorRequest> sectorRequests;
  try
  {
    if (farSettings && continuesFrame)
    {
      farMask = &in.farField.mask(); // laid out by this frame's first (farthest) Render
    }
    else if (farSettings)
    {
      in.farViews.clear();
      in.farViews.reserve(in.clouds.size());
      for (const LayerCloud& c : in.clouds)
      {
        in.farViews.push_back({ &c.particles, &c.incident, &c.eye, &c.centresWorld,
          c.directionToSun, c.originM, c.centreWorld, c.radiusM, c.shadingVersion });
      }
      farMask = &in.farField.update(in.farViews, *farSettings, eye);
      counters.far_field_clouds = in.farField.farClouds();
      sectorRequests = in.farField.requests(
        in.farViews, eye, upHint,
        [&](const glm::dvec3& centre, double radius) { return sphereVisible(planes, centre, radius); },
        viewH, fovy, set.minImpostorResolution, set.maxImpostorResolution,
        [&](double captureExposure) {
          return cloudlayer::impostorExposureScale(captureExposure, this->Exposure).has_value();
        });
      // Sectors in view keep their textures (no eviction by this frame's captures).
      for (const cloudlayer::vtk::SectorDraw& d : in.farField.drawnBackToFront())
      {
        in.pool.markUsed(d.poolKey, in.frame);
      }
    }
    // 1. Per cloud: the mode (fly-through), visibility, the impostor's state.
    for (std::size_t i = 0; i < in.clouds.size(); ++i)
    {
      LayerCloud& c = in.clouds[i];
      if (c.fadeHandle &&
        cloudlayer::impostorReplacementWeights(in.clock - c.fadeStart, set.impostorReplaceFadeSeconds)
          .finished)
      {
        in.endFade(c);
      }
      if (farMask && (*farMask)[i])
      {
        continue; // in a far-field sector this frame
      }
      const double d = glm::length(c.centreWorld - eye);
      cloudlayer::CloudDrawMode mode = cloudlayer::CloudDrawMode::Impostor;
      if (set.mode == cloudlayer::CloudPassMode::Splats)
      {
        mode = cloudlayer::CloudDrawMode::Splats;
      }
      else if (set.mode == cloudlayer::CloudPassMode::Auto)
      {
        mode = cloudlayer::chooseCloudDrawMode(
          c.boundsWorld.signedDistance(eye), c.modeKnown ? c.mode : mode, set.drawModeRule());
      }
      // An eye (nearly) inside the bounding sphere cannot frame it: splats.
      const bool impostorPossible = d > 1.05 * c.radiusM;
      if (!impostorPossible)
      {
        mode = cloudlayer::CloudDrawMode::Splats;
      }
      if (!c.modeKnown)
      {
        c.mode = mode;
        c.modeKnown = true;
      }
      else if (mode != c.mode)
      {
        c.mode = mode;
        c.switchTime = in.clock;
      }
      // Partitioned: the side planes only (the partition's near and far are not the view's).
      if (!sphereVisible(planes, c.centreWorld, c.radiusM, partitioned ? 4 : 6))
      {
        continue; // not drawn: its texture ages in the pool
      }
      if (partitioned)
      {
        const cloudlayer::DepthAssignment a =
          cloudlayer::assignDepthItem(in.partitions, depthItemOf(c, eye, forward));
        if (!a.visible || a.first != in.partition)
        {
          if (c.capture)
          {
            in.pool.markUsed(i, in.frame); // in view: drawn in its own partition
          }
          continue;
        }
      }
      DrawItem item;
      item.cloud = i;
      item.distance = d;
      const double w = cloudlayer::crossFadeWeight(in.clock - c.switchTime, set.crossFadeSeconds);
      if (c.mode == cloudlayer::CloudDrawMode::Splats)
      {
        item.splatWeight = float(w);
        item.impostorWeight = (c.capture && impostorPossible && w < 1.0) ? float(1.0 - w) : 0.0f;
        if (item.impostorWeight == 0.0f)
        {
          item.splatWeight = 1.0f; // nothing to fade from
        }
      }
      else
      {
        item.impostorWeight = float(w);
        item.splatWeight = w < 1.0 ? float(1.0 - w) : 0.0f;
        const int res = cloudlayer::requiredImpostorResolution(c.radiusM, d, std::max(1, viewH),
          fovy, set.minImpostorResolution, set.maxImpostorResolution);
        // An object in the cloud (CloudSplit.h): drawn as a split pair instead of its whole
        // impostor (not while cross-fading), which it then does not need.
        for (std::size_t o = 0; w >= 1.0 && o < objects.size() && item.splitObject < 0; ++o)
        {
          if (cloudlayer::objectInCloud(objects[o], c.boundsWorld) !=
            cloudlayer::ObjectInCloud::Apart)
          {
            item.splitObject = int(o);
            item.splitResolution = res;
          }
        }
        const cloudlayer::ImpostorDecision decision = item.splitObject >= 0
          ? cloudlayer::ImpostorDecision{}
          : cloudlayer::decideImpostor(
              c.capture, eye, res, c.shadingVersion, set.impostorToleranceDeg);
        if (decision.regenerate)
        {
          // A capture that cannot be shown at this exposure is as good as none.
          const bool drawable =
            c.capture && cloudlayer::impostorExposureScale(c.captureExposure, this->Exposure);
          if (!cloudlayer::impostorCaptureWaitsForFade(c.fadeHandle.has_value(), drawable))
          {
            requests.push_back({ i, res, decision.urgency, drawable });
          }
        }
      }
      if (c.capture)
      {
        in.pool.markUsed(i, in.frame);
      }
      items.push_back(item);
    }
    // 2. Out-of-view clouds return their textures (once a frame); the budget picks the captures.
    if (!continuesFrame)
    {
      for (const std::size_t i : in.pool.releaseOutOfView(in.frame))
      {
        in.dropPoolKey(i);
      }
    }
  }
  catch (const std::exception& e)
  {
    vtkErrorMacro(<< e.what());
    return;
  }
  // One budget a frame: the partitions' Renders share it (farthest first); clouds with no
  // impostor yet have their own (firstCapturePixelBudget, ImpostorBudget.h) in each Render.
  const std::uint64_t budget = continuesFrame ? in.budgetLeft : set.regenerationPixelBudget;
  std::vector<std::size_t> served;
  if (set.firstCapturePixelBudget > 0)
  {
    served = cloudlayer::chooseImpostorRegenerations(
      requests, budget, set.firstCapturePixelBudget);
  }
  else if (!(continuesFrame && budget == 0))
  {
    served = cloudlayer::chooseImpostorRegenerations(requests, budget);
  }
  // Far-field sectors: the mandatory captures (none, membership changed) whatever the budget,
  // the stale ones within what the near clouds left of it (FarFieldCaptures.h).
  cloudlayer::SectorCaptureChoice sectorChoice;
  try
  {
    std::uint64_t nearPixels = 0;
    for (const std::size_t r : served)
    {
      if (requests[r].hasImpostor || set.firstCapturePixelBudget == 0)
      {
        nearPixels += cloudlayer::impostorPixelCost(requests[r].resolution);
      }
    }
    const std::uint64_t left = budget > nearPixels ? budget - nearPixels : 0;
    sectorChoice = cloudlayer::chooseSectorCaptures(sectorRequests, left);
    in.budgetLeft = left > sectorChoice.pixels ? left - sectorChoice.pixels : 0;
  }
  catch (const std::exception& e)
  {
    vtkErrorMacro(<< e.what());
  }

  vtkOpenGLState* state = win->GetState();
  GLint savedEquationRgb = GL_FUNC_ADD;
  GLint savedEquationAlpha = GL_FUNC_ADD;
  GLint savedTexture = 0;
  state->vtkglGetIntegerv(GL_BLEND_EQUATION_RGB, &savedEquationRgb);
  state->vtkglGetIntegerv(GL_BLEND_EQUATION_ALPHA, &savedEquationAlpha);
  vtkTextureUnitManager* units = win->GetTextureUnitManager();
  const int unit = units->Allocate();
  if (unit < 0)
  {
    vtkErrorMacro(<< "no free texture unit for the cloud impostors");
    return;
  }
  // The old capture of a replacement fade (none free: the fades are not drawn, hard switches).
  const int oldUnit = units->Allocate();
  {
    vtkOpenGLState::ScopedglEnableDisable blendSaver(state, GL_BLEND);
    vtkOpenGLState::ScopedglEnableDisable depthTestSaver(state, GL_DEPTH_TEST);
    vtkOpenGLState::ScopedglEnableDisable cullSaver(state, GL_CULL_FACE);
    vtkOpenGLState::ScopedglEnableDisable scissorSaver(state, GL_SCISSOR_TEST);
    vtkOpenGLState::ScopedglBlendFuncSeparate blendFuncSaver(state);
    vtkOpenGLState::ScopedglDepthMask depthMaskSaver(state);
    vtkOpenGLState::ScopedglDepthFunc depthFuncSaver(state);
    vtkOpenGLState::ScopedglActiveTexture activeTextureSaver(state);
    GLint savedOldTexture = 0;
    if (oldUnit >= 0)
    {
      state->vtkglActiveTexture(GL_TEXTURE0 + GLenum(oldUnit));
      glGetIntegerv(GL_TEXTURE_BINDING_2D, &savedOldTexture);
    }
    state->vtkglActiveTexture(GL_TEXTURE0 + GLenum(unit));
    glGetIntegerv(GL_TEXTURE_BINDING_2D, &savedTexture);
    state->vtkglEnable(GL_BLEND);
    state->vtkglBlendEquation(GL_FUNC_ADD);
    state->vtkglBlendFuncSeparate(GL_ONE, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
    state->vtkglDisable(GL_CULL_FACE);
    std::string error;

    // 3a. Far-field sector captures: each served sector's members into one texture.
    if (!sectorChoice.served.empty())
    {
      try
      {
        const auto acquire = [&](std::size_t key, int resolution) -> GLuint {
          const auto grant = in.pool.acquire(key, resolution, in.frame);
          if (!grant)
          {
            return 0;
          }
          in.deleteGlTextures(grant->destroyed);
          for (const std::size_t evicted : grant->evicted)
          {
            in.dropPoolKey(evicted);
          }
          if (grant->created || !in.glTextures.count(grant->handle))
          {
            GLuint texture = 0;
            glGenTextures(1, &texture);
            glBindTexture(GL_TEXTURE_2D, texture);
            glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, resolution, resolution, 0, GL_RGBA,
              GL_UNSIGNED_BYTE, nullptr);
            glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
            glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
            glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
            glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
            in.glTextures[grant->handle] = texture;
          }
          return in.glTextures[grant->handle];
        };
        const int captured = in.farField.capture(win, in.drawer, in.farViews, sectorRequests,
          sectorChoice.served, eye, this->Exposure, acquire, shadingMs, error);
        counters.impostors_regenerated += std::uint64_t(captured);
        counters.far_field_captures += std::uint64_t(captured);
        counters.sorts += std::uint64_t(captured);
        if (!error.empty())
        {
          vtkErrorMacro(<< error);
          error.clear();
        }
      }
      catch (const std::exception& e)
      {
        vtkErrorMacro(<< e.what());
      }
    }

    // 3. Captures, most urgent first: the cloud's particles into its texture, from this eye.
    try
    {
    for (const std::size_t r : served)
    {
      const cloudlayer::ImpostorRequest& request = requests[r];
      LayerCloud& c = in.clouds[request.cloud];
      // Replacing a drawable impostor: keep the old texture for the fade when the pool holds it
      // beside the new one without evicting another cloud's (ImpostorReplacementFade.h).
      std::optional<cloudlayer::ImpostorPool::Handle> detached;
      if (set.impostorReplaceFadeSeconds > 0.0 && request.hasImpostor && c.capture &&
        c.texture && !c.fadeHandle && in.pool.fitsWithoutEviction(request.resolution))
      {
        detached = in.pool.detach(request.cloud);
      }
      const auto grant = in.pool.acquire(request.cloud, request.resolution, in.frame);
      if (!grant)
      {
        if (detached)
        {
          in.pool.releaseDetached(*detached); // cannot happen (it fitted); no fade then
          in.dropTexture(c);
        }
        continue; // no room: stale impostor or splats this frame
      }
      in.deleteGlTextures(grant->destroyed);
      for (const std::size_t evicted : grant->evicted)
      {
        in.dropPoolKey(evicted);
      }
      GLuint texture = 0;
      if (grant->created || !in.glTextures.count(grant->handle))
      {
        glGenTextures(1, &texture);
        glBindTexture(GL_TEXTURE_2D, texture);
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, request.resolution, request.resolution, 0,
          GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
        in.glTextures[grant->handle] = texture;
      }
      texture = in.glTextures[grant->handle];
      if (!in.fbo)
      {
        glGenFramebuffers(1, &in.fbo);
      }
      // The view from this eye framing the sphere: a symmetric frustum tangent to it.
      const glm::dvec3 toCentre = c.centreWorld - eye;
      const double d = glm::length(toCentre);
      const glm::dvec3 f = toCentre / d;
      glm::dvec3 hint = upHint;
      if (glm::length(glm::cross(f, hint)) < 1.0e-3 * glm::length(hint) || !finiteVec(hint))
      {
        hint = std::abs(f.z) < 0.9 ? glm::dvec3(0, 0, 1) : glm::dvec3(0, 1, 0);
      }
      ImpostorQuad quad;
      quad.centre = c.centreWorld;
      quad.right = glm::normalize(glm::cross(f, hint));
      quad.up = glm::cross(quad.right, f);
      const double sinHalf = c.radiusM / d;
      const double tanHalf = sinHalf / std::sqrt(std::max(1.0e-12, 1.0 - sinHalf * sinHalf));
      quad.halfSizeM = d * tanHalf;
      const double nearM = std::max(d - c.radiusM, 1.0e-3 * d);
      const double farM = d + c.radiusM;
      // View frame centred on the eye, in doubles; the float matrices see world - eye offsets.
      const glm::dmat4 view = glm::lookAt(eye, c.centreWorld, quad.up);
      const glm::dmat4 proj = glm::frustum(-tanHalf * nearM, tanHalf * nearM, -tanHalf * nearM,
        tanHalf * nearM, nearM, farM);
      const auto shadeStart = Clock::now();
      const std::vector<glm::vec3> colours = cloudlayer::computeEyeScattering(
        c.particles, c.incident, c.directionToSun, eye - c.originM, c.eye);
      shadingMs += msSince(shadeStart);
      const std::vector<std::uint32_t> order = cloudlayer::backToFrontOrder(c.centresWorld, eye);
      ++counters.sorts;
      std::vector<cloudlayer::SplatInstance> instances;
      cloudlayer::appendSplatInstances(c.particles, colours, order, c.originM, instances);

      state->PushFramebufferBindings();
      state->vtkglBindFramebuffer(GL_FRAMEBUFFER, in.fbo);
      glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, texture, 0);
      const GLenum drawBuffer = GL_COLOR_ATTACHMENT0;
      glDrawBuffers(1, &drawBuffer);
      bool ok = glCheckFramebufferStatus(GL_FRAMEBUFFER) == GL_FRAMEBUFFER_COMPLETE;
      if (ok)
      {
        vtkOpenGLState::ScopedglViewport viewportSaver(state);
        vtkOpenGLState::ScopedglClearColor clearSaver(state);
        vtkOpenGLState::ScopedglColorMask colorMaskSaver(state);
        state->vtkglViewport(0, 0, request.resolution, request.resolution);
        state->vtkglDisable(GL_SCISSOR_TEST);
        state->vtkglDisable(GL_DEPTH_TEST);
        state->vtkglColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
        state->vtkglClearColor(0.0f, 0.0f, 0.0f, 0.0f);
        state->vtkglClear(GL_COLOR_BUFFER_BIT);
        ok = in.drawer.draw(win, instances, {}, glm::mat4(view), glm::mat4(proj),
          float(this->Exposure), 1.0f, error);
      }
      else
      {
        error = "the impostor framebuffer is incomplete";
      }
      glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, 0, 0);
      state->PopFramebufferBindings();
      if (!ok)
      {
        vtkErrorMacro(<< error);
        in.pool.release(request.cloud);
        if (detached)
        {
          in.pool.releaseDetached(*detached);
        }
        in.dropTexture(c);
        continue;
      }
      if (detached)
      {
        c.fadeHandle = detached;
        c.fadeTexture = c.texture;
        c.fadeQuad = c.quad;
        c.fadeCaptureExposure = c.captureExposure;
        c.fadeStart = in.clock;
      }
      c.capture = cloudlayer::makeImpostorCapture(
        eye, c.centreWorld, c.radiusM, request.resolution, c.shadingVersion);
      c.quad = quad;
      c.texture = texture;
      c.captureExposure = this->Exposure;
      ++counters.impostors_regenerated;
    }
    }
    catch (const std::exception& e)
    {
      vtkErrorMacro(<< e.what());
    }

    // 3b. Split pairs (SplitImpostors.h) of the clouds holding an object, captured when stale.
    try
    {
      for (DrawItem& item : items)
      {
        if (item.splitObject < 0)
        {
          continue;
        }
        const LayerCloud& c = in.clouds[item.cloud];
        const cloudlayer::vtk::SplitCloudView view{ c.particles, c.incident, c.eye,
          c.directionToSun, c.originM, c.centresWorld, c.centreWorld, c.radiusM,
          c.shadingVersion };
        if (!in.split.update(win, in.drawer, item.cloud, view,
              objects[std::size_t(item.splitObject)], eye, upHint, item.splitResolution,
              set.impostorToleranceDeg, set.splitToleranceM, this->Exposure, counters,
              shadingMs, error))
        {
          vtkErrorMacro(<< error);
        }
      }
    }
    catch (const std::exception& e)
    {
      vtkErrorMacro(<< e.what());
    }

    // 4. Items back to front; a cloud whose impostor is missing (or cannot be shown at this
    // exposure) draws as splats.
    // The factor on an impostor's colours: a capture at another exposure, waiting for the budget
    // to capture it again, is drawn scaled to this one (ImpostorExposure.h).
    const auto colourScaleOf = [&](const LayerCloud& c) -> std::optional<float> {
      if (!c.capture)
      {
        return std::nullopt;
      }
      const std::optional<double> scale =
        cloudlayer::impostorExposureScale(c.captureExposure, this->Exposure);
      return scale ? std::optional<float>(float(*scale)) : std::nullopt;
    };
    // A replacement fade's old capture, for the quad `corners` of the new one: its texture
    // coordinates projected from the eye onto the old quad's plane, per corner as homogeneous
    // (u q, v q, q) so that the interpolation over the new quad is exact (a plane-to-plane
    // central projection is a homography); empty without a fade or when it cannot be shown.
    const auto fadingImpostorOf = [&](const LayerCloud& c,
                                    const glm::dvec3 (&corners)[4]) -> std::optional<FadingImpostor> {
      if (!c.fadeHandle || !c.fadeTexture)
      {
        return std::nullopt;
      }
      const std::optional<double> scale =
        cloudlayer::impostorExposureScale(c.fadeCaptureExposure, this->Exposure);
      const cloudlayer::ImpostorReplacementWeights w =
        cloudlayer::impostorReplacementWeights(in.clock - c.fadeStart, set.impostorReplaceFadeSeconds);
      if (!scale || w.finished)
      {
        return std::nullopt;
      }
      const ImpostorQuad& q = c.fadeQuad;
      const glm::dvec3 n = glm::cross(q.right, q.up);
      const double k = glm::dot(n, q.centre - eye);
      if (!(std::abs(k) > 1.0e-9))
      {
        return std::nullopt; // the eye on the old quad's plane
      }
      FadingImpostor f;
      f.texture = c.fadeTexture;
      f.newWeight = float(w.newWeight);
      f.colourScale = float(*scale);
      const double twoH = 2.0 * q.halfSizeM;
      const double cu = 0.5 - glm::dot(q.centre - eye, q.right) / twoH;
      const double cv = 0.5 - glm::dot(q.centre - eye, q.up) / twoH;
      for (int i = 0; i < 4; ++i)
      {
        const glm::dvec3 p = corners[i] - eye;
        const double qh = glm::dot(n, p) / k; // 1 on the old plane's line through the centre
        f.texCoords[i] = glm::vec3(float(glm::dot(p, q.right) / twoH + cu * qh),
          float(glm::dot(p, q.up) / twoH + cv * qh), float(qh));
      }
      return f;
    };
    for (DrawItem& item : items)
    {
      LayerCloud& c = in.clouds[item.cloud];
      if (item.splitObject >= 0 && !in.split.has(item.cloud))
      {
        item.splitObject = -1; // its capture failed: splats this frame
        item.impostorWeight = 0.0f;
        item.splatWeight = 1.0f;
      }
      if (item.splitObject < 0 && item.impostorWeight > 0.0f && !colourScaleOf(c))
      {
        item.impostorWeight = 0.0f;
        item.splatWeight = 1.0f;
      }
      if (c.mode == cloudlayer::CloudDrawMode::Impostor && !c.capture &&
        in.clock - c.switchTime < set.crossFadeSeconds)
      {
        // A switch from splats in progress: its fade starts when the impostor exists. (A cloud
        // that only waited for the budget or the pool is not faded in: it showed the same splats.)
        c.switchTime = in.clock;
      }
    }
    for (DrawItem& item : items) // clouds fading in or out (SetCloudFade)
    {
      item.splatWeight *= in.clouds[item.cloud].fade;
      item.impostorWeight *= in.clouds[item.cloud].fade;
    }
    std::sort(items.begin(), items.end(), [](const DrawItem& a, const DrawItem& b) {
      return a.distance > b.distance || (a.distance == b.distance && a.cloud < b.cloud);
    });

    state->vtkglEnable(GL_DEPTH_TEST);
    state->vtkglDepthFunc(GL_LEQUAL);
    state->vtkglDepthMask(GL_FALSE);
    vtkOpenGLShaderCache* cache = win->GetShaderCache();
    // Soft depth (SoftDepth.h): the opaque scene's depth copied for the splat and impostor
    // shaders, on its own texture unit; quadSoft is what drawQuad applies (off for the
    // full-target quads).
    cloudlayer::vtk::SoftDepthUniforms soft;
    cloudlayer::vtk::SoftDepthUniforms quadSoft;
    int softUnit = -1;
    GLint savedSoftTexture = 0;
    if (set.softDepthDistanceM > 0.0 && !camera->GetParallelProjection())
    {
      softUnit = units->Allocate();
      if (softUnit < 0)
      {
        vtkErrorMacro(<< "no free texture unit for the soft depth");
      }
      else if (!in.softDepthTexture.capture(state, viewX, viewY, viewW, viewH, error))
      {
        vtkErrorMacro(<< error);
      }
      else
      {
        double range[2];
        camera->GetClippingRange(range);
        soft.on = true;
        soft.unit = softUnit;
        soft.texelOffset[0] = -float(viewX);
        soft.texelOffset[1] = -float(viewY);
        soft.nearM = float(range[0]);
        soft.farM = float(range[1]);
        soft.fadeDistanceM = float(set.softDepthDistanceM);
        state->vtkglActiveTexture(GL_TEXTURE0 + GLenum(softUnit));
        glGetIntegerv(GL_TEXTURE_BINDING_2D, &savedSoftTexture);
        glBindTexture(GL_TEXTURE_2D, in.softDepthTexture.texture());
        state->vtkglActiveTexture(GL_TEXTURE0 + GLenum(unit));
      }
    }
    in.drawer.setSoftDepth(soft);
    // A textured quad (premultiplied RGBA times weight) with the given matrices; with `old`, the
    // old capture of a replacement fade blended in under it (ImpostorReplacementFade.h). Its
    // texture coordinates span [0, quadTexU] x [0, quadTexV] (1 x 1 but for far-field sectors).
    float quadTexU = 1.0f;
    float quadTexV = 1.0f;
    auto drawQuad = [&](const glm::dvec3 (&corners)[4], GLuint texture, float weight,
                      const glm::mat4& quadWcvc, const glm::mat4& quadVcdc, float colourScale,
                      const FadingImpostor* old = nullptr) {
      bool drawn = false;
      const float tex[4][2] = { { 0, 0 }, { quadTexU, 0 }, { 0, quadTexV },
        { quadTexU, quadTexV } };
      in.quadVertices.clear();
      for (int k = 0; k < 4; ++k)
      {
        in.quadVertices.push_back(float(corners[k].x));
        in.quadVertices.push_back(float(corners[k].y));
        in.quadVertices.push_back(float(corners[k].z));
        in.quadVertices.push_back(tex[k][0]);
        in.quadVertices.push_back(tex[k][1]);
        const glm::vec3 oldTex = old ? old->texCoords[k] : glm::vec3(0.0f, 0.0f, 1.0f);
        in.quadVertices.push_back(oldTex.x);
        in.quadVertices.push_back(oldTex.y);
        in.quadVertices.push_back(oldTex.z);
      }
      const cloudlayer::vtk::ScopedProgramBindings bindings(win); // restored on return
      static const std::string plainFs = cloudlayer::vtk::withSoftDepth(CLOUD_IMPOSTOR_FS, false);
      static const std::string softFs = cloudlayer::vtk::withSoftDepth(CLOUD_IMPOSTOR_FS, true);
      vtkShaderProgram* program = cache->ReadyShaderProgram(
        CLOUD_IMPOSTOR_VS, (quadSoft.on ? softFs : plainFs).c_str(), "");
      if (!program)
      {
        vtkErrorMacro(<< "the cloud impostor shaders failed to compile or link");
      }
      else
      {
        if (!in.quadVao)
        {
          in.quadVao = vtkSmartPointer<vtkOpenGLVertexArrayObject>::New();
          in.quadBuffer = vtkSmartPointer<vtkOpenGLBufferObject>::New();
          in.quadBuffer->SetType(vtkOpenGLBufferObject::ArrayBuffer);
          in.quadAttributesForProgram = 0;
        }
        const bool newProgram = in.quadAttributesForProgram != program->GetHandle();
        if (newProgram)
        {
          in.quadVao->ShaderProgramChanged();
        }
        in.quadVao->Bind();
        in.quadBuffer->Upload(in.quadVertices, vtkOpenGLBufferObject::ArrayBuffer);
        bool ok = true;
        if (newProgram)
        {
          ok = in.quadVao->AddAttributeArray(program, in.quadBuffer, "positionWC", 0,
                 8 * sizeof(float), VTK_FLOAT, 3, false) &&
            in.quadVao->AddAttributeArray(program, in.quadBuffer, "texCoordIn",
              3 * sizeof(float), 8 * sizeof(float), VTK_FLOAT, 2, false) &&
            in.quadVao->AddAttributeArray(program, in.quadBuffer, "oldTexCoordIn",
              5 * sizeof(float), 8 * sizeof(float), VTK_FLOAT, 3, false);
          in.quadAttributesForProgram = ok ? program->GetHandle() : 0;
        }
        if (!ok)
        {
          vtkErrorMacro(<< "could not set the cloud impostor vertex attributes");
        }
        else
        {
          glm::mat4 wcvc = quadWcvc;
          glm::mat4 vcdc = quadVcdc;
          program->SetUniformMatrix4x4("WCVCMatrix", glm::value_ptr(wcvc));
          program->SetUniformMatrix4x4("VCDCMatrix", glm::value_ptr(vcdc));
          program->SetUniformi("impostor", unit);
          program->SetUniformf("weight", weight);
          program->SetUniformf("colourScale", colourScale);
          quadSoft.apply(program);
          const bool blendOld = old && oldUnit >= 0;
          program->SetUniformi("oldImpostor", blendOld ? oldUnit : unit);
          program->SetUniformf("newWeight", blendOld ? old->newWeight : 1.0f);
          program->SetUniformf("oldColourScale", blendOld ? old->colourScale : 1.0f);
          if (blendOld)
          {
            state->vtkglActiveTexture(GL_TEXTURE0 + GLenum(oldUnit));
            glBindTexture(GL_TEXTURE_2D, old->texture);
            state->vtkglActiveTexture(GL_TEXTURE0 + GLenum(unit));
          }
          glBindTexture(GL_TEXTURE_2D, texture);
          glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
          drawn = true;
        }
        in.quadVao->Release();
      }
      return drawn;
    };
    std::vector<cloudlayer::SplatInstance> runInstances;
    std::vector<float> runWeights;
    cloudlayer::NearSplatFadeSettings nearFade;
    nearFade.nearDistanceM = set.nearFadeDistanceM;
    const double tanHalfFovy = std::tan(0.5 * fovy * 3.14159265358979323846 / 180.0);
    std::vector<std::size_t> run;
    float runWeight = 0.0f;
    // A cloud cross-fading between its impostor and its splats (drawn alone, through the target).
    std::optional<std::size_t> fadeCloud;
    float fadeSplatWeight = 1.0f;
    // Splats into a reduced-resolution offscreen target (nearOffscreenScale < 1): the frame's
    // depth copied down (nearest), the run's splats drawn against it, the target composited back
    // over the frame (bilinear).
    auto drawOffscreen = [&]() -> bool {
      const int ow = std::max(1, int(std::ceil(viewW * set.nearOffscreenScale)));
      const int oh = std::max(1, int(std::ceil(viewH * set.nearOffscreenScale)));
      GLint source = 0;
      glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &source);
      const GLenum depthAttachment = source ? GL_DEPTH_ATTACHMENT : GL_DEPTH;
      GLint objectType = GL_NONE, depthBits = 0, stencilBits = 0, componentType = 0;
      glGetFramebufferAttachmentParameteriv(GL_DRAW_FRAMEBUFFER, depthAttachment,
        GL_FRAMEBUFFER_ATTACHMENT_OBJECT_TYPE, &objectType);
      GLenum format = GL_NONE;
      if (objectType != GL_NONE)
      {
        glGetFramebufferAttachmentParameteriv(GL_DRAW_FRAMEBUFFER, depthAttachment,
          GL_FRAMEBUFFER_ATTACHMENT_DEPTH_SIZE, &depthBits);
        glGetFramebufferAttachmentParameteriv(GL_DRAW_FRAMEBUFFER, depthAttachment,
          GL_FRAMEBUFFER_ATTACHMENT_STENCIL_SIZE, &stencilBits);
        glGetFramebufferAttachmentParameteriv(GL_DRAW_FRAMEBUFFER, depthAttachment,
          GL_FRAMEBUFFER_ATTACHMENT_COMPONENT_TYPE, &componentType);
        const bool isFloat = componentType == GL_FLOAT;
        if (stencilBits > 0)
        {
          format = isFloat ? GL_DEPTH32F_STENCIL8 : GL_DEPTH24_STENCIL8;
        }
        else if (isFloat)
        {
          format = GL_DEPTH_COMPONENT32F;
        }
        else
        {
          format = depthBits >= 32 ? GL_DEPTH_COMPONENT32 : depthBits >= 24 ? GL_DEPTH_COMPONENT24
                                                                             : GL_DEPTH_COMPONENT16;
        }
      }
      if (!in.nearFbo || in.nearW != ow || in.nearH != oh || in.nearDepthFormat != format)
      {
        in.releaseNear();
        glGenTextures(1, &in.nearColour);
        glBindTexture(GL_TEXTURE_2D, in.nearColour);
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, ow, oh, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
        GLint savedRenderbuffer = 0;
        glGetIntegerv(GL_RENDERBUFFER_BINDING, &savedRenderbuffer);
        if (format != GL_NONE)
        {
          glGenRenderbuffers(1, &in.nearDepth);
          glBindRenderbuffer(GL_RENDERBUFFER, in.nearDepth);
          glRenderbufferStorage(GL_RENDERBUFFER, format, ow, oh);
        }
        glBindRenderbuffer(GL_RENDERBUFFER, GLuint(savedRenderbuffer));
        glGenFramebuffers(1, &in.nearFbo);
        in.nearW = ow;
        in.nearH = oh;
        in.nearDepthFormat = format;
      }
      bool ok = false;
      state->PushFramebufferBindings();
      state->vtkglBindFramebuffer(GL_FRAMEBUFFER, in.nearFbo);
      glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, in.nearColour, 0);
      if (in.nearDepth)
      {
        glFramebufferRenderbuffer(GL_FRAMEBUFFER,
          stencilBits > 0 ? GL_DEPTH_STENCIL_ATTACHMENT : GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER,
          in.nearDepth);
      }
      const GLenum drawBuffer = GL_COLOR_ATTACHMENT0;
      glDrawBuffers(1, &drawBuffer);
      if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
      {
        error = "the near offscreen framebuffer is incomplete";
      }
      else
      {
        vtkOpenGLState::ScopedglViewport viewportSaver(state);
        vtkOpenGLState::ScopedglClearColor clearSaver(state);
        vtkOpenGLState::ScopedglColorMask colorMaskSaver(state);
        state->vtkglDisable(GL_SCISSOR_TEST);
        if (in.nearDepth)
        {
          state->vtkglBindFramebuffer(GL_READ_FRAMEBUFFER, GLuint(source));
          glBlitFramebuffer(viewX, viewY, viewX + viewW, viewY + viewH, 0, 0, ow, oh,
            GL_DEPTH_BUFFER_BIT, GL_NEAREST);
          state->vtkglBindFramebuffer(GL_READ_FRAMEBUFFER, in.nearFbo);
          state->vtkglEnable(GL_DEPTH_TEST);
        }
        else
        {
          state->vtkglDisable(GL_DEPTH_TEST);
        }
        state->vtkglViewport(0, 0, ow, oh);
        state->vtkglColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
        state->vtkglClearColor(0.0f, 0.0f, 0.0f, 0.0f);
        state->vtkglClear(GL_COLOR_BUFFER_BIT);
        // Soft depth in the target: its pixels to the frame's depth texels.
        cloudlayer::vtk::SoftDepthUniforms scaled = soft;
        scaled.texelScale[0] = float(viewW) / float(ow);
        scaled.texelScale[1] = float(viewH) / float(oh);
        scaled.texelOffset[0] = scaled.texelOffset[1] = 0.0f;
        in.drawer.setSoftDepth(scaled);
        ok = in.drawer.draw(win, runInstances, runWeights, worldToView, viewToClip,
          float(this->Exposure), runWeight, error);
        in.drawer.setSoftDepth(soft);
        if (ok && fadeCloud)
        {
          // A linear cross-fade in the target: L = w S + (1 - w) I. Scale the splats by w (a
          // quad of zero source over the whole target, blended ZERO, CONSTANT_ALPHA), then add the
          // impostor times 1 - w (ONE, ONE), depth-tested like the splats.
          const LayerCloud& fc = in.clouds[*fadeCloud];
          GLfloat savedBlendColour[4] = { 0, 0, 0, 0 };
          glGetFloatv(GL_BLEND_COLOR, savedBlendColour);
          glBlendColor(0.0f, 0.0f, 0.0f, fadeSplatWeight);
          const bool depthOn = in.nearDepth != 0;
          state->vtkglDisable(GL_DEPTH_TEST);
          state->vtkglBlendFuncSeparate(GL_ZERO, GL_CONSTANT_ALPHA, GL_ZERO, GL_CONSTANT_ALPHA);
          const glm::dvec3 ndc[4] = { { -1, -1, 0 }, { 1, -1, 0 }, { -1, 1, 0 }, { 1, 1, 0 } };
          const glm::mat4 identity(1.0f);
          ok = drawQuad(ndc, fc.texture, 0.0f, identity, identity, 1.0f);
          if (depthOn)
          {
            state->vtkglEnable(GL_DEPTH_TEST);
          }
          state->vtkglBlendFuncSeparate(GL_ONE, GL_ONE, GL_ONE, GL_ONE);
          const ImpostorQuad& q = fc.quad;
          const glm::dvec3 r = q.right * q.halfSizeM;
          const glm::dvec3 u = q.up * q.halfSizeM;
          const glm::dvec3 corners[4] = { q.centre - r - u, q.centre + r - u, q.centre - r + u,
            q.centre + r + u };
          quadSoft = scaled;
          ok = ok &&
            drawQuad(corners, fc.texture, 1.0f - fadeSplatWeight, worldToView, viewToClip,
              colourScaleOf(fc).value_or(1.0f));
          quadSoft = {};
          state->vtkglBlendFuncSeparate(
            GL_ONE, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
          glBlendColor(savedBlendColour[0], savedBlendColour[1], savedBlendColour[2],
            savedBlendColour[3]);
          if (ok)
          {
            ++counters.impostors_drawn;
          }
          else
          {
            error = "could not cross-fade the impostor in the offscreen target";
          }
        }
      }
      state->PopFramebufferBindings();
      if (ok)
      {
        // Composite over the frame: a quad over the whole viewport, no depth test (done above).
        state->vtkglDisable(GL_DEPTH_TEST);
        const glm::dvec3 ndc[4] = { { -1, -1, 0 }, { 1, -1, 0 }, { -1, 1, 0 }, { 1, 1, 0 } };
        const glm::mat4 identity(1.0f);
        ok = drawQuad(ndc, in.nearColour, 1.0f, identity, identity, 1.0f);
        if (!ok)
        {
          error = "could not composite the near offscreen target";
        }
        state->vtkglEnable(GL_DEPTH_TEST);
      }
      return ok;
    };
    auto flushRun = [&]() {
      if (run.empty())
      {
        return;
      }
      // Colours for this eye; one order for the run's particles together (kept until stale).
      cloudlayer::Particles merged;
      std::vector<glm::vec3> colours;
      std::vector<glm::vec3> centres;
      for (const std::size_t i : run)
      {
        const LayerCloud& c = in.clouds[i];
        const auto shadeStart = Clock::now();
        const std::vector<glm::vec3> shaded = cloudlayer::computeEyeScattering(
          c.particles, c.incident, c.directionToSun, eye - c.originM, c.eye);
        shadingMs += msSince(shadeStart);
        colours.insert(colours.end(), shaded.begin(), shaded.end());
        centres.insert(centres.end(), c.centresWorld.begin(), c.centresWorld.end());
      }
      RunOrder& kept = in.runOrders[run];
      if (kept.order.size() != centres.size() ||
        cloudlayer::needsResort(
          kept.order.empty() ? std::nullopt : std::optional(kept.viewpoint), viewpoint, in.rule))
      {
        kept.order = cloudlayer::backToFrontOrder(centres, eye);
        kept.viewpoint = viewpoint;
        ++counters.sorts;
      }
      kept.used = true;
      // Map merged indices to (cloud, particle).
      std::vector<std::size_t> firsts;
      std::size_t total = 0;
      for (const std::size_t i : run)
      {
        firsts.push_back(total);
        total += in.clouds[i].particles.size();
      }
      runInstances.clear();
      runInstances.reserve(total);
      runWeights.clear();
      const bool fade = set.nearFadeDistanceM > 0.0;
      for (const std::uint32_t k : kept.order)
      {
        const std::size_t r =
          std::size_t(std::upper_bound(firsts.begin(), firsts.end(), std::size_t(k)) - firsts.begin()) - 1;
        const LayerCloud& c = in.clouds[run[r]];
        const cloudlayer::SplatInstance instance =
          cloudlayer::makeSplatInstance(c.particles, k - firsts[r], colours[k], c.originM);
        if (fade)
        {
          const double w = cloudlayer::nearSplatFadeWeight(
            glm::length(glm::dvec3(instance.centre) - eye), instance.halfSizeM, tanHalfFovy, nearFade);
          if (w <= 0.0)
          {
            continue; // not drawn: the fill saved
          }
          runWeights.push_back(float(w));
        }
        runInstances.push_back(instance);
      }
      bool drawnOk = false;
      // Mode splats is the full-resolution reference: drawn directly whatever the scale.
      const bool reduced =
        set.nearOffscreenScale < 1.0 && set.mode != cloudlayer::CloudPassMode::Splats;
      if ((reduced || fadeCloud) && !runInstances.empty())
      {
        drawnOk = drawOffscreen();
      }
      else
      {
        drawnOk = in.drawer.draw(win, runInstances, runWeights, worldToView, viewToClip,
          float(this->Exposure), runWeight, error);
      }
      if (drawnOk)
      {
        counters.particles_splatted += runInstances.size();
      }
      else
      {
        vtkErrorMacro(<< error);
      }
      run.clear();
      fadeCloud.reset();
    };

    // 4a. The far-field sectors, farthest first, behind the near clouds (in a frame's first,
    // farthest, Render only: the sectors lie beyond the far-field distance).
    if (farSettings && !continuesFrame)
    {
      try
      {
        for (const cloudlayer::vtk::SectorDraw& d : in.farField.drawnBackToFront())
        {
          const std::optional<double> scale =
            cloudlayer::impostorExposureScale(d.captureExposure, this->Exposure);
          if (!scale)
          {
            continue;
          }
          quadTexU = d.quad.texU;
          quadTexV = d.quad.texV;
          const bool drawn =
            drawQuad(d.quad.corners, d.texture, 1.0f, worldToView, viewToClip, float(*scale));
          quadTexU = quadTexV = 1.0f;
          if (drawn)
          {
            in.pool.markUsed(d.poolKey, in.frame);
            ++counters.impostors_drawn;
            ++counters.far_field_sectors_drawn;
          }
        }
      }
      catch (const std::exception& e)
      {
        vtkErrorMacro(<< e.what());
      }
    }

    try
    {
    for (const DrawItem& item : items)
    {
      LayerCloud& c = in.clouds[item.cloud];
      if (item.splitObject >= 0)
      {
        // A split pair: far part (behind the object), then near part (in front of it).
        flushRun();
        const std::optional<cloudlayer::vtk::SplitQuadPair> pair = in.split.quads(
          item.cloud, objects[std::size_t(item.splitObject)], eye, splitMinAheadM);
        if (pair)
        {
          counters.impostors_drawn +=
            (drawQuad(pair->farCorners, pair->farTexture, item.impostorWeight, worldToView,
               viewToClip, 1.0f) ? 1 : 0) +
            (drawQuad(pair->nearCorners, pair->nearTexture, item.impostorWeight, worldToView,
               viewToClip, 1.0f) ? 1 : 0);
          ++counters.split_clouds;
        }
        continue;
      }
      if (item.splatWeight > 0.0f && item.impostorWeight > 0.0f && c.capture)
      {
        // Cross-fading: this cloud alone, splats and impostor blended linearly offscreen.
        flushRun();
        run.push_back(item.cloud);
        runWeight = 1.0f;
        fadeCloud = item.cloud;
        fadeSplatWeight = item.splatWeight;
        ++counters.splat_clouds;
        flushRun();
        continue;
      }
      if (item.splatWeight > 0.0f)
      {
        if (!run.empty() && runWeight != item.splatWeight)
        {
          flushRun();
        }
        runWeight = item.splatWeight;
        run.push_back(item.cloud);
        ++counters.splat_clouds;
      }
      if (item.impostorWeight > 0.0f && c.capture)
      {
        flushRun();
        // The quad, from the capture: corners with texture coordinates.
        const ImpostorQuad& q = c.quad;
        const glm::dvec3 r = q.right * q.halfSizeM;
        const glm::dvec3 u = q.up * q.halfSizeM;
        const glm::dvec3 corners[4] = { q.centre - r - u, q.centre + r - u, q.centre - r + u,
          q.centre + r + u };
        quadSoft = soft;
        const std::optional<FadingImpostor> old = fadingImpostorOf(c, corners);
        if (drawQuad(corners, c.texture, item.impostorWeight, worldToView, viewToClip,
              colourScaleOf(c).value_or(1.0f), old ? &*old : nullptr))
        {
          ++counters.impostors_drawn;
        }
        quadSoft = {};
      }
    }
      flushRun();
      // The in-cloud fog of the sheet the camera is in, over everything drawn so far.
      if (set.sheetFog && !in.sheets.empty())
      {
        const std::optional<SheetFogChoice> fog = sheetFogAt(in.clouds, in.sheets, eye);
        if (fog)
        {
          cloudlayer::vtk::SheetFogDraw draw;
          draw.clipToView = glm::mat4(glm::inverse(glm::dmat4(viewToClip)));
          draw.viewToWorld = glm::transpose(glm::mat3(worldToView));
          draw.cameraZM = eye.z;
          draw.baseM = fog->band.baseM;
          draw.topM = fog->band.topM;
          draw.extinctionPerM = fog->fog.extinctionPerM;
          draw.exposedColour = fog->fog.colour * this->Exposure;
          draw.viewX = viewX;
          draw.viewY = viewY;
          draw.viewW = viewW;
          draw.viewH = viewH;
          draw.textureUnit = unit;
          if (in.fogDrawer.draw(win, draw, error))
          {
            in.fogDraws = 1;
            in.lastFog = fog->fog;
          }
          else
          {
            vtkErrorMacro(<< error);
          }
        }
      }
    }
    catch (const std::exception& e)
    {
      vtkErrorMacro(<< e.what());
    }
    if (oldUnit >= 0)
    {
      state->vtkglActiveTexture(GL_TEXTURE0 + GLenum(oldUnit));
      glBindTexture(GL_TEXTURE_2D, GLuint(savedOldTexture));
      state->vtkglActiveTexture(GL_TEXTURE0 + GLenum(unit));
    }
    glBindTexture(GL_TEXTURE_2D, GLuint(savedTexture));
    in.drawer.setSoftDepth({}); // captures draw without
    if (soft.on)
    {
      state->vtkglActiveTexture(GL_TEXTURE0 + GLenum(softUnit));
      glBindTexture(GL_TEXTURE_2D, GLuint(savedSoftTexture));
      state->vtkglActiveTexture(GL_TEXTURE0 + GLenum(unit));
    }
    if (softUnit >= 0)
    {
      units->Free(softUnit);
    }
    state->vtkglBlendEquationSeparate(GLenum(savedEquationRgb), GLenum(savedEquationAlpha));
  } // the scoped savers restore blend, depth, culling, scissor and the active texture unit
  units->Free(unit);
  if (oldUnit >= 0)
  {
    units->Free(oldUnit);
  }
  if (endsFrame)
  {
    in.split.endFrame();
  }
  for (auto it = in.runOrders.begin(); endsFrame && it != in.runOrders.end();)
  {
    if (!it->second.used)
    {
      it = in.runOrders.erase(it);
    }
    else
    {
      it->second.used = false;
      ++it;
    }
  }
  counters.texture_bytes = in.pool.bytes() + in.split.bytes();
  counters.shading_ms += shadingMs;
  counters.cloud_pass_ms += msSince(start);
  in.counters = counters;
  vtkOpenGLCheckErrorMacro("failed after Render");
}

void vtkCloudLayerPass::RebaseClouds(const cloudlayer::RenderRebase& rebase)
{
  Internals& in = *this->Internal;
  if (!in.sheets.empty())
  {
    throw cloudlayer::InputError("vtkCloudLayerPass::RebaseClouds: the pass holds " +
      std::to_string(in.sheets.size()) + " sheet(s); rebasing sheets is not supported");
  }
  in.resetFarField();
  in.split.forget();
  for (LayerCloud& c : in.clouds)
  {
    c.particles = cloudlayer::rebaseParticles(c.particles, rebase);
    c.originM = rebase.applyToPoint(c.originM);
    c.directionToSun = rebase.applyToDirection(c.directionToSun);
    c.boundsWorld = cloudlayer::rebaseBox(c.boundsWorld, rebase);
    c.centreWorld = rebase.applyToPoint(c.centreWorld);
    for (std::size_t k = 0; k < c.particles.size(); ++k)
    {
      c.centresWorld[k] =
        cloudlayer::makeSplatInstance(c.particles, k, glm::vec3(0.0f), c.originM).centre;
    }
    if (c.capture)
    {
      c.capture = cloudlayer::rebaseCapture(*c.capture, rebase);
    }
    c.quad.centre = rebase.applyToPoint(c.quad.centre);
    c.quad.right = rebase.applyToDirection(c.quad.right);
    c.quad.up = rebase.applyToDirection(c.quad.up);
  }
  // The kept orders stay right: the same particles, seen from the same (carried) viewpoint.
  for (auto& [run, kept] : in.runOrders)
  {
    (void)run;
    kept.viewpoint.eye = rebase.applyToPoint(kept.viewpoint.eye);
    kept.viewpoint.viewDirection = rebase.applyToDirection(kept.viewpoint.viewDirection);
  }
  this->Modified();
}

void vtkCloudLayerPass::RemoveCloud(int index)
{
  Internals& in = *this->Internal;
  in.checkIndex(index);
  if (!in.sheets.empty())
  {
    throw cloudlayer::InputError("vtkCloudLayerPass::RemoveCloud: the pass holds " +
      std::to_string(in.sheets.size()) + " sheet(s), whose tiles' indices would move");
  }
  in.resetFarField();
  in.split.forget();
  // Its GL texture stays with its handle on the pool's free list.
  in.pool.removeCloud(std::size_t(index));
  in.particleCount -= in.clouds[std::size_t(index)].particles.size();
  in.clouds.erase(in.clouds.begin() + index);
  in.runOrders.clear();
  this->Modified();
}

void vtkCloudLayerPass::SetCloudFade(int index, double fade)
{
  Internals& in = *this->Internal;
  in.checkIndex(index);
  if (!(fade >= 0.0 && fade <= 1.0))
  {
    throw cloudlayer::InputError("cloud layer: cloud " + std::to_string(index) +
      ": fade: expected a value in [0, 1], found " + std::to_string(fade));
  }
  if (in.clouds[std::size_t(index)].fade != float(fade))
  {
    in.clouds[std::size_t(index)].fade = float(fade);
    this->Modified();
  }
}

double vtkCloudLayerPass::GetCloudFade(int index) const
{
  this->Internal->checkIndex(index);
  return this->Internal->clouds[std::size_t(index)].fade;
}
