#include "FarFieldDrawer.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include <vtkOpenGLRenderWindow.h>
#include <vtkOpenGLState.h>

#include "cloudlayer/ImpostorRule.h"
#include "cloudlayer/SplatInstances.h"
#include "cloudlayer/SplatOrder.h"

#include "SplatDrawer.h"

namespace cloudlayer::vtk
{
namespace
{
bool sameSettings(const FarFieldSettings& a, const FarFieldSettings& b)
{
  return a.farFieldDistanceM == b.farFieldDistanceM && a.azimuthSectors == b.azimuthSectors &&
    a.ringRatio == b.ringRatio && a.maxRings == b.maxRings && a.toleranceDeg == b.toleranceDeg &&
    a.reanchorFraction == b.reanchorFraction && a.hysteresisFraction == b.hysteresisFraction;
}


// The pass's rule for a single cloud (an eye within 1.05 radii cannot frame the sphere), applied
// to a sector's sphere.
constexpr double FRAMING_FACTOR = 1.05;
} // namespace

FarFieldDrawer::~FarFieldDrawer() = default;

void FarFieldDrawer::reset()
{
  this->layout.reset();
  this->farClouds_.clear();
  this->slots.clear();
  this->keyOfPoolKey.clear();
  this->farMask.clear();
  this->farCount = 0;
  this->inView.clear();
  this->cloudCount = 0;
}

void FarFieldDrawer::dropKey(std::size_t key)
{
  const auto it = this->keyOfPoolKey.find(key);
  if (it == this->keyOfPoolKey.end())
  {
    return;
  }
  const auto slot = this->slots.find(it->second);
  if (slot != this->slots.end())
  {
    slot->second.capture.reset();
    slot->second.texture = 0;
    slot->second.resolution = 0;
  }
}

const std::vector<char>& FarFieldDrawer::update(
  std::span<const FarFieldCloudView> clouds, const FarFieldSettings& s, const glm::dvec3& eyeM)
{
  validateFarFieldSettings(s);
  const bool relayoutAll = !this->layout || clouds.size() != this->cloudCount ||
    !sameSettings(s, this->settings);
  if (relayoutAll)
  {
    if (this->layout && (clouds.size() != this->cloudCount || !sameSettings(s, this->settings)))
    {
      // New clouds or settings: every sector is captured again (same slots, new members).
      for (auto& [key, slot] : this->slots)
      {
        slot.capture.reset();
      }
    }
    this->settings = s;
    this->cloudCount = clouds.size();
    this->farClouds_.clear();
    this->farClouds_.reserve(clouds.size());
    for (std::size_t i = 0; i < clouds.size(); ++i)
    {
      this->farClouds_.push_back({ clouds[i].centreWorld, clouds[i].radiusM, std::uint64_t(i), 0 });
    }
    this->layout = layoutFarField(this->farClouds_, eyeM, s);
  }
  else if (needsFarFieldReanchor(this->layout->anchorM, eyeM, s))
  {
    const FarFieldLayout previous = *this->layout;
    this->layout = layoutFarField(this->farClouds_, eyeM, s, &previous);
  }
  this->farMask.assign(clouds.size(), 0);
  this->farCount = 0;
  for (std::size_t i = 0; i < clouds.size(); ++i)
  {
    const int sector = this->layout->sectorOf[i];
    if (sector < 0)
    {
      continue;
    }
    const FarFieldSector& sec = this->layout->sectors[std::size_t(sector)];
    // A sector whose sphere cannot be framed from the eye leaves its members to the pass.
    if (glm::length(sec.centreM - eyeM) > FRAMING_FACTOR * sec.radiusM)
    {
      this->farMask[i] = 1;
      ++this->farCount;
    }
  }
  return this->farMask;
}

std::vector<SectorRequest> FarFieldDrawer::requests(std::span<const FarFieldCloudView> clouds,
  const glm::dvec3& eyeM, const glm::dvec3& upHint,
  const std::function<bool(const glm::dvec3&, double)>& visible, int viewportHeightPx,
  double fovyDeg, int minResolution, int maxResolution,
  const std::function<bool(double)>& exposureOk)
{
  std::vector<SectorRequest> out;
  this->inView.clear();
  this->lastViewportHeightPx = std::max(1, viewportHeightPx);
  this->lastFovyDeg = fovyDeg;
  if (!this->layout)
  {
    return out;
  }
  // Shading versions summed per sector (versions only grow, so a change of any member's shows).
  for (std::size_t k = 0; k < this->layout->sectors.size(); ++k)
  {
    const FarFieldSector& sec = this->layout->sectors[k];
    const double d = glm::length(sec.centreM - eyeM);
    if (!(d > FRAMING_FACTOR * sec.radiusM) || !visible(sec.centreM, sec.radiusM))
    {
      continue;
    }
    const Key key{ sec.group, sec.ring, sec.azimuth };
    auto [it, inserted] = this->slots.try_emplace(key);
    Slot& slot = it->second;
    if (inserted)
    {
      slot.poolKey = this->nextPoolKey++;
      this->keyOfPoolKey[slot.poolKey] = key;
    }
    this->inView.push_back({ k, &slot, d, frameSector(sec, this->farClouds_, eyeM, upHint) });
    const SectorDecision decision = decideSectorImpostor(slot.capture, sec, eyeM, this->settings);
    SectorState state;
    state.capturedResolution = slot.capture ? slot.resolution : 0;
    state.requiredResolution = sectorResolution(this->inView.back().framing,
      std::max(1, viewportHeightPx), fovyDeg, minResolution, maxResolution);
    state.drawableAtThisExposure = !slot.capture || exposureOk(slot.captureExposure);
    if (slot.capture)
    {
      std::uint64_t sum = 0;
      for (const std::size_t m : sec.members)
      {
        sum += clouds[m].shadingVersion;
      }
      state.shadingChanged = sum != slot.shadingSum;
    }
    if (auto request = makeSectorRequest(this->inView.size() - 1, decision, state, this->settings))
    {
      out.push_back(*request);
    }
  }
  return out;
}

int FarFieldDrawer::capture(vtkOpenGLRenderWindow* window, SplatDrawer& drawer,
  std::span<const FarFieldCloudView> clouds, std::span<const SectorRequest> requests,
  std::span<const std::size_t> served, const glm::dvec3& eyeM, double exposure, const std::function<GLuint(std::size_t, int)>& acquire, double& shadingMs,
  std::string& error)
{
  if (served.empty() || !this->layout)
  {
    return 0;
  }
  vtkOpenGLState* state = window->GetState();
  if (!this->fbo)
  {
    glGenFramebuffers(1, &this->fbo);
  }
  int captured = 0;
  std::vector<glm::vec3> centres;
  std::vector<glm::vec3> colours;
  std::vector<SplatInstance> instances;
  for (const std::size_t r : served)
  {
    const SectorRequest& request = requests[r];
    InView& view = this->inView[request.sector];
    const FarFieldSector& sec = this->layout->sectors[view.sector];
    Slot& slot = *view.slot;
    const GLuint texture = acquire(slot.poolKey, request.resolution);
    if (!texture)
    {
      slot.capture.reset();
      slot.texture = 0;
      continue; // no room in the pool: the sector is not drawn this frame
    }
    // The view from the eye framing the members (FarFieldCaptures.h's frameSector): an
    // asymmetric frustum over their tangent bounds, and the quad of the same rectangle.
    const SectorFraming& fr = view.framing;
    const SectorCaptureSize size =
      sectorCaptureSize(fr, this->lastViewportHeightPx, this->lastFovyDeg, 1, request.resolution);
    SectorQuad quad;
    quad.texU = float(size.width) / float(request.resolution);
    quad.texV = float(size.height) / float(request.resolution);
    const double tx[2] = { fr.minTanX, fr.maxTanX };
    const double ty[2] = { fr.minTanY, fr.maxTanY };
    for (int corner = 0; corner < 4; ++corner)
    {
      quad.corners[corner] =
        sec.centreM + fr.distanceM * (tx[corner & 1] * fr.right + ty[corner >> 1] * fr.up);
    }
    const glm::dmat4 viewM = glm::lookAt(eyeM, sec.centreM, fr.up);
    const glm::dmat4 proj = glm::frustum(fr.minTanX * fr.nearM, fr.maxTanX * fr.nearM,
      fr.minTanY * fr.nearM, fr.maxTanY * fr.nearM, fr.nearM, fr.farM);

    // The members' particles, colours for this eye, sorted back to front together.
    centres.clear();
    colours.clear();
    std::vector<std::size_t> firsts;
    std::uint64_t shadingSum = 0;
    for (const std::size_t m : sec.members)
    {
      const FarFieldCloudView& c = clouds[m];
      firsts.push_back(centres.size());
      const auto shadeStart = std::chrono::steady_clock::now();
      const std::vector<glm::vec3> shaded = computeEyeScattering(
        *c.particles, *c.incident, c.directionToSun, eyeM - c.originM, *c.eye);
      shadingMs += std::chrono::duration<double, std::milli>(
        std::chrono::steady_clock::now() - shadeStart).count();
      colours.insert(colours.end(), shaded.begin(), shaded.end());
      centres.insert(centres.end(), c.centresWorld->begin(), c.centresWorld->end());
      shadingSum += c.shadingVersion;
    }
    const std::vector<std::uint32_t> order = backToFrontOrder(centres, eyeM);
    instances.clear();
    instances.reserve(order.size());
    for (const std::uint32_t k : order)
    {
      const std::size_t which =
        std::size_t(std::upper_bound(firsts.begin(), firsts.end(), std::size_t(k)) - firsts.begin()) - 1;
      const FarFieldCloudView& c = clouds[sec.members[which]];
      instances.push_back(makeSplatInstance(*c.particles, k - firsts[which], colours[k], c.originM));
    }

    state->PushFramebufferBindings();
    state->vtkglBindFramebuffer(GL_FRAMEBUFFER, this->fbo);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, texture, 0);
    const GLenum drawBuffer = GL_COLOR_ATTACHMENT0;
    glDrawBuffers(1, &drawBuffer);
    bool ok = glCheckFramebufferStatus(GL_FRAMEBUFFER) == GL_FRAMEBUFFER_COMPLETE;
    if (ok)
    {
      vtkOpenGLState::ScopedglViewport viewportSaver(state);
      vtkOpenGLState::ScopedglClearColor clearSaver(state);
      vtkOpenGLState::ScopedglColorMask colorMaskSaver(state);
      vtkOpenGLState::ScopedglEnableDisable depthSaver(state, GL_DEPTH_TEST);
      vtkOpenGLState::ScopedglEnableDisable scissorSaver(state, GL_SCISSOR_TEST);
      state->vtkglViewport(0, 0, size.width, size.height);
      state->vtkglDisable(GL_SCISSOR_TEST);
      state->vtkglDisable(GL_DEPTH_TEST);
      state->vtkglColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
      state->vtkglClearColor(0.0f, 0.0f, 0.0f, 0.0f);
      state->vtkglClear(GL_COLOR_BUFFER_BIT);
      ok = drawer.draw(window, instances, {}, glm::mat4(viewM), glm::mat4(proj), float(exposure), 1.0f,
        error);
    }
    else
    {
      error = "the far-field sector framebuffer is incomplete";
    }
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, 0, 0);
    state->PopFramebufferBindings();
    if (!ok)
    {
      slot.capture.reset();
      slot.texture = 0;
      return captured;
    }
    slot.capture = captureSector(sec, this->farClouds_, eyeM);
    slot.resolution = request.resolution;
    slot.quad = quad;
    slot.texture = texture;
    slot.captureExposure = exposure;
    slot.shadingSum = shadingSum;
    ++captured;
  }
  return captured;
}

std::vector<SectorDraw> FarFieldDrawer::drawnBackToFront() const
{
  std::vector<SectorDraw> out;
  for (const InView& v : this->inView)
  {
    const Slot& slot = *v.slot;
    if (slot.capture && slot.texture)
    {
      out.push_back({ slot.texture, slot.quad, slot.captureExposure, slot.poolKey, v.distanceM });
    }
  }
  std::stable_sort(out.begin(), out.end(),
    [](const SectorDraw& a, const SectorDraw& b) { return a.distanceM > b.distanceM; });
  return out;
}

std::vector<std::size_t> FarFieldDrawer::poolKeys() const
{
  std::vector<std::size_t> out;
  for (const auto& [poolKey, key] : this->keyOfPoolKey)
  {
    out.push_back(poolKey);
  }
  return out;
}

void FarFieldDrawer::releaseGraphicsResources()
{
  if (this->fbo)
  {
    glDeleteFramebuffers(1, &this->fbo);
    this->fbo = 0;
  }
  for (auto& [key, slot] : this->slots)
  {
    slot.capture.reset();
    slot.texture = 0;
  }
}

} // namespace cloudlayer::vtk
