#pragma once
// A scene file (cloudlayer/SceneFile.h) made into a VTK scene for `sim_demo run SCENE`: its
// weather's clouds around the camera track (cloudlayer/SceneClouds.h) drawn by vtkCloudSplatPass,
// a flat ground at the scene's elevation, its objects as boxes and spheres, a sky gradient from
// SkyModel at the zenith and the horizon, the camera fixed or flying the scene's path, and one
// exposure for everything (ToneMapping.h's autoExposure for the light at the camera).
//
// Lighting is computed at the scene's UTC start (the sun moves 0.25 degrees a minute of
// simulated time; the default runs fly 10 s), or again for another time by relight() (`sim_demo
// view`'s time-of-day keys); the clouds are placed at the field's time 0 (they do not drift).
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <glm/vec3.hpp>
#include <vtkActor.h>
#include <vtkLight.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>

#include "cloudlayer/Cloud.h"
#include "cloudlayer/FlightPath.h"
#include "cloudlayer/FlightSegments.h"
#include "cloudlayer/FloatingOrigin.h"
#include "cloudlayer/SceneClouds.h"
#include "cloudlayer/SceneFile.h"
#include "cloudlayer/vtk/vtkCloudSplatPass.h"

class vtkRenderWindow;

namespace sim_demo
{

struct FlownSceneOptions
{
  cloudlayer::SceneCloudBudget budget;
  /// Overrides the scene's UTC start (the light), when set.
  std::optional<cloudlayer::UtcTime> utc;
  /// Multiplies the automatic exposure (1: as chosen).
  double exposureScale = 1.0;
  /// Multiplies the clouds' exposure only (1: the automatic exposure alone). The higher
  /// scattering orders and the sky's ambient are drawn by the eye pass (sceneEyeSettings), so no
  /// by-eye gain is needed.
  double cloudGain = 1.0;
  /// Seconds of the scene that are flown (a run of fewer frames than the scene's duration): the
  /// clouds are chosen along that part of the path only. Unset: the scene's duration.
  std::optional<double> flownSpanS;
};

/// The frame is linear (exposure x radiance, clamped, as vtkCloudSplatPass composites it); the
/// PNGs get the sRGB transfer (SrgbTransfer.h) on read-back, code by code.
void encodeSrgbInPlace(std::vector<std::uint8_t>& linearCodes);

class FlownScene
{
public:
  FlownScene(const cloudlayer::Scene& scene,
    vtkRenderWindow* window,
    const FlownSceneOptions& options);
  ~FlownScene();

  struct CameraPose
  {
    glm::dvec3 position; ///< render frame (metres)
    glm::dvec3 forward;  ///< unit
    glm::dvec3 up;       ///< unit, across forward
  };

  /// Places the camera for simulation time `simTimeS` (seconds from the scene's start).
  void update(double simTimeS);
  /// The scene's camera (fixed, or on the path) at `simTimeS`; may re-centre a path's render
  /// frame as update() does.
  CameraPose cameraPose(double simTimeS) const { return poseAt(simTimeS); }
  /// Puts the camera at `pose` (a free-flying camera's), with the view angle and clipping range
  /// update() uses.
  void placeCamera(const CameraPose& pose);
  /// Lights the scene for `utc` instead: sun and moon, the sky gradient, the surfaces, the
  /// exposure, and pass 1 of every cloud again (shadeSceneClouds: CPU work, lastShadingMs()).
  void relight(const cloudlayer::UtcTime& utc);
  /// The time the scene is lit for.
  const cloudlayer::UtcTime& utc() const { return mUtc; }
  /// The direction to the sun (local ENU at the scene's origin, unit) at `utc`, and the one the
  /// scene is lit for: what ReshadeRule.h's needsReshade compares.
  glm::dvec3 sunDirection(const cloudlayer::UtcTime& utc) const;
  const glm::dvec3& litSunDirection() const { return mLitSunDir; }
  /// The scene's time rate (simulated seconds per second of flight, SceneFile.h).
  double timeRate() const { return mScene.timeRate; }
  /// Draws the clouds (default) or not.
  void setCloudsVisible(bool visible);
  bool cloudsVisible() const { return mCloudsVisible; }
  /// Wall time (ms) of the last lighting (at construction or relight), cloud shading included.
  double lastShadingMs() const { return mShadingMs; }
  /// Seconds the scene's path lasts (0 without a path).
  double pathDurationS() const;
  /// The camera position (render frame, metres) at `simTimeS`.
  glm::dvec3 cameraPosition(double simTimeS) const;
  cloudlayer::FlightSegment segmentAt(double simTimeS) const;

  vtkCloudSplatPass* clouds() const { return mClouds; }
  vtkRenderer* renderer() const { return mRenderer; }
  std::size_t cloudCount() const { return mShaded; }
  std::size_t particleCount() const;
  double exposure() const { return mExposure; }
  double sunElevationDeg() const { return mSunElevationDeg; }
  const std::string& lightSource() const { return mLightSource; }
  bool fliesPath() const { return mPath != nullptr; }

private:
  using Pose = CameraPose;
  struct Surface
  {
    vtkSmartPointer<vtkActor> actor;
    glm::dvec3 albedo;
  };
  Pose poseAt(double simTimeS) const;
  void applyLight(const cloudlayer::UtcTime& utc);
  void addClouds();

  cloudlayer::Scene mScene;
  std::unique_ptr<cloudlayer::FlightPath> mPath;
  mutable std::unique_ptr<cloudlayer::FloatingOrigin> mOrigin;
  vtkSmartPointer<vtkRenderer> mRenderer;
  vtkSmartPointer<vtkCloudSplatPass> mClouds;
  std::vector<cloudlayer::OrientedBox> mBounds;
  std::size_t mShaded = 0;
  double mExposure = 1.0;
  double mSunElevationDeg = 0.0;
  double mFarM = 30000.0;
  std::string mLightSource;
  // Lighting inputs kept for relight().
  std::vector<cloudlayer::SceneCloud> mChosen;
  std::vector<cloudlayer::ShadedCloud> mShadedClouds;
  cloudlayer::SceneCloudBudget mBudget;
  std::unique_ptr<cloudlayer::FloatingOrigin> mShadeOrigin;
  vtkSmartPointer<vtkLight> mLight;
  std::vector<Surface> mSurfaces;
  cloudlayer::UtcTime mUtc;
  glm::dvec3 mHorizonDir{ 0.0, 1.0, 0.0 };
  glm::dvec3 mLitSunDir{ 0.0, 0.0, 1.0 };
  double mCameraAltitude = 0.0;
  double mExposureScale = 1.0;
  double mCloudGain = 1.0;
  double mShadingMs = 0.0;
  bool mCloudsVisible = true;
};

} // namespace sim_demo
