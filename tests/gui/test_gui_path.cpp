// The planner's results as a user inspects them: the path player (plan the approach path of the
// selected grasp, scrub and play its trajectory, roadmap and palm path in the view) and the plot of
// the ellipsoid value n - f of the search stepper. Needs an X display (Xvfb in CI).
#include "GuiTestSupport.h"
#include "scene/GraspScene.h"
#include "widgets/Document.h"
#include "widgets/EllipsoidPlot.h"
#include "widgets/MainWindow.h"
#include "widgets/PathPlayer.h"
#include "widgets/PlannerPanel.h"
#include "widgets/SceneView.h"

#include <QApplication>
#include <QCheckBox>
#include <QComboBox>
#include <QDir>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QPushButton>
#include <QSignalSpy>
#include <QSlider>
#include <QSpinBox>
#include <QSurfaceFormat>
#include <QTableWidget>
#include <QUndoStack>
#include <QVTKOpenGLWindow.h>
#include <QtTest>
#include <vtkRenderWindow.h>

#include <cstdlib>

using namespace graspbox;
using namespace graspbox::ui;

class GuiPathTest : public QObject
{
  Q_OBJECT
  MainWindow* w = nullptr;

  QString shot(const QString& name) const
  {
    return graspbox::test::screenshotPath(name);
  }

  /// The trajectory index whose posture equals q (1e-9), -1 when none.
  static int pointOf(const std::vector<TrajectoryPoint>& traj, const Eigen::VectorXd& q)
  {
    for (int i = 0; i < static_cast<int>(traj.size()); ++i)
      if ((traj[i].q - q).cwiseAbs().maxCoeff() <= 1e-9)
        return i;
    return -1;
  }

private slots:
  void initTestCase()
  {
    w = new MainWindow;
    QVERIFY(graspbox::test::showDefaultScene(w));
    PlannerPanel* p = w->plannerPanel();
    QSignalSpy done(p, &PlannerPanel::planFinished);
    p->findChild<QPushButton*>("planButton")->click();
    QVERIFY(done.wait(120000));
    QVERIFY(p->result() && p->result()->search.found());
    QVERIFY(p->selectedGrasp());
  }

  void trajectoryInterpolationIsLinearBetweenPoints()
  {
    std::vector<TrajectoryPoint> traj(3);
    traj[0].t = 0.0;
    traj[0].q = Eigen::Vector2d(0.0, 1.0);
    traj[1].t = 1.0;
    traj[1].q = Eigen::Vector2d(2.0, 1.0);
    traj[2].t = 3.0;
    traj[2].q = Eigen::Vector2d(2.0, -3.0);
    QVERIFY((trajectoryPostureAt(traj, -1.0) - Eigen::Vector2d(0.0, 1.0)).norm() < 1e-12);
    QVERIFY((trajectoryPostureAt(traj, 0.25) - Eigen::Vector2d(0.5, 1.0)).norm() < 1e-12);
    QVERIFY((trajectoryPostureAt(traj, 1.0) - Eigen::Vector2d(2.0, 1.0)).norm() < 1e-12);
    QVERIFY((trajectoryPostureAt(traj, 2.5) - Eigen::Vector2d(2.0, -2.0)).norm() < 1e-12);
    QVERIFY((trajectoryPostureAt(traj, 9.0) - Eigen::Vector2d(2.0, -3.0)).norm() < 1e-12);
    QCOMPARE(trajectoryPostureAt({}, 1.0).size(), Eigen::Index(0));
  }

  void planPathOfTheSelectedGraspAndScrub()
  {
    PathPlayer* player = w->pathPlayer();
    auto* button = player->findChild<QPushButton*>("planPathButton");
    QVERIFY(button->isEnabled());
    auto* algorithm = player->findChild<QComboBox*>("pathPlanner");
    QCOMPARE(algorithm->currentText(), QString("PRM"));
    player->findChild<QDoubleSpinBox*>("pathTimeLimit")->setValue(600.0);
    const int undoBefore = w->document()->undoStack()->count();
    QSignalSpy done(player, &PathPlayer::pathFinished);
    button->click();
    QVERIFY(player->running());
    QVERIFY(!button->isEnabled());
    // The window stays responsive: the event loop runs while the worker plans.
    QVERIFY(done.wait(120000));
    QVERIFY(!player->running());
    const PathResult* r = player->result();
    QVERIFY(r);
    QVERIFY2(r->found(), r->reason.c_str());
    QCOMPARE(done.front().front().toBool(), true);
    QVERIFY(player->findChild<QLabel*>("pathStatus")->text().startsWith("found"));
    const std::vector<TrajectoryPoint>& traj = r->trajectory;
    QVERIFY(traj.size() > 3);
    QCOMPARE(player->duration(), traj.back().t);
    // Scrub to the middle between two trajectory points: the robot shows their mean posture.
    const std::size_t k = traj.size() / 2;
    player->setTime(0.5 * (traj[k].t + traj[k + 1].t));
    const Eigen::VectorXd mean = 0.5 * (traj[k].q + traj[k + 1].q);
    QVERIFY((w->document()->posture() - mean).cwiseAbs().maxCoeff() < 1e-9);
    // The slider scrubs in milliseconds.
    auto* slider = player->findChild<QSlider*>("pathTime");
    slider->setValue(slider->maximum() / 3);
    QVERIFY(std::abs(player->time() - slider->value() / 1000.0) < 1e-12);
    QVERIFY(
      (w->document()->posture() - trajectoryPostureAt(traj, player->time())).cwiseAbs().maxCoeff() <
      1e-9);
    // Segment names: at a point inside each segment (its second waypoint) the label names it.
    QCOMPARE(r->segments.size(), std::size_t(3));
    QCOMPARE(r->segments[0].name, std::string("approach"));
    player->setTime(0.0);
    QCOMPARE(player->segment(), QString("approach"));
    QVERIFY(player->findChild<QLabel*>("pathSegment")->text().contains("approach"));
    for (int s : { 1, 2 })
    {
      const PathSegment& seg = r->segments[s];
      QVERIFY(seg.waypoints.size() >= 2);
      const int i = pointOf(traj, seg.waypoints[1]);
      QVERIFY(i > 0);
      player->setTime(traj[i].t);
      QCOMPARE(player->segment(), QString::fromStdString(seg.name));
      QVERIFY(player->findChild<QLabel*>("pathSegment")
                ->text()
                .contains(QString::fromStdString(seg.name)));
    }
    player->setTime(player->duration());
    QCOMPARE(player->segment(), QString("close"));
    // The end is the grasp's final posture.
    QVERIFY(
      (w->document()->posture() - w->plannerPanel()->selectedGrasp()->q).cwiseAbs().maxCoeff() <
      1e-6);
    // Showing the path is not an edit.
    QCOMPARE(w->document()->undoStack()->count(), undoBefore);
    w->findChild<QDockWidget*>("pathDock")->raise();
    QTest::qWait(50);
    QVERIFY(w->screenshot().save(shot("path_end.png")));
  }

  void planFromTheCurrentPosture()
  {
    PathPlayer* player = w->pathPlayer();
    const Workspace& ws = w->document()->workspace();
    const RobotModel& robot = *ws.robot;
    // The initial posture with the elbow a tenth of the way to its lower limit: a start of the
    // user's choosing, set in the window.
    Eigen::VectorXd start = ws.initialPosture;
    const Joint& elbow = robot.joint(robot.jointIndex("r_elbow_pitch"));
    start[elbow.variable] += 0.1 * (elbow.lower - start[elbow.variable]);
    w->document()->setPosture(start);
    auto* from = player->findChild<QComboBox*>("pathFrom");
    QCOMPARE(from->currentText(), QString("initial posture"));
    from->setCurrentIndex(1);
    QSignalSpy done(player, &PathPlayer::pathFinished);
    player->findChild<QPushButton*>("planPathButton")->click();
    QVERIFY(done.wait(120000));
    const PathResult* r = player->result();
    QVERIFY(r);
    QVERIFY2(r->found(), r->reason.c_str());
    QVERIFY((r->trajectory.front().q - start).cwiseAbs().maxCoeff() < 1e-9);
    QVERIFY((r->trajectory.back().q - w->plannerPanel()->selectedGrasp()->q).cwiseAbs().maxCoeff() <
      1e-6);
    from->setCurrentIndex(0);
  }

  void playRunsToTheEnd()
  {
    PathPlayer* player = w->pathPlayer();
    QVERIFY(player->result() && player->result()->found());
    player->findChild<QComboBox*>("pathSpeed")->setCurrentIndex(4); // 4x
    player->setTime(0.0);
    SceneView* view = w->sceneView();
    view->setMultiSamples(8);
    player->findChild<QPushButton*>("pathPlay")->click();
    QVERIFY(player->playing());
    QCOMPARE(player->findChild<QPushButton*>("pathPlay")->text(), QString("Pause"));
    // Frames of the playing path go without multisampling, the still frame at the end with it.
    QVERIFY(view->moving());
    QCOMPARE(view->vtkWindow()->renderWindow()->GetMultiSamples(), 0);
    QTRY_VERIFY_WITH_TIMEOUT(!player->playing(), 120000);
    QTRY_VERIFY_WITH_TIMEOUT(!view->moving(), 2000);
    QVERIFY(view->vtkWindow()->renderWindow()->GetMultiSamples() > 0);
    QCOMPARE(player->time(), player->duration());
    QVERIFY(
      (w->document()->posture() - player->result()->trajectory.back().q).cwiseAbs().maxCoeff() <
      1e-9);
    // Pause in the middle stops there.
    player->setTime(0.0);
    player->play();
    QTest::qWait(100);
    player->pause();
    const double t = player->time();
    QTest::qWait(200);
    QCOMPARE(player->time(), t);
  }

  void thePlannerChosenPlansTheApproach()
  {
    // The default scene's approach is blocked on the straight line (the PRM above was needed), so
    // the planner chosen is the one core runs.
    PathPlayer* player = w->pathPlayer();
    QVERIFY(player->result() && player->result()->planner == "PRM");
    auto* algorithm = player->findChild<QComboBox*>("pathPlanner");
    algorithm->setCurrentIndex(algorithm->findText("RRTConnect"));
    QSignalSpy done(player, &PathPlayer::pathFinished);
    player->planPath();
    QVERIFY(done.wait(120000));
    QVERIFY(player->result());
    QCOMPARE(player->result()->planner, std::string("RRTConnect"));
    QVERIFY(player->findChild<QLabel*>("pathStatus")->text().contains("RRTConnect"));
    algorithm->setCurrentIndex(algorithm->findText("PRM"));
    player->planPath();
    QVERIFY(done.wait(120000));
    QVERIFY(player->result() && player->result()->found());
  }

  void roadmapLayerShowsThePath()
  {
    PathPlayer* player = w->pathPlayer();
    const PathResult* r = player->result();
    QVERIFY(r);
    // Vertex palm positions and edges are core's: one palm position per vertex.
    QCOMPARE(r->roadmap.palmPositions.size(), r->roadmap.vertices.size());
    w->sceneView()->setLayerVisible(Layer::Roadmap, true);
    player->setTime(player->duration() / 2);
    QTest::qWait(50);
    QVERIFY(w->screenshot().save(shot("path_roadmap.png")));
    // A new grasp plan drops the path and its roadmap.
    PlannerPanel* p = w->plannerPanel();
    QSignalSpy done(p, &PlannerPanel::planFinished);
    p->findChild<QSpinBox*>("samples")->setValue(20);
    p->findChild<QPushButton*>("planButton")->click();
    QVERIFY(done.wait(120000));
    QVERIFY(!player->result());
    QCOMPARE(player->duration(), 0.0);
    p->findChild<QSpinBox*>("samples")->setValue(400);
  }

  void cancelStopsThePathPlanner()
  {
    // The default scene's straight line to the grasp is blocked, so the planner runs after the
    // goal side (tens of ms of arm IK); the cancel, requested right after the start, is seen at its
    // first poll.
    PathPlayer* player = w->pathPlayer();
    QVERIFY(w->plannerPanel()->selectedGrasp());
    auto* cancelButton = player->findChild<QPushButton*>("cancelPathButton");
    QVERIFY(!cancelButton->isEnabled());
    QSignalSpy pathDone(player, &PathPlayer::pathFinished);
    player->findChild<QDoubleSpinBox*>("pathTimeLimit")->setValue(600.0);
    player->planPath();
    QVERIFY(player->running());
    QVERIFY(cancelButton->isEnabled());
    cancelButton->click();
    QTRY_VERIFY_WITH_TIMEOUT(pathDone.count() == 1, 60000);
    QCOMPARE(pathDone.front().front().toBool(), false);
    QVERIFY(player->result());
    QCOMPARE(player->result()->status, PathStatus::Timeout);
    QCOMPARE(QString::fromStdString(player->result()->reason), QString("cancelled"));
    QVERIFY(player->findChild<QLabel*>("pathStatus")->text().contains("cancelled"));
    QVERIFY(!cancelButton->isEnabled());
    player->findChild<QDoubleSpinBox*>("pathTimeLimit")->setValue(600.0);
  }

  void aPathPlannedForAGraspNoLongerShownIsDropped()
  {
    PathPlayer* player = w->pathPlayer();
    PlannerPanel* p = w->plannerPanel();
    QVERIFY(p->selectedGrasp());
    QSignalSpy pathDone(player, &PathPlayer::pathFinished);
    QSignalSpy planDone(p, &PlannerPanel::planFinished);
    player->planPath();
    QVERIFY(player->running());
    // A new grasp plan while the path is planned: whichever ends first, no path is shown after.
    p->findChild<QSpinBox*>("samples")->setValue(20);
    p->plan();
    QVERIFY(planDone.wait(120000) || planDone.count() == 1);
    QTRY_VERIFY_WITH_TIMEOUT(pathDone.count() == 1, 120000);
    QVERIFY(!player->result());
    QCOMPARE(player->findChild<QSlider*>("pathTime")->maximum(), 0);
    p->findChild<QSpinBox*>("samples")->setValue(400);
  }

  void ellipsoidPlotHoldsOnePointPerEllipsoidEvent()
  {
    PlannerPanel* p = w->plannerPanel();
    QVERIFY(p->result());
    auto* plot = p->findChild<EllipsoidPlot*>("ellipsoidPlot");
    QVERIFY(plot);
    const SearchTrace& trace = p->result()->trace;
    std::vector<int> events;
    for (int i = 0; i < static_cast<int>(trace.size()); ++i)
      if (trace[i].stage == SearchStage::Ellipsoid)
        events.push_back(i);
    QVERIFY(!events.empty());
    QCOMPARE(plot->pointCount(), static_cast<int>(events.size()));
    for (int j = 0; j < plot->pointCount(); ++j)
    {
      QCOMPARE(plot->eventOf(j), events[j]);
      QCOMPARE(plot->valueOf(j), trace[events[j]].value);
    }
    QCOMPARE(plot->deltaF(), ClosureParameters{}.delta_f);
    // Clicking a point goes to that event: the stepper, the panel and the plot's mark follow.
    const int j = plot->pointCount() / 2;
    QTest::mouseClick(plot, Qt::LeftButton, Qt::NoModifier, plot->pointPosition(j));
    QCOMPARE(p->currentEvent(), events[j]);
    QCOMPARE(p->findChild<QSlider*>("stepper")->value(), events[j]);
    QCOMPARE(plot->currentPoint(), j);
    // An event that is not an ellipsoid test marks no point.
    if (events[0] > 0)
    {
      p->showEvent(events[0] - 1);
      QCOMPARE(plot->currentPoint(), -1);
    }
    QVERIFY(w->screenshot().save(shot("ellipsoid_plot.png")));
  }

  void ellipsoidPlotOfALongerSearch()
  {
    // Fingertips only, in the paper's pipeline (eq. 3 gates): the search runs through its budget
    // with many ellipsoid tests.
    PlannerPanel* p = w->plannerPanel();
    QSignalSpy done(p, &PlannerPanel::planFinished);
    auto* palm = p->findChild<QCheckBox*>("palmContact");
    palm->setChecked(false);
    auto* gate = p->findChild<QCheckBox*>("ellipsoidPrefilter");
    QVERIFY(gate && !gate->isChecked());
    gate->setChecked(true);
    p->findChild<QSpinBox*>("samples")->setValue(60);
    p->plan();
    QVERIFY(done.wait(120000));
    auto* plot = p->findChild<EllipsoidPlot*>("ellipsoidPlot");
    const SearchTrace& trace = p->result()->trace;
    std::vector<int> events;
    for (int i = 0; i < static_cast<int>(trace.size()); ++i)
      if (trace[i].stage == SearchStage::Ellipsoid)
        events.push_back(i);
    QVERIFY2(events.size() >= 3, qPrintable(QString::number(events.size())));
    QCOMPARE(plot->pointCount(), static_cast<int>(events.size()));
    // Each point's click goes to its own event.
    for (int j : { 0, plot->pointCount() / 2, plot->pointCount() - 1 })
    {
      QTest::mouseClick(plot, Qt::LeftButton, Qt::NoModifier, plot->pointPosition(j));
      QCOMPARE(p->currentEvent(), events[j]);
      QCOMPARE(plot->currentPoint(), j);
      QCOMPARE(plot->valueOf(j), trace[events[j]].value);
    }
    w->findChild<QDockWidget*>("plannerDock")->raise();
    QTest::qWait(50);
    QVERIFY(w->screenshot().save(shot("ellipsoid_plot_long.png")));
    palm->setChecked(true);
    gate->setChecked(false);
    p->findChild<QSpinBox*>("samples")->setValue(400);
  }

  void cleanupTestCase()
  {
    delete w;
  }
};

int main(int argc, char** argv)
{
  return graspbox::test::runGuiTest<GuiPathTest>("test_gui_path", argc, argv);
}

#include "test_gui_path.moc"
