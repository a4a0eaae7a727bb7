// The editing tools of the posture editor and the File menu: the palm target (a VTK widget that
// moves the arm through core's IK, one undo step per drag, red when out of reach) and the mass and
// unit asked for a plain mesh without a sidecar. Needs an X display (Xvfb in CI).
#include "GuiTestSupport.h"
#include "model/InverseKinematics.h"
#include "model/Kinematics.h"
#include "planner/Workspace.h"
#include "scene/GraspScene.h"
#include "scene/PalmTargetWidget.h"
#include "widgets/Document.h"
#include "widgets/MainWindow.h"
#include "widgets/ObjectUnitsDialog.h"
#include "widgets/PosturePanel.h"
#include "widgets/SceneView.h"

#include <QApplication>
#include <QCheckBox>
#include <QComboBox>
#include <QDialog>
#include <QDir>
#include <QDoubleSpinBox>
#include <QFile>
#include <QMouseEvent>
#include <QStatusBar>
#include <QSurfaceFormat>
#include <QTemporaryDir>
#include <QTimer>
#include <QUndoStack>
#include <QVTKOpenGLWindow.h>
#include <QtTest>

#include <cstdlib>
#include <memory>

using namespace graspbox;
using namespace graspbox::ui;

namespace
{

/// Angle (rad) of the rotation between two orientations.
double angleBetween(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b)
{
  return Eigen::AngleAxisd(a.transpose() * b).angle();
}

/// An ASCII STL cube of edge `edge` (file units) centred at the origin.
void writeCube(const QString& file, double edge)
{
  QFile f(file);
  QVERIFY(f.open(QIODevice::WriteOnly));
  const double h = edge / 2;
  const double v[8][3] = { { -h, -h, -h }, { h, -h, -h }, { h, h, -h }, { -h, h, -h },
    { -h, -h, h }, { h, -h, h }, { h, h, h }, { -h, h, h } };
  const int tri[12][3] = { { 0, 2, 1 }, { 0, 3, 2 }, { 4, 5, 6 }, { 4, 6, 7 }, { 0, 1, 5 },
    { 0, 5, 4 }, { 2, 3, 7 }, { 2, 7, 6 }, { 1, 2, 6 }, { 1, 6, 5 }, { 0, 4, 7 }, { 0, 7, 3 } };
  QString s = "solid cube\n";
  for (const auto& t : tri)
  {
    s += "facet normal 0 0 0\nouter loop\n";
    for (int k : t)
      s += QString("vertex %1 %2 %3\n").arg(v[k][0]).arg(v[k][1]).arg(v[k][2]);
    s += "endloop\nendfacet\n";
  }
  s += "endsolid cube\n";
  f.write(s.toUtf8());
}

/// Answers the next ObjectUnitsDialog within 5 s: mass, unit (combo text), then OK or Cancel.
/// *shown tells whether one came.
std::shared_ptr<bool> answerUnits(double mass, const QString& unit, bool ok)
{
  auto shown = std::make_shared<bool>(false);
  auto ticks = std::make_shared<int>(0);
  auto* timer = new QTimer(qApp);
  timer->setInterval(20);
  QObject::connect(timer, &QTimer::timeout,
    [=]
    {
      auto* d = qobject_cast<ObjectUnitsDialog*>(QApplication::activeModalWidget());
      if (!d)
      {
        if (++*ticks > 250)
          timer->deleteLater();
        return;
      }
      *shown = true;
      d->findChild<QDoubleSpinBox*>("objectMass")->setValue(mass);
      auto* combo = d->findChild<QComboBox*>("objectUnit");
      combo->setCurrentIndex(combo->findText(unit));
      ok ? d->accept() : d->reject();
      timer->deleteLater();
    });
  timer->start();
  return shown;
}

} // namespace

class GuiToolsTest : public QObject
{
  Q_OBJECT
  MainWindow* w = nullptr;

  QString shot(const QString& name) const
  {
    return graspbox::test::screenshotPath(name);
  }

  Eigen::Isometry3d palm() const
  {
    const Document* d = w->document();
    return linkPose(*d->workspace().robot, d->posture(), d->hand()->palmLinkIndex);
  }

private slots:
  void initTestCase()
  {
    w = new MainWindow;
    QVERIFY(graspbox::test::showDefaultScene(w));
    QTest::qWait(100);
  }

  void palmTargetSitsOnThePalm()
  {
    auto* check = w->posturePanel()->findChild<QCheckBox*>("palmTargetCheck");
    QVERIFY(check);
    check->setChecked(true);
    PalmTargetWidget& target = w->sceneView()->palmTarget();
    QVERIFY(target.enabled());
    const Eigen::Isometry3d p = palm();
    QVERIFY((target.pose().translation() - p.translation()).norm() < 1e-9);
    QVERIFY(angleBetween(target.pose().linear(), p.linear()) < 1e-6);
  }

  void draggingThePalmTargetMovesTheArmByIk()
  {
    Document* d = w->document();
    QUndoStack* undo = d->undoStack();
    const int count = undo->count();
    const Eigen::VectorXd before = d->posture();
    PalmTargetWidget& target = w->sceneView()->palmTarget();
    // A reachable target, independent of the IK: the palm's pose in a posture with the arm's
    // joints moved a little from the current one, towards the middle of their limits.
    const RobotModel& robot = *d->workspace().robot;
    Eigen::VectorXd moved = before;
    for (int v : d->hand()->arm.variables)
    {
      const Joint& j = robot.joint(robot.variableJoint(v));
      if (!j.isMimic() && j.upper > j.lower)
        moved[v] += 0.15 * (0.5 * (j.lower + j.upper) - moved[v]);
    }
    const Eigen::Isometry3d goal = linkPose(robot, moved, d->hand()->palmLinkIndex);
    const Eigen::Isometry3d start = palm();
    QVERIFY((goal.translation() - start.translation()).norm() > 0.01); // a drag worth the name
    // The drag in small steps from the palm to the goal (position linear, orientation slerp).
    std::vector<Eigen::Isometry3d> steps;
    const int n = 10;
    const Eigen::Quaterniond q0(start.linear()), q1(goal.linear());
    for (int i = 1; i <= n; ++i)
    {
      const double a = static_cast<double>(i) / n;
      Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
      T.translation() = (1 - a) * start.translation() + a * goal.translation();
      T.linear() = q0.slerp(a, q1).toRotationMatrix();
      steps.push_back(T);
    }
    target.interact(steps);
    // The palm link's forward-kinematics pose is the target within the IK tolerances.
    const Eigen::Isometry3d reached = palm();
    QVERIFY2((reached.translation() - steps.back().translation()).norm() < 1e-4,
      qPrintable(QString::number((reached.translation() - steps.back().translation()).norm())));
    QVERIFY(angleBetween(reached.linear(), steps.back().linear()) < 1e-3);
    QVERIFY(!target.unreachable());
    // Only arm joints moved.
    const HandDescription& hand = *d->hand();
    for (int v : hand.handVariables())
      QCOMPARE(d->posture()[v], before[v]);
    // One drag, one undo entry; undo goes back to the posture before the drag, redo to its end.
    QCOMPARE(undo->count(), count + 1);
    const Eigen::VectorXd after = d->posture();
    undo->undo();
    QVERIFY((d->posture() - before).cwiseAbs().maxCoeff() < 1e-12);
    // The target follows the palm back.
    QVERIFY(
      (w->sceneView()->palmTarget().pose().translation() - start.translation()).norm() < 1e-9);
    undo->redo();
    QVERIFY((d->posture() - after).cwiseAbs().maxCoeff() < 1e-12);
    // A second drag is a second entry (drags do not merge).
    target.interact({ start });
    QCOMPARE(undo->count(), count + 2);
    QVERIFY((palm().translation() - start.translation()).norm() < 1e-4);
    QTest::qWait(50); // the deferred redraw
    QVERIFY(w->screenshot().save(shot("palm_target.png")));
  }

  void aDragFromTheStretchedArmReachesTheTarget()
  {
    // The initial posture's arm hangs stretched (the elbow at its limit, a singularity): the IK
    // from it alone gets stuck, core's restarts find the arm for the target.
    Document* d = w->document();
    d->setPosture(d->workspace().initialPosture);
    const Eigen::VectorXd before = d->posture();
    const int index = d->undoStack()->index();
    const Eigen::Isometry3d start = palm();
    Eigen::Isometry3d T = start;
    T.translation() += Eigen::Vector3d(0.02, 0.01, 0.02);
    // Without restarts core's IK does not get there from this posture: the fallback is needed.
    const RobotModel& robot = *d->workspace().robot;
    IkRequest alone;
    alone.tipLink = d->hand()->palmLinkIndex;
    alone.target = T;
    for (int v : d->hand()->arm.variables)
      if (!robot.joint(robot.variableJoint(v)).isMimic())
        alone.variables.push_back(v);
    alone.restarts = 0;
    alone.maxIterations = 200;
    Random rng(1);
    QVERIFY(!solveIk(robot, before, alone, rng).success);
    w->sceneView()->palmTarget().interact({ T });
    QVERIFY(!w->sceneView()->palmTarget().unreachable());
    QVERIFY((palm().translation() - T.translation()).norm() < 1e-4);
    QVERIFY(angleBetween(palm().linear(), T.linear()) < 1e-3);
    QCOMPARE(d->undoStack()->index(), index + 1);
    d->undoStack()->undo();
    QVERIFY((d->posture() - before).cwiseAbs().maxCoeff() < 1e-12);
  }

  void aMouseDragOfTheCentreHandleMovesThePalm()
  {
    // The path a user takes: press on the target's centre handle in the view, move, release.
    Document* d = w->document();
    const int index = d->undoStack()->index();
    const Eigen::Isometry3d start = palm();
    GraspScene& scene = w->sceneView()->scene();
    // A close view of the palm, from the front left and above.
    scene.setCamera(start.translation() + Eigen::Vector3d(0.5, 0.3, 0.3), start.translation(),
      Eigen::Vector3d::UnitZ(), 30.0);
    w->sceneView()->render();
    QTest::qWait(50);
    QWindow* vtk = w->sceneView()->vtkWindow();
    const double ratio = vtk->devicePixelRatio();
    auto toQt = [&](const Eigen::Vector3d& p)
    {
      const Eigen::Vector2d dpt = scene.worldToDisplay(p);
      return QPoint(static_cast<int>(std::lround(dpt.x() / ratio)),
        static_cast<int>(std::lround(vtk->height() - 1 - dpt.y() / ratio)));
    };
    const QPoint from = toQt(start.translation());
    auto send = [&](QEvent::Type type, const QPoint& pos, Qt::MouseButtons buttons)
    {
      QMouseEvent e(type, pos, vtk->mapToGlobal(pos), Qt::LeftButton, buttons, Qt::NoModifier);
      QApplication::sendEvent(vtk, &e);
    };
    send(QEvent::MouseButtonPress, from, Qt::LeftButton);
    for (int i = 1; i <= 10; ++i)
      send(QEvent::MouseMove, from + QPoint(0, -2 * i), Qt::LeftButton); // 20 px up
    send(QEvent::MouseButtonRelease, from + QPoint(0, -20), Qt::NoButton);
    QTest::qWait(20);
    const Eigen::Isometry3d reached = palm();
    PalmTargetWidget& target = w->sceneView()->palmTarget();
    QVERIFY(!target.unreachable());
    // The palm went up with the target (20 px is some millimetres here), kept its orientation, and
    // sits on the target within the IK tolerance.
    QVERIFY2(reached.translation().z() - start.translation().z() > 0.002,
      qPrintable(QString::number(reached.translation().z() - start.translation().z())));
    QVERIFY(angleBetween(reached.linear(), start.linear()) < 2e-3);
    QVERIFY((target.pose().translation() - reached.translation()).norm() < 1e-4);
    QCOMPARE(d->undoStack()->index(), index + 1);
    QVERIFY(w->screenshot().save(shot("palm_target_drag.png")));
    d->undoStack()->undo();
    w->sceneView()->setCamera(CameraPreset::Iso);
  }

  void anUnreachableTargetTurnsRedAndThePostureStays()
  {
    Document* d = w->document();
    const int count = d->undoStack()->count();
    const Eigen::VectorXd before = d->posture();
    PalmTargetWidget& target = w->sceneView()->palmTarget();
    Eigen::Isometry3d far = palm();
    // Straight below the palm of the hanging, stretched arm: farther from the shoulder than the
    // arm is long.
    far.translation() += Eigen::Vector3d(0.0, 0.0, -0.3);
    target.interact({ far });
    QVERIFY(target.unreachable());
    QVERIFY((d->posture() - before).cwiseAbs().maxCoeff() < 1e-12);
    QCOMPARE(d->undoStack()->count(), count);
    QVERIFY(w->statusBar()->currentMessage().contains("out of reach"));
    // It stays where it was dragged, in red, until the posture changes.
    QVERIFY((target.pose().translation() - far.translation()).norm() < 1e-9);
    w->sceneView()->render();
    QVERIFY(w->screenshot().save(shot("palm_target_unreachable.png")));
    d->undoStack()->undo();
    QVERIFY(!target.unreachable());
    QVERIFY((target.pose().translation() - palm().translation()).norm() < 1e-9);
    w->posturePanel()->findChild<QCheckBox*>("palmTargetCheck")->setChecked(false);
    QVERIFY(!target.enabled());
  }

  void aPlainMeshAsksForMassAndUnit()
  {
    QTemporaryDir dir;
    const QString mesh = dir.filePath("cube.stl");
    writeCube(mesh, 60.0); // 60 mm
    QVERIFY(meshNeedsUnits(mesh));
    auto shown = answerUnits(0.25, "mm", true);
    QVERIFY(w->openObject(mesh));
    QVERIFY(*shown);
    const ObjectModel& o = *w->document()->workspace().object;
    QCOMPARE(o.mass, 0.25);
    const Eigen::Vector3d size = o.mesh.bounds().sizes();
    QVERIFY2((size - Eigen::Vector3d::Constant(0.06)).norm() < 1e-6,
      qPrintable(QString::number(size.x())));
    QCOMPARE(w->document()->objectMass().value_or(0.0), 0.25);
    QCOMPARE(w->document()->objectUnitScale().value_or(0.0), 0.001);
    // Inches (a 2-inch cube: the object is put at rest on the table, so it must fit there).
    const QString inchMesh = dir.filePath("cube_inch.stl");
    writeCube(inchMesh, 2.0);
    shown = answerUnits(1.5, "inch", true);
    QVERIFY(w->openObject(inchMesh));
    QVERIFY(*shown);
    QVERIFY((w->document()->workspace().object->mesh.bounds().sizes() -
              Eigen::Vector3d::Constant(2 * 0.0254))
              .norm() < 1e-6);
    QCOMPARE(w->document()->workspace().object->mass, 1.5);
  }

  void cancelKeepsTheCurrentObject()
  {
    QTemporaryDir dir;
    const QString mesh = dir.filePath("other.obj");
    QFile f(mesh);
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write("v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n");
    f.close();
    const std::string before = w->document()->workspace().objectFile;
    const double mass = w->document()->workspace().object->mass;
    auto shown = answerUnits(3.0, "cm", false);
    QVERIFY(!w->openObject(mesh));
    QVERIFY(*shown);
    QCOMPARE(w->document()->workspace().objectFile, before);
    QCOMPARE(w->document()->workspace().object->mass, mass);
  }

  void aMeshWithASidecarDoesNotAsk()
  {
    QTemporaryDir dir;
    const QString mesh = dir.filePath("box.stl");
    writeCube(mesh, 0.05);
    QFile side(dir.filePath("box.object.yaml"));
    QVERIFY(side.open(QIODevice::WriteOnly));
    side.write("graspbox_object: 1\nmesh: box.stl\nmass: 0.2\n");
    side.close();
    QVERIFY(!meshNeedsUnits(mesh));
    QVERIFY(!meshNeedsUnits(dir.filePath("box.object.yaml")));
    auto shown = answerUnits(9.0, "cm", true); // would change mass and size if a dialog came
    QVERIFY(w->openObject(mesh));
    QVERIFY(!*shown);
    QCOMPARE(w->document()->workspace().object->mass, 0.2);
    QVERIFY(
      (w->document()->workspace().object->mesh.bounds().sizes() - Eigen::Vector3d::Constant(0.05))
        .norm() < 1e-6);
    QVERIFY(!w->document()->objectMass());
    // Without a pose it rests on the table, where core's loadWorkspace puts it (not at the origin
    // inside the robot's pedestal).
    WorkspaceRequest fresh;
    fresh.objectFile = mesh.toStdString();
    const Workspace expected = loadWorkspace(fresh);
    const ObjectModel& o = *w->document()->workspace().object;
    QVERIFY(expected.placement.has_value());
    QVERIFY(w->document()->workspace().placement.has_value());
    QVERIFY(o.pose.isApprox(expected.object->pose, 1e-12));
    QVERIFY(o.pose.translation().z() > 0.5); // on the table top, not at the origin
  }

  void cleanupTestCase()
  {
    delete w;
  }
};

int main(int argc, char** argv)
{
  return graspbox::test::runGuiTest<GuiToolsTest>("test_gui_tools", argc, argv);
}

#include "test_gui_tools.moc"
