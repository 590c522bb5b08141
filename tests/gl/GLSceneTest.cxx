// GL image test: renders a small VTK scene (opaque and translucent geometry) through one
// headless backend, forced to Mesa's software renderer so that the baseline holds on GPU
// machines too, and checks the image: not blank, and equal to the stored baseline within
// max/mean thresholds. Writes the image for the cross-backend comparison (GLAgreeTest).
//
//   gl_scene_test --backend egl|osmesa --out FILE.png --baseline FILE.png [--update-baseline]
#include <filesystem>
#include <iostream>
#include <string>

#include <gtest/gtest.h>

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkCubeSource.h>
#include <vtkNew.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkSphereSource.h>

#include "cloudlayer/Errors.h"
#include "cloudlayer/ImageMetrics.h"
#include "cloudlayer/vtk/RenderContext.h"

#include "GLTestImages.h"

namespace
{
// Thresholds against the stored baseline, in 8-bit levels per channel. The same Mesa gives
// identical images; these allow for another llvmpipe build or CPU (rasterisation at edges).
constexpr int BASELINE_MAX_ABS = 64;
constexpr double BASELINE_MEAN_ABS = 1.0;
constexpr double MIN_NON_BACKGROUND = 0.15; // the objects cover about a third of the frame

struct Rendered
{
  cloudlayer::vtk::GLInfo info;
  std::string backend;
  gltest::Image image;
  std::filesystem::path baseline;
};
Rendered gRendered;

const std::uint8_t BACKGROUND[3] = { 51, 77, 102 }; // (0.2, 0.3, 0.4)

gltest::Image renderScene(cloudlayer::vtk::RenderContext& context)
{
  vtkNew<vtkRenderer> renderer;
  renderer->SetBackground(0.2, 0.3, 0.4);
  context.renderWindow()->AddRenderer(renderer);

  vtkNew<vtkCubeSource> cube; // opaque, behind
  cube->SetXLength(1.6);
  cube->SetYLength(1.2);
  cube->SetZLength(0.4);
  cube->SetCenter(0.3, -0.1, -0.6);
  vtkNew<vtkPolyDataMapper> cubeMapper;
  cubeMapper->SetInputConnection(cube->GetOutputPort());
  vtkNew<vtkActor> cubeActor;
  cubeActor->SetMapper(cubeMapper);
  cubeActor->GetProperty()->SetColor(0.9, 0.5, 0.2);
  renderer->AddActor(cubeActor);

  vtkNew<vtkSphereSource> sphere; // opaque, front
  sphere->SetCenter(-0.5, 0.2, 0.0);
  sphere->SetRadius(0.45);
  sphere->SetThetaResolution(32);
  sphere->SetPhiResolution(32);
  vtkNew<vtkPolyDataMapper> sphereMapper;
  sphereMapper->SetInputConnection(sphere->GetOutputPort());
  vtkNew<vtkActor> sphereActor;
  sphereActor->SetMapper(sphereMapper);
  sphereActor->GetProperty()->SetColor(0.3, 0.8, 0.4);
  renderer->AddActor(sphereActor);

  vtkNew<vtkSphereSource> blob; // translucent, over both
  blob->SetCenter(0.25, 0.1, 0.3);
  blob->SetRadius(0.6);
  blob->SetThetaResolution(32);
  blob->SetPhiResolution(32);
  vtkNew<vtkPolyDataMapper> blobMapper;
  blobMapper->SetInputConnection(blob->GetOutputPort());
  vtkNew<vtkActor> blobActor;
  blobActor->SetMapper(blobMapper);
  blobActor->GetProperty()->SetColor(1.0, 1.0, 1.0);
  blobActor->GetProperty()->SetOpacity(0.4);
  renderer->AddActor(blobActor);

  vtkCamera* camera = renderer->GetActiveCamera();
  camera->SetPosition(0.0, -0.8, 4.0);
  camera->SetFocalPoint(0.0, 0.0, 0.0);
  camera->SetViewUp(0.0, 1.0, 0.0);
  renderer->ResetCameraClippingRange();

  context.renderWindow()->Render();
  context.finish();
  return cloudlayer::vtk::readFrame(context.renderWindow());
}
} // namespace

TEST(GLScene, ReportsGLStrings)
{
  EXPECT_FALSE(gRendered.info.vendor.empty());
  EXPECT_NE(gRendered.info.renderer, "(null)");
  EXPECT_NE(gRendered.info.version.find("Mesa"), std::string::npos) << gRendered.info.version;
  // Forced software: Mesa's llvmpipe even on a GPU machine.
  EXPECT_NE(gRendered.info.renderer.find("llvmpipe"), std::string::npos) << gRendered.info.renderer;
}

TEST(GLScene, ImageIsNotBlank)
{
  const double covered =
    cloudlayer::nonBackgroundFraction(gRendered.image.view(), BACKGROUND, 2);
  EXPECT_GT(covered, MIN_NON_BACKGROUND);
  EXPECT_LT(covered, 0.9);
  // Opaque and translucent geometry both show: the sphere's green, the cube's orange, and the
  // blob's whitening over the background.
  EXPECT_GT(gltest::countColoursNear(gRendered.image, { 0.3, 0.8, 0.4 }, 0.35), 200);
  EXPECT_GT(gltest::countColoursNear(gRendered.image, { 0.9, 0.5, 0.2 }, 0.35), 200);
}

TEST(GLScene, MatchesBaseline)
{
  ASSERT_TRUE(std::filesystem::exists(gRendered.baseline))
    << "no baseline at " << gRendered.baseline << " (run with --update-baseline)";
  const gltest::Image baseline = cloudlayer::vtk::readPng(gRendered.baseline);
  ASSERT_EQ(baseline.width, gRendered.image.width);
  ASSERT_EQ(baseline.height, gRendered.image.height);
  const auto d = cloudlayer::compareImages(gRendered.image.view(), baseline.view());
  EXPECT_LE(d.maxAbs, BASELINE_MAX_ABS);
  EXPECT_LE(d.meanAbs, BASELINE_MEAN_ABS);
  std::cout << gRendered.backend << " vs baseline: max " << d.maxAbs << ", mean " << d.meanAbs
            << "\n";
}

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  std::filesystem::path out;
  bool update = false;
  for (int i = 1; i < argc; ++i)
  {
    const std::string arg = argv[i];
    if (arg == "--out" && i + 1 < argc)
    {
      out = argv[++i];
    }
    else if (arg == "--baseline" && i + 1 < argc)
    {
      gRendered.baseline = argv[++i];
    }
    else if (arg == "--update-baseline")
    {
      update = true;
    }
  }
  try
  {
    // selectBackend takes --backend out of argv; it must name one backend, not auto.
    const cloudlayer::BackendChoice choice = cloudlayer::vtk::selectBackend(argc, argv);
    if (choice.candidates.size() != 1)
    {
      std::cerr << "gl_scene_test: pass --backend egl or --backend osmesa\n";
      return 2;
    }
    cloudlayer::vtk::RenderContextOptions options;
    options.width = 256;
    options.height = 192;
    options.forceSoftware = true;
    auto context = cloudlayer::vtk::RenderContext::open(choice, options);
    gRendered.info = context->glInfo();
    gRendered.backend = std::string(cloudlayer::backendName(context->backend()));
    gRendered.image = renderScene(*context);
  }
  catch (const std::exception& e)
  {
    std::cerr << e.what() << "\n";
    return 1;
  }
  if (!out.empty())
  {
    cloudlayer::vtk::writePng(gRendered.image, out);
  }
  if (update && !gRendered.baseline.empty())
  {
    cloudlayer::vtk::writePng(gRendered.image, gRendered.baseline);
    std::cout << "baseline written: " << gRendered.baseline << "\n";
  }
  return RUN_ALL_TESTS();
}
