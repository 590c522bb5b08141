// `sim_demo run [SCENE] [--out DIR] [--window]`: fly the scene's path, write frames, a per-frame
// CSV, summary.json and report.md. Until scene files land (issue #6) it flies the built-in
// placeholder scene.
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <map>
#include <sstream>

#include <nlohmann/json.hpp>
#include <vtkRenderWindow.h>

#include "cloudlayer/Errors.h"
#include "cloudlayer/FrameStatistics.h"
#include "cloudlayer/vtk/RenderContext.h"

#include "Commands.h"
#include "FrameIO.h"
#include "PlaceholderScene.h"
#include "Plots.h"

namespace sim_demo
{

namespace fs = std::filesystem;
using nlohmann::ordered_json;

namespace
{
CommandSpec runSpec()
{
  return { "run", "sim_demo run [SCENE] [--out DIR] [--window] [options]",
    "Fly the scene's path headless (or in a window), writing PNG frames, frames.csv, summary.json\n"
    "and report.md. Without SCENE it flies the built-in placeholder scene (terrain, aircraft,\n"
    "eight small cumulus clouds drawn as splats) into out/default.",
    { { "--out", "DIR", "output folder (default out/<scene stem>)" },
      { "--window", "", "render in an X window (backend x)" }, backendOption(),
      { "--frames", "N", "frames to render, 1..100000 (default 300: 10 s at 1/30 s)" },
      { "--size", "WxH", "image size (default 1280x720)" },
      { "--frame-every", "N", "write every Nth frame as PNG, 1..100000 (default 30)" },
      { "--msaa", "N", "multisamples, 0..16 (default 0: off)" } },
    1, "SCENE" };
}

std::string resolveSceneStem(const ParsedArgs& parsed)
{
  if (parsed.positionals.empty())
  {
    return "default";
  }
  const std::string& scene = parsed.positionals.front();
  const bool bareName = scene.find('/') == std::string::npos &&
    fs::path(scene).extension() != ".toml";
  const fs::path path = bareName ? fs::path("config/scenes") / (scene + ".toml") : fs::path(scene);
  if (!fs::exists(path))
  {
    throw cloudlayer::InputError("scene '" + scene + "': no such file (looked for " +
      path.string() + ")");
  }
  throw cloudlayer::RuntimeFailure("scene " + path.string() +
    ": scene files are not read yet (issue #6); run without SCENE for the placeholder scene");
}
} // namespace

int runCommand(const Args& args)
{
  const CommandSpec spec = runSpec();
  const ParsedArgs parsed = parseCommandLine(spec, args);
  if (parsed.has("--help"))
  {
    std::cout << helpText(spec);
    return 0;
  }
  const std::string stem = resolveSceneStem(parsed);
  const int frames = parsed.intValue("--frames", 300, 1, 100000);
  const int frameEvery = parsed.intValue("--frame-every", 30, 1, 100000);
  const auto [width, height] = parsed.sizeValue("--size", { 1280, 720 });
  const bool window = parsed.has("--window");
  const fs::path out = parsed.value("--out").value_or("out/" + stem);
  const double stepS = 1.0 / 30.0;

  cloudlayer::vtk::RenderContextOptions options;
  options.width = width;
  options.height = height;
  options.multiSamples = parsed.intValue("--msaa", 0, 0, 16);
  options.window = window;
  const cloudlayer::BackendChoice backend = chooseBackend(parsed, window);
  auto context = cloudlayer::vtk::RenderContext::open(backend, options);
  makeDirectories(out / "frames");

  PlaceholderScene scene(context->renderWindow(), PlaceholderSettings{});
  std::ostringstream csv;
  csv << "frame,sim_time_s,frame_ms,segment,camera_x_m,camera_y_m,camera_z_m,png,"
         "particles_splatted,sorts,cloud_pass_ms\n";
  std::vector<double> allMs;
  std::map<std::string, std::vector<double>> segmentMs;
  std::vector<std::string> written;
  for (int i = 0; i < frames; ++i)
  {
    const double t = i * stepS;
    scene.update(t);
    const std::size_t sortsBefore = scene.clouds()->GetSorts();
    const double ms = renderTimedMs(*context);
    const std::string segment(cloudlayer::flightSegmentName(scene.segmentAt(t)));
    std::string png;
    if (i % frameEvery == 0 || i == frames - 1)
    {
      std::ostringstream name;
      name << "frames/frame_" << std::setw(5) << std::setfill('0') << i << ".png";
      png = name.str();
      cloudlayer::vtk::writePng(cloudlayer::vtk::readFrame(context->renderWindow()), out / png);
      written.push_back(png);
    }
    allMs.push_back(ms);
    segmentMs[segment].push_back(ms);
    const auto eye = scene.path().cameraPosition(t);
    csv << i << ',' << t << ',' << ms << ',' << segment << ',' << eye.x << ',' << eye.y << ','
        << eye.z << ',' << png << ',' << scene.clouds()->GetParticlesSplatted() << ','
        << (scene.clouds()->GetSorts() - sortsBefore) << ',' << scene.clouds()->GetCloudPassMs()
        << '\n';
  }
  writeText((out / "frames.csv").string(), csv.str());

  // Warm-up frames (shader compilation, llvmpipe's JIT) are kept in the CSV, not in the summary.
  const int warmup = std::min(10, frames - 1);
  const std::vector<double> measured(allMs.begin() + warmup, allMs.end());
  const auto summary = cloudlayer::summarizeFrameTimes(measured);
  const auto& info = context->glInfo();
  ordered_json json;
  json["scene"] = stem;
  json["backend"] = std::string(cloudlayer::backendName(context->backend()));
  json["platform"] = info.platform;
  json["renderer"] = info.renderer;
  json["vendor"] = info.vendor;
  json["gl_version"] = info.version;
  json["width"] = width;
  json["height"] = height;
  json["frames"] = frames;
  json["sim_step_s"] = stepS;
  json["warmup_frames"] = warmup;
  json["frame_ms"] = { { "mean", summary.mean }, { "p50", summary.p50 }, { "p95", summary.p95 },
    { "p99", summary.p99 }, { "max", summary.max } };
  ordered_json segs = ordered_json::object();
  for (const auto& [name, ms] : segmentMs)
  {
    segs[name] = { { "frames", ms.size() } };
  }
  json["segments"] = segs;
  json["pngs"] = written;
  if (!context->skippedBackends().empty())
  {
    json["skipped_backends"] = context->skippedBackends();
  }
  writeText((out / "summary.json").string(), json.dump(2) + "\n");

  const PlotResult plots = makePlots("run", out / "summary.json", out);
  if (!plots.problem.empty())
  {
    std::cerr << "warning: " << plots.problem << "\n";
  }

  std::ostringstream md;
  md << std::fixed << std::setprecision(2);
  md << "# sim_demo run: " << stem << "\n\n";
  md << "- Renderer: **" << info.renderer << "** (" << info.vendor << ", " << info.version
     << "), backend " << json["backend"].get<std::string>() << " (" << info.platform << ")\n";
  md << "- " << frames << " frames at " << width << "x" << height
     << ", fixed simulation step 1/30 s; MSAA " << options.multiSamples << "\n";
  md << "- Frame time (Render + glFinish, first " << warmup << " frames excluded): mean "
     << summary.mean << " ms, p50 " << summary.p50 << ", p95 " << summary.p95 << ", max "
     << summary.max << "\n";
  md << "- Segments (frames):";
  for (const auto& [name, ms] : segmentMs)
  {
    md << " " << name << " " << ms.size() << ";";
  }
  md << "\n\nThe scene is the foundation's placeholder: terrain, aircraft and eight cumulus "
        "humilis clouds (shaded on the CPU, drawn as particle splats by vtkCloudSplatPass).\n\n";
  for (const std::string& p : plots.files)
  {
    md << "![" << p << "](" << p << ")\n\n";
  }
  const std::size_t shown[] = { 0, written.size() / 2, written.size() - 1 };
  for (std::size_t k = 0; k < 3; ++k)
  {
    if (k > 0 && shown[k] == shown[k - 1])
    {
      continue;
    }
    md << "![" << written[shown[k]] << "](" << written[shown[k]] << ")\n\n";
  }
  writeText((out / "report.md").string(), md.str());
  std::cout << "sim_demo run: " << frames << " frames on " << info.renderer << " ("
            << json["backend"].get<std::string>() << "), p50 " << summary.p50 << " ms -> "
            << out.string() << "/report.md\n";
  return 0;
}

} // namespace sim_demo
