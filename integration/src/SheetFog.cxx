#include "SheetFog.h"

#include <glm/gtc/type_ptr.hpp>

#include <vtkOpenGLQuadHelper.h>
#include <vtkOpenGLRenderWindow.h>
#include <vtkOpenGLShaderCache.h>
#include <vtkOpenGLState.h>
#include <vtkOpenGLVertexArrayObject.h>
#include <vtkShaderProgram.h>

#include "CloudSheetFogFS.h" // generated from integration/glsl/
#include "PassState.h"

namespace cloudlayer::vtk
{

namespace
{
// The internal format, format and type of a depth texture that a depth blit from the bound draw
// framebuffer accepts (the formats must match), or GL_NONE when it has no depth.
struct DepthFormat
{
  GLenum internal = GL_NONE;
  GLenum format = GL_NONE;
  GLenum type = GL_NONE;
  bool stencil = false;
};

DepthFormat drawFramebufferDepthFormat()
{
  GLint source = 0;
  glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &source);
  const GLenum attachment = source ? GL_DEPTH_ATTACHMENT : GL_DEPTH;
  GLint objectType = GL_NONE, depthBits = 0, stencilBits = 0, componentType = 0;
  glGetFramebufferAttachmentParameteriv(
    GL_DRAW_FRAMEBUFFER, attachment, GL_FRAMEBUFFER_ATTACHMENT_OBJECT_TYPE, &objectType);
  DepthFormat f;
  if (objectType == GL_NONE)
  {
    return f;
  }
  glGetFramebufferAttachmentParameteriv(
    GL_DRAW_FRAMEBUFFER, attachment, GL_FRAMEBUFFER_ATTACHMENT_DEPTH_SIZE, &depthBits);
  glGetFramebufferAttachmentParameteriv(
    GL_DRAW_FRAMEBUFFER, attachment, GL_FRAMEBUFFER_ATTACHMENT_STENCIL_SIZE, &stencilBits);
  glGetFramebufferAttachmentParameteriv(
    GL_DRAW_FRAMEBUFFER, attachment, GL_FRAMEBUFFER_ATTACHMENT_COMPONENT_TYPE, &componentType);
  const bool isFloat = componentType == GL_FLOAT;
  f.stencil = stencilBits > 0;
  if (f.stencil)
  {
    f.internal = isFloat ? GL_DEPTH32F_STENCIL8 : GL_DEPTH24_STENCIL8;
    f.format = GL_DEPTH_STENCIL;
    f.type = isFloat ? GL_FLOAT_32_UNSIGNED_INT_24_8_REV : GL_UNSIGNED_INT_24_8;
  }
  else
  {
    f.internal = isFloat           ? GL_DEPTH_COMPONENT32F
                 : depthBits >= 32 ? GL_DEPTH_COMPONENT32
                 : depthBits >= 24 ? GL_DEPTH_COMPONENT24
                                   : GL_DEPTH_COMPONENT16;
    f.format = GL_DEPTH_COMPONENT;
    f.type = isFloat ? GL_FLOAT : GL_UNSIGNED_INT;
  }
  return f;
}
} // namespace

SheetFogDrawer::SheetFogDrawer() = default;

SheetFogDrawer::~SheetFogDrawer() = default;

void SheetFogDrawer::releaseTarget()
{
  if (mFbo)
  {
    glDeleteFramebuffers(1, &mFbo);
  }
  if (mDepth)
  {
    glDeleteTextures(1, &mDepth);
  }
  mFbo = mDepth = 0;
  mW = mH = 0;
  mFormat = GL_NONE;
}

void SheetFogDrawer::releaseGraphicsResources(vtkWindow* window)
{
  if (mQuad)
  {
    mQuad->ReleaseGraphicsResources(window);
    mQuad.reset();
  }
  releaseTarget();
}

bool SheetFogDrawer::draw(vtkOpenGLRenderWindow* window,
  const SheetFogDraw& fog,
  std::string& error)
{
  vtkOpenGLState* state = window->GetState();
  const DepthFormat format = drawFramebufferDepthFormat();
  if (format.internal == GL_NONE)
  {
    error = "sheet fog: the frame has no depth buffer to read";
    return false;
  }
  const int w = std::max(1, fog.viewW);
  const int h = std::max(1, fog.viewH);
  GLint source = 0;
  glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &source);
  state->vtkglActiveTexture(GL_TEXTURE0 + GLenum(fog.textureUnit));
  if (!mFbo || mW != w || mH != h || mFormat != format.internal)
  {
    releaseTarget();
    glGenTextures(1, &mDepth);
    glBindTexture(GL_TEXTURE_2D, mDepth);
    glTexImage2D(
      GL_TEXTURE_2D, 0, GLint(format.internal), w, h, 0, format.format, format.type, nullptr);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_MODE, GL_NONE);
    glGenFramebuffers(1, &mFbo);
    mW = w;
    mH = h;
    mFormat = format.internal;
  }
  // The viewport's depth into the texture (nearest, same size: an exact copy).
  bool ok = false;
  state->PushFramebufferBindings();
  state->vtkglBindFramebuffer(GL_FRAMEBUFFER, mFbo);
  glFramebufferTexture2D(GL_FRAMEBUFFER,
    format.stencil ? GL_DEPTH_STENCIL_ATTACHMENT : GL_DEPTH_ATTACHMENT,
    GL_TEXTURE_2D,
    mDepth,
    0);
  glDrawBuffer(GL_NONE);
  glReadBuffer(GL_NONE);
  if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
  {
    error = "sheet fog: the depth copy framebuffer is incomplete";
  }
  else
  {
    state->vtkglDisable(GL_SCISSOR_TEST);
    state->vtkglBindFramebuffer(GL_READ_FRAMEBUFFER, GLuint(source));
    state->vtkglBindFramebuffer(GL_DRAW_FRAMEBUFFER, mFbo);
    glBlitFramebuffer(fog.viewX,
      fog.viewY,
      fog.viewX + w,
      fog.viewY + h,
      0,
      0,
      w,
      h,
      GL_DEPTH_BUFFER_BIT,
      GL_NEAREST);
    ok = true;
  }
  state->PopFramebufferBindings();
  if (!ok)
  {
    return false;
  }

  // The quad over the viewport: no depth test (the fog is per pixel from the copied depth).
  const ScopedProgramBindings bindings(window);
  if (!mQuad)
  {
    mQuad = std::make_unique<vtkOpenGLQuadHelper>(window, nullptr, CLOUD_SHEET_FOG_FS, "");
  }
  else
  {
    window->GetShaderCache()->ReadyShaderProgram(mQuad->Program);
  }
  vtkShaderProgram* program = mQuad->Program;
  if (!program || !program->GetCompiled())
  {
    error = "sheet fog: the fog shaders failed to compile or link";
    return false;
  }
  state->vtkglDisable(GL_DEPTH_TEST);
  state->vtkglDisable(GL_SCISSOR_TEST);
  glBindTexture(GL_TEXTURE_2D, mDepth);
  glm::mat4 clipToView = fog.clipToView;
  glm::mat3 viewToWorld = fog.viewToWorld;
  const float colour[3] = {
    float(fog.exposedColour.x), float(fog.exposedColour.y), float(fog.exposedColour.z)
  };
  program->SetUniformi("sceneDepth", fog.textureUnit);
  program->SetUniformMatrix4x4("clipToView", glm::value_ptr(clipToView));
  program->SetUniformMatrix3x3("viewToWorld", glm::value_ptr(viewToWorld));
  program->SetUniformf("cameraZ", float(fog.cameraZM));
  program->SetUniformf("baseZ", float(fog.baseM));
  program->SetUniformf("topZ", float(fog.topM));
  program->SetUniformf("extinction", float(fog.extinctionPerM));
  program->SetUniform3f("fogColour", colour);
  mQuad->Render();
  return true;
}

} // namespace cloudlayer::vtk
