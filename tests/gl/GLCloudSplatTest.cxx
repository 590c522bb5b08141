// GL test of vtkCloudSplatPass (pass 2 splats drawn into VTK's frame), through one headless
// backend forced to llvmpipe:
//  (a) one cloud over a black background against the CPU reference (compositeSplats) of the
//      same camera, particles and colours after the same exposure and 8-bit encoding;
//  (b) depth: an opaque plate in front of part of the cloud hides it, one behind it is covered;
//  (c) the GL state around the pass is left as found;
//  (d) the order is kept until the re-sort rule fires;
//  (e) two overlapping clouds, sorted together, against the CPU compositing of both.
//
//   gl_cloud_splat_test --backend egl|osmesa [--out DIR]
#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <string>

#include <gtest/gtest.h>

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkCubeSource.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkOpenGLRenderWindow.h>
#include <vtkOpenGLShaderCache.h>
#include <vtkOpenGLState.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderState.h>
#include <vtkRenderStepsPass.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtk_glew.h>

#include "cloudlayer/CloudBuilder.h"
#include "cloudlayer/Errors.h"
#include "cloudlayer/EyeScattering.h"
#include "cloudlayer/ForwardScattering.h"
#include "cloudlayer/FrameExposure.h"
#include "cloudlayer/ImageMetrics.h"
#include "cloudlayer/SplatImage.h"
#include "cloudlayer/vtk/RenderContext.h"
#include "cloudlayer/vtk/vtkCloudSplatPass.h"

#include "GLTestImages.h"

namespace
{
// The eye pass the splat pass uses by default: the two passes alone, bounded.
cloudlayer::EyeScatteringSettings boundedEye(const cloudlayer::PhaseFunction& phase)
{
  cloudlayer::EyeScatteringSettings s;
  s.phase = phase;
  s.mode = cloudlayer::ScatteringMode::Bounded;
  return s;
}

constexpr int SIZE = 256;

// (a) Thresholds, 8-bit levels. Measured on llvmpipe (Mesa 22.3.6, LLVM 15), EGL and OSMesa
// alike: one cloud max 13, mean 0.23, 2.5 % of the channels more than 2 levels off; two
// overlapping clouds max 14, mean 0.33. The GL frame rounds to
// 8 bits after every blend while the CPU reference composites in float and rounds once: a pixel
// under n splats can drift by up to about n/2 levels, and the errors lean dark (the GL is darker
// in 3 of 4 differing channels), which is what per-blend rounding of (1 - alpha) dst gives. The
// thresholds allow half as much again (another llvmpipe build, another CPU). A wrong opacity law
// (the paper's Gaussian-modulated form), a missing exposure, a wrong quad size or a wrong order
// each exceed them by far.
constexpr int CPU_MAX_ABS = 20;
constexpr double CPU_MEAN_ABS = 0.5;
// The cloud must cover a good part of the frame (13.6 % here), or agreement over black says
// little.
constexpr double MIN_CLOUD_FRACTION = 0.10;

cloudlayer::vtk::RenderContext* gContext = nullptr;
std::filesystem::path gOut;

struct TestCloud
{
  cloudlayer::Particles particles;
  std::vector<glm::vec3> incident;
  cloudlayer::PhaseFunction phase = cloudlayer::PhaseFunction::cloudDroplets();
  glm::dvec3 toSun{ 0.5, 1.0, 0.8 };
  cloudlayer::PinholeCamera camera;
};

const TestCloud& testCloud()
{
  static const TestCloud cloud = [] {
    TestCloud c;
    cloudlayer::CloudBuildOptions options;
    options.type = cloudlayer::CloudType::CumulusHumilis;
    options.seed = 7;
    options.particleCount = 1500;
    c.particles = cloudlayer::buildCloud(options);
    cloudlayer::ForwardScatteringSettings settings;
    settings.phase = c.phase;
    c.incident = cloudlayer::computeForwardScattering(c.particles, c.toSun, settings).incident;
    c.camera = cloudlayer::framingCamera(
      cloudlayer::fitBounds(c.particles), { 0.2, -1.0, 0.15 }, 40.0, SIZE, SIZE);
    return c;
  }();
  return cloud;
}

void applyCamera(vtkRenderer* renderer, const cloudlayer::PinholeCamera& c, double nearM, double farM)
{
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->SetPosition(c.eye.x, c.eye.y, c.eye.z);
  camera->SetFocalPoint(c.target.x, c.target.y, c.target.z);
  camera->SetViewUp(c.up.x, c.up.y, c.up.z);
  camera->SetViewAngle(c.fovYDeg);
  camera->SetClippingRange(nearM, farM);
}

// A renderer with a black background and the splat pass installed, removed again at the end.
struct Scene
{
  vtkNew<vtkRenderer> renderer;
  vtkNew<vtkCloudSplatPass> clouds;

  Scene()
  {
    renderer->SetBackground(0.0, 0.0, 0.0);
    gContext->renderWindow()->AddRenderer(renderer);
    clouds->InstallInto(renderer);
  }
  ~Scene() { gContext->renderWindow()->RemoveRenderer(renderer); }
  Scene(const Scene&) = delete;
  Scene& operator=(const Scene&) = delete;

  gltest::Image render()
  {
    gContext->renderWindow()->Render();
    gContext->finish();
    return cloudlayer::vtk::readFrame(gContext->renderWindow());
  }
};

double cameraDistance(const cloudlayer::PinholeCamera& c)
{
  return glm::length(c.target - c.eye);
}

void save(const gltest::Image& image, const std::string& name)
{
  if (!gOut.empty())
  {
    cloudlayer::vtk::writePng(image, gOut / name);
  }
}

// An unlit opaque plate facing the camera (normal along the view), `width` x `height` metres,
// its centre at `centre`.
vtkSmartPointer<vtkActor> plate(const glm::dvec3& centre, double width, double height)
{
  vtkNew<vtkCubeSource> cube;
  cube->SetCenter(centre.x, centre.y, centre.z);
  cube->SetXLength(width);
  cube->SetYLength(1.0);
  cube->SetZLength(height);
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(cube->GetOutputPort());
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  actor->GetProperty()->LightingOff();
  actor->GetProperty()->SetColor(0.2, 0.4, 0.8);
  return actor;
}
} // namespace

TEST(CloudSplatPass, MatchesTheCpuReference)
{
  const TestCloud& c = testCloud();
  const auto colours = cloudlayer::computeEyeScattering(c.particles, c.incident, c.toSun, c.camera.eye,
    boundedEye(c.phase));
  const cloudlayer::LinearImage cpu = cloudlayer::compositeSplats(c.particles, colours, c.camera);
  const float peak = *std::max_element(cpu.rgb.begin(), cpu.rgb.end());
  ASSERT_GT(peak, 0.0f);
  const double exposure = 0.9 / peak; // the brightest pixel at 0.9: no clipping either side
  gltest::Image expected;
  expected.width = cpu.width;
  expected.height = cpu.height;
  expected.rgb = cloudlayer::exposeTo8Bit(cpu, exposure);

  Scene scene;
  scene.clouds->SetExposure(exposure);
  scene.clouds->AddCloud(c.particles, c.incident, c.phase, c.toSun);
  const double d = cameraDistance(c.camera);
  applyCamera(scene.renderer, c.camera, 0.05 * d, 3.0 * d);
  const gltest::Image gl = scene.render();
  save(gl, "cloud_splat_gl.png");
  save(expected, "cloud_splat_cpu.png");

  EXPECT_EQ(scene.clouds->GetParticlesSplatted(), c.particles.size());
  const std::uint8_t black[3] = { 0, 0, 0 };
  const double covered = cloudlayer::nonBackgroundFraction(expected.view(), black, 2);
  EXPECT_GT(covered, MIN_CLOUD_FRACTION);
  EXPECT_NEAR(cloudlayer::nonBackgroundFraction(gl.view(), black, 2), covered, 0.01);
  const auto diff = cloudlayer::compareImages(gl.view(), expected.view(), 2);
  std::cout << "gl vs cpu splats: max " << diff.maxAbs << ", mean " << diff.meanAbs
            << ", channels over 2 levels " << diff.fractionOver << ", cloud covers " << covered
            << "\n";
  EXPECT_LE(diff.maxAbs, CPU_MAX_ABS);
  EXPECT_LE(diff.meanAbs, CPU_MEAN_ABS);
}

// Per-cloud eye settings (the octaves and a sky ambient, as scenes draw them) reach the GL
// colours: the frame matches the CPU reference shaded with the same settings, within the same
// thresholds as the default above, and is brighter than the default would be. An index out of
// range or bad settings are refused.
TEST(CloudSplatPass, PerCloudEyeSettingsMatchTheCpuReference)
{
  const TestCloud& c = testCloud();
  cloudlayer::EyeScatteringSettings eye = boundedEye(c.phase);
  eye.multipleScattering = cloudlayer::MultipleScatteringOctaves{};
  eye.ambientRadiance = glm::vec3(0.05f, 0.08f, 0.12f);
  const auto colours =
    cloudlayer::computeEyeScattering(c.particles, c.incident, c.toSun, c.camera.eye, eye);
  const cloudlayer::LinearImage cpu = cloudlayer::compositeSplats(c.particles, colours, c.camera);
  const float peak = *std::max_element(cpu.rgb.begin(), cpu.rgb.end());
  ASSERT_GT(peak, 0.0f);
  const double exposure = 0.9 / peak;
  gltest::Image expected;
  expected.width = cpu.width;
  expected.height = cpu.height;
  expected.rgb = cloudlayer::exposeTo8Bit(cpu, exposure);

  Scene scene;
  scene.clouds->SetExposure(exposure);
  const int index = scene.clouds->AddCloud(c.particles, c.incident, c.phase, c.toSun);
  EXPECT_THROW(scene.clouds->SetCloudEyeSettings(index + 1, eye), cloudlayer::InputError);
  EXPECT_THROW(scene.clouds->SetCloudEyeSettings(-1, eye), cloudlayer::InputError);
  cloudlayer::EyeScatteringSettings bad = eye;
  bad.ambientRadiance = glm::vec3(-1.0f);
  EXPECT_THROW(scene.clouds->SetCloudEyeSettings(index, bad), cloudlayer::InputError);
  const double d = cameraDistance(c.camera);
  applyCamera(scene.renderer, c.camera, 0.05 * d, 3.0 * d);
  const gltest::Image plain = scene.render();
  scene.clouds->SetCloudEyeSettings(index, eye);
  const gltest::Image gl = scene.render();
  save(gl, "cloud_splat_eye_settings_gl.png");
  save(expected, "cloud_splat_eye_settings_cpu.png");
  const auto diff = cloudlayer::compareImages(gl.view(), expected.view(), 2);
  std::cout << "gl vs cpu splats, octaves + ambient: max " << diff.maxAbs << ", mean "
            << diff.meanAbs << "\n";
  EXPECT_LE(diff.maxAbs, CPU_MAX_ABS);
  EXPECT_LE(diff.meanAbs, CPU_MEAN_ABS);
  double sumPlain = 0.0, sumEye = 0.0;
  for (std::size_t i = 0; i < gl.rgb.size(); ++i)
  {
    sumPlain += plain.rgb[i];
    sumEye += gl.rgb[i];
  }
  EXPECT_GT(sumEye, sumPlain * 1.05); // the extra light is not lost on the way to the GL
}

TEST(CloudSplatPass, TwoOverlappingCloudsCompositeAsOne)
{
  // Two clouds, each in its own frame with its own origin and sun, overlapping on screen: the
  // pass sorts all particles together, so the frame equals the CPU compositing of the merged set.
  const TestCloud& c = testCloud();
  const glm::dvec3 originA{ 0.0 };
  const glm::dvec3 originB{ 150.0, 250.0, 60.0 }; // behind and beside the first
  const glm::dvec3 toSunB{ -0.6, 0.3, 0.7 };
  cloudlayer::Particles merged;
  std::vector<glm::vec3> colours;
  for (int cloud = 0; cloud < 2; ++cloud)
  {
    const glm::dvec3 origin = cloud == 0 ? originA : originB;
    const glm::dvec3 toSun = cloud == 0 ? c.toSun : toSunB;
    const auto s = cloudlayer::computeEyeScattering(c.particles, c.incident, toSun,
      c.camera.eye - origin, boundedEye(c.phase));
    for (std::size_t k = 0; k < c.particles.size(); ++k)
    {
      cloudlayer::Particle p = c.particles[k];
      p.centre = glm::vec3(glm::dvec3(p.centre) + origin);
      merged.push_back(p);
      colours.push_back(s[k]);
    }
  }
  const cloudlayer::LinearImage cpu = cloudlayer::compositeSplats(merged, colours, c.camera);
  const double exposure = 0.9 / *std::max_element(cpu.rgb.begin(), cpu.rgb.end());
  gltest::Image expected;
  expected.width = cpu.width;
  expected.height = cpu.height;
  expected.rgb = cloudlayer::exposeTo8Bit(cpu, exposure);

  Scene scene;
  scene.clouds->SetExposure(exposure);
  EXPECT_EQ(scene.clouds->AddCloud(c.particles, c.incident, c.phase, c.toSun, originA), 0);
  EXPECT_EQ(scene.clouds->AddCloud(c.particles, c.incident, c.phase, toSunB, originB), 1);
  EXPECT_EQ(scene.clouds->GetNumberOfParticles(), merged.size());
  const double d = cameraDistance(c.camera);
  applyCamera(scene.renderer, c.camera, 0.05 * d, 3.0 * d);
  const gltest::Image gl = scene.render();
  save(gl, "cloud_splat_two_gl.png");
  save(expected, "cloud_splat_two_cpu.png");
  const std::uint8_t black[3] = { 0, 0, 0 };
  EXPECT_GT(cloudlayer::nonBackgroundFraction(expected.view(), black, 2), MIN_CLOUD_FRACTION);
  const auto diff = cloudlayer::compareImages(gl.view(), expected.view(), 2);
  std::cout << "two clouds, gl vs cpu splats: max " << diff.maxAbs << ", mean " << diff.meanAbs
            << "\n";
  EXPECT_LE(diff.maxAbs, CPU_MAX_ABS);
  EXPECT_LE(diff.meanAbs, CPU_MEAN_ABS);
}

namespace
{
struct DepthImages
{
  gltest::Image plateOnly;
  gltest::Image cloudOnly;
  gltest::Image both;
};

// The plate covers the left half of the view at `alongView` (fraction of the camera distance
// from the eye to the target and beyond).
DepthImages renderWithPlate(double alongView)
{
  const TestCloud& c = testCloud();
  const double d = cameraDistance(c.camera);
  const glm::dvec3 forward = glm::normalize(c.camera.target - c.camera.eye);
  const cloudlayer::CameraBasis basis = cloudlayer::cameraBasis(c.camera);
  DepthImages images;
  // The plate is drawn as an axis-aligned box: the camera looks mostly along +y.
  const glm::dvec3 centre = c.camera.eye + forward * (alongView * d) - basis.right * (0.5 * d);
  auto actor = plate(centre, 1.0 * d, 2.0 * d);
  const double exposure = 30.0;
  {
    Scene scene;
    scene.clouds->SetExposure(exposure);
    scene.renderer->AddActor(actor);
    applyCamera(scene.renderer, c.camera, 0.05 * d, 3.0 * d);
    images.plateOnly = scene.render();
    scene.clouds->AddCloud(c.particles, c.incident, c.phase, c.toSun);
    images.both = scene.render();
  }
  {
    Scene scene;
    scene.clouds->SetExposure(exposure);
    scene.clouds->AddCloud(c.particles, c.incident, c.phase, c.toSun);
    applyCamera(scene.renderer, c.camera, 0.05 * d, 3.0 * d);
    images.cloudOnly = scene.render();
  }
  return images;
}

bool isPlate(const gltest::Image& image, std::size_t p)
{
  return image.rgb[p + 2] > 100; // the plate is (0.2, 0.4, 0.8); the background black
}
} // namespace

TEST(CloudSplatPass, OpaqueObjectInFrontHidesTheCloud)
{
  const DepthImages im = renderWithPlate(0.5); // halfway between the eye and the cloud's centre
  save(im.both, "cloud_splat_plate_front.png");
  int platePixels = 0;
  int changedUnderPlate = 0;
  int cloudBesidePlate = 0;
  for (std::size_t p = 0; p < im.both.rgb.size(); p += 3)
  {
    const bool cloud = im.cloudOnly.rgb[p] > 10 || im.cloudOnly.rgb[p + 1] > 10;
    if (isPlate(im.plateOnly, p))
    {
      ++platePixels;
      changedUnderPlate += cloud && (im.both.rgb[p] != im.plateOnly.rgb[p] ||
        im.both.rgb[p + 1] != im.plateOnly.rgb[p + 1] || im.both.rgb[p + 2] != im.plateOnly.rgb[p + 2]);
    }
    else if (cloud && im.both.rgb[p] == im.cloudOnly.rgb[p])
    {
      ++cloudBesidePlate;
    }
  }
  EXPECT_GT(platePixels, SIZE * SIZE / 4);
  EXPECT_EQ(changedUnderPlate, 0); // the depth test rejects every cloud fragment behind it
  EXPECT_GT(cloudBesidePlate, SIZE * SIZE / 20); // the rest of the cloud still shows
}

TEST(CloudSplatPass, CloudCoversAnOpaqueObjectBehindIt)
{
  const DepthImages im = renderWithPlate(2.0); // a cloud radius or so behind the cloud
  save(im.both, "cloud_splat_plate_behind.png");
  int overlap = 0;
  int covered = 0;
  for (std::size_t p = 0; p < im.both.rgb.size(); p += 3)
  {
    const bool cloud = im.cloudOnly.rgb[p] > 20 || im.cloudOnly.rgb[p + 1] > 20;
    if (isPlate(im.plateOnly, p) && cloud)
    {
      ++overlap;
      // The cloud changed the plate's pixel: its light added, the plate partly hidden. Drawn
      // under the plate (depth test reversed, or before the opaque pass) nothing would change.
      bool changed = false;
      for (std::size_t c = 0; c < 3; ++c)
      {
        changed = changed || std::abs(int(im.both.rgb[p + c]) - int(im.plateOnly.rgb[p + c])) > 3;
      }
      covered += changed;
    }
  }
  EXPECT_GT(overlap, SIZE * SIZE / 40);
  EXPECT_GT(covered, overlap * 9 / 10);
}

namespace
{
// Wraps the splat pass: sets a GL state unlike the one the pass draws with, records the GL's
// state (queried from the GL, not VTK's cache) before and after the pass, then restores VTK's.
struct GLStateSnapshot
{
  GLboolean blend = 0, depthTest = 0, cull = 0, depthMask = 0;
  GLint depthFunc = 0, srcRgb = 0, dstRgb = 0, srcAlpha = 0, dstAlpha = 0, eqRgb = 0, eqAlpha = 0;
  GLint program = 0, vao = 0, arrayBuffer = 0;
  bool cacheBlend = false, cacheDepthTest = false, cacheCull = false;
  vtkShaderProgram* cacheProgram = nullptr;

  static GLStateSnapshot take(vtkOpenGLRenderWindow* win)
  {
    GLStateSnapshot s;
    s.blend = glIsEnabled(GL_BLEND);
    s.depthTest = glIsEnabled(GL_DEPTH_TEST);
    s.cull = glIsEnabled(GL_CULL_FACE);
    glGetBooleanv(GL_DEPTH_WRITEMASK, &s.depthMask);
    glGetIntegerv(GL_DEPTH_FUNC, &s.depthFunc);
    glGetIntegerv(GL_BLEND_SRC_RGB, &s.srcRgb);
    glGetIntegerv(GL_BLEND_DST_RGB, &s.dstRgb);
    glGetIntegerv(GL_BLEND_SRC_ALPHA, &s.srcAlpha);
    glGetIntegerv(GL_BLEND_DST_ALPHA, &s.dstAlpha);
    glGetIntegerv(GL_BLEND_EQUATION_RGB, &s.eqRgb);
    glGetIntegerv(GL_BLEND_EQUATION_ALPHA, &s.eqAlpha);
    glGetIntegerv(GL_CURRENT_PROGRAM, &s.program);
    glGetIntegerv(GL_VERTEX_ARRAY_BINDING, &s.vao);
    glGetIntegerv(GL_ARRAY_BUFFER_BINDING, &s.arrayBuffer);
    s.cacheBlend = win->GetState()->GetEnumState(GL_BLEND);
    s.cacheDepthTest = win->GetState()->GetEnumState(GL_DEPTH_TEST);
    s.cacheCull = win->GetState()->GetEnumState(GL_CULL_FACE);
    s.cacheProgram = win->GetShaderCache()->GetLastShaderBound();
    return s;
  }
};

class StateProbePass : public vtkRenderPass
{
public:
  static StateProbePass* New();
  vtkTypeMacro(StateProbePass, vtkRenderPass);

  vtkSmartPointer<vtkRenderPass> delegate;
  GLStateSnapshot before;
  GLStateSnapshot after;
  int renders = 0;

  void Render(const vtkRenderState* s) override
  {
    auto* win = vtkOpenGLRenderWindow::SafeDownCast(s->GetRenderer()->GetRenderWindow());
    vtkOpenGLState* state = win->GetState();
    vtkOpenGLState::ScopedglEnableDisable blendSaver(state, GL_BLEND);
    vtkOpenGLState::ScopedglEnableDisable depthSaver(state, GL_DEPTH_TEST);
    vtkOpenGLState::ScopedglEnableDisable cullSaver(state, GL_CULL_FACE);
    vtkOpenGLState::ScopedglBlendFuncSeparate blendFuncSaver(state);
    vtkOpenGLState::ScopedglDepthMask depthMaskSaver(state);
    vtkOpenGLState::ScopedglDepthFunc depthFuncSaver(state);
    // Unlike what the splats draw with: blend off with other factors, depth writes on, GL_LESS,
    // culling on.
    state->vtkglDisable(GL_BLEND);
    state->vtkglBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ZERO, GL_ONE);
    state->vtkglEnable(GL_DEPTH_TEST);
    state->vtkglDepthMask(GL_TRUE);
    state->vtkglDepthFunc(GL_LESS);
    state->vtkglEnable(GL_CULL_FACE);
    before = GLStateSnapshot::take(win);
    delegate->Render(s);
    after = GLStateSnapshot::take(win);
    ++renders;
  }

protected:
  StateProbePass() = default;
  ~StateProbePass() override = default;
};
vtkStandardNewMacro(StateProbePass);
} // namespace

TEST(CloudSplatPass, LeavesTheGLStateAsFound)
{
  const TestCloud& c = testCloud();
  vtkNew<vtkRenderer> renderer;
  gContext->renderWindow()->AddRenderer(renderer);
  vtkNew<vtkRenderStepsPass> steps;
  vtkNew<vtkCloudSplatPass> clouds;
  clouds->SetTranslucentPass(steps->GetTranslucentPass());
  vtkNew<StateProbePass> probe;
  probe->delegate = clouds.Get();
  steps->SetTranslucentPass(probe);
  renderer->SetPass(steps);
  // An opaque actor so that VTK has bound programs and buffers of its own before the pass.
  const double d = cameraDistance(c.camera);
  renderer->AddActor(plate(c.camera.eye + glm::normalize(c.camera.target - c.camera.eye) * (2.0 * d), d, d));
  clouds->AddCloud(c.particles, c.incident, c.phase, c.toSun);
  applyCamera(renderer, c.camera, 0.05 * d, 3.0 * d);
  for (int frame = 0; frame < 2; ++frame) // the second frame: resources already made
  {
    gContext->renderWindow()->Render();
    gContext->finish();
    ASSERT_EQ(probe->renders, frame + 1);
    EXPECT_EQ(clouds->GetParticlesSplatted(), c.particles.size()); // it did draw
    const GLStateSnapshot& b = probe->before;
    const GLStateSnapshot& a = probe->after;
    EXPECT_EQ(a.blend, b.blend);
    EXPECT_EQ(a.depthTest, b.depthTest);
    EXPECT_EQ(a.cull, b.cull);
    EXPECT_EQ(a.depthMask, b.depthMask);
    EXPECT_EQ(a.depthFunc, b.depthFunc);
    EXPECT_EQ(a.srcRgb, b.srcRgb);
    EXPECT_EQ(a.dstRgb, b.dstRgb);
    EXPECT_EQ(a.srcAlpha, b.srcAlpha);
    EXPECT_EQ(a.dstAlpha, b.dstAlpha);
    EXPECT_EQ(a.eqRgb, b.eqRgb);
    EXPECT_EQ(a.eqAlpha, b.eqAlpha);
    EXPECT_EQ(a.program, b.program);
    EXPECT_EQ(a.vao, b.vao);
    EXPECT_EQ(a.arrayBuffer, b.arrayBuffer);
    EXPECT_EQ(a.cacheProgram, b.cacheProgram);
    // VTK's cached state still matches the GL.
    EXPECT_EQ(a.cacheBlend, a.blend == GL_TRUE);
    EXPECT_EQ(a.cacheDepthTest, a.depthTest == GL_TRUE);
    EXPECT_EQ(a.cacheCull, a.cull == GL_TRUE);
    EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
  }
  gContext->renderWindow()->RemoveRenderer(renderer);
}

TEST(CloudSplatPass, KeepsTheOrderUntilTheResortRuleFires)
{
  const TestCloud& c = testCloud();
  Scene scene;
  scene.clouds->AddCloud(c.particles, c.incident, c.phase, c.toSun);
  const double d = cameraDistance(c.camera);
  applyCamera(scene.renderer, c.camera, 0.05 * d, 3.0 * d);
  scene.render();
  scene.render();
  EXPECT_EQ(scene.clouds->GetSorts(), 1u);
  vtkCamera* camera = scene.renderer->GetActiveCamera();
  const glm::dvec3 step = glm::normalize(c.camera.target - c.camera.eye) * 5.0; // 5 m: kept
  camera->SetPosition(c.camera.eye.x + step.x, c.camera.eye.y + step.y, c.camera.eye.z + step.z);
  scene.render();
  EXPECT_EQ(scene.clouds->GetSorts(), 1u);
  camera->SetPosition(c.camera.eye.x + 3 * step.x, c.camera.eye.y + 3 * step.y, c.camera.eye.z + 3 * step.z); // 15 m
  scene.render();
  EXPECT_EQ(scene.clouds->GetSorts(), 2u);
  camera->Azimuth(60.0); // a turn past cos 0.8 (about the focal point: the eye moves too)
  scene.render();
  EXPECT_EQ(scene.clouds->GetSorts(), 3u);
}

TEST(CloudSplatPass, InstallIntoChainsVtksTranslucentPassOnce)
{
  vtkNew<vtkRenderer> renderer;
  vtkNew<vtkCloudSplatPass> clouds;
  clouds->InstallInto(renderer);
  auto* steps = vtkRenderStepsPass::SafeDownCast(renderer->GetPass());
  ASSERT_NE(steps, nullptr);
  EXPECT_EQ(steps->GetTranslucentPass(), clouds.Get());
  ASSERT_NE(clouds->GetTranslucentPass(), nullptr);
  EXPECT_STREQ(clouds->GetTranslucentPass()->GetClassName(), "vtkTranslucentPass");
  vtkRenderPass* delegate = clouds->GetTranslucentPass();
  clouds->InstallInto(renderer); // again: nothing changes, no pass delegates to itself
  EXPECT_EQ(renderer->GetPass(), steps);
  EXPECT_EQ(steps->GetTranslucentPass(), clouds.Get());
  EXPECT_EQ(clouds->GetTranslucentPass(), delegate);
}

int main(int argc, char** argv)
{
  return gltest::runGlTests(argc, argv, "gl_cloud_splat_test", SIZE, SIZE, gContext, gOut);
}
