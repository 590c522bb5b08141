#include "FlownScene.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>

#include <glm/geometric.hpp>
#include <vtkCamera.h>
#include <vtkCubeSource.h>
#include <vtkLight.h>
#include <vtkMatrix4x4.h>
#include <vtkPoints.h>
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
#include "cloudlayer/CloudRebase.h"
#include "cloudlayer/Errors.h"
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
// The ground grid (vertices a side) that carries the haze, and how far the eye moves before the
// ground is hazed again (a path flies about 100 m/s).
constexpr int GROUND_GRID = 96;
constexpr double GROUND_REHAZE_M = 500.0;
constexpr double GROUND_MAX_HALF_M = 500000.0;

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

  // The render frame: the scene's origin, or for a path the start of the path at ground level,
  // its height pinned there (z = 0 is the ground near the camera after every re-centre).
  GeodeticPosition renderOrigin = scene.origin;
  GeodeticPosition startPosition;
  if (scene.pathFile)
  {
    mPath = std::make_unique<FlightPath>(loadFlightPathFile(*scene.pathFile).waypoints);
    const FlightPose start = mPath->sample(mPath->startTimeS());
    renderOrigin =
      GeodeticPosition{ start.position.latitudeDeg, start.position.longitudeDeg, elevation };
    startPosition = start.position;
  }
  else
  {
    const SceneCamera camera = scene.camera.value_or(SceneCamera{});
    startPosition = sceneFrame.enuToGeodetic(
      { camera.positionEnuM[0], camera.positionEnuM[1], camera.positionEnuM[2] });
  }
  if (!(options.streamStepM > 0.0 && std::isfinite(options.streamStepM)))
  {
    throw InputError("scene: cloud streaming step: expected metres > 0, found " +
      std::to_string(options.streamStepM));
  }
  mStreamStepM = options.streamStepM;
  mOrigin = std::make_unique<FloatingOrigin>(
    FloatingOrigin::pinnedHeight(renderOrigin, options.recentreDistanceM));

  // Sun and moon at the scene's start, at the origin.
  const UtcTime utc = options.utc.value_or(scene.utcStart);
  const SunMoonPosition sky = sunAndMoonPosition(utc,
    GeodeticObserver{
      scene.origin.latitudeDeg, normalizeLongitudeDeg(scene.origin.longitudeDeg), elevation });
  mSceneSun = SceneSun{ sky.sun.enu, sky.moon.enu, sky.moonIlluminatedFraction };
  const SceneSun sun = sunInRenderFrame();
  mSunElevationDeg = sky.sun.elevationDeg;
  mUtc = utc;
  mLitSunDir = sky.sun.enu;

  // The clouds' fields (the clouds themselves are streamed around the camera: streamClouds).
  for (const CloudFieldLayer& layer : cloudFieldLayers(scene.weather, elevation, scene.origin))
  {
    mFields.emplace_back(layer);
  }
  mBudget = options.budget;

  // Exposure from the light at the camera's altitude.
  const double cameraAltitude = startPosition.heightM;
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

  // Ground: on the ellipsoid at the scene's elevation (placeGround), out past the draw radius.
  // It reaches past the eye's geometric horizon, sqrt(2 R h) (107 km from 900 m, 374 km from
  // 11 km), by the re-centre distance for a path (the camera is that far from the grid's centre
  // before it is placed again), so that its edge stays hidden behind the curvature and the ground
  // meets the sky at the true horizon; up to GROUND_MAX_HALF_M (the far plane, and with it the
  // depth buffer's precision, follows the ground).
  const double horizonM = std::sqrt(2.0 * EARTH_MEAN_RADIUS_M * std::max(0.0, start.position.z));
  const double groundHalf = std::max(options.budget.drawRadiusM + 10000.0,
    std::min(GROUND_MAX_HALF_M, horizonM + (mPath ? options.recentreDistanceM : 0.0)));
  // A grid whose vertices carry the lit, hazed ground colour (no VTK lighting), its vertices on
  // the ellipsoid at the scene's elevation (placeGround: the same surface in every render frame).
  mGroundHalfM = groundHalf;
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
  placeGround();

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
    mObjects.push_back({ actor->GetProperty(), OBJECT_ALBEDO, centre, AerialPerspective{},
      vtkSmartPointer<vtkActor>(actor.GetPointer()), glm::dmat3(1.0) });
  }

  // Clouds, in the render frame.
  mClouds = vtkSmartPointer<vtkCloudLayerPass>::New();
  setCloudMode(options.cloudMode);
  // A cloud drawn as an impostor that holds an object is split around it (split impostors).
  for (vtkActor* actor : objectActors)
  {
    mClouds->AddObject(actor);
  }
  const glm::dvec3 eye0 = start.position;
  mClouds->InstallInto(mRenderer);
  mDepth = vtkSmartPointer<vtkDepthPartitionPass>::New();
  mDepth->SetCloudLayer(mClouds);
  mDepth->InstallInto(mRenderer);
  mMeterExposure = options.meterExposure;
  // The far plane: past the farthest cloud held (the keep radius, plus a cloud's size) and the
  // ground's edge (its corners further out lie below the horizon, hidden by the ground nearer).
  mFarM = std::max(options.budget.drawRadiusM * DEFAULT_KEEP_RADIUS_FACTOR + 10000.0,
            groundHalf + std::abs(eye0.z)) *
    1.05;
  mEye = start.position;
  setSkyLights(SkyDomeLights{ sun.sunDir, sun.moonDir, sun.moonIlluminatedFraction,
                 elevation + std::max(0.0, start.position.z) },
    atCamera);
  applyExposure(mExposure);
  mShadingMs = 0.0;
  update(0.0); // streams the first clouds
  mShadingMs = mStreamMs;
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
    // The pose in the render frame as it is: only update() re-centres it.
    const double t = std::min(mPath->startTimeS() + simTimeS, mPath->endTimeS());
    const cloudlayer::RenderCameraPose render =
      cloudlayer::renderCameraPose(mPath->sample(t), *mOrigin);
    return { glm::dvec3(render.positionM), glm::dvec3(render.forward), glm::dvec3(render.up) };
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
  for (std::size_t k = 0; k < mHeld.size(); ++k)
  {
    HeldCloud& held = mHeld[k];
    const glm::dvec3 toCloud = held.bounds.centre - eye;
    const double distance = glm::length(toCloud);
    cloudlayer::EyeScatteringSettings settings = held.shaded.eye;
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
    if (!held.airApplied ||
      cloudlayer::needsAirRefresh(held.applied.airTransmittance, held.applied.airLight,
        settings.airTransmittance, settings.airLight, mClouds->GetExposure()))
    {
      mClouds->SetCloudEyeSettings(int(k), settings);
      held.applied = settings;
      held.airApplied = true;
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
  if (mPath)
  {
    const double t = std::min(mPath->startTimeS() + simTimeS, mPath->endTimeS());
    const cloudlayer::FlightPose pose = mPath->sample(t);
    if (const auto r = mOrigin->update(pose.positionEcefM))
    {
      rebase(*r);
    }
  }
  placeCamera(poseAt(simTimeS));
}

std::optional<cloudlayer::RenderRebase> FlownScene::recentreAround(const glm::dvec3& eyeRenderM)
{
  const auto r = mOrigin->update(mOrigin->frame().enuToEcef(eyeRenderM));
  if (r)
  {
    rebase(*r);
  }
  return r;
}

void FlownScene::placeCamera(const CameraPose& pose)
{
  mEye = pose.position;
  streamClouds(pose.position);
  fadeClouds();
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

// One frame of the streamed clouds' fades (nextStreamFade); leaving clouds faded out are removed.
void FlownScene::fadeClouds()
{
  for (std::size_t k = mHeld.size(); k-- > 0;)
  {
    HeldCloud& h = mHeld[k];
    const double fade = cloudlayer::nextStreamFade(h.fade, h.leaving);
    if (fade == h.fade)
    {
      continue;
    }
    h.fade = fade;
    if (h.leaving && fade == 0.0)
    {
      if (mCloudsVisible)
      {
        mClouds->RemoveCloud(int(k));
      }
      mHeld.erase(mHeld.begin() + std::ptrdiff_t(k));
    }
    else if (mCloudsVisible)
    {
      mClouds->SetCloudFade(int(k), fade);
    }
  }
}

cloudlayer::SceneSun FlownScene::sunInRenderFrame() const
{
  const cloudlayer::GeoFrame sceneFrame(mScene.origin);
  const cloudlayer::GeoFrame& render = mOrigin->frame();
  cloudlayer::SceneSun out = mSceneSun;
  out.sunDir = glm::normalize(cloudlayer::transportDirection(sceneFrame, render, mSceneSun.sunDir));
  out.moonDir =
    glm::normalize(cloudlayer::transportDirection(sceneFrame, render, mSceneSun.moonDir));
  return out;
}

std::vector<cloudlayer::CloudKey> FlownScene::heldCloudKeys() const
{
  std::vector<cloudlayer::CloudKey> keys;
  keys.reserve(mHeld.size());
  for (const HeldCloud& h : mHeld)
  {
    if (!h.leaving)
    {
      keys.push_back(h.key);
    }
  }
  return keys;
}

// Clouds around the camera (CloudStreaming.h): every mStreamStepM of travel, the leaving ones
// are removed from the pass, the entering ones built, lit (their I_0 past every held cloud
// upstream, CloudShadowMap) and added.
void FlownScene::streamClouds(const glm::dvec3& eye)
{
  using namespace cloudlayer;
  const glm::dvec3 eyeEcef = mOrigin->fromRender(glm::vec3(eye));
  if (std::isfinite(mStreamedFrom.x) && glm::length(eyeEcef - mStreamedFrom) < mStreamStepM)
  {
    return;
  }
  const auto t0 = std::chrono::steady_clock::now();
  mStreamedFrom = eyeEcef;
  const CloudStreamUpdate change =
    streamSceneClouds(mFields, ecefToGeodetic(eyeEcef), 0.0, mBudget, heldCloudKeys());
  // The first clouds are there from the first frame; later ones fade in.
  const double entering = mStreamUpdates == 0 ? 1.0 : 0.0;
  for (const CloudKey& key : change.drop)
  {
    const auto it = std::find_if(mHeld.begin(), mHeld.end(),
      [&](const HeldCloud& h) { return h.key == key && !h.leaving; });
    it->leaving = true; // removed once faded out (fadeClouds)
  }
  mCloudsDropped += change.drop.size();
  std::vector<SceneCloud> fresh;
  for (const SceneCloud& c : change.add)
  {
    // A cloud still fading out comes back as it is.
    const auto it = std::find_if(mHeld.begin(), mHeld.end(),
      [&](const HeldCloud& h) { return h.key == cloudKey(c) && h.leaving; });
    if (it != mHeld.end())
    {
      it->leaving = false;
    }
    else
    {
      fresh.push_back(c);
    }
  }
  if (!fresh.empty())
  {
    // Shaded with the held clouds (their shadows on the new ones), in the current frame.
    std::vector<SceneCloud> all;
    for (const HeldCloud& h : mHeld)
    {
      all.push_back(h.shaded.source);
    }
    const std::size_t first = all.size();
    all.insert(all.end(), fresh.begin(), fresh.end());
    const std::vector<ShadedCloud> shaded = shadeSceneClouds(
      all, *mOrigin, sunInRenderFrame(), mBudget, PhaseFunction::cloudDroplets(), first);
    for (std::size_t i = 0; i < shaded.size(); ++i)
    {
      HeldCloud h;
      h.key = cloudKey(shaded[i].source);
      h.shaded = shaded[i];
      h.originM = glm::dvec3(0.0);
      h.bounds = fitBounds(h.shaded.particles);
      h.fade = entering;
      if (mCloudsVisible)
      {
        const int index = mClouds->AddCloud(h.shaded.particles, h.shaded.incident,
          h.shaded.eye.phase, h.shaded.light.directionToLight, h.originM);
        mClouds->SetCloudFade(index, h.fade);
      }
      mHeld.push_back(std::move(h));
    }
  }
  mCloudsAdded += change.add.size();
  mPeakClouds = std::max(mPeakClouds, mHeld.size());
  mStreamMs =
    std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  if (mStreamUpdates++ > 0)
  {
    mMaxStreamMs = std::max(mMaxStreamMs, mStreamMs);
  }
}

// The render frame re-centred: everything kept in render coordinates is carried into the new
// frame, so that nothing moves in the world.
void FlownScene::rebase(const cloudlayer::RenderRebase& r)
{
  using namespace cloudlayer;
  const auto t0 = std::chrono::steady_clock::now();
  mClouds->RebaseClouds(r);
  for (HeldCloud& h : mHeld)
  {
    h.shaded.particles = rebaseParticles(h.shaded.particles, r);
    h.originM = r.applyToPoint(h.originM);
    h.shaded.light.directionToLight = r.applyToDirection(h.shaded.light.directionToLight);
    h.bounds = rebaseBox(h.bounds, r);
  }
  for (HazedObject& object : mObjects)
  {
    object.centre = r.applyToPoint(object.centre);
    object.rotation = r.rotation * object.rotation;
    vtkNew<vtkMatrix4x4> m;
    for (int i = 0; i < 3; ++i)
    {
      for (int j = 0; j < 3; ++j)
      {
        m->SetElement(i, j, object.rotation[j][i]); // glm is column-major
      }
    }
    object.actor->SetPosition(0.0, 0.0, 0.0);
    m->SetElement(0, 3, object.centre.x);
    m->SetElement(1, 3, object.centre.y);
    m->SetElement(2, 3, object.centre.z);
    object.actor->SetUserMatrix(m);
  }
  mEye = r.applyToPoint(mEye);
  mLightAtCamera.directionToLight = r.applyToDirection(mLightAtCamera.directionToLight);
  const glm::dvec3 toLight = mLightAtCamera.directionToLight;
  mLight->SetPosition(toLight.x, toLight.y, toLight.z);
  placeGround();
  const SceneSun sun = sunInRenderFrame();
  setSkyLights(SkyDomeLights{ sun.sunDir, sun.moonDir, sun.moonIlluminatedFraction,
                 mLights.observerAltitudeM },
    mLightAtCamera);
  applyExposure(mExposure);
  mRebaseMs =
    std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

// The ground grid's vertices on the ellipsoid at the scene's elevation, around the render
// origin: a flat plane would tilt by the frames' angle (0.18 degrees per 20 km) at a re-centre.
void FlownScene::placeGround()
{
  const cloudlayer::GeoFrame& frame = mOrigin->frame();
  vtkPoints* points = mGround->GetPoints();
  const double step = 2.0 * mGroundHalfM / double(GROUND_GRID - 1);
  for (int j = 0; j < GROUND_GRID; ++j)
  {
    for (int i = 0; i < GROUND_GRID; ++i)
    {
      const glm::dvec3 flat{ -mGroundHalfM + i * step, -mGroundHalfM + j * step, 0.0 };
      cloudlayer::GeodeticPosition g = frame.enuToGeodetic(flat);
      g.heightM = mScene.origin.heightM;
      const glm::dvec3 p = frame.geodeticToEnu(g);
      points->SetPoint(vtkIdType(j) * GROUND_GRID + i, p.x, p.y, p.z);
    }
  }
  points->Modified();
  mGround->Modified();
  mHazedFrom = glm::dvec3(std::nan(""), 0.0, 0.0);
}

void FlownScene::relight(const cloudlayer::UtcTime& utc)
{
  using namespace cloudlayer;
  const auto t0 = std::chrono::steady_clock::now();
  const double elevation = mScene.origin.heightM;
  const SunMoonPosition sky = sunAndMoonPosition(utc,
    GeodeticObserver{
      mScene.origin.latitudeDeg, normalizeLongitudeDeg(mScene.origin.longitudeDeg), elevation });
  mSceneSun = SceneSun{ sky.sun.enu, sky.moon.enu, sky.moonIlluminatedFraction };
  const SceneSun sun = sunInRenderFrame();
  mSunElevationDeg = sky.sun.elevationDeg;
  mUtc = utc;
  mLitSunDir = sky.sun.enu;

  // Every held cloud again, in the current render frame.
  std::vector<SceneCloud> sources;
  for (const HeldCloud& h : mHeld)
  {
    sources.push_back(h.shaded.source);
  }
  const std::vector<ShadedCloud> shaded = shadeSceneClouds(sources, *mOrigin, sun, mBudget);
  for (std::size_t k = 0; k < mHeld.size(); ++k)
  {
    mHeld[k].shaded = shaded[k];
    mHeld[k].originM = glm::dvec3(0.0);
    mHeld[k].bounds = fitBounds(shaded[k].particles);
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
  for (HeldCloud& h : mHeld)
  {
    h.airApplied = false;
  }
  if (!mCloudsVisible)
  {
    return;
  }
  for (HeldCloud& h : mHeld)
  {
    const int index = mClouds->AddCloud(h.shaded.particles, h.shaded.incident,
      h.shaded.eye.phase, h.shaded.light.directionToLight, h.originM);
    mClouds->SetCloudEyeSettings(index, h.shaded.eye);
    mClouds->SetCloudFade(index, h.fade);
  }
  hazeClouds(mEye);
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
  std::vector<cloudlayer::OrientedBox> bounds;
  bounds.reserve(mHeld.size());
  for (const HeldCloud& h : mHeld)
  {
    bounds.push_back(h.bounds);
  }
  return cloudlayer::flightSegmentAt(bounds, cameraPosition(simTimeS));
}

std::size_t FlownScene::particleCount() const
{
  return mClouds->GetNumberOfParticles();
}

} // namespace sim_demo
