// `sim_demo view [SCENE]`: the scene (FlownScene.h: its clouds, ground, objects, sky) in an
// interactive X window, flown with the keyboard and the mouse. The decisions are in cloudlayer/:
// the key map (ViewerKeyMap.h), the camera's motion (FreeFlightCamera.h), scripted input
// (KeyScript.h), the time-of-day step (UtcTime.h's addUtcSeconds); this file turns VTK's X
// events into key names and calls them, once a frame from a repeating timer.
//
// Frames: interactively each frame moves the camera by the wall time since the last one (at
// most MAX_FRAME_DT_S, so a slow frame does not throw the camera far); with --frames or --keys
// every frame is one fixed step of the scene (its step_s), so a scripted run is reproducible.
// The scene's clock runs at its time rate (or --time-rate) in both; the scene is re-lit when the
// sun has moved past ReshadeRule.h's threshold since it was lit, and at once for [ and ].
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <optional>
#include <sstream>
#include <vector>

#include <vtkCallbackCommand.h>
#include <vtkCommand.h>
#include <vtkNew.h>
#include <vtkRenderWindow.h>
#include <vtkRenderWindowInteractor.h>
#include <vtkRenderer.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>

#include "cloudlayer/CloudPassCounters.h"
#include "cloudlayer/CloudPassSettings.h"
#include "cloudlayer/Errors.h"
#include "cloudlayer/FreeFlightCamera.h"
#include "cloudlayer/FrameStatistics.h"
#include "cloudlayer/KeyScript.h"
#include "cloudlayer/ReshadeRule.h"
#include "cloudlayer/SceneFile.h"
#include "cloudlayer/UtcTime.h"
#include "cloudlayer/ViewerKeyMap.h"
#include "cloudlayer/vtk/RenderContext.h"

#include "Commands.h"
#include "FlownScene.h"
#include "FrameIO.h"
#include "XKeyRepeat.h"

namespace sim_demo
{

namespace fs = std::filesystem;
using cloudlayer::ViewerAction;

namespace
{
// Longest camera step of an interactive frame (seconds): llvmpipe frames take up to a second.
constexpr double MAX_FRAME_DT_S = 0.25;
// The repeating timer that drives the frames (ms): as fast as the frames render.
constexpr int TIMER_MS = 10;

std::string withoutFinalNewline(std::string text)
{
  if (!text.empty() && text.back() == '\n')
  {
    text.pop_back();
  }
  return text;
}

CommandSpec viewSpec()
{
  return { "view", "sim_demo view [SCENE] [options]",
    "Fly a scene (config/scenes/NAME.toml by bare name, or a path; default fair_weather_flyby)\n"
    "in an interactive X window (needs DISPLAY): its clouds, ground, objects and sky, from the\n"
    "scene's camera or the start of its path. The keys are printed on start.\n\n" +
      withoutFinalNewline(cloudlayer::viewerKeyMapText()),
    { backendOption(), { "--size", "WxH", "window size (default: the scene's render size)" },
      { "--follow-path", "", "start flying the scene's path (F toggles; steering takes over)" },
      { "--utc", "TIME", "light the scene for this UTC time (YYYY-MM-DDTHH:MM:SSZ) instead of its start" },
      { "--time-rate", "R", "simulated seconds per second, 0..10000 (default: the scene's time_rate);\n"
        "                          the scene is re-lit whenever the sun has moved half a degree" },
      { "--frames", "N", "render N frames, then exit, 1..100000 (each frame one fixed step of the scene)" },
      { "--keys", "SCRIPT", "scripted input, one item a frame or more: KEY[:N] items separated by\n"
        "                          commas (held keys held N frames, others pressed N times), shift+KEY,\n"
        "                          wait:N; e.g. \"w:30,]:2,c,p\". Exits after the script (or after --frames)" },
      { "--screenshot", "FILE", "write the last frame as PNG when the viewer ends" },
      { "--out", "DIR", "folder for the P key's screenshots (default out/view)" },
      { "--max-clouds", "N", "clouds drawn, nearest the camera first, 1..10000 (default 24)" },
      { "--particles", "N", "particles per cloud, 1..100000 (default 600)" } },
    1, "SCENE" };
}

// The X display, before any window: view has no headless fallback.
void requireXDisplay()
{
  const char* display = std::getenv("DISPLAY");
  if (display == nullptr || *display == '\0')
  {
    throw cloudlayer::RuntimeFailure(
      "sim_demo view: no X display (DISPLAY is not set): the interactive window needs one; run it "
      "on a desktop or under xvfb-run, or render headless with sim_demo run");
  }
}

std::string fixed(double v, int digits)
{
  // Rounded first, so that -0.2 prints as "0", not "-0".
  const double scale = std::pow(10.0, digits);
  const double rounded = std::round(v * scale) / scale + 0.0;
  std::ostringstream out;
  out << std::fixed << std::setprecision(digits) << (rounded == 0.0 ? 0.0 : rounded);
  return out.str();
}

class Viewer
{
public:
  Viewer(FlownScene& scene, cloudlayer::vtk::RenderContext& context,
    vtkRenderWindowInteractor* interactor, const cloudlayer::Scene& sceneFile)
    : mScene(scene), mContext(context), mInteractor(interactor), mStepS(sceneFile.stepS),
      mStartUtc(scene.utc()), mClockUtc(scene.utc())
  {
    mOverlay->GetTextProperty()->SetFontFamilyToCourier();
    mOverlay->GetTextProperty()->SetColor(1.0, 1.0, 1.0);
    mOverlay->GetTextProperty()->SetBackgroundColor(0.0, 0.0, 0.0);
    mOverlay->GetTextProperty()->SetBackgroundOpacity(0.45);
    mOverlay->GetTextProperty()->SetVerticalJustificationToTop();
    mScene.renderer()->AddActor2D(mOverlay);
    mImpostors = mScene.cloudMode() != cloudlayer::CloudPassMode::Splats;
    resetCamera();
  }

  // Options.
  bool followPathAtStart = false;
  cloudlayer::KeyScript script;
  long long frameLimit = -1; ///< frames to render, -1: until the user quits
  std::optional<fs::path> finalScreenshot;
  fs::path screenshotDir = "out/view";
  double timeRate = 1.0; ///< simulated seconds per second (the scene's, or --time-rate)

  void start()
  {
    mFollowPath = followPathAtStart && mScene.fliesPath();
    if (followPathAtStart && !mScene.fliesPath())
    {
      std::cout << "view: this scene has a fixed camera and no path to follow\n";
    }
    mLastTick = std::chrono::steady_clock::now();
  }

  // --- events (from VTK callbacks: nothing may throw out of them) ---
  void key(const char* keySym, bool press)
  {
    const std::string name = cloudlayer::viewerKeyName(keySym ? keySym : "");
    const auto action = cloudlayer::viewerActionForKey(name);
    if (!action)
    {
      return;
    }
    if (cloudlayer::viewerActionKind(*action) == cloudlayer::ViewerActionKind::Held)
    {
      auto it = std::find(mHeld.begin(), mHeld.end(), *action);
      if (press && it == mHeld.end())
      {
        mHeld.push_back(*action);
      }
      else if (!press && it != mHeld.end())
      {
        mHeld.erase(it);
      }
    }
    else if (press)
    {
      mPressed.push_back(*action);
    }
  }

  void mouseButton(bool down)
  {
    mDragging = down;
    const int* p = mInteractor->GetEventPosition();
    mLastMouse[0] = p[0];
    mLastMouse[1] = p[1];
  }

  void mouseMove()
  {
    if (!mDragging)
    {
      return;
    }
    const int* p = mInteractor->GetEventPosition();
    mDrag[0] += p[0] - mLastMouse[0];
    mDrag[1] += p[1] - mLastMouse[1];
    mLastMouse[0] = p[0];
    mLastMouse[1] = p[1];
  }

  void wheel(bool forward)
  {
    mPressed.push_back(forward ? ViewerAction::SpeedUp : ViewerAction::SpeedDown);
  }

  /// One frame: input, camera, overlay, render, screenshots. Returns false when the viewer ends.
  bool tick()
  {
    const auto now = std::chrono::steady_clock::now();
    const bool scripted = frameLimit >= 0;
    const double dt = scripted
      ? mStepS
      : std::min(MAX_FRAME_DT_S, std::chrono::duration<double>(now - mLastTick).count());
    mLastTick = now;

    std::vector<ViewerAction> held = mHeld;
    std::vector<ViewerAction> pressed;
    pressed.swap(mPressed);
    const cloudlayer::KeyScriptFrame fromScript = script.at(mFrame);
    held.insert(held.end(), fromScript.held.begin(), fromScript.held.end());
    pressed.insert(pressed.end(), fromScript.pressed.begin(), fromScript.pressed.end());
    mFast = std::find(held.begin(), held.end(), ViewerAction::Fast) != held.end();
    passTime(dt * timeRate);
    for (ViewerAction action : pressed)
    {
      handlePress(action);
      if (mQuit)
      {
        return false;
      }
    }

    const cloudlayer::FreeFlightInput input = cloudlayer::freeFlightInputFor(held);
    const bool steering = input.thrust != 0.0 || input.climb != 0.0 || input.yaw != 0.0 ||
      input.pitch != 0.0 || input.roll != 0.0 || mDrag[0] != 0 || mDrag[1] != 0;
    if (mFollowPath && steering)
    {
      takeOver("steering: flying freely from here (F flies the path again)");
    }
    if (mFollowPath)
    {
      mPathTimeS = std::min(mPathTimeS + dt, mScene.pathDurationS());
      const FlownScene::CameraPose pose = mScene.cameraPose(mPathTimeS);
      mCamera = cloudlayer::freeFlightFromPose(pose.position, pose.forward, pose.up, mCamera.speedMps);
    }
    else
    {
      if (mDrag[0] != 0 || mDrag[1] != 0)
      {
        mCamera = cloudlayer::mouseLookFreeFlight(mCamera, mDrag[0], mDrag[1], mSettings);
      }
      mCamera = cloudlayer::stepFreeFlight(mCamera, input, dt, mSettings);
    }
    mDrag[0] = mDrag[1] = 0;
    // Far from the render origin: the scene re-centres, and the camera is carried with it.
    if (const auto r = mScene.recentreAround(mCamera.positionM))
    {
      mCamera = cloudlayer::freeFlightFromPose(r->applyToPoint(mCamera.positionM),
        r->applyToDirection(cloudlayer::freeFlightForward(mCamera)),
        r->applyToDirection(cloudlayer::freeFlightUp(mCamera)), mCamera.speedMps);
    }
    mScene.placeCamera({ mCamera.positionM, cloudlayer::freeFlightForward(mCamera),
      cloudlayer::freeFlightUp(mCamera) });

    updateOverlay();
    const double ms = renderTimedMs(mContext);
    mFrameMs.push_back(ms);
    ++mFrame;
    if (mScreenshotNow)
    {
      mScreenshotNow = false;
      char name[64];
      std::snprintf(name, sizeof name, "view_%04d.png", mScreenshots++);
      makeDirectories(screenshotDir);
      writeScreenshot(screenshotDir / name);
    }
    if (frameLimit >= 0 && mFrame >= frameLimit)
    {
      return false;
    }
    return true;
  }

  void finish()
  {
    if (finalScreenshot)
    {
      if (mFrame == 0)
      {
        renderTimedMs(mContext);
      }
      if (finalScreenshot->has_parent_path())
      {
        makeDirectories(finalScreenshot->parent_path());
      }
      writeScreenshot(*finalScreenshot);
    }
  }

  long long frames() const { return mFrame; }
  const std::vector<double>& frameMs() const { return mFrameMs; }

private:
  void resetCamera()
  {
    const FlownScene::CameraPose pose = mScene.cameraPose(0.0);
    mCamera = cloudlayer::freeFlightFromPose(pose.position, pose.forward, pose.up, mCamera.speedMps);
    mPathTimeS = 0.0;
  }

  void takeOver(const char* why)
  {
    mFollowPath = false;
    std::cout << "view: " << why << "\n";
  }

  // The scene's clock runs at its time rate; the scene is re-lit when the sun has moved by
  // ReshadeRule.h's threshold (half a degree: two minutes at time rate 1) since it was lit.
  void passTime(double seconds)
  {
    if (seconds == 0.0)
    {
      return;
    }
    try
    {
      mClockUtc = cloudlayer::addUtcSeconds(mClockUtc, seconds, "view: time of day");
    }
    catch (const cloudlayer::InputError&)
    {
      return; // the clock stops at the end of the ephemeris' years
    }
    if (cloudlayer::needsReshade(mScene.litSunDirection(), mScene.sunDirection(mClockUtc)))
    {
      relightAt(mClockUtc);
    }
  }

  void relight(double stepS)
  {
    try
    {
      mClockUtc = cloudlayer::addUtcSeconds(mClockUtc, stepS, "view: time of day");
    }
    catch (const cloudlayer::InputError& e)
    {
      std::cout << "view: " << e.what() << "\n";
      return;
    }
    relightAt(mClockUtc);
  }

  void relightAt(const cloudlayer::UtcTime& utc)
  {
    mScene.relight(utc);
    std::cout << "view: " << cloudlayer::formatUtcTime(mScene.utc()) << ": sun "
              << fixed(mScene.sunElevationDeg(), 1) << " deg, light " << mScene.lightSource()
              << ", exposure " << fixed(mScene.exposure(), 3) << " (re-lit in "
              << fixed(mScene.lastShadingMs(), 0) << " ms)\n";
  }

  // The I key: vtkCloudLayerPass between auto (impostors, splats in and near clouds) and splats
  // (every cloud as splats, the reference). Returns true (the pass can always switch).
  bool setImpostors(bool on)
  {
    mScene.setCloudMode(on ? cloudlayer::CloudPassMode::Auto : cloudlayer::CloudPassMode::Splats);
    std::cout << "view: clouds drawn as "
              << (on ? "impostors (mode auto: splats in and near clouds)" : "splats (mode splats)")
              << "\n";
    return true;
  }

  void handlePress(ViewerAction action)
  {
    switch (action)
    {
      case ViewerAction::SpeedUp:
      case ViewerAction::SpeedDown:
        mCamera = cloudlayer::scaleFreeFlightSpeed(
          mCamera, cloudlayer::viewerSpeedFactor(action), mSettings);
        std::cout << "view: cruise speed " << fixed(mCamera.speedMps, 1) << " m/s\n";
        break;
      case ViewerAction::TimeBack:
      case ViewerAction::TimeForward:
        relight(cloudlayer::viewerTimeStepS(action, mFast));
        break;
      case ViewerAction::ToggleFollowPath:
        if (!mScene.fliesPath())
        {
          std::cout << "view: this scene has a fixed camera and no path to follow\n";
        }
        else if (mFollowPath)
        {
          takeOver("flying freely from here");
        }
        else
        {
          if (mPathTimeS >= mScene.pathDurationS())
          {
            mPathTimeS = 0.0;
          }
          mFollowPath = true;
          std::cout << "view: flying the path from t = " << fixed(mPathTimeS, 1) << " s\n";
        }
        break;
      case ViewerAction::Level:
        if (mFollowPath)
        {
          takeOver("levelled: flying freely from here");
        }
        mCamera = cloudlayer::levelFreeFlight(mCamera);
        break;
      case ViewerAction::Reset:
        resetCamera();
        mFollowPath = followPathAtStart && mScene.fliesPath();
        mClockUtc = mStartUtc;
        if (cloudlayer::formatUtcTime(mScene.utc()) != cloudlayer::formatUtcTime(mStartUtc))
        {
          mScene.relight(mStartUtc);
        }
        std::cout << "view: back to the start\n";
        break;
      case ViewerAction::ToggleCounters:
        mCountersVisible = !mCountersVisible;
        break;
      case ViewerAction::ToggleImpostors:
        if (setImpostors(!mImpostors))
        {
          mImpostors = !mImpostors;
        }
        break;
      case ViewerAction::ToggleClouds:
        mScene.setCloudsVisible(!mScene.cloudsVisible());
        std::cout << "view: clouds " << (mScene.cloudsVisible() ? "on" : "off") << "\n";
        break;
      case ViewerAction::Screenshot:
        mScreenshotNow = true;
        break;
      case ViewerAction::Help:
        std::cout << cloudlayer::viewerKeyMapText();
        break;
      case ViewerAction::Quit:
        mQuit = true;
        break;
      default:
        break;
    }
  }

  void updateOverlay()
  {
    mOverlay->SetVisibility(mCountersVisible);
    if (!mCountersVisible)
    {
      return;
    }
    const int* size = mContext.renderWindow()->GetSize();
    mOverlay->GetTextProperty()->SetFontSize(std::clamp(size[1] / 40, 9, 20));
    mOverlay->SetDisplayPosition(6, size[1] - 6);
    const cloudlayer::CloudPassCounters c = mScene.clouds()->GetCounters();
    const cloudlayer::FreeFlightAttitude a = cloudlayer::freeFlightAttitude(mCamera);
    const double lastMs = mFrameMs.empty() ? 0.0 : mFrameMs.back();
    std::ostringstream text;
    text << "frame " << fixed(lastMs, 1) << " ms (" << fixed(lastMs > 0 ? 1000.0 / lastMs : 0.0, 1)
         << " fps)  clouds " << (mScene.cloudsVisible() ? mScene.cloudCount() : 0)
         << "  impostors_drawn " << c.impostors_drawn << "  splat_clouds " << c.splat_clouds
         << "\nparticles_splatted " << c.particles_splatted << "  impostors_regenerated "
         << c.impostors_regenerated << "  texture_bytes " << c.texture_bytes
         << "\ncloud_pass_ms " << fixed(c.cloud_pass_ms, 2) << "  shading_ms "
         << fixed(c.shading_ms, 2) << "  sorts " << c.sorts << "  reshades " << c.reshades
         << "  re-light " << fixed(mScene.lastShadingMs(), 0) << " ms\n"
         << cloudlayer::formatUtcTime(mClockUtc).substr(0, 19) << "Z  sun " << fixed(mScene.sunElevationDeg(), 1)
         << " deg (" << mScene.lightSource() << ")  exposure " << fixed(mScene.exposure(), 2) << "\n"
         << (mFollowPath ? "path t " + fixed(mPathTimeS, 1) + " s" : std::string("free flight"))
         << "  " << fixed(mCamera.speedMps, 0) << " m/s  height " << fixed(mCamera.positionM.z, 0)
         << " m  hdg " << fixed(a.headingDeg, 0) << " pitch " << fixed(a.pitchDeg, 0) << " roll "
         << fixed(a.rollDeg, 0) << "\n"
         << (mImpostors ? "impostors (auto)" : "splats") << "   C: counters  H: keys";
    mOverlay->SetInput(text.str().c_str());
  }

  void writeScreenshot(const fs::path& path)
  {
    cloudlayer::vtk::RgbImage image = cloudlayer::vtk::readFrame(mContext.renderWindow());
    encodeSrgbInPlace(image.rgb);
    cloudlayer::vtk::writePng(image, path);
    const cloudlayer::FreeFlightAttitude a = cloudlayer::freeFlightAttitude(mCamera);
    std::cout << "view: screenshot " << path.string() << " (camera at " << fixed(mCamera.positionM.x, 1)
              << ", " << fixed(mCamera.positionM.y, 1) << ", " << fixed(mCamera.positionM.z, 1)
              << " m, hdg " << fixed(a.headingDeg, 1) << " pitch " << fixed(a.pitchDeg, 1)
              << " roll " << fixed(a.rollDeg, 1) << ")\n";
  }

  FlownScene& mScene;
  cloudlayer::vtk::RenderContext& mContext;
  vtkRenderWindowInteractor* mInteractor;
  const double mStepS;
  const cloudlayer::UtcTime mStartUtc;
  cloudlayer::UtcTime mClockUtc; ///< the scene's clock (the scene is lit for mScene.utc())
  vtkNew<vtkTextActor> mOverlay;
  cloudlayer::FreeFlightSettings mSettings;
  cloudlayer::FreeFlightState mCamera;
  std::vector<ViewerAction> mHeld;
  std::vector<ViewerAction> mPressed;
  bool mDragging = false;
  int mLastMouse[2] = { 0, 0 };
  int mDrag[2] = { 0, 0 };
  bool mFollowPath = false;
  double mPathTimeS = 0.0;
  bool mFast = false;
  bool mCountersVisible = true;
  bool mImpostors = false;
  bool mScreenshotNow = false;
  bool mQuit = false;
  int mScreenshots = 0;
  long long mFrame = 0;
  std::vector<double> mFrameMs;
  std::chrono::steady_clock::time_point mLastTick;
};

// The callbacks' client data.
struct Loop
{
  Viewer* viewer = nullptr;
  vtkRenderWindowInteractor* interactor = nullptr;
  std::exception_ptr failure;
  bool ended = false;
};

void endLoop(Loop& loop)
{
  if (!loop.ended)
  {
    loop.ended = true;
    loop.interactor->ExitCallback();
  }
}

// Runs `body`; an exception ends the event loop and is rethrown after it (none crosses VTK).
template <typename F>
void guarded(void* data, F body)
{
  auto* loop = static_cast<Loop*>(data);
  if (loop->ended)
  {
    return;
  }
  try
  {
    body(*loop);
  }
  catch (...)
  {
    loop->failure = std::current_exception();
    endLoop(*loop);
  }
}

void onEvent(vtkObject*, unsigned long event, void* data, void*)
{
  guarded(data, [event](Loop& loop) {
    vtkRenderWindowInteractor* i = loop.interactor;
    switch (event)
    {
      case vtkCommand::KeyPressEvent:
        loop.viewer->key(i->GetKeySym(), true);
        break;
      case vtkCommand::KeyReleaseEvent:
        loop.viewer->key(i->GetKeySym(), false);
        break;
      case vtkCommand::LeftButtonPressEvent:
        loop.viewer->mouseButton(true);
        break;
      case vtkCommand::LeftButtonReleaseEvent:
        loop.viewer->mouseButton(false);
        break;
      case vtkCommand::MouseMoveEvent:
        loop.viewer->mouseMove();
        break;
      case vtkCommand::MouseWheelForwardEvent:
        loop.viewer->wheel(true);
        break;
      case vtkCommand::MouseWheelBackwardEvent:
        loop.viewer->wheel(false);
        break;
      case vtkCommand::TimerEvent:
        if (!loop.viewer->tick())
        {
          endLoop(loop);
        }
        break;
      default:
        break;
    }
  });
}
} // namespace

int viewCommand(const Args& args)
{
  const CommandSpec spec = viewSpec();
  const ParsedArgs parsed = parseCommandLine(spec, args);
  if (parsed.has("--help"))
  {
    std::cout << helpText(spec);
    return 0;
  }
  // Everything the user typed is checked before any window opens (bad input: exit 2).
  const fs::path scenePath =
    resolveScenePath(parsed.positionals.empty() ? DEFAULT_SCENE : parsed.positionals.front());
  const cloudlayer::Scene sceneFile = cloudlayer::loadSceneFile(scenePath);
  const auto [width, height] =
    parsed.sizeValue("--size", { sceneFile.render.width, sceneFile.render.height });
  const cloudlayer::KeyScript script =
    cloudlayer::KeyScript::parse(parsed.value("--keys").value_or(""), "sim_demo view: --keys");
  long long frameLimit = -1;
  if (parsed.has("--frames"))
  {
    frameLimit = parsed.intValue("--frames", 1, 1, 100000);
  }
  else if (parsed.has("--keys"))
  {
    frameLimit = script.frames() + 1; // the script's frames, then one to show their result
  }
  const double timeRate =
    parsed.numberValue("--time-rate", 0.0, 10000.0, false).value_or(sceneFile.timeRate);
  FlownSceneOptions sceneOptions;
  if (const auto utc = parsed.value("--utc"))
  {
    sceneOptions.utc = cloudlayer::parseUtcTime(*utc, "sim_demo view: --utc");
  }
  sceneOptions.budget.maxClouds = std::size_t(parsed.intValue("--max-clouds", 24, 1, 10000));
  sceneOptions.budget.particlesPerCloud =
    std::size_t(parsed.intValue("--particles", 600, 1, 100000));
  // The scene's render.backend is not asked: it chooses how `run` renders the scene headless;
  // a window is X (CONTRACTS.md §2: `auto` is X for window commands).
  const cloudlayer::BackendChoice backend = chooseBackend(parsed, true);
  for (cloudlayer::BackendKind kind : backend.candidates)
  {
    if (kind != cloudlayer::BackendKind::X)
    {
      throw cloudlayer::InputError("sim_demo view: " +
        std::string(cloudlayer::backendSourceName(backend.source)) + " " +
        std::string(backendName(kind)) + ": expected x (an interactive window needs X)");
    }
  }
  requireXDisplay();

  cloudlayer::vtk::RenderContextOptions options;
  options.width = width;
  options.height = height;
  options.window = true;
  auto context = cloudlayer::vtk::RenderContext::open(backend, options);
  vtkRenderWindow* window = context->renderWindow();
  window->SetWindowName(("cloudlayer sim_demo view: " + scenePath.stem().string()).c_str());
  std::cerr << "sim_demo view: " << scenePath.string() << ": placing and shading the clouds\n";
  FlownScene scene(sceneFile, window, sceneOptions);
  std::cout << "sim_demo view: " << scenePath.string() << ": " << scene.cloudCount() << " clouds, "
            << scene.particleCount() << " particles; " << cloudlayer::formatUtcTime(scene.utc())
            << ", sun " << fixed(scene.sunElevationDeg(), 1) << " deg; "
            << context->glInfo().renderer << "\n"
            << cloudlayer::viewerKeyMapText();

  vtkNew<vtkRenderWindowInteractor> interactor;
  // No interactor style: VTK's default one would take the keys (q, e, w, s, f, r, p, ...).
  interactor->SetInteractorStyle(nullptr);
  interactor->SetRenderWindow(window);
  interactor->Initialize();
  setDetectableAutoRepeat(window->GetGenericDisplayId());

  Viewer viewer(scene, *context, interactor, sceneFile);
  viewer.followPathAtStart = parsed.has("--follow-path");
  viewer.timeRate = timeRate;
  viewer.script = script;
  viewer.frameLimit = frameLimit;
  if (const auto shot = parsed.value("--screenshot"))
  {
    viewer.finalScreenshot = fs::path(*shot);
  }
  viewer.screenshotDir = parsed.value("--out").value_or("out/view");
  viewer.start();

  Loop loop{ &viewer, interactor, nullptr, false };
  vtkNew<vtkCallbackCommand> events;
  events->SetClientData(&loop);
  events->SetCallback(onEvent);
  for (unsigned long event : { vtkCommand::KeyPressEvent, vtkCommand::KeyReleaseEvent,
         vtkCommand::LeftButtonPressEvent, vtkCommand::LeftButtonReleaseEvent,
         vtkCommand::MouseMoveEvent, vtkCommand::MouseWheelForwardEvent,
         vtkCommand::MouseWheelBackwardEvent, vtkCommand::TimerEvent })
  {
    interactor->AddObserver(event, events);
  }
  // Closing the window ends the loop through ExitEvent. Without an observer VTK 9.1 calls
  // TerminateApp, after which its X event loop reads a null display and crashes.
  vtkNew<vtkCallbackCommand> exitCommand;
  exitCommand->SetClientData(interactor.GetPointer());
  exitCommand->SetCallback([](vtkObject*, unsigned long, void* data, void*) {
    static_cast<vtkRenderWindowInteractor*>(data)->SetDone(true);
  });
  interactor->AddObserver(vtkCommand::ExitEvent, exitCommand);
  interactor->CreateRepeatingTimer(TIMER_MS);
  interactor->Start();
  interactor->SetRenderWindow(nullptr);
  if (loop.failure)
  {
    std::rethrow_exception(loop.failure);
  }
  viewer.finish();

  // Frame times without the first (up to) 10 frames: shader compilation, llvmpipe's JIT.
  const auto& ms = viewer.frameMs();
  std::cout << "sim_demo view: " << context->glInfo().renderer << " (" << context->glInfo().platform
            << "), " << viewer.frames() << " frames";
  if (!ms.empty())
  {
    const std::size_t warmup = std::min<std::size_t>(10, ms.size() - 1);
    const auto summary = cloudlayer::summarizeFrameTimes(
      std::vector<double>(ms.begin() + std::ptrdiff_t(warmup), ms.end()));
    std::cout << ", p50 " << fixed(summary.p50, 1) << " ms";
  }
  std::cout << "\n";
  return 0;
}

} // namespace sim_demo
