// The measurements of `sim_demo accuracy` (AccuracyStudy.h). Every group runs on a stated cloud,
// camera and sun; its error is rel_rmse (CONTRACTS.md §6) against the most accurate image that
// can be had for it:
//  - light raster, shading method, particles: the reference renderer (the forward model ray
//    marched, ReferenceRenderer.h), which integrates the very model pass 1 discretises;
//  - gamma and the scattering model: the Monte Carlo reference (full multiple scattering,
//    MonteCarloRenderer.h): gamma changes the model itself, so a forward-model reference with
//    the same gamma would only measure the discretisation;
//  - the re-shade threshold: the cloud shaded exactly for the sun of the moment (the stale
//    shading's own error; both splatted the same way).
//  - the cloud pass's impostor tolerance, impostor resolution cap and near-cloud offscreen
//    scale: the same flight with every cloud as full-resolution splats (mode splats), and the
//    error there is psnr_db (CONTRACTS.md §6) on the 8-bit frames instead of rel_rmse.
// Timings are medians of several runs where a run is cheap (the values of a setting timed in
// shuffled rounds, on the calling thread's CPU clock where the work runs on it alone; see
// TimeBase), one run where it takes seconds.
#include "AccuracyStudy.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iomanip>
#include <functional>
#include <map>
#include <numeric>
#include <optional>
#include <sstream>
#include <thread>

#include <stdlib.h>
#include <time.h>

#include <glm/geometric.hpp>
#include <vtkCamera.h>
#include <vtkNew.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>

#include "cloudlayer/CloudBuilder.h"
#include "cloudlayer/Ephemeris.h"
#include "cloudlayer/Errors.h"
#include "cloudlayer/EyeScattering.h"
#include "cloudlayer/ForwardScattering.h"
#include "cloudlayer/FrameStatistics.h"
#include "cloudlayer/ImageMetrics.h"
#include "cloudlayer/MonteCarloRenderer.h"
#include "cloudlayer/MultipleScatteringAmbient.h"
#include "cloudlayer/ParetoFront.h"
#include "cloudlayer/Random.h"
#include "cloudlayer/ReferenceRenderer.h"
#include "cloudlayer/ReshadeRule.h"
#include "cloudlayer/ReshadeSchedule.h"
#include "cloudlayer/SceneClouds.h"
#include "cloudlayer/SplatImage.h"
#include "cloudlayer/vtk/GpuForwardScattering.h"
#include "cloudlayer/vtk/ImageIO.h"
#include "cloudlayer/vtk/RenderContext.h"
#include "cloudlayer/vtk/vtkCloudLayerPass.h"

namespace sim_demo
{

using nlohmann::ordered_json;

namespace
{
using Clock = std::chrono::steady_clock;

double msSince(Clock::time_point start)
{
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

constexpr double MEDIAN_BUDGET_MS = 150.0;
constexpr int MAX_RUNS = 21;

/// CPU time of the calling thread (ms).
double threadCpuMs()
{
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return double(t.tv_sec) * 1e3 + double(t.tv_nsec) * 1e-6;
}

/// CPU time of the whole process, every thread (ms): llvmpipe's rasteriser threads included.
double processCpuMs()
{
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return double(t.tv_sec) * 1e3 + double(t.tv_nsec) * 1e-6;
}

/// Which clock a group's `ms` is read from.
enum class TimeBase
{
  /// CPU time of the calling thread: for work that runs on it alone (pass 1, the eye pass and
  /// the compositor of these clouds: parallelFor keeps loops under PARALLEL_MIN_ITEMS on the
  /// caller). On this shared 2-core machine a run is preempted by other processes for a whole
  /// time slice (measured: 1.65 ms runs coming out at 9.7 ms in 40% of the rounds), which makes
  /// medians of wall time bimodal; the thread's CPU time is the work itself.
  ThreadCpu,
  /// Wall time: for work on other threads (llvmpipe's, the GPU's).
  Wall,
};

struct Timing
{
  double ms = 0.0;     ///< the median on the group's clock
  double wallMs = 0.0; ///< the median wall time
  int runs = 0;
};

/// Times `jobs` in rounds (each job once, in a shuffled order, then again), so that a change in
/// the shared machine's load hits every value of a setting alike: at least `minRuns` rounds,
/// more while the rounds took less than MEDIAN_BUDGET_MS per job and fewer than MAX_RUNS were
/// made. The medians of each job's times.
std::vector<Timing> interleavedMedians(const std::vector<std::function<void()>>& jobs,
  int minRuns,
  TimeBase base = TimeBase::ThreadCpu)
{
  std::vector<std::vector<double>> wall(jobs.size());
  std::vector<std::vector<double>> cpu(jobs.size());
  double total = 0.0;
  int rounds = 0;
  std::vector<std::size_t> order(jobs.size());
  std::iota(order.begin(), order.end(), std::size_t(0));
  cloudlayer::Random rng = cloudlayer::Random::stream(1, 0);
  while (rounds < minRuns || (total < MEDIAN_BUDGET_MS * double(jobs.size()) && rounds < MAX_RUNS))
  {
    for (std::size_t k = order.size(); k > 1; --k)
    {
      std::swap(order[k - 1], order[std::min(k - 1, std::size_t(rng.uniform() * double(k)))]);
    }
    for (const std::size_t i : order)
    {
      const double cpu0 = threadCpuMs();
      const auto start = Clock::now();
      jobs[i]();
      wall[i].push_back(msSince(start));
      cpu[i].push_back(threadCpuMs() - cpu0);
      total += wall[i].back();
    }
    ++rounds;
  }
  std::vector<Timing> out;
  for (std::size_t i = 0; i < jobs.size(); ++i)
  {
    const double w = cloudlayer::percentile(wall[i], 50.0);
    out.push_back({ base == TimeBase::Wall ? w : cloudlayer::percentile(cpu[i], 50.0), w, rounds });
  }
  return out;
}

/// Direction to the sun in the cloud frame (x east, y north, z up) from elevation and azimuth
/// (degrees, azimuth from north, clockwise), as `sim_demo shade` takes them.
glm::dvec3 sunDirection(double elevationDeg, double azimuthDeg)
{
  const double e = elevationDeg * M_PI / 180.0;
  const double a = azimuthDeg * M_PI / 180.0;
  return { std::sin(a) * std::cos(e), std::cos(a) * std::cos(e), std::sin(e) };
}

constexpr double SUN_ELEVATION_DEG = 35.0; // `sim_demo shade`'s default sun
constexpr double SUN_AZIMUTH_DEG = 135.0;
const glm::dvec3 FROM_SOUTH{ 0.0, -1.0, 0.15 }; // `sim_demo shade`'s default framing
constexpr double FOV_DEG = 40.0;

/// What one run measures; `quick` shrinks it to seconds.
struct Plan
{
  cloudlayer::CloudType cloudA = cloudlayer::CloudType::CumulusMediocris;
  std::size_t particlesA = 0; ///< 0: the type's default
  int sizeA = 128;
  std::vector<int> rasters{ 16, 32, 64, 128, 256 };
  std::vector<std::size_t> particleCounts{ 250, 600, 1000, 2000, 4000, 6000, 16000 };
  bool ownReferences = true;
  std::size_t particlesB = 600;
  int sizeB = 32;
  int spp = 2048;
  std::vector<double> gammas{ 0.01, 0.03, 0.09, 0.3, 1.0, 3.0 };
  int sizeC = 64;
  double dayStepS = 10.0;
  std::vector<double> thresholds{ 0.1, 0.25, 0.5, 1.0, 2.0, 5.0 };
  int evaluatedIntervals = 8;
  int cheapRuns = 5;
  int gpuRuns = 3;
  // The cloud pass groups (cloudPassGroups).
  int passClouds = 16;
  std::size_t passParticles = 500;
  int passFrames = 60;
  int passWarmup = 20; // more than the 0.5 s cross-fade of the fly-through switch
  int passCompareEvery = 5;
  int passRepeats = 3; // flights a value (cloudPassGroups: the median of their mean frame times)
  // Finest first: each group's first value is its psnr_vs_finest_db reference.
  std::vector<double> passTolerances{ 0.03, 0.0625, 0.125, 0.25, 0.5, 1.0, 2.0 };
  std::vector<std::uint64_t> passBudgets{ 4096ull * 4096ull, 1024ull * 1024ull, 512ull * 512ull,
    256ull * 256ull, 128ull * 128ull };
  std::vector<int> passResolutions{ 512, 256, 128, 64 };
  std::vector<double> passScales{ 1.0, 0.5, 0.25 };
};

Plan makePlan(bool quick)
{
  Plan p;
  if (!quick)
  {
    return p;
  }
  p.cloudA = cloudlayer::CloudType::CumulusHumilis;
  p.particlesA = 600;
  p.sizeA = 32;
  p.rasters = { 16, 64 };
  p.particleCounts = { 250, 600 };
  p.ownReferences = false;
  p.particlesB = 300;
  p.sizeB = 16;
  p.spp = 16;
  p.gammas = { 0.03, 0.09, 1.0 };
  p.sizeC = 32;
  p.dayStepS = 120.0;
  p.thresholds = { 0.5, 5.0 };
  p.evaluatedIntervals = 2;
  p.cheapRuns = 3;
  p.gpuRuns = 1;
  p.passClouds = 9;
  p.passParticles = 300;
  p.passFrames = 20;
  p.passWarmup = 10;
  p.passRepeats = 1;
  p.passTolerances = { 0.125, 1.0 }; // each list holds its default (check_accuracy_json)
  p.passBudgets = { 512ull * 512ull, 256ull * 256ull };
  p.passResolutions = { 512, 256 };
  p.passScales = { 0.5, 0.25 }; // 1 (the costliest: every pixel of the near splats) left out
  return p;
}

ordered_json cloudJson(cloudlayer::CloudType type, std::size_t particles)
{
  return { { "type", std::string(cloudlayer::cloudTypeName(type)) },
    { "seed", 1 },
    { "particles", particles } };
}

ordered_json cameraJson(const cloudlayer::PinholeCamera& c, const std::string& how)
{
  return { { "how", how },
    { "eye", { c.eye.x, c.eye.y, c.eye.z } },
    { "target", { c.target.x, c.target.y, c.target.z } },
    { "fov_deg", c.fovYDeg },
    { "size", c.width } };
}

ordered_json fixedSunJson(const glm::dvec3& toSun)
{
  return { { "elevation_deg", SUN_ELEVATION_DEG },
    { "azimuth_deg", SUN_AZIMUTH_DEG },
    { "direction", { toSun.x, toSun.y, toSun.z } } };
}

cloudlayer::Particles build(cloudlayer::CloudType type, std::size_t count)
{
  cloudlayer::CloudBuildOptions options;
  options.type = type;
  options.seed = 1;
  options.particleCount = count;
  return cloudlayer::buildCloud(options);
}

cloudlayer::PinholeCamera frame(const cloudlayer::Particles& p, int size)
{
  return cloudlayer::framingCamera(cloudlayer::fitBounds(p), FROM_SOUTH, FOV_DEG, size, size);
}

/// The eye pass and the CPU compositor: the same for every shading compared.
cloudlayer::LinearImage splat(const cloudlayer::Particles& p,
  const std::vector<glm::vec3>& incident,
  const glm::dvec3& toSun,
  const cloudlayer::PinholeCamera& camera,
  const cloudlayer::EyeScatteringSettings& eye = {})
{
  const auto colours = cloudlayer::computeEyeScattering(p, incident, toSun, camera.eye, eye);
  return cloudlayer::compositeSplats(p, colours, camera);
}

/// Collects rows and group descriptions, and marks the fronts.
class Study
{
public:
  explicit Study(const AccuracyOptions& options)
    : mOptions(options)
  {
  }

  void group(ordered_json description) { mSettings.push_back(std::move(description)); }

  ordered_json& row(const std::string& setting,
    ordered_json value,
    double ms,
    double relRmse,
    bool isDefault,
    const ordered_json& extra = ordered_json::object())
  {
    ordered_json r{ { "setting", setting },
      { "value", std::move(value) },
      { "ms", ms },
      { "rel_rmse", relRmse },
      { "pareto", false },
      { "default", isDefault } };
    for (const auto& [k, v] : extra.items())
    {
      r[k] = v;
    }
    mRows.push_back(r);
    if (mOptions.progress)
    {
      std::ostringstream line;
      line << setting << " " << mRows.back()["value"].dump() << ": " << std::fixed
           << std::setprecision(2) << ms << " ms, rel_rmse " << std::setprecision(4) << relRmse;
      mOptions.progress(line.str());
    }
    return mRows.back();
  }

  /// A row whose error is psnr_db (CONTRACTS.md §6, larger is better) instead of rel_rmse: the
  /// cloud pass groups, whose frames are 8-bit sRGB against the splat reference.
  ordered_json& rowPsnr(const std::string& setting,
    ordered_json value,
    double ms,
    double psnr,
    bool isDefault,
    const ordered_json& extra = ordered_json::object())
  {
    ordered_json r{ { "setting", setting },
      { "value", std::move(value) },
      { "ms", ms },
      { "psnr_db", psnr },
      { "pareto", false },
      { "default", isDefault } };
    for (const auto& [k, v] : extra.items())
    {
      r[k] = v;
    }
    mRows.push_back(r);
    if (mOptions.progress)
    {
      std::ostringstream line;
      line << setting << " " << mRows.back()["value"].dump() << ": " << std::fixed
           << std::setprecision(2) << ms << " ms, psnr " << std::setprecision(2) << psnr
           << " dB";
      mOptions.progress(line.str());
    }
    return mRows.back();
  }

  void progress(const std::string& line) const
  {
    if (mOptions.progress)
    {
      mOptions.progress(line);
    }
  }

  /// Marks `pareto` per setting (ParetoFront.h on (ms, error): accuracyRowError, rel_rmse or
  /// -psnr_db).
  void markFronts()
  {
    std::map<std::string, std::vector<std::size_t>> bySetting;
    for (std::size_t i = 0; i < mRows.size(); ++i)
    {
      bySetting[mRows[i]["setting"].get<std::string>()].push_back(i);
    }
    for (const auto& [setting, indices] : bySetting)
    {
      std::vector<cloudlayer::ParetoPoint> points;
      for (std::size_t i : indices)
      {
        points.push_back({ mRows[i]["ms"].get<double>(), accuracyRowError(mRows[i]) });
      }
      const std::vector<bool> front = cloudlayer::paretoFront(points);
      for (std::size_t k = 0; k < indices.size(); ++k)
      {
        mRows[indices[k]]["pareto"] = bool(front[k]);
      }
    }
  }

  ordered_json rows() const { return mRows; }
  ordered_json settings() const { return mSettings; }
  const AccuracyOptions& options() const { return mOptions; }

private:
  const AccuracyOptions& mOptions;
  ordered_json mRows = ordered_json::array();
  ordered_json mSettings = ordered_json::array();
};

// ---------------------------------------------------------------------------------------------
// Light raster, shading method, particles: against the reference renderer.

void forwardModelGroups(Study& study, const Plan& plan)
{
  const cloudlayer::Particles particles = build(plan.cloudA, plan.particlesA);
  const cloudlayer::PinholeCamera camera = frame(particles, plan.sizeA);
  const glm::dvec3 toSun = sunDirection(SUN_ELEVATION_DEG, SUN_AZIMUTH_DEG);
  const cloudlayer::ForwardScatteringSettings defaults;
  cloudlayer::ReferenceSettings referenceSettings; // the same phase and gamma as the defaults
  referenceSettings.phase = defaults.phase;
  referenceSettings.gammaSr = defaults.gammaSr;
  auto start = Clock::now();
  const cloudlayer::ReferenceVolume volume(particles, toSun, referenceSettings);
  const cloudlayer::LinearImage reference = volume.render(camera);
  const double referenceMs = msSince(start);
  study.progress("reference renderer, " + std::to_string(particles.size()) +
                 " particles: " + std::to_string(std::lround(referenceMs)) + " ms");
  const ordered_json cloud = cloudJson(plan.cloudA, particles.size());
  const ordered_json cam = cameraJson(camera, "framingCamera from the south (0, -1, 0.15)");
  const ordered_json sun = fixedSunJson(toSun);
  const ordered_json referenceJson{
    { "renderer", "reference (forward model ray marched, ReferenceRenderer.h)" },
    { "spacing_m", volume.spacingM() },
    { "ms", referenceMs }
  };

  // Light raster.
  study.group({ { "setting", "raster" },
    { "title", "Light-raster resolution (pixels a side)" },
    { "cloud", cloud },
    { "camera", cam },
    { "sun", sun },
    { "reference", referenceJson },
    { "ms_measures",
      "pass 1 on the CPU (computeForwardScattering): the median over " +
        std::to_string(plan.cheapRuns) +
        " or more interleaved runs (runs) of the calling thread's CPU time (the work itself, free "
        "of the shared machine's preemptions; wall_ms: the median wall time)" },
    { "error",
      "rel_rmse of the splatted cloud (eye pass + CPU compositor) against the reference; "
      "rel_rmse_vs_finest against the same splats with the finest raster measured (the raster's "
      "own error)" },
    { "default", defaults.rasterSize },
    { "default_of", "ForwardScatteringSettings::rasterSize" },
    { "default_why",
      "ForwardScattering.h: about 16 m pixels over a 1 km cumulus, a few pixels per particle "
      "footprint" } });
  {
    std::vector<cloudlayer::ForwardScatteringResult> shading(plan.rasters.size());
    std::vector<std::function<void()>> jobs;
    for (std::size_t i = 0; i < plan.rasters.size(); ++i)
    {
      jobs.push_back(
        [&, i]
        {
          cloudlayer::ForwardScatteringSettings settings;
          settings.rasterSize = plan.rasters[i];
          shading[i] = cloudlayer::computeForwardScattering(particles, toSun, settings);
        });
    }
    const std::vector<Timing> timings = interleavedMedians(jobs, plan.cheapRuns);
    std::vector<cloudlayer::LinearImage> images;
    for (const auto& sh : shading)
    {
      images.push_back(splat(particles, sh.incident, toSun, camera));
    }
    const std::size_t finest = std::size_t(
      std::max_element(plan.rasters.begin(), plan.rasters.end()) - plan.rasters.begin());
    for (std::size_t i = 0; i < plan.rasters.size(); ++i)
    {
      const double err = cloudlayer::relRmse(images[i].view(), reference.view());
      study.row("raster",
        plan.rasters[i],
        timings[i].ms,
        err,
        plan.rasters[i] == defaults.rasterSize,
        { { "runs", timings[i].runs },
          { "wall_ms", timings[i].wallMs },
          { "pixel_m", shading[i].pixelSizeM },
          { "rel_rmse_vs_finest", cloudlayer::relRmse(images[i].view(), images[finest].view()) } });
    }
  }

  // Shading method: the CPU path and the paper's GPU read-back in 8 bits and in float.
  cloudlayer::vtk::RenderContext* gl = study.options().gl;
  ordered_json methodGroup{ { "setting", "shading_method" },
    { "title", "Pass 1 on the CPU in float vs the GPU read-back (8-bit, float)" },
    { "cloud", cloud },
    { "camera", cam },
    { "sun", sun },
    { "reference", referenceJson },
    { "ms_measures",
      "pass 1 (CPU path, or computeForwardScatteringGpu with its set-up) at the default raster and "
      "gamma: "
      "the median wall time over " +
        std::to_string(gl ? plan.gpuRuns : plan.cheapRuns) +
        " or more interleaved runs (runs); wall time for all three, since the GPU path works on "
        "the GL's threads" },
    { "error",
      "rel_rmse of the splatted cloud (the same eye pass and CPU compositor for every method) "
      "against the reference" },
    { "default", "cpu_float" },
    { "default_of", "the scenes' shading (SceneClouds.h: computeForwardScattering)" },
    { "default_why",
      "GpuForwardScattering.h: the read-back stalls the pipeline once per particle; the CPU path "
      "runs "
      "the same recurrence in float without the stall" } };
  {
    std::vector<std::string> names{ "cpu_float" };
    std::vector<cloudlayer::vtk::LightRasterFormat> formats;
    if (gl)
    {
      methodGroup["renderer"] = gl->glInfo().renderer;
      formats = { cloudlayer::vtk::LightRasterFormat::Rgba8,
        cloudlayer::vtk::LightRasterFormat::Rgba32F };
      for (auto format : formats)
      {
        names.push_back(
          std::string("gl_readback_") + cloudlayer::vtk::lightRasterFormatName(format));
      }
    }
    std::vector<cloudlayer::ForwardScatteringResult> shading(names.size());
    std::vector<std::vector<double>> readbackUs(names.size());
    std::vector<std::function<void()>> jobs{ [&]
      { shading[0] = cloudlayer::computeForwardScattering(particles, toSun, defaults); } };
    for (std::size_t i = 1; i < names.size(); ++i)
    {
      jobs.push_back(
        [&, i]
        {
          gl->renderWindow()->MakeCurrent();
          cloudlayer::vtk::GpuForwardScatteringStats stats;
          shading[i] = cloudlayer::vtk::computeForwardScatteringGpu(
            gl->renderWindow(), particles, toSun, defaults, formats[i - 1], &stats);
          readbackUs[i].push_back(stats.readbackUsPerParticle());
        });
    }
    const std::vector<Timing> timings =
      interleavedMedians(jobs, gl ? plan.gpuRuns : plan.cheapRuns, TimeBase::Wall);
    for (std::size_t i = 0; i < names.size(); ++i)
    {
      const double err = cloudlayer::relRmse(
        splat(particles, shading[i].incident, toSun, camera).view(), reference.view());
      ordered_json extra{ { "runs", timings[i].runs } };
      if (i > 0)
      {
        extra["renderer"] = gl->glInfo().renderer;
        extra["readback_us_per_particle"] = cloudlayer::percentile(readbackUs[i], 50.0);
      }
      study.row("shading_method", names[i], timings[i].ms, err, i == 0, extra);
    }
  }
  if (!gl)
  {
    methodGroup["missing"] = { { { "value", "gl_readback_u8" },
                                 { "why", study.options().glMissing } },
      { { "value", "gl_readback_f32" }, { "why", study.options().glMissing } } };
  }
  study.group(methodGroup);

  // Particles per cloud: the same cloud description (type, seed) built with more or fewer
  // particles, against the reference renderer's image of its finest build.
  const std::size_t finest =
    *std::max_element(plan.particleCounts.begin(), plan.particleCounts.end());
  const cloudlayer::Particles finestCloud = build(plan.cloudA, finest);
  const cloudlayer::PinholeCamera cameraP = frame(finestCloud, plan.sizeA);
  start = Clock::now();
  const cloudlayer::ReferenceVolume finestVolume(finestCloud, toSun, referenceSettings);
  const cloudlayer::LinearImage finestReference = finestVolume.render(cameraP);
  const double finestMs = msSince(start);
  study.progress("reference renderer, " + std::to_string(finest) +
                 " particles: " + std::to_string(std::lround(finestMs)) + " ms");
  const std::size_t builderDefault = cloudlayer::defaultParticleCount(plan.cloudA);
  const std::size_t sceneDefault = cloudlayer::SceneCloudBudget{}.particlesPerCloud;
  study.group({ { "setting", "particles" },
    { "title", "Particles per cloud (one cloud description)" },
    { "cloud",
      { { "type", std::string(cloudlayer::cloudTypeName(plan.cloudA)) },
        { "seed", 1 },
        { "particles", plan.particleCounts } } },
    { "camera",
      cameraJson(cameraP, "framingCamera from the south (0, -1, 0.15) of the finest build") },
    { "sun", sun },
    { "reference",
      { { "renderer",
          "reference renderer of the finest build (" + std::to_string(finest) + " particles)" },
        { "spacing_m", finestVolume.spacingM() },
        { "ms", finestMs } } },
    { "ms_measures",
      "pass 1 and the eye pass on the CPU (what a re-shade and a frame's colours cost): the median "
      "over " +
        std::to_string(plan.cheapRuns) +
        " or more interleaved runs (runs) of the calling thread's CPU time (the work itself, free "
        "of the shared machine's preemptions; wall_ms: the median wall time); the GL splat fill "
        "each "
        "particle costs per frame is not in it (needs the cloud pass)" },
    { "error",
      "rel_rmse against the finest build's reference image; rel_rmse_own_reference against the "
      "reference image of the same particles" },
    { "default", sceneDefault },
    { "default_of",
      "scenes (SceneCloudBudget::particlesPerCloud); CloudBuilder's own default for " +
        std::string(cloudlayer::cloudTypeName(plan.cloudA)) + " is " +
        std::to_string(builderDefault) },
    { "default_why",
      "SceneClouds.h: 24 clouds of 600 particles keep a 1280x720 llvmpipe frame near a second "
      "outside "
      "clouds: a frame-time budget, set by the GL splat fill, which this study's ms does not "
      "hold" } });
  std::vector<cloudlayer::Particles> clouds;
  for (std::size_t count : plan.particleCounts)
  {
    clouds.push_back(count == finest ? finestCloud : build(plan.cloudA, count));
  }
  std::vector<std::vector<glm::vec3>> particleColours(clouds.size());
  std::vector<std::function<void()>> particleJobs;
  for (std::size_t i = 0; i < clouds.size(); ++i)
  {
    particleJobs.push_back(
      [&, i]
      {
        const auto shading = cloudlayer::computeForwardScattering(clouds[i], toSun, defaults);
        particleColours[i] =
          cloudlayer::computeEyeScattering(clouds[i], shading.incident, toSun, cameraP.eye);
      });
  }
  const std::vector<Timing> particleTimings = interleavedMedians(particleJobs, plan.cheapRuns);
  for (std::size_t i = 0; i < clouds.size(); ++i)
  {
    const std::size_t count = plan.particleCounts[i];
    const cloudlayer::Particles& p = clouds[i];
    const std::vector<glm::vec3>& colours = particleColours[i];
    const double ms = particleTimings[i].ms;
    const int runs = particleTimings[i].runs;
    const double wallMs = particleTimings[i].wallMs;
    const cloudlayer::LinearImage image = cloudlayer::compositeSplats(p, colours, cameraP);
    const double err = cloudlayer::relRmse(image.view(), finestReference.view());
    ordered_json extra{ { "runs", runs }, { "wall_ms", wallMs } };
    if (count == sceneDefault)
    {
      extra["default_of"] = "scenes (SceneCloudBudget::particlesPerCloud)";
    }
    if (count == builderDefault)
    {
      extra["default_of"] = "CloudBuilder (defaultParticleCount)";
    }
    if (plan.ownReferences || count == finest)
    {
      const cloudlayer::LinearImage own =
        count == finest ? finestReference
                        : cloudlayer::ReferenceVolume(p, toSun, referenceSettings).render(cameraP);
      extra["rel_rmse_own_reference"] = cloudlayer::relRmse(image.view(), own.view());
    }
    study.row("particles", count, ms, err, count == builderDefault || count == sceneDefault, extra);
  }
}

// ---------------------------------------------------------------------------------------------
// Gamma and the scattering model: against the Monte Carlo reference.

struct MonteCarloReference
{
  cloudlayer::LinearImage image;
  double ms = 0.0;
  double noiseRelRmse = 0.0; ///< relative RMS of the per-pixel standard errors
  double meanVariance = 0.0; ///< mean over channels of the squared standard error
  double meanSquare = 0.0;   ///< mean of image^2
};

/// rel_rmse against the Monte Carlo image, and the same with its noise taken out: E|x - mc|^2 =
/// |x - truth|^2 + E|mc - truth|^2, so mean((x - mc)^2) - mean(se^2) estimates the error against
/// the noiseless image (clamped at 0).
ordered_json againstMonteCarlo(const cloudlayer::LinearImage& image,
  const MonteCarloReference& mc,
  double& relRmse)
{
  relRmse = cloudlayer::relRmse(image.view(), mc.image.view());
  double mse = 0.0;
  for (std::size_t i = 0; i < image.rgb.size(); ++i)
  {
    const double d = double(image.rgb[i]) - double(mc.image.rgb[i]);
    mse += d * d;
  }
  mse /= double(std::max<std::size_t>(1, image.rgb.size()));
  const double signal = mc.meanSquare - mc.meanVariance;
  const double corrected =
    signal > 0.0 ? std::sqrt(std::max(0.0, mse - mc.meanVariance) / signal) : relRmse;
  return { { "rel_rmse_noise_corrected", corrected } };
}

void monteCarloGroups(Study& study, const Plan& plan)
{
  const cloudlayer::CloudType type = cloudlayer::CloudType::CumulusHumilis;
  const cloudlayer::Particles particles = build(type, plan.particlesB);
  const cloudlayer::PinholeCamera camera = frame(particles, plan.sizeB);
  const glm::dvec3 toSun = sunDirection(SUN_ELEVATION_DEG, SUN_AZIMUTH_DEG);
  const cloudlayer::ForwardScatteringSettings defaults;

  MonteCarloReference mc;
  {
    cloudlayer::MonteCarloSettings settings;
    settings.phase = defaults.phase;
    settings.samplesPerPixel = plan.spp;
    const auto start = Clock::now();
    const cloudlayer::MonteCarloImage result =
      cloudlayer::MonteCarloRenderer(particles, toSun, settings).render(camera);
    mc.ms = msSince(start);
    mc.image = result.image;
    double se2 = 0.0;
    double v2 = 0.0;
    for (std::size_t i = 0; i < mc.image.rgb.size(); ++i)
    {
      se2 += double(result.standardError.rgb[i]) * result.standardError.rgb[i];
      v2 += double(mc.image.rgb[i]) * mc.image.rgb[i];
    }
    const double n = double(std::max<std::size_t>(1, mc.image.rgb.size()));
    mc.noiseRelRmse = v2 > 0.0 ? std::sqrt(se2 / v2) : 0.0;
    mc.meanVariance = se2 / n;
    mc.meanSquare = v2 / n;
  }
  study.progress("Monte Carlo reference, " + std::to_string(plan.spp) + " spp, " +
                 std::to_string(plan.sizeB) + "^2 px: " + std::to_string(std::lround(mc.ms)) +
                 " ms, noise rel_rmse " + std::to_string(mc.noiseRelRmse));
  const ordered_json cloud = cloudJson(type, particles.size());
  const ordered_json cam = cameraJson(camera, "framingCamera from the south (0, -1, 0.15)");
  const ordered_json sun = fixedSunJson(toSun);
  const ordered_json mcJson{ { "renderer",
                               "Monte Carlo (full multiple scattering, MonteCarloRenderer.h)" },
    { "spp", plan.spp },
    { "size", plan.sizeB },
    { "ms", mc.ms },
    { "noise_rel_rmse", mc.noiseRelRmse },
    { "note",
      "kept small (a small image, few samples) to bound the run; rel_rmse includes the reference's "
      "own "
      "noise (noise_rel_rmse, added in quadrature), rel_rmse_noise_corrected takes it out" } };
  const std::string pipelineMs =
    "the whole image on the CPU (pass 1, eye pass, compositor): the median over " +
    std::to_string(plan.cheapRuns) +
    " or more interleaved runs (runs) of the calling thread's CPU time (the work itself, free of "
    "the shared machine's preemptions; wall_ms: the median wall time); the references (on all "
    "cores): "
    "the wall time of one run";

  // The scattering model.
  const cloudlayer::MultipleScatteringOctaves octaves;
  study.group({ { "setting", "scattering" },
    { "title", "Single scattering vs multiple forward scattering vs octaves vs Monte Carlo" },
    { "cloud", cloud },
    { "camera", cam },
    { "sun", sun },
    { "reference", mcJson },
    { "ms_measures", pipelineMs },
    { "error", "rel_rmse against the Monte Carlo image" },
    { "default", "forward_scattering_octaves" },
    { "default_of",
      "the scenes' eye pass (sceneEyeSettings: the default octaves " +
        cloudlayer::octavesName(octaves) +
        "); the library's EyeScatteringSettings default is forward_scattering (the two passes "
        "alone)" },
    { "default_why",
      "MultipleScatteringAmbient.h: the octaves were fitted against the Monte Carlo reference "
      "(cumulus_humilis, three views) under the bound that creates no light; the series fit is "
      "closer "
      "in dense clouds but creates light in thin ones" } });
  struct Model
  {
    std::string name;
    bool forward;
    std::optional<cloudlayer::MultipleScatteringOctaves> octaves;
  };
  const std::vector<Model> models{ { "single_scattering", false, std::nullopt },
    { "forward_scattering", true, std::nullopt },
    { "forward_scattering_octaves", true, octaves },
    { "forward_scattering_octaves_series", true, cloudlayer::seriesFitOctaves() } };
  std::vector<cloudlayer::LinearImage> modelImages(models.size());
  std::vector<std::function<void()>> modelJobs;
  for (std::size_t i = 0; i < models.size(); ++i)
  {
    modelJobs.push_back(
      [&, i]
      {
        cloudlayer::ForwardScatteringSettings settings;
        settings.forwardScattering = models[i].forward;
        cloudlayer::EyeScatteringSettings eye;
        eye.multipleScattering = models[i].octaves;
        const auto shading = cloudlayer::computeForwardScattering(particles, toSun, settings);
        modelImages[i] = splat(particles, shading.incident, toSun, camera, eye);
      });
  }
  const std::vector<Timing> modelTimings = interleavedMedians(modelJobs, plan.cheapRuns);
  for (std::size_t i = 0; i < models.size(); ++i)
  {
    const Model& m = models[i];
    double err = 0.0;
    ordered_json extra = againstMonteCarlo(modelImages[i], mc, err);
    extra["runs"] = modelTimings[i].runs;
    extra["wall_ms"] = modelTimings[i].wallMs;
    if (m.octaves)
    {
      extra["octaves"] = cloudlayer::octavesName(*m.octaves);
    }
    study.row(
      "scattering", m.name, modelTimings[i].ms, err, m.name == "forward_scattering_octaves", extra);
  }
  {
    cloudlayer::ReferenceSettings settings;
    const auto start = Clock::now();
    const cloudlayer::LinearImage image =
      cloudlayer::renderReference(particles, toSun, camera, settings);
    const double ms = msSince(start);
    double err = 0.0;
    ordered_json extra = againstMonteCarlo(image, mc, err);
    extra["runs"] = 1;
    study.row("scattering", "forward_model_ray_marched", ms, err, false, extra);
  }
  study.row("scattering",
    "montecarlo",
    mc.ms,
    0.0,
    false,
    { { "runs", 1 },
      { "spp", plan.spp },
      { "noise_rel_rmse", mc.noiseRelRmse },
      { "note", "the reference itself: rel_rmse 0 by definition" } });

  // Gamma: the forward cone's solid angle.
  study.group({ { "setting", "gamma_sr" },
    { "title", "Forward-cone solid angle gamma (sr)" },
    { "cloud", cloud },
    { "camera", cam },
    { "sun", sun },
    { "reference", mcJson },
    { "ms_measures",
      pipelineMs +
        "; gamma does not change the work (a particle's footprint does not depend on it), "
        "so the times differ only by noise" },
    { "error",
      "rel_rmse against the Monte Carlo image of the two passes alone (the paper's model, where "
      "gamma lives); "
      "rel_rmse_with_octaves with the scenes' octaves added" },
    { "default", defaults.gammaSr },
    { "default_of", "ForwardScatteringSettings::gammaSr" },
    { "default_why", "DESIGN.md §2: SkyWorks's 0.09 sr" } });
  std::vector<cloudlayer::LinearImage> gammaImages(plan.gammas.size());
  std::vector<std::vector<glm::vec3>> gammaIncident(plan.gammas.size());
  std::vector<std::function<void()>> gammaJobs;
  for (std::size_t i = 0; i < plan.gammas.size(); ++i)
  {
    gammaJobs.push_back(
      [&, i]
      {
        cloudlayer::ForwardScatteringSettings settings;
        settings.gammaSr = plan.gammas[i];
        gammaIncident[i] =
          cloudlayer::computeForwardScattering(particles, toSun, settings).incident;
        gammaImages[i] = splat(particles, gammaIncident[i], toSun, camera);
      });
  }
  const std::vector<Timing> gammaTimings = interleavedMedians(gammaJobs, plan.cheapRuns);
  for (std::size_t i = 0; i < plan.gammas.size(); ++i)
  {
    const double gamma = plan.gammas[i];
    double err = 0.0;
    ordered_json extra = againstMonteCarlo(gammaImages[i], mc, err);
    cloudlayer::EyeScatteringSettings eye;
    eye.multipleScattering = octaves;
    double withOctaves = 0.0;
    againstMonteCarlo(splat(particles, gammaIncident[i], toSun, camera, eye), mc, withOctaves);
    extra["rel_rmse_with_octaves"] = withOctaves;
    extra["f_gamma"] = defaults.phase.forwardConeFraction(gamma);
    extra["runs"] = gammaTimings[i].runs;
    extra["wall_ms"] = gammaTimings[i].wallMs;
    study.row("gamma_sr", gamma, gammaTimings[i].ms, err, gamma == defaults.gammaSr, extra);
  }
}

// ---------------------------------------------------------------------------------------------
// The re-shade threshold over a simulated day.

void reshadeGroup(Study& study, const Plan& plan)
{
  const cloudlayer::Particles particles = build(plan.cloudA, plan.particlesA);
  const cloudlayer::PinholeCamera camera = frame(particles, plan.sizeC);
  const cloudlayer::ForwardScatteringSettings defaults;
  // Zurich airport at the June solstice: a long day, the sun from 0 to 66 degrees.
  const cloudlayer::GeodeticObserver place{ 47.458, 8.548, 432.0 };
  std::vector<glm::dvec3> day; // the sun above the horizon, one direction a step
  std::vector<double> daySeconds;
  double noonElevation = -90.0;
  glm::dvec3 noon{ 0.0, 0.0, 1.0 };
  for (double t = 0.0; t < 86400.0; t += plan.dayStepS)
  {
    cloudlayer::UtcTime utc;
    utc.year = 2026;
    utc.month = 6;
    utc.day = 21;
    utc.hour = int(t / 3600.0);
    utc.minute = int((t - utc.hour * 3600.0) / 60.0);
    utc.second = t - utc.hour * 3600.0 - utc.minute * 60.0;
    const cloudlayer::SkyDirection sun = cloudlayer::sunAndMoonPosition(utc, place).sun;
    if (sun.elevationDeg > 0.0)
    {
      day.push_back(sun.enu); // east-north-up: the cloud frame's x, y, z
      daySeconds.push_back(t);
      if (sun.elevationDeg > noonElevation)
      {
        noonElevation = sun.elevationDeg;
        noon = sun.enu;
      }
    }
  }
  if (day.empty())
  {
    throw cloudlayer::RuntimeFailure("sim_demo accuracy: the simulated day has no daylight");
  }
  cloudlayer::ForwardScatteringResult noonShading;
  const Timing pass1 = interleavedMedians(
    { [&] { noonShading = cloudlayer::computeForwardScattering(particles, noon, defaults); } },
    plan.cheapRuns)[0];
  const double pass1Ms = pass1.ms;
  const int pass1Runs = pass1.runs;
  const double daylightH = double(day.size()) * plan.dayStepS / 3600.0;
  study.group({ { "setting", "reshade_threshold_deg" },
    { "title", "Sun-change threshold that triggers re-shading (degrees), over a simulated day" },
    { "cloud", cloudJson(plan.cloudA, particles.size()) },
    { "camera", cameraJson(camera, "framingCamera from the south (0, -1, 0.15)") },
    { "sun",
      { { "place", "Zurich airport, 47.458 N 8.548 E, 432 m" },
        { "date", "2026-06-21" },
        { "step_s", plan.dayStepS },
        { "daylight_h", daylightH },
        { "noon_elevation_deg", noonElevation },
        { "ephemeris",
          "sunAndMoonPosition (Ephemeris.h), geometric direction; the sun above the horizon" } } },
    { "reference",
      { { "renderer",
        "the same splats shaded exactly for the sun of the moment (pass 1 re-run)" } } },
    { "ms_measures",
      "re-shades over the day x pass 1 ms (" + std::to_string(pass1Ms) + " ms: the median over " +
        std::to_string(pass1Runs) +
        " runs at the noon sun of the calling thread's CPU time (the work itself, free of the "
        "shared machine's preemptions)): the shading work of a day; "
        "each re-shade is also one frame that carries a pass 1" },
    { "error",
      "max over " + std::to_string(plan.evaluatedIntervals) +
        " intervals between re-shades spread evenly through the day, each at its last step before "
        "the next "
        "re-shade (the stalest): rel_rmse of the cloud with pass 1 from the last re-shade's sun "
        "against pass 1 "
        "for the current sun (both with the eye pass for the current sun, as each frame draws "
        "them)" },
    { "default", cloudlayer::DEFAULT_RESHADE_THRESHOLD_DEG },
    { "default_of", "DEFAULT_RESHADE_THRESHOLD_DEG (ReshadeRule.h)" },
    { "default_why",
      "ReshadeRule.h: half a degree, the sun's own angular diameter (2 minutes of the sun's "
      "motion)" } });
  for (double threshold : plan.thresholds)
  {
    const std::vector<std::size_t> schedule = cloudlayer::reshadeSchedule(day, threshold);
    double maxAngle = 0.0;
    std::size_t k = 0;
    for (std::size_t i = 0; i < day.size(); ++i)
    {
      while (k + 1 < schedule.size() && schedule[k + 1] <= i)
      {
        ++k;
      }
      maxAngle = std::max(maxAngle, cloudlayer::angleBetweenDeg(day[schedule[k]], day[i]));
    }
    // The intervals evaluated: evenly spread over the schedule, first and last included.
    const std::size_t intervals = schedule.size();
    const std::size_t evaluate =
      std::min<std::size_t>(intervals, std::size_t(plan.evaluatedIntervals));
    double worst = 0.0;
    double worstAtH = 0.0;
    for (std::size_t e = 0; e < evaluate; ++e)
    {
      const std::size_t j =
        evaluate == 1 ? 0 : (e * (intervals - 1) + (evaluate - 1) / 2) / (evaluate - 1);
      const std::size_t shadedAt = schedule[j];
      const std::size_t now = j + 1 < intervals ? schedule[j + 1] - 1 : day.size() - 1;
      const auto stale = cloudlayer::computeForwardScattering(particles, day[shadedAt], defaults);
      const auto exact = cloudlayer::computeForwardScattering(particles, day[now], defaults);
      const double err =
        cloudlayer::relRmse(splat(particles, stale.incident, day[now], camera).view(),
          splat(particles, exact.incident, day[now], camera).view());
      if (err >= worst)
      {
        worst = err;
        worstAtH = daySeconds[now] / 3600.0;
      }
    }
    study.row("reshade_threshold_deg",
      threshold,
      double(schedule.size()) * pass1Ms,
      worst,
      threshold == cloudlayer::DEFAULT_RESHADE_THRESHOLD_DEG,
      { { "reshades", schedule.size() },
        { "pass1_ms", pass1Ms },
        { "max_stale_angle_deg", maxAngle },
        { "evaluated_intervals", evaluate },
        { "worst_at_utc_h", worstAtH },
        { "reshades_per_daylight_hour", double(schedule.size()) / daylightH } });
  }
}
// ---------------------------------------------------------------------------------------------
// The cloud pass (vtkCloudLayerPass): impostor tolerance, impostor resolution cap and the near
// clouds' offscreen scale, on a short flight over a small field, against every cloud as
// full-resolution splats on the same frames (psnr_db, CONTRACTS.md §6).

/// A small field of cumulus humilis on a jittered grid, 700 m apart, bases at 1200 m (as
/// cloud_layer_measure's), shaded once for the study's sun.
struct PassField
{
  std::vector<cloudlayer::Particles> particles;
  std::vector<std::vector<glm::vec3>> incident;
  std::vector<glm::dvec3> origin;
  int side = 1;
  double extentM = 0.0;
};

constexpr double PASS_SPACING_M = 700.0;
constexpr double PASS_BASE_M = 1200.0;
constexpr double PASS_SPEED_MPS = 80.0;
constexpr double PASS_STEP_S = 1.0 / 30.0;
constexpr double PASS_EXPOSURE = 8.0; // cloud_layer_measure's
constexpr double PASS_FOV_DEG = 60.0;
// The sky's mean radiance for the eye pass's ambient (sun irradiance 1): a clear sky's blue,
// of the order of sceneEyeSettings's at a 35-degree sun; with the default octaves the clouds
// look as the scenes' do (without them a sunlit side seen from the sun's side is near black).
const glm::vec3 PASS_AMBIENT{ 0.03f, 0.04f, 0.06f };
// The impostor tolerance group lifts the per-frame capture budget to this (64 maximal captures
// a frame: every cloud of the field), so that the tolerance alone decides what is captured; the
// budget has its own group.
constexpr std::uint64_t PASS_UNBOUNDED_BUDGET = 64ull * 512ull * 512ull;

cloudlayer::EyeScatteringSettings passEyeSettings()
{
  cloudlayer::EyeScatteringSettings eye;
  eye.multipleScattering = cloudlayer::MultipleScatteringOctaves{};
  eye.ambientRadiance = PASS_AMBIENT;
  return eye;
}

PassField makePassField(const Plan& plan, const glm::dvec3& toSun)
{
  PassField f;
  f.side = int(std::ceil(std::sqrt(double(plan.passClouds))));
  const cloudlayer::ForwardScatteringSettings shading;
  for (int k = 0; k < plan.passClouds; ++k)
  {
    cloudlayer::CloudBuildOptions o;
    o.type = cloudlayer::CloudType::CumulusHumilis;
    o.seed = std::uint64_t(k + 1);
    o.particleCount = plan.passParticles;
    f.particles.push_back(cloudlayer::buildCloud(o));
    f.incident.push_back(
      cloudlayer::computeForwardScattering(f.particles.back(), toSun, shading).incident);
    const double jx = std::fmod(k * 137.0, 300.0) - 150.0;
    const double jy = std::fmod(k * 251.0, 300.0) - 150.0;
    f.origin.push_back(
      { (k % f.side) * PASS_SPACING_M + jx, (k / f.side) * PASS_SPACING_M + jy, PASS_BASE_M });
  }
  f.extentM = (f.side - 1) * PASS_SPACING_M;
  return f;
}

/// One frame's camera of a flight (frame 0 at the start; 80 m/s, 1/30 s a frame).
struct PassPose
{
  glm::dvec3 eye{ 0.0 };
  glm::dvec3 target{ 0.0 };
  double nearM = 1.0;
};
using PassPath = std::function<PassPose(int)>;

struct PassRun
{
  std::vector<double> ms; ///< the measured frames' Render + glFinish (warm-up excluded)
  std::vector<double> cpuMs; ///< the same frames' process CPU time (all threads)
  std::vector<cloudlayer::vtk::RgbImage> images; ///< the compared frames, in order
  double capturesPerFrame = 0.0;
  double impostorsPerFrame = 0.0;
  double splatCloudsPerFrame = 0.0;
  std::uint64_t textureBytes = 0; ///< held after the last frame
  int maxImpostorResolution = 0;  ///< the largest impostor texture side after the last frame
};

/// Flies `path` with a fresh pass of `settings`: `warmup` frames at the first camera (shaders,
/// llvmpipe's JIT, the first captures), then `frames` frames, reading back every
/// `compareEvery`th. `comparedOnly` renders only the compared frames (the stateless splat
/// reference, CONTRACTS.md §6's `reference_every`).
PassRun flyPass(cloudlayer::vtk::RenderContext& gl,
  const PassField& field,
  const glm::dvec3& toSun,
  const cloudlayer::CloudPassSettings& settings,
  const PassPath& path,
  const Plan& plan,
  bool comparedOnly)
{
  vtkRenderWindow* window = gl.renderWindow();
  vtkNew<vtkRenderer> renderer;
  renderer->SetBackground(0.25, 0.4, 0.65);
  window->AddRenderer(renderer);
  vtkNew<vtkCloudLayerPass> pass;
  pass->InstallInto(renderer);
  pass->SetSettings(settings);
  pass->SetExposure(PASS_EXPOSURE);
  pass->SetFrameSeconds(PASS_STEP_S);
  const cloudlayer::PhaseFunction phase = cloudlayer::ForwardScatteringSettings{}.phase;
  for (std::size_t i = 0; i < field.particles.size(); ++i)
  {
    const int index =
      pass->AddCloud(field.particles[i], field.incident[i], phase, toSun, field.origin[i]);
    pass->SetCloudEyeSettings(index, passEyeSettings());
  }
  PassRun run;
  double captures = 0.0;
  double impostors = 0.0;
  double splats = 0.0;
  const int warmup = comparedOnly ? 3 : plan.passWarmup;
  for (int f = -warmup; f < plan.passFrames; ++f)
  {
    const bool compared = f >= 0 && f % plan.passCompareEvery == 0;
    if (comparedOnly && f >= 0 && !compared)
    {
      continue;
    }
    const PassPose pose = path(std::max(f, 0));
    vtkCamera* camera = renderer->GetActiveCamera();
    camera->SetPosition(pose.eye.x, pose.eye.y, pose.eye.z);
    camera->SetFocalPoint(pose.target.x, pose.target.y, pose.target.z);
    camera->SetViewUp(0.0, 0.0, 1.0);
    camera->SetViewAngle(PASS_FOV_DEG);
    camera->SetClippingRange(pose.nearM, field.extentM + 10000.0);
    const double cpu0 = processCpuMs();
    const auto start = Clock::now();
    window->Render();
    gl.finish();
    const double ms = msSince(start);
    const double cpu = processCpuMs() - cpu0;
    if (f < 0)
    {
      continue;
    }
    run.ms.push_back(ms);
    run.cpuMs.push_back(cpu);
    const cloudlayer::CloudPassCounters k = pass->GetCounters();
    captures += double(k.impostors_regenerated);
    impostors += double(k.impostors_drawn);
    splats += double(k.splat_clouds);
    run.textureBytes = k.texture_bytes;
    if (compared)
    {
      run.images.push_back(cloudlayer::vtk::readFrame(window));
    }
  }
  const double n = double(std::max<std::size_t>(1, run.ms.size()));
  run.capturesPerFrame = captures / n;
  run.impostorsPerFrame = impostors / n;
  run.splatCloudsPerFrame = splats / n;
  for (int i = 0; i < pass->GetNumberOfClouds(); ++i)
  {
    run.maxImpostorResolution =
      std::max(run.maxImpostorResolution, pass->GetCloudImpostorResolution(i));
  }
  window->RemoveRenderer(renderer);
  return run;
}

double mean(const std::vector<double>& v)
{
  return v.empty() ? 0.0 : std::accumulate(v.begin(), v.end(), 0.0) / double(v.size());
}

void cloudPassGroups(Study& study, const Plan& plan)
{
  const cloudlayer::CloudPassSettings defaults;
  struct Group
  {
    std::string setting;
    std::string title;
    bool inside;
    ordered_json defaultValue;
    std::string defaultOf;
    std::string defaultWhy;
  };
  const std::vector<Group> groups{
    { "impostor_tolerance_deg",
      "Impostor angular error tolerance (degrees)",
      false,
      defaults.impostorToleranceDeg,
      "CloudPassSettings::impostorToleranceDeg (DEFAULT_PASS_IMPOSTOR_TOLERANCE_DEG)",
      "CloudPassSettings.h: SkyWorks' 0.125 degrees, about 1.4 px of parallax at 1280x720 and "
      "60 degrees, where the standard flyby meets its targets; at this study's 480x270 the "
      "impostors' own PSNR floor hides the staleness, so this front takes the largest tolerance "
      "(2 degrees: 22 px of parallax at 1280x720)" },
    { "regeneration_pixel_budget",
      "Impostor captures a frame by pixel cost (texels, resolution^2)",
      false,
      defaults.regenerationPixelBudget,
      "CloudPassSettings::regenerationPixelBudget",
      "CloudPassSettings.h: 256^2 texels a frame (one capture at the 256 cap), with a budget "
      "of its own for first captures; chosen on the standard flyby at 1280x720, where captures "
      "need up to 256 texels: here, at 480x270, a smaller budget is as good" },
    { "impostor_max_resolution",
      "Impostor texture resolution cap (texels a side)",
      false,
      defaults.maxImpostorResolution,
      "CloudPassSettings::maxImpostorResolution",
      "CloudPassSettings.h: 256 texels, one maximal capture a frame within the default pixel "
      "budget; chosen on the standard flyby (1280x720), where single 512-texel captures of near "
      "clouds made the frame-time spikes (p99/p50 2.75 -> 2.01 at 512 -> 256); at this study's "
      "480x270 the clouds need fewer texels, so a lower cap is as good here" },
    { "near_offscreen_scale",
      "Offscreen resolution scale of the near (fly-through) clouds' splats",
      true,
      defaults.nearOffscreenScale,
      "CloudPassSettings::nearOffscreenScale",
      "CloudPassSettings.h: measured inside a cloud of a 100-cloud field at 1280x720 (0.25 9.3x "
      "faster than full-resolution splats at 52.6 dB, 0.5 4.6x at 52.8 dB)" },
  };
  cloudlayer::vtk::RenderContext* gl = study.options().gl;
  const glm::dvec3 toSun = sunDirection(SUN_ELEVATION_DEG, SUN_AZIMUTH_DEG);
  const PassField field = makePassField(plan, toSun);
  std::size_t particles = 0;
  for (const auto& p : field.particles)
  {
    particles += p.size();
  }
  int width = ACCURACY_FRAME_WIDTH; // what a context would have had (the report without one)
  int height = ACCURACY_FRAME_HEIGHT;
  if (gl)
  {
    const int* size = gl->renderWindow()->GetSize();
    width = size[0];
    height = size[1];
  }
  // Outside: 700 m south of the field's first row (400 m or more from its clouds' bounds, beyond
  // the fly-through switch distance), 300 m above the bases, looking north over it while flying
  // east (the impostors' view angle changes fastest across the line of sight). Near enough that
  // the first row's impostors need 256 to 512 texels at 270 px (requiredImpostorResolution).
  const double x0 = 0.3 * field.extentM;
  const PassPath outside = [&](int f)
  {
    const double x = x0 + f * PASS_SPEED_MPS * PASS_STEP_S;
    return PassPose{ { x, -700.0, PASS_BASE_M + 300.0 },
      { x, 0.5 * field.extentM, PASS_BASE_M + 100.0 },
      50.0 };
  };
  // Inside: through the middle cloud, at its bounds' centre, from 80 m west of it flying east.
  const std::size_t middleIndex =
    std::size_t((field.side / 2) * field.side + field.side / 2) % field.particles.size();
  const cloudlayer::OrientedBox middleBounds = cloudlayer::fitBounds(field.particles[middleIndex]);
  const glm::dvec3 middleCentre = field.origin[middleIndex] + middleBounds.centre;
  const PassPath through = [&](int f)
  {
    const glm::dvec3 eye =
      middleCentre + glm::dvec3(-80.0 + f * PASS_SPEED_MPS * PASS_STEP_S, 0.0, 0.0);
    return PassPose{ eye, eye + glm::dvec3(1000.0, 200.0, 0.0), 1.0 };
  };
  int insideFrames = 0;
  for (int f = 0; f < plan.passFrames; ++f)
  {
    insideFrames +=
      middleBounds.contains(through(f).eye - field.origin[middleIndex]) ? 1 : 0;
  }
  const ordered_json cloud{ { "type", "cumulus_humilis" },
    { "clouds", plan.passClouds },
    { "particles_per_cloud", plan.passParticles },
    { "particles", particles },
    { "seeds", "1 to " + std::to_string(plan.passClouds) },
    { "layout",
      "a jittered grid " + std::to_string(field.side) + " a side, 700 m apart (+-150 m), bases "
      "at 1200 m (cloud_layer_measure's field)" } };
  const std::string flight = std::to_string(plan.passFrames) + " frames at 1/30 s, 80 m/s, after " +
                             std::to_string(plan.passWarmup) +
                             " warm-up frames at the first camera (not timed)";
  const ordered_json outsideCamera{ { "how",
                                      "outside the clouds: 700 m south of the field, 300 m above "
                                      "the bases, looking north over it, flying east; " +
                                        flight },
    { "fov_deg", PASS_FOV_DEG },
    { "size", std::to_string(width) + "x" + std::to_string(height) },
    { "width", width },
    { "height", height } };
  const ordered_json insideCamera{ { "how",
                                     "through the middle cloud: from 80 m west of its bounds' "
                                     "centre flying east at that height, looking east-north-east "
                                     "(inside its bounds in " +
                                       std::to_string(insideFrames) + " of " +
                                       std::to_string(plan.passFrames) + " frames); " + flight },
    { "fov_deg", PASS_FOV_DEG },
    { "size", std::to_string(width) + "x" + std::to_string(height) },
    { "width", width },
    { "height", height },
    { "inside_frames", insideFrames } };
  const std::string msMeasures =
    "mean frame time of the measured frames: Render + glFinish, wall time (llvmpipe's threads), "
    "the median over the value's flights (flight_ms: each a fresh pass, its warm-up excluded, "
    "the values flown in shuffled rounds); p50_ms and p99_ms of its first flight's frames; "
    "process_cpu_ms "
    "the mean CPU time of the whole process a frame (llvmpipe's threads included: the work, free "
    "of the shared machine's preemptions, which the wall time of one flight is not); "
    "captures_per_frame the impostor captures (the work the tolerance and cap change, bounded by "
    "the pixel budget); reference_ms the splat reference's mean frame time on its frames";
  for (const Group& g : groups)
  {
    ordered_json description{ { "setting", g.setting },
      { "title", g.title },
      { "cloud", cloud },
      { "camera", g.inside ? insideCamera : outsideCamera },
      { "sun", fixedSunJson(toSun) },
      { "eye_pass",
        "the default octaves (MultipleScatteringOctaves{}) and an ambient sky radiance (0.03, "
        "0.04, 0.06); exposure 8, a plain sky-blue background" },
      { "reference",
        { { "renderer",
            "vtkCloudLayerPass mode splats: every cloud as full-resolution splats, the same "
            "frames" },
          { "reference_every", plan.passCompareEvery } } },
      { "ms_measures", msMeasures },
      { "error_key", "psnr_db" },
      { "error",
        "psnr_db (CONTRACTS.md §6): 8-bit sRGB frames of mode auto with this value against the "
        "reference's frames of the same cameras, the mean over every " +
          std::to_string(plan.passCompareEvery) +
          "th measured frame (compared_frames); psnr_min_db the worst; larger is better (the "
          "Pareto front uses -psnr_db)" },
      { "default", g.defaultValue },
      { "default_of", g.defaultOf },
      { "budget_lifted", g.setting == "impostor_tolerance_deg" },
      { "other_settings",
        g.setting == "impostor_tolerance_deg"
          ? "the defaults, but regeneration_pixel_budget lifted to " +
              std::to_string(PASS_UNBOUNDED_BUDGET) +
              " (64 maximal captures a frame, every cloud) so that the tolerance alone decides "
              "the captures"
          : std::string("the defaults (CloudPassSettings{})") },
      { "default_why", g.defaultWhy } };
    if (!gl)
    {
      description["missing"] = { { { "value", "every value" },
        { "why", study.options().glMissing } } };
    }
    else
    {
      description["renderer"] = gl->glInfo().renderer;
    }
    study.group(description);
  }
  if (!gl)
  {
    return;
  }

  // One group: every value's flight once with its frames read back, then `passRepeats - 1`
  // more rounds of timing only, each round in a shuffled order, so that a change in the shared
  // machine's load hits every value alike; a row's ms is the median of its flights' mean frame
  // times. The error is against the splat reference; psnr_vs_finest_db is against the group's
  // first (most accurate) value, the error the setting itself adds.
  struct Value
  {
    ordered_json value;
    cloudlayer::CloudPassSettings settings;
    bool isDefault = false;
  };
  auto runGroup = [&](const std::string& setting,
                    const std::vector<Value>& values,
                    const PassRun& reference,
                    const PassPath& path)
  {
    std::vector<PassRun> first;
    std::vector<std::vector<double>> flightMs(values.size());
    for (const Value& v : values)
    {
      first.push_back(flyPass(*gl, field, toSun, v.settings, path, plan, false));
      flightMs[first.size() - 1].push_back(mean(first.back().ms));
    }
    std::vector<std::size_t> order(values.size());
    std::iota(order.begin(), order.end(), std::size_t(0));
    cloudlayer::Random rng = cloudlayer::Random::stream(2, 0);
    for (int round = 1; round < plan.passRepeats; ++round)
    {
      for (std::size_t k = order.size(); k > 1; --k)
      {
        std::swap(order[k - 1], order[std::min(k - 1, std::size_t(rng.uniform() * double(k)))]);
      }
      for (const std::size_t i : order)
      {
        PassRun timed = flyPass(*gl, field, toSun, values[i].settings, path, plan, false);
        flightMs[i].push_back(mean(timed.ms));
      }
    }
    auto meanPsnr = [](const PassRun& run, const PassRun& against, double& worst)
    {
      double sum = 0.0;
      worst = cloudlayer::PSNR_CAP_DB;
      const std::size_t n = std::min(run.images.size(), against.images.size());
      for (std::size_t i = 0; i < n; ++i)
      {
        const double p = cloudlayer::psnrDb(run.images[i].view(), against.images[i].view());
        sum += p;
        worst = std::min(worst, p);
      }
      return n > 0 ? sum / double(n) : 0.0;
    };
    const double refMs = mean(reference.ms);
    for (std::size_t i = 0; i < values.size(); ++i)
    {
      const PassRun& run = first[i];
      double worst = 0.0;
      const double psnr = meanPsnr(run, reference, worst);
      double worstFinest = 0.0;
      const double finest = meanPsnr(run, first.front(), worstFinest);
      const double ms = cloudlayer::percentile(flightMs[i], 50.0);
      study.rowPsnr(setting,
        values[i].value,
        ms,
        psnr,
        values[i].isDefault,
        { { "p50_ms", cloudlayer::percentile(run.ms, 50.0) },
          { "p99_ms", cloudlayer::percentile(run.ms, 99.0) },
          { "flights", flightMs[i].size() },
          { "flight_ms", flightMs[i] },
          { "process_cpu_ms", mean(run.cpuMs) },
          { "psnr_min_db", worst },
          { "psnr_vs_finest_db", finest },
          { "frames", run.ms.size() },
          { "compared_frames", std::min(run.images.size(), reference.images.size()) },
          { "reference_ms", refMs },
          { "speedup_vs_splats", ms > 0.0 ? refMs / ms : 0.0 },
          { "captures_per_frame", run.capturesPerFrame },
          { "impostors_per_frame", run.impostorsPerFrame },
          { "splat_clouds_per_frame", run.splatCloudsPerFrame },
          { "texture_bytes", run.textureBytes },
          { "largest_impostor_texels", run.maxImpostorResolution } });
    }
  };
  cloudlayer::CloudPassSettings splats;
  splats.mode = cloudlayer::CloudPassMode::Splats;
  study.progress("cloud pass: " + std::to_string(plan.passClouds) + " clouds x " +
                 std::to_string(plan.passParticles) + " particles, " + std::to_string(width) +
                 "x" + std::to_string(height) + ", " + std::to_string(plan.passFrames) +
                 " frames a flight, " + std::to_string(plan.passRepeats) + " flights a value");
  const PassRun outsideReference = flyPass(*gl, field, toSun, splats, outside, plan, true);
  std::vector<Value> values;
  for (double tolerance : plan.passTolerances)
  {
    Value v{ tolerance, {}, tolerance == defaults.impostorToleranceDeg };
    v.settings.impostorToleranceDeg = tolerance;
    v.settings.regenerationPixelBudget = PASS_UNBOUNDED_BUDGET;
    values.push_back(v);
  }
  runGroup("impostor_tolerance_deg", values, outsideReference, outside);
  values.clear();
  for (std::uint64_t budget : plan.passBudgets)
  {
    Value v{ budget, {}, budget == defaults.regenerationPixelBudget };
    v.settings.regenerationPixelBudget = budget;
    values.push_back(v);
  }
  runGroup("regeneration_pixel_budget", values, outsideReference, outside);
  values.clear();
  for (int cap : plan.passResolutions)
  {
    Value v{ cap, {}, cap == defaults.maxImpostorResolution };
    v.settings.maxImpostorResolution = cap;
    v.settings.minImpostorResolution = std::min(v.settings.minImpostorResolution, cap);
    values.push_back(v);
  }
  runGroup("impostor_max_resolution", values, outsideReference, outside);
  values.clear();
  const PassRun insideReference = flyPass(*gl, field, toSun, splats, through, plan, true);
  for (double scale : plan.passScales)
  {
    Value v{ scale, {}, scale == defaults.nearOffscreenScale };
    v.settings.nearOffscreenScale = scale;
    values.push_back(v);
  }
  runGroup("near_offscreen_scale", values, insideReference, through);
}

} // namespace

ordered_json runAccuracyStudy(const AccuracyOptions& options)
{
  const auto start = Clock::now();
  double loadStart[1] = { -1.0 };
  getloadavg(loadStart, 1);
  const Plan plan = makePlan(options.quick);
  Study study(options);
  forwardModelGroups(study, plan);
  monteCarloGroups(study, plan);
  reshadeGroup(study, plan);
  cloudPassGroups(study, plan);
  study.markFronts();

  ordered_json out;
  out["command"] = "accuracy";
  out["quick"] = options.quick;
  if (options.gl)
  {
    const auto& info = options.gl->glInfo();
    out["gl"] = { { "renderer", info.renderer },
      { "version", info.version },
      { "backend", std::string(cloudlayer::backendName(options.gl->backend())) },
      { "platform", info.platform } };
  }
  else
  {
    out["gl"] = nullptr;
    out["gl_missing"] = options.glMissing;
  }
  out["settings"] = study.settings();
  out["rows"] = study.rows();
  // Every setting of the list is measured now (the cloud pass groups need a GL context:
  // without one their groups say so in "missing").
  out["not_measured"] = ordered_json::array();
  out["seconds"] = std::chrono::duration<double>(Clock::now() - start).count();
  double loadEnd[1] = { -1.0 };
  getloadavg(loadEnd, 1);
  out["load_average"] = { loadStart[0], loadEnd[0] };
  out["cpus"] = std::thread::hardware_concurrency();
  return out;
}

double accuracyRowError(const ordered_json& row)
{
  if (row.contains("psnr_db"))
  {
    return -row["psnr_db"].get<double>();
  }
  return row["rel_rmse"].get<double>();
}

} // namespace sim_demo
