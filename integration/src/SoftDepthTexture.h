#pragma once
// Internal to cloudlayer_vtk: soft depth (cloudlayer/SoftDepth.h) in the cloud shaders. The
// opaque scene's depth copied into a texture before the clouds are drawn (the depth attachment
// itself is bound for the depth test and cannot be sampled at the same time), and the uniforms
// with which the splat and impostor fragment shaders evaluate SoftDepth.h (1) per fragment:
//   sceneDepth (sampler2D), softDepthTexel (vec4: texel = gl_FragCoord.xy * zw + xy),
//   softDepthRange (vec3: near, far, 1 / fade distance).
// Both shaders take the soft depth's functions (glsl/vtkCloudSoftDepth.glsl) from withSoftDepth,
// which compiles them in only when on (CLOUD_SOFT_DEPTH defined): off, softDepthWeight() is 1
// and the program the plain one (a branch on a uniform cost llvmpipe ~2x on splat fill).
#include <string>

#include <vtk_glew.h>

class vtkOpenGLState;
class vtkShaderProgram;

namespace cloudlayer::vtk
{

struct SoftDepthUniforms
{
  bool on = false;
  int unit = 0;                         ///< texture unit the depth texture is bound to
  float texelScale[2] = { 1.0f, 1.0f }; ///< gl_FragCoord.xy to depth texels
  float texelOffset[2] = { 0.0f, 0.0f };
  float nearM = 1.0f; ///< the clipping range the depth was written with
  float farM = 2.0f;
  float fadeDistanceM = 0.0f; ///< D of SoftDepth.h (1), > 0 when on

  /// Sets the soft-depth uniforms of `program` (a withSoftDepth program); nothing when off.
  void apply(vtkShaderProgram* program) const;
};

/// `fragmentShader` with its //CLOUD::SoftDepth::Dec line replaced by the soft depth's functions
/// (vtkCloudSoftDepth.glsl), CLOUD_SOFT_DEPTH defined before them when `on`. Throws
/// cloudlayer::RuntimeFailure when the shader has no such line.
std::string withSoftDepth(const char* fragmentShader, bool on);

class SoftDepthTexture
{
public:
  SoftDepthTexture() = default;
  ~SoftDepthTexture() = default; // release() needs the context: ReleaseGraphicsResources
  SoftDepthTexture(const SoftDepthTexture&) = delete;
  SoftDepthTexture& operator=(const SoftDepthTexture&) = delete;

  /// Copies the depth of the viewport (x, y, w, h) of the bound draw framebuffer into the
  /// texture (w x h, nearest; reallocated when the size or the depth format changes). Leaves
  /// the framebuffer bindings as found. False with `error` when the framebuffer has no depth or
  /// the copy fails.
  bool capture(vtkOpenGLState* state, int x, int y, int w, int h, std::string& error);
  GLuint texture() const { return mTexture; }
  void release();

private:
  GLuint mFbo = 0;
  GLuint mTexture = 0;
  int mW = 0;
  int mH = 0;
  GLenum mFormat = GL_NONE;
};

} // namespace cloudlayer::vtk
