#pragma once
// The placeholder scene of the foundation: a terrain stand-in, an aircraft stand-in and a few
// clouds (cumulus humilis, shaded on the CPU, drawn as splats by vtkCloudSplatPass), with a
// straight camera path through one of them. Later issues replace it with the real scene (#6)
// and the cloud layer (#7); sim_demo's commands stay.
#include <vector>

#include <glm/vec3.hpp>
#include <vtkActor.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>

#include "cloudlayer/Cloud.h"
#include "cloudlayer/FlightSegments.h"
#include "cloudlayer/vtk/vtkCloudSplatPass.h"

class vtkRenderWindow;

namespace sim_demo
{

/// A translucent sphere standing in for a cloud; its cloud bounds are the box around it.
struct PlaceholderBlob
{
  glm::dvec3 centre{ 0.0 };
  double radiusM = 0.0;
};

struct PlaceholderSettings
{
  int sphereResolution = 32;  ///< tessellation of the aircraft's fuselage (half of it), >= 4
  int terrainResolution = 96; ///< grid cells along each side of the terrain, >= 2
  /// Exposure of the cloud splats (vtkCloudSplatPass::SetExposure). The clouds have no ambient
  /// (sky) light yet and the sun is to the side of the path, where single scattering gives about
  /// 1 % of the sunlight: 40 makes them a light grey; toward the sun their rims clip.
  double cloudExposure = 40.0;
  /// Particles per cloud, >= 1. Splats cost fill: inside a cloud on llvmpipe the frame time
  /// grows with the particles' summed screen area (about the cube root of the count for a cloud
  /// of a given size), so the placeholder keeps them few.
  int cloudParticles = 800;
};

/// The camera path: straight and level at 80 m/s (the standard flyby's speed), starting
/// 600 m before the first blob's centre, so that 10 s of flight go outside -> approach -> inside.
struct PlaceholderPath
{
  static constexpr double SPEED_MPS = 80.0;
  glm::dvec3 start{ -600.0, 0.0, 1200.0 };
  glm::dvec3 direction{ 1.0, 0.0, 0.0 };

  glm::dvec3 cameraPosition(double simTimeS) const { return start + direction * (SPEED_MPS * simTimeS); }
};

class PlaceholderScene
{
public:
  PlaceholderScene(vtkRenderWindow* window, const PlaceholderSettings& settings);

  /// Places the camera and the aircraft for simulation time `simTimeS` (seconds).
  void update(double simTimeS);

  const std::vector<PlaceholderBlob>& blobs() const { return mBlobs; }
  /// The clouds' bounds (each cloud's fitted box, placed at its blob), as the segments see them.
  const std::vector<cloudlayer::OrientedBox>& bounds() const { return mBounds; }
  vtkCloudSplatPass* clouds() const { return mClouds; }
  /// Particles over all clouds.
  std::size_t particleCount() const;
  const PlaceholderPath& path() const { return mPath; }
  /// The flight segment at `simTimeS`, from the camera's distance to the blobs' bounds.
  cloudlayer::FlightSegment segmentAt(double simTimeS) const;
  vtkRenderer* renderer() const { return mRenderer; }

private:
  PlaceholderPath mPath;
  std::vector<PlaceholderBlob> mBlobs;
  std::vector<cloudlayer::OrientedBox> mBounds;
  vtkSmartPointer<vtkRenderer> mRenderer;
  std::vector<vtkSmartPointer<vtkActor>> mAircraft;
  vtkSmartPointer<vtkCloudSplatPass> mClouds;
};

} // namespace sim_demo
