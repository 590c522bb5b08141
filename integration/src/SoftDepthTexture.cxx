#include "SoftDepthTexture.h"

#include <vtkOpenGLState.h>
#include <vtkShaderProgram.h>

#include "cloudlayer/Errors.h"

#include "CloudSoftDepth.h" // generated from integration/glsl/

namespace cloudlayer::vtk
{

void SoftDepthUniforms::apply(vtkShaderProgram* program) const
{
  if (!this->on)
  {
    return;
  }
  program->SetUniformi("sceneDepth", this->unit);
  const float texel[4] = { this->texelOffset[0], this->texelOffset[1], this->texelScale[0],
    this->texelScale[1] };
  program->SetUniform4f("softDepthTexel", texel);
  const float range[3] = { this->nearM, this->farM, 1.0f / this->fadeDistanceM };
  program->SetUniform3f("softDepthRange", range);
}

std::string withSoftDepth(const char* fragmentShader, bool on)
{
  std::string fs = fragmentShader;
  const std::string marker = "//CLOUD::SoftDepth::Dec";
  const std::size_t at = fs.find(marker);
  if (at == std::string::npos)
  {
    throw cloudlayer::RuntimeFailure("withSoftDepth: the fragment shader has no " + marker);
  }
  const std::size_t end = fs.find('\n', at);
  fs.replace(at, (end == std::string::npos ? fs.size() : end) - at,
    std::string(on ? "#define CLOUD_SOFT_DEPTH\n" : "") + CLOUD_SOFT_DEPTH_GLSL);
  return fs;
}

namespace
{
// The internal format of the draw framebuffer's depth (a blit between depth buffers needs the
// same format on both sides), GL_NONE when it has none.
GLenum drawDepthFormat(bool& hasStencil)
{
  GLint source = 0;
  glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &source);
  const GLenum attachment = source ? GL_DEPTH_ATTACHMENT : GL_DEPTH;
  GLint objectType = GL_NONE;
  glGetFramebufferAttachmentParameteriv(
    GL_DRAW_FRAMEBUFFER, attachment, GL_FRAMEBUFFER_ATTACHMENT_OBJECT_TYPE, &objectType);
  hasStencil = false;
  if (objectType == GL_NONE)
  {
    return GL_NONE;
  }
  GLint depthBits = 0, stencilBits = 0, componentType = 0;
  glGetFramebufferAttachmentParameteriv(
    GL_DRAW_FRAMEBUFFER, attachment, GL_FRAMEBUFFER_ATTACHMENT_DEPTH_SIZE, &depthBits);
  glGetFramebufferAttachmentParameteriv(
    GL_DRAW_FRAMEBUFFER, attachment, GL_FRAMEBUFFER_ATTACHMENT_STENCIL_SIZE, &stencilBits);
  glGetFramebufferAttachmentParameteriv(
    GL_DRAW_FRAMEBUFFER, attachment, GL_FRAMEBUFFER_ATTACHMENT_COMPONENT_TYPE, &componentType);
  const bool isFloat = componentType == GL_FLOAT;
  hasStencil = stencilBits > 0;
  if (hasStencil)
  {
    return isFloat ? GL_DEPTH32F_STENCIL8 : GL_DEPTH24_STENCIL8;
  }
  if (isFloat)
  {
    return GL_DEPTH_COMPONENT32F;
  }
  return depthBits >= 32 ? GL_DEPTH_COMPONENT32
    : depthBits >= 24    ? GL_DEPTH_COMPONENT24
                         : GL_DEPTH_COMPONENT16;
}
} // namespace

bool SoftDepthTexture::capture(vtkOpenGLState* state, int x, int y, int w, int h, std::string& error)
{
  bool hasStencil = false;
  const GLenum format = drawDepthFormat(hasStencil);
  if (format == GL_NONE)
  {
    error = "soft depth: the framebuffer has no depth buffer";
    return false;
  }
  GLint source = 0;
  glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &source);
  GLint savedTexture = 0;
  glGetIntegerv(GL_TEXTURE_BINDING_2D, &savedTexture);
  if (!mTexture || mW != w || mH != h || mFormat != format)
  {
    if (mTexture)
    {
      glDeleteTextures(1, &mTexture);
    }
    glGenTextures(1, &mTexture);
    glBindTexture(GL_TEXTURE_2D, mTexture);
    const bool isFloat = format == GL_DEPTH32F_STENCIL8 || format == GL_DEPTH_COMPONENT32F;
    const GLenum pixelFormat = hasStencil ? GL_DEPTH_STENCIL : GL_DEPTH_COMPONENT;
    const GLenum type = hasStencil
      ? (isFloat ? GL_FLOAT_32_UNSIGNED_INT_24_8_REV : GL_UNSIGNED_INT_24_8)
      : (isFloat ? GL_FLOAT : GL_UNSIGNED_INT);
    glTexImage2D(GL_TEXTURE_2D, 0, GLint(format), w, h, 0, pixelFormat, type, nullptr);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_MODE, GL_NONE);
    glBindTexture(GL_TEXTURE_2D, GLuint(savedTexture));
    mW = w;
    mH = h;
    mFormat = format;
  }
  if (!mFbo)
  {
    glGenFramebuffers(1, &mFbo);
  }
  state->PushFramebufferBindings();
  state->vtkglBindFramebuffer(GL_DRAW_FRAMEBUFFER, mFbo);
  glFramebufferTexture2D(GL_DRAW_FRAMEBUFFER,
    hasStencil ? GL_DEPTH_STENCIL_ATTACHMENT : GL_DEPTH_ATTACHMENT, GL_TEXTURE_2D, mTexture, 0);
  glDrawBuffer(GL_NONE);
  bool ok = glCheckFramebufferStatus(GL_DRAW_FRAMEBUFFER) == GL_FRAMEBUFFER_COMPLETE;
  if (ok)
  {
    state->vtkglBindFramebuffer(GL_READ_FRAMEBUFFER, GLuint(source));
    vtkOpenGLState::ScopedglEnableDisable scissorSaver(state, GL_SCISSOR_TEST);
    state->vtkglDisable(GL_SCISSOR_TEST);
    glBlitFramebuffer(x, y, x + w, y + h, 0, 0, w, h, GL_DEPTH_BUFFER_BIT, GL_NEAREST);
    ok = glGetError() == GL_NO_ERROR;
    if (!ok)
    {
      error = "soft depth: the depth copy failed";
    }
  }
  else
  {
    error = "soft depth: the depth texture's framebuffer is incomplete";
  }
  state->PopFramebufferBindings();
  return ok;
}

void SoftDepthTexture::release()
{
  if (mFbo)
  {
    glDeleteFramebuffers(1, &mFbo);
  }
  if (mTexture)
  {
    glDeleteTextures(1, &mTexture);
  }
  mFbo = mTexture = 0;
  mW = mH = 0;
  mFormat = GL_NONE;
}

} // namespace cloudlayer::vtk
