#pragma once
// Scene files (`config/scenes/*.toml`, format in config/README.md, CONTRACTS.md §1): where and
// when a flight happens (origin, airport elevation, UTC start, fixed step, time rate, duration),
// its weather (a weather file by name, inline layers, or a METAR), the objects clouds split
// around, the camera or a flight path file (config/paths/, read by the flight-path code), the
// render settings (`render.backend`, size) and the effect switches. Every value is checked by
// ConfigReader; bad input throws InputError `FILE:LINE:COL: error: KEY.PATH: expected ...`.
#include <array>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "cloudlayer/ConfigReader.h"
#include "cloudlayer/GeoFrame.h"
#include "cloudlayer/UtcTime.h"
#include "cloudlayer/Weather.h"

namespace cloudlayer
{

/// An object in the scene, in the local east-north-up frame at the origin (metres).
struct SceneObject
{
  enum class Shape
  {
    Box,
    Sphere,
  };
  std::string name;
  Shape shape = Shape::Box;
  std::array<double, 3> centreEnuM{};
  std::array<double, 3> sizeM{}; ///< box: full extents east, north, up (each > 0)
  double radiusM = 0.0;          ///< sphere, > 0
};

/// A fixed camera (when the scene flies no path), local ENU metres.
struct SceneCamera
{
  std::array<double, 3> positionEnuM{};
  std::array<double, 3> targetEnuM{};
  double fovDeg = 60.0; ///< vertical field of view, in (0, 180)
};

/// Which effects a run uses; all on by default (`sim_demo explain` gives the reasons).
struct SceneEffects
{
  bool impostors = true;                 ///< dynamic impostors for distant clouds
  bool splitClouds = true;               ///< split a cloud's impostor around objects inside it
  bool multipleForwardScattering = true; ///< the precomputed light through each cloud
  bool haze = true;                      ///< aerial perspective from the visibility
};

struct SceneRender
{
  /// `render.backend`: "egl", "osmesa", "x" or "auto" (CONTRACTS.md §2), std::nullopt when the
  /// scene does not say.
  std::optional<std::string> backend;
  int width = 1280;
  int height = 720;
};

struct Scene
{
  std::optional<std::string> description;
  /// The local frame's origin; its height is the airport elevation (metres MSL, as ellipsoidal
  /// height, see GeoFrame.h).
  GeodeticPosition origin;
  UtcTime utcStart;
  double stepS = 1.0 / 30.0; ///< fixed simulation step (seconds), in (0, 10]
  double timeRate = 1.0;   ///< simulated seconds per step second (the sun's motion), in [0, 10000]
  double durationS = 60.0; ///< simulated seconds flown, in (0, 86400]
  Weather weather;
  /// The weather file a scene names (resolved path), when it names one.
  std::optional<std::filesystem::path> weatherFile;
  std::optional<SceneCamera> camera;
  /// The flight path file (resolved path, config/paths/NAME.toml); read by the flight-path code.
  std::optional<std::filesystem::path> pathFile;
  std::vector<SceneObject> objects;
  SceneRender render;
  SceneEffects effects;
};

/// Reads a parsed scene file. `configDir` is the folder holding weather/ and paths/ (a bare
/// weather or path name resolves to `configDir/weather/NAME.toml`, `configDir/paths/NAME.toml`;
/// a name with a '/' or ending in .toml is a path relative to `sceneDir`).
Scene readSceneFile(const ConfigDocument& document,
  const std::filesystem::path& sceneDir,
  const std::filesystem::path& configDir);

/// Loads a scene file; configDir is the parent of the scene file's folder (config/ for
/// config/scenes/NAME.toml).
Scene loadSceneFile(const std::filesystem::path& path);

} // namespace cloudlayer
