#pragma once
// The placeholder scene of the foundation: a terrain stand-in, an aircraft stand-in and a few
// translucent blobs where clouds will be, with a straight camera path through one blob. Later
// issues replace it with the real scene (#6) and clouds (#3, #7); sim_demo's commands stay.
#include <vector>

#include <glm/vec3.hpp>
#include <vtkActor.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>

#include "cloudlayer/Cloud.h"
#include "cloudlayer/FlightSegments.h"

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
  int sphereResolution = 32;  ///< theta and phi resolution of the blobs, >= 4
  int terrainResolution = 96; ///< grid cells along each side of the terrain, >= 2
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
  /// The blobs' cloud bounds (axis-aligned cubes around the spheres), as the segments see them.
  const std::vector<cloudlayer::OrientedBox>& bounds() const { return mBounds; }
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
};

} // namespace sim_demo
