// The main window driven like a user would: open the default scene, move a joint slider, plan and
// cancel, step through the search trace, export the view. Needs an X display (Xvfb in CI).
#include "GuiTestSupport.h"
#include "closure/WrenchProjection.h"
#include "model/Kinematics.h"
#include "scene/GraspScene.h"
#include "widgets/Document.h"
#include "widgets/MainWindow.h"
#include "widgets/PlannerPanel.h"
#include "widgets/PosturePanel.h"
#include "widgets/SceneView.h"

#include <QAction>
#include <QApplication>
#include <QCheckBox>
#include <QComboBox>
#include <QDir>
#include <QDoubleSpinBox>
#include <QImage>
#include <QLabel>
#include <QPushButton>
#include <QSettings>
#include <QSignalSpy>
#include <QUndoStack>
#include <QSlider>
#include <QSpinBox>
#include <QSurfaceFormat>
#include <QTableWidget>
#include <QVTKOpenGLWindow.h>
#include <QtTest>
#include <vtkRenderWindow.h>

#include <cstdlib>

using namespace graspbox;
using namespace graspbox::ui;

class GuiTest : public QObject
{
  Q_OBJECT
  MainWindow* w = nullptr;

  QString shot(const QString& name) const
  {
    return graspbox::test::screenshotPath(name);
  }

private slots:
  void initTestCase()
  {
    w = new MainWindow;
    QVERIFY(graspbox::test::showDefaultScene(w));
    QTest::qWait(200);
  }

  void defaultSceneIsLoaded()
  {
    const Workspace& ws = w->document()->workspace();
    QVERIFY(ws.robot);
    QCOMPARE(ws.robot->dof(), 24);
    QVERIFY(ws.object.has_value());
    QCOMPARE(ws.environment.size(), std::size_t(1));
  }

  void movingAJointSliderMovesTheModel()
  {
    const RobotModel& robot = *w->document()->workspace().robot;
    const int joint = robot.jointIndex("r_elbow_pitch");
    QVERIFY(joint >= 0);
    const int v = robot.joint(joint).variable;
    QSlider* s = w->posturePanel()->slider(v);
    QVERIFY(s);
    const double lo = robot.joint(joint).lower, hi = robot.joint(joint).upper;
    s->setValue(s->maximum() / 4); // a quarter of the way from the lower limit
    QCOMPARE(w->document()->posture()[v], lo + (hi - lo) * 0.25);
    // The spin box follows, in degrees.
    QDoubleSpinBox* spin = w->posturePanel()->spinBox(v);
    QVERIFY(std::abs(spin->value() - (lo + (hi - lo) * 0.25) * 180.0 / M_PI) < 0.06);
    // Typing into the spin box moves the model too; a mimic joint follows its leader.
    const int lead = robot.jointIndex("index_flex2");
    const int mim = robot.jointIndex("index_flex3");
    w->posturePanel()->spinBox(robot.joint(lead).variable)->setValue(45.0);
    QVERIFY(std::abs(w->document()->posture()[robot.joint(lead).variable] - M_PI / 4) < 1e-9);
    QVERIFY(std::abs(w->document()->posture()[robot.joint(mim).variable] - M_PI / 4) < 1e-9);
    QVERIFY(!w->posturePanel()->slider(robot.joint(mim).variable)->isEnabled());
    QVERIFY(w->screenshot().save(shot("posture.png")));
  }

  void planRunsOnAWorkerAndCanBeCancelled()
  {
    PlannerPanel* p = w->plannerPanel();
    QSignalSpy done(p, &PlannerPanel::planFinished);
    p->findChild<QSpinBox*>("samples")->setValue(100000);
    // A search that cannot end by itself, however fast the machine: with f_max = 0.1 mN per contact
    // no candidate can hold the 0.5 kg vase against gravity, so every one fails the final test's
    // hold LP and the search draws samples until it is cancelled (a fast plan would otherwise be
    // over before the cancel: the built-in hand grasps the vase on its first sample).
    Document* doc = w->document();
    std::vector<GraspStyle> weak = doc->workspace().hand->styles;
    for (GraspStyle& s : weak)
      s.closure.fMax = 1e-4;
    doc->editStyles(weak, "test: contacts too weak to hold");
    p->findChild<QPushButton*>("planButton")->click();
    QVERIFY(p->running());
    // The window stays responsive while the worker runs: events are processed.
    QTest::qWait(50);
    QVERIFY(p->running());
    p->findChild<QPushButton*>("cancelButton")->click();
    QVERIFY(done.wait(20000));
    QVERIFY(!p->running());
    QVERIFY(p->result());
    // Cancelled long before 100000 samples.
    QVERIFY(p->result()->search.samples < 100000);
    QCOMPARE(p->result()->search.status, SearchStatus::Timeout);
    QVERIFY(p->result()->search.grasps.empty());
    doc->undoStack()->undo();
    QVERIFY(!doc->workspace().hand->styles.front().closure.fMax);
  }

  void planShowsStyleTableAndStepsThroughTheTrace()
  {
    PlannerPanel* p = w->plannerPanel();
    QSignalSpy done(p, &PlannerPanel::planFinished);
    p->findChild<QSpinBox*>("samples")->setValue(10);
    QCOMPARE(p->findChild<QComboBox*>("style")->currentIndex(), 0);
    p->findChild<QPushButton*>("planButton")->click();
    QVERIFY(done.wait(60000));
    auto* table = p->findChild<QTableWidget*>("styleTable");
    QCOMPARE(table->rowCount(), 6);
    bool found229 = false;
    for (int r = 0; r < table->rowCount(); ++r)
      if (table->item(r, 0)->text() == "229")
        found229 = table->item(r, 1)->text() == "yes";
    QVERIFY(found229);
    auto* stepper = p->findChild<QSlider*>("stepper");
    QVERIFY(stepper->maximum() > 5);
    // Step to a palm-sample event: the document takes that event's posture.
    const SearchTrace& trace = p->result()->trace;
    int k = -1;
    for (int i = 0; i < static_cast<int>(trace.size()); ++i)
      if (trace[i].stage == SearchStage::PalmSample && trace[i].ok)
      {
        k = i;
        break;
      }
    QVERIFY(k >= 0);
    SceneView* view = w->sceneView();
    view->setMultiSamples(8);
    QTRY_VERIFY_WITH_TIMEOUT(!view->moving(), 2000);
    vtkRenderWindow* rw = view->vtkWindow()->renderWindow();
    const int still = rw->GetMultiSamples(); // the context's limit (llvmpipe: 4)
    QVERIFY(still > 0);
    stepper->setValue(k);
    // A single step is drawn at once without multisampling, its still frame with it after.
    QVERIFY(view->moving());
    QCOMPARE(rw->GetMultiSamples(), 0);
    QTRY_VERIFY_WITH_TIMEOUT(!view->moving(), 2000);
    QCOMPARE(rw->GetMultiSamples(), still);
    QCOMPARE(p->currentEvent(), k);
    QVERIFY((w->document()->posture() - trace[k].q).norm() < 1e-12);
    QVERIFY(p->findChild<QLabel*>("eventLabel")->text().contains("palm_sample"));
    QVERIFY(w->screenshot().save(shot("stepper.png")));
    // Play from the first event at 100 events/s: it visits every event in order, ends on the last
    // one with its posture shown, and stops there.
    stepper->setValue(0);
    p->findChild<QDoubleSpinBox*>("stepperSpeed")->setValue(100.0);
    std::vector<int> visited;
    QObject::connect(stepper, &QSlider::valueChanged, p, [&](int v) { visited.push_back(v); });
    p->findChild<QPushButton*>("stepperPlay")->click();
    QVERIFY(p->playing());
    // Playing is a moving sequence: its frames go without multisampling.
    QVERIFY(view->moving());
    QCOMPARE(rw->GetMultiSamples(), 0);
    QTRY_VERIFY_WITH_TIMEOUT(!p->playing(), 30000);
    // Stopped on the last event: the still frame is drawn with multisampling again.
    QTRY_VERIFY_WITH_TIMEOUT(!view->moving(), 2000);
    QCOMPARE(rw->GetMultiSamples(), still);
    QCOMPARE(p->currentEvent(), stepper->maximum());
    QCOMPARE(static_cast<int>(visited.size()), stepper->maximum());
    for (int i = 0; i < static_cast<int>(visited.size()); ++i)
      QCOMPARE(visited[i], i + 1);
    const SearchEvent& lastEvent = trace.back();
    if (lastEvent.q.size() > 0)
      QVERIFY((w->document()->posture() - lastEvent.q).norm() < 1e-12);
    QObject::disconnect(stepper, &QSlider::valueChanged, p, nullptr);
    // The vase is grasped (style 229): the grasp list has it and selecting it shows its posture.
    auto* grasps = p->findChild<QTableWidget*>("graspTable");
    QVERIFY(grasps->rowCount() >= 1);
    grasps->setCurrentCell(-1, -1);
    grasps->selectRow(0);
    QVERIFY((w->document()->posture() - p->result()->search.grasps.front().q).norm() < 1e-12);
    QVERIFY(w->screenshot().save(shot("grasp.png")));
  }

  void wrenchViewShowsTheSelectedSubspace()
  {
    // The grasp selected by the previous test; core's projection of its contacts is what the
    // view must show, first the force part, then the torque part.
    PlannerPanel* p = w->plannerPanel();
    QVERIFY(p->result() && !p->result()->search.grasps.empty());
    const SearchResult& s = p->result()->search;
    const Grasp& g = s.grasps.front();
    ClosureParameters params;
    params.mass = w->document()->workspace().object->mass;
    params.centerOfMass = s.centerOfMass;
    params.rho = s.rho;
    const WrenchProjection force = projectWrenchSet(g.contacts, params, WrenchSubspace::Force);
    const WrenchProjection torque = projectWrenchSet(g.contacts, params, WrenchSubspace::Torque);
    QVERIFY(force.valid && torque.valid);
    auto* combo = p->findChild<QComboBox*>("wrenchSubspace");
    QCOMPARE(combo->currentIndex(), 0);
    GraspScene& scene = w->sceneView()->scene();
    auto sameSet = [](const Mesh& a, const WrenchProjection& b)
    {
      const Eigen::AlignedBox3d x = a.bounds(), y = b.hull.bounds();
      return (x.min() - y.min()).norm() < 1e-9 && (x.max() - y.max()).norm() < 1e-9;
    };
    QVERIFY(sameSet(scene.wrenchHull(), force));
    QVERIFY((scene.wrenchHolding() - force.holding).norm() < 1e-12);
    combo->setCurrentIndex(1);
    QVERIFY(sameSet(scene.wrenchHull(), torque));
    QVERIFY((scene.wrenchHolding() - torque.holding).norm() < 1e-12);
    QVERIFY(QString::fromStdString(scene.wrenchTitle()).startsWith("torque subspace"));
    // The two projections differ (the check above could not pass with the force part).
    QVERIFY(!sameSet(scene.wrenchHull(), force));
    w->sceneView()->setLayerVisible(Layer::Wrench, true);
    QVERIFY(w->screenshot().save(shot("wrench_torque.png")));
    w->sceneView()->setLayerVisible(Layer::Wrench, false);
    combo->setCurrentIndex(0);
  }

  void antialiasingCanBeSwitchedOff()
  {
    auto* action = w->findChild<QAction*>("antialiasAction");
    QVERIFY(action);
    const bool was = action->isChecked();
    // On: multisampling, as many samples as the OpenGL context gives up to 8 (llvmpipe: 4).
    action->setChecked(false);
    QCOMPARE(w->sceneView()->multiSamples(), 0);
    action->setChecked(true);
    QVERIFY(w->sceneView()->multiSamples() > 0);
    QVERIFY(w->sceneView()->multiSamples() <= 8);
    action->setChecked(false);
    QCOMPARE(w->sceneView()->multiSamples(), 0);
    action->setChecked(was);
    // Antialiasing while moving: off by default, remembered.
    auto* moving = w->findChild<QAction*>("antialiasMovingAction");
    QVERIFY(moving);
    QVERIFY(!w->sceneView()->smoothWhileMoving());
    moving->setChecked(true);
    QVERIFY(w->sceneView()->smoothWhileMoving());
    QCOMPARE(QSettings().value("view/antialiasingWhileMoving").toBool(), true);
    moving->setChecked(false);
    QVERIFY(!w->sceneView()->smoothWhileMoving());
  }

  void exportedViewShowsTheScene()
  {
    const QString file = shot("view.png");
    QVERIFY(w->exportView(file));
    QImage img(file);
    QVERIFY(!img.isNull());
    // Not a blank frame: the robot, table and vase give many distinct colours.
    QSet<QRgb> colours;
    for (int y = 0; y < img.height(); y += 4)
      for (int x = 0; x < img.width(); x += 4)
        colours.insert(img.pixel(x, y));
    QVERIFY2(colours.size() > 50, qPrintable(QString::number(colours.size())));
  }

  void badObjectShowsAnErrorAndKeepsTheWork()
  {
    // A dialog would block: the error path is checked through the document, which must keep
    // the loaded object when a load fails.
    const std::string before = w->document()->workspace().object->name;
    QVERIFY_EXCEPTION_THROWN(w->document()->loadObject("/nonexistent/object.stl"), std::exception);
    QCOMPARE(w->document()->workspace().object->name, before);
  }

  void cleanupTestCase()
  {
    delete w;
  }
};

int main(int argc, char** argv)
{
  return graspbox::test::runGuiTest<GuiTest>("test_gui", argc, argv);
}

#include "test_gui.moc"
