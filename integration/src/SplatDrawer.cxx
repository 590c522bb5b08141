#include "SplatDrawer.h"

#include "PassState.h"

#include <cstddef>

#include <glm/gtc/type_ptr.hpp>

#include <vtkMatrix4x4.h>
#include <vtkOpenGLBufferObject.h>
#include <vtkOpenGLRenderWindow.h>
#include <vtkOpenGLShaderCache.h>
#include <vtkOpenGLState.h>
#include <vtkOpenGLVertexArrayObject.h>
#include <vtkShaderProgram.h>
#include <vtk_glew.h>

#include "CloudSplatFS.h" // generated from integration/glsl/
#include "CloudSplatVS.h"

namespace cloudlayer::vtk
{

SplatDrawer::SplatDrawer() = default;
SplatDrawer::~SplatDrawer() = default;

glm::mat4 SplatDrawer::fromVtkKeyMatrix(vtkMatrix4x4* m)
{
  // VTK's key matrix M holds the transpose; uploaded row-major data as column-major gives the
  // GL the mathematical matrix, so glm's column i is M's row i.
  glm::mat4 out(1.0f);
  for (int i = 0; i < 4; ++i)
  {
    for (int j = 0; j < 4; ++j)
    {
      out[i][j] = float(m->GetElement(i, j));
    }
  }
  return out;
}

void SplatDrawer::releaseGraphicsResources()
{
  if (this->vao)
  {
    this->vao->ReleaseGraphicsResources();
    this->vao = nullptr;
  }
  if (this->corners)
  {
    this->corners->ReleaseGraphicsResources();
    this->corners = nullptr;
  }
  if (this->instanceBuffer)
  {
    this->instanceBuffer->ReleaseGraphicsResources();
    this->instanceBuffer = nullptr;
  }
  if (this->weightBuffer)
  {
    this->weightBuffer->ReleaseGraphicsResources();
    this->weightBuffer = nullptr;
  }
  this->attributesForProgram = 0;
}

bool SplatDrawer::draw(vtkOpenGLRenderWindow* win, std::span<const SplatInstance> instances,
  std::span<const float> weights, const glm::mat4& worldToView, const glm::mat4& viewToClip, float exposure, float opacityScale,
  std::string& error)
{
  if (instances.empty())
  {
    return true;
  }
  if (!weights.empty() && weights.size() != instances.size())
  {
    error = "splat weights: expected one per instance";
    return false;
  }
  if (weights.empty())
  {
    if (this->ones.size() < instances.size())
    {
      this->ones.assign(instances.size(), 1.0f);
    }
    weights = std::span<const float>(this->ones.data(), instances.size());
  }
  vtkOpenGLShaderCache* cache = win->GetShaderCache();
  const ScopedProgramBindings bindings(win); // restored when draw() returns
  bool ok = true;
  static const std::string plainFs = withSoftDepth(CLOUD_SPLAT_FS, false);
  static const std::string softFs = withSoftDepth(CLOUD_SPLAT_FS, true);
  vtkShaderProgram* program = cache->ReadyShaderProgram(
    CLOUD_SPLAT_VS, (softDepth.on ? softFs : plainFs).c_str(), "");
  if (!program)
  {
    error = "the cloud splat shaders failed to compile or link";
    ok = false;
  }
  else
  {
    if (!this->vao)
    {
      this->vao = vtkSmartPointer<vtkOpenGLVertexArrayObject>::New();
      this->corners = vtkSmartPointer<vtkOpenGLBufferObject>::New();
      this->instanceBuffer = vtkSmartPointer<vtkOpenGLBufferObject>::New();
      this->corners->SetType(vtkOpenGLBufferObject::ArrayBuffer);
      this->instanceBuffer->SetType(vtkOpenGLBufferObject::ArrayBuffer);
      this->weightBuffer = vtkSmartPointer<vtkOpenGLBufferObject>::New();
      this->weightBuffer->SetType(vtkOpenGLBufferObject::ArrayBuffer);
      const float cornerData[8] = { -1.0f, -1.0f, 1.0f, -1.0f, -1.0f, 1.0f, 1.0f, 1.0f };
      this->corners->Upload(cornerData, 8, vtkOpenGLBufferObject::ArrayBuffer);
      this->attributesForProgram = 0;
    }
    const bool newProgram = this->attributesForProgram != program->GetHandle();
    if (newProgram)
    {
      this->vao->ShaderProgramChanged(); // unbinds the VAO: before Bind()
    }
    this->vao->Bind();
    this->instanceBuffer->Upload(reinterpret_cast<const float*>(instances.data()),
      instances.size() * sizeof(SplatInstance) / sizeof(float), vtkOpenGLBufferObject::ArrayBuffer);
    this->weightBuffer->Upload(weights.data(), weights.size(), vtkOpenGLBufferObject::ArrayBuffer);
    if (newProgram)
    {
      constexpr std::size_t STRIDE = sizeof(SplatInstance);
      ok = this->vao->AddAttributeArrayWithDivisor(program, this->corners, "cornerIn", 0,
             2 * sizeof(float), VTK_FLOAT, 2, false, 0, false) &&
        this->vao->AddAttributeArrayWithDivisor(program, this->instanceBuffer, "centreWC",
          int(offsetof(SplatInstance, centre)), STRIDE, VTK_FLOAT, 3, false, 1, false) &&
        this->vao->AddAttributeArrayWithDivisor(program, this->instanceBuffer, "shapeIn",
          int(offsetof(SplatInstance, halfSizeM)), STRIDE, VTK_FLOAT, 3, false, 1, false) &&
        this->vao->AddAttributeArrayWithDivisor(program, this->instanceBuffer, "colourIn",
          int(offsetof(SplatInstance, colour)), STRIDE, VTK_FLOAT, 3, false, 1, false) &&
        this->vao->AddAttributeArrayWithDivisor(program, this->weightBuffer, "weightIn", 0,
          sizeof(float), VTK_FLOAT, 1, false, 1, false);
      this->attributesForProgram = ok ? program->GetHandle() : 0;
      if (!ok)
      {
        error = "could not set the cloud splat vertex attributes";
      }
    }
    if (ok)
    {
      glm::mat4 wcvc = worldToView;
      glm::mat4 vcdc = viewToClip;
      program->SetUniformMatrix4x4("WCVCMatrix", glm::value_ptr(wcvc));
      program->SetUniformMatrix4x4("VCDCMatrix", glm::value_ptr(vcdc));
      program->SetUniformf("exposure", exposure);
      program->SetUniformf("opacityScale", opacityScale);
      softDepth.apply(program);
      glDrawArraysInstanced(GL_TRIANGLE_STRIP, 0, 4, GLsizei(instances.size()));
    }
    this->vao->Release();
  }
  return ok;
}

} // namespace cloudlayer::vtk
