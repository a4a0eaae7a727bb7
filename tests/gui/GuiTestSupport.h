#pragma once
// Shared by the QTest executables in tests/gui: where screenshots go, a window shown with the
// default scene, answering message boxes, and the main() that runs a test object under a display
// (Xvfb in CI).
#include "hand/HandDescription.h"
#include "widgets/MainWindow.h"

#include <QAbstractButton>
#include <QApplication>
#include <QDir>
#include <QMessageBox>
#include <QPointer>
#include <QString>
#include <QSurfaceFormat>
#include <QTest>
#include <QTimer>
#include <QVTKOpenGLWindow.h>

#include <cstdio>
#include <memory>

namespace graspbox::test
{

/// The index of the style with Kapandji id `id` in the hand's list, -1 when none.
inline int styleIndex(const graspbox::HandDescription& hand, int id)
{
  for (int k = 0; k < static_cast<int>(hand.styles.size()); ++k)
    if (hand.styles[k].id == id)
      return k;
  return -1;
}

/// Path for a screenshot named `name`: in $GRASPBOX_GUI_SCREENSHOTS (created), else the temp
/// folder.
inline QString screenshotPath(const QString& name)
{
  const QString dir = qEnvironmentVariable("GRASPBOX_GUI_SCREENSHOTS", QDir::tempPath());
  QDir().mkpath(dir);
  return dir + "/" + name;
}

/// Shows `w`, waits until it is on screen and opens the built-in default scene in it. False, with a
/// warning naming the step, when one of them fails (use as QVERIFY(showDefaultScene(w))).
inline bool showDefaultScene(graspbox::ui::MainWindow* w)
{
  w->show();
  if (!QTest::qWaitForWindowExposed(w))
  {
    qWarning("the window was not exposed");
    return false;
  }
  if (!w->openScene())
  {
    qWarning("the default scene did not open");
    return false;
  }
  return true;
}

/// What a message box said, and that one was shown (answerNextDialog).
struct Dialog
{
  bool shown = false;
  QString text;
  QPointer<QTimer> timer;
  /// Stops waiting for a message box.
  void stop()
  {
    if (timer)
      timer->deleteLater();
  }
};

/// Answers the next modal message box that appears within `timeoutMs` with `button` (or closes it
/// when it has no such button); the result says whether one was shown and its text.
inline std::shared_ptr<Dialog> answerNextDialog(
  QMessageBox::StandardButton button, int timeoutMs = 10000)
{
  auto seen = std::make_shared<Dialog>();
  auto* timer = new QTimer(qApp);
  timer->setInterval(20);
  seen->timer = timer;
  auto ticks = std::make_shared<int>(0);
  const int maxTicks = timeoutMs / 20;
  QObject::connect(timer, &QTimer::timeout,
    [timer, button, seen, ticks, maxTicks]
    {
      auto* box = qobject_cast<QMessageBox*>(QApplication::activeModalWidget());
      if (!box)
      {
        if (++*ticks > maxTicks)
        {
          timer->stop();
          timer->deleteLater();
        }
        return;
      }
      seen->shown = true;
      seen->text = box->text();
      if (QAbstractButton* b = box->button(button))
        b->click();
      else
        box->close();
      timer->stop();
      timer->deleteLater();
    });
  timer->start();
  return seen;
}

/// Runs the QTest object T (constructed after the QApplication). Without a display: exit 77 (a skip
/// for ctest), or 1 with CI=true, where a GUI test must not skip.
template<class T>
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
  QSurfaceFormat::setDefaultFormat(QVTKOpenGLWindow::defaultFormat());
  QApplication app(argc, argv);
  QApplication::setOrganizationName("GraspboxTest");
  T test;
  return QTest::qExec(&test, argc, argv);
}

} // namespace graspbox::test
