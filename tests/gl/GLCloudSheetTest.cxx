// GL tests of sheets in vtkCloudLayerPass (issue #7 item 5; CloudSheetTiles.h): a stratus layer
// added with AddSheet is drawn as 1 km tiles that switch between impostor and splats tile by
// tile, and while the camera is in the layer the pass draws the in-cloud fog at the layer's
// in-cloud visibility over the opaque scene and the clouds.
//  - tiles near the camera are splats, far tiles impostors (GetCloudDrawMode);
//  - the fog: a plate at the visibility V keeps 5 % of its contrast against the fog colour
//    (CloudSheetTiles.h's default threshold, the WMO's meteorological optical range:
//    extinction -ln(0.05) / V = 2.996 / V; exp(-3) = 4.98 % would be the same within 0.1 %),
//    one at V / 2 keeps sqrt(0.05) = 22.4 %; above the band no fog is drawn at all and the frame
//    equals the one with the fog switched off;
//  - golden images (320x240, settings pinned) inside the layer and from above it.
//
//   gl_cloud_sheet_test --backend egl|osmesa [--out DIR]
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkCubeSource.h>
#include <vtkNew.h>
#include <vtkPlaneSource.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>

#include "cloudlayer/CloudBuilder.h"
#include "cloudlayer/CloudSheetTiles.h"
#include "cloudlayer/ForwardScattering.h"
#include "cloudlayer/vtk/ImageIO.h"
#include "cloudlayer/vtk/RenderContext.h"
#include "cloudlayer/vtk/vtkCloudLayerPass.h"

#include "GLTestImages.h"

namespace
{
using namespace cloudlayer;
constexpr int WIDTH = 320;
constexpr int HEIGHT = 240;
constexpr double DEG = M_PI / 180.0;

cloudlayer::vtk::RenderContext* gContext = nullptr;
std::filesystem::path gOut;

glm::dvec3 dirAt(double elevationDeg, double azimuthDeg)
{
  const double e = elevationDeg * DEG;
  const double a = azimuthDeg * DEG;
  return { std::cos(e) * std::sin(a), std::cos(e) * std::cos(a), std::sin(e) };
}

const glm::dvec3 SUN = dirAt(35.0, 200.0);
// The sheet's frame is moved up by this: its base (z = 0 in its own frame) at 1,000 m.
const glm::dvec3 ORIGIN(0.0, 0.0, 1000.0);

// A CloudBuilder stratus (about 8 x 7 km, 300 m thick), 5,000 particles, lit by pass 1.
struct Sheet
{
  Particles particles;
  std::vector<glm::vec3> incident;
  PhaseFunction phase = PhaseFunction::cloudDroplets();
  OrientedBox bounds;  // own frame
  SheetLayerBand band; // own frame
};

Sheet makeSheet(double tauScale, double visibilityM)
{
  Sheet s;
  CloudBuildOptions o;
  o.type = CloudType::Stratus;
  o.seed = 11;
  o.particleCount = 5000;
  s.particles = buildCloud(o);
  for (float& t : s.particles.tau)
  {
    t = float(t * tauScale);
  }
  ForwardScatteringSettings f;
  f.phase = s.phase;
  s.incident = computeForwardScattering(s.particles, SUN, f).incident;
  s.bounds = fitBounds(s.particles);
  s.band.baseM = s.bounds.centre.z - s.bounds.halfExtentsM.z;
  s.band.topM = s.bounds.centre.z + s.bounds.halfExtentsM.z;
  s.band.inCloudVisibilityM = visibilityM;
  return s;
}

const Sheet& stratusSheet()
{
  static const Sheet s = makeSheet(1.0, 250.0);
  return s;
}

// Every setting pinned (the goldens must not follow a default's change).
CloudPassSettings pinnedSettings()
{
  CloudPassSettings s;
  s.mode = CloudPassMode::Auto;
  s.impostorToleranceDeg = 0.125;
  s.minImpostorResolution = 16;
  s.maxImpostorResolution = 256;
  s.textureMemoryCapBytes = 256ull << 20;
  s.regenerationPixelBudget = 128ull * 256ull * 256ull; // every tile captured in the first frame
  s.switchDistanceM = 200.0;
  s.hysteresisM = 50.0;
  s.crossFadeSeconds = 0.0;
  s.nearFadeDistanceM = 0.0;
  s.nearOffscreenScale = 1.0;
  s.outOfViewFrames = 100;
  s.sheetFog = true;
  return s;
}

vtkSmartPointer<vtkActor> flatActor(vtkAlgorithm* source, const glm::dvec3& rgb)
{
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(source->GetOutputPort());
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  actor->GetProperty()->LightingOff();
  actor->GetProperty()->SetColor(rgb.x, rgb.y, rgb.z);
  return actor;
}

struct SheetScene
{
  vtkNew<vtkRenderer> renderer;
  vtkNew<vtkCloudLayerPass> clouds;
  int sheet = -1;

  SheetScene(const Sheet& s, const CloudPassSettings& settings, double exposure)
  {
    renderer->SetBackground(0.55, 0.62, 0.75);
    gContext->renderWindow()->AddRenderer(renderer);
    clouds->InstallInto(renderer);
    clouds->SetSettings(settings);
    clouds->SetFrameSeconds(1.0 / 30.0);
    clouds->SetExposure(exposure);
    sheet = clouds->AddSheet(s.particles, s.incident, s.phase, SUN, s.band, ORIGIN);
  }

  // The eye pass with the higher orders (default octaves) and a sky ambient of 0.05, as a
  // scene's clouds are drawn (SceneClouds.h's sceneEyeSettings): a stratus seen from above or
  // inside is otherwise nearly black (DESIGN.md §2).
  void litLikeAScene()
  {
    EyeScatteringSettings eye;
    eye.phase = PhaseFunction::cloudDroplets();
    eye.multipleScattering = MultipleScatteringOctaves{};
    eye.ambientRadiance = glm::vec3(0.05f);
    for (const int c : clouds->GetSheetClouds(sheet))
    {
      clouds->SetCloudEyeSettings(c, eye);
    }
  }
  ~SheetScene() { gContext->renderWindow()->RemoveRenderer(renderer); }
  SheetScene(const SheetScene&) = delete;
  SheetScene& operator=(const SheetScene&) = delete;

  void addGround()
  {
    vtkNew<vtkPlaneSource> plane;
    plane->SetOrigin(-20000.0, -20000.0, 0.0);
    plane->SetPoint1(20000.0, -20000.0, 0.0);
    plane->SetPoint2(-20000.0, 20000.0, 0.0);
    renderer->AddActor(flatActor(plane, { 0.18, 0.25, 0.12 }));
  }

  gltest::Image render(const glm::dvec3& eye, const glm::dvec3& target, int frames = 1)
  {
    vtkCamera* camera = renderer->GetActiveCamera();
    camera->SetPosition(eye.x, eye.y, eye.z);
    camera->SetFocalPoint(target.x, target.y, target.z);
    camera->SetViewUp(0.0, 0.0, 1.0);
    camera->SetViewAngle(60.0);
    camera->SetClippingRange(1.0, 40000.0);
    for (int i = 0; i < frames; ++i)
    {
      gContext->renderWindow()->Render();
    }
    gContext->finish();
    return cloudlayer::vtk::readFrame(gContext->renderWindow());
  }
};

glm::dvec3 pixel(const gltest::Image& image, int x, int y)
{
  const std::size_t i = 3 * (std::size_t(y) * std::size_t(image.width) + std::size_t(x));
  return { image.rgb[i], image.rgb[i + 1], image.rgb[i + 2] };
}

// The sheet's centre, mid-band, in the world frame.
glm::dvec3 insideEye(const Sheet& s)
{
  return { s.bounds.centre.x, s.bounds.centre.y, ORIGIN.z + 0.5 * (s.band.baseM + s.band.topM) };
}
} // namespace

// Tiles near the camera are splats, far tiles impostors: with the camera inside the sheet, every
// tile whose bounds are within the switch distance (200 m) is drawn as splats and every tile
// farther than the switch distance plus the hysteresis (250 m) whose framing sphere does not
// hold the eye is an impostor; at most 2 x 2 tiles are splats (CloudSheetTiles.h's claim). From
// 1 km above the layer every tile is an impostor.
TEST(CloudSheet, NearTilesSplatsFarTilesImpostors)
{
  const Sheet& s = stratusSheet();
  SheetScene scene(s, pinnedSettings(), 3.0);
  const std::vector<int> tiles = scene.clouds->GetSheetClouds(scene.sheet);
  ASSERT_EQ(int(tiles.size()), scene.clouds->GetNumberOfClouds());
  ASSERT_GT(tiles.size(), 40u);
  const std::vector<SheetTile> grid = tileSheet(s.particles);
  ASSERT_EQ(grid.size(), tiles.size());
  const glm::dvec3 eye = insideEye(s);
  scene.render(eye, eye + glm::dvec3(1000.0, 0.0, 0.0));
  int splats = 0, impostors = 0;
  for (std::size_t t = 0; t < tiles.size(); ++t)
  {
    OrientedBox b = grid[t].bounds;
    b.centre += ORIGIN;
    const double d = b.signedDistance(eye);
    const CloudDrawMode mode = scene.clouds->GetCloudDrawMode(tiles[t]);
    if (d <= 200.0)
    {
      EXPECT_EQ(mode, CloudDrawMode::Splats) << "tile " << t << " at " << d << " m";
    }
    else if (d > 250.0 && glm::length(b.centre - eye) > 1.05 * b.boundingRadiusM() + 400.0)
    {
      EXPECT_EQ(mode, CloudDrawMode::Impostor) << "tile " << t << " at " << d << " m";
    }
    (mode == CloudDrawMode::Splats ? splats : impostors) += 1;
  }
  std::cout << "inside: " << splats << " tiles as splats, " << impostors << " as impostors of "
            << tiles.size() << "; counters: splat_clouds "
            << scene.clouds->GetCounters().splat_clouds << ", impostors_drawn "
            << scene.clouds->GetCounters().impostors_drawn << "\n";
  EXPECT_GE(splats, 1);
  EXPECT_LE(splats, 4);
  EXPECT_GT(scene.clouds->GetCounters().impostors_drawn, 0u);
  EXPECT_GT(scene.clouds->GetCounters().splat_clouds, 0u);

  const glm::dvec3 high(eye.x, eye.y, ORIGIN.z + s.band.topM + 1000.0);
  scene.render(high, high + glm::dvec3(2000.0, 0.0, -1500.0));
  for (const int t : tiles)
  {
    EXPECT_EQ(scene.clouds->GetCloudDrawMode(t), CloudDrawMode::Impostor) << "tile " << t;
  }
  EXPECT_EQ(scene.clouds->GetCounters().splat_clouds, 0u);
}

// The fog honours the visibility. A nearly transparent sheet (tau times 1e-4, so its splats add
// under half a level) with V = 200 m; the camera mid-band looking level at a grey plate 200 m
// and then 100 m ahead. The plate's contrast against the fog colour F (the pass's, times its
// exposure) is C = (P_fog - F) / (P_clear - F), P_clear from the same frame with sheetFog off:
// 0.05 at V and sqrt(0.05) at V / 2 (tolerance 1.5 levels over P_clear - F: the 8-bit frame's
// rounding of P_fog, P_clear and F). The sky straight ahead (a level path through the layer
// is long: fully fogged) reads F within 2 levels. Above the band: no fog drawn (GetSheetFogDraws
// 0) and the frame equals the fog-off frame exactly.
TEST(CloudSheet, FogHonoursTheVisibility)
{
  const double V = 200.0;
  const Sheet s = makeSheet(1.0e-4, V);
  const glm::dvec3 eye = insideEye(s);
  double exposure = 1.0;
  {
    SheetScene probe(s, pinnedSettings(), exposure);
    probe.render(eye, eye + glm::dvec3(1000.0, 0.0, 0.0));
    ASSERT_EQ(probe.clouds->GetSheetFogDraws(), 1);
    const SheetFog fog = probe.clouds->GetLastSheetFog();
    ASSERT_TRUE(fog.active);
    EXPECT_NEAR(fog.extinctionPerM, -std::log(MOR_CONTRAST_THRESHOLD) / V, 1e-12);
    const double peak = std::max({ fog.colour.x, fog.colour.y, fog.colour.z });
    ASSERT_GT(peak, 0.0);
    exposure = 0.35 / peak; // the fog colour at about 90 of 255 levels
  }
  for (const double distance : { V, 0.5 * V })
  {
    SheetScene scene(s, pinnedSettings(), exposure);
    vtkNew<vtkCubeSource> plate;
    plate->SetCenter(eye.x + distance + 0.5, eye.y, eye.z);
    plate->SetXLength(1.0);
    plate->SetYLength(0.6 * distance);
    plate->SetZLength(0.3 * distance);
    scene.renderer->AddActor(flatActor(plate, { 0.9, 0.9, 0.9 }));
    const glm::dvec3 target = eye + glm::dvec3(1000.0, 0.0, 0.0);
    const gltest::Image fogged = scene.render(eye, target, 2);
    ASSERT_EQ(scene.clouds->GetSheetFogDraws(), 1);
    const glm::dvec3 F = scene.clouds->GetLastSheetFog().colour * exposure * 255.0;
    CloudPassSettings off = pinnedSettings();
    off.sheetFog = false;
    scene.clouds->SetSettings(off);
    const gltest::Image clear = scene.render(eye, target, 2);
    EXPECT_EQ(scene.clouds->GetSheetFogDraws(), 0);
    const glm::dvec3 pf = pixel(fogged, WIDTH / 2, HEIGHT / 2);
    const glm::dvec3 pc = pixel(clear, WIDTH / 2, HEIGHT / 2);
    const double expected = std::exp(-(-std::log(MOR_CONTRAST_THRESHOLD) / V) * distance);
    for (int c = 0; c < 3; ++c)
    {
      ASSERT_GT(pc[c] - F[c], 60.0) << "the plate must stand out from the fog";
      const double contrast = (pf[c] - F[c]) / (pc[c] - F[c]);
      EXPECT_NEAR(contrast, expected, 1.5 / (pc[c] - F[c])) << "channel " << c;
      std::cout << "plate at " << distance << " m, channel " << c << ": clear " << pc[c]
                << ", fogged " << pf[c] << ", fog " << F[c] << ": contrast " << contrast
                << " (expected " << expected << ")\n";
    }
    // The sky beside the plate, level: fog colour.
    const glm::dvec3 sky = pixel(fogged, WIDTH / 2 + 150, HEIGHT / 2);
    for (int c = 0; c < 3; ++c)
    {
      EXPECT_NEAR(sky[c], F[c], 2.0) << "channel " << c;
    }
  }
  // Above the band: no fog work, the frame as with the fog off.
  {
    SheetScene scene(s, pinnedSettings(), exposure);
    const glm::dvec3 high(eye.x, eye.y, ORIGIN.z + s.band.topM + 50.0);
    const glm::dvec3 target = high + glm::dvec3(1000.0, 0.0, -100.0);
    const gltest::Image withFog = scene.render(high, target, 2);
    EXPECT_EQ(scene.clouds->GetSheetFogDraws(), 0);
    EXPECT_FALSE(scene.clouds->GetLastSheetFog().active);
    CloudPassSettings off = pinnedSettings();
    off.sheetFog = false;
    scene.clouds->SetSettings(off);
    const gltest::Image without = scene.render(high, target, 2);
    EXPECT_EQ(withFog.rgb, without.rgb);
    // Level with the band but 20 km beside the sheet: no fog either.
    scene.clouds->SetSettings(pinnedSettings());
    const glm::dvec3 beside(eye.x + 20000.0, eye.y, eye.z);
    scene.render(beside, beside + glm::dvec3(1000.0, 0.0, 0.0));
    EXPECT_EQ(scene.clouds->GetSheetFogDraws(), 0);
  }
}

// Golden: inside the stratus layer (V = 250 m), 20 m above its base at the sheet's centre,
// looking 20 degrees down: the near tiles' splats, the ground through about 58 m of the layer
// (transmittance exp(-2.996 * 58 / 250) = 0.5), the view up and level fully fogged.
// Thresholds: the brief's 24 levels max, 0.5 mean (llvmpipe rounding on other CPUs).
TEST(CloudSheet, GoldenInsideTheLayer)
{
  const Sheet& s = stratusSheet();
  SheetScene scene(s, pinnedSettings(), 5.0); // the fog colour at 0.83 (8 clips it)
  scene.litLikeAScene();
  scene.addGround();
  const glm::dvec3 eye(s.bounds.centre.x, s.bounds.centre.y, ORIGIN.z + s.band.baseM + 20.0);
  const gltest::Image image = scene.render(eye, eye + glm::dvec3(940.0, 0.0, -342.0), 3);
  EXPECT_EQ(scene.clouds->GetSheetFogDraws(), 1);
  const glm::dvec3 fog = scene.clouds->GetLastSheetFog().colour * scene.clouds->GetExposure();
  std::cout << "fog colour (exposed): " << fog.x << " " << fog.y << " " << fog.z
            << "; counters: splat_clouds " << scene.clouds->GetCounters().splat_clouds
            << ", impostors_drawn " << scene.clouds->GetCounters().impostors_drawn << "\n";
  EXPECT_LT(std::max({ fog.x, fog.y, fog.z }), 1.0) << "the fog must not clip";
  EXPECT_TRUE(gltest::matchesGolden(image, "cloud_sheet_inside", { 24, 0.5 }, gOut));
}

// Golden: from 1 km above the layer, looking down at 30 degrees over the sheet: impostor tiles,
// no fog.
TEST(CloudSheet, GoldenAboveTheLayer)
{
  const Sheet& s = stratusSheet();
  SheetScene scene(s, pinnedSettings(), 8.0);
  scene.litLikeAScene();
  scene.addGround();
  const glm::dvec3 eye =
    glm::dvec3(s.bounds.centre.x - 3000.0, s.bounds.centre.y, ORIGIN.z + s.band.topM + 1000.0);
  const gltest::Image image = scene.render(eye, eye + glm::dvec3(1732.0, 0.0, -1000.0), 3);
  EXPECT_EQ(scene.clouds->GetSheetFogDraws(), 0);
  EXPECT_EQ(scene.clouds->GetCounters().splat_clouds, 0u);
  EXPECT_TRUE(gltest::matchesGolden(image, "cloud_sheet_above", { 24, 0.5 }, gOut));
}

int main(int argc, char** argv)
{
  return gltest::runGlTests(argc, argv, "gl_cloud_sheet_test", WIDTH, HEIGHT, gContext, gOut);
}
