// graspbox: the desktop application; `graspbox --headless SCENARIO` renders screenshots offscreen.
#include "Headless.h"
#include "planner/Reachability.h"
#include "scene/GraspScene.h"
#include "scene/ObjectMoveWidget.h"
#include "util/Paths.h"
#include "util/Version.h"
#include "widgets/Document.h"
#include "widgets/GraspSetPanel.h"
#include "widgets/HandPreview.h"
#include "widgets/MainWindow.h"
#include "widgets/NewHandWizard.h"
#include "widgets/PlannerPanel.h"
#include "widgets/SceneView.h"

#include <QApplication>
#include <QElapsedTimer>
#include <QEventLoop>
#include <QMouseEvent>
#include <QOpenGLWindow>
#include <QPixmap>
#include <QSettings>
#include <QSurfaceFormat>
#include <QTemporaryDir>
#include <QTimer>
#include <QUndoStack>
#include <QVTKOpenGLWindow.h>
#include <vtkRenderWindow.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

namespace
{

/// The OpenGL renderer's name, from VTK's capability report.
std::string glRenderer(vtkRenderWindow* window)
{
  std::istringstream report(window->ReportCapabilities());
  for (std::string line; std::getline(report, line);)
    if (line.rfind("OpenGL renderer string:", 0) == 0)
      return line.substr(23);
  return "unknown";
}

/// Counts the frames the 3-D view's window puts on screen and waits for the next one.
class FrameCounter
{
public:
  explicit FrameCounter(QOpenGLWindow* window)
  {
    QObject::connect(window, &QOpenGLWindow::frameSwapped, [this] { ++swapped_; });
  }
  int swapped() const
  {
    return swapped_;
  }
  /// Processes events until a frame after `before` has been swapped (at most `timeoutMs`).
  bool waitPast(int before, int timeoutMs = 5000) const
  {
    QElapsedTimer t;
    t.start();
    while (swapped_ <= before && t.elapsed() < timeoutMs)
      QApplication::processEvents(QEventLoop::AllEvents);
    return swapped_ > before;
  }

private:
  int swapped_ = 0;
};

/// One step of the window measured for responsiveness: `start` is called, then events are
/// processed until `ready()`; `longestMs` is the longest the window's thread was busy in one go
/// (the call itself, or a gap between two turns of the event loop, seen by a 0 ms timer), what a
/// user feels as a frozen window; `readyMs` the time until ready (work on other threads included).
struct StepTime
{
  double longestMs = 0.0;
  double readyMs = 0.0;
  bool ready = false;
};

template<class Start, class Ready>
StepTime timeStep(Start start, Ready ready, int timeoutMs = 10000)
{
  QElapsedTimer clock;
  clock.start();
  StepTime out;
  qint64 last = 0;
  const auto turn = [&]
  {
    const qint64 now = clock.nsecsElapsed();
    out.longestMs = std::max(out.longestMs, (now - last) / 1e6);
    last = now;
  };
  start();
  turn();
  QTimer tick;
  tick.setInterval(0);
  QObject::connect(&tick, &QTimer::timeout, turn);
  tick.start();
  while (!(out.ready = ready()) && clock.elapsed() < timeoutMs)
    QApplication::processEvents(QEventLoop::AllEvents);
  tick.stop();
  turn();
  out.readyMs = clock.nsecsElapsed() / 1e6;
  return out;
}

std::string describe(const StepTime& t)
{
  std::ostringstream out;
  out << "longest " << t.longestMs << " ms, ready " << t.readyMs << " ms"
      << (t.ready ? "" : " (not ready: timed out)");
  return out.str();
}

/// Median and maximum of a list of times (ms).
std::string medianMax(std::vector<double> ms)
{
  std::sort(ms.begin(), ms.end());
  std::ostringstream out;
  out << "median " << ms[ms.size() / 2] << " ms, max " << ms.back() << " ms";
  return out.str();
}

/// --measure: prints how long the window took to open with its scene, the frame times of an orbit
/// with the mouse and the redraw time of the search stepper's events (docs/PERFORMANCE.md, "GUI").
/// Every time runs until the frame is on screen (the view's window swapped its buffers). Figures
/// only; nothing is asserted.
// Orbit: the left button held at the view's centre and the mouse moved 4 px at a time, 120
// moves, as a user drags; each move is timed until its frame is on screen. The view draws these
// frames without multisampling (SceneView::setSmoothWhileMoving), then the still frame with it;
// a second orbit keeps multisampling on while moving.
void measureOrbit(graspbox::ui::SceneView* view, FrameCounter& frames)
{
  QVTKOpenGLWindow* gl = view->vtkWindow();
  vtkRenderWindow* rw = gl->renderWindow();
  const QPointF centre(gl->width() / 2.0, gl->height() / 2.0);
  auto mouse = [gl](QEvent::Type type, const QPointF& pos, Qt::MouseButtons buttons)
  {
    QMouseEvent e(
      type, pos, gl->mapToGlobal(pos.toPoint()), Qt::LeftButton, buttons, Qt::NoModifier);
    QApplication::sendEvent(gl, &e);
  };
  view->setMultiSamples(8);
  for (bool smooth : { false, true })
  {
    view->setSmoothWhileMoving(smooth);
    mouse(QEvent::MouseButtonPress, centre, Qt::LeftButton);
    std::vector<double> ms;
    QPointF pos = centre;
    for (int i = 0; i < 120; ++i)
    {
      pos.rx() += (i / 30) % 2 == 0 ? 4 : -4; // right, left, right, left: stays in the view
      const int before = frames.swapped();
      QElapsedTimer t;
      t.start();
      mouse(QEvent::MouseMove, pos, Qt::LeftButton);
      frames.waitPast(before);
      ms.push_back(t.nsecsElapsed() / 1e6);
    }
    const int samplesMoving = rw->GetMultiSamples();
    mouse(QEvent::MouseButtonRelease, pos, Qt::NoButton);
    // The still frame, drawn when the move has ended (SceneView's timer).
    const int before = frames.swapped();
    QElapsedTimer still;
    still.start();
    while (view->moving() && still.elapsed() < 5000)
      QApplication::processEvents(QEventLoop::AllEvents);
    frames.waitPast(before);
    std::vector<double> sorted = ms;
    std::sort(sorted.begin(), sorted.end());
    double sum = 0;
    for (double m : ms)
      sum += m;
    std::cout << "orbit, " << (samplesMoving ? std::to_string(samplesMoving) + "x" : "no")
              << " multisampling while moving: 120 mouse moves, " << sum / ms.size()
              << " ms per frame (" << 1000.0 * ms.size() / sum << " frames/s), " << medianMax(ms)
              << "; then the still frame with " << rw->GetMultiSamples() << "x\n";
  }
  view->setSmoothWhileMoving(false);
}

// Stepper: plan (seed 1, the panel's defaults), then show every traced event once, each timed
// until its frame is on screen: as Play or a drag of the stepper's slider shows them (a moving
// sequence: no multisampling), then as single steps (Next clicked, each drawn at once without
// multisampling and its still frame with it 120 ms later, waited for before the next step).
int measureStepper(graspbox::ui::MainWindow& window, FrameCounter& frames)
{
  using graspbox::ui::SceneView;
  SceneView* view = window.sceneView();
  vtkRenderWindow* rw = view->vtkWindow()->renderWindow();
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
  auto untilStill = [&]
  {
    while (view->moving())
      QApplication::processEvents(QEventLoop::AllEvents);
  };
  view->setMultiSamples(8);
  untilStill();
  std::vector<double> playing, steps, stills;
  view->setMoving(SceneView::Motion::Stepper, true);
  for (int i = 0; i < events; ++i)
  {
    const int before = frames.swapped();
    QElapsedTimer t;
    t.start();
    planner->showEvent(i); // posture, contacts, label, frame
    frames.waitPast(before);
    playing.push_back(t.nsecsElapsed() / 1e6);
  }
  view->setMoving(SceneView::Motion::Stepper, false);
  untilStill();
  for (int i = 0; i < events; ++i)
  {
    int before = frames.swapped();
    QElapsedTimer t;
    t.start();
    planner->showEvent(i);
    frames.waitPast(before);
    steps.push_back(t.nsecsElapsed() / 1e6);
    before = frames.swapped();
    t.restart();
    untilStill();
    frames.waitPast(before);
    stills.push_back(t.nsecsElapsed() / 1e6 - 120.0); // less the still timer's 120 ms
  }
  std::cout << "stepper, playing (no multisampling while moving): " << events << " events, "
            << medianMax(playing)
            << " per event (posture, contacts and label set, frame on screen)\n";
  std::cout << "stepper, single steps: " << medianMax(steps)
            << " per event to its frame on screen; then its still frame with "
            << rw->GetMultiSamples() << "x multisampling: " << medianMax(stills)
            << " (after the 120 ms wait)\n";
  return 0;
}

// Object drag: the object's transform widget dragged in 60 steps (1 mm and 0.01 rad each, out and
// back) while kept resting on the support, each step timed until its frame is on screen (moving
// frames: no multisampling); then the drag's one edit undone.
void measureObjectDrag(graspbox::ui::MainWindow& window, FrameCounter& frames)
{
  using graspbox::ui::SceneView;
  SceneView* view = window.sceneView();
  graspbox::ui::Document* doc = window.document();
  if (!doc->workspace().object)
  {
    std::cout << "object drag: no object\n";
    return;
  }
  view->setKeepOnSupport(true);
  view->setObjectWidgetEnabled(true);
  graspbox::ui::ObjectMoveWidget& widget = view->objectWidget();
  const Eigen::Isometry3d start = doc->workspace().object->pose;
  std::vector<double> ms;
  widget.beginInteraction();
  for (int i = 1; i <= 60; ++i)
  {
    const int k = i <= 30 ? i : 60 - i;
    Eigen::Isometry3d p = start;
    p.translation() += Eigen::Vector3d(0.001 * k, 0.0005 * k, 0.0);
    p.linear() = Eigen::AngleAxisd(0.01 * k, Eigen::Vector3d::UnitZ()) * start.linear();
    const int before = frames.swapped();
    QElapsedTimer t;
    t.start();
    widget.interactTo(p);
    frames.waitPast(before);
    ms.push_back(t.nsecsElapsed() / 1e6);
  }
  widget.endInteraction();
  doc->undoStack()->undo();
  view->setObjectWidgetEnabled(false);
  std::cout << "object drag, kept on the support: 60 moves, " << medianMax(ms)
            << " per move (object settled, its actor, OCPs and widget moved, frame on screen)\n";
}

// Reachability: core's map of every style of the scene's hand on its object (what the view's
// worker thread computes), each timed; the first includes the search world's build.
void measureReachability(graspbox::ui::MainWindow& window)
{
  const graspbox::Workspace& ws = window.document()->workspace();
  if (!ws.hand || !ws.object)
    return;
  std::cout << "reachability (core, per style):";
  for (const graspbox::GraspStyle& s : ws.hand->styles)
  {
    QElapsedTimer t;
    t.start();
    const graspbox::ReachabilityMap map = graspbox::reachability(ws, s.id, ws.initialPosture);
    std::cout << " " << s.id << " " << t.nsecsElapsed() / 1e6 << " ms (" << map.candidates.size()
              << " poses);";
  }
  std::cout << "\n";
}

// The wizard's mount widget: "Show in the view" timed (core composes, the preview's actors, the
// widget), then 30 moves of the widget (1 mm and 0.01 rad each along the hand root's axes), each
// timed until the preview's frame is drawn (its render is synchronous once the window is exposed).
void measureMountDrag(
  graspbox::ui::NewHandWizard& wz, std::vector<std::pair<std::string, StepTime>>& steps)
{
  QElapsedTimer t;
  for (t.start(); wz.preview()->frameImage().isNull() && t.elapsed() < 5000;)
    QCoreApplication::processEvents(QEventLoop::AllEvents, 20);
  const StepTime show = timeStep([&] { wz.previewComposition(); },
    [&] { return !wz.composing() && !wz.preview()->drawing() && wz.preview()->mountWidget(); });
  steps.push_back({ "show in the view (compose, the preview, the mount widget)", show });
  if (!show.ready)
    return;
  graspbox::ui::ObjectMoveWidget& widget = *wz.preview()->mountWidget();
  Eigen::Isometry3d p = widget.objectPose();
  std::vector<double> ms;
  widget.beginInteraction();
  for (int k = 0; k < 30; ++k)
  {
    p.translate(Eigen::Vector3d(0.001, 0, 0));
    p.rotate(Eigen::AngleAxisd(0.01, Eigen::Vector3d::UnitZ()));
    t.restart();
    widget.interactTo(p);
    ms.push_back(t.nsecsElapsed() / 1e6);
  }
  widget.endInteraction();
  std::cout << "new hand wizard, mount drag: 30 moves, " << medianMax(ms)
            << " per move (the hand's links moved, the mount's fields set, the preview drawn)\n";
}

// New Hand wizard: the shipped iiwa7 + Allegro composed (the robot page's Next: core loads and
// composes the URDFs), the palm chosen (Next: core's startHand), the table checked (Finish: core's
// resolveHandDescription), then the hand opened in the window until its frame is on screen; each
// step timed. The window's workspace is the new hand afterwards, so this runs last.
void measureNewHandWizard(graspbox::ui::MainWindow& window, FrameCounter& frames)
{
  const std::string robots = graspbox::resourcePath("robots/iiwa7_allegro");
  std::vector<std::pair<std::string, StepTime>> steps;
  QElapsedTimer t;
  const bool ok = window.runNewHandWizard(
    [&](graspbox::ui::NewHandWizard& wz)
    {
      wz.setComposed(QString::fromStdString(robots + "/iiwa7/iiwa7.urdf"),
        QString::fromStdString(robots + "/allegro_hand/allegro_hand_right.urdf"), "ee_link",
        Eigen::Vector3d(0.095, 0, 0), Eigen::Vector3d(0, 90, 0),
        Eigen::Vector3d(0.1, -0.15, 0.752));
      // Shown, the mount dragged (the fields changed), then Next: core composes again.
      measureMountDrag(wz, steps);
      using Wizard = graspbox::ui::NewHandWizard;
      steps.push_back({ "robot page (load and compose the URDFs, the preview)",
        timeStep([&] { wz.next(); },
          [&] { return wz.currentId() == Wizard::PalmPage && !wz.preview()->drawing(); }) });
      wz.setPalmLink("base_link");
      steps.push_back({ "palm page (core's startHand)",
        timeStep([&] { wz.next(); }, [&] { return wz.currentId() == Wizard::FingersPage; }) });
      t.start();
      wz.accept();
    });
  // Finish: the wizard closed and core's work started, then (worker thread) the new workspace's
  // models, the window's adoption and its robot over a few moving frames; then, separately, the
  // view's still frame with multisampling, 120 ms later, as after any motion of the view.
  const double closing = t.nsecsElapsed() / 1e6;
  if (!ok)
  {
    std::cout << "new hand wizard: did not finish\n";
    return;
  }
  using graspbox::ui::SceneView;
  SceneView* view = window.sceneView();
  int adopted = -1;
  const QMetaObject::Connection c = QObject::connect(window.document(),
    &graspbox::ui::Document::workspaceChanged, [&] { adopted = frames.swapped(); });
  StepTime finish = timeStep([] {},
    [&]
    {
      return !window.openingNewHand() && adopted >= 0 && !view->loading() &&
        frames.swapped() > adopted;
    });
  QObject::disconnect(c);
  finish.longestMs = std::max(finish.longestMs, closing);
  finish.readyMs += closing;
  steps.push_back({ "finish (check the table, open the hand, its frames on screen)", finish });
  const int before = frames.swapped();
  steps.push_back({ "  then the main view's still frame (its multisampling)",
    timeStep([] {}, [&] { return !view->moving() && frames.swapped() > before; }) });
  std::cout << "new hand wizard (iiwa7 + Allegro), each step: the window's longest busy stretch "
               "and the time until done:\n";
  for (const auto& [name, step] : steps)
    std::cout << "  " << name << ": " << describe(step) << "\n";
}

int measure(graspbox::ui::MainWindow& window, const QElapsedTimer& sinceMain)
{
  using graspbox::ui::SceneView;
  SceneView* view = window.sceneView();
  QVTKOpenGLWindow* gl = view->vtkWindow();
  FrameCounter frames(gl);
  // Until the 3-D view has put its first frame on screen.
  frames.waitPast(0, 10000);
  const double openMs = sinceMain.nsecsElapsed() / 1e6;
  vtkRenderWindow* rw = gl->renderWindow();
  std::cout << "graspbox --measure: OpenGL renderer" << glRenderer(rw) << ", 3-D view "
            << gl->width() << " x " << gl->height() << " px\n";
  std::cout << "window open with its scene: " << openMs
            << " ms (from main() to the first frame of the 3-D view on screen)\n";

  const int saved = view->multiSamples();
  measureOrbit(view, frames);
  measureObjectDrag(window, frames);
  const int status = measureStepper(window, frames);
  measureReachability(window);
  measureNewHandWizard(window, frames);
  view->setMultiSamples(saved);
  return status;
}

/// The window's command line.
struct WindowOptions
{
  std::string scene, object, screenshot, camera, grasps;
  int graspRow = -1;
  int style = 0;
  bool measuring = false;
};

/// argv into opt (CLI11, as graspbox-cli and the headless mode); an exit status for --version,
/// --help and usage errors.
std::optional<int> parseWindowOptions(int argc, char** argv, WindowOptions& opt)
{
  CLI::App app{ "Opens the Graspbox window on the built-in scene (or --scene FILE). "
                "`graspbox --headless SCENARIO... [--help]` renders scenarios' screenshots without "
                "a window and exits (docs/headless.md).",
    "graspbox" };
  app.set_version_flag("--version", std::string("graspbox ") + graspbox::kVersion);
  app.add_option("--scene", opt.scene, "scene file (*.scene.yaml)");
  app.add_option("--object", opt.object, "object: mesh file, *.object.yaml sidecar or URDF");
  app.add_option(
    "--grasps", opt.grasps, "a plan JSON or batch JSON-lines file, opened in the grasp-set panel");
  app.add_option("--grasp-row", opt.graspRow, "with --grasps: show its N-th row (from 0)")
    ->check(CLI::NonNegativeNumber);
  app.add_option("--grasp-style", opt.style,
    "select that grasp style in the style editor (its GRC and box widget are shown)");
  app.add_option("--camera", opt.camera,
    "front, top, side, iso, fit or hand (the palm, the fingers and the selected style's GRC)");
  app.add_option("--screenshot", opt.screenshot, "save the window once it is shown, then exit");
  app.add_flag("--measure", opt.measuring,
    "print the window's opening time, orbit frame rate, object drag frame time, stepper redraw "
    "time and the New Hand wizard's step times, then exit");
  try
  {
    app.parse(argc, argv);
  }
  catch (const CLI::ParseError& e)
  {
    return app.exit(e) == 0 ? 0 : 2;
  }
  return std::nullopt;
}

/// The files and the view the command line asks for, in the window; an exit status for a bad
/// camera name.
std::optional<int> openStartupFiles(graspbox::ui::MainWindow& window, const WindowOptions& opt)
{
  window.openScene(QString::fromStdString(opt.scene));
  if (!opt.object.empty())
    window.openObject(QString::fromStdString(opt.object));
  if (!opt.grasps.empty() && window.openGrasps(QString::fromStdString(opt.grasps)) &&
    opt.graspRow >= 0 && !window.graspSetPanel()->showRow(opt.graspRow))
    std::cerr << "graspbox: row " << opt.graspRow << " of " << opt.grasps
              << " has no grasp to show\n";
  if (opt.style != 0 && !window.selectStyle(opt.style))
    std::cerr << "graspbox: no grasp style " << opt.style << "\n";
  if (!opt.camera.empty())
  {
    try
    {
      window.sceneView()->setCamera(graspbox::ui::cameraPresetFromName(opt.camera));
    }
    catch (const std::exception& e)
    {
      std::cerr << "graspbox: " << e.what() << "\n";
      return 2;
    }
  }
  return std::nullopt;
}

} // namespace

int main(int argc, char** argv)
{
  QElapsedTimer sinceMain;
  sinceMain.start();
  // The headless mode renders without Qt: handled before anything Qt is constructed.
  if (argc > 1 && std::strcmp(argv[1], "--headless") == 0)
    return runHeadless(argc, argv);
  WindowOptions opt;
  if (const std::optional<int> exit = parseWindowOptions(argc, argv, opt))
    return *exit;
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
  QSurfaceFormat::setDefaultFormat(QVTKOpenGLWindow::defaultFormat());
  // The 3-D view's window asks Qt for each repaint; Qt's default waits 5 ms before it paints
  // (to merge requests), which on a software renderer is a third of a frame. Graspbox merges its
  // own redraws (SceneView::requestRender), so the paint follows at once unless set otherwise.
  if (!qEnvironmentVariableIsSet("QT_QPA_UPDATE_IDLE_TIME"))
    qputenv("QT_QPA_UPDATE_IDLE_TIME", "0");
  QApplication app(argc, argv);
  QApplication::setApplicationName("Graspbox");
  QApplication::setOrganizationName("Graspbox");
  QApplication::setApplicationVersion(graspbox::kVersion);
  // --measure: the default layout on every machine, whatever layout the user saved.
  QTemporaryDir freshSettings;
  if (opt.measuring)
  {
    QSettings::setDefaultFormat(QSettings::IniFormat);
    QSettings::setPath(QSettings::IniFormat, QSettings::UserScope, freshSettings.path());
  }
  graspbox::ui::MainWindow window;
  if (opt.measuring)
    window.resize(1280, 860); // the same size on every run, whatever the saved layout
  window.show();
  if (const std::optional<int> exit = openStartupFiles(window, opt))
    return *exit;
  if (opt.measuring)
    return measure(window, sinceMain);
  if (!opt.screenshot.empty())
  {
    // Grab the whole window (the 3-D view included) once it has been painted, then quit.
    QTimer::singleShot(1500, &window,
      [&window, screenshot = opt.screenshot]
      {
        const bool ok = window.screenshot().save(QString::fromStdString(screenshot));
        if (!ok)
          std::cerr << "graspbox: cannot write " << screenshot << "\n";
        QApplication::exit(ok ? 0 : 1);
      });
  }
  return app.exec();
}
