// graspbox: the desktop application; `graspbox --headless SCENARIO` renders screenshots offscreen.
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <string>

#include <QApplication>
#include <QPixmap>
#include <QTimer>
#include <QSurfaceFormat>
#include <QVTKOpenGLNativeWidget.h>

#include "Headless.h"
#include "util/Version.h"
#include "scene/GraspScene.h"
#include "widgets/MainWindow.h"
#include "widgets/SceneView.h"

namespace {

void usage(std::ostream& out)
{
  out << "usage: graspbox [--scene FILE] [--object FILE] [--grasp-style ID] [--camera PRESET]\n"
         "       graspbox --headless SCENARIO [--output DIR]\n"
         "       graspbox --version | --help\n"
         "--screenshot PNG saves the window once it is shown, then exits.\n"
         "--grasp-style ID selects that grasp style in the style editor (its GRC and box widget are shown);\n"
         "--camera front|top|side|iso|fit sets the view.\n"
         "Opens the Graspbox window on the built-in scene (or FILE). --headless renders the scenario's\n"
         "screenshots without a window and exits (docs/headless.md).\n";
}

}  // namespace

int main(int argc, char** argv)
{
  // The headless mode renders without Qt: handled before anything Qt is constructed.
  if (argc > 1 && std::strcmp(argv[1], "--headless") == 0)
    return runHeadless(argc, argv);
  std::string scene, object, screenshot, camera;
  int style = 0;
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
    std::cerr << "graspbox: no display available (DISPLAY is not set), so the window cannot open.\n"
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
  if (!screenshot.empty())
  {
    // Grab the whole window (the 3-D view included) once it has been painted, then quit.
    QTimer::singleShot(1500, &window, [&window, screenshot] {
      const bool ok = window.grab().save(QString::fromStdString(screenshot));
      if (!ok)
        std::cerr << "graspbox: cannot write " << screenshot << "\n";
      QApplication::exit(ok ? 0 : 1);
    });
  }
  return app.exec();
}
