// Uses the installed cloudlayer: picks a backend (--backend egl|osmesa|x|auto), opens a 64x64
// headless context, renders a background colour, reads one pixel back and compares images.
// Exits 0 on success, 1 on any failure.
#include <cstdint>
#include <cstdlib>
#include <exception>
#include <iostream>
#include <vector>

#include <vtkNew.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkUnsignedCharArray.h>

#include <cloudlayer/ImageMetrics.h>
#include <cloudlayer/Version.h>
#include <cloudlayer/vtk/RenderContext.h>

int main(int argc, char** argv)
{
  try
  {
    // First thing in main: may re-execute the process for OSMesa.
    const cloudlayer::BackendChoice choice = cloudlayer::vtk::selectBackend(argc, argv);

    const auto context = cloudlayer::vtk::RenderContext::open(
      choice, cloudlayer::vtk::RenderContextOptions{ .width = 64, .height = 64 });

    const double background[3] = { 0.2, 0.4, 0.6 };
    vtkNew<vtkRenderer> renderer;
    renderer->SetBackground(background);
    vtkRenderWindow* window = context->renderWindow();
    window->AddRenderer(renderer);
    window->Render();

    // One pixel from the middle of the frame (RGB, 3 bytes).
    vtkNew<vtkUnsignedCharArray> pixel;
    if (window->GetPixelData(32, 32, 32, 32, /*front=*/0, pixel) != 1 ||
      pixel->GetNumberOfValues() != 3)
    {
      std::cerr << "error: GetPixelData failed\n";
      return 1;
    }
    for (int c = 0; c < 3; ++c)
    {
      const int expected = static_cast<int>(background[c] * 255.0 + 0.5);
      const int got = pixel->GetValue(c);
      if (std::abs(got - expected) > 1)
      {
        std::cerr << "error: pixel channel " << c << " is " << got << ", expected " << expected
                  << "\n";
        return 1;
      }
    }

    // Two identical 2x2 RGB images: PSNR is the cap.
    const std::vector<std::uint8_t> image(2 * 2 * 3, 128);
    const cloudlayer::ImageView8 view{ image, 2, 2, 3 };
    if (cloudlayer::psnrDb(view, view) != cloudlayer::PSNR_CAP_DB)
    {
      std::cerr << "error: psnrDb of identical images is not the cap\n";
      return 1;
    }

    std::cout << "cloudlayer " << cloudlayer::VERSION << ": "
              << cloudlayer::backendName(context->backend()) << ", "
              << context->glInfo().renderer << "\n";
    return 0;
  }
  catch (const std::exception& e)
  {
    std::cerr << e.what() << "\n";
    return 1;
  }
}
