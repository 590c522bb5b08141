#include "BenchHarness.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <map>
#include <sstream>

#include <vtkRenderWindow.h>

#include "cloudlayer/CloudBuilder.h"
#include "cloudlayer/Errors.h"
#include "cloudlayer/EyeScattering.h"
#include "cloudlayer/ForwardScattering.h"
#include "cloudlayer/ReferenceRenderer.h"
#include "cloudlayer/SplatImage.h"
#include "cloudlayer/StandardFlyby.h"
#include "cloudlayer/FrameStatistics.h"
#include "cloudlayer/ImageMetrics.h"
#include "cloudlayer/vtk/GpuForwardScattering.h"
#include "cloudlayer/vtk/RenderContext.h"

#include "FlownScene.h"
#include "FrameIO.h"
#include "PlaceholderScene.h"
#include "StandardFlybyScene.h"

namespace sim_demo
{

using nlohmann::ordered_json;

namespace
{
class PlaceholderBenchScene : public BenchScene
{
public:
  PlaceholderBenchScene(vtkRenderWindow* window, const PlaceholderSettings& settings)
    : mScene(window, settings)
  {
  }
  void update(double simTimeS) override { mScene.update(simTimeS); }
  cloudlayer::FlightSegment segmentAt(double simTimeS) const override
  {
    return mScene.segmentAt(simTimeS);
  }
  int clouds() const override { return static_cast<int>(mScene.blobs().size()); }
  long long particles() const override { return static_cast<long long>(mScene.particleCount()); }

private:
  PlaceholderScene mScene;
};

BenchCase placeholderCase(const std::string& name, std::optional<std::string> reference,
  PlaceholderSettings settings, double stepS, int measured, int multiSamples)
{
  BenchCase c;
  c.name = name;
  c.reference = std::move(reference);
  c.simStepS = stepS;
  c.measuredFrames = measured;
  c.multiSamples = multiSamples;
  c.makeScene = [settings](vtkRenderWindow* window, const BenchCase&) {
    return std::make_unique<PlaceholderBenchScene>(window, settings);
  };
  return c;
}

// A field made on first use and shared by the cases that fly it (shading it is the costly part).
class SharedField
{
public:
  explicit SharedField(std::function<std::shared_ptr<const FlybyField>()> make)
    : mMake(std::move(make))
  {
  }
  std::shared_ptr<const FlybyField> get()
  {
    if (!mField)
    {
      mField = mMake();
    }
    return mField;
  }

private:
  std::function<std::shared_ptr<const FlybyField>()> mMake;
  std::shared_ptr<const FlybyField> mField;
};

BenchCase flybyCase(const std::string& name, std::optional<std::string> reference,
  std::shared_ptr<SharedField> field, FlybyRenderer renderer, double stepS, int measured,
  int referenceEvery)
{
  BenchCase c;
  c.name = name;
  c.reference = std::move(reference);
  c.simStepS = stepS;
  c.measuredFrames = measured;
  c.referenceEvery = referenceEvery;
  // Direct splats are stateless: as the reference they render only the compared frames.
  c.renderComparedFramesOnly = renderer == FlybyRenderer::Splats;
  c.makeScene = [field, renderer](vtkRenderWindow* window, const BenchCase& self) {
    return std::make_unique<StandardFlybyScene>(
      window, field->get(), renderer, self.simStepS, self.passSettings);
  };
  return c;
}

ordered_json summaryJson(const std::vector<double>& ms)
{
  if (ms.empty())
  {
    return nullptr;
  }
  const cloudlayer::FrameTimeSummary s = cloudlayer::summarizeFrameTimes(ms);
  return ordered_json{ { "mean", s.mean }, { "p50", s.p50 }, { "p95", s.p95 }, { "p99", s.p99 },
    { "max", s.max } };
}

ordered_json meanOrNull(const std::vector<double>& values)
{
  if (values.empty())
  {
    return nullptr;
  }
  double sum = 0.0;
  for (double v : values)
  {
    sum += v;
  }
  return sum / double(values.size());
}

struct SegmentData
{
  std::vector<double> ms;
  std::vector<double> psnr;
};

// Counters over the measured frames (CONTRACTS.md §7): per-frame means in bench.json, except
// `reshades`, which the pass counts since it was made: its total is the last frame's value. Keys
// in the order the scene first gave them.
class CounterSums
{
public:
  void add(const ordered_json& frame)
  {
    for (const auto& [name, value] : frame.items())
    {
      if (!value.is_number())
      {
        continue;
      }
      if (mSums.find(name) == mSums.end())
      {
        mOrder.push_back(name);
      }
      mSums[name] += value.get<double>();
      mLast[name] = value.get<double>();
    }
    ++mFrames;
  }
  ordered_json json() const
  {
    ordered_json out = ordered_json::object();
    for (const std::string& name : mOrder)
    {
      out[name] = name == "reshades" ? mLast.at(name) : mSums.at(name) / double(mFrames);
    }
    return out;
  }

private:
  std::vector<std::string> mOrder;
  std::map<std::string, double> mSums;
  std::map<std::string, double> mLast;
  int mFrames = 0;
};
} // namespace

namespace
{
const ordered_json* shadingRow(const ordered_json& rows, const std::string& method, double particles)
{
  for (const auto& row : rows)
  {
    if (row["method"] == method && row["particles"].get<double>() == particles)
    {
      return &row;
    }
  }
  return nullptr;
}

// The CPU path against the paper's GPU read-back, per count, measured in the same run.
std::string shadingComparisonMarkdown(const ordered_json& rows)
{
  std::ostringstream md;
  md << std::fixed << std::setprecision(2);
  bool header = false;
  for (const auto& cpu : rows)
  {
    if (cpu["method"] != "cpu_float")
    {
      continue;
    }
    const double n = cpu["particles"].get<double>();
    const ordered_json* u8 = shadingRow(rows, "gl_readback_u8", n);
    const ordered_json* f32 = shadingRow(rows, "gl_readback_f32", n);
    if (!u8 || !f32)
    {
      continue;
    }
    if (!header)
    {
      md << "CPU path against the GPU read-back (same run):\n\n| particles | cpu ms | u8 ms | f32 ms "
            "| faster GPU / cpu | read-back us/particle (u8, f32) | rel_rmse cpu, u8, f32 | "
            "cpu no worse than u8 | cpu within 2% of f32 |\n|---|---|---|---|---|---|---|---|---|\n";
      header = true;
    }
    const double cpuMs = cpu["ms"].get<double>();
    const double gpuMs = std::min((*u8)["ms"].get<double>(), (*f32)["ms"].get<double>());
    const double rc = cpu["rel_rmse"].get<double>();
    const double ru = (*u8)["rel_rmse"].get<double>();
    const double rf = (*f32)["rel_rmse"].get<double>();
    md << "| " << cpu["particles"] << " | " << cpuMs << " | " << (*u8)["ms"].get<double>() << " | "
       << (*f32)["ms"].get<double>() << " | " << std::setprecision(1) << gpuMs / cpuMs << "x | "
       << (*u8)["readback_us_per_particle"].get<double>() << ", "
       << (*f32)["readback_us_per_particle"].get<double>() << " | " << std::setprecision(4) << rc
       << ", " << ru << ", " << rf << " | " << (rc <= ru ? "yes" : "no") << " | "
       << (std::abs(rc - rf) <= 0.02 * rf ? "yes" : "no") << " |\n"
       << std::setprecision(2);
  }
  if (header)
  {
    md << "\nTargets (issue #4): the CPU path at least 20x faster than the faster GPU read-back at "
          "100k particles; its rel_rmse no worse than u8's and within 2% (relative) of f32's.\n\n";
  }
  return md.str();
}
} // namespace

std::optional<BenchSuite> makeSuite(const std::string& name)
{
  // Two settings of the placeholder scene (smoke suite): fine tessellation is the reference,
  // coarse trades accuracy for time.
  const PlaceholderSettings fine{ 48, 128 };
  const PlaceholderSettings coarse{ 10, 24 };
  BenchSuite suite;
  suite.name = name;
  if (name == "smoke")
  {
    // 60 measured frames at a 1/6 s step fly the same 10 s of path as the standard suite.
    suite.width = 640;
    suite.height = 360;
    // The GPU read-back rows at 1k only: the smoke suite is the test that runs them end to end
    // (bench.json's keys), and 1k costs 0.1 s a run on llvmpipe where 10k costs 0.5-0.8 s (5
    // runs of each format would add ~7 s to a suite that must stay under a minute).
    suite.shadingParticleCounts = { 1000, 10000 };
    suite.gpuShadingParticleCounts = { 1000 };
    suite.cases = { placeholderCase("placeholder_fine", std::nullopt, fine, 1.0 / 6.0, 60, 0),
      placeholderCase("placeholder_coarse", "placeholder_fine", coarse, 1.0 / 6.0, 60, 0) };
    for (BenchCase& c : suite.cases)
    {
      c.referenceEvery = 5;
    }
    // The standard flyby, short: the middle 8 km of the same weather (31 clouds) and its planned
    // flight, 30 frames at a 2 s step over the 60 s, the splat reference on every 3rd.
    const auto flyby = std::make_shared<SharedField>(
      [] { return makeStandardFlybyField(cloudlayer::SMOKE_FLYBY_HALF_SIDE_M); });
    suite.cases.push_back(
      flybyCase("flyby_splats", std::nullopt, flyby, FlybyRenderer::Splats, 2.0, 30, 3));
    suite.cases.push_back(
      flybyCase("flyby_impostors", "flyby_splats", flyby, FlybyRenderer::Layer, 2.0, 30, 3));
    return suite;
  }
  if (name == "standard")
  {
    suite.width = 1280;
    suite.height = 720;
    suite.shadingParticleCounts = { 1000, 10000, 100000, 300000 };
    suite.gpuShadingParticleCounts = suite.shadingParticleCounts;
    // The standard flyby (CONTRACTS.md §8): 1,800 frames at 1/30 s; the splat reference renders
    // every 10th. The placeholder cases of the harness's first version are in the smoke suite
    // only (their splat frames inside a cloud cost 1-4 s each here).
    // Measured (llvmpipe, 1280x720): flyby_splats 218 s for the whole flight at load 5 (its 45
    // inside frames 2.2 s each there, 4.7-5.6 s at load 10); flyby_impostors 211 s for the whole
    // flight with nearOffscreenScale 0.25 (now the default) at load 5, about 25 min with 0.5 (its
    // 443 inside frames 2.8 s each); the far-field cases 2.5-4 min. So the suite takes 11-13 min
    // on this machine, above CONTRACTS.md §6's 10; the flight is the contract's (see README).
    const auto flyby = std::make_shared<SharedField>([] { return makeStandardFlybyField(); });
    suite.cases = { flybyCase("flyby_splats", std::nullopt, flyby, FlybyRenderer::Splats,
                      cloudlayer::FLYBY_FRAME_S, 1800, 10),
      flybyCase("flyby_impostors", "flyby_splats", flyby, FlybyRenderer::Layer,
        cloudlayer::FLYBY_FRAME_S, 1800, 10) };
    // The far field (issue #7): 300 frames at 1/30 s (10 s of level flight above the layer); its
    // splat reference renders 3 of them.
    constexpr int FAR_FRAMES = 300;
    const auto far = std::make_shared<SharedField>(
      [] { return makeFarField(FAR_FRAMES * cloudlayer::FLYBY_FRAME_S); });
    suite.cases.push_back(flybyCase("farfield_splats", std::nullopt, far, FlybyRenderer::Splats,
      cloudlayer::FLYBY_FRAME_S, FAR_FRAMES, 100));
    suite.cases.push_back(flybyCase("farfield_impostors", "farfield_splats", far,
      FlybyRenderer::Layer, cloudlayer::FLYBY_FRAME_S, FAR_FRAMES, 100));
    // The far-field case draws its clouds beyond 10 km as shared sector impostors (the pass's
    // default is off: see CloudPassSettings::farFieldDistanceM).
    suite.cases.back().passSettings.farFieldDistanceM = cloudlayer::FAR_FIELD_CASE_DISTANCE_M;
    return suite;
  }
  return std::nullopt;
}

BenchSuite selectCases(const BenchSuite& suite, const std::vector<std::string>& caseNames,
  std::optional<int> maxFrames, int firstFrame, bool withShading)
{
  if (firstFrame < 0)
  {
    throw cloudlayer::InputError(
      "sim_demo bench: --first-frame: expected an integer >= 0, found " + std::to_string(firstFrame));
  }
  if (maxFrames && *maxFrames < 1)
  {
    throw cloudlayer::InputError(
      "sim_demo bench: --max-frames: expected an integer >= 1, found " + std::to_string(*maxFrames));
  }
  std::vector<std::string> wanted = caseNames;
  for (const std::string& name : caseNames)
  {
    const auto it = std::find_if(suite.cases.begin(), suite.cases.end(),
      [&](const BenchCase& c) { return c.name == name; });
    if (it == suite.cases.end())
    {
      std::string known;
      for (const BenchCase& c : suite.cases)
      {
        known += (known.empty() ? "" : ", ") + c.name;
      }
      throw cloudlayer::InputError("sim_demo bench: --cases: expected cases of the " + suite.name +
        " suite (" + known + "), found '" + cloudlayer::escapeForMessage(name) + "'");
    }
    if (it->reference)
    {
      wanted.push_back(*it->reference); // references are stateless: one level is enough
    }
  }
  BenchSuite out = suite;
  out.cases.clear();
  for (const BenchCase& c : suite.cases)
  {
    if (caseNames.empty() || std::find(wanted.begin(), wanted.end(), c.name) != wanted.end())
    {
      out.cases.push_back(c);
      BenchCase& partial = out.cases.back();
      partial.firstFrame = std::min(firstFrame, c.measuredFrames - 1);
      partial.measuredFrames = c.measuredFrames - partial.firstFrame;
      if (maxFrames)
      {
        partial.measuredFrames = std::min(partial.measuredFrames, *maxFrames);
      }
    }
  }
  if (!withShading)
  {
    out.shadingParticleCounts.clear();
    out.gpuShadingParticleCounts.clear();
  }
  out.maxFrames = maxFrames;
  out.partial = true;
  return out;
}

void setNearOffscreenScale(BenchSuite& suite, double scale)
{
  for (BenchCase& c : suite.cases)
  {
    cloudlayer::CloudPassSettings settings = c.passSettings;
    settings.nearOffscreenScale = scale;
    cloudlayer::validateCloudPassSettings(settings);
    c.passSettings = settings;
  }
  suite.partial = true;
}

void setFarFieldDistance(BenchSuite& suite, double metres)
{
  for (BenchCase& c : suite.cases)
  {
    cloudlayer::CloudPassSettings settings = c.passSettings;
    settings.farFieldDistanceM = metres;
    cloudlayer::validateCloudPassSettings(settings);
    c.passSettings = settings;
  }
  suite.partial = true;
}

ordered_json runSuite(const BenchSuite& suite, const cloudlayer::BackendChoice& backend,
  const std::function<void(const std::string&)>& progress)
{
  ordered_json out;
  out["suite"] = suite.name;
  out["renderer"] = nullptr;
  out["gl_version"] = nullptr;
  out["width"] = suite.width;
  out["height"] = suite.height;
  out["cases"] = ordered_json::array();
  out["shading"] = ordered_json::array();
  if (suite.partial)
  {
    out["partial"] = true;
    out["max_frames"] = suite.maxFrames ? ordered_json(*suite.maxFrames) : ordered_json(nullptr);
    out["first_frame"] = suite.cases.empty() ? 0 : suite.cases.front().firstFrame;
  }

  // Reference frames by case name, then by measured-frame index.
  std::map<std::string, std::map<int, Frame>> referenceFrames;
  const auto suiteStart = std::chrono::steady_clock::now();

  for (const BenchCase& benchCase : suite.cases)
  {
    cloudlayer::vtk::RenderContextOptions options;
    options.width = suite.width;
    options.height = suite.height;
    options.multiSamples = benchCase.multiSamples;
    auto context = cloudlayer::vtk::RenderContext::open(backend, options);
    if (out["renderer"].is_null())
    {
      const auto& info = context->glInfo();
      out["renderer"] = info.renderer;
      out["gl_version"] = info.version;
      out["vendor"] = info.vendor;
      out["backend"] = std::string(cloudlayer::backendName(context->backend()));
      out["platform"] = info.platform;
    }
    std::unique_ptr<BenchScene> scene = benchCase.makeScene(context->renderWindow(), benchCase);

    const std::map<int, Frame>* reference = nullptr;
    if (benchCase.reference)
    {
      const auto it = referenceFrames.find(*benchCase.reference);
      if (it == referenceFrames.end())
      {
        throw cloudlayer::RuntimeFailure("bench case " + benchCase.name + ": reference case " +
          *benchCase.reference + " has not run before it");
      }
      reference = &it->second;
    }
    // Is some later case compared with this one? Then keep its frames.
    bool isReference = false;
    for (const BenchCase& other : suite.cases)
    {
      isReference = isReference || (other.reference && *other.reference == benchCase.name);
    }

    std::vector<double> measuredMs;
    std::vector<double> warmupMs;
    std::vector<double> psnrs;
    std::map<cloudlayer::FlightSegment, SegmentData> segments;
    CounterSums counterSums;
    // Per measured rendered frame, a few counters (for finding frame-time spikes).
    std::map<std::string, std::vector<double>> counterSeries;
    std::vector<std::string> segmentSeries;
    // The frame as PSNR sees it: 8-bit sRGB (CONTRACTS.md §6), encoded here for a linear frame.
    const auto readComparable = [&] {
      Frame frame = cloudlayer::vtk::readFrame(context->renderWindow());
      if (scene->framesAreLinear())
      {
        encodeSrgbInPlace(frame.rgb);
      }
      return frame;
    };
    const auto caseStart = std::chrono::steady_clock::now();
    const int total = benchCase.warmupFrames + benchCase.measuredFrames;
    for (int i = 0; i < total; ++i)
    {
      // Warm-up frames render the path's first frame; measured frames fly the whole path (from
      // frame firstFrame in a partial run; an index is the frame's number on the whole path).
      const int measuredIndex = i < benchCase.warmupFrames
                                  ? -1
                                  : i - benchCase.warmupFrames + benchCase.firstFrame;
      const bool compared = measuredIndex >= 0 && measuredIndex % benchCase.referenceEvery == 0;
      if (measuredIndex >= 0 && benchCase.renderComparedFramesOnly && !compared)
      {
        continue; // a stateless reference: this frame is never compared, so never rendered
      }
      const double simTime = std::max(benchCase.firstFrame, measuredIndex) * benchCase.simStepS;
      scene->update(simTime);
      const double ms = renderTimedMs(*context);
      if (measuredIndex < 0)
      {
        warmupMs.push_back(ms); // reported apart: the first frames' captures (not counted)
        continue;
      }
      const cloudlayer::FlightSegment segment = scene->segmentAt(simTime);
      measuredMs.push_back(ms);
      segmentSeries.emplace_back(cloudlayer::flightSegmentName(segment));
      segments[segment].ms.push_back(ms);
      {
        const ordered_json frameCounters = scene->counters();
        counterSums.add(frameCounters);
        for (const char* name : { "impostors_regenerated", "cloud_pass_ms", "splat_clouds", "sorts" })
        {
          if (frameCounters.contains(name) && frameCounters[name].is_number())
          {
            counterSeries[name].push_back(frameCounters[name].get<double>());
          }
        }
      }
      if (!compared)
      {
        continue;
      }
      if (suite.framesDir)
      {
        cloudlayer::vtk::writePng(readComparable(),
          std::filesystem::path(*suite.framesDir) /
            (benchCase.name + "_" + std::to_string(measuredIndex) + ".png"));
      }
      if (isReference)
      {
        referenceFrames[benchCase.name][measuredIndex] = readComparable();
      }
      if (reference)
      {
        const auto it = reference->find(measuredIndex);
        if (it != reference->end())
        {
          const Frame frame = readComparable();
          const double psnr = cloudlayer::psnrDb(frame.view(), it->second.view());
          psnrs.push_back(psnr);
          segments[segment].psnr.push_back(psnr);
        }
      }
    }
    const double caseSeconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - caseStart).count();

    ordered_json c;
    c["name"] = benchCase.name;
    c["reference"] = benchCase.reference ? ordered_json(*benchCase.reference) : ordered_json(nullptr);
    c["frames"] = benchCase.measuredFrames;
    c["rendered_frames"] = measuredMs.size();
    c["frame_ms"] = summaryJson(measuredMs);
    ordered_json segs = ordered_json::object();
    for (cloudlayer::FlightSegment s : { cloudlayer::FlightSegment::Outside,
           cloudlayer::FlightSegment::Approach, cloudlayer::FlightSegment::Inside })
    {
      const SegmentData& data = segments[s];
      segs[std::string(cloudlayer::flightSegmentName(s))] = ordered_json{
        { "frames", data.ms.size() }, { "frame_ms", summaryJson(data.ms) },
        { "psnr_db", meanOrNull(data.psnr) } };
    }
    c["segments"] = segs;
    c["psnr_db"] = meanOrNull(psnrs);
    c["psnr_min_db"] =
      psnrs.empty() ? ordered_json(nullptr) : ordered_json(*std::min_element(psnrs.begin(), psnrs.end()));
    c["compared_frames"] = psnrs.size();
    c["reference_every"] = benchCase.referenceEvery;
    c["clouds"] = scene->clouds();
    c["particles"] = scene->particles();
    c["counters"] = counterSums.json();
    c["sim_step_s"] = benchCase.simStepS;
    c["warmup_frames"] = benchCase.warmupFrames;
    c["multisamples"] = benchCase.multiSamples;
    c["frame_ms_series"] = measuredMs;
    c["warmup_frame_ms_series"] = warmupMs;
    c["segment_series"] = segmentSeries;
    c["counter_series"] = ordered_json::object();
    for (const auto& [name, values] : counterSeries)
    {
      c["counter_series"][name] = values;
    }
    c["case_seconds"] = caseSeconds;
    c["scene"] = scene->describe();
    out["cases"].push_back(c);
    if (progress)
    {
      std::ostringstream line;
      line << std::fixed << std::setprecision(1) << benchCase.name << ": p50 "
           << c["frame_ms"]["p50"].get<double>() << " ms over " << measuredMs.size()
           << " frames (" << caseSeconds << " s)";
      if (!psnrs.empty())
      {
        line << ", PSNR " << c["psnr_db"].get<double>() << " dB vs " << *benchCase.reference;
      }
      progress(line.str());
    }
    scene.reset();
    context.reset();
  }
  out["shading"] = runShadingRows(suite.shadingParticleCounts, progress,
    suite.gpuShadingParticleCounts.empty() ? nullptr : &backend, suite.gpuShadingParticleCounts);
  out["suite_seconds"] =
    std::chrono::duration<double>(std::chrono::steady_clock::now() - suiteStart).count();
  return out;
}

namespace
{
// Runs of pass 1 per count: the median of several where a run is cheap, fewer where it takes
// seconds (the GPU read-back at 100k and more), so that the standard suite stays in 10 minutes.
int shadingRuns(const std::string& method, std::size_t count)
{
  if (method == "cpu_float")
  {
    return count >= 300000 ? 3 : 5;
  }
  return count >= 300000 ? 1 : count >= 100000 ? 3 : 5;
}
} // namespace

ordered_json runShadingRows(const std::vector<std::size_t>& particleCounts,
  const std::function<void(const std::string&)>& progress,
  const cloudlayer::BackendChoice* gpuBackend, const std::vector<std::size_t>& gpuCounts)
{
  ordered_json rows = ordered_json::array();
  const cloudlayer::ForwardScatteringSettings settings; // the defaults
  const glm::dvec3 toSun(0.35, -0.4, 0.85);
  // The GPU rows render into an offscreen framebuffer of the raster's size: the window is small.
  std::unique_ptr<cloudlayer::vtk::RenderContext> context;
  if (gpuBackend)
  {
    cloudlayer::vtk::RenderContextOptions options;
    options.width = 64;
    options.height = 64;
    context = cloudlayer::vtk::RenderContext::open(*gpuBackend, options);
  }
  struct Method
  {
    std::string name;
    std::function<cloudlayer::ForwardScatteringResult(const cloudlayer::Particles&,
      cloudlayer::vtk::GpuForwardScatteringStats*)>
      shade;
  };
  std::vector<Method> methods{ { "cpu_float",
    [&](const cloudlayer::Particles& p, cloudlayer::vtk::GpuForwardScatteringStats*) {
      return cloudlayer::computeForwardScattering(p, toSun, settings);
    } } };
  if (context)
  {
    for (auto format : { cloudlayer::vtk::LightRasterFormat::Rgba8,
           cloudlayer::vtk::LightRasterFormat::Rgba32F })
    {
      methods.push_back({ std::string("gl_readback_") + cloudlayer::vtk::lightRasterFormatName(format),
        [&, format](const cloudlayer::Particles& p, cloudlayer::vtk::GpuForwardScatteringStats* stats) {
          return cloudlayer::vtk::computeForwardScatteringGpu(
            context->renderWindow(), p, toSun, settings, format, stats);
        } });
    }
  }
  for (std::size_t count : particleCounts)
  {
    cloudlayer::CloudBuildOptions options;
    options.type = cloudlayer::CloudType::CumulusMediocris;
    options.seed = 1;
    options.particleCount = count;
    const cloudlayer::Particles particles = cloudlayer::buildCloud(options);

    // rel_rmse (CONTRACTS.md §6): the cloud splatted with each shading against the reference
    // renderer's image of the same cloud, camera and sun (256x256, the default framing).
    const cloudlayer::PinholeCamera camera = cloudlayer::framingCamera(
      cloudlayer::fitBounds(particles), { 0.0, -1.0, 0.15 }, 40.0, 256, 256);
    cloudlayer::ReferenceSettings referenceSettings;
    referenceSettings.phase = settings.phase;
    referenceSettings.gammaSr = settings.gammaSr;
    const cloudlayer::ReferenceVolume volume(particles, toSun, referenceSettings);
    const cloudlayer::LinearImage referenceImage = volume.render(camera);

    for (const Method& method : methods)
    {
      const bool gpu = method.name != "cpu_float";
      if (gpu && std::find(gpuCounts.begin(), gpuCounts.end(), count) == gpuCounts.end())
      {
        continue;
      }
      if (gpu)
      {
        context->renderWindow()->MakeCurrent();
      }
      const int runs = shadingRuns(method.name, count);
      std::vector<double> ms;
      std::vector<double> readbackUs;
      cloudlayer::ForwardScatteringResult shading;
      for (int r = 0; r < runs; ++r)
      {
        cloudlayer::vtk::GpuForwardScatteringStats stats;
        const auto start = std::chrono::steady_clock::now();
        shading = method.shade(particles, &stats);
        ms.push_back(
          std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
        readbackUs.push_back(stats.readbackUsPerParticle());
        if (shading.incident.size() != count)
        {
          throw cloudlayer::RuntimeFailure("shading bench: wrong number of shaded particles");
        }
      }
      const double median = cloudlayer::percentile(ms, 50.0);
      const auto colours =
        cloudlayer::computeEyeScattering(particles, shading.incident, toSun, camera.eye);
      const cloudlayer::LinearImage splats = cloudlayer::compositeSplats(particles, colours, camera);
      const double relRmse = cloudlayer::relRmse(splats.view(), referenceImage.view());
      ordered_json row{ { "method", method.name }, { "particles", count }, { "ms", median },
        { "rel_rmse", relRmse }, { "reference_spacing_m", volume.spacingM() },
        { "raster", settings.rasterSize }, { "gamma_sr", settings.gammaSr },
        { "phase", settings.phase.name() }, { "runs", runs } };
      if (method.name == "cpu_float")
      {
        row["state_bytes_per_particle"] = cloudlayer::PARTICLE_STATE_BYTES;
        // I_k (12) and the order (4) are kept; light-space position, depth, footprint (32)
        // while pass 1 runs.
        row["shading_bytes_per_particle"] = 16;
        row["working_bytes_per_particle"] = 32;
      }
      else
      {
        // One glReadPixels per particle; the time it takes includes waiting for the draws
        // before it (the pipeline stall that is the paper's cost).
        row["readback_us_per_particle"] = cloudlayer::percentile(readbackUs, 50.0);
        row["renderer"] = context->glInfo().renderer;
      }
      rows.push_back(row);
      if (progress)
      {
        std::ostringstream line;
        line << std::fixed << std::setprecision(1) << "shading " << method.name << " " << count
             << " particles: " << median << " ms (median of " << runs << "), rel_rmse "
             << std::setprecision(3) << relRmse;
        progress(line.str());
      }
    }
  }
  return rows;
}

double fittedGrowthExponent(const ordered_json& shadingRows, const std::string& method)
{
  double sx = 0.0;
  double sy = 0.0;
  double sxx = 0.0;
  double sxy = 0.0;
  int n = 0;
  for (const auto& row : shadingRows)
  {
    if (row.value("method", std::string()) != method)
    {
      continue;
    }
    const double x = std::log(row["particles"].get<double>());
    const double y = std::log(std::max(1e-6, row["ms"].get<double>()));
    sx += x;
    sy += y;
    sxx += x * x;
    sxy += x * y;
    ++n;
  }
  const double denominator = n * sxx - sx * sx;
  return n >= 2 && denominator > 0.0 ? (n * sxy - sx * sy) / denominator : std::nan("");
}

namespace
{
const ordered_json* findCase(const ordered_json& bench, const std::string& name)
{
  for (const auto& c : bench["cases"])
  {
    if (c["name"] == name)
    {
      return &c;
    }
  }
  return nullptr;
}

// Issue #7's targets for a cloud-pass case against its splat reference, per segment, from one
// run: the mean frame-time ratio, the mean PSNR and the case's p99/p50.
std::string cloudPassTargetsMarkdown(const ordered_json& bench)
{
  std::ostringstream md;
  md << std::fixed << std::setprecision(2);
  bool header = false;
  for (const auto& c : bench["cases"])
  {
    if (c["reference"].is_null())
    {
      continue;
    }
    const ordered_json* ref = findCase(bench, c["reference"].get<std::string>());
    if (!ref || (*ref)["scene"].is_null() || c["scene"].is_null())
    {
      continue; // targets apply to the flyby scenes (splat reference, cloud pass case)
    }
    for (const char* segment : { "outside", "approach", "inside" })
    {
      const auto& mine = c["segments"][segment];
      const auto& theirs = (*ref)["segments"][segment];
      if (mine["frame_ms"].is_null() || theirs["frame_ms"].is_null())
      {
        continue;
      }
      if (!header)
      {
        md << "## Cloud pass against its splat reference (issue #7's targets)\n\n"
              "| case | segment | frames (case / reference) | mean ms (case / reference) | "
              "faster | PSNR dB | p99/p50 |\n|---|---|---|---|---|---|---|\n";
        header = true;
      }
      const double a = mine["frame_ms"]["mean"].get<double>();
      const double b = theirs["frame_ms"]["mean"].get<double>();
      md << "| " << c["name"].get<std::string>() << " | " << segment << " | " << mine["frames"]
         << " / " << theirs["frames"] << " | " << a << " / " << b << " | " << std::setprecision(1)
         << b / a << "x | "
         << std::setprecision(1);
      if (mine["psnr_db"].is_null())
      {
        md << "—";
      }
      else
      {
        md << mine["psnr_db"].get<double>();
      }
      md << " | " << std::setprecision(2)
         << mine["frame_ms"]["p99"].get<double>() / mine["frame_ms"]["p50"].get<double>() << " |\n";
    }
  }
  if (header)
  {
    md << "\nTargets (issue #7, llvmpipe): `outside` at least 10x faster than the splats (mean "
          "frame time), PSNR at least 35 dB, p99 at most 2.5x p50; `inside` at least 3x faster than "
          "full-resolution splats at PSNR at least 30 dB. The reference renders only its compared "
          "frames, so its means are over those.\n\n";
  }
  return md.str();
}
} // namespace

std::string benchReportMarkdown(const ordered_json& bench, const std::vector<std::string>& plots,
  const std::string& plotProblem)
{
  std::ostringstream md;
  md << std::fixed << std::setprecision(2);
  md << "# Benchmark: " << bench["suite"].get<std::string>() << " suite\n\n";
  md << "- Renderer: **" << bench["renderer"].get<std::string>() << "** ("
     << bench["gl_version"].get<std::string>() << "), backend "
     << bench.value("backend", std::string("?")) << ", " << bench.value("platform", std::string("?"))
     << "\n";
  md << "- Size: " << bench["width"] << "x" << bench["height"]
     << "; frame time is the wall time from the start of `Render()` to the end of `glFinish()`, "
        "warm-up frames excluded; simulation time advances by a fixed step.\n";
  md << "- Suite wall time: " << bench["suite_seconds"].get<double>() << " s\n\n";
  md << "| case | reference | frames | mean ms | p50 | p95 | p99 | max | PSNR dB (mean / min) |\n";
  md << "|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& c : bench["cases"])
  {
    const auto& f = c["frame_ms"];
    md << "| " << c["name"].get<std::string>() << " | "
       << (c["reference"].is_null() ? std::string("—") : c["reference"].get<std::string>()) << " | "
       << c["frames"]
       << (c.contains("rendered_frames") && c["rendered_frames"] != c["frames"]
              ? " (" + c["rendered_frames"].dump() + " rendered)"
              : std::string())
       << " | " << f["mean"].get<double>() << " | " << f["p50"].get<double>()
       << " | " << f["p95"].get<double>() << " | " << f["p99"].get<double>() << " | "
       << f["max"].get<double>() << " | ";
    if (c["psnr_db"].is_null())
    {
      md << "— |\n";
    }
    else
    {
      md << c["psnr_db"].get<double>() << " / " << c["psnr_min_db"].get<double>() << " ("
         << c["compared_frames"] << " frames) |\n";
    }
  }
  md << "\n## Segments (p50 ms, frames)\n\n| case | outside | approach | inside |\n|---|---|---|---|\n";
  for (const auto& c : bench["cases"])
  {
    md << "| " << c["name"].get<std::string>();
    for (const char* s : { "outside", "approach", "inside" })
    {
      const auto& seg = c["segments"][s];
      if (seg["frame_ms"].is_null())
      {
        md << " | —";
      }
      else
      {
        md << " | " << seg["frame_ms"]["p50"].get<double>() << " (" << seg["frames"] << ")";
      }
    }
    md << " |\n";
  }
  md << "\n";
  if (!bench["cases"].empty() && bench["cases"][0]["frame_ms"].is_object())
  {
    const double base = bench["cases"][0]["frame_ms"]["p50"].get<double>();
    md << "Ratios of p50 frame time to `" << bench["cases"][0]["name"].get<std::string>()
       << "`, measured in this run:";
    for (const auto& c : bench["cases"])
    {
      md << " " << c["name"].get<std::string>() << " " << c["frame_ms"]["p50"].get<double>() / base
         << "x;";
    }
    md << "\n\n";
  }
  md << cloudPassTargetsMarkdown(bench);
  if (!bench["shading"].empty())
  {
    md << "## Shading preprocess (pass 1)\n\n| method | particles | ms (median) | raster | gamma sr "
          "| phase | rel_rmse |\n|---|---|---|---|---|---|---|\n";
    for (const auto& row : bench["shading"])
    {
      md << "| " << row["method"].get<std::string>() << " | " << row["particles"] << " | "
         << row["ms"].get<double>() << " | " << row["raster"] << " | " << row["gamma_sr"] << " | "
         << row.value("phase", std::string("?")) << " | "
         << (row["rel_rmse"].is_null() ? std::string("—")
                                       : std::to_string(row["rel_rmse"].get<double>()))
         << " |\n";
    }
    md << "\nTime grows as particles^" << fittedGrowthExponent(bench["shading"])
       << " for cpu_float (least-squares fit of log ms on log particles). Bytes per particle: "
       << cloudlayer::PARTICLE_STATE_BYTES
       << " of state, 16 kept by the shading (I_k, order), 32 more while pass 1 runs.\n\n";
    md << shadingComparisonMarkdown(bench["shading"]);
  }
  if (plots.empty())
  {
    md << "Plots: not produced (" << plotProblem << ").\n";
  }
  for (const std::string& p : plots)
  {
    md << "![" << p << "](" << p << ")\n\n";
  }
  return md.str();
}

} // namespace sim_demo
