#include "FlownScene.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>

#include <glm/geometric.hpp>
#include <vtkCamera.h>
#include <vtkCubeSource.h>
#include <vtkLight.h>
#include <vtkNew.h>
#include <vtkPlaneSource.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderWindow.h>
#include <vtkSphereSource.h>

#include "cloudlayer/CloudLight.h"
#include "cloudlayer/Ephemeris.h"
#include "cloudlayer/FlightPathFile.h"
#include "cloudlayer/RenderCamera.h"
#include "cloudlayer/SkyModel.h"
#include "cloudlayer/SrgbTransfer.h"
#include "cloudlayer/ToneMapping.h"

namespace sim_demo
{

namespace
{
// Ground stand-in: a grassy albedo (about 0.1-0.2 for grass and fields).
const glm::dvec3 GROUND_ALBEDO{ 0.10, 0.14, 0.07 };
const glm::dvec3 OBJECT_ALBEDO{ 0.45, 0.45, 0.45 };
// Path scenes: where the camera track is sampled for the cloud query (seconds apart).
constexpr double TRACK_SAMPLE_S = 5.0;

glm::dvec3 clamp01(const glm::dvec3& c)
{
  return glm::clamp(c, glm::dvec3(0.0), glm::dvec3(1.0));
}

// A Lambertian surface lit by `light`: ambient from the sky above, diffuse from the direct beam
// (VTK multiplies the diffuse colour by n.l with a light of intensity 1 along the beam).
void lightSurface(vtkProperty* property,
  const glm::dvec3& albedo,
  const cloudlayer::CloudLight& light,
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

void encodeSrgbInPlace(std::vector<std::uint8_t>& linearCodes)
{
  std::array<std::uint8_t, 256> table{};
  for (int i = 0; i < 256; ++i)
  {
    table[std::size_t(i)] =
      static_cast<std::uint8_t>(std::lround(255.0 * cloudlayer::srgbEncode(i / 255.0)));
  }
  for (std::uint8_t& code : linearCodes)
  {
    code = table[code];
  }
}

FlownScene::FlownScene(const cloudlayer::Scene& scene,
  vtkRenderWindow* window,
  const FlownSceneOptions& options)
  : mScene(scene)
{
  using namespace cloudlayer;
  validateSceneCloudBudget(options.budget);
  const double elevation = scene.origin.heightM;
  const GeoFrame sceneFrame(scene.origin);

  // The render frame: the scene's origin, or for a path the start of the path at ground level.
  GeodeticPosition renderOrigin = scene.origin;
  std::vector<GeodeticPosition> track;
  if (scene.pathFile)
  {
    mPath = std::make_unique<FlightPath>(loadFlightPathFile(*scene.pathFile).waypoints);
    const FlightPose start = mPath->sample(mPath->startTimeS());
    renderOrigin =
      GeodeticPosition{ start.position.latitudeDeg, start.position.longitudeDeg, elevation };
    const double span = std::min({ options.flownSpanS.value_or(scene.durationS), scene.durationS,
      mPath->endTimeS() - mPath->startTimeS() });
    for (double t = 0.0;; t += TRACK_SAMPLE_S)
    {
      track.push_back(mPath->sample(mPath->startTimeS() + std::min(t, span)).position);
      if (t >= span)
      {
        break;
      }
    }
  }
  else
  {
    const SceneCamera camera = scene.camera.value_or(SceneCamera{});
    track.push_back(sceneFrame.enuToGeodetic(
      { camera.positionEnuM[0], camera.positionEnuM[1], camera.positionEnuM[2] }));
  }
  mOrigin = std::make_unique<FloatingOrigin>(renderOrigin, MAX_RECENTRE_DISTANCE_M);

  // The clouds along the track (their light comes from applyLight).
  std::vector<CloudField> fields;
  for (const CloudFieldLayer& layer : cloudFieldLayers(scene.weather, elevation, scene.origin))
  {
    fields.emplace_back(layer);
  }
  mChosen = selectSceneClouds(fields, track, 0.0, options.budget);
  mBudget = options.budget;
  mExposureScale = options.exposureScale;
  mCloudGain = options.cloudGain;
  mCameraAltitude = track.front().heightM;
  // Clouds are shaded in the render frame as it is now (a path may re-centre mOrigin later).
  mShadeOrigin = std::make_unique<FloatingOrigin>(*mOrigin);

  mRenderer = vtkSmartPointer<vtkRenderer>::New();
  mRenderer->AutomaticLightCreationOff();
  mLight = vtkSmartPointer<vtkLight>::New();
  mLight->SetLightTypeToSceneLight();
  mLight->SetPositional(false);
  mLight->SetFocalPoint(0.0, 0.0, 0.0);
  mRenderer->AddLight(mLight);
  mRenderer->SetAmbient(1.0, 1.0, 1.0);
  window->AddRenderer(mRenderer);

  // The sky gradient looks along the start view's azimuth.
  const Pose start = poseAt(0.0);
  glm::dvec3 horizontal(start.forward.x, start.forward.y, 0.0);
  horizontal =
    glm::length(horizontal) > 1e-6 ? glm::normalize(horizontal) : glm::dvec3(0.0, 1.0, 0.0);
  mHorizonDir = glm::normalize(horizontal + glm::dvec3(0.0, 0.0, 0.035));

  // Ground: flat at the scene's elevation (z = 0 of the render frame), out past the draw radius.
  const double groundHalf = options.budget.drawRadiusM + 10000.0;
  vtkNew<vtkPlaneSource> plane;
  plane->SetOrigin(-groundHalf, -groundHalf, 0.0);
  plane->SetPoint1(groundHalf, -groundHalf, 0.0);
  plane->SetPoint2(-groundHalf, groundHalf, 0.0);
  vtkNew<vtkPolyDataMapper> planeMapper;
  planeMapper->SetInputConnection(plane->GetOutputPort());
  vtkNew<vtkActor> ground;
  ground->SetMapper(planeMapper);
  mSurfaces.push_back({ ground, GROUND_ALBEDO });
  mRenderer->AddActor(ground);

  // Objects, placed from the scene's ENU frame into the render frame.
  for (const SceneObject& object : scene.objects)
  {
    const glm::dvec3 centre = glm::dvec3(mOrigin->toRender(
      sceneFrame.enuToEcef({ object.centreEnuM[0], object.centreEnuM[1], object.centreEnuM[2] })));
    vtkNew<vtkPolyDataMapper> mapper;
    if (object.shape == SceneObject::Shape::Box)
    {
      vtkNew<vtkCubeSource> cube;
      cube->SetXLength(object.sizeM[0]);
      cube->SetYLength(object.sizeM[1]);
      cube->SetZLength(object.sizeM[2]);
      mapper->SetInputConnection(cube->GetOutputPort());
    }
    else
    {
      vtkNew<vtkSphereSource> sphere;
      sphere->SetRadius(object.radiusM);
      sphere->SetThetaResolution(32);
      sphere->SetPhiResolution(16);
      mapper->SetInputConnection(sphere->GetOutputPort());
    }
    vtkNew<vtkActor> actor;
    actor->SetMapper(mapper);
    actor->SetPosition(centre.x, centre.y, centre.z);
    mSurfaces.push_back({ actor, OBJECT_ALBEDO });
    mRenderer->AddActor(actor);
  }

  // Clouds, in the render frame: lit and added by applyLight; their bounds do not depend on it.
  mClouds = vtkSmartPointer<vtkCloudSplatPass>::New();
  mClouds->InstallInto(mRenderer);
  applyLight(options.utc.value_or(scene.utcStart));
  double farthest = groundHalf;
  const glm::dvec3 eye0 = start.position;
  for (const ShadedCloud& cloud : mShadedClouds)
  {
    const OrientedBox box = fitBounds(cloud.particles);
    mBounds.push_back(box);
    farthest = std::max(farthest,
      glm::length(box.centre - eye0) + box.boundingRadiusM() +
        (mPath ? mPath->totalLengthM() : 0.0));
  }
  // The far plane: past the farthest cloud and the ground's corner.
  mFarM = std::max(farthest, std::sqrt(2.0) * groundHalf + std::abs(eye0.z)) * 1.05;
  update(0.0);
}

void FlownScene::applyLight(const cloudlayer::UtcTime& utc)
{
  using namespace cloudlayer;
  const auto t0 = std::chrono::steady_clock::now();
  const double elevation = mScene.origin.heightM;
  // Sun and moon at `utc`, at the origin.
  const SunMoonPosition sky = sunAndMoonPosition(utc,
    GeodeticObserver{
      mScene.origin.latitudeDeg, normalizeLongitudeDeg(mScene.origin.longitudeDeg), elevation });
  const SceneSun sun{ sky.sun.enu, sky.moon.enu, sky.moonIlluminatedFraction };
  mSunElevationDeg = sky.sun.elevationDeg;
  mUtc = utc;
  mLitSunDir = sky.sun.enu;

  mShadedClouds = shadeSceneClouds(mChosen, *mShadeOrigin, sun, mBudget);
  mShaded = mShadedClouds.size();

  // Exposure from the light at the camera's altitude.
  const CloudLight atCamera =
    lightForCloud(sun.sunDir, sun.moonDir, sun.moonIlluminatedFraction, mCameraAltitude);
  mLightSource = atCamera.source == LightSource::Sun    ? "sun"
                 : atCamera.source == LightSource::Moon ? "moon"
                                                        : "none";
  mExposure = autoExposure(atCamera.direct, atCamera.directionToLight.z, atCamera.sky.fromAbove) *
              mExposureScale;

  const glm::dvec3 toLight = atCamera.directionToLight;
  mLight->SetPosition(toLight.x, toLight.y, toLight.z);
  mLight->SetIntensity(toLight.z > -0.05 ? 1.0 : 0.0);

  // Sky gradient: SkyModel's radiance at the zenith and just above the horizon in the view's
  // azimuth, under the same exposure, plus the night-sky floor.
  const SkyModel& skyModel = SkyModel::earth();
  const glm::dvec3 floor(NIGHT_SKY_RADIANCE);
  // The moon's sky: the same scattering with the moon as the source, scaled by its light.
  const double moonRatio = moonIrradianceRatio(sun.moonIlluminatedFraction);
  const auto skyAt = [&](const glm::dvec3& dir)
  {
    return skyModel.skyRadiance(dir, sun.sunDir, mCameraAltitude) +
           skyModel.skyRadiance(dir, sun.moonDir, mCameraAltitude) * moonRatio + floor;
  };
  const glm::dvec3 zenith = clamp01(skyAt({ 0.0, 0.0, 1.0 }) * mExposure);
  const glm::dvec3 horizon = clamp01(skyAt(mHorizonDir) * mExposure);
  mRenderer->GradientBackgroundOn();
  mRenderer->SetBackground(horizon.x, horizon.y, horizon.z);
  mRenderer->SetBackground2(zenith.x, zenith.y, zenith.z);

  for (const Surface& surface : mSurfaces)
  {
    lightSurface(surface.actor->GetProperty(), surface.albedo, atCamera, mExposure);
  }

  mClouds->SetExposure(mExposure * mCloudGain);
  addClouds();
  mShadingMs =
    std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

void FlownScene::addClouds()
{
  mClouds->RemoveAllClouds();
  if (!mCloudsVisible)
  {
    return;
  }
  for (const cloudlayer::ShadedCloud& cloud : mShadedClouds)
  {
    const int index = mClouds->AddCloud(cloud.particles,
      cloud.incident,
      cloud.eye.phase,
      cloud.light.directionToLight,
      glm::dvec3(0.0));
    // Octaves and sky ambient (SceneClouds.h's sceneEyeSettings).
    mClouds->SetCloudEyeSettings(index, cloud.eye);
  }
}

glm::dvec3 FlownScene::sunDirection(const cloudlayer::UtcTime& utc) const
{
  using namespace cloudlayer;
  return sunAndMoonPosition(utc,
    GeodeticObserver{ mScene.origin.latitudeDeg, normalizeLongitudeDeg(mScene.origin.longitudeDeg),
      mScene.origin.heightM })
    .sun.enu;
}

void FlownScene::relight(const cloudlayer::UtcTime& utc)
{
  applyLight(utc);
}

void FlownScene::setCloudsVisible(bool visible)
{
  if (visible != mCloudsVisible)
  {
    mCloudsVisible = visible;
    addClouds();
  }
}

double FlownScene::pathDurationS() const
{
  return mPath ? mPath->endTimeS() - mPath->startTimeS() : 0.0;
}

FlownScene::~FlownScene() = default;

FlownScene::Pose FlownScene::poseAt(double simTimeS) const
{
  if (mPath)
  {
    const double t = std::min(mPath->startTimeS() + simTimeS, mPath->endTimeS());
    const cloudlayer::FlownCamera flown = cloudlayer::flyCamera(*mPath, *mOrigin, t);
    return { glm::dvec3(flown.render.positionM),
      glm::dvec3(flown.render.forward),
      glm::dvec3(flown.render.up) };
  }
  const cloudlayer::SceneCamera camera = mScene.camera.value_or(cloudlayer::SceneCamera{});
  const cloudlayer::GeoFrame sceneFrame(mScene.origin);
  const glm::dvec3 p = glm::dvec3(mOrigin->toRender(sceneFrame.enuToEcef(
    { camera.positionEnuM[0], camera.positionEnuM[1], camera.positionEnuM[2] })));
  const glm::dvec3 target = glm::dvec3(mOrigin->toRender(
    sceneFrame.enuToEcef({ camera.targetEnuM[0], camera.targetEnuM[1], camera.targetEnuM[2] })));
  return { p, glm::normalize(target - p), { 0.0, 0.0, 1.0 } };
}

glm::dvec3 FlownScene::cameraPosition(double simTimeS) const
{
  return poseAt(simTimeS).position;
}

void FlownScene::update(double simTimeS)
{
  placeCamera(poseAt(simTimeS));
}

void FlownScene::placeCamera(const CameraPose& pose)
{
  vtkCamera* camera = mRenderer->GetActiveCamera();
  camera->SetPosition(pose.position.x, pose.position.y, pose.position.z);
  const glm::dvec3 focus = pose.position + pose.forward * 100.0;
  camera->SetFocalPoint(focus.x, focus.y, focus.z);
  camera->SetViewUp(pose.up.x, pose.up.y, pose.up.z);
  camera->SetViewAngle(mPath ? 60.0 : mScene.camera.value_or(cloudlayer::SceneCamera{}).fovDeg);
  camera->SetClippingRange(1.0, mFarM);
}

cloudlayer::FlightSegment FlownScene::segmentAt(double simTimeS) const
{
  return cloudlayer::flightSegmentAt(mBounds, cameraPosition(simTimeS));
}

std::size_t FlownScene::particleCount() const
{
  return mClouds->GetNumberOfParticles();
}

} // namespace sim_demo
