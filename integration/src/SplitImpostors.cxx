#include "SplitImpostors.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include <vtkOpenGLRenderWindow.h>
#include <vtkOpenGLState.h>

#include "cloudlayer/CloudSplit.h"
#include "cloudlayer/SplatInstances.h"
#include "cloudlayer/SplatOrder.h"

#include "SplatDrawer.h"

namespace cloudlayer::vtk
{

namespace
{
bool finiteVec(const glm::dvec3& v)
{
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

GLuint newTexture(int resolution)
{
  GLuint texture = 0;
  glGenTextures(1, &texture);
  glBindTexture(GL_TEXTURE_2D, texture);
  glTexImage2D(
    GL_TEXTURE_2D, 0, GL_RGBA8, resolution, resolution, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  return texture;
}
} // namespace

bool SplitImpostors::update(vtkOpenGLRenderWindow* window,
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
  std::string& error)
{
  this->deletePending();
  auto it = this->pairs.find(cloud);
  const std::optional<SplitImpostorCapture> previous =
    it != this->pairs.end() ? std::optional(it->second.capture) : std::nullopt;
  const SplitImpostorDecision decision = decideSplitImpostor(
    previous, eye, resolution, view.shadingVersion, toleranceDeg, object, splitToleranceM);
  if (it == this->pairs.end())
  {
    it = this->pairs.emplace(cloud, Pair{}).first;
  }
  Pair& pair = it->second;
  pair.used = true;
  if (!decision.regenerate)
  {
    return true;
  }
  if (this->capture(window,
        drawer,
        pair,
        view,
        object,
        eye,
        upHint,
        resolution,
        exposure,
        counters,
        shadingMs,
        error))
  {
    return true;
  }
  this->pendingDelete.push_back(pair.farTexture);
  this->pendingDelete.push_back(pair.nearTexture);
  this->pairs.erase(it);
  this->deletePending();
  return false;
}

bool SplitImpostors::capture(vtkOpenGLRenderWindow* window,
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
  std::string& error)
{
  const SplitPlane plane = splitPlaneFor(eye, view.centreWorld, object);
  const glm::dvec3 f = plane.axis;
  const double d = glm::length(view.centreWorld - eye);
  glm::dvec3 hint = upHint;
  if (!finiteVec(hint) || glm::length(glm::cross(f, hint)) < 1.0e-3 * glm::length(hint))
  {
    hint = std::abs(f.z) < 0.9 ? glm::dvec3(0, 0, 1) : glm::dvec3(0, 1, 0);
  }
  // The whole cloud's frustum (vtkCloudLayerPass's capture): tangent to its bounding sphere.
  const glm::dvec3 right = glm::normalize(glm::cross(f, hint));
  const glm::dvec3 up = glm::cross(right, f);
  const double sinHalf = std::min(view.radiusM / d, 0.999);
  const double tanHalf = sinHalf / std::sqrt(1.0 - sinHalf * sinHalf);
  const double nearM = std::max(d - view.radiusM, 1.0e-3 * d);
  const double farM = d + view.radiusM;
  const glm::dmat4 viewMatrix = glm::lookAt(eye, view.centreWorld, up);
  const glm::dmat4 proj =
    glm::frustum(-tanHalf * nearM, tanHalf * nearM, -tanHalf * nearM, tanHalf * nearM, nearM, farM);

  const auto shadeStart = std::chrono::steady_clock::now();
  const std::vector<glm::vec3> colours = computeEyeScattering(
    view.particles, view.incident, view.directionToSun, eye - view.originM, view.eye);
  shadingMs +=
    std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - shadeStart)
      .count();
  const CloudSplitParts parts =
    splitCloudParticles(view.particles, eye - view.originM, f, plane.depthM);

  if (pair.resolution != resolution || !pair.farTexture || !pair.nearTexture)
  {
    this->pendingDelete.push_back(pair.farTexture);
    this->pendingDelete.push_back(pair.nearTexture);
    this->deletePending();
    pair.farTexture = newTexture(resolution);
    pair.nearTexture = newTexture(resolution);
    pair.resolution = resolution;
  }
  if (!this->fbo)
  {
    glGenFramebuffers(1, &this->fbo);
  }
  vtkOpenGLState* state = window->GetState();
  std::vector<glm::vec3> centres;
  std::vector<SplatInstance> instances;
  bool ok = true;
  for (int p = 0; p < 2 && ok; ++p)
  {
    const std::vector<std::uint32_t>& part = p == 0 ? parts.far : parts.near;
    centres.clear();
    for (const std::uint32_t k : part)
    {
      centres.push_back(view.centresWorld[k]);
    }
    std::vector<std::uint32_t> order = backToFrontOrder(centres, eye);
    for (std::uint32_t& k : order)
    {
      k = part[k];
    }
    ++counters.sorts;
    instances.clear();
    appendSplatInstances(view.particles, colours, order, view.originM, instances);
    const GLuint texture = p == 0 ? pair.farTexture : pair.nearTexture;
    state->PushFramebufferBindings();
    state->vtkglBindFramebuffer(GL_FRAMEBUFFER, this->fbo);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, texture, 0);
    const GLenum drawBuffer = GL_COLOR_ATTACHMENT0;
    glDrawBuffers(1, &drawBuffer);
    ok = glCheckFramebufferStatus(GL_FRAMEBUFFER) == GL_FRAMEBUFFER_COMPLETE;
    if (ok)
    {
      vtkOpenGLState::ScopedglViewport viewportSaver(state);
      vtkOpenGLState::ScopedglClearColor clearSaver(state);
      vtkOpenGLState::ScopedglColorMask colorMaskSaver(state);
      state->vtkglViewport(0, 0, resolution, resolution);
      state->vtkglDisable(GL_SCISSOR_TEST);
      state->vtkglDisable(GL_DEPTH_TEST);
      state->vtkglColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
      state->vtkglClearColor(0.0f, 0.0f, 0.0f, 0.0f);
      state->vtkglClear(GL_COLOR_BUFFER_BIT);
      ok = drawer.draw(window,
        instances,
        {},
        glm::mat4(viewMatrix),
        glm::mat4(proj),
        float(exposure),
        1.0f,
        error);
    }
    else
    {
      error = "the split impostor framebuffer is incomplete";
    }
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, 0, 0);
    state->PopFramebufferBindings();
    if (ok)
    {
      ++counters.impostors_regenerated;
    }
  }
  if (!ok)
  {
    return false;
  }
  pair.capture.capture =
    makeImpostorCapture(eye, view.centreWorld, view.radiusM, resolution, view.shadingVersion);
  pair.capture.axis = f;
  pair.capture.splitDepthM = plane.depthM;
  pair.right = right;
  pair.up = up;
  pair.tanHalf = tanHalf;
  return true;
}

std::optional<SplitQuadPair> SplitImpostors::quads(std::size_t cloud,
  const OrientedBox& object,
  const glm::dvec3& eye,
  double minAheadM) const
{
  const auto it = this->pairs.find(cloud);
  if (it == this->pairs.end() || !it->second.farTexture)
  {
    return std::nullopt;
  }
  const Pair& pair = it->second;
  const SplitQuadDistances t = splitQuadDistances(pair.capture, object, eye, minAheadM);
  SplitQuadPair out;
  out.farTexture = pair.farTexture;
  out.nearTexture = pair.nearTexture;
  const auto corners = [&](double distance, glm::dvec3(&c)[4])
  {
    const glm::dvec3 centre = pair.capture.capture.eye + pair.capture.axis * distance;
    const glm::dvec3 r = pair.right * (distance * pair.tanHalf);
    const glm::dvec3 u = pair.up * (distance * pair.tanHalf);
    c[0] = centre - r - u;
    c[1] = centre + r - u;
    c[2] = centre - r + u;
    c[3] = centre + r + u;
  };
  corners(t.farM, out.farCorners);
  corners(t.nearM, out.nearCorners);
  return out;
}

bool SplitImpostors::has(std::size_t cloud) const
{
  const auto it = this->pairs.find(cloud);
  return it != this->pairs.end() && it->second.farTexture && it->second.nearTexture;
}

void SplitImpostors::endFrame()
{
  for (auto it = this->pairs.begin(); it != this->pairs.end();)
  {
    if (!it->second.used)
    {
      this->pendingDelete.push_back(it->second.farTexture);
      this->pendingDelete.push_back(it->second.nearTexture);
      it = this->pairs.erase(it);
    }
    else
    {
      it->second.used = false;
      ++it;
    }
  }
  this->deletePending();
}

void SplitImpostors::forget()
{
  for (const auto& [cloud, pair] : this->pairs)
  {
    this->pendingDelete.push_back(pair.farTexture);
    this->pendingDelete.push_back(pair.nearTexture);
  }
  this->pairs.clear();
}

void SplitImpostors::releaseGraphicsResources()
{
  this->forget();
  this->deletePending();
  if (this->fbo)
  {
    glDeleteFramebuffers(1, &this->fbo);
    this->fbo = 0;
  }
}

void SplitImpostors::deletePending()
{
  for (const GLuint t : this->pendingDelete)
  {
    if (t)
    {
      glDeleteTextures(1, &t);
    }
  }
  this->pendingDelete.clear();
}

std::uint64_t SplitImpostors::bytes() const
{
  std::uint64_t total = 0;
  for (const auto& [cloud, pair] : this->pairs)
  {
    if (pair.farTexture)
    {
      total += 2ull * 4ull * std::uint64_t(pair.resolution) * std::uint64_t(pair.resolution);
    }
  }
  return total;
}

std::size_t SplitImpostors::textures() const
{
  std::size_t n = 0;
  for (const auto& [cloud, pair] : this->pairs)
  {
    n += (pair.farTexture ? 1 : 0) + (pair.nearTexture ? 1 : 0);
  }
  return n;
}

} // namespace cloudlayer::vtk
