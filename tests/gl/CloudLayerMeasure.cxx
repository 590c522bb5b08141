// Measures vtkCloudLayerPass on a field of clouds seen from outside (not a test: figures for the
// report). Renders the same camera path twice in one run, with every cloud as splats and with
// impostors (the defaults), and prints median frame times (Render + glFinish), their ratio, the
// PSNR of impostor frames against the splat frames of the same cameras, and the impostor
// captures per frame on the moving camera.
//
//   cloud_layer_measure --backend egl|osmesa [--clouds N] [--particles P] [--frames F]
//                       [--width W --height H] [--inside] [--warmup N (30)] [--out DIR]
// --inside flies through the middle cloud instead and adds the offscreen scales 0.5 and 0.25.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include <vtkCamera.h>
#include <vtkNew.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>

#include "cloudlayer/CloudBuilder.h"
#include "cloudlayer/ForwardScattering.h"
#include "cloudlayer/ImageMetrics.h"
#include "cloudlayer/vtk/ImageIO.h"
#include "cloudlayer/vtk/RenderContext.h"
#include "cloudlayer/vtk/vtkCloudLayerPass.h"

namespace
{
double median(std::vector<double> v)
{
  std::sort(v.begin(), v.end());
  return v.empty() ? 0.0 : v[v.size() / 2];
}
} // namespace

int main(int argc, char** argv)
{
  int clouds = 100;
  int particles = 1000;
  int frames = 40;
  int width = 1280, height = 720;
  std::filesystem::path out;
  bool inside = false;
  int warmup = 30;
  for (int i = 1; i < argc; ++i)
  {
    const std::string a = argv[i];
    if (a == "--inside")
    {
      inside = true;
      continue;
    }
    if (i + 1 >= argc)
    {
      break;
    }
    if (a == "--clouds") clouds = std::stoi(argv[++i]);
    else if (a == "--particles") particles = std::stoi(argv[++i]);
    else if (a == "--frames") frames = std::stoi(argv[++i]);
    else if (a == "--width") width = std::stoi(argv[++i]);
    else if (a == "--height") height = std::stoi(argv[++i]);
    else if (a == "--out") out = argv[++i];
    else if (a == "--warmup") warmup = std::stoi(argv[++i]);
  }
  if (clouds < 1 || particles < 1 || frames < 2 || width < 16 || height < 16)
  {
    std::cerr << "error: cloud_layer_measure: expected --clouds, --particles >= 1, --frames >= 2\n";
    return 2;
  }
  std::unique_ptr<cloudlayer::vtk::RenderContext> context;
  try
  {
    const cloudlayer::BackendChoice choice = cloudlayer::vtk::selectBackend(argc, argv);
    cloudlayer::vtk::RenderContextOptions options;
    options.width = width;
    options.height = height;
    options.forceSoftware = true;
    context = cloudlayer::vtk::RenderContext::open(choice, options);
    std::cout << "renderer: " << context->glInfo().renderer << "\n";
  }
  catch (const std::exception& e)
  {
    std::cerr << e.what() << "\n";
    return 1;
  }
  // The field: clouds on a jittered grid, 700 m apart, bases at 1200 m; the sun from the south-east.
  const glm::dvec3 toSun{ 0.5, -0.6, 0.6 };
  const cloudlayer::PhaseFunction phase = cloudlayer::PhaseFunction::cloudDroplets();
  struct FieldCloud
  {
    cloudlayer::Particles particles;
    std::vector<glm::vec3> incident;
    glm::dvec3 origin;
  };
  std::vector<FieldCloud> field;
  const int side = int(std::ceil(std::sqrt(double(clouds))));
  for (int k = 0; k < clouds; ++k)
  {
    cloudlayer::CloudBuildOptions o;
    o.type = cloudlayer::CloudType::CumulusHumilis;
    o.seed = std::uint64_t(k + 1);
    o.particleCount = std::size_t(particles);
    FieldCloud c;
    c.particles = cloudlayer::buildCloud(o);
    cloudlayer::ForwardScatteringSettings fs;
    fs.phase = phase;
    c.incident = cloudlayer::computeForwardScattering(c.particles, toSun, fs).incident;
    const double jx = std::fmod(k * 137.0, 300.0) - 150.0, jy = std::fmod(k * 251.0, 300.0) - 150.0;
    c.origin = { (k % side) * 700.0 + jx, (k / side) * 700.0 + jy, 1200.0 };
    field.push_back(std::move(c));
  }
  const double extent = (side - 1) * 700.0;
  // The camera: south of the field, 3 km out, a little above the bases, flying east at 80 m/s.
  // --inside: through the middle cloud instead, 150 m above its base, flying east.
  const FieldCloud& middle = field[std::size_t((side / 2) * side + side / 2) % field.size()];
  auto cameraAt = [&](vtkCamera* cam, int frame) {
    const double x = 0.3 * extent + frame * (80.0 / 30.0);
    if (inside)
    {
      const glm::dvec3 e = middle.origin + glm::dvec3(-150.0 + frame * (80.0 / 30.0), 0.0, 150.0);
      cam->SetPosition(e.x, e.y, e.z);
      cam->SetFocalPoint(e.x + 1000.0, e.y + 200.0, e.z);
      cam->SetViewUp(0, 0, 1);
      cam->SetViewAngle(60.0);
      cam->SetClippingRange(1.0, extent + 10000.0);
      return;
    }
    cam->SetPosition(x, -3000.0, 1500.0);
    cam->SetFocalPoint(x, 0.5 * extent, 1300.0);
    cam->SetViewUp(0, 0, 1);
    cam->SetViewAngle(60.0);
    cam->SetClippingRange(100.0, extent + 10000.0);
  };
  const double exposure = 8.0;
  auto run = [&](const cloudlayer::CloudPassSettings& s, std::vector<cloudlayer::vtk::RgbImage>& images,
               std::vector<double>& ms, std::vector<double>& regenerated) {
    vtkNew<vtkRenderer> renderer;
    renderer->SetBackground(0.25, 0.4, 0.65);
    context->renderWindow()->AddRenderer(renderer);
    vtkNew<vtkCloudLayerPass> pass;
    pass->InstallInto(renderer);
    pass->SetSettings(s);
    pass->SetExposure(exposure);
    pass->SetFrameSeconds(1.0 / 30.0);
    for (const FieldCloud& c : field)
    {
      pass->AddCloud(c.particles, c.incident, phase, toSun, c.origin);
    }
    for (int f = -warmup; f < frames; ++f) // warm-up frames (shaders, the first captures)
    {
      cameraAt(renderer->GetActiveCamera(), std::max(f, 0));
      const auto t0 = std::chrono::steady_clock::now();
      context->renderWindow()->Render();
      context->finish();
      const double t = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
      if (f < 0)
      {
        continue;
      }
      ms.push_back(t);
      std::cerr << "frame " << f << " " << t << " ms\n";
      regenerated.push_back(double(pass->GetCounters().impostors_regenerated));
      if (f % 10 == 0)
      {
        images.push_back(cloudlayer::vtk::readFrame(context->renderWindow()));
      }
    }
    const auto k = pass->GetCounters();
    std::cout << cloudlayer::cloudPassModeName(s.mode) << " scale " << s.nearOffscreenScale
              << " fade " << s.nearFadeDistanceM << ": last frame";
    for (const auto& [name, value] : k.fields())
    {
      std::cout << " " << name << "=" << value;
    }
    std::cout << "\n";
    context->renderWindow()->RemoveRenderer(renderer);
  };
  cloudlayer::CloudPassSettings reference;
  reference.mode = cloudlayer::CloudPassMode::Splats;
  std::vector<cloudlayer::CloudPassSettings> variants;
  {
    cloudlayer::CloudPassSettings v; // the defaults
    variants.push_back(v);
    if (inside)
    {
      v.nearOffscreenScale = 0.5;
      variants.push_back(v);
      v.nearOffscreenScale = 0.25;
      variants.push_back(v);
    }
  }
  std::vector<cloudlayer::vtk::RgbImage> refImages;
  std::vector<double> refMs, refRegen;
  run(reference, refImages, refMs, refRegen);
  std::cout << clouds << " clouds x " << particles << " particles, " << width << "x" << height
            << ", " << frames << " frames, " << (inside ? "inside a cloud" : "from outside") << "\n"
            << "median frame ms: splats (full resolution) " << median(refMs) << "\n";
  for (const cloudlayer::CloudPassSettings& v : variants)
  {
    std::vector<cloudlayer::vtk::RgbImage> images;
    std::vector<double> ms, regen;
    run(v, images, ms, regen);
    double psnrSum = 0.0, psnrMin = 1e9;
    for (std::size_t i = 0; i < refImages.size(); ++i)
    {
      const double p = cloudlayer::psnrDb(images[i].view(), refImages[i].view());
      psnrSum += p;
      psnrMin = std::min(psnrMin, p);
      if (!out.empty())
      {
        std::filesystem::create_directories(out);
        cloudlayer::vtk::writePng(refImages[i], out / ("splats_" + std::to_string(i) + ".png"));
        cloudlayer::vtk::writePng(images[i], out / (std::string(cloudlayer::cloudPassModeName(v.mode)) +
          "_" + std::to_string(v.nearOffscreenScale) + "_" + std::to_string(i) + ".png"));
      }
    }
    double sum = 0.0;
    for (double r : regen) sum += r;
    std::cout << cloudlayer::cloudPassModeName(v.mode) << ", offscreen scale " << v.nearOffscreenScale
              << ": median frame ms " << median(ms) << ", splats / this " << median(refMs) / median(ms)
              << "; PSNR against the splats: mean " << psnrSum / double(refImages.size())
              << " dB, min " << psnrMin << " dB over " << refImages.size()
              << " frames; captures per frame mean " << sum / double(regen.size()) << ", max "
              << *std::max_element(regen.begin(), regen.end()) << "\n";
  }
  return 0;
}
