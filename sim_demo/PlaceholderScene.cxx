#include "PlaceholderScene.h"

#include <algorithm>
#include <cmath>

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkCubeSource.h>
#include <vtkCylinderSource.h>
#include <vtkLight.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkPolyDataNormals.h>
#include <vtkProperty.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkUnsignedCharArray.h>

#include "cloudlayer/CloudBuilder.h"
#include "cloudlayer/ForwardScattering.h"
#include "cloudlayer/vtk/vtkCloudSplatPass.h"

namespace sim_demo
{

namespace
{
constexpr double TERRAIN_HALF_SIZE_M = 10000.0;

double terrainHeightM(double x, double y)
{
  return 60.0 * std::sin(x / 1500.0) * std::cos(y / 1100.0) + 25.0 * std::sin((x + y) / 430.0);
}

vtkSmartPointer<vtkActor> makeTerrain(int resolution)
{
  const int n = std::max(2, resolution) + 1;
  vtkNew<vtkPoints> points;
  vtkNew<vtkUnsignedCharArray> colours;
  colours->SetNumberOfComponents(3);
  colours->SetName("colour");
  for (int j = 0; j < n; ++j)
  {
    for (int i = 0; i < n; ++i)
    {
      const double x = -TERRAIN_HALF_SIZE_M + 2.0 * TERRAIN_HALF_SIZE_M * i / (n - 1);
      const double y = -TERRAIN_HALF_SIZE_M + 2.0 * TERRAIN_HALF_SIZE_M * j / (n - 1);
      const double z = terrainHeightM(x, y);
      points->InsertNextPoint(x, y, z);
      const double t = std::clamp((z + 85.0) / 170.0, 0.0, 1.0); // low green -> high brown
      const unsigned char rgb[3] = { static_cast<unsigned char>(60 + 80 * t),
        static_cast<unsigned char>(110 - 20 * t), static_cast<unsigned char>(50 + 10 * t) };
      colours->InsertNextTypedTuple(rgb);
    }
  }
  vtkNew<vtkCellArray> cells;
  for (int j = 0; j + 1 < n; ++j)
  {
    for (int i = 0; i + 1 < n; ++i)
    {
      const vtkIdType quad[4] = { j * n + i, j * n + i + 1, (j + 1) * n + i + 1, (j + 1) * n + i };
      cells->InsertNextCell(4, quad);
    }
  }
  vtkNew<vtkPolyData> grid;
  grid->SetPoints(points);
  grid->SetPolys(cells);
  grid->GetPointData()->SetScalars(colours);
  vtkNew<vtkPolyDataNormals> normals;
  normals->SetInputData(grid);
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(normals->GetOutputPort());
  mapper->SetColorModeToDirectScalars();
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  return actor;
}

vtkSmartPointer<vtkActor> makePart(vtkPolyDataMapper* mapper, double grey)
{
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  actor->GetProperty()->SetColor(grey, grey, grey * 1.03);
  actor->GetProperty()->SetSpecular(0.3);
  actor->GetProperty()->SetAmbient(0.35);
  return actor;
}

// The same direction as the scene's light: from the scene toward the sun.
const glm::dvec3 DIRECTION_TO_SUN{ 0.4, -0.5, 1.0 };

// A cumulus humilis scaled so that its bounding sphere has the blob's radius, centred on it,
// shaded for the sun (pass 1 on the CPU) and added to the splat pass; returns its bounds there.
cloudlayer::OrientedBox addCloud(vtkCloudSplatPass* clouds, const PlaceholderBlob& blob,
  std::uint64_t seed, int particleCount)
{
  cloudlayer::CloudBuildOptions options;
  options.type = cloudlayer::CloudType::CumulusHumilis;
  options.seed = seed;
  options.particleCount = std::size_t(std::max(1, particleCount));
  const double unitRadius = cloudlayer::fitBounds(cloudlayer::buildCloud(options)).boundingRadiusM();
  options.sizeScale = std::clamp(blob.radiusM / unitRadius, 0.01, 100.0);
  const cloudlayer::Particles particles = cloudlayer::buildCloud(options);
  const cloudlayer::OrientedBox bounds = cloudlayer::fitBounds(particles);
  const cloudlayer::ForwardScatteringSettings settings;
  const auto shading = cloudlayer::computeForwardScattering(particles, DIRECTION_TO_SUN, settings);
  clouds->AddCloud(particles, shading.incident, settings.phase, DIRECTION_TO_SUN,
    blob.centre - bounds.centre);
  cloudlayer::OrientedBox placed = bounds;
  placed.centre = blob.centre;
  return placed;
}
} // namespace

PlaceholderScene::PlaceholderScene(vtkRenderWindow* window, const PlaceholderSettings& settings)
{
  mRenderer = vtkSmartPointer<vtkRenderer>::New();
  mRenderer->GradientBackgroundOn();
  mRenderer->SetBackground(0.72, 0.80, 0.90);  // horizon
  mRenderer->SetBackground2(0.28, 0.45, 0.74); // zenith
  mRenderer->AutomaticLightCreationOff();
  vtkNew<vtkLight> sun;
  sun->SetLightTypeToSceneLight();
  sun->SetPositional(false);
  sun->SetPosition(DIRECTION_TO_SUN.x, DIRECTION_TO_SUN.y, DIRECTION_TO_SUN.z);
  sun->SetFocalPoint(0.0, 0.0, 0.0);
  sun->SetIntensity(1.0);
  mRenderer->AddLight(sun);
  mRenderer->SetAmbient(0.35, 0.35, 0.38);
  window->AddRenderer(mRenderer);

  mRenderer->AddActor(makeTerrain(settings.terrainResolution));

  // Aircraft stand-in: fuselage along +x, wings, tail (metres).
  vtkNew<vtkCylinderSource> fuselage;
  fuselage->SetRadius(1.6);
  fuselage->SetHeight(30.0);
  fuselage->SetResolution(std::max(4, settings.sphereResolution / 2));
  vtkNew<vtkPolyDataMapper> fuselageMapper;
  fuselageMapper->SetInputConnection(fuselage->GetOutputPort());
  vtkNew<vtkCubeSource> wing;
  wing->SetXLength(4.0);
  wing->SetYLength(32.0);
  wing->SetZLength(0.5);
  vtkNew<vtkPolyDataMapper> wingMapper;
  wingMapper->SetInputConnection(wing->GetOutputPort());
  vtkNew<vtkCubeSource> fin;
  fin->SetXLength(3.0);
  fin->SetYLength(0.4);
  fin->SetZLength(5.0);
  vtkNew<vtkPolyDataMapper> finMapper;
  finMapper->SetInputConnection(fin->GetOutputPort());
  auto body = makePart(fuselageMapper, 0.85);
  body->SetOrientation(0.0, 0.0, 90.0); // the cylinder's axis is y; turn it to x
  mAircraft = { body, makePart(wingMapper, 0.75), makePart(finMapper, 0.7) };
  for (auto& part : mAircraft)
  {
    mRenderer->AddActor(part);
  }

  // Where the clouds are: the first one is on the camera path.
  mBlobs = {
    { { 0.0, 0.0, 1200.0 }, 180.0 },
    { { 450.0, 380.0, 1260.0 }, 220.0 },
    { { -300.0, -420.0, 1180.0 }, 160.0 },
    { { 950.0, -160.0, 1230.0 }, 250.0 },
    { { 1600.0, 520.0, 1300.0 }, 300.0 },
    { { 650.0, 850.0, 1200.0 }, 200.0 },
    { { -900.0, 650.0, 1220.0 }, 260.0 },
    { { 1250.0, -750.0, 1190.0 }, 210.0 },
  };
  mClouds = vtkSmartPointer<vtkCloudSplatPass>::New();
  mClouds->SetExposure(settings.cloudExposure);
  for (std::size_t i = 0; i < mBlobs.size(); ++i)
  {
    mBounds.push_back(addCloud(mClouds, mBlobs[i], 101 + i, settings.cloudParticles));
  }
  mClouds->InstallInto(mRenderer);
  update(0.0);
}

void PlaceholderScene::update(double simTimeS)
{
  const glm::dvec3 eye = mPath.cameraPosition(simTimeS);
  const glm::dvec3 aircraft = eye + mPath.direction * 70.0 + glm::dvec3(0.0, 4.0, -6.0);
  mAircraft[0]->SetPosition(aircraft.x, aircraft.y, aircraft.z);
  mAircraft[1]->SetPosition(aircraft.x + 1.0, aircraft.y, aircraft.z);
  mAircraft[2]->SetPosition(aircraft.x - 13.0, aircraft.y, aircraft.z + 2.5);

  vtkCamera* camera = mRenderer->GetActiveCamera();
  camera->SetPosition(eye.x, eye.y, eye.z);
  const glm::dvec3 focus = eye + mPath.direction * 100.0 + glm::dvec3(0.0, 0.0, -8.0);
  camera->SetFocalPoint(focus.x, focus.y, focus.z);
  camera->SetViewUp(0.0, 0.0, 1.0);
  camera->SetViewAngle(60.0);
  // The terrain spans 20 km: keep the near plane at 1 m, as a flight scene would.
  camera->SetClippingRange(1.0, 30000.0);
}

std::size_t PlaceholderScene::particleCount() const
{
  return mClouds->GetNumberOfParticles();
}

cloudlayer::FlightSegment PlaceholderScene::segmentAt(double simTimeS) const
{
  return cloudlayer::flightSegmentAt(mBounds, mPath.cameraPosition(simTimeS));
}

} // namespace sim_demo
