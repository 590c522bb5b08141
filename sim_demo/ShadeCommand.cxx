// `sim_demo shade (--type TYPE --seed N | --particles FILE) [view options] [--out DIR]`
// (CONTRACTS.md §9): build or load one cloud, shade it, and compare renderings. What exists so
// far: the reference (the forward model ray marched through the continuous density field),
// splats with CPU shading, splats with single scattering only, and splats shaded by the paper's
// GPU read-back into an 8-bit and a float light raster (all composited on the CPU, so that the
// panels differ only in their shading), and the Monte Carlo reference (full multiple scattering,
// MonteCarloRenderer.h) when its estimated cost fits (runMonteCarlo below); every rendering is
// compared with every reference. shade.json lists what did not run under "missing" with the
// reason (the GL shadings when no GL context starts) instead of inventing it.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>
#include <string>

#include <glm/geometric.hpp>
#include <nlohmann/json.hpp>

#include "cloudlayer/CloudBuilder.h"
#include "cloudlayer/Errors.h"
#include "cloudlayer/EyeScattering.h"
#include "cloudlayer/ForwardScattering.h"
#include "cloudlayer/FrameStatistics.h"
#include "cloudlayer/ImageMetrics.h"
#include "cloudlayer/MonteCarloRenderer.h"
#include "cloudlayer/MultipleScatteringAmbient.h"
#include "cloudlayer/ParticleFile.h"
#include "cloudlayer/PfmFile.h"
#include "cloudlayer/ReferenceRenderer.h"
#include "cloudlayer/SplatImage.h"
#include "cloudlayer/Suggest.h"
#include "cloudlayer/vtk/GpuForwardScattering.h"
#include "cloudlayer/vtk/ImageIO.h"
#include "cloudlayer/vtk/RenderContext.h"

#include "Commands.h"
#include "FrameIO.h"

namespace sim_demo
{

namespace fs = std::filesystem;
using nlohmann::ordered_json;

namespace
{
glm::dvec3 toVec(const std::array<double, 3>& a)
{
  return { a[0], a[1], a[2] };
}

double msSince(std::chrono::steady_clock::time_point start)
{
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

// sRGB encoding of linear values already scaled by the exposure.
std::uint8_t srgb8(float linear)
{
  const float v = std::clamp(linear, 0.0f, 1.0f);
  const float e = v <= 0.0031308f ? 12.92f * v : 1.055f * std::pow(v, 1.0f / 2.4f) - 0.055f;
  return static_cast<std::uint8_t>(std::lround(e * 255.0f));
}

cloudlayer::Particles loadOrBuild(const ParsedArgs& parsed, ordered_json& cloudJson)
{
  const bool fromFile = parsed.has("--particles");
  const bool fromType = parsed.has("--type") || parsed.has("--seed");
  if (fromFile == fromType)
  {
    throw cloudlayer::InputError(
      "sim_demo shade: expected either --type TYPE --seed N or --particles FILE");
  }
  if (fromFile)
  {
    const std::string path = *parsed.value("--particles");
    cloudJson = { { "file", path } };
    return cloudlayer::loadParticleFile(path);
  }
  const std::string typeName = parsed.value("--type").value_or("");
  const auto type = cloudlayer::parseCloudType(typeName);
  if (!type)
  {
    std::vector<std::string> names{ "cumulus" };
    for (cloudlayer::CloudType t : cloudlayer::ALL_CLOUD_TYPES)
    {
      names.emplace_back(cloudlayer::cloudTypeName(t));
    }
    std::string message = "sim_demo shade: --type: expected one of";
    for (const std::string& n : names)
    {
      message += " " + n;
    }
    message += ", found '" + typeName + "'";
    if (auto near = cloudlayer::suggestNearest(typeName, names))
    {
      message += " (did you mean '" + *near + "'?)";
    }
    throw cloudlayer::InputError(message);
  }
  cloudlayer::CloudBuildOptions options;
  options.type = *type;
  options.seed = std::uint64_t(parsed.intValue("--seed", 1, 0, 2147483647));
  cloudJson = { { "type", std::string(cloudlayer::cloudTypeName(*type)) }, { "seed", options.seed } };
  return cloudlayer::buildCloud(options);
}

// The GL context of the GPU read-back shadings (splats_gl_u8, splats_gl_f32), opened before any
// other work: OSMesa re-executes the process. When no backend starts, `why` says so and the
// command goes on without them.
struct GlShading
{
  std::unique_ptr<cloudlayer::vtk::RenderContext> context;
  std::string why;
};

GlShading openGlShading(const ParsedArgs& parsed)
{
  GlShading gl;
  const cloudlayer::BackendChoice backend = chooseBackend(parsed, false);
  try
  {
    cloudlayer::vtk::RenderContextOptions options;
    options.width = 64; // the shading renders into its own framebuffer of the raster's size
    options.height = 64;
    gl.context = cloudlayer::vtk::RenderContext::open(backend, options);
  }
  catch (const cloudlayer::RuntimeFailure& e)
  {
    std::string reason = e.what();
    if (reason.rfind("error: ", 0) == 0)
    {
      reason.erase(0, 7);
    }
    gl.why = "no GL context: " + reason;
  }
  return gl;
}

struct GlSplats
{
  cloudlayer::LinearImage image;
  double shadingMs = 0.0;
  double totalMs = 0.0;
  double readbackUsPerParticle = 0.0;
};

// One line per GL shading rendering (or why there is none).
void printGlShadingSummary(const ordered_json& json, const std::string& why)
{
  if (!why.empty())
  {
    std::cout << "sim_demo shade: GL read-back shadings skipped (" << why << ")\n";
  }
  for (const auto& row : json["renderings"])
  {
    if (row.contains("shading_method"))
    {
      std::cout << "sim_demo shade: " << row["name"].get<std::string>() << " "
                << row["ms"].get<double>() << " ms (shading " << row["shading_ms"].get<double>()
                << " ms, " << row["readback_us_per_particle"].get<double>()
                << " us a read-back), rel_rmse " << row["rel_rmse"].get<double>() << "\n";
    }
  }
}

// splats_gl_u8 / splats_gl_f32: pass 1 by the paper's read-back on the GPU, then the same eye
// pass and CPU compositor as splats_cpu, so that the panels differ only in their shading.
GlSplats renderGlSplats(cloudlayer::vtk::RenderContext& context,
  cloudlayer::vtk::LightRasterFormat format, const cloudlayer::Particles& particles,
  const glm::dvec3& toSun, const cloudlayer::PhaseFunction& phase,
  const cloudlayer::PinholeCamera& camera)
{
  GlSplats r;
  const auto start = std::chrono::steady_clock::now();
  cloudlayer::ForwardScatteringSettings settings;
  settings.phase = phase;
  cloudlayer::vtk::GpuForwardScatteringStats stats;
  const auto pass1 = cloudlayer::vtk::computeForwardScatteringGpu(
    context.renderWindow(), particles, toSun, settings, format, &stats);
  r.shadingMs = msSince(start);
  r.readbackUsPerParticle = stats.readbackUsPerParticle();
  cloudlayer::EyeScatteringSettings eyeSettings;
  eyeSettings.phase = phase;
  const auto colours =
    cloudlayer::computeEyeScattering(particles, pass1.incident, toSun, camera.eye, eyeSettings);
  r.image = cloudlayer::compositeSplats(particles, colours, camera);
  r.totalMs = msSince(start);
  return r;
}

// The Monte Carlo reference: whether it runs, with how many samples per pixel, and why not.
// Cost model, measured with this renderer on the shared 2-core development machine (sun at 35
// degrees, framing view): a path costs about MC_PATH_S plus MC_PARTICLE_S per particle (3
// particles, 32x32 px: 2.4 us per path; cumulus humilis, 2500 particles, 64x64 px: 63 us), so
// seconds ~ pixels * spp * (MC_PATH_S + MC_PARTICLE_S * particles). Without --spp the largest
// power of two up to MC_DEFAULT_MAX_SPP that fits MC_BUDGET_S runs, if at least MC_MIN_SPP
// does; --spp N runs N (0: skip) whatever the estimate.
constexpr double MC_PATH_S = 2.5e-6;
constexpr double MC_PARTICLE_S = 2.5e-8;
constexpr double MC_BUDGET_S = 60.0;
constexpr int MC_DEFAULT_MAX_SPP = 256;
constexpr int MC_MIN_SPP = 32; // fewer leave a reference noisier than the errors it measures

struct MonteCarloPlan
{
  int spp = 0; ///< 0: skipped
  double estimateS = 0.0;
  std::string why; ///< when skipped
};

MonteCarloPlan planMonteCarlo(std::size_t particles, int size, int sppOption)
{
  MonteCarloPlan plan;
  const double unit = double(size) * double(size) * (MC_PATH_S + MC_PARTICLE_S * double(particles));
  if (sppOption >= 0)
  {
    plan.spp = sppOption;
    plan.estimateS = unit * plan.spp;
    if (plan.spp == 0)
    {
      plan.why = "Monte Carlo reference: skipped (--spp 0)";
    }
    return plan;
  }
  int spp = MC_DEFAULT_MAX_SPP;
  while (spp >= MC_MIN_SPP && unit * spp > MC_BUDGET_S)
  {
    spp /= 2;
  }
  if (spp < MC_MIN_SPP)
  {
    std::ostringstream why;
    why << "Monte Carlo reference: skipped, estimated " << std::lround(unit * MC_MIN_SPP)
        << " s at " << MC_MIN_SPP << " spp (" << particles << " particles x " << size << "^2 px) "
        << "exceeds the " << MC_BUDGET_S << " s budget; pass --spp N to run it anyway, or a "
        << "smaller --size";
    plan.why = why.str();
    plan.estimateS = unit * MC_MIN_SPP;
    return plan;
  }
  plan.spp = spp;
  plan.estimateS = unit * spp;
  return plan;
}

// Renders the Monte Carlo reference per `plan` into `image`; its time in `ms`.
void runMonteCarlo(const cloudlayer::Particles& particles, const glm::dvec3& toSun,
  const cloudlayer::PinholeCamera& camera, const cloudlayer::PhaseFunction& phase,
  const MonteCarloPlan& plan, cloudlayer::LinearImage& image, double& ms, ordered_json& info)
{
  const auto start = std::chrono::steady_clock::now();
  cloudlayer::MonteCarloSettings settings;
  settings.phase = phase;
  settings.samplesPerPixel = plan.spp;
  const cloudlayer::MonteCarloImage result =
    cloudlayer::MonteCarloRenderer(particles, toSun, settings).render(camera);
  ms = msSince(start);
  image = result.image;
  // The noise left: relative RMS of the per-pixel standard errors.
  double se2 = 0.0;
  double v2 = 0.0;
  for (std::size_t i = 0; i < image.rgb.size(); ++i)
  {
    se2 += double(result.standardError.rgb[i]) * result.standardError.rgb[i];
    v2 += double(image.rgb[i]) * image.rgb[i];
  }
  info = { { "spp", plan.spp }, { "estimated_s", plan.estimateS },
    { "noise_rel_rmse", v2 > 0.0 ? std::sqrt(se2 / v2) : 0.0 }, { "paths", result.paths },
    { "collisions_per_path", double(result.collisions) / double(std::max<std::uint64_t>(1, result.paths)) } };
}

// rel_rmse and max_abs on the linear images; PSNR on the 8-bit sRGB panels (one exposure).
ordered_json metricsAgainst(const cloudlayer::LinearImage& image, const cloudlayer::vtk::RgbImage& shown,
  const cloudlayer::LinearImage& reference, const cloudlayer::vtk::RgbImage& referenceShown)
{
  double maxAbs = 0.0;
  for (std::size_t k = 0; k < reference.rgb.size(); ++k)
  {
    maxAbs = std::max(maxAbs, double(std::abs(image.rgb[k] - reference.rgb[k])));
  }
  return { { "rel_rmse", cloudlayer::relRmse(image.view(), reference.view()) },
    { "psnr_db", cloudlayer::psnrDb(shown.view(), referenceShown.view()) }, { "max_abs", maxAbs } };
}
} // namespace

int shadeCommand(const Args& args)
{
  const CommandSpec spec{ "shade",
    "sim_demo shade (--type TYPE --seed N | --particles FILE) [view options] [--out DIR]",
    "Build or load one cloud, shade it for a sun direction, and write the renderings side by\n"
    "side (shade.png), as linear-radiance PFM images (sun irradiance 1) and a table (shade.json).\n"
    "Now: the ray-marched reference (reference.pfm), splats with CPU shading (splats_cpu.pfm),\n"
    "with single scattering only (single_scattering.pfm), with the paper's GPU read-back shading\n"
    "in 8 bits and in float (splats_gl_u8.pfm, splats_gl_f32.pfm; needs a GL context, --backend),\n"
    "and the Monte Carlo reference (montecarlo.pfm, when its estimated cost fits or --spp is\n"
    "given), each compared with each reference; with --multiple-scattering also splats_cpu plus\n"
    "higher scattering orders (splats_cpu_ms.pfm).",
    { { "--type", "TYPE", "cloud type (CONTRACTS.md §3)" },
      { "--seed", "N", "builder seed, 0..2147483647 (default 1)" },
      { "--particles", "FILE", "particle file (docs/particle-format.md) or CSV x,y,z,radius,tau,albedo" },
      { "--eye", "X,Y,Z", "camera position (m, cloud frame, z up; default frames the cloud from the south)" },
      { "--target", "X,Y,Z", "point looked at (default the cloud's centre)" },
      { "--up", "X,Y,Z", "up vector (default 0,0,1)" },
      { "--fov", "DEG", "vertical field of view, (0, 179] (default 40)" },
      { "--size", "N", "square image size in pixels, 16..4096 (default 512)" },
      { "--sun-dir", "X,Y,Z", "direction to the sun (default from --sun-elev/--sun-az)" },
      { "--sun-elev", "DEG", "sun elevation, [-90, 90] (default 35)" },
      { "--sun-az", "DEG", "sun azimuth from north, clockwise, [0, 360] (default 135)" },
      { "--phase", "NAME", "rayleigh|isotropic|hg:G|cs:G|twolobe[:G1:G2:W] (default twolobe)" },
      { "--multiple-scattering", "SPEC", "also render splats_cpu_ms: splats_cpu plus higher scattering orders, octaves[:A:B:C:N] (EyeScattering.h)" },
      { "--spp", "N", "Monte Carlo samples per pixel, 0..1000000 (default: what fits about a minute; 0 skips it)" },
      { "--out", "DIR", "output folder (default out/shade)" }, backendOption() },
    0, "" };
  const ParsedArgs parsed = parseCommandLine(spec, args);
  if (parsed.has("--help"))
  {
    std::cout << helpText(spec);
    return 0;
  }
  ordered_json cloudJson;
  const cloudlayer::Particles particles = loadOrBuild(parsed, cloudJson);
  cloudJson["particles"] = particles.size();
  if (particles.empty())
  {
    throw cloudlayer::InputError("sim_demo shade: the cloud has no particles");
  }

  glm::dvec3 toSun;
  if (const auto dir = parsed.vectorValue("--sun-dir"))
  {
    if (parsed.has("--sun-elev") || parsed.has("--sun-az"))
    {
      throw cloudlayer::InputError("sim_demo shade: expected --sun-dir or --sun-elev/--sun-az, not both");
    }
    toSun = toVec(*dir);
    if (!(glm::length(toSun) > 0.0))
    {
      throw cloudlayer::InputError("sim_demo shade: --sun-dir: expected a non-zero vector");
    }
    toSun = glm::normalize(toSun);
  }
  else
  {
    const double elev = parsed.numberValue("--sun-elev", -90.0, 90.0, false).value_or(35.0) * M_PI / 180.0;
    const double az = parsed.numberValue("--sun-az", 0.0, 360.0, false).value_or(135.0) * M_PI / 180.0;
    toSun = { std::sin(az) * std::cos(elev), std::cos(az) * std::cos(elev), std::sin(elev) };
  }
  const cloudlayer::PhaseFunction phase =
    cloudlayer::PhaseFunction::parse(parsed.value("--phase").value_or("twolobe"));
  const int size = parsed.intValue("--size", 512, 16, 4096);
  const double fov = parsed.numberValue("--fov", 1e-3, 179.0, false).value_or(40.0);
  const std::optional<cloudlayer::MultipleScatteringOctaves> octaves = parsed.has("--multiple-scattering")
    ? std::optional(cloudlayer::parseOctaves(*parsed.value("--multiple-scattering")))
    : std::nullopt;
  const int sppOption = parsed.has("--spp") ? parsed.intValue("--spp", 0, 0, 1000000) : -1;

  const cloudlayer::OrientedBox bounds = cloudlayer::fitBounds(particles);
  cloudlayer::PinholeCamera camera =
    cloudlayer::framingCamera(bounds, { 0.0, -1.0, 0.15 }, fov, size, size);
  if (const auto eye = parsed.vectorValue("--eye"))
  {
    camera.eye = toVec(*eye);
  }
  if (const auto target = parsed.vectorValue("--target"))
  {
    camera.target = toVec(*target);
  }
  if (const auto up = parsed.vectorValue("--up"))
  {
    camera.up = toVec(*up);
  }
  const fs::path out = parsed.value("--out").value_or("out/shade");
  GlShading gl = openGlShading(parsed);
  makeDirectories(out);

  struct Rendering
  {
    std::string name;
    bool forward;
    cloudlayer::LinearImage image;
    double shadingMs = 0.0;
    double totalMs = 0.0;
    std::optional<cloudlayer::vtk::LightRasterFormat> gpu = std::nullopt; ///< GL read-back shading
    double readbackUsPerParticle = 0.0;
  };
  std::vector<Rendering> renderings{ { "reference", true, {}, 0, 0 },
    { "splats_cpu", true, {}, 0, 0 }, { "single_scattering", false, {}, 0, 0 } };
  if (octaves)
  {
    renderings.push_back({ "splats_cpu_ms", true, {}, 0, 0 });
  }
  ordered_json glMissing = ordered_json::array();
  for (auto format : { cloudlayer::vtk::LightRasterFormat::Rgba8, cloudlayer::vtk::LightRasterFormat::Rgba32F })
  {
    const std::string name = std::string("splats_gl_") + cloudlayer::vtk::lightRasterFormatName(format);
    if (gl.context)
    {
      renderings.push_back({ name, true, {}, 0, 0, format });
    }
    else
    {
      glMissing.push_back({ { "name", name }, { "why", gl.why } });
    }
  }
  {
    const auto start = std::chrono::steady_clock::now();
    cloudlayer::ReferenceSettings settings;
    settings.phase = phase;
    renderings[0].image = cloudlayer::renderReference(particles, toSun, camera, settings);
    renderings[0].totalMs = msSince(start);
    cloudlayer::writePfm(renderings[0].image, out / "reference.pfm");
  }
  for (Rendering& r : renderings)
  {
    if (r.name == "reference")
    {
      continue;
    }
    if (r.gpu)
    {
      GlSplats g = renderGlSplats(*gl.context, *r.gpu, particles, toSun, phase, camera);
      r.image = std::move(g.image);
      r.shadingMs = g.shadingMs;
      r.totalMs = g.totalMs;
      r.readbackUsPerParticle = g.readbackUsPerParticle;
      cloudlayer::writePfm(r.image, out / (r.name + ".pfm"));
      continue;
    }
    const auto start = std::chrono::steady_clock::now();
    cloudlayer::ForwardScatteringSettings settings;
    settings.phase = phase;
    settings.forwardScattering = r.forward;
    const auto pass1 = cloudlayer::computeForwardScattering(particles, toSun, settings);
    r.shadingMs = msSince(start);
    cloudlayer::EyeScatteringSettings eyeSettings;
    eyeSettings.phase = phase;
    eyeSettings.sunlight = settings.sunlight;
    if (r.name == "splats_cpu_ms")
    {
      eyeSettings.multipleScattering = octaves;
    }
    const auto colours =
      cloudlayer::computeEyeScattering(particles, pass1.incident, toSun, camera.eye, eyeSettings);
    r.image = cloudlayer::compositeSplats(particles, colours, camera);
    r.totalMs = msSince(start);
    cloudlayer::writePfm(r.image, out / (r.name + ".pfm"));
  }
  const MonteCarloPlan mcPlan = planMonteCarlo(particles.size(), size, sppOption);
  ordered_json mcInfo = { { "spp", mcPlan.spp }, { "estimated_s", mcPlan.estimateS } };
  if (mcPlan.spp > 0)
  {
    Rendering mc{ "montecarlo", true, {}, 0, 0 };
    runMonteCarlo(particles, toSun, camera, phase, mcPlan, mc.image, mc.totalMs, mcInfo);
    cloudlayer::writePfm(mc.image, out / "montecarlo.pfm");
    renderings.push_back(std::move(mc));
  }

  // One exposure for all panels: the 99.5th percentile of the reference's lit pixels.
  std::vector<double> lit;
  for (std::size_t i = 0; i + 2 < renderings[0].image.rgb.size(); i += 3)
  {
    const float* p = &renderings[0].image.rgb[i];
    const double luminance = 0.2126 * p[0] + 0.7152 * p[1] + 0.0722 * p[2];
    if (luminance > 0.0)
    {
      lit.push_back(luminance);
    }
  }
  const double white = lit.empty() ? 1.0 : std::max(1e-12, cloudlayer::percentile(lit, 99.5));
  const float exposure = float(0.9 / white);
  cloudlayer::vtk::RgbImage panel;
  panel.width = size * int(renderings.size());
  panel.height = size;
  panel.rgb.assign(std::size_t(panel.width) * std::size_t(size) * 3, 0);
  std::vector<cloudlayer::vtk::RgbImage> shown(renderings.size());
  for (std::size_t r = 0; r < renderings.size(); ++r)
  {
    shown[r].width = size;
    shown[r].height = size;
    shown[r].rgb.resize(std::size_t(size) * std::size_t(size) * 3);
    for (int y = 0; y < size; ++y)
    {
      for (int x = 0; x < size; ++x)
      {
        for (int c = 0; c < 3; ++c)
        {
          const float v =
            renderings[r].image.rgb[(std::size_t(y) * std::size_t(size) + std::size_t(x)) * 3 + std::size_t(c)];
          const std::uint8_t v8 = srgb8(v * exposure);
          panel.rgb[(std::size_t(y) * std::size_t(panel.width) + r * std::size_t(size) + std::size_t(x)) * 3 +
            std::size_t(c)] = v8;
          shown[r].rgb[(std::size_t(y) * std::size_t(size) + std::size_t(x)) * 3 + std::size_t(c)] = v8;
        }
      }
    }
  }
  cloudlayer::vtk::writePng(panel, out / "shade.png");

  ordered_json json;
  json["cloud"] = cloudJson;
  json["sun_dir"] = { toSun.x, toSun.y, toSun.z };
  json["phase"] = phase.name();
  json["camera"] = { { "eye", { camera.eye.x, camera.eye.y, camera.eye.z } },
    { "target", { camera.target.x, camera.target.y, camera.target.z } },
    { "up", { camera.up.x, camera.up.y, camera.up.z } }, { "fov_deg", camera.fovYDeg },
    { "size", size } };
  json["png"] = "shade.png";
  json["png_panels"] = ordered_json::array();
  for (const Rendering& r : renderings)
  {
    json["png_panels"].push_back(r.name);
  }
  json["exposure"] = exposure;
  json["montecarlo"] = mcInfo;
  json["multiple_scattering"] = octaves ? ordered_json(cloudlayer::octavesName(*octaves)) : ordered_json(nullptr);
  json["renderings"] = ordered_json::array();
  // The references: the forward model ray marched, and full multiple scattering when it ran.
  // Top-level rel_rmse/psnr_db/max_abs are against "reference"; "against" holds every reference.
  std::vector<std::size_t> references;
  for (std::size_t i = 0; i < renderings.size(); ++i)
  {
    if (renderings[i].name == "reference" || renderings[i].name == "montecarlo")
    {
      references.push_back(i);
    }
  }
  for (std::size_t i = 0; i < renderings.size(); ++i)
  {
    const Rendering& r = renderings[i];
    const char* compositing =
      r.name == "reference" ? "ray_march" : (r.name == "montecarlo" ? "path_trace" : "cpu");
    const bool isReference = r.name == "reference" || r.name == "montecarlo";
    ordered_json row{ { "name", r.name }, { "file", r.name + ".pfm" }, { "compositing", compositing },
      { "ms", r.totalMs }, { "shading_ms", isReference ? ordered_json(nullptr) : ordered_json(r.shadingMs) } };
    if (r.gpu)
    {
      row["shading_method"] =
        "gl_readback_" + std::string(cloudlayer::vtk::lightRasterFormatName(*r.gpu));
      row["readback_us_per_particle"] = r.readbackUsPerParticle;
    }
    ordered_json against = ordered_json::object();
    for (std::size_t ref : references)
    {
      if (ref != i)
      {
        against[renderings[ref].name] =
          metricsAgainst(r.image, shown[i], renderings[ref].image, shown[ref]);
      }
    }
    if (r.name != "reference")
    {
      for (const char* key : { "rel_rmse", "psnr_db", "max_abs" })
      {
        row[key] = against["reference"][key];
      }
    }
    row["against"] = against;
    json["renderings"].push_back(row);
  }
  json["references"] = ordered_json::array();
  for (std::size_t ref : references)
  {
    json["references"].push_back(renderings[ref].name);
  }
  json["missing"] = ordered_json::array();
  if (mcPlan.spp == 0)
  {
    json["missing"].push_back({ { "name", "montecarlo" }, { "why", mcPlan.why } });
  }
  for (const auto& m : glMissing)
  {
    json["missing"].push_back(m);
  }
  if (gl.context)
  {
    const auto& info = gl.context->glInfo();
    json["gl"] = { { "renderer", info.renderer }, { "version", info.version },
      { "backend", std::string(cloudlayer::backendName(gl.context->backend())) },
      { "platform", info.platform } };
  }
  writeText((out / "shade.json").string(), json.dump(2) + "\n");
  std::cout << "sim_demo shade: " << particles.size() << " particles; reference "
            << renderings[0].totalMs << " ms; splats_cpu " << renderings[1].totalMs
            << " ms (shading " << renderings[1].shadingMs << " ms), rel_rmse "
            << json["renderings"][1]["rel_rmse"].get<double>() << "; single_scattering rel_rmse "
            << json["renderings"][2]["rel_rmse"].get<double>();
  if (mcPlan.spp > 0)
  {
    const ordered_json& mcRow = json["renderings"][renderings.size() - 1];
    std::cout << "; montecarlo " << mcPlan.spp << " spp " << mcRow["ms"].get<double>()
              << " ms, splats_cpu rel_rmse against it "
              << json["renderings"][1]["against"]["montecarlo"]["rel_rmse"].get<double>();
  }
  else
  {
    std::cout << "; " << mcPlan.why;
  }
  if (octaves && mcPlan.spp > 0)
  {
    std::cout << "; splats_cpu_ms " << json["renderings"][3]["ms"].get<double>()
              << " ms, rel_rmse against montecarlo "
              << json["renderings"][3]["against"]["montecarlo"]["rel_rmse"].get<double>();
  }
  std::cout << " -> " << (out / "shade.png").string() << "\n";
  printGlShadingSummary(json, gl.why);
  return 0;
}

} // namespace sim_demo
