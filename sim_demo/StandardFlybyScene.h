#pragma once
// The standard flyby of CONTRACTS.md §8 as a benchmark scene (BenchHarness.h), and the far field
// of issue #7 flown the same way.
//
// A FlybyField is made once per suite and shared by the cases that fly it (the shading is the
// costly part, and two cases must see the same clouds): the field's clouds from their weather
// layer (cloudlayer/BenchFields.h, CloudField), built at the field's particle count, lit by a
// fixed sun (CloudLight.h), shaded on the CPU once through shadeSceneClouds (SceneClouds.h: the
// shadow map of the other clouds, then ForwardScattering per cloud) with the eye settings of the
// flown scenes (sceneEyeSettings: the octaves and the sky ambient); their bounds (fitBounds of
// the render particles); the flight (planStandardFlyby on those bounds, or the far-field flight);
// the exposure (autoExposure for the light at the pass's altitude) and the sky's two colours.
//
// The render frame is the local ENU frame of BENCH_FIELD_ORIGIN (a FloatingOrigin that never
// re-centres: the flights stay within 6 km of the origin, where a float resolves 0.5 mm), so the
// bounds the plan and the segments use are the ones drawn.
//
// A StandardFlybyScene draws a FlybyField in a window: the sky gradient, a flat ground at 0 m
// MSL, and the clouds through the chosen pass; the camera flies the field's path (60 degrees
// vertical field of view, near plane 1 m), and segmentAt is flightSegmentAt on the same bounds
// at the same time.
#include <memory>
#include <string>
#include <vector>

#include <glm/vec3.hpp>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>

#include "cloudlayer/BenchFields.h"
#include "cloudlayer/Cloud.h"
#include "cloudlayer/CloudLight.h"
#include "cloudlayer/CloudPassSettings.h"
#include "cloudlayer/FlightPath.h"
#include "cloudlayer/FloatingOrigin.h"
#include "cloudlayer/SceneClouds.h"

#include "BenchHarness.h"

class vtkCloudLayerPass;
class vtkCloudSplatPass;
class vtkRenderWindow;

namespace sim_demo
{

/// A shaded field and its flight, shared (read-only) by the cases that fly it.
struct FlybyField
{
  std::string name;
  std::vector<cloudlayer::ShadedCloud> clouds; ///< render frame (local ENU of the origin)
  std::vector<cloudlayer::OrientedBox> bounds; ///< fitBounds of each cloud's render particles
  std::vector<cloudlayer::Waypoint> flight;
  cloudlayer::CloudLight cameraLight; ///< the light at the flight's start altitude
  double exposure = 1.0;
  glm::dvec3 skyZenith{ 0.0 };  ///< frame values (exposure x radiance, clamped)
  glm::dvec3 skyHorizon{ 0.0 };
  double farM = 30000.0;        ///< the far plane: past the farthest cloud and the ground's edge
  double groundHalfM = 0.0;     ///< half the side of the ground square
  double buildSeconds = 0.0;    ///< wall time to build, shade and plan (one thread)
  double shadingMs = 0.0;       ///< of which the shading (shadeSceneClouds)
  long long particles = 0;
};

/// The standard flyby's field (BenchFields.h) over the square of half side `halfSideM` and
/// planStandardFlyby on its bounds.
std::shared_ptr<const FlybyField> makeStandardFlybyField(
  double halfSideM = cloudlayer::STANDARD_FLYBY_HALF_SIDE_M);
/// The far field (BenchFields.h) and the far-field flight of `durationS` seconds.
std::shared_ptr<const FlybyField> makeFarField(double durationS);

/// Which pass draws the clouds.
enum class FlybyRenderer
{
  Splats, ///< vtkCloudSplatPass: every cloud as direct splats, full resolution (the reference)
  Layer,  ///< vtkCloudLayerPass with its default settings (impostors, fly-through splats)
};

class StandardFlybyScene : public BenchScene
{
public:
  /// `frameSeconds`: the simulation step of one frame (> 0), the layer pass's FrameSeconds (its
  /// cross-fades follow simulation time, not the wall clock); `passSettings` the layer pass's.
  StandardFlybyScene(vtkRenderWindow* window, std::shared_ptr<const FlybyField> field,
    FlybyRenderer renderer, double frameSeconds,
    const cloudlayer::CloudPassSettings& passSettings = {});
  ~StandardFlybyScene() override;

  void update(double simTimeS) override;
  cloudlayer::FlightSegment segmentAt(double simTimeS) const override;
  int clouds() const override { return static_cast<int>(mField->clouds.size()); }
  long long particles() const override { return mField->particles; }
  nlohmann::ordered_json counters() const override;
  bool framesAreLinear() const override { return true; }
  nlohmann::ordered_json describe() const override;

  /// The camera position (render frame, metres) at `simTimeS`.
  glm::dvec3 cameraPosition(double simTimeS) const;

private:
  std::shared_ptr<const FlybyField> mField;
  FlybyRenderer mRendererKind;
  cloudlayer::FlightPath mPath;
  cloudlayer::FloatingOrigin mOrigin;
  vtkSmartPointer<vtkRenderer> mRenderer;
  vtkSmartPointer<vtkCloudSplatPass> mSplats;
  vtkSmartPointer<vtkCloudLayerPass> mLayer;
  std::size_t mSortsBeforeFrame = 0;
};

} // namespace sim_demo
