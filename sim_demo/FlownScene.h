#pragma once
// A scene file (cloudlayer/SceneFile.h) made into a VTK scene for `sim_demo run SCENE`: its
// weather's clouds around the camera track (cloudlayer/SceneClouds.h) drawn by vtkCloudLayerPass
// (impostors, splats for the clouds the camera is in or near; FlownSceneOptions::cloudMode),
// a flat ground at the scene's elevation, its objects as boxes and spheres, the sky behind them
// per pixel from SkyModel with the sun's and moon's discs (SkyDome.h, drawn by
// cloudlayer::vtk::SkyBackground), aerial perspective on the clouds (EyeScatteringSettings'
// air, per cloud, for the current eye), the ground (GroundHaze.h, per vertex) and the objects,
// the camera fixed or flying the scene's path, and one exposure for everything: metered from a
// rendered frame (FrameMetering.h), starting from ToneMapping.h's autoExposure for the light at
// the camera.
//
// Clouds are streamed around the camera (CloudStreaming.h): each DEFAULT_STREAM_STEP_M of travel
// the cells entering the draw radius are built and shaded, those leaving the keep radius are
// dropped. A flown path re-centres the render frame (FloatingOrigin.h, pinned at the ground's
// height so that z stays the height above the ground) every recentreDistanceM; every actor is
// carried into the new frame (clouds by vtkCloudLayerPass::RebaseClouds, keeping their
// impostors; the objects; the ground, which lies on the ellipsoid so that it is the same surface
// in every frame; the sun and moon of the sky), so the picture does not jump.
//
// Lighting is computed at the scene's UTC start (the sun moves 0.25 degrees a minute of
// simulated time; the default runs fly 10 s), or again for another time by relight() (`sim_demo
// view`'s time-of-day keys); the clouds are placed at the field's time 0 (they do not drift).
#include <cmath>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <glm/vec3.hpp>
#include <vtkActor.h>
#include <vtkLight.h>
#include <vtkPolyData.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkRenderWindow.h>
#include <vtkSmartPointer.h>
#include <vtkWeakPointer.h>

#include "cloudlayer/AerialPerspective.h"
#include "cloudlayer/Cloud.h"
#include "cloudlayer/CloudLight.h"
#include "cloudlayer/CloudStreaming.h"
#include "cloudlayer/FlightPath.h"
#include "cloudlayer/FlightSegments.h"
#include "cloudlayer/FloatingOrigin.h"
#include "cloudlayer/SceneClouds.h"
#include "cloudlayer/SceneFile.h"
#include "cloudlayer/GroundHaze.h"
#include "cloudlayer/SkyDome.h"
#include "cloudlayer/vtk/SkyBackground.h"
#include "cloudlayer/CloudPassSettings.h"
#include "cloudlayer/vtk/vtkCloudLayerPass.h"
#include "cloudlayer/vtk/vtkDepthPartitionPass.h"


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
  /// Seconds of the scene that are flown (a run of fewer frames than the scene's duration).
  /// Kept for callers; the clouds are streamed around the camera (CloudStreaming.h) instead.
  std::optional<double> flownSpanS;
  /// Meter the exposure from rendered frames (FrameMetering.h; two renders at construction).
  /// Off: autoExposure alone (the light at the camera), as before the sky work.
  bool meterExposure = true;
  /// How vtkCloudLayerPass draws the clouds (CloudPassSettings::mode; its other settings are the
  /// pass's defaults): auto (impostors, splats near and in clouds), splats (every cloud as
  /// splats, the reference) or impostors.
  cloudlayer::CloudPassMode cloudMode = cloudlayer::CloudPassMode::Auto;
  /// Distance (metres) from the render origin beyond which a flown path re-centres it
  /// (FloatingOrigin.h; in (0, MAX_RECENTRE_DISTANCE_M]): float spacing at 20 km is 2 mm.
  double recentreDistanceM = 20000.0;
  /// Travel (metres) between two streaming updates of the clouds (> 0).
  double streamStepM = cloudlayer::DEFAULT_STREAM_STEP_M;
};

/// The frame is linear (exposure x radiance, clamped, as vtkCloudLayerPass composites it); the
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

  /// Places the camera for simulation time `simTimeS` (seconds from the scene's start), and
  /// hazes the clouds (and, when the eye has moved far enough, the ground) for it.
  void update(double simTimeS);
  /// The scene's camera (fixed, or on the path) at `simTimeS`; may re-centre a path's render
  /// frame as update() does.
  CameraPose cameraPose(double simTimeS) const { return poseAt(simTimeS); }
  /// Re-centres the render frame when `eyeRenderM` (render frame, metres) is further than the
  /// re-centre distance from its origin, carrying every actor into the new frame; returns the
  /// old-to-new transform then, for a caller that keeps positions in render coordinates (a
  /// free-flying camera: carry it before placeCamera). update() does this for the path.
  std::optional<cloudlayer::RenderRebase> recentreAround(const glm::dvec3& eyeRenderM);
  /// Puts the camera at `pose` (a free-flying camera's), hazing for it as update() does, with
  /// update()'s view angle and clipping range.
  void placeCamera(const CameraPose& pose);
  /// Lights the scene for `utc` instead: sun and moon, pass 1 of every cloud again
  /// (shadeSceneClouds: CPU work, lastShadingMs()), the sky and haze (setSkyLights), the
  /// exposure (autoExposure, then metered from the window when the options meter).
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
  /// Wall time (ms) of the last cloud shading (at construction) or re-light (all of relight).
  double lastShadingMs() const { return mShadingMs; }
  /// Seconds the scene's path lasts (0 without a path).
  double pathDurationS() const;
  /// Renders `window` and sets the exposure from the frame (FrameMetering.h): twice, the second
  /// at the first's result (a clipped pixel reads as 1). Returns the exposure.
  double meterExposure(vtkRenderWindow* window);
  /// New sun and moon for the sky and the haze (a re-light): rebuilds the sky dome and its
  /// texture, the ground's haze table and the objects' air for the current eye, with `atCamera`
  /// the light on the ground and objects. Keeps the exposure: call applyExposure or
  /// meterExposure after, which also re-colours the ground and objects.
  void setSkyLights(const cloudlayer::SkyDomeLights& lights, const cloudlayer::CloudLight& atCamera);
  /// Everything that depends on the exposure: the sky texture, the ground, objects, clouds.
  void applyExposure(double exposure);
  /// The camera position (render frame, metres) at `simTimeS`.
  glm::dvec3 cameraPosition(double simTimeS) const;
  cloudlayer::FlightSegment segmentAt(double simTimeS) const;

  /// The cloud pass's mode (FlownSceneOptions::cloudMode at construction).
  void setCloudMode(cloudlayer::CloudPassMode mode);
  cloudlayer::CloudPassMode cloudMode() const;

  vtkCloudLayerPass* clouds() const { return mClouds; }
  vtkRenderer* renderer() const { return mRenderer; }
  /// Clouds in the pass (held, and leaving ones still fading out).
  std::size_t cloudCount() const { return mHeld.size(); }
  /// How often the render frame re-centred, and the clouds streamed so far.
  std::uint64_t rebaseCount() const { return mOrigin->rebaseCount(); }
  std::size_t cloudsAdded() const { return mCloudsAdded; }
  std::size_t cloudsDropped() const { return mCloudsDropped; }
  /// The most clouds held at once so far.
  std::size_t peakCloudCount() const { return mPeakClouds; }
  /// Wall time (ms) of the last streaming update that built clouds, and of the last re-centre.
  double lastStreamMs() const { return mStreamMs; }
  /// The slowest streaming update after the first (the first is part of the construction).
  double maxStreamMs() const { return mMaxStreamMs; }
  double lastRebaseMs() const { return mRebaseMs; }
  /// The held clouds' keys (CloudStreaming.h), in the pass's order, without the ones fading out.
  std::vector<cloudlayer::CloudKey> heldCloudKeys() const;
  std::size_t particleCount() const;
  double exposure() const { return mExposure; }
  /// autoExposure for the light at the camera (times exposureScale): the metering's start.
  double lightExposure() const { return mLightExposure; }
  /// CPU time of the sky update (ms): the dome's table, and the six cube faces' radiance.
  double skyTableMs() const { return mSkyTableMs; }
  double skyFacesMs() const { return mSkyFacesMs; }
  double sunElevationDeg() const { return mSunElevationDeg; }
  const std::string& lightSource() const { return mLightSource; }
  bool fliesPath() const { return mPath != nullptr; }

private:
  using Pose = CameraPose;
  Pose poseAt(double simTimeS) const;
  void addClouds();
  void hazeClouds(const glm::dvec3& eye);
  void hazeGround(const glm::dvec3& eye);
  void streamClouds(const glm::dvec3& eye);
  void fadeClouds();
  void rebase(const cloudlayer::RenderRebase& rebase);
  void placeGround();
  /// The scene's sun and moon (its origin's ENU) carried into the current render frame.
  cloudlayer::SceneSun sunInRenderFrame() const;

  struct HazedObject
  {
    vtkSmartPointer<vtkProperty> property;
    glm::dvec3 albedo;
    glm::dvec3 centre;
    cloudlayer::AerialPerspective air;
    vtkSmartPointer<vtkActor> actor;
    glm::dmat3 rotation{ 1.0 }; // object axes in the render frame
  };

  // A cloud the scene holds (the pass's cloud of the same index while clouds are visible).
  struct HeldCloud
  {
    cloudlayer::CloudKey key;
    cloudlayer::ShadedCloud shaded; // particles in its own frame, at originM
    glm::dvec3 originM{ 0.0 };      // render frame
    cloudlayer::OrientedBox bounds; // render frame
    cloudlayer::EyeScatteringSettings applied; // the air it was last given
    bool airApplied = false;
    double fade = 1.0;    // nextStreamFade: entering clouds fade in, leaving ones out
    bool leaving = false; // dropped by the streaming; removed when faded out
  };

  cloudlayer::Scene mScene;
  std::unique_ptr<cloudlayer::FlightPath> mPath;
  mutable std::unique_ptr<cloudlayer::FloatingOrigin> mOrigin;
  vtkWeakPointer<vtkRenderWindow> mWindow;
  vtkSmartPointer<vtkRenderer> mRenderer;
  vtkSmartPointer<vtkCloudLayerPass> mClouds;
  // Depth partitions around the renderer's steps: the far plane reaches past 100 km with a 1 m
  // near plane (vtkDepthPartitionPass.h).
  vtkSmartPointer<vtkDepthPartitionPass> mDepth;
  std::vector<HeldCloud> mHeld;
  std::vector<cloudlayer::CloudField> mFields;
  glm::dvec3 mStreamedFrom{ std::nan(""), 0.0, 0.0 }; // ECEF of the last streaming update
  double mStreamStepM = cloudlayer::DEFAULT_STREAM_STEP_M;
  std::size_t mCloudsAdded = 0;
  std::size_t mCloudsDropped = 0;
  std::size_t mPeakClouds = 0;
  double mStreamMs = 0.0;
  double mMaxStreamMs = 0.0;
  int mStreamUpdates = 0;
  double mRebaseMs = 0.0;
  double mGroundHalfM = 0.0;
  cloudlayer::SceneSun mSceneSun; // the scene origin's ENU
  cloudlayer::SkyDomeLights mLights;
  cloudlayer::CloudLight mLightAtCamera;
  std::unique_ptr<cloudlayer::SkyDome> mDome;
  std::unique_ptr<cloudlayer::vtk::SkyBackground> mSky;
  vtkSmartPointer<vtkPolyData> mGround;
  std::unique_ptr<cloudlayer::GroundHaze> mGroundHaze;
  std::vector<HazedObject> mObjects;
  glm::dvec3 mEye{ 0.0 };
  glm::dvec3 mHazedFrom{ std::nan(""), 0.0, 0.0 }; // eye position the ground was hazed for
  double mGroundHazeRangeM = 0.0;
  double mCloudGain = 1.0;
  double mExposureScale = 1.0;
  double mLightExposure = 1.0;
  double mSkyTableMs = 0.0;
  double mSkyFacesMs = 0.0;
  double mExposure = 1.0;
  double mSunElevationDeg = 0.0;
  double mFarM = 30000.0;
  std::string mLightSource;
  cloudlayer::SceneCloudBudget mBudget;
  vtkSmartPointer<vtkLight> mLight;
  cloudlayer::UtcTime mUtc;
  glm::dvec3 mLitSunDir{ 0.0, 0.0, 1.0 };
  double mCameraAltitude = 0.0;
  double mShadingMs = 0.0;
  bool mMeterExposure = true;
  bool mCloudsVisible = true;
};

} // namespace sim_demo
