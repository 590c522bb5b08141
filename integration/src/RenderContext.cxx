#include "cloudlayer/vtk/RenderContext.h"

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iterator>
#include <sstream>

#include <dlfcn.h>
#include <unistd.h>

#include <vtkOpenGLRenderWindow.h>
#include <vtkRenderWindow.h>

#include "cloudlayer/Errors.h"
#include "cloudlayer/vtk/vtkCloudlayerHeadlessRenderWindow.h"
#include "XDisplayProbe.h"

#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <GL/osmesa.h>

// ---------------------------------------------------------------------------------------------
// The OSMesa shim. VTK's GLEW resolves GL entry points through glXGetProcAddressARB, which
// returns glvnd stubs that never reach OSMesa (not a glvnd vendor). While an OSMesa context is
// active, this definition in the executable hands out OSMesaGetProcAddress pointers instead;
// otherwise it forwards to the real one, so EGL and X are untouched. Exported from the
// executable by cloudlayer::vtk's link options (--export-dynamic-symbol).
namespace
{
using GenericProc = void (*)();
using GetProcFn = GenericProc (*)(const unsigned char*);
using OSMesaGetProcFn = GenericProc (*)(const char*);

std::atomic<bool> gOSMesaShimActive{ false };
OSMesaGetProcFn gOSMesaGetProcAddress = nullptr;

GenericProc forwardToReal(const char* symbol, const unsigned char* name)
{
  auto real = reinterpret_cast<GetProcFn>(dlsym(RTLD_NEXT, symbol));
  return real ? real(name) : nullptr;
}

GenericProc shimLookup(const char* symbol, const unsigned char* name)
{
  const char* text = reinterpret_cast<const char*>(name);
  if (gOSMesaShimActive.load() && gOSMesaGetProcAddress && text &&
    std::strncmp(text, "glX", 3) != 0)
  {
    return gOSMesaGetProcAddress(text);
  }
  return forwardToReal(symbol, name);
}
} // namespace

extern "C" __attribute__((visibility("default"))) GenericProc glXGetProcAddressARB(
  const unsigned char* name)
{
  return shimLookup("glXGetProcAddressARB", name);
}

extern "C" __attribute__((visibility("default"))) GenericProc glXGetProcAddress(
  const unsigned char* name)
{
  return shimLookup("glXGetProcAddress", name);
}

namespace cloudlayer::vtk
{

namespace
{
constexpr const char* OSMESA_LIBRARY = "libOSMesa.so.8";
// Set by open() before re-executing for OSMesa; its value is the LD_PRELOAD to restore.
constexpr const char* REEXEC_MARKER = "CLOUDLAYER_OSMESA_REEXEC";
constexpr const char* REEXEC_ASAN = "CLOUDLAYER_OSMESA_REEXEC_ASAN";
constexpr const char* REEXEC_NOTES = "CLOUDLAYER_OSMESA_REEXEC_NOTES";
constexpr const char* UNSET = "\x01unset";

bool gProcessInitialized = false;
bool gReexecutedForOSMesa = false;
std::vector<std::string> gInheritedNotes;

std::string hex(unsigned value)
{
  char buffer[16];
  std::snprintf(buffer, sizeof buffer, "0x%04x", value);
  return buffer;
}

[[noreturn]] void fail(BackendKind kind, const std::string& why)
{
  throw RuntimeFailure("backend " + std::string(backendName(kind)) + ": " + why);
}

void restoreVariable(const char* name, const char* savedValue)
{
  if (std::strcmp(savedValue, UNSET) == 0)
  {
    unsetenv(name);
  }
  else
  {
    setenv(name, savedValue, 1);
  }
}

std::string readFile(const char* path)
{
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

bool osmesaLoaded()
{
  return dlsym(RTLD_DEFAULT, "OSMesaCreateContextAttribs") != nullptr;
}

// Re-executes this process with libOSMesa preloaded. Returns only on failure (with why).
std::string reexecWithOSMesa(const std::vector<std::string>& notes)
{
  void* probe = dlopen(OSMESA_LIBRARY, RTLD_LAZY | RTLD_LOCAL);
  if (probe == nullptr)
  {
    const char* why = dlerror();
    return std::string("cannot load ") + OSMESA_LIBRARY + " (" + (why ? why : "unknown") +
      "; install libosmesa6)";
  }
  dlclose(probe);

  const std::string cmdline = readFile("/proc/self/cmdline");
  std::vector<std::string> args;
  for (std::size_t start = 0; start < cmdline.size();)
  {
    const std::size_t end = cmdline.find('\0', start);
    args.push_back(cmdline.substr(start, end - start));
    if (end == std::string::npos)
    {
      break;
    }
    start = end + 1;
  }
  if (args.empty())
  {
    return "cannot read /proc/self/cmdline to re-execute with OSMesa";
  }
  std::vector<char*> argv;
  for (std::string& a : args)
  {
    argv.push_back(a.data());
  }
  argv.push_back(nullptr);

  // Copies of what the user had (getenv's strings are not ours to keep across setenv).
  const char* preloadNow = std::getenv("LD_PRELOAD");
  const char* asanNow = std::getenv("ASAN_OPTIONS");
  const bool hadPreload = preloadNow != nullptr;
  const bool hadAsan = asanNow != nullptr;
  const std::string oldPreload = hadPreload ? preloadNow : "";
  const std::string oldAsan = hadAsan ? asanNow : "";
  setenv(REEXEC_MARKER, hadPreload ? oldPreload.c_str() : UNSET, 1);
  setenv(REEXEC_ASAN, hadAsan ? oldAsan.c_str() : UNSET, 1);
  std::string joinedNotes;
  for (const std::string& n : notes)
  {
    joinedNotes += (joinedNotes.empty() ? "" : "\n") + n;
  }
  setenv(REEXEC_NOTES, joinedNotes.c_str(), 1);
  const std::string preload =
    std::string(OSMESA_LIBRARY) + (oldPreload.empty() ? "" : ":" + oldPreload);
  setenv("LD_PRELOAD", preload.c_str(), 1);
  // ASan insists on being first in the library list; a preloaded libOSMesa is not a problem.
  setenv("ASAN_OPTIONS", ((hadAsan ? oldAsan + ":" : std::string()) + "verify_asan_link_order=0").c_str(), 1);

  std::fflush(stdout);
  std::fflush(stderr);
  execv("/proc/self/exe", argv.data());
  // exec failed: put the environment back (initializeProcess has run already, so not through it).
  const std::string why = std::strerror(errno);
  restoreVariable("LD_PRELOAD", hadPreload ? oldPreload.c_str() : UNSET);
  restoreVariable("ASAN_OPTIONS", hadAsan ? oldAsan.c_str() : UNSET);
  unsetenv(REEXEC_MARKER);
  unsetenv(REEXEC_ASAN);
  unsetenv(REEXEC_NOTES);
  return "cannot re-execute with " + std::string(OSMESA_LIBRARY) + " preloaded: " + why;
}

const char* glString(unsigned name)
{
  const GLubyte* s = glGetString(name);
  return s ? reinterpret_cast<const char*>(s) : "(null)";
}

GLInfo queryGLInfo(const std::string& platform)
{
  GLInfo info;
  info.vendor = glString(GL_VENDOR);
  info.renderer = glString(GL_RENDERER);
  info.version = glString(GL_VERSION);
  info.platform = platform;
  return info;
}
} // namespace

// ---------------------------------------------------------------------------------------------
struct RenderContext::Impl
{
  vtkSmartPointer<vtkRenderWindow> window;
  vtkSmartPointer<vtkCloudlayerHeadlessRenderWindow> headless;

  // EGL
  EGLDisplay eglDisplay = EGL_NO_DISPLAY;
  EGLContext eglContext = EGL_NO_CONTEXT;

  // X: our connection, closed after VTK has finalized the window
  void* xDisplay = nullptr;

  // OSMesa
  OSMesaContext osmesaContext = nullptr;
  std::vector<unsigned char> osmesaBuffer;
  int width = 0;
  int height = 0;
  GLboolean (*osmesaMakeCurrent)(OSMesaContext, void*, GLenum, GLsizei, GLsizei) = nullptr;
  void (*osmesaDestroyContext)(OSMesaContext) = nullptr;

  ~Impl()
  {
    if (headless)
    {
      headless->MakeCurrent();
      headless->Finalize();
      headless->SetMakeCurrentCallback({});
    }
    else if (window)
    {
      window->Finalize();
    }
    window = nullptr;
    headless = nullptr;
    if (eglDisplay != EGL_NO_DISPLAY)
    {
      eglMakeCurrent(eglDisplay, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
      if (eglContext != EGL_NO_CONTEXT)
      {
        eglDestroyContext(eglDisplay, eglContext);
      }
      eglTerminate(eglDisplay);
    }
    if (osmesaContext)
    {
      gOSMesaShimActive.store(false);
      osmesaDestroyContext(osmesaContext);
    }
    detail::closeXDisplay(xDisplay);
  }

  void makeHeadlessWindow(const RenderContextOptions& options, std::function<bool()> makeCurrent)
  {
    headless = vtkSmartPointer<vtkCloudlayerHeadlessRenderWindow>::New();
    headless->SetMakeCurrentCallback(std::move(makeCurrent));
    headless->SetSize(options.width, options.height);
    headless->SetMultiSamples(options.multiSamples);
    headless->SetOffScreenRendering(1);
    headless->SetFrameBlitModeToNoBlit(); // no default framebuffer to blit to
    headless->SetReadyForRendering(true);
    headless->SetMapped(1);
    headless->SetIsDirect(1);
    headless->SetSupportsOpenGL(1);
    headless->SetOwnContext(0);
    window = headless;
  }

  // Loads GL through VTK now, so that a context VTK cannot use fails here and not at the first
  // frame.
  void initializeVtkGL(BackendKind kind)
  {
    headless->MakeCurrent();
    headless->OpenGLInit();
    if (!headless->GetContextReady())
    {
      fail(kind, "VTK could not load OpenGL through this context (see the message above)");
    }
  }

  std::string openEgl(const RenderContextOptions& options)
  {
    const BackendKind kind = BackendKind::Egl;
    if (options.forceSoftware)
    {
      // Mesa's llvmpipe, so that image baselines hold on GPU machines too.
      setenv("LIBGL_ALWAYS_SOFTWARE", "1", 1);
      setenv("__EGL_VENDOR_LIBRARY_FILENAMES", "/usr/share/glvnd/egl_vendor.d/50_mesa.json", 0);
    }
    const char* clientExtensions = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
    const std::string extensions = clientExtensions ? clientExtensions : "";
    auto getPlatformDisplay = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(
      eglGetProcAddress("eglGetPlatformDisplayEXT"));
    if (!getPlatformDisplay)
    {
      fail(kind, "eglGetPlatformDisplayEXT is missing (no EGL vendor library found?)");
    }

    std::string platform;
    // The device platform: a GPU where there is one (or Mesa's software device when forced).
    if (extensions.find("EGL_EXT_platform_device") != std::string::npos)
    {
      auto queryDevices =
        reinterpret_cast<PFNEGLQUERYDEVICESEXTPROC>(eglGetProcAddress("eglQueryDevicesEXT"));
      auto queryDeviceString = reinterpret_cast<PFNEGLQUERYDEVICESTRINGEXTPROC>(
        eglGetProcAddress("eglQueryDeviceStringEXT"));
      EGLDeviceEXT devices[16];
      EGLint count = 0;
      if (queryDevices && queryDeviceString && queryDevices(16, devices, &count))
      {
        for (EGLint i = 0; i < count && eglDisplay == EGL_NO_DISPLAY; ++i)
        {
          const char* devExt = queryDeviceString(devices[i], EGL_EXTENSIONS);
          const bool software = devExt && std::strstr(devExt, "EGL_MESA_device_software");
          if (software != options.forceSoftware)
          {
            continue; // hardware first; with forceSoftware only the software device
          }
          EGLDisplay candidate = getPlatformDisplay(EGL_PLATFORM_DEVICE_EXT, devices[i], nullptr);
          EGLint major = 0;
          EGLint minor = 0;
          if (candidate != EGL_NO_DISPLAY && eglInitialize(candidate, &major, &minor))
          {
            eglDisplay = candidate;
            platform = std::string("egl device ") + std::to_string(i) +
              (software ? " (Mesa software)" : " (hardware)");
          }
        }
      }
    }
    if (eglDisplay == EGL_NO_DISPLAY)
    {
      if (extensions.find("EGL_MESA_platform_surfaceless") == std::string::npos)
      {
        fail(kind, "no usable EGL device and no EGL_MESA_platform_surfaceless");
      }
      EGLDisplay candidate =
        getPlatformDisplay(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
      if (candidate == EGL_NO_DISPLAY)
      {
        fail(kind, "eglGetPlatformDisplayEXT(surfaceless) failed (" + hex(eglGetError()) + ")");
      }
      EGLint major = 0;
      EGLint minor = 0;
      if (!eglInitialize(candidate, &major, &minor))
      {
        fail(kind, "eglInitialize failed (" + hex(eglGetError()) + ")");
      }
      eglDisplay = candidate;
      platform = "egl surfaceless";
    }

    if (!eglBindAPI(EGL_OPENGL_API))
    {
      fail(kind, "eglBindAPI(EGL_OPENGL_API) failed (" + hex(eglGetError()) + ")");
    }
    const EGLint configAttributes[] = { EGL_RED_SIZE, 8, EGL_GREEN_SIZE, 8, EGL_BLUE_SIZE, 8,
      EGL_ALPHA_SIZE, 8, EGL_DEPTH_SIZE, 24, EGL_SURFACE_TYPE, 0, EGL_RENDERABLE_TYPE,
      EGL_OPENGL_BIT, EGL_NONE };
    EGLConfig config = nullptr;
    EGLint configCount = 0;
    if (!eglChooseConfig(eglDisplay, configAttributes, &config, 1, &configCount) ||
      configCount < 1)
    {
      fail(kind, "eglChooseConfig found no RGBA8/depth-24 OpenGL config (" +
          hex(eglGetError()) + ")");
    }
    const EGLint contextAttributes[] = { EGL_CONTEXT_MAJOR_VERSION, 3, EGL_CONTEXT_MINOR_VERSION,
      2, EGL_CONTEXT_OPENGL_PROFILE_MASK, EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT, EGL_NONE };
    eglContext = eglCreateContext(eglDisplay, config, EGL_NO_CONTEXT, contextAttributes);
    if (eglContext == EGL_NO_CONTEXT)
    {
      fail(kind, "eglCreateContext(OpenGL 3.2 core) failed (" + hex(eglGetError()) + ")");
    }
    if (!eglMakeCurrent(eglDisplay, EGL_NO_SURFACE, EGL_NO_SURFACE, eglContext))
    {
      fail(kind, "eglMakeCurrent with no surface failed (" + hex(eglGetError()) + ")");
    }
    EGLDisplay display = eglDisplay;
    EGLContext context = eglContext;
    makeHeadlessWindow(options, [display, context]() {
      return eglGetCurrentContext() == context ||
        eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, context) == EGL_TRUE;
    });
    initializeVtkGL(kind);
    return platform;
  }

  std::string openOSMesa(const RenderContextOptions& options)
  {
    const BackendKind kind = BackendKind::OSMesa;
    using CreateFn = OSMesaContext (*)(const int*, OSMesaContext);
    auto create = reinterpret_cast<CreateFn>(dlsym(RTLD_DEFAULT, "OSMesaCreateContextAttribs"));
    osmesaMakeCurrent = reinterpret_cast<decltype(osmesaMakeCurrent)>(
      dlsym(RTLD_DEFAULT, "OSMesaMakeCurrent"));
    osmesaDestroyContext = reinterpret_cast<decltype(osmesaDestroyContext)>(
      dlsym(RTLD_DEFAULT, "OSMesaDestroyContext"));
    gOSMesaGetProcAddress =
      reinterpret_cast<OSMesaGetProcFn>(dlsym(RTLD_DEFAULT, "OSMesaGetProcAddress"));
    if (!create || !osmesaMakeCurrent || !osmesaDestroyContext || !gOSMesaGetProcAddress)
    {
      fail(kind, std::string(OSMESA_LIBRARY) + " is loaded but lacks the OSMesa 11.2 API");
    }
    const int attributes[] = { OSMESA_FORMAT, OSMESA_RGBA, OSMESA_DEPTH_BITS, 24,
      OSMESA_STENCIL_BITS, 8, OSMESA_PROFILE, OSMESA_CORE_PROFILE, OSMESA_CONTEXT_MAJOR_VERSION, 3,
      OSMESA_CONTEXT_MINOR_VERSION, 3, 0 };
    osmesaContext = create(attributes, nullptr);
    if (!osmesaContext)
    {
      fail(kind, "OSMesaCreateContextAttribs(OpenGL 3.3 core) failed");
    }
    width = options.width;
    height = options.height;
    osmesaBuffer.assign(std::size_t(width) * std::size_t(height) * 4, 0);
    if (!osmesaMakeCurrent(osmesaContext, osmesaBuffer.data(), GL_UNSIGNED_BYTE, width, height))
    {
      fail(kind, "OSMesaMakeCurrent failed");
    }
    gOSMesaShimActive.store(true); // before VTK's glewInit (HEADLESS.md's order)
    makeHeadlessWindow(options, [this]() {
      return osmesaMakeCurrent(
               osmesaContext, osmesaBuffer.data(), GL_UNSIGNED_BYTE, width, height) == GL_TRUE;
    });
    initializeVtkGL(kind);
    return "osmesa";
  }

  std::string openX(const RenderContextOptions& options)
  {
    std::string why;
    xDisplay = detail::openXDisplay(why);
    if (xDisplay == nullptr)
    {
      fail(BackendKind::X, why);
    }
    window = vtkSmartPointer<vtkRenderWindow>::New();
    window->SetDisplayId(xDisplay); // VTK uses our connection and leaves closing it to us
    auto* openGLWindow = vtkOpenGLRenderWindow::SafeDownCast(window);
    if (!openGLWindow)
    {
      fail(BackendKind::X, std::string("VTK made a ") + window->GetClassName() +
          ", not an OpenGL render window");
    }
    window->SetSize(options.width, options.height);
    window->SetMultiSamples(options.multiSamples);
    window->SetOffScreenRendering(options.window ? 0 : 1);
    openGLWindow->Initialize();
    window->MakeCurrent();
    return options.window ? "x window" : "x offscreen";
  }
};

// ---------------------------------------------------------------------------------------------
void initializeProcess()
{
  if (gProcessInitialized)
  {
    return;
  }
  gProcessInitialized = true;
  if (const char* preload = std::getenv(REEXEC_MARKER))
  {
    gReexecutedForOSMesa = true;
    restoreVariable("LD_PRELOAD", preload);
    if (const char* asan = std::getenv(REEXEC_ASAN))
    {
      restoreVariable("ASAN_OPTIONS", asan);
    }
    if (const char* notes = std::getenv(REEXEC_NOTES))
    {
      std::istringstream lines(notes);
      for (std::string line; std::getline(lines, line);)
      {
        if (!line.empty())
        {
          gInheritedNotes.push_back(line);
        }
      }
    }
    unsetenv(REEXEC_MARKER);
    unsetenv(REEXEC_ASAN);
    unsetenv(REEXEC_NOTES);
  }
}

std::unique_ptr<RenderContext> RenderContext::open(
  const BackendChoice& choice, const RenderContextOptions& options)
{
  initializeProcess();
  if (!(options.width >= 1 && options.height >= 1 && options.width <= 16384 &&
        options.height <= 16384))
  {
    throw InputError("render size " + std::to_string(options.width) + "x" +
      std::to_string(options.height) + ": expected 1..16384 pixels each way");
  }
  std::vector<std::string> failures;
  bool skipToOSMesa = false;
  const bool wantsOSMesa = std::find(choice.candidates.begin(), choice.candidates.end(),
                             BackendKind::OSMesa) != choice.candidates.end();
  if (gReexecutedForOSMesa && wantsOSMesa)
  {
    // This process was re-executed to run OSMesa: the candidates before it were tried already.
    failures = gInheritedNotes;
    skipToOSMesa = true;
  }
  for (BackendKind kind : choice.candidates)
  {
    if (skipToOSMesa && kind != BackendKind::OSMesa)
    {
      continue;
    }
    if (kind == BackendKind::OSMesa && !osmesaLoaded())
    {
      if (gReexecutedForOSMesa)
      {
        failures.push_back("backend osmesa: " + std::string(OSMESA_LIBRARY) +
          " was preloaded but its symbols are not visible");
        continue;
      }
      failures.push_back("backend osmesa: " + reexecWithOSMesa(failures)); // returns on failure only
      continue;
    }
    auto context = std::unique_ptr<RenderContext>(new RenderContext());
    context->mImpl = std::make_unique<Impl>();
    context->mBackend = kind;
    try
    {
      std::string platform;
      switch (kind)
      {
        case BackendKind::Egl:
          platform = context->mImpl->openEgl(options);
          break;
        case BackendKind::OSMesa:
          platform = context->mImpl->openOSMesa(options);
          break;
        case BackendKind::X:
          platform = context->mImpl->openX(options);
          break;
        case BackendKind::Auto:
          continue;
      }
      context->mInfo = queryGLInfo(platform);
      context->mSkipped = failures;
      return context;
    }
    catch (const RuntimeFailure& e)
    {
      std::string message = e.what();
      if (message.rfind("error: ", 0) == 0)
      {
        message.erase(0, 7);
      }
      failures.push_back(message);
    }
  }
  std::string joined;
  for (const std::string& f : failures)
  {
    joined += (joined.empty() ? "" : "; ") + f;
  }
  if (joined.empty())
  {
    joined = "no backend to try";
  }
  throw RuntimeFailure(joined);
}

RenderContext::~RenderContext() = default;

vtkRenderWindow* RenderContext::renderWindow() const
{
  return mImpl->window;
}

void RenderContext::finish()
{
  mImpl->window->MakeCurrent();
  glFinish();
}

BackendChoice selectBackend(int& argc, char** argv, bool windowCommand, const std::string* sceneBackend)
{
  initializeProcess();
  BackendRequests requests;
  requests.windowCommand = windowCommand;
  int out = 1;
  for (int i = 1; i < argc; ++i)
  {
    const std::string arg = argv[i];
    if (arg == "--backend")
    {
      if (i + 1 >= argc)
      {
        throw InputError("--backend: expected a value (egl, osmesa, x, auto), found nothing");
      }
      requests.flag = argv[++i];
      continue;
    }
    if (arg.rfind("--backend=", 0) == 0)
    {
      requests.flag = arg.substr(10);
      continue;
    }
    argv[out++] = argv[i];
  }
  argc = out;
  argv[argc] = nullptr;
  if (const char* env = std::getenv("CLOUDLAYER_BACKEND"))
  {
    requests.environment = env;
  }
  if (sceneBackend)
  {
    requests.scene = *sceneBackend;
  }
  return resolveBackend(requests);
}

} // namespace cloudlayer::vtk
