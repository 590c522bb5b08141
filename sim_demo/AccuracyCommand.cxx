// `sim_demo accuracy [--out DIR] [--quick]` (CONTRACTS.md §1; issue #8 part 1): the
// accuracy-vs-time study (AccuracyStudy.h). Writes DIR/accuracy.json, DIR/report.md and the
// plots of error against time with the Pareto front marked.
#include <filesystem>
#include <iostream>
#include <memory>

#include "cloudlayer/Errors.h"
#include "cloudlayer/vtk/RenderContext.h"

#include "AccuracyStudy.h"
#include "Commands.h"
#include "FrameIO.h"
#include "Plots.h"

namespace sim_demo
{

namespace fs = std::filesystem;

int accuracyCommand(const Args& args)
{
  const CommandSpec spec{ "accuracy",
    "sim_demo accuracy [--out DIR] [--quick]",
    "Measure time and error of the settings that trade one for the other (light raster, gamma,\n"
    "CPU vs GPU shading, particles per cloud, the scattering model, the re-shade threshold over a\n"
    "day; the cloud pass's impostor tolerance, impostor resolution cap and near-cloud offscreen\n"
    "scale) against the reference renderers; write DIR/accuracy.json, DIR/report.md and plots of\n"
    "error against time with the Pareto front marked. About 2-3 minutes on a loaded 2-core machine\n"
    "(152 s measured at load 7, the cloud pass groups included); --quick runs a reduced set in\n"
    "seconds. The GPU read-back rows and the cloud pass groups need a GL context (--backend);\n"
    "without one they are listed as not measured.",
    { { "--out", "DIR", "output folder (default out/accuracy)" },
      { "--quick", "", "a reduced set (seconds): fewer values, a small cloud, tiny images" },
      backendOption() },
    0,
    "" };
  const ParsedArgs parsed = parseCommandLine(spec, args);
  if (parsed.has("--help"))
  {
    std::cout << helpText(spec);
    return 0;
  }
  const fs::path out = parsed.value("--out").value_or("out/accuracy");
  const cloudlayer::BackendChoice backend = chooseBackend(parsed, false);
  // The GL context first: OSMesa re-executes the process.
  std::unique_ptr<cloudlayer::vtk::RenderContext> context;
  std::string glMissing;
  try
  {
    cloudlayer::vtk::RenderContextOptions options;
    // The cloud pass groups' frames; the read-back renders into its own framebuffer of the
    // raster's size.
    options.width = ACCURACY_FRAME_WIDTH;
    options.height = ACCURACY_FRAME_HEIGHT;
    context = cloudlayer::vtk::RenderContext::open(backend, options);
  }
  catch (const cloudlayer::RuntimeFailure& e)
  {
    std::string reason = e.what();
    if (reason.rfind("error: ", 0) == 0)
    {
      reason.erase(0, 7);
    }
    glMissing = "no GL context: " + reason;
    std::cout << "sim_demo accuracy: GPU read-back rows skipped (" << glMissing << ")" << std::endl;
  }
  makeDirectories(out);

  AccuracyOptions options;
  options.quick = parsed.has("--quick");
  options.gl = context.get();
  options.glMissing = glMissing;
  options.progress = [](const std::string& line)
  { std::cout << "sim_demo accuracy: " << line << std::endl; };
  const auto study = runAccuracyStudy(options);
  writeText((out / "accuracy.json").string(), study.dump(2) + "\n");
  const PlotResult plots = makePlots("accuracy", out / "accuracy.json", out);
  if (!plots.problem.empty())
  {
    std::cerr << "warning: " << plots.problem << "\n";
  }
  writeText(
    (out / "report.md").string(), accuracyReportMarkdown(study, plots.files, plots.problem));
  std::cout << "sim_demo accuracy: " << study["rows"].size() << " rows in "
            << study["seconds"].get<double>() << " s -> " << (out / "accuracy.json").string()
            << ", " << (out / "report.md").string() << "\n";
  return 0;
}

} // namespace sim_demo
