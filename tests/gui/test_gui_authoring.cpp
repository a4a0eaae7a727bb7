// Authoring a style against its own hand in the window (issue "authoring in the window", grasp
// styles): "Suggest GRC from posture" shows core's suggestion as a grey ghost, applies it as one
// undoable edit (undone and redone here), or discards it; "Try on a box" shows core's trial (the
// closed fingers, their contacts, the final test's verdicts). Needs an X display.
#include "GuiTestSupport.h"
#include "hand/HandStarter.h"
#include "planner/StyleTrial.h"
#include "scene/GraspScene.h"
#include "widgets/Document.h"
#include "widgets/MainWindow.h"
#include "widgets/SceneView.h"
#include "widgets/StyleTools.h"

#include <QDockWidget>
#include <QLabel>
#include <QPushButton>
#include <QUndoStack>
#include <QtTest>

using namespace graspbox;
using namespace graspbox::ui;

class GuiAuthoringTest : public QObject
{
  Q_OBJECT
  MainWindow* w = nullptr;

  Document* doc() const
  {
    return w->document();
  }
  int styleIndex(int id) const
  {
    const auto& styles = doc()->hand()->styles;
    for (int i = 0; i < static_cast<int>(styles.size()); ++i)
      if (styles[i].id == id)
        return i;
    return -1;
  }
  template <class T>
  T* find(const char* name) const
  {
    return w->styleTools()->findChild<T*>(name);
  }

private slots:
  void initTestCase()
  {
    w = new MainWindow;
    QVERIFY(graspbox::test::showDefaultScene(w));
    w->findChild<QDockWidget*>("styleDock")->raise();
    QTest::qWait(100);
  }

  void aSuggestedGrcIsAGhostUntilAppliedAsOneUndoableEdit()
  {
    const int i = styleIndex(221);
    QVERIFY(i >= 0);
    doc()->setSelectedStyle(i);
    const GraspRectangularConvex before = doc()->hand()->styles[i].grc;
    // What core suggests for the style, computed here the way the button asks for it.
    const RobotModel& robot = *doc()->workspace().robot;
    const GraspRectangularConvex expected =
      suggestGrc(robot, *doc()->hand(), doc()->hand()->styles[i], detectPalmNormal(robot, *doc()->hand()));
    QVERIFY(!(expected == before)); // a suggestion that changes something
    QUndoStack* undo = doc()->undoStack();
    const int count = undo->count();
    find<QPushButton>("suggestGrcButton")->click();
    QVERIFY(w->styleTools()->pendingSuggestion().has_value());
    QVERIFY(*w->styleTools()->pendingSuggestion() == expected);
    QVERIFY(w->sceneView()->ghostGrc() && *w->sceneView()->ghostGrc() == expected);
    QCOMPARE(undo->count(), count); // not an edit yet
    QVERIFY(doc()->hand()->styles[i].grc == before);
    QVERIFY(find<QLabel>("suggestionText")->text().startsWith("Suggested: p_r"));
    w->sceneView()->setCamera(CameraPreset::Hand);
    QTest::qWait(200);
    QVERIFY(w->screenshot().save(graspbox::test::screenshotPath("grc_suggestion_ghost.png")));

    find<QPushButton>("applySuggestion")->click();
    QCOMPARE(undo->count(), count + 1);
    QCOMPARE(undo->text(undo->count() - 1), QString("Suggest GRC (style 221)"));
    QVERIFY(doc()->hand()->styles[i].grc == expected);
    QVERIFY(!w->sceneView()->ghostGrc());
    QVERIFY(doc()->isModified());
    undo->undo();
    QVERIFY(doc()->hand()->styles[i].grc == before);
    QVERIFY(!doc()->isModified());
    undo->redo();
    QVERIFY(doc()->hand()->styles[i].grc == expected);
    undo->undo();

    // Discarded: nothing changes, the ghost goes.
    find<QPushButton>("suggestGrcButton")->click();
    QVERIFY(w->sceneView()->ghostGrc());
    find<QPushButton>("discardSuggestion")->click();
    QVERIFY(!w->sceneView()->ghostGrc());
    QCOMPARE(undo->count(), count + 1); // the applied edit, undone, still on the stack
    QVERIFY(doc()->hand()->styles[i].grc == before);
    // Another style selected: a pending suggestion is dropped.
    find<QPushButton>("suggestGrcButton")->click();
    doc()->setSelectedStyle(styleIndex(229));
    QVERIFY(!w->styleTools()->pendingSuggestion());
    QVERIFY(!w->sceneView()->ghostGrc());
  }

  void tryingAStyleOnABoxShowsCoresTrial()
  {
    const int i = styleIndex(229);
    doc()->setSelectedStyle(i);
    const Eigen::VectorXd start = doc()->posture();
    const StyleTrial t =
      tryStyleOnBox(doc()->workspace().robot, *doc()->hand(), 229, start);
    find<QPushButton>("tryOnBoxButton")->click();
    const QString report = w->styleTools()->trialReport();
    for (const StyleTrial::Finger& f : t.fingers)
      QVERIFY2(report.contains(QString::fromStdString(f.finger) +
                 (f.touched ? " touches with " + QString::fromStdString(f.link) : ": no contact")),
        qPrintable(report));
    QVERIFY(report.contains(QString("force closure: %1").arg(t.closure.forceClosure ? "yes" : "no")));
    QVERIFY(report.contains(QString("holds the box: %1").arg(t.closure.holds ? "yes" : "no")));
    // The closed fingers are shown, not recorded as an edit.
    QVERIFY(doc()->posture().isApprox(t.q, 1e-12));
    QVERIFY(!doc()->isModified());
    QTest::qWait(200);
    QVERIFY(w->screenshot().save(graspbox::test::screenshotPath("try_on_a_box.png")));
    doc()->setPosture(start);
  }

  void cleanupTestCase()
  {
    delete w;
  }
};

int main(int argc, char** argv)
{
  return graspbox::test::runGuiTest<GuiAuthoringTest>("test_gui_authoring", argc, argv);
}

#include "test_gui_authoring.moc"
