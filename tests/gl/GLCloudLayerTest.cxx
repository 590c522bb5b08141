// GL test of vtkCloudLayerPass (impostors and fly-through splats in VTK's frame), through one
// headless backend forced to llvmpipe. Settings are pinned in each test (CloudPassSettings):
//  (a) an impostor rendering agrees with the splat rendering of the same frame (PSNR);
//  (b) an impostor is kept while the eye does not move and captured again when the eye moves
//      past the angular tolerance (counters);
//  (c) the budget and the pool: a cloud without an impostor that the budget does not serve is
//      drawn as splats that frame; texture bytes never exceed the cap; a stale impostor that
//      waits for the budget after an exposure change is drawn at the new exposure;
//  (d) the GL state around the pass is left as found;
//  (e) a path across the switch distance: no frame-to-frame jump above a stated bound at the
//      switch, and the hysteresis holds;
//  (f) depth: an opaque plate in front of an impostor cloud hides it, one behind is covered.
//
//   gl_cloud_layer_test --backend egl|osmesa [--out DIR]
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>

#include <unistd.h>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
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
#include "cloudlayer/ForwardScattering.h"
#include "cloudlayer/ImageMetrics.h"
#include "cloudlayer/ImpostorRule.h"
#include "cloudlayer/MultipleScatteringAmbient.h"
#include "cloudlayer/SplatImage.h"
#include "cloudlayer/vtk/RenderContext.h"
#include "cloudlayer/vtk/vtkCloudLayerPass.h"

#include "GLTestImages.h"

namespace
{
constexpr int SIZE = 256;

cloudlayer::vtk::RenderContext* gContext = nullptr;
std::filesystem::path gOut;

struct TestCloud
{
  cloudlayer::Particles particles;
  std::vector<glm::vec3> incident;
  cloudlayer::PhaseFunction phase = cloudlayer::PhaseFunction::cloudDroplets();
  glm::dvec3 toSun{ 0.5, 1.0, 0.8 };
  cloudlayer::OrientedBox bounds;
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
    c.bounds = cloudlayer::fitBounds(c.particles);
    c.camera = cloudlayer::framingCamera(c.bounds, { 0.2, -1.0, 0.15 }, 40.0, SIZE, SIZE);
    return c;
  }();
  return cloud;
}

double cameraDistance(const cloudlayer::PinholeCamera& c)
{
  return glm::length(c.target - c.eye);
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

cloudlayer::CloudPassSettings pinned(cloudlayer::CloudPassMode mode)
{
  cloudlayer::CloudPassSettings s; // the defaults, written out so that a change shows here
  s.mode = mode;
  s.impostorToleranceDeg = 0.125;
  s.minImpostorResolution = 16;
  s.maxImpostorResolution = 512;
  s.textureMemoryCapBytes = 64ull << 20;
  s.regenerationPixelBudget = 512ull * 512ull;
  s.switchDistanceM = 200.0;
  s.hysteresisM = 50.0;
  s.crossFadeSeconds = 0.0; // instant (default 0.5): counters per state; crossing test: both
  s.nearFadeDistanceM = 0.0;
  s.nearOffscreenScale = 1.0; // (default 0.25) full resolution: the tests compare with splats
  s.outOfViewFrames = 100;
  s.impostorReplaceFadeSeconds = 0.0; // hard replacement (default 0.2): counters per frame
  s.firstCapturePixelBudget = 0; // first captures share regenerationPixelBudget (default 2048^2)
  return s;
}

struct Scene
{
  vtkNew<vtkRenderer> renderer;
  vtkNew<vtkCloudLayerPass> clouds;

  explicit Scene(cloudlayer::CloudPassMode mode)
  {
    renderer->SetBackground(0.0, 0.0, 0.0);
    gContext->renderWindow()->AddRenderer(renderer);
    clouds->InstallInto(renderer);
    clouds->SetSettings(pinned(mode));
    clouds->SetFrameSeconds(1.0 / 30.0);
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

void save(const gltest::Image& image, const std::string& name)
{
  if (!gOut.empty())
  {
    cloudlayer::vtk::writePng(image, gOut / name);
  }
}

double meanAbs(const gltest::Image& a, const gltest::Image& b)
{
  return cloudlayer::compareImages(a.view(), b.view(), 0).meanAbs;
}

const double EXPOSURE = 30.0; // the cloud's brightest parts near 0.9 on black (splat test)
} // namespace

// (a) Measured on llvmpipe (Mesa 22.3.6), EGL and OSMesa: 54.1 dB (max 8 levels, mean 0.13).
// The impostor differs from the splats by the texture's resampling (bilinear, texels no larger
// than pixels) and one more 8-bit rounding of the premultiplied colour. The bound is the
// issue's target for the flyby (35 dB), well below the measurement: a wrong frustum, a missing
// exposure or a misplaced quad each fall far below it.
constexpr double MIN_PSNR_IMPOSTOR_VS_SPLATS_DB = 35.0;

TEST(CloudLayerPass, ImpostorAgreesWithTheSplatsOfTheSameFrame)
{
  const TestCloud& c = testCloud();
  const double d = cameraDistance(c.camera);
  gltest::Image splats, impostor;
  {
    Scene scene(cloudlayer::CloudPassMode::Splats);
    scene.clouds->SetExposure(EXPOSURE);
    scene.clouds->AddCloud(c.particles, c.incident, c.phase, c.toSun);
    applyCamera(scene.renderer, c.camera, 0.05 * d, 3.0 * d);
    splats = scene.render();
    const auto k = scene.clouds->GetCounters();
    EXPECT_EQ(k.splat_clouds, 1u);
    EXPECT_EQ(k.impostors_drawn, 0u);
    EXPECT_EQ(k.particles_splatted, c.particles.size());
  }
  {
    Scene scene(cloudlayer::CloudPassMode::Impostors);
    scene.clouds->SetExposure(EXPOSURE);
    scene.clouds->AddCloud(c.particles, c.incident, c.phase, c.toSun);
    applyCamera(scene.renderer, c.camera, 0.05 * d, 3.0 * d);
    impostor = scene.render();
    const auto k = scene.clouds->GetCounters();
    EXPECT_EQ(k.impostors_drawn, 1u);
    EXPECT_EQ(k.impostors_regenerated, 1u);
    EXPECT_EQ(k.splat_clouds, 0u);
    EXPECT_EQ(k.particles_splatted, 0u);
    const int res = scene.clouds->GetCloudImpostorResolution(0);
    EXPECT_GE(res, 16);
    EXPECT_EQ(k.texture_bytes, std::uint64_t(res) * std::uint64_t(res) * 4u);
  }
  save(splats, "cloud_layer_splats.png");
  save(impostor, "cloud_layer_impostor.png");
  const std::uint8_t black[3] = { 0, 0, 0 };
  EXPECT_GT(cloudlayer::nonBackgroundFraction(splats.view(), black, 2), 0.10);
  const double psnr = cloudlayer::psnrDb(impostor.view(), splats.view());
  const auto diff = cloudlayer::compareImages(impostor.view(), splats.view(), 2);
  std::cout << "impostor vs splats: PSNR " << psnr << " dB, max " << diff.maxAbs << ", mean "
            << diff.meanAbs << "\n";
  EXPECT_GE(psnr, MIN_PSNR_IMPOSTOR_VS_SPLATS_DB);
}

TEST(CloudLayerPass, KeepsTheImpostorUntilTheEyeMovesPastTheTolerance)
{
  const TestCloud& c = testCloud();
  const double d = cameraDistance(c.camera);
  Scene scene(cloudlayer::CloudPassMode::Impostors);
  scene.clouds->SetExposure(EXPOSURE);
  scene.clouds->AddCloud(c.particles, c.incident, c.phase, c.toSun);
  applyCamera(scene.renderer, c.camera, 0.05 * d, 3.0 * d);
  scene.render();
  EXPECT_EQ(scene.clouds->GetCounters().impostors_regenerated, 1u);
  for (int i = 0; i < 3; ++i)
  {
    scene.render();
    const auto k = scene.clouds->GetCounters();
    EXPECT_EQ(k.impostors_regenerated, 0u);
    EXPECT_EQ(k.impostors_drawn, 1u);
  }
  // A sideways move: the error grows about as move * (1/d_near - 1/d_far) (ImpostorRule.h);
  // find moves giving half and twice the tolerance with the rule itself.
  const cloudlayer::CameraBasis basis = cloudlayer::cameraBasis(c.camera);
  // The pass's bounding sphere is not known here: bracket by the rule's own error on the capture
  // of a sphere around the box (its radius does not change the linear small-move law much), and
  // check the counters on both sides with a factor 4 between them.
  const double radius = c.bounds.boundingRadiusM();
  const cloudlayer::ImpostorCapture capture =
    cloudlayer::makeImpostorCapture(c.camera.eye, c.bounds.centre, radius, 64, 0);
  double move = 0.01;
  while (cloudlayer::impostorAngularErrorDeg(capture, c.camera.eye + basis.right * move) < 0.125)
  {
    move *= 1.05;
  }
  vtkCamera* camera = scene.renderer->GetActiveCamera();
  auto moveTo = [&](double m) {
    const glm::dvec3 e = c.camera.eye + basis.right * m;
    const glm::dvec3 t = c.camera.target + basis.right * m;
    camera->SetPosition(e.x, e.y, e.z);
    camera->SetFocalPoint(t.x, t.y, t.z);
  };
  moveTo(0.25 * move);
  scene.render();
  EXPECT_EQ(scene.clouds->GetCounters().impostors_regenerated, 0u) << "move " << 0.25 * move;
  moveTo(4.0 * move);
  scene.render();
  EXPECT_EQ(scene.clouds->GetCounters().impostors_regenerated, 1u) << "move " << 4.0 * move;
  scene.render();
  EXPECT_EQ(scene.clouds->GetCounters().impostors_regenerated, 0u);
  // A shading change regenerates it, and counts a reshade.
  scene.clouds->MarkCloudShadingChanged(0);
  scene.render();
  EXPECT_EQ(scene.clouds->GetCounters().impostors_regenerated, 1u);
  EXPECT_EQ(scene.clouds->GetCounters().reshades, 1u);
  EXPECT_THROW(scene.clouds->MarkCloudShadingChanged(1), cloudlayer::InputError);
}

TEST(CloudLayerPass, BudgetAndPoolLimitsDrawTheRestAsSplats)
{
  const TestCloud& c = testCloud();
  const double d = cameraDistance(c.camera);
  Scene scene(cloudlayer::CloudPassMode::Impostors);
  cloudlayer::CloudPassSettings s = pinned(cloudlayer::CloudPassMode::Impostors);
  s.regenerationPixelBudget = 1; // one capture a frame (the progress rule)
  scene.clouds->SetSettings(s);
  scene.clouds->SetExposure(EXPOSURE);
  scene.clouds->AddCloud(c.particles, c.incident, c.phase, c.toSun);
  scene.clouds->AddCloud(c.particles, c.incident, c.phase, c.toSun, { 150.0, 250.0, 60.0 });
  applyCamera(scene.renderer, c.camera, 0.05 * d, 3.0 * d);
  scene.render();
  auto k = scene.clouds->GetCounters();
  EXPECT_EQ(k.impostors_regenerated, 1u);
  EXPECT_EQ(k.impostors_drawn, 1u);
  EXPECT_EQ(k.splat_clouds, 1u); // no impostor yet, not in the budget: splats this frame
  EXPECT_EQ(k.particles_splatted, c.particles.size());
  scene.render();
  k = scene.clouds->GetCounters();
  EXPECT_EQ(k.impostors_regenerated, 1u);
  EXPECT_EQ(k.impostors_drawn, 2u);
  EXPECT_EQ(k.splat_clouds, 0u);
  scene.render();
  k = scene.clouds->GetCounters();
  EXPECT_EQ(k.impostors_regenerated, 0u);
  EXPECT_EQ(k.impostors_drawn, 2u);

  // A pool with room for one 64-texel texture: the other cloud stays splats, bytes <= cap.
  s.regenerationPixelBudget = 512 * 512;
  s.minImpostorResolution = s.maxImpostorResolution = 64;
  s.textureMemoryCapBytes = 64 * 64 * 4;
  scene.clouds->SetSettings(s);
  for (int frame = 0; frame < 3; ++frame)
  {
    scene.render();
    k = scene.clouds->GetCounters();
    EXPECT_EQ(k.impostors_drawn, 1u);
    EXPECT_EQ(k.splat_clouds, 1u);
    EXPECT_LE(k.texture_bytes, s.textureMemoryCapBytes);
  }
  cloudlayer::CloudPassSettings bad = s;
  bad.impostorToleranceDeg = -1.0;
  EXPECT_THROW(scene.clouds->SetSettings(bad), cloudlayer::InputError);
  EXPECT_EQ(scene.clouds->GetSettings().impostorToleranceDeg, s.impostorToleranceDeg);
}

// (c'') With the default 0.5 s cross-fade: a cloud that waited for the budget as splats appears
// as its impostor at once when captured (no fade from the splats: the fade belongs to a switch
// across the switch distance, CloudDrawMode.h), and the frame agrees with the one where both
// impostors exist (the bound of (a)).
TEST(CloudLayerPass, ACloudThatWaitedForTheBudgetIsNotFadedIn)
{
  const TestCloud& c = testCloud();
  const double d = cameraDistance(c.camera);
  Scene scene(cloudlayer::CloudPassMode::Auto);
  cloudlayer::CloudPassSettings s = pinned(cloudlayer::CloudPassMode::Auto);
  s.regenerationPixelBudget = 1; // one capture a frame (the progress rule)
  s.crossFadeSeconds = cloudlayer::DEFAULT_CROSS_FADE_SECONDS;
  scene.clouds->SetSettings(s);
  scene.clouds->SetExposure(EXPOSURE);
  scene.clouds->AddCloud(c.particles, c.incident, c.phase, c.toSun);
  scene.clouds->AddCloud(c.particles, c.incident, c.phase, c.toSun, { 150.0, 250.0, 60.0 });
  applyCamera(scene.renderer, c.camera, 0.05 * d, 3.0 * d);
  ASSERT_GT(cloudlayer::DEFAULT_CROSS_FADE_SECONDS, 2.0 / 30.0); // a fade would span the frames
  scene.render();
  auto k = scene.clouds->GetCounters();
  ASSERT_EQ(k.impostors_regenerated, 1u);
  EXPECT_EQ(k.impostors_drawn, 1u);
  EXPECT_EQ(k.splat_clouds, 1u); // waiting for the budget: splats, weight 1
  const gltest::Image captured = scene.render();
  k = scene.clouds->GetCounters();
  EXPECT_EQ(k.impostors_regenerated, 1u);
  EXPECT_EQ(k.impostors_drawn, 2u);
  EXPECT_EQ(k.splat_clouds, 0u); // no cross-fade: no splats left
  EXPECT_EQ(k.particles_splatted, 0u);
  const gltest::Image settled = scene.render();
  k = scene.clouds->GetCounters();
  EXPECT_EQ(k.impostors_regenerated, 0u);
  EXPECT_EQ(k.splat_clouds, 0u);
  const double psnr = cloudlayer::psnrDb(captured.view(), settled.view());
  std::cout << "frame of the capture vs the next: PSNR " << psnr << " dB\n";
  EXPECT_GE(psnr, MIN_PSNR_IMPOSTOR_VS_SPLATS_DB);
}

// (c') A stale impostor waiting for the budget after an exposure change. Each capture holds the
// exposed colours of its frame (ImpostorExposure.h); when the exposure changes, every impostor
// is stale and the budget (one capture a frame here) serves the cloud without an impostor first,
// so the other cloud's old capture is drawn for that frame. Its frame is compared with the same
// frame where that capture was made at the frame's own exposure (fresh), and with the splats.
// Measured on llvmpipe (Mesa 22.3.6), EGL and OSMesa: drawn unscaled (before the fix) the stale
// frame was 23.5 / 27.0 / 30.2 dB against the fresh one for captures at 1/2, 2/3 and 5/4 of the
// exposure (25.1 / 29.2 / 26.5 dB against the splats); scaled by exposure / capture exposure it
// is 46.9 / 47.8 / 46.4 dB (max 18 / 17 / 36 levels: 8-bit rounding scaled up, texels clipped
// in the capture at 5/4). The bound, 40 dB, lies between. Against the splats the two overlapping
// clouds' impostors (a layer each) already lose to the splats sorted together (fresh: 32.8 dB),
// so that comparison is bounded relative to the fresh frame: at most 1 dB less (scaled: 0.5,
// 0.3, -0.6 dB less).
constexpr double MIN_PSNR_STALE_VS_FRESH_DB = 40.0;
constexpr double MAX_PSNR_LOSS_STALE_VS_SPLATS_DB = 1.0;

TEST(CloudLayerPass, StaleExposureImpostorWaitingForTheBudgetAgreesWithTheFreshOne)
{
  const TestCloud& c = testCloud();
  const double d = cameraDistance(c.camera);
  const glm::dvec3 offset{ 150.0, 250.0, 60.0 };
  gltest::Image splats;
  {
    Scene scene(cloudlayer::CloudPassMode::Splats);
    scene.clouds->SetExposure(EXPOSURE);
    scene.clouds->AddCloud(c.particles, c.incident, c.phase, c.toSun);
    scene.clouds->AddCloud(c.particles, c.incident, c.phase, c.toSun, offset);
    applyCamera(scene.renderer, c.camera, 0.05 * d, 3.0 * d);
    splats = scene.render();
  }
  // The second frame after a first one at captureExposure, drawn at EXPOSURE.
  auto secondFrame = [&](double captureExposure) {
    Scene scene(cloudlayer::CloudPassMode::Impostors);
    cloudlayer::CloudPassSettings s = pinned(cloudlayer::CloudPassMode::Impostors);
    s.regenerationPixelBudget = 1; // one capture a frame (the progress rule)
    scene.clouds->SetSettings(s);
    scene.clouds->SetExposure(captureExposure);
    scene.clouds->AddCloud(c.particles, c.incident, c.phase, c.toSun);
    scene.clouds->AddCloud(c.particles, c.incident, c.phase, c.toSun, offset);
    applyCamera(scene.renderer, c.camera, 0.05 * d, 3.0 * d);
    scene.render(); // the nearer cloud captured at captureExposure, the other one splats
    auto k = scene.clouds->GetCounters();
    EXPECT_EQ(k.impostors_regenerated, 1u);
    EXPECT_EQ(k.splat_clouds, 1u);
    scene.clouds->SetExposure(EXPOSURE);
    const gltest::Image image = scene.render();
    k = scene.clouds->GetCounters();
    // The cloud without an impostor was captured; the other one (stale if the exposure changed)
    // waited and was drawn.
    EXPECT_EQ(k.impostors_regenerated, 1u);
    EXPECT_EQ(k.impostors_drawn, 2u);
    EXPECT_EQ(k.splat_clouds, 0u);
    return image;
  };
  const gltest::Image fresh = secondFrame(EXPOSURE);
  const double freshVsSplats = cloudlayer::psnrDb(fresh.view(), splats.view());
  std::cout << "fresh impostors vs splats: PSNR " << freshVsSplats << " dB\n";
  save(fresh, "cloud_layer_fresh_exposure.png");
  for (const double captureExposure : { 0.5 * EXPOSURE, 2.0 * EXPOSURE / 3.0, 1.25 * EXPOSURE })
  {
    const gltest::Image stale = secondFrame(captureExposure);
    save(stale, "cloud_layer_stale_exposure_" + std::to_string(int(captureExposure)) + ".png");
    const double psnr = cloudlayer::psnrDb(stale.view(), fresh.view());
    const auto diff = cloudlayer::compareImages(stale.view(), fresh.view(), 2);
    const double vsSplats = cloudlayer::psnrDb(stale.view(), splats.view());
    std::cout << "impostor captured at exposure " << captureExposure << ", drawn at " << EXPOSURE
              << ": vs fresh PSNR " << psnr << " dB, max " << diff.maxAbs << ", mean "
              << diff.meanAbs << "; vs splats " << vsSplats << " dB\n";
    EXPECT_GE(psnr, MIN_PSNR_STALE_VS_FRESH_DB) << "capture exposure " << captureExposure;
    EXPECT_GE(vsSplats, freshVsSplats - MAX_PSNR_LOSS_STALE_VS_SPLATS_DB)
      << "capture exposure " << captureExposure;
  }
}

namespace
{
bool isPlate(const gltest::Image& image, std::size_t p);

struct GLStateSnapshot
{
  GLboolean blend = 0, depthTest = 0, cull = 0, depthMask = 0, scissor = 0;
  GLint depthFunc = 0, srcRgb = 0, dstRgb = 0, srcAlpha = 0, dstAlpha = 0, eqRgb = 0, eqAlpha = 0;
  GLint program = 0, vao = 0, arrayBuffer = 0, drawFbo = 0, readFbo = 0, activeTexture = 0;
  GLint viewport[4] = { 0, 0, 0, 0 };
  GLfloat clear[4] = { 0, 0, 0, 0 };
  bool cacheBlend = false, cacheDepthTest = false, cacheCull = false;
  vtkShaderProgram* cacheProgram = nullptr;

  static GLStateSnapshot take(vtkOpenGLRenderWindow* win)
  {
    GLStateSnapshot s;
    s.blend = glIsEnabled(GL_BLEND);
    s.depthTest = glIsEnabled(GL_DEPTH_TEST);
    s.cull = glIsEnabled(GL_CULL_FACE);
    s.scissor = glIsEnabled(GL_SCISSOR_TEST);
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
    glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &s.drawFbo);
    glGetIntegerv(GL_READ_FRAMEBUFFER_BINDING, &s.readFbo);
    glGetIntegerv(GL_ACTIVE_TEXTURE, &s.activeTexture);
    glGetIntegerv(GL_VIEWPORT, s.viewport);
    glGetFloatv(GL_COLOR_CLEAR_VALUE, s.clear);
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

// The GL state after a Render (`a`) is the one before it (`b`), VTK's state cache agrees with
// it, and no GL error is pending.
void expectStateAsFound(const GLStateSnapshot& b, const GLStateSnapshot& a)
{
  EXPECT_EQ(a.blend, b.blend);
  EXPECT_EQ(a.depthTest, b.depthTest);
  EXPECT_EQ(a.cull, b.cull);
  EXPECT_EQ(a.scissor, b.scissor);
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
  EXPECT_EQ(a.drawFbo, b.drawFbo);
  EXPECT_EQ(a.readFbo, b.readFbo);
  EXPECT_EQ(a.activeTexture, b.activeTexture);
  for (int i = 0; i < 4; ++i)
  {
    EXPECT_EQ(a.viewport[i], b.viewport[i]);
    EXPECT_EQ(a.clear[i], b.clear[i]);
  }
  EXPECT_EQ(a.cacheProgram, b.cacheProgram);
  EXPECT_EQ(a.cacheBlend, a.blend == GL_TRUE);
  EXPECT_EQ(a.cacheDepthTest, a.depthTest == GL_TRUE);
  EXPECT_EQ(a.cacheCull, a.cull == GL_TRUE);
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}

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

TEST(CloudLayerPass, LeavesTheGLStateAsFound)
{
  for (const double scale : { 1.0, 0.5 }) // direct splats, and through the offscreen target
  {
  SCOPED_TRACE(scale);
  const TestCloud& c = testCloud();
  vtkNew<vtkRenderer> renderer;
  gContext->renderWindow()->AddRenderer(renderer);
  vtkNew<vtkRenderStepsPass> steps;
  vtkNew<vtkCloudLayerPass> clouds;
  cloudlayer::CloudPassSettings settings = pinned(cloudlayer::CloudPassMode::Impostors);
  settings.nearOffscreenScale = scale;
  clouds->SetSettings(settings);
  clouds->SetTranslucentPass(steps->GetTranslucentPass());
  vtkNew<StateProbePass> probe;
  probe->delegate = clouds.Get();
  steps->SetTranslucentPass(probe);
  renderer->SetPass(steps);
  const double d = cameraDistance(c.camera);
  renderer->AddActor(plate(c.camera.eye + glm::normalize(c.camera.target - c.camera.eye) * (2.0 * d), d, d));
  clouds->AddCloud(c.particles, c.incident, c.phase, c.toSun);
  // A second cloud the camera is inside: drawn as splats (the eye within its sphere).
  clouds->AddCloud(c.particles, c.incident, c.phase, c.toSun, c.camera.eye - c.bounds.centre);
  applyCamera(renderer, c.camera, 0.05 * d, 3.0 * d);
  for (int frame = 0; frame < 3; ++frame) // a capture frame, then kept impostors
  {
    gContext->renderWindow()->Render();
    gContext->finish();
    ASSERT_EQ(probe->renders, frame + 1);
    const auto k = clouds->GetCounters();
    EXPECT_EQ(k.impostors_drawn, 1u);
    EXPECT_EQ(k.splat_clouds, 1u);
    EXPECT_EQ(k.impostors_regenerated, frame == 0 ? 1u : 0u);
    expectStateAsFound(probe->before, probe->after);
  }
  gContext->renderWindow()->RemoveRenderer(renderer);
  }
}

// The near offscreen target: splat clouds drawn at half / quarter resolution and composited
// back agree with the full-resolution reference within the stated PSNR, keep the depth test
// against the opaque scene (a plate in front still hides the cloud but for its blurred edge).
// Measured on llvmpipe (Mesa 22.3.6), EGL: half 45.3 dB, quarter 40.2 dB; bounds 5 dB below.
constexpr double MIN_PSNR_HALF_RES_DB = 40.0;
constexpr double MIN_PSNR_QUARTER_RES_DB = 35.0;

TEST(CloudLayerPass, NearOffscreenTargetAgreesWithFullResolution)
{
  const TestCloud& c = testCloud();
  const double d = cameraDistance(c.camera);
  const glm::dvec3 forward = glm::normalize(c.camera.target - c.camera.eye);
  const cloudlayer::CameraBasis basis = cloudlayer::cameraBasis(c.camera);
  auto actor = plate(c.camera.eye + forward * (0.5 * d) - basis.right * (0.5 * d), d, 2.0 * d);
  gltest::Image images[3];
  gltest::Image plateOnly;
  const double scales[3] = { 1.0, 0.5, 0.25 };
  for (int i = 0; i < 3; ++i)
  {
    // Auto with a switch distance that makes the cloud a near (splat) cloud: mode splats, the
    // reference, ignores the scale.
    Scene scene(cloudlayer::CloudPassMode::Auto);
    cloudlayer::CloudPassSettings s = pinned(cloudlayer::CloudPassMode::Auto);
    s.switchDistanceM = 1.0e5;
    s.nearOffscreenScale = scales[i];
    scene.clouds->SetSettings(s);
    scene.clouds->SetExposure(EXPOSURE);
    scene.renderer->AddActor(actor);
    applyCamera(scene.renderer, c.camera, 0.05 * d, 3.0 * d);
    if (i == 0)
    {
      plateOnly = scene.render();
    }
    scene.clouds->AddCloud(c.particles, c.incident, c.phase, c.toSun);
    images[i] = scene.render();
    EXPECT_EQ(scene.clouds->GetCounters().particles_splatted, c.particles.size());
    EXPECT_EQ(scene.clouds->GetCounters().splat_clouds, 1u);
    save(images[i], "cloud_layer_offscreen_" + std::to_string(i) + ".png");
  }
  const double half = cloudlayer::psnrDb(images[1].view(), images[0].view());
  const double quarter = cloudlayer::psnrDb(images[2].view(), images[0].view());
  // Plate pixels away from its edge (3 pixels at quarter resolution: 12 full pixels) unchanged.
  int inner = 0, changed = 0;
  for (int y = 0; y < SIZE; ++y)
  {
    for (int x = 0; x < SIZE; ++x)
    {
      bool interior = true;
      for (int dy = -12; dy <= 12 && interior; dy += 12)
      {
        for (int dx = -12; dx <= 12 && interior; dx += 12)
        {
          const int xx = std::clamp(x + dx, 0, SIZE - 1), yy = std::clamp(y + dy, 0, SIZE - 1);
          interior = isPlate(plateOnly, std::size_t(yy * SIZE + xx) * 3);
        }
      }
      if (!interior)
      {
        continue;
      }
      ++inner;
      const std::size_t p = std::size_t(y * SIZE + x) * 3;
      changed += images[2].rgb[p] != plateOnly.rgb[p] || images[2].rgb[p + 2] != plateOnly.rgb[p + 2];
    }
  }
  std::cout << "offscreen target vs full resolution: half " << half << " dB, quarter " << quarter
            << " dB; plate interior " << inner << " px, changed at quarter " << changed << "\n";
  EXPECT_GE(half, MIN_PSNR_HALF_RES_DB);
  EXPECT_GE(quarter, MIN_PSNR_QUARTER_RES_DB);
  EXPECT_GT(inner, SIZE * SIZE / 8);
  EXPECT_EQ(changed, 0);
}

// (e) The camera flies straight at the cloud (2.67 m a frame: 80 m/s at 30 frames/s) from 400 m
// to 100 m from its bounds, then back out into the hysteresis band and about in it. Measured on
// llvmpipe (Mesa 22.3.6), EGL: the frame at the switch changes by 0.71 levels mean against the
// one before (0.41 with the 0.5 s fade), the largest change within 3 frames before and 20 after
// it 0.80 (0.85 with the fade: the splats' own motion once faded in), while the motion
// alone changes frames by up to 0.59 before and 0.68 after the switch (splats follow the motion
// every frame, an impostor only at a capture); an impostor captured 80 m further out (before the
// parallax term of ImpostorRule.h) jumped 3.9. The bound: the largest motion-only change plus
// half as much again (a switch may add about as much as half a frame's motion).
constexpr double MAX_SWITCH_JUMP_MEAN_LEVELS = 1.0; // mean |frame - previous frame| at the switch

TEST(CloudLayerPass, CrossingTheSwitchDistanceDoesNotPopAndHysteresisHolds)
{
  double switchChange[2] = { 0.0, 0.0 };
  for (const double fadeSeconds : { 0.0, 0.5 }) // an instant switch, and a cross-fade
  {
  SCOPED_TRACE(fadeSeconds);
  const TestCloud& c = testCloud();
  Scene scene(cloudlayer::CloudPassMode::Auto);
  cloudlayer::CloudPassSettings fadeSettings = pinned(cloudlayer::CloudPassMode::Auto);
  fadeSettings.crossFadeSeconds = fadeSeconds;
  scene.clouds->SetSettings(fadeSettings);
  scene.clouds->SetExposure(EXPOSURE);
  scene.clouds->AddCloud(c.particles, c.incident, c.phase, c.toSun);
  const glm::dvec3 centre = c.bounds.centre;
  const glm::dvec3 back = glm::normalize(c.camera.eye - c.camera.target);
  vtkCamera* camera = scene.renderer->GetActiveCamera();
  camera->SetViewAngle(60.0);
  camera->SetViewUp(0.0, 0.0, 1.0);
  // The distance along `back` from the centre at which the eye is `sd` metres from the bounds.
  auto alongFor = [&](double sd) {
    double lo = 0.0, hi = 1.0e5;
    for (int i = 0; i < 100; ++i)
    {
      const double mid = 0.5 * (lo + hi);
      (c.bounds.signedDistance(centre + back * mid) < sd ? lo : hi) = mid;
    }
    return 0.5 * (lo + hi);
  };
  auto place = [&](double along) {
    const glm::dvec3 e = centre + back * along;
    camera->SetPosition(e.x, e.y, e.z);
    camera->SetFocalPoint(centre.x, centre.y, centre.z);
    camera->SetClippingRange(1.0, along + 4.0 * c.bounds.boundingRadiusM());
  };
  const double step = 80.0 / 30.0;
  gltest::Image previous;
  std::vector<double> diffs;
  std::vector<cloudlayer::CloudDrawMode> modes;
  double switchAlong = 0.0;
  int switchFrame = -1;
  const double start = alongFor(400.0), end = alongFor(100.0);
  int frame = 0;
  for (double along = start; along >= end; along -= step, ++frame)
  {
    place(along);
    const gltest::Image image = scene.render();
    modes.push_back(scene.clouds->GetCloudDrawMode(0));
    if (frame > 0)
    {
      diffs.push_back(meanAbs(image, previous));
      if (switchFrame < 0 && modes.back() == cloudlayer::CloudDrawMode::Splats)
      {
        switchFrame = frame;
        switchAlong = along;
        save(previous, "cloud_layer_switch_before.png");
        save(image, "cloud_layer_switch_after.png");
      }
    }
    previous = image;
  }
  ASSERT_GT(switchFrame, 0) << "never switched to splats";
  EXPECT_NEAR(c.bounds.signedDistance(centre + back * switchAlong), 200.0, step + 1.0);
  // The pop an instant switch would make: impostor vs splats at the switch eye.
  gltest::Image popSplats, popImpostor;
  gContext->renderWindow()->RemoveRenderer(scene.renderer);
  {
    Scene s2(cloudlayer::CloudPassMode::Splats);
    s2.clouds->SetExposure(EXPOSURE);
    s2.clouds->AddCloud(c.particles, c.incident, c.phase, c.toSun);
    place(switchAlong);
    s2.renderer->GetActiveCamera()->DeepCopy(camera);
    popSplats = s2.render();
  }
  {
    Scene s3(cloudlayer::CloudPassMode::Impostors);
    s3.clouds->SetExposure(EXPOSURE);
    s3.clouds->AddCloud(c.particles, c.incident, c.phase, c.toSun);
    s3.renderer->GetActiveCamera()->DeepCopy(camera);
    popImpostor = s3.render();
  }
  gContext->renderWindow()->AddRenderer(scene.renderer);
  const double pop = meanAbs(popSplats, popImpostor);
  const std::size_t from = std::size_t(std::max(0, switchFrame - 3));
  const std::size_t to = std::min(diffs.size(), std::size_t(switchFrame + 20)); // 0.5 s fade = 15 frames
  double jump = 0.0;
  for (std::size_t i = from; i < to; ++i)
  {
    jump = std::max(jump, diffs[i]);
  }
  if (std::getenv("CLOUDLAYER_TEST_VERBOSE"))
  {
    for (std::size_t i = 0; i < diffs.size(); ++i)
    {
      std::cout << "frame " << i + 1 << " diff " << diffs[i] << " mode "
                << cloudlayer::cloudDrawModeName(modes[i + 1]) << "\n";
    }
  }
  double motion = 0.0; // the largest change of a frame away from the switch (the motion itself)
  for (std::size_t i = 0; i + 5 < from; ++i)
  {
    motion = std::max(motion, diffs[i]);
  }
  std::cout << "fade " << fadeSeconds << " s: switch at frame " << switchFrame << ": mean jump around it " << jump
            << " levels (motion alone up to " << motion << "), instant switch would be " << pop
            << " (PSNR " << cloudlayer::psnrDb(popImpostor.view(), popSplats.view()) << " dB)\n";
  EXPECT_LE(jump, MAX_SWITCH_JUMP_MEAN_LEVELS);
  switchChange[fadeSeconds > 0.0] = diffs[std::size_t(switchFrame - 1)];

  // Hysteresis: back out into the band (225 m) and about in it: stays splats; past 250 m back.
  for (int i = 0; i < 40; ++i)
  {
    place(alongFor(225.0 + 20.0 * std::sin(0.7 * i)));
    scene.render();
    EXPECT_EQ(scene.clouds->GetCloudDrawMode(0), cloudlayer::CloudDrawMode::Splats) << i;
  }
  place(alongFor(260.0));
  scene.render();
  EXPECT_EQ(scene.clouds->GetCloudDrawMode(0), cloudlayer::CloudDrawMode::Impostor);
  for (int i = 0; i < 40; ++i)
  {
    place(alongFor(225.0 + 20.0 * std::sin(0.7 * i)));
    scene.render();
    EXPECT_EQ(scene.clouds->GetCloudDrawMode(0), cloudlayer::CloudDrawMode::Impostor) << i;
  }
  }
  // The fade lowers the change of the switch frame (measured 0.71 -> 0.41 levels).
  std::cout << "change of the switch frame: instant " << switchChange[0] << ", fade "
            << switchChange[1] << "\n";
  EXPECT_LT(switchChange[1], switchChange[0]);
}

namespace
{
struct DepthImages
{
  gltest::Image plateOnly;
  gltest::Image cloudOnly;
  gltest::Image both;
};

DepthImages renderWithPlate(double alongView)
{
  const TestCloud& c = testCloud();
  const double d = cameraDistance(c.camera);
  const glm::dvec3 forward = glm::normalize(c.camera.target - c.camera.eye);
  const cloudlayer::CameraBasis basis = cloudlayer::cameraBasis(c.camera);
  DepthImages images;
  const glm::dvec3 centre = c.camera.eye + forward * (alongView * d) - basis.right * (0.5 * d);
  auto actor = plate(centre, 1.0 * d, 2.0 * d);
  {
    Scene scene(cloudlayer::CloudPassMode::Impostors);
    scene.clouds->SetExposure(EXPOSURE);
    scene.renderer->AddActor(actor);
    applyCamera(scene.renderer, c.camera, 0.05 * d, 3.0 * d);
    images.plateOnly = scene.render();
    scene.clouds->AddCloud(c.particles, c.incident, c.phase, c.toSun);
    images.both = scene.render();
    EXPECT_EQ(scene.clouds->GetCounters().impostors_drawn, 1u);
  }
  {
    Scene scene(cloudlayer::CloudPassMode::Impostors);
    scene.clouds->SetExposure(EXPOSURE);
    scene.clouds->AddCloud(c.particles, c.incident, c.phase, c.toSun);
    applyCamera(scene.renderer, c.camera, 0.05 * d, 3.0 * d);
    images.cloudOnly = scene.render();
  }
  return images;
}

bool isPlate(const gltest::Image& image, std::size_t p)
{
  return image.rgb[p + 2] > 100;
}
} // namespace

TEST(CloudLayerPass, OpaqueObjectInFrontHidesTheImpostor)
{
  const DepthImages im = renderWithPlate(0.5);
  save(im.both, "cloud_layer_plate_front.png");
  int platePixels = 0, changedUnderPlate = 0, cloudBesidePlate = 0;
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
  EXPECT_EQ(changedUnderPlate, 0);
  EXPECT_GT(cloudBesidePlate, SIZE * SIZE / 20);
}

TEST(CloudLayerPass, ImpostorCoversAnOpaqueObjectBehindIt)
{
  const DepthImages im = renderWithPlate(2.0);
  save(im.both, "cloud_layer_plate_behind.png");
  int overlap = 0, covered = 0;
  for (std::size_t p = 0; p < im.both.rgb.size(); p += 3)
  {
    const bool cloud = im.cloudOnly.rgb[p] > 20 || im.cloudOnly.rgb[p + 1] > 20;
    if (isPlate(im.plateOnly, p) && cloud)
    {
      ++overlap;
      bool changed = false;
      for (std::size_t k = 0; k < 3; ++k)
      {
        changed = changed || std::abs(int(im.both.rgb[p + k]) - int(im.plateOnly.rgb[p + k])) > 3;
      }
      covered += changed;
    }
  }
  EXPECT_GT(overlap, SIZE * SIZE / 40);
  EXPECT_GT(covered, overlap * 9 / 10);
}

// The near fade (NearSplatFade.h): with the camera inside the cloud, particles near it are
// skipped or faded (fewer drawn, a darker veil in front); off (0, the default) all are drawn.
TEST(CloudLayerPass, NearFadeSkipsTheParticlesAtTheCamera)
{
  const TestCloud& c = testCloud();
  Scene scene(cloudlayer::CloudPassMode::Auto);
  scene.clouds->SetExposure(EXPOSURE);
  scene.clouds->AddCloud(c.particles, c.incident, c.phase, c.toSun);
  vtkCamera* camera = scene.renderer->GetActiveCamera();
  const glm::dvec3 e = c.bounds.centre;
  const glm::dvec3 t = e + glm::normalize(c.camera.target - c.camera.eye) * 100.0;
  camera->SetPosition(e.x, e.y, e.z);
  camera->SetFocalPoint(t.x, t.y, t.z);
  camera->SetViewUp(0, 0, 1);
  camera->SetViewAngle(60.0);
  camera->SetClippingRange(1.0, 5000.0);
  const gltest::Image full = scene.render();
  const auto all = scene.clouds->GetCounters();
  EXPECT_EQ(all.splat_clouds, 1u);
  EXPECT_EQ(all.particles_splatted, c.particles.size());
  cloudlayer::CloudPassSettings s = pinned(cloudlayer::CloudPassMode::Auto);
  s.nearFadeDistanceM = 100.0;
  scene.clouds->SetSettings(s);
  const gltest::Image faded = scene.render();
  const auto some = scene.clouds->GetCounters();
  std::cout << "inside, near fade 100 m: " << some.particles_splatted << " of "
            << c.particles.size() << " particles drawn, PSNR against no fade "
            << cloudlayer::psnrDb(faded.view(), full.view()) << " dB\n";
  save(full, "cloud_layer_inside_full.png");
  save(faded, "cloud_layer_inside_faded.png");
  EXPECT_LT(some.particles_splatted, all.particles_splatted);
  EXPECT_GT(some.particles_splatted, 0u);
  EXPECT_LT(cloudlayer::psnrDb(faded.view(), full.view()), cloudlayer::PSNR_CAP_DB);
}

namespace
{
std::size_t residentBytes()
{
  std::ifstream statm("/proc/self/statm");
  std::size_t size = 0, resident = 0;
  statm >> size >> resident;
  return resident * std::size_t(sysconf(_SC_PAGESIZE));
}
} // namespace

// Slow tier (gl_cloud_layer_soak_*): 5,000 frames of a camera circling a ring of clouds, so that
// clouds leave and re-enter the view, with a pool cap that forces evictions and a camera that
// crosses clouds' switch distance: the GL textures stay within the cap and the resident memory
// does not grow (after 500 frames of warm-up, at most 4 MiB more: allocator noise; a leak of one
// capture's instances a frame would add 180 MiB).
TEST(CloudLayerPassSlow, FiveThousandFramesDoNotGrow)
{
  // A small cloud (300 particles) keeps the 5,000 frames to a few minutes on llvmpipe.
  TestCloud c = testCloud();
  {
    cloudlayer::CloudBuildOptions options;
    options.type = cloudlayer::CloudType::CumulusHumilis;
    options.seed = 11;
    options.particleCount = 300;
    c.particles = cloudlayer::buildCloud(options);
    cloudlayer::ForwardScatteringSettings settings;
    settings.phase = c.phase;
    c.incident = cloudlayer::computeForwardScattering(c.particles, c.toSun, settings).incident;
  }
  Scene scene(cloudlayer::CloudPassMode::Auto);
  cloudlayer::CloudPassSettings s = pinned(cloudlayer::CloudPassMode::Auto);
  s.textureMemoryCapBytes = 6 * 128 * 128 * 4;
  s.maxImpostorResolution = 128;
  s.outOfViewFrames = 20;
  scene.clouds->SetSettings(s);
  scene.clouds->SetExposure(EXPOSURE);
  const int ring = 12;
  const double radius = 3000.0;
  for (int k = 0; k < ring; ++k)
  {
    const double a = 2.0 * 3.14159265358979323846 * k / ring;
    scene.clouds->AddCloud(c.particles, c.incident, c.phase, c.toSun,
      { radius * std::cos(a), radius * std::sin(a), 0.0 });
  }
  vtkCamera* camera = scene.renderer->GetActiveCamera();
  camera->SetViewAngle(50.0);
  camera->SetViewUp(0, 0, 1);
  std::size_t baseline = 0;
  std::size_t maxTextures = 0;
  std::uint64_t regenerated = 0, splatFrames = 0;
  for (int frame = 0; frame < 5000; ++frame)
  {
    // On the ring's circle (through the clouds), looking along it: clouds approach, are crossed
    // and pass behind.
    const double a = 2.0 * 3.14159265358979323846 * frame / 900.0;
    const glm::dvec3 e{ radius * std::cos(a), radius * std::sin(a), 300.0 };
    const glm::dvec3 t{ radius * std::cos(a + 0.3), radius * std::sin(a + 0.3), 300.0 };
    camera->SetPosition(e.x, e.y, e.z);
    camera->SetFocalPoint(t.x, t.y, t.z);
    camera->SetClippingRange(1.0, 10000.0);
    gContext->renderWindow()->Render();
    const auto k = scene.clouds->GetCounters();
    ASSERT_LE(k.texture_bytes, s.textureMemoryCapBytes) << frame;
    maxTextures = std::max(maxTextures, scene.clouds->GetNumberOfTextures());
    regenerated += k.impostors_regenerated;
    splatFrames += k.splat_clouds > 0;
    if (frame == 500)
    {
      gContext->finish();
      baseline = residentBytes();
    }
  }
  gContext->finish();
  const std::size_t end = residentBytes();
  std::cout << "5000 frames: " << regenerated << " captures, " << splatFrames
            << " frames with splat clouds, at most " << maxTextures << " textures, resident "
            << baseline / 1024 << " KiB at frame 500, " << end / 1024 << " KiB at the end\n";
  EXPECT_LE(maxTextures, 6u);
  EXPECT_GT(regenerated, 100u); // the pool and the rule did work
  EXPECT_GT(splatFrames, 100u); // and the fly-through switch
  EXPECT_LE(end, baseline + (4u << 20));
}

TEST(CloudLayerPass, InstallIntoChainsVtksTranslucentPassOnce)
{
  vtkNew<vtkRenderer> renderer;
  vtkNew<vtkCloudLayerPass> clouds;
  clouds->InstallInto(renderer);
  auto* steps = vtkRenderStepsPass::SafeDownCast(renderer->GetPass());
  ASSERT_NE(steps, nullptr);
  EXPECT_EQ(steps->GetTranslucentPass(), clouds.Get());
  vtkRenderPass* delegate = clouds->GetTranslucentPass();
  ASSERT_NE(delegate, nullptr);
  clouds->InstallInto(renderer);
  EXPECT_EQ(steps->GetTranslucentPass(), clouds.Get());
  EXPECT_EQ(clouds->GetTranslucentPass(), delegate);
}

// Goldens (#7's tests; tests/baselines/cloud_layer_*.png, gltest::matchesGolden): the pass's
// output pinned for a field seen from outside (impostors) and for the camera inside a cloud
// (splats through the quarter-resolution offscreen target, the default path). Settings are
// pinned explicitly. Thresholds: the same Mesa (llvmpipe) renders both backends alike to a
// level or two (gl_backends_agree); another CPU's llvmpipe code paths round a few pixels of a
// blended particle stack differently, so a max of 24 levels, and a mean under half a level,
// which a moved quad, a wrong exposure or a lost cloud each exceed many times over.
constexpr gltest::GoldenThresholds CLOUD_GOLDEN{ 24, 0.5 };

struct GoldenField
{
  std::vector<cloudlayer::Particles> particles;
  std::vector<std::vector<glm::vec3>> incident;
  std::vector<glm::dvec3> origin;
};

// Five humilis 1.2 to 3 km north of the camera, spread east-west, lit from the south-east.
const GoldenField& goldenField()
{
  static const GoldenField field = [] {
    GoldenField f;
    const glm::dvec3 toSun = glm::normalize(glm::dvec3(0.6, -0.5, 0.6));
    cloudlayer::ForwardScatteringSettings settings;
    settings.phase = cloudlayer::PhaseFunction::cloudDroplets();
    const glm::dvec3 origins[5] = { { -1100.0, 2600.0, 0.0 }, { 900.0, 3000.0, 100.0 },
      { -200.0, 2000.0, -50.0 }, { 500.0, 1400.0, -150.0 }, { -600.0, 1200.0, 80.0 } };
    for (int k = 0; k < 5; ++k)
    {
      cloudlayer::CloudBuildOptions options;
      options.type = cloudlayer::CloudType::CumulusHumilis;
      options.seed = std::uint64_t(21 + k);
      options.particleCount = 800;
      f.particles.push_back(cloudlayer::buildCloud(options));
      f.incident.push_back(
        cloudlayer::computeForwardScattering(f.particles.back(), toSun, settings).incident);
      f.origin.push_back(origins[k]);
    }
    return f;
  }();
  return field;
}

// The eye pass as the scenes run it: the default octaves and a clear sky's ambient (the
// accuracy study's), exposure 8; without them a cloud seen from the sun's side is near black.
constexpr double GOLDEN_EXPOSURE = 8.0;

cloudlayer::EyeScatteringSettings goldenEyeSettings()
{
  cloudlayer::EyeScatteringSettings eye;
  eye.multipleScattering = cloudlayer::MultipleScatteringOctaves{};
  eye.ambientRadiance = { 0.03f, 0.04f, 0.06f };
  return eye;
}

void addGoldenField(vtkCloudLayerPass* pass)
{
  const GoldenField& f = goldenField();
  const glm::dvec3 toSun = glm::normalize(glm::dvec3(0.6, -0.5, 0.6));
  for (std::size_t i = 0; i < f.particles.size(); ++i)
  {
    const int index = pass->AddCloud(
      f.particles[i], f.incident[i], cloudlayer::PhaseFunction::cloudDroplets(), toSun, f.origin[i]);
    pass->SetCloudEyeSettings(index, goldenEyeSettings());
  }
}

TEST(CloudLayerPassGolden, FieldFromOutside)
{
  Scene scene(cloudlayer::CloudPassMode::Auto);
  scene.renderer->SetBackground(0.25, 0.4, 0.65);
  scene.clouds->SetExposure(GOLDEN_EXPOSURE);
  addGoldenField(scene.clouds);
  cloudlayer::PinholeCamera camera;
  camera.eye = { 0.0, 0.0, -100.0 };
  camera.target = { 0.0, 1000.0, 0.0 };
  camera.up = { 0.0, 0.0, 1.0 };
  camera.fovYDeg = 60.0;
  applyCamera(scene.renderer, camera, 1.0, 10000.0);
  gltest::Image image;
  for (int frame = 0; frame < 4; ++frame) // the budget captures every impostor by frame 4
  {
    image = scene.render();
  }
  const cloudlayer::CloudPassCounters k = scene.clouds->GetCounters();
  EXPECT_EQ(k.impostors_drawn, 5u);
  EXPECT_EQ(k.splat_clouds, 0u);
  EXPECT_EQ(k.impostors_regenerated, 0u); // a static eye keeps them
  const std::uint8_t sky[3] = { 64, 102, 166 };
  const double cover = cloudlayer::nonBackgroundFraction(image.view(), sky, 8);
  std::cout << "field from outside: " << 100.0 * cover << "% of the frame is cloud\n";
  EXPECT_GT(cover, 0.05);
  EXPECT_TRUE(gltest::matchesGolden(image, "cloud_layer_field_outside", CLOUD_GOLDEN, gOut));
}

TEST(CloudLayerPassGolden, CameraInsideACloud)
{
  const TestCloud& c = testCloud();
  Scene scene(cloudlayer::CloudPassMode::Auto);
  scene.renderer->SetBackground(0.25, 0.4, 0.65);
  cloudlayer::CloudPassSettings s = pinned(cloudlayer::CloudPassMode::Auto);
  s.nearOffscreenScale = 0.25; // the default path inside a cloud
  scene.clouds->SetSettings(s);
  scene.clouds->SetExposure(GOLDEN_EXPOSURE);
  scene.clouds->SetCloudEyeSettings(
    scene.clouds->AddCloud(c.particles, c.incident, c.phase, c.toSun), goldenEyeSettings());
  cloudlayer::PinholeCamera camera;
  camera.eye = c.bounds.centre;
  camera.target = c.bounds.centre + glm::dvec3(1000.0, 300.0, 50.0);
  camera.up = { 0.0, 0.0, 1.0 };
  camera.fovYDeg = 60.0;
  ASSERT_TRUE(c.bounds.contains(camera.eye));
  applyCamera(scene.renderer, camera, 0.5, 10000.0);
  const gltest::Image image = scene.render();
  EXPECT_EQ(scene.clouds->GetCloudDrawMode(0), cloudlayer::CloudDrawMode::Splats);
  EXPECT_EQ(scene.clouds->GetCounters().splat_clouds, 1u);
  EXPECT_EQ(scene.clouds->GetCounters().impostors_drawn, 0u);
  const std::uint8_t sky[3] = { 64, 102, 166 };
  const double cover = cloudlayer::nonBackgroundFraction(image.view(), sky, 8);
  std::cout << "inside a cloud: " << 100.0 * cover << "% of the frame is cloud\n";
  EXPECT_GT(cover, 0.3);
  EXPECT_TRUE(gltest::matchesGolden(image, "cloud_layer_inside_cloud", CLOUD_GOLDEN, gOut));
}

// The sheets' fog (AddSheet; SheetFog.cxx) leaves the GL state as found too: a sheet centred on
// the camera with the band holding it, so the fog is drawn (depth copy, full-screen quad) on
// every frame, with the splats direct and through the offscreen target.
TEST(CloudLayerPass, SheetFogLeavesTheGLStateAsFound)
{
  for (const double scale : { 1.0, 0.5 })
  {
    SCOPED_TRACE(scale);
    const TestCloud& c = testCloud();
    vtkNew<vtkRenderer> renderer;
    gContext->renderWindow()->AddRenderer(renderer);
    vtkNew<vtkRenderStepsPass> steps;
    vtkNew<vtkCloudLayerPass> clouds;
    cloudlayer::CloudPassSettings settings = pinned(cloudlayer::CloudPassMode::Auto);
    settings.nearOffscreenScale = scale;
    clouds->SetSettings(settings);
    clouds->SetTranslucentPass(steps->GetTranslucentPass());
    vtkNew<StateProbePass> probe;
    probe->delegate = clouds.Get();
    steps->SetTranslucentPass(probe);
    renderer->SetPass(steps);
    const double d = cameraDistance(c.camera);
    renderer->AddActor(
      plate(c.camera.eye + glm::normalize(c.camera.target - c.camera.eye) * (2.0 * d), d, d));
    cloudlayer::SheetLayerBand band;
    band.baseM = c.bounds.centre.z - c.bounds.halfExtentsM.z;
    band.topM = c.bounds.centre.z + c.bounds.halfExtentsM.z;
    band.inCloudVisibilityM = d;
    clouds->AddSheet(c.particles, c.incident, c.phase, c.toSun, band, c.camera.eye - c.bounds.centre);
    applyCamera(renderer, c.camera, 0.05 * d, 3.0 * d);
    for (int frame = 0; frame < 3; ++frame)
    {
      gContext->renderWindow()->Render();
      gContext->finish();
      ASSERT_EQ(probe->renders, frame + 1);
      EXPECT_EQ(clouds->GetSheetFogDraws(), 1);
      expectStateAsFound(probe->before, probe->after);
    }
    gContext->renderWindow()->RemoveRenderer(renderer);
  }
}

// (g) A floating-origin re-centre (RebaseClouds with the camera carried the same way: nothing
// moved in the world) keeps both clouds' impostors (0 captured again) and the picture: measured
// on llvmpipe (EGL and OSMesa), mean 0.0002 levels, max 1 (the quads rasterise from other float
// coordinates). The bounds are the suggested golden thresholds (max 24, mean 0.5 levels). RemoveCloud then drops
// the first cloud; the second keeps its texture under its new index (0 captured again).
TEST(CloudLayerPass, RebaseKeepsTheImpostorsAndThePictureRemoveCloudKeepsTheOthers)
{
  const TestCloud& c = testCloud();
  const double d = cameraDistance(c.camera);
  Scene scene(cloudlayer::CloudPassMode::Impostors);
  scene.clouds->SetExposure(EXPOSURE);
  const glm::dvec3 offset = glm::normalize(glm::cross(c.camera.target - c.camera.eye, c.camera.up)) *
    (0.6 * c.bounds.boundingRadiusM());
  scene.clouds->AddCloud(c.particles, c.incident, c.phase, c.toSun, -offset);
  scene.clouds->AddCloud(c.particles, c.incident, c.phase, c.toSun, offset);
  applyCamera(scene.renderer, c.camera, 0.05 * d, 3.0 * d);
  scene.render();
  ASSERT_EQ(scene.clouds->GetCounters().impostors_regenerated, 2u);
  const gltest::Image before = scene.render();
  ASSERT_EQ(scene.clouds->GetCounters().impostors_regenerated, 0u);

  // A rebase larger than FlownScene's (20 km, 0.18 degrees): 2 degrees about a tilted axis and
  // 40 km.
  cloudlayer::RenderRebase r;
  r.rotation = glm::dmat3(glm::rotate(glm::dmat4(1.0), glm::radians(2.0), glm::normalize(glm::dvec3(0.3, 1.0, 0.2))));
  r.translationM = { -40000.0, 5000.0, 300.0 };
  scene.clouds->RebaseClouds(r);
  cloudlayer::PinholeCamera moved = c.camera;
  moved.eye = r.applyToPoint(c.camera.eye);
  moved.target = r.applyToPoint(c.camera.target);
  moved.up = r.applyToDirection(c.camera.up);
  applyCamera(scene.renderer, moved, 0.05 * d, 3.0 * d);
  const gltest::Image after = scene.render();
  const auto k = scene.clouds->GetCounters();
  EXPECT_EQ(k.impostors_regenerated, 0u);
  EXPECT_EQ(k.impostors_drawn, 2u);
  EXPECT_EQ(k.splat_clouds, 0u);
  const auto diff = cloudlayer::compareImages(after.view(), before.view(), 0);
  std::cout << "rebase: mean " << diff.meanAbs << ", max " << diff.maxAbs << " levels\n";
  EXPECT_LE(diff.maxAbs, 24.0);
  EXPECT_LE(diff.meanAbs, 0.5);
  save(before, "cloud_layer_rebase_before.png");
  save(after, "cloud_layer_rebase_after.png");

  const std::size_t textures = scene.clouds->GetNumberOfTextures();
  scene.clouds->RemoveCloud(0);
  EXPECT_EQ(scene.clouds->GetNumberOfClouds(), 1);
  EXPECT_EQ(scene.clouds->GetNumberOfParticles(), c.particles.size());
  scene.render();
  EXPECT_EQ(scene.clouds->GetCounters().impostors_regenerated, 0u);
  EXPECT_EQ(scene.clouds->GetCounters().impostors_drawn, 1u);
  EXPECT_EQ(scene.clouds->GetNumberOfTextures(), textures); // the freed one stays pooled
  EXPECT_THROW(scene.clouds->RemoveCloud(1), cloudlayer::InputError);

  // SetCloudFade (streamed clouds): 0 draws nothing, 0.5 half of the (premultiplied, on black)
  // picture: mean within 3 % of half (8-bit rounding of the quad's colour), nothing captured.
  const gltest::Image full = scene.render();
  scene.clouds->SetCloudFade(0, 0.0);
  const gltest::Image none = scene.render();
  EXPECT_EQ(scene.clouds->GetCounters().impostors_drawn, 0u);
  scene.clouds->SetCloudFade(0, 0.5);
  const gltest::Image half = scene.render();
  EXPECT_EQ(scene.clouds->GetCounters().impostors_regenerated, 0u);
  const auto meanOf = [](const gltest::Image& im) {
    double sum = 0.0;
    for (const std::uint8_t v : im.rgb)
    {
      sum += v;
    }
    return sum / double(im.rgb.size());
  };
  std::cout << "fade: full " << meanOf(full) << ", half " << meanOf(half) << ", none "
            << meanOf(none) << "\n";
  EXPECT_EQ(meanOf(none), 0.0);
  EXPECT_NEAR(meanOf(half), 0.5 * meanOf(full), 0.03 * 0.5 * meanOf(full));
  EXPECT_THROW(scene.clouds->SetCloudFade(0, 1.5), cloudlayer::InputError);
}

int main(int argc, char** argv)
{
  return gltest::runGlTests(argc, argv, "gl_cloud_layer_test", SIZE, SIZE, gContext, gOut);
}

// (g) The cross-fade when an impostor is replaced (ImpostorReplacementFade.h). A re-capture
// after a shading change (the incident light 1.5 times brighter: a large, known change) switches
// the frame in one step without the fade; with a fade of 0.2 s (6 frames at 1/30 s) the
// smoothstep's largest step between frames is 0.241 of the change (weights 0, .074, .259, .5,
// .741, .926, 1), so the largest frame-to-frame change is bounded by 0.35 of the hard switch's
// (0.241 plus margin for the 8-bit rounding of both captures). The fade ends on the new capture
// (the same frame as the hard switch's within 0.05 levels mean), and the pool stays bounded:
// two textures while a fade runs, the old one back to the free list after it (reused by the next
// replacement: never more than two over five replacements).
constexpr double MAX_FADE_STEP_OF_HARD_SWITCH = 0.35;

TEST(CloudLayerPass, ReplacingAnImpostorCrossFadesAndReturnsTheOldTexture)
{
  const TestCloud& c = testCloud();
  const double d = cameraDistance(c.camera);
  std::vector<glm::vec3> brighter = c.incident;
  for (glm::vec3& v : brighter)
  {
    v *= 1.5f;
  }
  struct Run
  {
    std::vector<gltest::Image> frames; // after the change
    double largestStep = 0.0;
    std::size_t maxTextures = 0;
    std::uint64_t maxBytes = 0;
    std::size_t texturesAfter = 0;
  };
  auto fly = [&](double fadeSeconds) {
    Run run;
    Scene scene(cloudlayer::CloudPassMode::Impostors);
    cloudlayer::CloudPassSettings s = pinned(cloudlayer::CloudPassMode::Impostors);
    s.impostorReplaceFadeSeconds = fadeSeconds;
    scene.clouds->SetSettings(s);
    scene.clouds->SetExposure(EXPOSURE);
    scene.clouds->AddCloud(c.particles, c.incident, c.phase, c.toSun);
    applyCamera(scene.renderer, c.camera, 0.05 * d, 3.0 * d);
    gltest::Image previous = scene.render();
    previous = scene.render();
    for (int replacement = 0; replacement < 5; ++replacement)
    {
      scene.clouds->SetCloudIncident(0, replacement % 2 == 0 ? brighter : c.incident);
      for (int f = 0; f < 10; ++f)
      {
        gltest::Image frame = scene.render();
        if (f == 0)
        {
          EXPECT_EQ(scene.clouds->GetCounters().impostors_regenerated, 1u) << replacement;
        }
        if (replacement == 0)
        {
          run.largestStep = std::max(run.largestStep, meanAbs(frame, previous));
          run.frames.push_back(frame);
        }
        run.maxTextures = std::max(run.maxTextures, scene.clouds->GetNumberOfTextures());
        run.maxBytes = std::max(run.maxBytes, scene.clouds->GetCounters().texture_bytes);
        previous = frame;
      }
    }
    run.texturesAfter = scene.clouds->GetNumberOfTextures();
    return run;
  };
  const Run hard = fly(0.0);
  const Run fade = fly(0.2);
  const int res = 512; // the cloud framed at 256 px needs 256 (rounded up): at most 512
  std::cout << "replacement: hard switch " << hard.largestStep << " levels mean, fade (0.2 s) "
            << fade.largestStep << " at most between frames; textures at most " << hard.maxTextures
            << " / " << fade.maxTextures << "\n";
  save(hard.frames.front(), "cloud_layer_replace_hard.png");
  save(fade.frames[3], "cloud_layer_replace_fade_mid.png");
  EXPECT_GT(hard.largestStep, 1.0); // the change is visible
  EXPECT_LE(fade.largestStep, MAX_FADE_STEP_OF_HARD_SWITCH * hard.largestStep);
  EXPECT_LE(meanAbs(fade.frames.back(), hard.frames.back()), 0.05);
  EXPECT_EQ(hard.maxTextures, 1u);
  EXPECT_EQ(fade.maxTextures, 2u);
  EXPECT_EQ(fade.texturesAfter, 2u); // the old one free in the pool, not a third
  EXPECT_LE(fade.maxBytes, 2u * std::uint64_t(res) * std::uint64_t(res) * 4u);
}

// (h) During a replacement fade the old capture is projected onto the new quad from the eye:
// at the re-capture after a sideways move (16 times the move that makes the tolerance), the
// fade's first frame (weight 0 on the new capture) shows what the old quad shows from that eye (a
// pass whose tolerance keeps the old impostor). Both look the old texture up along the same rays:
// measured identical on llvmpipe (EGL and OSMesa: max 0, mean 0); bounds max 2 levels, mean 0.02
// (float rounding of the two lookups). Sampling the old texture with the new quad's coordinates
// instead (no projection) measured max 13, mean 0.15 here: it fails both.
TEST(CloudLayerPass, AFadingOldCaptureIsDrawnWhereItsQuadWas)
{
  const TestCloud& c = testCloud();
  const double d = cameraDistance(c.camera);
  const cloudlayer::CameraBasis basis = cloudlayer::cameraBasis(c.camera);
  const cloudlayer::ImpostorCapture capture = cloudlayer::makeImpostorCapture(
    c.camera.eye, c.bounds.centre, c.bounds.boundingRadiusM(), 64, 0);
  double move = 0.01;
  while (cloudlayer::impostorAngularErrorDeg(capture, c.camera.eye + basis.right * move) < 0.125)
  {
    move *= 1.05;
  }
  auto render = [&](double toleranceDeg, std::uint64_t* regenerated) {
    Scene scene(cloudlayer::CloudPassMode::Impostors);
    cloudlayer::CloudPassSettings s = pinned(cloudlayer::CloudPassMode::Impostors);
    s.impostorToleranceDeg = toleranceDeg;
    s.impostorReplaceFadeSeconds = 0.2;
    scene.clouds->SetSettings(s);
    scene.clouds->SetExposure(EXPOSURE);
    scene.clouds->AddCloud(c.particles, c.incident, c.phase, c.toSun);
    applyCamera(scene.renderer, c.camera, 0.05 * d, 3.0 * d);
    scene.render();
    cloudlayer::PinholeCamera moved = c.camera;
    moved.eye += basis.right * (16.0 * move);
    moved.target += basis.right * (16.0 * move);
    applyCamera(scene.renderer, moved, 0.05 * d, 3.0 * d);
    gltest::Image image = scene.render();
    *regenerated = scene.clouds->GetCounters().impostors_regenerated;
    return image;
  };
  std::uint64_t regeneratedFade = 0, regeneratedKept = 0;
  const gltest::Image fading = render(0.125, &regeneratedFade);
  const gltest::Image kept = render(10.0, &regeneratedKept);
  EXPECT_EQ(regeneratedFade, 1u);
  EXPECT_EQ(regeneratedKept, 0u);
  const auto diff = cloudlayer::compareImages(fading.view(), kept.view(), 0);
  std::cout << "fade's first frame vs the old quad: max " << diff.maxAbs << ", mean " << diff.meanAbs
            << "\n";
  save(fading, "cloud_layer_replace_projected.png");
  EXPECT_LE(diff.meanAbs, 0.02);
  EXPECT_LE(diff.maxAbs, 2.0);
  const std::uint8_t black[3] = { 0, 0, 0 };
  EXPECT_GT(cloudlayer::nonBackgroundFraction(fading.view(), black, 2), 0.10);
}
