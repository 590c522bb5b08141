// `sim_demo run [SCENE] [--out DIR] [--window]`: fly the scene's path, write frames, a per-frame
// CSV, summary.json and report.md (FlownScene.h builds the scene from the scene file).
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <map>
#include <memory>
#include <sstream>

#include <nlohmann/json.hpp>
#include <vtkRenderWindow.h>

#include "cloudlayer/CloudPassCounters.h"
#include "cloudlayer/CloudPassSettings.h"
#include "cloudlayer/ContactSheet.h"
#include "cloudlayer/Errors.h"
#include "cloudlayer/FrameStatistics.h"
#include "cloudlayer/SceneFile.h"
#include "cloudlayer/UtcTime.h"
#include "cloudlayer/vtk/RenderContext.h"

#include "Commands.h"
#include "FrameIO.h"
#include "FlownScene.h"
#include "Plots.h"
#include "VideoWriter.h"

namespace sim_demo
{

namespace fs = std::filesystem;
using nlohmann::ordered_json;

namespace
{
// Frames a run renders by default: the scene's duration at its step, at most this many.
constexpr int DEFAULT_MAX_FRAMES = 90;
constexpr std::size_t CONTACT_SHEET_THUMBNAILS = 12;
constexpr int CONTACT_SHEET_THUMB_WIDTH = 320;

CommandSpec runSpec()
{
  return { "run", "sim_demo run [SCENE] [--out DIR] [--window] [options]",
    "Fly a scene file (config/scenes/NAME.toml by bare name, or a path) headless (or in a\n"
    "window), writing PNG frames, frames.csv, summary.json and report.md. Without SCENE it flies\n"
    "the shipped scene fair_weather_flyby.",
    { { "--out", "DIR", "output folder (default out/<scene stem>)" },
      { "--window", "", "render in an X window (backend x)" }, backendOption(),
      { "--frames", "N", "frames to render, 1..100000 (default: the scene's duration at its step, at most 90)" },
      { "--size", "WxH", "image size (default: the scene's render size)" },
      { "--frame-every", "N", "write every Nth frame as PNG, 1..100000 (default 30)" },
      { "--msaa", "N", "multisamples, 0..16 (default 0: off)" },
      { "--no-video", "", "no DIR/flight.mp4, even when ffmpeg is installed" },
      { "--utc", "TIME[,TIME...]", "light the scene for this UTC time (YYYY-MM-DDTHH:MM:SSZ) instead of\n"
        "its start; several times: one frame each, side by side in DIR/montage.png" },
      { "--max-clouds", "N", "clouds drawn, nearest the camera first, 1..10000 (default 24)" },
      { "--particles", "N", "particles per cloud, 1..100000 (default 600)" },
      { "--clouds", "MODE", "how vtkCloudLayerPass draws the clouds: auto (default: impostors, splats "
        "in and near clouds), splats (the reference) or impostors" },
      { "--start-s", "S", "start the flight S seconds into the scene, 0..1e6 (default 0)" },
      { "--recentre-m", "M", "floating-origin re-centre distance, 1..100000 metres (default 20000)" } },
    1, "SCENE" };
}

// One frame of the scene per time, each written as frames/utc_N.png, and all of them side by
// side (left to right, in the order given) in montage.png.
int runMontage(const cloudlayer::Scene& sceneFile, cloudlayer::vtk::RenderContext& context,
  FlownSceneOptions sceneOptions, const std::vector<cloudlayer::UtcTime>& times,
  const fs::path& out)
{
  std::vector<cloudlayer::vtk::RgbImage> images;
  for (std::size_t k = 0; k < times.size(); ++k)
  {
    sceneOptions.utc = times[k];
    FlownScene scene(sceneFile, context.renderWindow(), sceneOptions);
    renderTimedMs(context);
    images.push_back(cloudlayer::vtk::readFrame(context.renderWindow()));
    encodeSrgbInPlace(images.back().rgb);
    const fs::path png = out / "frames" / ("utc_" + std::to_string(k) + ".png");
    cloudlayer::vtk::writePng(images.back(), png);
    std::cerr << "sim_demo run: " << cloudlayer::formatUtcTime(times[k]) << ": sun "
              << scene.sunElevationDeg() << " deg, light " << scene.lightSource() << ", exposure "
              << scene.exposure() << " -> " << png.string() << "\n";
    context.renderWindow()->RemoveRenderer(scene.renderer());
  }
  cloudlayer::vtk::RgbImage montage;
  montage.width = images.front().width * int(images.size());
  montage.height = images.front().height;
  montage.rgb.assign(std::size_t(montage.width) * std::size_t(montage.height) * 3, 0);
  for (std::size_t k = 0; k < images.size(); ++k)
  {
    const auto& image = images[k];
    for (int y = 0; y < image.height; ++y)
    {
      const std::size_t row = std::size_t(image.width) * 3;
      std::copy_n(image.rgb.begin() + std::ptrdiff_t(std::size_t(y) * row), row,
        montage.rgb.begin() +
          std::ptrdiff_t((std::size_t(y) * std::size_t(montage.width) + k * std::size_t(image.width)) * 3));
    }
  }
  cloudlayer::vtk::writePng(montage, out / "montage.png");
  std::cout << "sim_demo run: " << times.size() << " times side by side -> "
            << (out / "montage.png").string() << "\n";
  return 0;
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
  const fs::path scenePath =
    resolveScenePath(parsed.positionals.empty() ? DEFAULT_SCENE : parsed.positionals.front());
  const std::string stem = scenePath.stem().string();
  const cloudlayer::Scene sceneFile = cloudlayer::loadSceneFile(scenePath);
  const double stepS = sceneFile.stepS;
  const int sceneFrames =
    static_cast<int>(std::clamp(std::ceil(sceneFile.durationS / stepS - 1e-9), 1.0, 100000.0));
  const int frames = parsed.intValue("--frames", std::min(sceneFrames, DEFAULT_MAX_FRAMES), 1, 100000);
  const int frameEvery = parsed.intValue("--frame-every", 30, 1, 100000);
  const auto [width, height] =
    parsed.sizeValue("--size", { sceneFile.render.width, sceneFile.render.height });
  const bool window = parsed.has("--window");
  const fs::path out = parsed.value("--out").value_or("out/" + stem);
  FlownSceneOptions sceneOptions;
  sceneOptions.flownSpanS = double(frames) * stepS;
  std::vector<cloudlayer::UtcTime> montageTimes;
  if (const auto utc = parsed.value("--utc"))
  {
    std::stringstream list(*utc);
    for (std::string item; std::getline(list, item, ',');)
    {
      montageTimes.push_back(cloudlayer::parseUtcTime(item, "sim_demo run: --utc"));
    }
    if (montageTimes.empty())
    {
      throw cloudlayer::InputError("sim_demo run: --utc: expected a UTC time, found ''");
    }
    sceneOptions.utc = montageTimes.front();
  }
  sceneOptions.budget.maxClouds = std::size_t(parsed.intValue("--max-clouds", 24, 1, 10000));
  sceneOptions.budget.particlesPerCloud = std::size_t(parsed.intValue("--particles", 600, 1, 100000));
  if (const auto mode = parsed.value("--clouds"))
  {
    const auto parsedMode = cloudlayer::parseCloudPassMode(*mode);
    if (!parsedMode)
    {
      throw cloudlayer::InputError(
        "sim_demo run: --clouds: expected auto, splats or impostors, found '" + *mode + "'");
    }
    sceneOptions.cloudMode = *parsedMode;
  }

  const double startS = parsed.numberValue("--start-s", 0.0, 1.0e6, false).value_or(0.0);
  sceneOptions.recentreDistanceM =
    parsed.numberValue("--recentre-m", 1.0, cloudlayer::MAX_RECENTRE_DISTANCE_M, false).value_or(20000.0);

  cloudlayer::vtk::RenderContextOptions options;
  options.width = width;
  options.height = height;
  options.multiSamples = parsed.intValue("--msaa", 0, 0, 16);
  options.window = window;
  const cloudlayer::BackendChoice backend = chooseBackend(parsed, window, sceneFile.render.backend);
  auto context = cloudlayer::vtk::RenderContext::open(backend, options);
  std::cerr << "sim_demo run: " << scenePath.string() << ": placing and shading the clouds\n";
  makeDirectories(out / "frames");
  if (montageTimes.size() > 1)
  {
    return runMontage(sceneFile, *context, sceneOptions, montageTimes, out);
  }

  FlownScene scene(sceneFile, context->renderWindow(), sceneOptions);
  // The pass's cross-fades step with the simulation (reproducible runs), not the wall clock.
  scene.clouds()->SetFrameSeconds(stepS);
  std::cerr << "sim_demo run: " << scene.cloudCount() << " clouds, " << scene.particleCount()
            << " particles; sun " << scene.sunElevationDeg() << " deg, light " << scene.lightSource()
            << ", exposure " << scene.exposure() << " (light alone " << scene.lightExposure()
            << "); sky update " << scene.skyTableMs() << " ms table + " << scene.skyFacesMs()
            << " ms faces\n";
  std::ostringstream csv;
  // The cloud pass's counters of each frame (CONTRACTS.md §7), as columns after the frame's
  // (right after png, as since 0.3.0), then the floating origin's re-centres and the clouds held.
  csv << "frame,sim_time_s,frame_ms,segment,camera_x_m,camera_y_m,camera_z_m,png";
  for (const auto& [name, value] : cloudlayer::CloudPassCounters{}.fields())
  {
    csv << ',' << name;
  }
  csv << ",rebases,clouds_held\n";
  std::map<std::string, double, std::less<>> counterSums;
  cloudlayer::CloudPassCounters lastCounters;
  std::vector<double> allMs;
  std::map<std::string, std::vector<double>> segmentMs;
  std::vector<std::string> written;

  // The report's contact sheet: thumbnails of frames spread over the whole flight.
  const std::vector<std::size_t> sheetFrames =
    cloudlayer::chooseContactSheetFrames(std::size_t(frames), CONTACT_SHEET_THUMBNAILS);
  const cloudlayer::ContactSheetLayout sheetLayout = cloudlayer::contactSheetLayout(
    sheetFrames.size(), width, height, std::min(width, CONTACT_SHEET_THUMB_WIDTH));
  std::vector<std::vector<std::uint8_t>> sheetThumbs;
  // The MP4: every frame, at the scene's own rate, when ffmpeg is there.
  std::unique_ptr<VideoWriter> video;
  std::string videoProblem;
  if (parsed.has("--no-video"))
  {
    videoProblem = "not asked for (--no-video)";
  }
  else if (const auto ffmpeg = findFfmpeg())
  {
    video = std::make_unique<VideoWriter>(
      *ffmpeg, out / "flight.mp4", out / "ffmpeg.log", width, height, 1.0 / stepS);
  }
  else
  {
    videoProblem = "ffmpeg is not installed (apt-get install ffmpeg)";
  }
  for (int i = 0; i < frames; ++i)
  {
    const double t = startS + i * stepS;
    scene.update(t);
    const double ms = renderTimedMs(*context);
    const std::string segment(cloudlayer::flightSegmentName(scene.segmentAt(t)));
    std::string png;
    const bool writePngNow = i % frameEvery == 0 || i == frames - 1;
    const bool inSheet =
      std::binary_search(sheetFrames.begin(), sheetFrames.end(), std::size_t(i));
    if (writePngNow || inSheet || video)
    {
      cloudlayer::vtk::RgbImage image = cloudlayer::vtk::readFrame(context->renderWindow());
      encodeSrgbInPlace(image.rgb);
      if (writePngNow)
      {
        std::ostringstream name;
        name << "frames/frame_" << std::setw(5) << std::setfill('0') << i << ".png";
        png = name.str();
        cloudlayer::vtk::writePng(image, out / png);
        written.push_back(png);
      }
      if (inSheet)
      {
        sheetThumbs.push_back(
          cloudlayer::boxReduce(image.view(), sheetLayout.thumbWidth, sheetLayout.thumbHeight));
      }
      if (video)
      {
        video->write(image);
      }
    }
    allMs.push_back(ms);
    if ((i + 1) % 10 == 0 || i == frames - 1)
    {
      std::cerr << "sim_demo run: frame " << (i + 1) << "/" << frames << " (" << ms << " ms)\n";
    }
    segmentMs[segment].push_back(ms);
    const auto eye = scene.cameraPosition(t);
    csv << i << ',' << t << ',' << ms << ',' << segment << ',' << eye.x << ',' << eye.y << ','
        << eye.z << ',' << png;
    lastCounters = scene.clouds()->GetCounters();
    for (const auto& [name, value] : lastCounters.fields())
    {
      csv << ',' << value;
      counterSums[std::string(name)] += value;
    }
    csv << ',' << scene.rebaseCount() << ',' << scene.cloudCount() << '\n';
  }
  writeText((out / "frames.csv").string(), csv.str());
  if (video)
  {
    videoProblem = video->finish();
    video.reset();
  }
  {
    std::vector<cloudlayer::ImageView8> views;
    for (const auto& thumb : sheetThumbs)
    {
      views.push_back({ thumb, sheetLayout.thumbWidth, sheetLayout.thumbHeight, 3 });
    }
    const std::uint8_t background[3] = { 24, 24, 24 };
    cloudlayer::vtk::RgbImage sheet;
    sheet.width = sheetLayout.width;
    sheet.height = sheetLayout.height;
    sheet.rgb = cloudlayer::composeContactSheet(
      views, sheetLayout, sheetLayout.thumbWidth, sheetLayout.thumbHeight, background, true);
    cloudlayer::vtk::writePng(sheet, out / "contact_sheet.png");
  }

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
  json["clouds"] = scene.cloudCount();
  json["clouds_peak"] = scene.peakCloudCount();
  json["clouds_added"] = scene.cloudsAdded();
  json["clouds_dropped"] = scene.cloudsDropped();
  json["rebases"] = scene.rebaseCount();
  json["cloud_stream_ms_max"] = scene.maxStreamMs();
  json["rebase_ms_last"] = scene.lastRebaseMs();
  json["particles"] = scene.particleCount();
  json["sun_elevation_deg"] = scene.sunElevationDeg();
  json["exposure"] = scene.exposure();
  const std::string cloudMode(cloudlayer::cloudPassModeName(scene.cloudMode()));
  json["cloud_mode"] = cloudMode;
  json["warmup_frames"] = warmup;
  json["frame_ms"] = { { "mean", summary.mean }, { "p50", summary.p50 }, { "p95", summary.p95 },
    { "p99", summary.p99 }, { "max", summary.max } };
  ordered_json segs = ordered_json::object();
  for (const auto& [name, ms] : segmentMs)
  {
    segs[name] = { { "frames", ms.size() } };
  }
  json["segments"] = segs;
  // The cloud pass's counters (CONTRACTS.md §7's names): means per frame over all frames, but
  // reshades, which the pass counts since construction, as its total after the last frame.
  ordered_json counters = ordered_json::object();
  for (const auto& [name, value] : lastCounters.fields())
  {
    counters[std::string(name)] =
      name == "reshades" ? value : counterSums[std::string(name)] / double(frames);
  }
  json["counters"] = counters;
  json["pngs"] = written;
  json["contact_sheet"] = "contact_sheet.png";
  json["contact_sheet_frames"] = sheetFrames;
  json["video"] = videoProblem.empty() ? ordered_json("flight.mp4") : ordered_json(nullptr);
  if (!videoProblem.empty())
  {
    json["video_missing"] = videoProblem;
  }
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
     << ", fixed simulation step " << stepS << " s; MSAA " << options.multiSamples << "\n";
  md << "- Frame time (Render + glFinish, first " << warmup << " frames excluded): mean "
     << summary.mean << " ms, p50 " << summary.p50 << ", p95 " << summary.p95 << ", max "
     << summary.max << "\n";
  md << "- Segments (frames):";
  for (const auto& [name, ms] : segmentMs)
  {
    md << " " << name << " " << ms.size() << ";";
  }
  md << "\n\nScene " << scenePath.string() << ": " << scene.cloudCount() << " clouds of its weather ("
     << scene.particleCount() << " particles, shaded on the CPU for the "
     << scene.lightSource() << " at " << scene.sunElevationDeg()
     << " deg sun elevation, drawn by vtkCloudLayerPass in mode " << cloudMode
     << "), exposure " << scene.exposure() << ".\n\n";
  md << "Cloud pass counters (CONTRACTS.md §7), mean per frame over all " << frames
     << " frames (reshades: the total; frames.csv has each frame's):\n\n| counter | mean |\n|---|---|\n";
  for (const auto& [name, value] : counters.items())
  {
    md << "| " << name << " | " << value.get<double>() << " |\n";
  }
  md << "\n";
  for (const std::string& p : plots.files)
  {
    md << "![" << p << "](" << p << ")\n\n";
  }
  md << "## Contact sheet\n\nFrames";
  for (std::size_t k : sheetFrames)
  {
    md << " " << k;
  }
  md << " (left to right, top to bottom):\n\n![contact sheet](contact_sheet.png)\n\n";
  md << "## Video\n\n";
  if (videoProblem.empty())
  {
    md << "[flight.mp4](flight.mp4): every frame, " << (1.0 / stepS) << " frames a second.\n\n";
  }
  else
  {
    md << "No MP4: " << videoProblem << ".\n\n";
  }
  md << "## Frames\n\n";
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
