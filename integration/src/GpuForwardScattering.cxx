#include "cloudlayer/vtk/GpuForwardScattering.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <string>
#include <vector>

#include <vtk_glew.h>

#include <vtkOpenGLRenderWindow.h>
#include <vtkOpenGLShaderCache.h>
#include <vtkOpenGLState.h>
#include <vtkShaderProgram.h>

#include "cloudlayer/Errors.h"
#include "cloudlayer/ForwardScatteringPlan.h"

namespace cloudlayer::vtk
{

namespace
{
// One quad per particle, its corners from gl_VertexID (a 4-vertex triangle strip); no vertex
// attributes. `rect` is the footprint's pixel rectangle in normalised device coordinates.
const char* VERTEX_SHADER = R"(//VTK::System::Dec
uniform vec4 rect; // x0, y0, x1, y1 in NDC
void main()
{
  float x = (gl_VertexID & 1) != 0 ? rect.z : rect.x;
  float y = (gl_VertexID & 2) != 0 ? rect.w : rect.y;
  gl_Position = vec4(x, y, 0.0, 1.0);
}
)";

// The write of ForwardScatteringPlan.h, per pixel. mode 0: a sub-pixel particle (its one
// pixel, constant terms); 1: bounded, alpha = columnOpacity(tau G); 2: paper, alpha = opacity G.
// G is evaluated separably at the pixel centre, as footprintWeights does on the CPU.
const char* FRAGMENT_SHADER = R"(//VTK::System::Dec
//VTK::Output::Dec
uniform int mode;
uniform vec2 centre;        // raster pixels, pixel centres at integer + 0.5
uniform float invTwoSigma2; // pixel^2 / (2 sigma^2)
uniform vec3 source;
uniform float tau;
uniform float opacity;      // sub-pixel: alpha; paper: 1 - exp(-tau)
uniform float limit;        // paper mode: the largest source term
float columnOpacity(float x)
{
  return x < 1e-2 ? x * (1.0 - x * (0.5 - x * (1.0 / 6.0))) : 1.0 - exp(-x);
}
void main()
{
  if (mode == 0)
  {
    gl_FragData[0] = vec4(source, opacity);
    return;
  }
  vec2 d = gl_FragCoord.xy - centre;
  float g = exp(-d.y * d.y * invTwoSigma2) * exp(-d.x * d.x * invTwoSigma2);
  if (mode == 1)
  {
    float a = columnOpacity(tau * g);
    gl_FragData[0] = vec4(source * a, a);
  }
  else
  {
    gl_FragData[0] = vec4(min(source * g, vec3(limit)), opacity * g);
  }
}
)";

std::string hex(unsigned value)
{
  char text[16];
  std::snprintf(text, sizeof text, "0x%x", value);
  return text;
}

void drainGLErrors()
{
  for (int i = 0; i < 64 && glGetError() != GL_NO_ERROR; ++i)
  {
  }
}

void checkGL(const char* what)
{
  const GLenum error = glGetError();
  if (error != GL_NO_ERROR)
  {
    drainGLErrors();
    throw RuntimeFailure(std::string("GPU forward scattering: GL error ") + hex(error) + " " + what);
  }
}

// GL state that vtkOpenGLState does not track, saved here and put back on every exit.
class SavedRawState
{
public:
  SavedRawState()
  {
    glGetIntegerv(GL_VERTEX_ARRAY_BINDING, &mVertexArray);
    glGetIntegerv(GL_PIXEL_PACK_BUFFER_BINDING, &mPackBuffer);
    glGetIntegerv(GL_PACK_ROW_LENGTH, &mPackRowLength);
    glGetIntegerv(GL_PACK_SKIP_ROWS, &mPackSkipRows);
    glGetIntegerv(GL_PACK_SKIP_PIXELS, &mPackSkipPixels);
    glGetIntegerv(GL_TEXTURE_BINDING_2D, &mTexture2D);
  }
  ~SavedRawState()
  {
    glBindVertexArray(GLuint(mVertexArray));
    glBindBuffer(GL_PIXEL_PACK_BUFFER, GLuint(mPackBuffer));
    glPixelStorei(GL_PACK_ROW_LENGTH, mPackRowLength);
    glPixelStorei(GL_PACK_SKIP_ROWS, mPackSkipRows);
    glPixelStorei(GL_PACK_SKIP_PIXELS, mPackSkipPixels);
    glBindTexture(GL_TEXTURE_2D, GLuint(mTexture2D));
  }
  SavedRawState(const SavedRawState&) = delete;
  SavedRawState& operator=(const SavedRawState&) = delete;

private:
  GLint mVertexArray = 0;
  GLint mPackBuffer = 0;
  GLint mPackRowLength = 0;
  GLint mPackSkipRows = 0;
  GLint mPackSkipPixels = 0;
  GLint mTexture2D = 0;
};

// State that vtkOpenGLState tracks but has no Scoped class for: set and restored through it, so
// that its cache and GL agree.
class SavedTrackedState
{
public:
  explicit SavedTrackedState(vtkOpenGLState* state)
    : mState(state)
  {
    state->vtkglGetIntegerv(GL_BLEND_EQUATION_RGB, &mBlendEquationRgb);
    state->vtkglGetIntegerv(GL_BLEND_EQUATION_ALPHA, &mBlendEquationAlpha);
    state->vtkglGetIntegerv(GL_PACK_ALIGNMENT, &mPackAlignment);
  }
  ~SavedTrackedState()
  {
    mState->vtkglBlendEquationSeparate(GLenum(mBlendEquationRgb), GLenum(mBlendEquationAlpha));
    mState->vtkglPixelStorei(GL_PACK_ALIGNMENT, mPackAlignment);
  }
  SavedTrackedState(const SavedTrackedState&) = delete;
  SavedTrackedState& operator=(const SavedTrackedState&) = delete;

private:
  vtkOpenGLState* mState;
  GLint mBlendEquationRgb = GL_FUNC_ADD;
  GLint mBlendEquationAlpha = GL_FUNC_ADD;
  GLint mPackAlignment = 4;
};

// The light raster's GL objects, deleted on every exit (after the framebuffer bindings are
// popped).
struct LightTarget
{
  GLuint texture = 0;
  GLuint framebuffer = 0;
  GLuint vertexArray = 0;
  LightTarget() = default;
  LightTarget(const LightTarget&) = delete;
  LightTarget& operator=(const LightTarget&) = delete;
  ~LightTarget()
  {
    if (vertexArray != 0)
    {
      glDeleteVertexArrays(1, &vertexArray);
    }
    if (framebuffer != 0)
    {
      glDeleteFramebuffers(1, &framebuffer);
    }
    if (texture != 0)
    {
      glDeleteTextures(1, &texture);
    }
  }
};

// The shader program the cache had bound, bound again on exit (or none when there was none), so
// that VTK's cache and GL agree.
class SavedProgram
{
public:
  explicit SavedProgram(vtkOpenGLShaderCache* cache)
    : mCache(cache)
    , mProgram(cache->GetLastShaderBound())
  {
  }
  ~SavedProgram()
  {
    if (mProgram)
    {
      mCache->ReadyShaderProgram(mProgram);
    }
    else
    {
      mCache->ReleaseCurrentShader();
    }
  }
  SavedProgram(const SavedProgram&) = delete;
  SavedProgram& operator=(const SavedProgram&) = delete;

private:
  vtkOpenGLShaderCache* mCache;
  vtkShaderProgram* mProgram;
};

double msSince(std::chrono::steady_clock::time_point start)
{
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}
} // namespace

const char* lightRasterFormatName(LightRasterFormat format)
{
  return format == LightRasterFormat::Rgba8 ? "u8" : "f32";
}

ForwardScatteringResult computeForwardScatteringGpu(vtkRenderWindow* window,
  const Particles& particles, const glm::dvec3& directionToSun,
  const ForwardScatteringSettings& settings, LightRasterFormat format,
  GpuForwardScatteringStats* stats)
{
  const auto start = std::chrono::steady_clock::now();
  GpuForwardScatteringStats localStats;
  GpuForwardScatteringStats& st = stats ? *stats : localStats;
  st = {};

  // Every decision is the core's; what follows only carries them out in GL.
  ForwardScatteringPlan plan = planForwardScattering(particles, directionToSun, settings);
  ForwardScatteringResult& result = plan.result;

  auto* gl = vtkOpenGLRenderWindow::SafeDownCast(window);
  if (!gl)
  {
    throw RuntimeFailure("GPU forward scattering: expected an OpenGL render window, found " +
      std::string(window ? window->GetClassName() : "none"));
  }
  // The raster holds the sunlight over its brightest component (white for white sunlight).
  const float scale = std::max({ plan.clear.x, plan.clear.y, plan.clear.z });
  if (particles.empty() || !(scale > 0.0f))
  {
    st.totalMs = msSince(start);
    return std::move(plan.result); // nothing to read, or no light (I_k = sunlight = 0)
  }
  const glm::vec3 clear = plan.clear / scale;
  const glm::vec3 ceiling = plan.ceiling / scale;

  gl->MakeCurrent();
  vtkOpenGLState* state = gl->GetState();
  vtkOpenGLShaderCache* cache = gl->GetShaderCache();
  if (!state || !cache)
  {
    throw RuntimeFailure("GPU forward scattering: the window's GL is not initialised");
  }
  drainGLErrors();

  // The state this call changes, restored by these scopes (in reverse order) on every exit.
  vtkOpenGLState::ScopedglViewport savedViewport(state);
  vtkOpenGLState::ScopedglBlendFuncSeparate savedBlendFunc(state);
  vtkOpenGLState::ScopedglColorMask savedColorMask(state);
  vtkOpenGLState::ScopedglClearColor savedClearColor(state);
  vtkOpenGLState::ScopedglDepthMask savedDepthMask(state);
  vtkOpenGLState::ScopedglEnableDisable savedBlend(state, GL_BLEND);
  vtkOpenGLState::ScopedglEnableDisable savedDepthTest(state, GL_DEPTH_TEST);
  vtkOpenGLState::ScopedglEnableDisable savedScissorTest(state, GL_SCISSOR_TEST);
  vtkOpenGLState::ScopedglEnableDisable savedCullFace(state, GL_CULL_FACE);
  SavedTrackedState savedTracked(state);
  SavedRawState savedRaw;
  SavedProgram savedProgram(cache);
  LightTarget target;
  state->PushFramebufferBindings();
  struct PopBindings
  {
    vtkOpenGLState* state;
    ~PopBindings() { state->PopFramebufferBindings(); }
  } popBindings{ state };

  // The light raster: raster x raster, RGBA8 or RGBA32F, nearest, no mipmaps.
  const int n = result.rasterSize;
  const bool u8 = format == LightRasterFormat::Rgba8;
  glGenTextures(1, &target.texture);
  glBindTexture(GL_TEXTURE_2D, target.texture);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, 0);
  glTexImage2D(GL_TEXTURE_2D, 0, u8 ? GL_RGBA8 : GL_RGBA32F, n, n, 0, GL_RGBA,
    u8 ? GL_UNSIGNED_BYTE : GL_FLOAT, nullptr);
  {
    // The format asked for, not a substitute: an 8-bit target must quantise to 8 bits.
    GLint redBits = 0;
    glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_RED_SIZE, &redBits);
    if (redBits != (u8 ? 8 : 32))
    {
      throw RuntimeFailure(std::string("GPU forward scattering: the ") +
        lightRasterFormatName(format) + " light raster has " + std::to_string(redBits) +
        " bits a channel");
    }
  }
  glGenFramebuffers(1, &target.framebuffer);
  state->vtkglBindFramebuffer(GL_FRAMEBUFFER, target.framebuffer);
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, target.texture, 0);
  state->vtkglDrawBuffer(GL_COLOR_ATTACHMENT0);
  state->vtkglReadBuffer(GL_COLOR_ATTACHMENT0);
  if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
  {
    throw RuntimeFailure(std::string("GPU forward scattering: a ") + lightRasterFormatName(format) +
      " light raster of " + std::to_string(n) + "^2 is not renderable here");
  }
  checkGL("setting up the light raster");

  state->vtkglViewport(0, 0, n, n);
  state->vtkglColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  state->vtkglDepthMask(GL_FALSE);
  state->vtkglDisable(GL_DEPTH_TEST);
  state->vtkglDisable(GL_SCISSOR_TEST);
  state->vtkglDisable(GL_CULL_FACE);
  state->vtkglClearColor(clear.x, clear.y, clear.z, 0.0f);
  state->vtkglClear(GL_COLOR_BUFFER_BIT);
  // The recurrence: dst = src * 1 + dst * (1 - src_alpha).
  state->vtkglEnable(GL_BLEND);
  state->vtkglBlendFuncSeparate(GL_ONE, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  state->vtkglBlendEquationSeparate(GL_FUNC_ADD, GL_FUNC_ADD);
  state->vtkglPixelStorei(GL_PACK_ALIGNMENT, 4);
  glBindBuffer(GL_PIXEL_PACK_BUFFER, 0);
  glPixelStorei(GL_PACK_ROW_LENGTH, 0);
  glPixelStorei(GL_PACK_SKIP_ROWS, 0);
  glPixelStorei(GL_PACK_SKIP_PIXELS, 0);

  vtkShaderProgram* program = cache->ReadyShaderProgram(VERTEX_SHADER, FRAGMENT_SHADER, "");
  if (!program)
  {
    throw RuntimeFailure("GPU forward scattering: the shading shader did not compile");
  }
  const GLuint handle = GLuint(program->GetHandle());
  const GLint uRect = glGetUniformLocation(handle, "rect");
  const GLint uMode = glGetUniformLocation(handle, "mode");
  const GLint uCentre = glGetUniformLocation(handle, "centre");
  const GLint uInvTwoSigma2 = glGetUniformLocation(handle, "invTwoSigma2");
  const GLint uSource = glGetUniformLocation(handle, "source");
  const GLint uTau = glGetUniformLocation(handle, "tau");
  const GLint uOpacity = glGetUniformLocation(handle, "opacity");
  const GLint uLimit = glGetUniformLocation(handle, "limit");
  glUniform1f(uLimit, PAPER_MODE_LIMIT / scale);
  glGenVertexArrays(1, &target.vertexArray);
  glBindVertexArray(target.vertexArray);
  checkGL("preparing the shader");

  std::vector<float> weights;
  std::vector<float> scratch;
  std::vector<float> pixelsF;
  std::vector<std::uint8_t> pixels8;
  const float toNdc = 2.0f / float(n);
  const int paperMode = plan.paper ? 2 : 1;
  for (std::uint32_t k : result.order)
  {
    const LightFootprint& f = plan.footprints[k];
    const double weightSum = footprintWeights(f, weights, scratch);
    const bool subPixel = isSubPixel(weightSum);

    // Read back: the footprint's pixels (the one under the centre for a sub-pixel particle).
    const int rx = subPixel ? f.cx : f.x0;
    const int ry = subPixel ? f.cy : f.y0;
    const int rw = subPixel ? 1 : f.width();
    const int rh = subPixel ? 1 : f.height();
    const std::size_t values = std::size_t(rw) * std::size_t(rh) * 4;
    const auto readStart = std::chrono::steady_clock::now();
    if (u8)
    {
      pixels8.resize(values);
      glReadPixels(rx, ry, rw, rh, GL_RGBA, GL_UNSIGNED_BYTE, pixels8.data());
    }
    else
    {
      pixelsF.resize(values);
      glReadPixels(rx, ry, rw, rh, GL_RGBA, GL_FLOAT, pixelsF.data());
    }
    st.readbackMs += msSince(readStart);
    ++st.readbacks;
    st.pixelsRead += std::int64_t(rw) * rh;
    auto pixel = [&](std::size_t i) {
      return u8 ? glm::vec3(pixels8[4 * i], pixels8[4 * i + 1], pixels8[4 * i + 2]) / 255.0f
                : glm::vec3(pixelsF[4 * i], pixelsF[4 * i + 1], pixelsF[4 * i + 2]);
    };

    // The weighted mean, summed in the CPU path's order and precision.
    glm::dvec3 sum(0.0);
    if (!subPixel)
    {
      for (std::size_t i = 0; i < weights.size(); ++i)
      {
        sum += double(weights[i]) * glm::dvec3(pixel(i));
      }
    }
    const glm::vec3 incident =
      incidentLight(sum, weightSum, subPixel ? pixel(0) : glm::vec3(0.0f), subPixel, ceiling);
    result.incident[k] = incident * scale;

    // Write: the particle's quad over its footprint's pixels.
    const ForwardSplatTerms t = forwardSplatTerms(plan, particles, k, incident, subPixel);
    const float rect[4] = { float(rx) * toNdc - 1.0f, float(ry) * toNdc - 1.0f,
      float(rx + rw) * toNdc - 1.0f, float(ry + rh) * toNdc - 1.0f };
    glUniform4fv(uRect, 1, rect);
    glUniform1i(uMode, subPixel ? 0 : paperMode);
    glUniform3f(uSource, t.source.x, t.source.y, t.source.z);
    if (subPixel)
    {
      glUniform1f(uOpacity, t.alpha);
    }
    else
    {
      glUniform2f(uCentre, float(f.x), float(f.y));
      glUniform1f(uInvTwoSigma2, f.invTwoSigma2);
      glUniform1f(uTau, t.tau);
      glUniform1f(uOpacity, t.paperOpacity);
    }
    glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
  }
  checkGL("shading the particles");
  st.totalMs = msSince(start);
  return std::move(plan.result);
}

} // namespace cloudlayer::vtk
