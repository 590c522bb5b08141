#include "StandardFlybyScene.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include <glm/geometric.hpp>
#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkLight.h>
#include <vtkNew.h>
#include <vtkPlaneSource.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderWindow.h>

#include "cloudlayer/BenchFields.h"
#include "cloudlayer/CloudField.h"
#include "cloudlayer/RenderCamera.h"
#include "cloudlayer/SkyModel.h"
#include "cloudlayer/StandardFlyby.h"
#include "cloudlayer/ToneMapping.h"
#include "cloudlayer/vtk/vtkCloudLayerPass.h"
#include "cloudlayer/vtk/vtkCloudSplatPass.h"

namespace sim_demo
{

namespace
{
using Clock = std::chrono::steady_clock;

// The benchmark's sun: 40 degrees up in the south-east (azimuth 135, clockwise from north), a
// mid-morning sun at the field's latitude; no moon.
const glm::dvec3 SUN_DIR = glm::normalize(glm::dvec3(std::sin(135.0 * M_PI / 180.0) * std::cos(40.0 * M_PI / 180.0),
  std::cos(135.0 * M_PI / 180.0) * std::cos(40.0 * M_PI / 180.0), std::sin(40.0 * M_PI / 180.0)));
// Grassy ground (albedo 0.1-0.2 for grass and fields), as the flown scenes.
const glm::dvec3 GROUND_ALBEDO{ 0.10, 0.14, 0.07 };

double secondsSince(Clock::time_point start)
{
  return std::chrono::duration<double>(Clock::now() - start).count();
}

glm::dvec3 clamp01(const glm::dvec3& c)
{
  return glm::clamp(c, glm::dvec3(0.0), glm::dvec3(1.0));
}

// The clouds of `layer` (all of its region at time 0), built at `particlesPerCloud`, lit and
// shaded in the render frame (local ENU of BENCH_FIELD_ORIGIN), and their bounds.
std::shared_ptr<FlybyField> shadeField(const std::string& name, const cloudlayer::CloudFieldLayer& layer,
  std::size_t particlesPerCloud)
{
  using namespace cloudlayer;
  auto field = std::make_shared<FlybyField>();
  field->name = name;
  const CloudField cloudField(layer);
  std::vector<SceneCloud> chosen;
  for (FieldCloud& cloud : cloudField.cloudsInRegion(0.0))
  {
    chosen.push_back(SceneCloud{ 0, std::move(cloud), 0.0 });
  }
  const FloatingOrigin origin(BENCH_FIELD_ORIGIN, MAX_RECENTRE_DISTANCE_M);
  SceneCloudBudget budget;
  budget.maxClouds = chosen.size();
  budget.particlesPerCloud = particlesPerCloud;
  budget.drawRadiusM = 2.0e6; // not used by shadeSceneClouds; a valid value
  const SceneSun sun{ SUN_DIR, -SUN_DIR, 0.0 };
  const auto start = Clock::now();
  field->clouds = shadeSceneClouds(chosen, origin, sun, budget);
  field->shadingMs = 1000.0 * secondsSince(start);
  for (const ShadedCloud& cloud : field->clouds)
  {
    field->bounds.push_back(fitBounds(cloud.particles));
    field->particles += static_cast<long long>(cloud.particles.size());
  }
  return field;
}

// Light, exposure, sky colours and far plane for the flight (render frame = local ENU).
void finishField(FlybyField& field)
{
  using namespace cloudlayer;
  const FlightPath path(field.flight);
  const FlightPose start = path.sample(path.startTimeS());
  field.cameraLight = lightForCloud(SUN_DIR, -SUN_DIR, 0.0, start.position.heightM);
  const CloudLight& light = field.cameraLight;
  field.exposure = autoExposure(light.direct, light.directionToLight.z, light.sky.fromAbove);

  // Sky gradient (as FlownScene): SkyModel's radiance at the zenith and just above the horizon
  // in the flight's initial azimuth, under the same exposure, plus the night-sky floor.
  glm::dvec3 horizontal(start.forwardEnu.x, start.forwardEnu.y, 0.0);
  horizontal = glm::length(horizontal) > 1e-6 ? glm::normalize(horizontal) : glm::dvec3(0.0, 1.0, 0.0);
  const glm::dvec3 horizonDir = glm::normalize(horizontal + glm::dvec3(0.0, 0.0, 0.035));
  const SkyModel& sky = SkyModel::earth();
  const double altitude = start.position.heightM;
  const glm::dvec3 floor(NIGHT_SKY_RADIANCE);
  field.skyZenith = clamp01((sky.skyRadiance({ 0.0, 0.0, 1.0 }, SUN_DIR, altitude) + floor) * field.exposure);
  field.skyHorizon = clamp01((sky.skyRadiance(horizonDir, SUN_DIR, altitude) + floor) * field.exposure);

  // The far plane: past the farthest cloud from any point of the flight, and the ground's edge.
  const GeoFrame local(BENCH_FIELD_ORIGIN);
  const glm::dvec3 a = local.ecefToEnu(path.sample(path.startTimeS()).positionEcefM);
  double farthest = 0.0;
  field.groundHalfM = 0.0;
  for (const OrientedBox& box : field.bounds)
  {
    farthest = std::max(farthest, glm::length(box.centre - a) + box.boundingRadiusM());
    field.groundHalfM = std::max(field.groundHalfM, std::max(std::abs(box.centre.x), std::abs(box.centre.y)));
  }
  field.groundHalfM += 10000.0;
  field.farM = 1.05 * std::max(farthest + path.totalLengthM(),
                        std::sqrt(2.0) * field.groundHalfM + glm::length(a));
}

// A Lambertian surface lit by `light` (as FlownScene): ambient from the sky above, diffuse from
// the direct beam.
void lightSurface(vtkProperty* property, const glm::dvec3& albedo, const cloudlayer::CloudLight& light,
  double exposure)
{
  const glm::dvec3 ambient = clamp01(albedo * light.sky.fromAbove / M_PI * exposure);
  const glm::dvec3 diffuse = clamp01(albedo * light.direct / M_PI * exposure);
  property->SetAmbient(1.0);
  property->SetAmbientColor(ambient.x, ambient.y, ambient.z);
  property->SetDiffuse(1.0);
  property->SetDiffuseColor(diffuse.x, diffuse.y, diffuse.z);
  property->SetSpecular(0.0);
}
} // namespace

std::shared_ptr<const FlybyField> makeStandardFlybyField(double halfSideM)
{
  const auto start = Clock::now();
  std::shared_ptr<FlybyField> field = shadeField(
    halfSideM == cloudlayer::STANDARD_FLYBY_HALF_SIDE_M ? "standard flyby" : "standard flyby (smaller square)",
    cloudlayer::standardFlybyLayer(cloudlayer::BENCH_FIELD_ORIGIN, halfSideM),
    cloudlayer::STANDARD_FLYBY_PARTICLES_PER_CLOUD);
  field->flight = cloudlayer::planStandardFlyby(field->bounds, cloudlayer::BENCH_FIELD_ORIGIN).waypoints;
  finishField(*field);
  field->buildSeconds = secondsSince(start);
  return field;
}

std::shared_ptr<const FlybyField> makeFarField(double durationS)
{
  const auto start = Clock::now();
  std::shared_ptr<FlybyField> field = shadeField(
    "far field", cloudlayer::farFieldLayer(), cloudlayer::FAR_FIELD_PARTICLES_PER_CLOUD);
  field->flight = cloudlayer::farFieldFlight(durationS);
  finishField(*field);
  field->buildSeconds = secondsSince(start);
  return field;
}

StandardFlybyScene::StandardFlybyScene(vtkRenderWindow* window,
  std::shared_ptr<const FlybyField> field, FlybyRenderer renderer, double frameSeconds,
  const cloudlayer::CloudPassSettings& passSettings)
  : mField(std::move(field))
  , mRendererKind(renderer)
  , mPath(mField->flight)
  , mOrigin(cloudlayer::BENCH_FIELD_ORIGIN, cloudlayer::MAX_RECENTRE_DISTANCE_M)
{
  const cloudlayer::CloudLight& light = mField->cameraLight;
  mRenderer = vtkSmartPointer<vtkRenderer>::New();
  mRenderer->AutomaticLightCreationOff();
  vtkNew<vtkLight> sun;
  sun->SetLightTypeToSceneLight();
  sun->SetPositional(false);
  sun->SetPosition(light.directionToLight.x, light.directionToLight.y, light.directionToLight.z);
  sun->SetFocalPoint(0.0, 0.0, 0.0);
  sun->SetIntensity(1.0);
  mRenderer->AddLight(sun);
  mRenderer->SetAmbient(1.0, 1.0, 1.0);
  mRenderer->GradientBackgroundOn();
  mRenderer->SetBackground(mField->skyHorizon.x, mField->skyHorizon.y, mField->skyHorizon.z);
  mRenderer->SetBackground2(mField->skyZenith.x, mField->skyZenith.y, mField->skyZenith.z);
  window->AddRenderer(mRenderer);

  // Ground: flat at 0 m MSL (z = 0 of the render frame, to the curvature), past the field.
  const double h = mField->groundHalfM;
  vtkNew<vtkPlaneSource> plane;
  plane->SetOrigin(-h, -h, 0.0);
  plane->SetPoint1(h, -h, 0.0);
  plane->SetPoint2(-h, h, 0.0);
  vtkNew<vtkPolyDataMapper> planeMapper;
  planeMapper->SetInputConnection(plane->GetOutputPort());
  vtkNew<vtkActor> ground;
  ground->SetMapper(planeMapper);
  lightSurface(ground->GetProperty(), GROUND_ALBEDO, light, mField->exposure);
  mRenderer->AddActor(ground);

  switch (mRendererKind)
  {
    case FlybyRenderer::Splats:
      mSplats = vtkSmartPointer<vtkCloudSplatPass>::New();
      mSplats->SetExposure(mField->exposure);
      for (const cloudlayer::ShadedCloud& cloud : mField->clouds)
      {
        const int index = mSplats->AddCloud(cloud.particles, cloud.incident, cloud.eye.phase,
          cloud.light.directionToLight, glm::dvec3(0.0));
        mSplats->SetCloudEyeSettings(index, cloud.eye);
      }
      mSplats->InstallInto(mRenderer);
      break;
    case FlybyRenderer::Layer:
      mLayer = vtkSmartPointer<vtkCloudLayerPass>::New();
      mLayer->SetExposure(mField->exposure);
      mLayer->SetFrameSeconds(frameSeconds);
      mLayer->SetSettings(passSettings);
      for (const cloudlayer::ShadedCloud& cloud : mField->clouds)
      {
        const int index = mLayer->AddCloud(cloud.particles, cloud.incident, cloud.eye.phase,
          cloud.light.directionToLight, glm::dvec3(0.0));
        mLayer->SetCloudEyeSettings(index, cloud.eye);
      }
      mLayer->InstallInto(mRenderer);
      break;
  }
  update(0.0);
}

StandardFlybyScene::~StandardFlybyScene() = default;

glm::dvec3 StandardFlybyScene::cameraPosition(double simTimeS) const
{
  return glm::dvec3(cloudlayer::renderCameraPose(mPath.sample(simTimeS), mOrigin).positionM);
}

void StandardFlybyScene::update(double simTimeS)
{
  const cloudlayer::RenderCameraPose pose = cloudlayer::renderCameraPose(mPath.sample(simTimeS), mOrigin);
  vtkCamera* camera = mRenderer->GetActiveCamera();
  const glm::dvec3 p(pose.positionM);
  const glm::dvec3 focus = p + glm::dvec3(pose.forward) * 100.0;
  camera->SetPosition(p.x, p.y, p.z);
  camera->SetFocalPoint(focus.x, focus.y, focus.z);
  camera->SetViewUp(pose.up.x, pose.up.y, pose.up.z);
  camera->SetViewAngle(60.0);
  camera->SetClippingRange(1.0, mField->farM);
  if (mSplats)
  {
    mSortsBeforeFrame = mSplats->GetSorts();
  }
}

cloudlayer::FlightSegment StandardFlybyScene::segmentAt(double simTimeS) const
{
  // The path's position in the local frame, in double (the same frame as the bounds).
  const cloudlayer::GeoFrame local(cloudlayer::BENCH_FIELD_ORIGIN);
  return cloudlayer::flightSegmentAt(mField->bounds, local.ecefToEnu(mPath.sample(simTimeS).positionEcefM));
}

nlohmann::ordered_json StandardFlybyScene::counters() const
{
  nlohmann::ordered_json c = nlohmann::ordered_json::object();
  if (mSplats)
  {
    // vtkCloudSplatPass draws every cloud as splats; it has no impostors, splits or re-shades.
    c["impostors_drawn"] = 0;
    c["splat_clouds"] = mSplats->GetNumberOfClouds();
    c["split_clouds"] = 0;
    c["impostors_regenerated"] = 0;
    c["particles_splatted"] = mSplats->GetParticlesSplatted();
    c["texture_bytes"] = 0;
    c["sorts"] = mSplats->GetSorts() - mSortsBeforeFrame;
    c["reshades"] = 0;
    c["cloud_pass_ms"] = mSplats->GetCloudPassMs();
    c["shading_ms"] = 0.0;
  }
  if (mLayer)
  {
    for (const auto& [name, value] : mLayer->GetCounters().fields())
    {
      c[std::string(name)] = value;
    }
  }
  return c;
}

nlohmann::ordered_json StandardFlybyScene::describe() const
{
  nlohmann::ordered_json settings = nullptr;
  if (mLayer)
  {
    const cloudlayer::CloudPassSettings s = mLayer->GetSettings();
    settings = nlohmann::ordered_json{ { "mode", std::string(cloudlayer::cloudPassModeName(s.mode)) },
      { "near_offscreen_scale", s.nearOffscreenScale }, { "switch_distance_m", s.switchDistanceM },
      { "far_field_distance_m", s.farFieldDistanceM } };
  }
  return nlohmann::ordered_json{ { "field", mField->name },
    { "renderer", mRendererKind == FlybyRenderer::Splats ? "vtkCloudSplatPass" : "vtkCloudLayerPass" },
    { "pass_settings", settings },
    { "field_build_s", mField->buildSeconds }, { "field_shading_ms", mField->shadingMs },
    { "exposure", mField->exposure }, { "far_plane_m", mField->farM } };
}

} // namespace sim_demo
