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
  // 'q', 'e' and closing the window end the loop through ExitEvent. Without an observer VTK 9.1
  // calls TerminateApp, after which its X event loop reads a null display and crashes.
  vtkNew<vtkCallbackCommand> exitCommand;
  exitCommand->SetClientData(interactor.GetPointer());
  exitCommand->SetCallback([](vtkObject*, unsigned long, void* data, void*) {
    static_cast<vtkRenderWindowInteractor*>(data)->SetDone(true);
  });
  interactor->AddObserver(vtkCommand::ExitEvent, exitCommand);
  // With --exit-after, a timer renders frames and ends the event loop after N of them.
  struct State
  {
    int rendered = 0;
    int limit = 0;
    vtkRenderWindowInteractor* interactor = nullptr;
  } state{ 0, exitAfter, interactor };
  vtkNew<vtkCallbackCommand> tick;
  if (exitAfter > 0)
  {
    tick->SetClientData(&state);
    tick->SetCallback([](vtkObject*, unsigned long, void* data, void*) {
      auto* s = static_cast<State*>(data);
      s->interactor->Render();
      if (++s->rendered >= s->limit)
      {
        s->interactor->ExitCallback();
      }
    });
    interactor->AddObserver(vtkCommand::TimerEvent, tick);
    interactor->CreateRepeatingTimer(10);
  }
  context->renderWindow()->Render();
  interactor->Start();
  interactor->SetRenderWindow(nullptr);
  std::cout << "sim_demo view: " << context->glInfo().renderer << ", " << state.rendered << " timed frames\n";
  return 0;
}

} // namespace sim_demo
