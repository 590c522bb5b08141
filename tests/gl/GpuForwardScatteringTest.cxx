// GL test: pass 1 by read-back on the GPU (cloudlayer::vtk::computeForwardScatteringGpu) against
// the CPU path (cloudlayer::computeForwardScattering), through one headless backend forced to
// Mesa's llvmpipe. Both share every decision (ForwardScatteringPlan.h), so with a float target
// they must agree to float rounding; the 8-bit target (the paper's) drifts by quantisation.
//
//   gpu_forward_scattering_test --backend egl|osmesa [gtest options]
#include <algorithm>
#include <cmath>
#include <iostream>
#include <memory>
#include <string>

#include <gtest/gtest.h>

#include <vtk_glew.h>

#include <vtkOpenGLRenderWindow.h>
#include <vtkOpenGLState.h>
#include <vtkRenderWindow.h>

#include "cloudlayer/CloudBuilder.h"
#include "cloudlayer/Errors.h"
#include "cloudlayer/ForwardScattering.h"
#include "cloudlayer/PhaseFunction.h"
#include "cloudlayer/vtk/GpuForwardScattering.h"
#include "cloudlayer/vtk/RenderContext.h"

using cloudlayer::vtk::LightRasterFormat;

namespace
{
std::unique_ptr<cloudlayer::vtk::RenderContext> gContext;

const glm::dvec3 TO_SUN(0.35, -0.4, 0.85);

cloudlayer::Particles cloud(cloudlayer::CloudType type, std::size_t count, std::uint64_t seed = 11)
{
  cloudlayer::CloudBuildOptions options;
  options.type = type;
  options.seed = seed;
  options.particleCount = count;
  return cloudlayer::buildCloud(options);
}

struct Difference
{
  double maxAbs = 0.0;   ///< max over particles and channels of |I_gpu - I_cpu| / I_0
  double meanAbs = 0.0;  ///< mean of the same
  double maxCpu = 0.0;   ///< largest I_k / I_0 of the CPU path
  double maxGpu = 0.0;
};

Difference compare(const cloudlayer::ForwardScatteringResult& gpu,
  const cloudlayer::ForwardScatteringResult& cpu, double i0)
{
  Difference d;
  EXPECT_EQ(gpu.incident.size(), cpu.incident.size());
  EXPECT_EQ(gpu.order, cpu.order);
  double sum = 0.0;
  for (std::size_t k = 0; k < std::min(gpu.incident.size(), cpu.incident.size()); ++k)
  {
    for (int c = 0; c < 3; ++c)
    {
      const double a = gpu.incident[k][c] / i0;
      const double b = cpu.incident[k][c] / i0;
      EXPECT_TRUE(std::isfinite(a)) << "particle " << k;
      d.maxAbs = std::max(d.maxAbs, std::abs(a - b));
      d.maxCpu = std::max(d.maxCpu, b);
      d.maxGpu = std::max(d.maxGpu, a);
      sum += std::abs(a - b);
    }
  }
  d.meanAbs = sum / double(3 * std::max<std::size_t>(1, cpu.incident.size()));
  return d;
}

cloudlayer::ForwardScatteringResult gpu(const cloudlayer::Particles& particles,
  const cloudlayer::ForwardScatteringSettings& settings, LightRasterFormat format,
  cloudlayer::vtk::GpuForwardScatteringStats* stats = nullptr, const glm::dvec3& toSun = TO_SUN)
{
  return cloudlayer::vtk::computeForwardScatteringGpu(
    gContext->renderWindow(), particles, toSun, settings, format, stats);
}

void print(const std::string& what, const Difference& d)
{
  std::cout << what << ": max |dI|/I0 " << d.maxAbs << ", mean " << d.meanAbs << ", max I/I0 cpu "
            << d.maxCpu << " gpu " << d.maxGpu << "\n";
}

// Float target: the same arithmetic as the CPU path (ForwardScatteringPlan.h) except the
// shader's exp (llvmpipe's, a few ulp), its float pixel centre, and the blender's
// multiply-add; I_k is a weighted mean of pixels carrying relative errors of ~1e-7 per blend.
// Measured (llvmpipe, Mesa 22.3.6): max 8.6e-7, mean 3.1e-7 of I_0 over 3000-particle clouds.
// Bound 1e-4: a hundred times that, for another driver's exp, while any wrong term (blend
// factors, opacity, weights, f_gamma, order) moves I_k by 1e-2 or more and fails.
constexpr double F32_MAX_ABS = 1e-4;
constexpr double F32_MEAN_ABS = 1e-5;
// 8-bit target: every blend rounds each pixel to a multiple of 1/255 (up to half a step, 0.002),
// and the errors of the up to ~100 blends a pixel sees partly add up; I_k averages such pixels.
// Measured (same clouds): max 0.0155 and mean 0.0038 of I_0 (cumulus humilis), 0.013 and 0.0014
// (stratocumulus). Bound: max 0.04 (10 steps of 1/255) and mean 0.008 (2 steps), about 2.5x
// and 2x the measurement; a u8 path that secretly blends in float fails the lower bound below.
constexpr double U8_MAX_ABS = 0.04;
constexpr double U8_MEAN_ABS = 0.008;
} // namespace

TEST(GpuForwardScattering, RunsOnLlvmpipe)
{
  EXPECT_NE(gContext->glInfo().renderer.find("llvmpipe"), std::string::npos)
    << gContext->glInfo().renderer;
}

TEST(GpuForwardScattering, FloatTargetMatchesTheCpuPath)
{
  for (cloudlayer::CloudType type :
    { cloudlayer::CloudType::CumulusHumilis, cloudlayer::CloudType::Stratocumulus })
  {
    const cloudlayer::Particles particles = cloud(type, 3000);
    const cloudlayer::ForwardScatteringSettings settings;
    cloudlayer::vtk::GpuForwardScatteringStats stats;
    const auto g = gpu(particles, settings, LightRasterFormat::Rgba32F, &stats);
    const auto c = cloudlayer::computeForwardScattering(particles, TO_SUN, settings);
    const Difference d = compare(g, c, 1.0);
    print(std::string(cloudlayer::cloudTypeName(type)) + " f32", d);
    EXPECT_LE(d.maxAbs, F32_MAX_ABS);
    EXPECT_LE(d.meanAbs, F32_MEAN_ABS);
    // The cloud shades itself: some particle sits well in the shade (else the test shows nothing).
    double minCpu = 1.0;
    for (const glm::vec3& i : c.incident)
    {
      minCpu = std::min(minCpu, double(i.x));
    }
    EXPECT_LT(minCpu, 0.7);
    EXPECT_EQ(stats.readbacks, std::int64_t(particles.size())); // one read-back per particle
    std::cout << "  " << stats.readbacks << " read-backs, " << stats.readbackUsPerParticle()
              << " us each, " << stats.totalMs << " ms in all\n";
  }
}

TEST(GpuForwardScattering, EightBitTargetDriftsWithinTheQuantisationBound)
{
  for (cloudlayer::CloudType type :
    { cloudlayer::CloudType::CumulusHumilis, cloudlayer::CloudType::Stratocumulus })
  {
    const cloudlayer::Particles particles = cloud(type, 3000);
    const cloudlayer::ForwardScatteringSettings settings;
    const auto g = gpu(particles, settings, LightRasterFormat::Rgba8);
    const auto c = cloudlayer::computeForwardScattering(particles, TO_SUN, settings);
    const Difference d = compare(g, c, 1.0);
    print(std::string(cloudlayer::cloudTypeName(type)) + " u8", d);
    EXPECT_LE(d.maxAbs, U8_MAX_ABS);
    EXPECT_LE(d.meanAbs, U8_MEAN_ABS);
    // It is quantised: not the float result (a u8 path silently rendering in float would pass
    // the bounds above).
    EXPECT_GT(d.meanAbs, 1e-4);
    EXPECT_LE(d.maxGpu, 1.0);
  }
}

TEST(GpuForwardScattering, SettingsReachTheGpu)
{
  // Raster size, gamma, phase, no forward scattering, a coloured sun brighter than 1: each must
  // give the CPU result (the float target), each changes the result.
  const cloudlayer::Particles particles = cloud(cloudlayer::CloudType::CumulusHumilis, 1500);
  cloudlayer::ForwardScatteringSettings a;
  a.rasterSize = 128;
  a.gammaSr = 0.3;
  a.phase = cloudlayer::PhaseFunction::henyeyGreenstein(0.9);
  a.sunlight = { 2.0f, 1.5f, 0.5f };
  cloudlayer::ForwardScatteringSettings b = a;
  b.forwardScattering = false;
  b.rasterSize = 32;
  for (const auto& s : { a, b })
  {
    const auto g = gpu(particles, s, LightRasterFormat::Rgba32F);
    const auto c = cloudlayer::computeForwardScattering(particles, TO_SUN, s);
    const Difference d = compare(g, c, 2.0);
    print("settings raster " + std::to_string(s.rasterSize), d);
    EXPECT_LE(d.maxAbs, F32_MAX_ABS);
    EXPECT_GT(d.maxCpu, 0.99); // the brightest channel, 2, reaches unshaded particles
  }
}

TEST(GpuForwardScattering, SunAlongTheAxes)
{
  const cloudlayer::Particles particles = cloud(cloudlayer::CloudType::Stratocumulus, 800);
  for (const glm::dvec3& toSun : { glm::dvec3(0, 0, 1), glm::dvec3(0, 0, -1), glm::dvec3(1, 0, 0) })
  {
    const cloudlayer::ForwardScatteringSettings s;
    const auto g = gpu(particles, s, LightRasterFormat::Rgba32F, nullptr, toSun);
    const auto c = cloudlayer::computeForwardScattering(particles, toSun, s);
    EXPECT_LE(compare(g, c, 1.0).maxAbs, F32_MAX_ABS);
  }
}

TEST(GpuForwardScattering, PaperModeFloatShowsTheGrowthEightBitClampsIt)
{
  // The paper's linear form with a forward-peaked phase function multiplies light: the float
  // target shows I_k above I_0 (as the CPU path), the 8-bit target clamps at 1 (as in 2001).
  const cloudlayer::Particles particles = cloud(cloudlayer::CloudType::CumulusHumilis, 1500);
  cloudlayer::ForwardScatteringSettings s;
  s.mode = cloudlayer::ScatteringMode::Paper;
  s.phase = cloudlayer::PhaseFunction::henyeyGreenstein(0.9); // p(0) 190

  const auto c = cloudlayer::computeForwardScattering(particles, TO_SUN, s);
  const auto f = gpu(particles, s, LightRasterFormat::Rgba32F);
  const auto u = gpu(particles, s, LightRasterFormat::Rgba8);
  const Difference df = compare(f, c, 1.0);
  const Difference du = compare(u, c, 1.0);
  print("paper hg:0.9 f32", df);
  print("paper hg:0.9 u8", du);
  ASSERT_GT(df.maxCpu, 5.0); // the growth is there to see (measured: 22 I_0)
  // Relative to the values: the float result follows the CPU's growth.
  EXPECT_LE(df.maxAbs / df.maxCpu, F32_MAX_ABS);
  EXPECT_LE(du.maxGpu, 1.0);
  EXPECT_GT(du.maxGpu, 0.99);

  // With the paper's own Rayleigh phase function the paper mode stays near I_0: both targets
  // follow the CPU path within their bounds.
  s.phase = cloudlayer::PhaseFunction::rayleigh();
  const auto cr = cloudlayer::computeForwardScattering(particles, TO_SUN, s);
  EXPECT_LE(compare(gpu(particles, s, LightRasterFormat::Rgba32F), cr, 1.0).maxAbs, F32_MAX_ABS);
  EXPECT_LE(compare(gpu(particles, s, LightRasterFormat::Rgba8), cr, 1.0).maxAbs, U8_MAX_ABS);
}

TEST(GpuForwardScattering, LeavesTheGLStateAsFound)
{
  auto* window = vtkOpenGLRenderWindow::SafeDownCast(gContext->renderWindow());
  ASSERT_NE(window, nullptr);
  window->MakeCurrent();
  vtkOpenGLState* state = window->GetState();
  // Some state VTK might hold, set through its cache.
  state->vtkglViewport(3, 5, 70, 40);
  state->vtkglEnable(GL_DEPTH_TEST);
  state->vtkglEnable(GL_BLEND);
  state->vtkglBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ZERO);
  state->vtkglClearColor(0.1f, 0.2f, 0.3f, 0.4f);
  auto snapshot = [] {
    std::vector<GLint> v(24, -1);
    glGetIntegerv(GL_VIEWPORT, &v[0]);
    v[4] = glIsEnabled(GL_DEPTH_TEST);
    v[5] = glIsEnabled(GL_BLEND);
    v[6] = glIsEnabled(GL_SCISSOR_TEST);
    v[7] = glIsEnabled(GL_CULL_FACE);
    glGetIntegerv(GL_BLEND_SRC_RGB, &v[8]);
    glGetIntegerv(GL_BLEND_DST_RGB, &v[9]);
    glGetIntegerv(GL_BLEND_SRC_ALPHA, &v[10]);
    glGetIntegerv(GL_BLEND_DST_ALPHA, &v[11]);
    glGetIntegerv(GL_BLEND_EQUATION_RGB, &v[12]);
    glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &v[13]);
    glGetIntegerv(GL_READ_FRAMEBUFFER_BINDING, &v[14]);
    glGetIntegerv(GL_CURRENT_PROGRAM, &v[15]);
    glGetIntegerv(GL_VERTEX_ARRAY_BINDING, &v[16]);
    glGetIntegerv(GL_PACK_ALIGNMENT, &v[17]);
    GLboolean mask[4];
    glGetBooleanv(GL_COLOR_WRITEMASK, mask);
    v[18] = mask[0] + 2 * mask[1] + 4 * mask[2] + 8 * mask[3];
    GLboolean depthMask = GL_FALSE;
    glGetBooleanv(GL_DEPTH_WRITEMASK, &depthMask);
    v[19] = depthMask;
    GLfloat clear[4];
    glGetFloatv(GL_COLOR_CLEAR_VALUE, clear);
    v[20] = GLint(std::lround(clear[0] * 1000 + clear[3] * 1e6));
    glGetIntegerv(GL_TEXTURE_BINDING_2D, &v[21]);
    glGetIntegerv(GL_ACTIVE_TEXTURE, &v[22]);
    glGetIntegerv(GL_DRAW_BUFFER, &v[23]);
    return v;
  };
  const std::vector<GLint> before = snapshot();
  const cloudlayer::Particles particles = cloud(cloudlayer::CloudType::CumulusHumilis, 300);
  gpu(particles, {}, LightRasterFormat::Rgba32F);
  gpu(particles, {}, LightRasterFormat::Rgba8);
  const std::vector<GLint> after = snapshot();
  EXPECT_EQ(before, after);
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
  // And VTK still renders a frame after it.
  state->vtkglViewport(0, 0, 64, 64);
  state->vtkglDisable(GL_DEPTH_TEST);
  gContext->renderWindow()->Render();
  gContext->finish();
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}

TEST(GpuForwardScattering, EdgeCasesAndBadInput)
{
  const cloudlayer::ForwardScatteringSettings s;
  EXPECT_TRUE(gpu({}, s, LightRasterFormat::Rgba8).incident.empty());
  cloudlayer::ForwardScatteringSettings zeroSun;
  zeroSun.sunlight = glm::vec3(0.0f);
  const cloudlayer::Particles particles = cloud(cloudlayer::CloudType::CumulusHumilis, 100);
  for (const glm::vec3& i : gpu(particles, zeroSun, LightRasterFormat::Rgba32F).incident)
  {
    EXPECT_EQ(i, glm::vec3(0.0f));
  }
  cloudlayer::ForwardScatteringSettings bad;
  bad.rasterSize = 0;
  EXPECT_THROW(gpu(particles, bad, LightRasterFormat::Rgba32F), cloudlayer::InputError);
  EXPECT_THROW(cloudlayer::vtk::computeForwardScatteringGpu(
                 nullptr, particles, TO_SUN, s, LightRasterFormat::Rgba32F),
    cloudlayer::RuntimeFailure);
  EXPECT_STREQ(cloudlayer::vtk::lightRasterFormatName(LightRasterFormat::Rgba8), "u8");
  EXPECT_STREQ(cloudlayer::vtk::lightRasterFormatName(LightRasterFormat::Rgba32F), "f32");
}

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  try
  {
    const cloudlayer::BackendChoice choice = cloudlayer::vtk::selectBackend(argc, argv);
    if (choice.candidates.size() != 1)
    {
      std::cerr << "gpu_forward_scattering_test: pass --backend egl or --backend osmesa\n";
      return 2;
    }
    cloudlayer::vtk::RenderContextOptions options;
    options.width = 64;
    options.height = 64;
    options.forceSoftware = true;
    gContext = cloudlayer::vtk::RenderContext::open(choice, options);
    std::cout << "renderer: " << gContext->glInfo().renderer << " ("
              << cloudlayer::backendName(gContext->backend()) << ")\n";
  }
  catch (const std::exception& e)
  {
    std::cerr << e.what() << "\n";
    return 1;
  }
  const int rc = RUN_ALL_TESTS();
  gContext.reset();
  return rc;
}
