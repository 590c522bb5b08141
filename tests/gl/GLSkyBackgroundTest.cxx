// GL test of cloudlayer::vtk::SkyBackground (the sky dome as a cube map through vtkSkybox),
// through one headless backend forced to llvmpipe:
//  (a) the sun's disc is drawn where the camera projects the sun's direction (the cube faces'
//      layout, VTK's upload and vtkSkybox's lookup agree with SkyDome.h), for a camera at the
//      origin and one kilometres away (the skybox looks up by direction only);
//  (b) the sky's pixels are SkyDome::radiance of their view direction, exposed, within a few
//      8-bit levels, above and below the horizon.
//
//   gl_sky_background_test --backend egl|osmesa
#include <filesystem>
#include <cmath>
#include <iostream>
#include <memory>
#include <numbers>
#include <string>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include <vtkCamera.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>

#include "cloudlayer/FrameExposure.h"
#include "cloudlayer/SkyDome.h"
#include "cloudlayer/vtk/ImageIO.h"
#include "cloudlayer/vtk/RenderContext.h"
#include "cloudlayer/vtk/SkyBackground.h"

#include "GLTestImages.h"

namespace
{
constexpr int SIZE = 256;
constexpr double DEG = std::numbers::pi / 180.0;

cloudlayer::vtk::RenderContext* gContext = nullptr;

glm::dvec3 direction(double elevationDeg, double azimuthDeg)
{
  const double e = elevationDeg * DEG;
  const double a = azimuthDeg * DEG;
  return { std::cos(e) * std::sin(a), std::cos(e) * std::cos(a), std::sin(e) };
}

struct Scene
{
  vtkSmartPointer<vtkRenderer> renderer = vtkSmartPointer<vtkRenderer>::New();
  std::unique_ptr<cloudlayer::vtk::SkyBackground> sky;

  Scene(const glm::dvec3& eye, const glm::dvec3& forward)
  {
    gContext->renderWindow()->AddRenderer(renderer);
    sky = std::make_unique<cloudlayer::vtk::SkyBackground>(renderer);
    vtkCamera* camera = renderer->GetActiveCamera();
    camera->SetPosition(eye.x, eye.y, eye.z);
    const glm::dvec3 focus = eye + forward * 100.0;
    camera->SetFocalPoint(focus.x, focus.y, focus.z);
    camera->SetViewUp(0.0, 0.0, 1.0);
    camera->SetViewAngle(60.0);
    camera->SetClippingRange(1.0, 50000.0);
  }
  ~Scene() { gContext->renderWindow()->RemoveRenderer(renderer); }

  // Display coordinates (pixels, origin bottom left) of a direction from the eye.
  glm::dvec2 project(const glm::dvec3& eye, const glm::dvec3& dir)
  {
    const glm::dvec3 p = eye + dir * 10000.0;
    renderer->SetWorldPoint(p.x, p.y, p.z, 1.0);
    renderer->WorldToDisplay();
    double d[3];
    renderer->GetDisplayPoint(d);
    return { d[0], d[1] };
  }

  // The view direction through the centre of pixel (x, y).
  glm::dvec3 viewDirection(const glm::dvec3& eye, int x, int y)
  {
    renderer->SetDisplayPoint(x + 0.5, y + 0.5, 0.5);
    renderer->DisplayToWorld();
    double w[4];
    renderer->GetWorldPoint(w);
    return glm::normalize(glm::dvec3(w[0], w[1], w[2]) / w[3] - eye);
  }
};

cloudlayer::SkyDomeLights lights(const glm::dvec3& sun)
{
  cloudlayer::SkyDomeLights l;
  l.sunDir = sun;
  l.moonDir = direction(-40.0, 0.0);
  l.observerAltitudeM = 1000.0;
  return l;
}
} // namespace

// (a) Exposed so that the disc saturates (twice the white point) and the sky stays dark: the
// centroid of the pixels at a quarter of white or more is the sun's projection within 0.5 pixel
// (measured 0.17 on llvmpipe, EGL and OSMesa)
// (the disc is 2.3 pixels across at 60 degrees over 256 pixels, drawn from texels of 0.35
// degrees, 1.5 pixels), and they are few (11 measured).
TEST(GLSkyBackground, SunDiscWhereTheCameraSeesTheSun)
{
  const glm::dvec3 sun = direction(12.0, 75.0);
  const cloudlayer::SkyDome dome(lights(sun));
  for (const glm::dvec3 eye : { glm::dvec3(0.0), glm::dvec3(3000.0, -2000.0, 900.0) })
  {
    Scene scene(eye, direction(5.0, 62.0));
    scene.sky->SetDome(dome);
    scene.sky->SetExposure(2.0 / dome.sunDiscRadiance().y);
    gContext->renderWindow()->Render();
    const cloudlayer::vtk::RgbImage frame = cloudlayer::vtk::readFrame(gContext->renderWindow());
    double sx = 0.0;
    double sy = 0.0;
    double sw = 0.0;
    int lit = 0;
    for (int y = 0; y < frame.height; ++y)
      for (int x = 0; x < frame.width; ++x)
      {
        const double v =
          frame.rgb[(std::size_t(y) * std::size_t(frame.width) + std::size_t(x)) * 3 + 1];
        if (v >= 64.0) // the disc; the aureole's faint pixels lean toward the brighter horizon
        {
          sx += v * (x + 0.5);
          sy += v * (y + 0.5);
          sw += v;
          ++lit;
        }
      }
    ASSERT_GT(sw, 0.0) << "no sun drawn";
    const glm::dvec2 expected = scene.project(eye, sun);
    EXPECT_NEAR(sx / sw, expected.x, 0.5) << eye.x;
    EXPECT_NEAR(sy / sw, expected.y, 0.5) << eye.x;
    EXPECT_LT(lit, 30) << eye.x;
    std::cout << "sun disc: centroid off by (" << sx / sw - expected.x << ", "
              << sy / sw - expected.y << ") pixels, " << lit << " pixels lit\n";
  }
}

// (b) At a normal exposure every sampled pixel is the dome's radiance in its direction, within
// 3 levels (measured 1 on llvmpipe, EGL and OSMesa): the dither (half a level), the texture's
// bilinear interpolation of the texels and the frame's rounding. A mirrored or rotated face,
// a flipped row order or a missing exposure is off by tens of levels.
TEST(GLSkyBackground, PixelsAreTheDomesRadiance)
{
  const glm::dvec3 sun = direction(30.0, 200.0);
  const cloudlayer::SkyDome dome(lights(sun));
  const glm::dvec3 eye(500.0, 700.0, 1000.0);
  Scene scene(eye, direction(0.0, 10.0));
  scene.sky->SetDome(dome);
  const double exposure = 12.0;
  scene.sky->SetExposure(exposure);
  gContext->renderWindow()->Render();
  const cloudlayer::vtk::RgbImage frame = cloudlayer::vtk::readFrame(gContext->renderWindow());
  int worst = 0;
  int checked = 0;
  for (int y = 5; y < SIZE; y += 17)
    for (int x = 5; x < SIZE; x += 23)
    {
      const glm::dvec3 dir = scene.viewDirection(eye, x, y);
      if (std::abs(std::asin(dir.z)) < 1.5 * DEG)
        continue; // the horizon's edge: a step within one texel
      const glm::dvec3 l = dome.radiance(dir);
      for (int c = 0; c < 3; ++c)
      {
        const int want = cloudlayer::exposeTo8Bit(l[c], exposure);
        const int got =
          frame
            .rgb[(std::size_t(y) * std::size_t(frame.width) + std::size_t(x)) * 3 + std::size_t(c)];
        EXPECT_NEAR(got, want, 3) << x << " " << y << " " << c;
        worst = std::max(worst, std::abs(got - want));
      }
      ++checked;
    }
  EXPECT_GT(checked, 100);
  RecordProperty("worst_level_error", std::to_string(worst));
  std::cout << "sky pixels against SkyDome::radiance: worst " << worst << " levels over " << checked
            << " pixels\n";
}

int main(int argc, char** argv)
{
  std::filesystem::path out; // these tests write no images
  return gltest::runGlTests(argc, argv, "gl_sky_background_test", SIZE, SIZE, gContext, out);
}
