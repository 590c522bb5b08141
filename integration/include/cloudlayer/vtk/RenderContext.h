#pragma once
// Rendering contexts for VTK: EGL with no display (Mesa's surfaceless platform, or the device
// platform, which finds an NVIDIA GPU where there is one), OSMesa, and X (a window, or
// offscreen under Xvfb). The backend is chosen by cloudlayer::resolveBackend (CONTRACTS.md §2).
//
// OSMesa is loaded by re-executing the process with LD_PRELOAD=libOSMesa.so.8 (HEADLESS.md):
// the executable links only glvnd, so EGL and X keep working on any driver, GPU ones included.
// The re-exec happens inside RenderContext::open, before any GL object exists; call
// initializeProcess() at the top of main so that a re-executed process restores its
// environment before anything else reads it.
#include <memory>
#include <string>
#include <vector>

#include <vtkSmartPointer.h>

#include "cloudlayer/Backend.h"

class vtkRenderWindow;

namespace cloudlayer::vtk
{

struct RenderContextOptions
{
  int width = 640;           ///< pixels, >= 1
  int height = 480;          ///< pixels, >= 1
  int multiSamples = 0;      ///< MSAA samples; 0 (off) unless a setting asks (~35 ms a frame on llvmpipe)
  bool window = false;       ///< X only: show a window (else render offscreen)
  bool forceSoftware = false; ///< use Mesa's llvmpipe even where a GPU exists (image tests)
};

struct GLInfo
{
  std::string vendor;
  std::string renderer;
  std::string version;
  std::string platform; ///< how the context was made: "egl device (...)", "egl surfaceless", "osmesa", "x"
};

class RenderContext
{
public:
  /// Starts the first of `choice.candidates` that works. When every candidate fails, throws
  /// cloudlayer::RuntimeFailure with one line naming the backend and why, e.g.
  /// `error: backend egl: eglInitialize failed (0x3001)` (for `auto`, the reasons of each).
  /// May re-execute the process (OSMesa); never returns in that case.
  static std::unique_ptr<RenderContext> open(
    const BackendChoice& choice, const RenderContextOptions& options);

  ~RenderContext();
  RenderContext(const RenderContext&) = delete;
  RenderContext& operator=(const RenderContext&) = delete;

  /// The window to add renderers to. Its size is fixed at open() for headless backends.
  vtkRenderWindow* renderWindow() const;
  BackendKind backend() const { return mBackend; }
  /// GL_VENDOR, GL_RENDERER, GL_VERSION of the context (queried at open()).
  const GLInfo& glInfo() const { return mInfo; }
  /// Reasons the candidates before the one that started failed (empty when the first worked).
  const std::vector<std::string>& skippedBackends() const { return mSkipped; }

  /// Makes the context current and waits for the GL to finish (glFinish).
  void finish();

  struct Impl;

private:
  RenderContext() = default;
  BackendKind mBackend = BackendKind::Auto;
  GLInfo mInfo;
  std::vector<std::string> mSkipped;
  std::unique_ptr<Impl> mImpl;
};

/// Call once at the top of main, before any GL or VTK object: in a process that open()
/// re-executed for OSMesa, restores LD_PRELOAD and ASAN_OPTIONS to what the user had, so that
/// child processes see the original environment. Idempotent; open() calls it too.
void initializeProcess();

/// The one call a library user makes at the top of main: initializeProcess(), then removes
/// `--backend NAME` / `--backend=NAME` from argv (argc updated), reads CLOUDLAYER_BACKEND, and
/// applies the selection rule. Throws cloudlayer::InputError for an unknown backend name or a
/// `--backend` with no value (exit code 2).
BackendChoice selectBackend(int& argc, char** argv, bool windowCommand = false,
  const std::string* sceneBackend = nullptr);

} // namespace cloudlayer::vtk
