// graspbox: the desktop application; `graspbox --headless SCENARIO` renders screenshots offscreen.
#include "Headless.h"
#include "scene/GraspScene.h"
#include "util/Version.h"
#include "widgets/MainWindow.h"
#include "widgets/PlannerPanel.h"
#include "widgets/SceneView.h"

#include <QApplication>
#include <QElapsedTimer>
#include <QEventLoop>
#include <QPixmap>
#include <QSurfaceFormat>
#include <QTimer>
#include <QVTKOpenGLNativeWidget.h>
#include <QWindow>
#include <vtkCamera.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkRenderer.h>

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

namespace
{

void usage(std::ostream& out)
{
  out << "usage: graspbox [--scene FILE] [--object FILE] [--grasp-style ID] [--camera PRESET]\n"
         "       graspbox --headless SCENARIO [--output DIR]\n"
         "       graspbox --version | --help\n"
         "--screenshot PNG saves the window once it is shown, then exits.\n"
         "--grasp-style ID selects that grasp style in the style editor (its GRC and box widget "
         "are shown);\n"
         "--camera front|top|side|iso|fit sets the view.\n"
         "--measure prints the window's opening time, orbit frame rate and stepper redraw time, "
         "then exits.\n"
         "Opens the Graspbox window on the built-in scene (or FILE). --headless renders the "
         "scenario's\n"
         "screenshots without a window and exits (docs/headless.md).\n";
}

/// The OpenGL renderer's name, from VTK's capability report.
std::string glRenderer(vtkRenderWindow* window)
{
  std::istringstream report(window->ReportCapabilities());
  for (std::string line; std::getline(report, line);)
    if (line.rfind("OpenGL renderer string:", 0) == 0)
      return line.substr(23);
  return "unknown";
}

/// --measure: prints how long the window took to open with its scene, the frame time of an orbit
/// around it and the redraw time of the search stepper's events (docs/PERFORMANCE.md, "GUI").
/// Figures only; nothing is asserted.
int measure(graspbox::ui::MainWindow& window, const QElapsedTimer& sinceMain)
{
  using graspbox::ui::SceneView;
  // Until the window is on screen and its 3-D view has drawn one frame.
  QElapsedTimer wait;
  wait.start();
  while ((!window.windowHandle() || !window.windowHandle()->isExposed()) && wait.elapsed() < 10000)
    QApplication::processEvents(QEventLoop::AllEvents, 20);
  SceneView* view = window.sceneView();
  vtkGenericOpenGLRenderWindow* rw =
    vtkGenericOpenGLRenderWindow::SafeDownCast(view->vtkWidget()->renderWindow());
  view->render();
  rw->WaitForCompletion();
  QApplication::processEvents();
  const double openMs = sinceMain.nsecsElapsed() / 1e6;
  std::cout << "graspbox --measure: OpenGL renderer" << glRenderer(rw) << ", 3-D view "
            << view->vtkWidget()->width() << " x " << view->vtkWidget()->height() << " px\n";
  std::cout << "window open with its scene: " << openMs
            << " ms (from main() to the first frame of the 3-D view)\n";

  // Orbit: the camera turns 3 degrees per frame, one full turn; each frame rendered and finished;
  // with 8x multisampling (the default) and without.
  vtkCamera* camera = view->scene().renderer()->GetActiveCamera();
  const int frames = 120;
  const int saved = view->multiSamples();
  for (int samples : { 8, 0 })
  {
    view->setMultiSamples(samples); // renders, which applies the context's limit
    rw->WaitForCompletion();
    const int used = view->multiSamples();
    QElapsedTimer orbit;
    orbit.start();
    for (int i = 0; i < frames; ++i)
    {
      camera->Azimuth(3.0);
      view->scene().renderer()->ResetCameraClippingRange();
      rw->Render();
      rw->WaitForCompletion();
      QApplication::processEvents();
    }
    const double frameMs = orbit.nsecsElapsed() / 1e6 / frames;
    std::cout << "orbit, " << (used ? std::to_string(used) + "x multisampling" : "no multisampling")
              << ": " << frames << " frames, " << frameMs << " ms per frame, " << 1000.0 / frameMs
              << " frames/s\n";
  }
  view->setMultiSamples(saved);

  // Stepper: plan (seed 1, the panel's defaults), then show every traced event once.
  graspbox::ui::PlannerPanel* planner = window.plannerPanel();
  QEventLoop loop;
  QObject::connect(planner, &graspbox::ui::PlannerPanel::planFinished, &loop, &QEventLoop::quit);
  planner->plan();
  if (planner->running())
    loop.exec();
  if (!planner->result() || planner->result()->trace.empty())
  {
    std::cout << "stepper: no trace (the plan failed)\n";
    return 1;
  }
  const int events = static_cast<int>(planner->result()->trace.size());
  for (int samples : { 8, 0 })
  {
    view->setMultiSamples(samples);
    std::vector<double> ms;
    for (int i = 0; i < events; ++i)
    {
      QElapsedTimer t;
      t.start();
      planner->showEvent(i);         // posture, contacts, label, render
      QApplication::processEvents(); // the deferred redraws of the posture change, if any
      rw->WaitForCompletion();
      ms.push_back(t.nsecsElapsed() / 1e6);
    }
    std::sort(ms.begin(), ms.end());
    const int used = view->multiSamples();
    std::cout << "stepper, "
              << (used ? std::to_string(used) + "x multisampling" : "no multisampling") << ": "
              << events << " events, median " << ms[ms.size() / 2] << " ms, max " << ms.back()
              << " ms per event (posture, contacts and label set, frame rendered and finished)\n";
  }
  view->setMultiSamples(saved);
  return 0;
}

} // namespace

int main(int argc, char** argv)
{
  QElapsedTimer sinceMain;
  sinceMain.start();
  // The headless mode renders without Qt: handled before anything Qt is constructed.
  if (argc > 1 && std::strcmp(argv[1], "--headless") == 0)
    return runHeadless(argc, argv);
  std::string scene, object, screenshot, camera;
  int style = 0;
  bool measuring = false;
  for (int i = 1; i < argc; ++i)
  {
    const std::string a = argv[i];
    if (a == "--version")
    {
      std::cout << "graspbox " << graspbox::kVersion << "\n";
      return 0;
    }
    if (a == "--help" || a == "-h")
    {
      usage(std::cout);
      return 0;
    }
    if (a == "--screenshot" && i + 1 < argc)
    {
      screenshot = argv[++i];
      continue;
    }
    if (a == "--measure")
    {
      measuring = true;
      continue;
    }
    if (a == "--grasp-style" && i + 1 < argc)
    {
      style = std::atoi(argv[++i]);
      continue;
    }
    if (a == "--camera" && i + 1 < argc)
    {
      camera = argv[++i];
      continue;
    }
    if ((a == "--scene" || a == "--object") && i + 1 < argc)
    {
      (a == "--scene" ? scene : object) = argv[++i];
      continue;
    }
    std::cerr << "graspbox: unknown argument '" << a << "'\n";
    usage(std::cerr);
    return 2;
  }
  const char* display = std::getenv("DISPLAY");
  const char* wayland = std::getenv("WAYLAND_DISPLAY");
  if ((!display || !*display) && (!wayland || !*wayland))
  {
    std::cerr
      << "graspbox: no display available (DISPLAY is not set), so the window cannot open.\n"
         "  For screenshots without a window use the headless mode: graspbox --headless SCENARIO\n"
         "  (see docs/headless.md), or run under a virtual X server: xvfb-run -a graspbox\n";
    return 1;
  }
  QSurfaceFormat::setDefaultFormat(QVTKOpenGLNativeWidget::defaultFormat());
  QApplication app(argc, argv);
  QApplication::setApplicationName("Graspbox");
  QApplication::setOrganizationName("Graspbox");
  QApplication::setApplicationVersion(graspbox::kVersion);
  graspbox::ui::MainWindow window;
  if (measuring)
    window.resize(1280, 860); // the same size on every run, whatever the saved layout
  window.show();
  window.openScene(QString::fromStdString(scene));
  if (!object.empty())
    window.openObject(QString::fromStdString(object));
  if (style != 0 && !window.selectStyle(style))
    std::cerr << "graspbox: no grasp style " << style << "\n";
  if (!camera.empty())
  {
    try
    {
      window.sceneView()->setCamera(graspbox::ui::cameraPresetFromName(camera));
    }
    catch (const std::exception& e)
    {
      std::cerr << "graspbox: " << e.what() << "\n";
      return 2;
    }
  }
  if (measuring)
    return measure(window, sinceMain);
  if (!screenshot.empty())
  {
    // Grab the whole window (the 3-D view included) once it has been painted, then quit.
    QTimer::singleShot(1500, &window,
      [&window, screenshot]
      {
        const bool ok = window.grab().save(QString::fromStdString(screenshot));
        if (!ok)
          std::cerr << "graspbox: cannot write " << screenshot << "\n";
        QApplication::exit(ok ? 0 : 1);
      });
  }
  return app.exec();
}
