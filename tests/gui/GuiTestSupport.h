#pragma once
// Shared by the QTest executables in tests/gui: where screenshots go and the main() that runs a test
// object under a display (Xvfb in CI).
#include <QApplication>
#include <QDir>
#include <QString>
#include <QSurfaceFormat>
#include <QTest>
#include <QVTKOpenGLNativeWidget.h>

#include <cstdio>

namespace graspbox::test
{

/// Path for a screenshot named `name`: in $GRASPBOX_GUI_SCREENSHOTS (created), else the temp folder.
inline QString screenshotPath(const QString& name)
{
  const QString dir = qEnvironmentVariable("GRASPBOX_GUI_SCREENSHOTS", QDir::tempPath());
  QDir().mkpath(dir);
  return dir + "/" + name;
}

/// Runs the QTest object T (constructed after the QApplication). Without a display: exit 77 (a skip
/// for ctest), or 1 with CI=true, where a GUI test must not skip.
template <class T>
int runGuiTest(const char* name, int argc, char** argv)
{
  if (qEnvironmentVariableIsEmpty("DISPLAY"))
  {
    if (qEnvironmentVariable("CI") == "true")
    {
      std::fprintf(stderr, "%s: no DISPLAY in CI: run under xvfb-run\n", name);
      return 1;
    }
    std::fprintf(stderr, "%s: no DISPLAY, skipped\n", name);
    return 77;
  }
  QSurfaceFormat::setDefaultFormat(QVTKOpenGLNativeWidget::defaultFormat());
  QApplication app(argc, argv);
  QApplication::setOrganizationName("GraspboxTest");
  T test;
  return QTest::qExec(&test, argc, argv);
}

} // namespace graspbox::test
