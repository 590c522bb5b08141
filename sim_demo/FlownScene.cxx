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
#include <vtkPointData.h>
#include <vtkUnsignedCharArray.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderWindow.h>
#include <vtkSphereSource.h>

#include "cloudlayer/AirRefreshRule.h"
#include "cloudlayer/CloudLight.h"
#include "cloudlayer/CloudSheetTiles.h"
#include "cloudlayer/Ephemeris.h"
#include "cloudlayer/FlightPathFile.h"
#include "cloudlayer/FrameExposure.h"
#include "cloudlayer/FrameMetering.h"
#include "cloudlayer/RenderCamera.h"
#include "cloudlayer/SkyModel.h"
#include "cloudlayer/SrgbTransfer.h"
#include "cloudlayer/ToneMapping.h"
#include "cloudlayer/vtk/ImageIO.h"

namespace sim_demo
{

namespace
{
// Ground stand-in: a grassy albedo (about 0.1-0.2 for grass and fields).
const glm::dvec3 GROUND_ALBEDO{ 0.10, 0.14, 0.07 };
const glm::dvec3 OBJECT_ALBEDO{ 0.45, 0.45, 0.45 };
// Path scenes: where the camera track is sampled for the cloud query (seconds apart).
constexpr double TRACK_SAMPLE_S = 5.0;
// The ground grid (vertices a side) that carries the haze, and how far the eye moves before the
// ground is hazed again (a path flies about 100 m/s).
constexpr int GROUND_GRID = 96;
constexpr double GROUND_REHAZE_M = 500.0;
constexpr double GROUND_MAX_HALF_M = 200000.0;

glm::dvec3 clamp01(const glm::dvec3& c)
{
  return glm::clamp(c, glm::dvec3(0.0), glm::dvec3(1.0));
}

// A Lambertian surface lit by `light`: ambient from the sky above, diffuse from the direct beam
// (VTK multiplies the diffuse colour by n.l with a light of intensity 1 along the beam), seen
// through `air`: T (ambient + diffuse n.l) + L_air, exact since VTK adds the two.
void lightSurface(vtkProperty* property,
  const glm::dvec3& albedo,
  const cloudlayer::CloudLight& light,
  double exposure,
  const cloudlayer::AerialPerspective& air = {})
{
  const glm::dvec3 ambient = clamp01(
    (albedo * light.sky.fromAbove / M_PI * air.transmittance + air.inScattered) * exposure);
  const glm::dvec3 diffuse = clamp01(albedo * light.direct / M_PI * air.transmittance * exposure);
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
  , mCloudGain(options.cloudGain)
  , mExposureScale(options.exposureScale)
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

  // Sun and moon at the scene's start, at the origin.
  const UtcTime utc = options.utc.value_or(scene.utcStart);
  const SunMoonPosition sky = sunAndMoonPosition(utc,
    GeodeticObserver{
      scene.origin.latitudeDeg, normalizeLongitudeDeg(scene.origin.longitudeDeg), elevation });
  const SceneSun sun{ sky.sun.enu, sky.moon.enu, sky.moonIlluminatedFraction };
  mSunElevationDeg = sky.sun.elevationDeg;
  mUtc = utc;
  mLitSunDir = sky.sun.enu;

  // The clouds.
  const auto shadingStart = std::chrono::steady_clock::now();
  std::vector<CloudField> fields;
  for (const CloudFieldLayer& layer : cloudFieldLayers(scene.weather, elevation, scene.origin))
  {
    fields.emplace_back(layer);
  }
  mChosen = selectSceneClouds(fields, track, 0.0, options.budget);
  mBudget = options.budget;
  // Clouds are shaded in the render frame as it is now (a path may re-centre mOrigin later).
  mShadeOrigin = std::make_unique<FloatingOrigin>(*mOrigin);
  mShadedClouds = shadeSceneClouds(mChosen, *mShadeOrigin, sun, options.budget);
  const std::vector<ShadedCloud>& shaded = mShadedClouds;
  mShaded = shaded.size();
  mShadingMs = std::chrono::duration<double, std::milli>(
    std::chrono::steady_clock::now() - shadingStart).count();

  // Exposure from the light at the camera's altitude.
  const double cameraAltitude = track.front().heightM;
  mCameraAltitude = cameraAltitude;
  const CloudLight atCamera =
    lightForCloud(sun.sunDir, sun.moonDir, sun.moonIlluminatedFraction, cameraAltitude);
  mLightSource = atCamera.source == LightSource::Sun    ? "sun"
                 : atCamera.source == LightSource::Moon ? "moon"
                                                        : "none";
  mLightExposure =
    autoExposure(atCamera.direct, atCamera.directionToLight.z, atCamera.sky.fromAbove) *
    options.exposureScale;
  mExposure = mLightExposure;

  mRenderer = vtkSmartPointer<vtkRenderer>::New();
  mRenderer->AutomaticLightCreationOff();
  mLight = vtkSmartPointer<vtkLight>::New();
  vtkLight* light = mLight;
  light->SetLightTypeToSceneLight();
  light->SetPositional(false);
  const glm::dvec3 toLight = atCamera.directionToLight;
  light->SetPosition(toLight.x, toLight.y, toLight.z);
  light->SetFocalPoint(0.0, 0.0, 0.0);
  light->SetIntensity(toLight.z > -0.05 ? 1.0 : 0.0);
  mRenderer->AddLight(light);
  mRenderer->SetAmbient(1.0, 1.0, 1.0);
  window->AddRenderer(mRenderer);
  mWindow = window;

  // The sky behind everything, per pixel (SkyDome.h), for the eye's altitude at the start.
  const Pose start = poseAt(0.0);
  mSky = std::make_unique<cloudlayer::vtk::SkyBackground>(mRenderer);

  // Ground: flat at the scene's elevation (z = 0 of the render frame), out past the draw radius.
  // It reaches the eye's geometric horizon, sqrt(2 R h) (107 km from 900 m), so that it meets the
  // sky near the horizon (a flat plane cannot follow the curvature: its edge sits 0.5 degrees
  // higher than the true horizon from 900 m), up to GROUND_MAX_HALF_M (the far plane, and with it
  // the depth buffer's precision, follows the ground).
  const double groundHalf = std::max(options.budget.drawRadiusM + 10000.0,
    std::min(GROUND_MAX_HALF_M, std::sqrt(2.0 * EARTH_MEAN_RADIUS_M * std::max(0.0, start.position.z))));
  // A grid whose vertices carry the lit, hazed ground colour (no VTK lighting: it is flat).
  vtkNew<vtkPlaneSource> plane;
  plane->SetOrigin(-groundHalf, -groundHalf, 0.0);
  plane->SetPoint1(groundHalf, -groundHalf, 0.0);
  plane->SetPoint2(-groundHalf, groundHalf, 0.0);
  plane->SetResolution(GROUND_GRID - 1, GROUND_GRID - 1);
  plane->Update();
  mGround = plane->GetOutput();
  vtkNew<vtkUnsignedCharArray> groundColours;
  groundColours->SetNumberOfComponents(3);
  groundColours->SetNumberOfTuples(mGround->GetNumberOfPoints());
  groundColours->SetName("haze");
  mGround->GetPointData()->SetScalars(groundColours);
  mGroundHazeRangeM = std::sqrt(2.0) * 2.0 * groundHalf;
  vtkNew<vtkPolyDataMapper> planeMapper;
  planeMapper->SetInputData(mGround);
  planeMapper->SetColorModeToDirectScalars();
  planeMapper->ScalarVisibilityOn();
  vtkNew<vtkActor> ground;
  ground->SetMapper(planeMapper);
  ground->GetProperty()->LightingOff();
  mRenderer->AddActor(ground);

  // Objects, placed from the scene's ENU frame into the render frame.
  std::vector<vtkActor*> objectActors; // held by the renderer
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
    mRenderer->AddActor(actor);
    objectActors.push_back(actor);
    mObjects.push_back({ actor->GetProperty(), OBJECT_ALBEDO, centre, AerialPerspective{} });
  }

  // Clouds, in the render frame.
  mClouds = vtkSmartPointer<vtkCloudLayerPass>::New();
  setCloudMode(options.cloudMode);
  // A cloud drawn as an impostor that holds an object is split around it (split impostors).
  for (vtkActor* actor : objectActors)
  {
    mClouds->AddObject(actor);
  }
  double farthest = groundHalf;
  const glm::dvec3 eye0 = start.position;
  for (std::size_t k = 0; k < shaded.size(); ++k)
  {
    const ShadedCloud& cloud = shaded[k];
    addShadedCloud(cloud, k);
    mCloudEyes.push_back(cloud.eye);
    const OrientedBox box = fitBounds(cloud.particles);
    mBounds.push_back(box);
    farthest = std::max(farthest,
      glm::length(box.centre - eye0) + box.boundingRadiusM() +
        (mPath ? mPath->totalLengthM() : 0.0));
  }
  mClouds->InstallInto(mRenderer);
  mDepth = vtkSmartPointer<vtkDepthPartitionPass>::New();
  mDepth->SetCloudLayer(mClouds);
  mDepth->InstallInto(mRenderer);
  mMeterExposure = options.meterExposure;
  // The far plane: past the farthest cloud and the ground's corner.
  mFarM = std::max(farthest, std::sqrt(2.0) * groundHalf + std::abs(eye0.z)) * 1.05;
  mEye = start.position;
  setSkyLights(SkyDomeLights{ sun.sunDir, sun.moonDir, sun.moonIlluminatedFraction,
                 elevation + std::max(0.0, start.position.z) },
    atCamera);
  applyExposure(mExposure);
  update(0.0);
  if (options.meterExposure)
  {
    meterExposure(window);
  }
}

FlownScene::~FlownScene()
{
  // Leave the window as found: a montage builds one scene after another in the same window, and
  // every renderer left in it would be drawn again under the next (its metering renders too).
  if (mWindow)
  {
    mWindow->RemoveRenderer(mRenderer);
  }
}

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

void FlownScene::setSkyLights(const cloudlayer::SkyDomeLights& lights,
  const cloudlayer::CloudLight& atCamera)
{
  using namespace cloudlayer;
  mLights = lights;
  mLightAtCamera = atCamera;
  const auto t0 = std::chrono::steady_clock::now();
  mDome = std::make_unique<SkyDome>(mLights);
  mSkyTableMs =
    std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  mSkyFacesMs = mSky->SetDome(*mDome);
  const double height = std::max(0.0, mEye.z);
  SkyDomeLights atEye = mLights;
  atEye.observerAltitudeM = mScene.origin.heightM + height;
  mGroundHaze = std::make_unique<GroundHaze>(atEye, height, mGroundHazeRangeM);
  mHazedFrom = glm::dvec3(std::nan(""), 0.0, 0.0);
  for (HazedObject& object : mObjects)
  {
    const glm::dvec3 toObject = object.centre - mEye;
    const double distance = glm::length(toObject);
    object.air = distance > 0.0
                   ? aerialPerspectiveSunAndMoon(distance, toObject / distance, mLights.sunDir,
                       mLights.moonDir, mLights.moonIlluminatedFraction, atEye.observerAltitudeM)
                   : AerialPerspective{};
  }
}

void FlownScene::applyExposure(double exposure)
{
  mExposure = exposure;
  mSky->SetExposure(exposure);
  for (const HazedObject& object : mObjects)
  {
    lightSurface(object.property, object.albedo, mLightAtCamera, exposure, object.air);
  }
  mClouds->SetExposure(exposure * mCloudGain);
  mHazedFrom = glm::dvec3(std::nan(""), 0.0, 0.0); // the ground's colours hold the exposure
}

double FlownScene::meterExposure(vtkRenderWindow* window)
{
  for (int pass = 0; pass < 2; ++pass)
  {
    window->Render();
    const cloudlayer::vtk::RgbImage frame = cloudlayer::vtk::readFrame(window);
    const cloudlayer::FrameLuminance f = cloudlayer::measureFrameLuminance(frame.rgb);
    const double metered =
      cloudlayer::meteredExposure(f.logAverage / mExposure) * mExposureScale;
    applyExposure(metered);
    hazeGround(mEye);
  }
  return mExposure;
}

// The air in front of each cloud, from the eye to the cloud's centre (the same air for all its
// particles: EyeScatteringSettings' airTransmittance and airLight).
void FlownScene::hazeClouds(const glm::dvec3& eye)
{
  if (!mCloudsVisible)
  {
    return; // no clouds in the pass (setCloudsVisible)
  }
  const double altitude = mScene.origin.heightM + std::max(0.0, eye.z);
  const bool fresh = mAppliedEyes.size() != mPassClouds.size(); // clouds (re-)added
  if (fresh)
  {
    mAppliedEyes.clear();
    for (const PassCloud& c : mPassClouds)
    {
      mAppliedEyes.push_back(mCloudEyes[c.shaded]);
    }
  }
  for (std::size_t k = 0; k < mPassClouds.size(); ++k)
  {
    const glm::dvec3 toCloud = mPassClouds[k].centre - eye;
    const double distance = glm::length(toCloud);
    cloudlayer::EyeScatteringSettings settings = mCloudEyes[mPassClouds[k].shaded];
    if (distance > 0.0)
    {
      const cloudlayer::AerialPerspective air = cloudlayer::aerialPerspectiveSunAndMoon(distance,
        toCloud / distance, mLights.sunDir, mLights.moonDir, mLights.moonIlluminatedFraction,
        altitude);
      settings.airTransmittance = glm::vec3(air.transmittance);
      settings.airLight = glm::vec3(air.inScattered);
    }
    // Setting the eye settings recaptures the cloud's impostor: only when the air changed by
    // more than half a code of the frame (AirRefreshRule.h) since it was last given.
    if (fresh ||
      cloudlayer::needsAirRefresh(mAppliedEyes[k].airTransmittance, mAppliedEyes[k].airLight,
        settings.airTransmittance, settings.airLight, mClouds->GetExposure()))
    {
      mClouds->SetCloudEyeSettings(int(k), settings);
      mAppliedEyes[k] = settings;
    }
  }
}

void FlownScene::setCloudMode(cloudlayer::CloudPassMode mode)
{
  cloudlayer::CloudPassSettings settings = mClouds->GetSettings();
  settings.mode = mode;
  mClouds->SetSettings(settings);
}

cloudlayer::CloudPassMode FlownScene::cloudMode() const
{
  return mClouds->GetSettings().mode;
}

// The ground's vertex colours: the lit ground (a Lambertian of GROUND_ALBEDO under the light at
// the camera) seen through the air to each vertex (GroundHaze.h), exposed.
void FlownScene::hazeGround(const glm::dvec3& eye)
{
  if (glm::length(eye - mHazedFrom) < GROUND_REHAZE_M)
  {
    return;
  }
  if (std::abs(std::max(0.0, eye.z) - mGroundHaze->eyeHeightAboveGroundM()) > GROUND_REHAZE_M)
  {
    cloudlayer::SkyDomeLights lights = mLights;
    lights.observerAltitudeM = mScene.origin.heightM + std::max(0.0, eye.z);
    mGroundHaze = std::make_unique<cloudlayer::GroundHaze>(lights, std::max(0.0, eye.z),
      mGroundHaze->maxDistanceM());
  }
  mHazedFrom = eye;
  const double mu = std::max(0.0, mLightAtCamera.directionToLight.z);
  const glm::dvec3 lit =
    GROUND_ALBEDO * (mLightAtCamera.direct * mu + mLightAtCamera.sky.fromAbove) / M_PI;
  auto* colours = vtkUnsignedCharArray::SafeDownCast(mGround->GetPointData()->GetScalars());
  for (vtkIdType p = 0; p < mGround->GetNumberOfPoints(); ++p)
  {
    double x[3];
    mGround->GetPoint(p, x);
    const glm::dvec3 seen =
      cloudlayer::applyAerialPerspective(lit, mGroundHaze->at(x[0] - eye.x, x[1] - eye.y));
    for (int c = 0; c < 3; ++c)
    {
      colours->SetComponent(p, c, cloudlayer::exposeTo8Bit(seen[c], mExposure));
    }
  }
  colours->Modified();
  mGround->Modified();
}

void FlownScene::update(double simTimeS)
{
  placeCamera(poseAt(simTimeS));
}

void FlownScene::placeCamera(const CameraPose& pose)
{
  mEye = pose.position;
  hazeClouds(pose.position);
  hazeGround(pose.position);
  vtkCamera* camera = mRenderer->GetActiveCamera();
  camera->SetPosition(pose.position.x, pose.position.y, pose.position.z);
  const glm::dvec3 focus = pose.position + pose.forward * 100.0;
  camera->SetFocalPoint(focus.x, focus.y, focus.z);
  camera->SetViewUp(pose.up.x, pose.up.y, pose.up.z);
  camera->SetViewAngle(mPath ? 60.0 : mScene.camera.value_or(cloudlayer::SceneCamera{}).fovDeg);
  camera->SetClippingRange(1.0, mFarM);
}

void FlownScene::relight(const cloudlayer::UtcTime& utc)
{
  using namespace cloudlayer;
  const auto t0 = std::chrono::steady_clock::now();
  const double elevation = mScene.origin.heightM;
  const SunMoonPosition sky = sunAndMoonPosition(utc,
    GeodeticObserver{
      mScene.origin.latitudeDeg, normalizeLongitudeDeg(mScene.origin.longitudeDeg), elevation });
  const SceneSun sun{ sky.sun.enu, sky.moon.enu, sky.moonIlluminatedFraction };
  mSunElevationDeg = sky.sun.elevationDeg;
  mUtc = utc;
  mLitSunDir = sky.sun.enu;

  mShadedClouds = shadeSceneClouds(mChosen, *mShadeOrigin, sun, mBudget);
  mCloudEyes.clear();
  for (const ShadedCloud& cloud : mShadedClouds)
  {
    mCloudEyes.push_back(cloud.eye);
  }

  const CloudLight atCamera =
    lightForCloud(sun.sunDir, sun.moonDir, sun.moonIlluminatedFraction, mCameraAltitude);
  mLightSource = atCamera.source == LightSource::Sun    ? "sun"
                 : atCamera.source == LightSource::Moon ? "moon"
                                                        : "none";
  mLightExposure =
    autoExposure(atCamera.direct, atCamera.directionToLight.z, atCamera.sky.fromAbove) *
    mExposureScale;
  const glm::dvec3 toLight = atCamera.directionToLight;
  mLight->SetPosition(toLight.x, toLight.y, toLight.z);
  mLight->SetIntensity(toLight.z > -0.05 ? 1.0 : 0.0);

  addClouds();
  setSkyLights(
    SkyDomeLights{ sun.sunDir, sun.moonDir, sun.moonIlluminatedFraction,
      elevation + std::max(0.0, mEye.z) },
    atCamera);
  applyExposure(mLightExposure);
  hazeClouds(mEye);
  hazeGround(mEye);
  if (mMeterExposure)
  {
    meterExposure(mWindow);
  }
  mShadingMs =
    std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

void FlownScene::addClouds()
{
  mClouds->RemoveAllClouds();
  mAppliedEyes.clear();
  mPassClouds.clear();
  if (!mCloudsVisible)
  {
    return;
  }
  for (std::size_t k = 0; k < mShadedClouds.size(); ++k)
  {
    addShadedCloud(mShadedClouds[k], k);
  }
  hazeClouds(mEye);
}

// A stratus (CloudBuilder's sheet, 8 x 7 km) goes in as a sheet: tiles (1 km, larger for a sparse
// sheet: sheetTileSizeM) that switch between
// impostor and splats one by one, with the in-cloud fog while the eye is in it; its band and
// in-cloud visibility are its particles' (sheetLayerBandOf, in the render frame, z up), so the
// fog and the splats show the same cloud. Every other cloud is
// one cloud of the pass.
void FlownScene::addShadedCloud(const cloudlayer::ShadedCloud& cloud, std::size_t shadedIndex)
{
  using namespace cloudlayer;
  if (cloud.source.cloud.build.type == CloudType::Stratus)
  {
    const SheetLayerBand band = sheetLayerBandOf(cloud.particles);
    const double tileSizeM = sheetTileSizeM(cloud.particles); // fuller tiles for sparse sheets
    const int sheet = mClouds->AddSheet(cloud.particles, cloud.incident, cloud.eye.phase,
      cloud.light.directionToLight, band, glm::dvec3(0.0), tileSizeM);
    // AddSheet's tiles, in its order.
    const std::vector<SheetTile> tiles = tileSheet(cloud.particles, tileSizeM);
    const std::vector<int> indices = mClouds->GetSheetClouds(sheet);
    for (std::size_t t = 0; t < indices.size(); ++t)
    {
      mClouds->SetCloudEyeSettings(indices[t], cloud.eye);
      mPassClouds.push_back({ shadedIndex, tiles[t].bounds.centre });
    }
    return;
  }
  const int index = mClouds->AddCloud(cloud.particles,
    cloud.incident,
    cloud.eye.phase,
    cloud.light.directionToLight,
    glm::dvec3(0.0));
  // Octaves and sky ambient (SceneClouds.h's sceneEyeSettings).
  mClouds->SetCloudEyeSettings(index, cloud.eye);
  mPassClouds.push_back({ shadedIndex, fitBounds(cloud.particles).centre });
}

void FlownScene::setCloudsVisible(bool visible)
{
  if (visible != mCloudsVisible)
  {
    mCloudsVisible = visible;
    addClouds();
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

double FlownScene::pathDurationS() const
{
  return mPath ? mPath->endTimeS() - mPath->startTimeS() : 0.0;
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
