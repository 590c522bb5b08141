// `sim_demo view [SCENE]`: the placeholder scene in an interactive X window (trackball camera).
#include <iostream>

#include <vtkCallbackCommand.h>
#include <vtkInteractorStyleTrackballCamera.h>
#include <vtkNew.h>
#include <vtkRenderWindow.h>
#include <vtkRenderWindowInteractor.h>

#include "cloudlayer/Errors.h"
#include "cloudlayer/vtk/RenderContext.h"

#include "Commands.h"
#include "PlaceholderScene.h"

namespace sim_demo
{

int viewCommand(const Args& args)
{
  const CommandSpec spec{ "view", "sim_demo view [SCENE] [--size WxH]",
    "Show the scene in an interactive X window (needs DISPLAY). Until scene files land (issue #6)\n"
    "it shows the placeholder scene; drag to turn the camera, q to quit.",
    { backendOption(), { "--size", "WxH", "window size (default 1280x720)" },
      { "--exit-after", "N", "close after N rendered frames, 1..100000 (for tests)" } },
    1, "SCENE" };
  const ParsedArgs parsed = parseCommandLine(spec, args);
  if (parsed.has("--help"))
  {
    std::cout << helpText(spec);
    return 0;
  }
  if (!parsed.positionals.empty())
  {
    throw cloudlayer::RuntimeFailure("sim_demo view: scene files are not read yet (issue #6); "
                                     "run without SCENE for the placeholder scene");
  }
  const auto [width, height] = parsed.sizeValue("--size", { 1280, 720 });
  const int exitAfter = parsed.intValue("--exit-after", 0, 1, 100000);
  const cloudlayer::BackendChoice backend = chooseBackend(parsed, true);
  for (cloudlayer::BackendKind kind : backend.candidates)
  {
    if (kind != cloudlayer::BackendKind::X)
    {
      throw cloudlayer::InputError("sim_demo view: --backend " + std::string(backendName(kind)) +
        ": expected x (an interactive window needs X)");
    }
  }
  cloudlayer::vtk::RenderContextOptions options;
  options.width = width;
  options.height = height;
  options.window = true;
  auto context = cloudlayer::vtk::RenderContext::open(backend, options);
  PlaceholderScene scene(context->renderWindow(), PlaceholderSettings{});
  context->renderWindow()->SetWindowName("cloudlayer sim_demo view");

  vtkNew<vtkRenderWindowInteractor> interactor;
  vtkNew<vtkInteractorStyleTrackballCamera> style;
  interactor->SetInteractorStyle(style);
  interactor->SetRenderWindow(context->renderWindow());
  interactor->Initialize();
  int rendered = 0;
  vtkNew<vtkCallbackCommand> counter;
  struct State
  {
    int* rendered;
    int limit;
    vtkRenderWindowInteractor* interactor;
  } state{ &rendered, exitAfter, interactor };
  counter->SetClientData(&state);
  counter->SetCallback([](vtkObject*, unsigned long, void* data, void*) {
    auto* s = static_cast<State*>(data);
    if (s->limit > 0 && ++*s->rendered >= s->limit)
    {
      s->interactor->TerminateApp();
    }
  });
  context->renderWindow()->AddObserver(vtkCommand::EndEvent, counter);
  if (exitAfter > 0)
  {
    interactor->CreateRepeatingTimer(10);
    vtkNew<vtkCallbackCommand> tick;
    tick->SetClientData(context->renderWindow());
    tick->SetCallback([](vtkObject*, unsigned long, void* data, void*) {
      static_cast<vtkRenderWindow*>(data)->Render();
    });
    interactor->AddObserver(vtkCommand::TimerEvent, tick);
    context->renderWindow()->Render();
    interactor->Start();
  }
  else
  {
    context->renderWindow()->Render();
    interactor->Start();
  }
  std::cout << "sim_demo view: " << context->glInfo().renderer << ", " << rendered << " frames\n";
  return 0;
}

} // namespace sim_demo
