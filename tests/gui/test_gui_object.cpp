// Moving the object in the window (issue "authoring in the window", the object): the object dock's
// pose, mass and unit fields, the view's transform widget (one undo entry per drag, resting on the
// support while dragged when asked), Place on support, and Save Scene, whose file restores the
// object where the user put it. Expectations are computed here from the object's mesh and the
// table's top (z = 0.75 m, its URDF), not taken from the code under test. Needs an X display.
#include "GuiTestSupport.h"
#include "geometry/Mesh.h"
#include "geometry/Rpy.h"
#include "io/SceneFile.h"
#include "planner/Workspace.h"
#include "scene/ObjectMoveWidget.h"
#include "widgets/Document.h"
#include "widgets/MainWindow.h"
#include "widgets/ObjectPanel.h"
#include "widgets/ReachabilityOverlay.h"
#include "scene/GraspScene.h"
#include "scene/WorkspaceScene.h"
#include "planner/Reachability.h"
#include "widgets/SceneView.h"
#include "widgets/StylePanel.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QFileInfo>
#include <QLabel>
#include <QPushButton>
#include <QTemporaryDir>
#include <QUndoStack>
#include <QtTest>

using namespace graspbox;
using namespace graspbox::ui;

namespace
{
constexpr double kTableTop = 0.75; // the built-in table's top (resources/environment/table.urdf)

Eigen::Isometry3d pose(const Eigen::Matrix3d& R, const Eigen::Vector3d& t)
{
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = R;
  T.translation() = t;
  return T;
}
Eigen::Matrix3d rot(double angle, const Eigen::Vector3d& axis)
{
  return Eigen::AngleAxisd(angle, axis.normalized()).toRotationMatrix();
}

/// The lowest world height of the object's vertices at `T`.
double lowest(const ObjectModel& object, const Eigen::Isometry3d& T)
{
  double z = 1e9;
  for (const Eigen::Vector3d& v : object.mesh.vertices)
    z = std::min(z, (T * v).z());
  return z;
}

/// The solid's centre of mass (object frame): the mean of the tetrahedra from the origin over the
/// triangles, weighted by their signed volumes, written here.
Eigen::Vector3d centreOfMass(const Mesh& m)
{
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  double volume = 0;
  for (const Eigen::Vector3i& t : m.triangles)
  {
    const Eigen::Vector3d &a = m.vertices[t[0]], &b = m.vertices[t[1]], &c = m.vertices[t[2]];
    const double v = a.dot(b.cross(c)) / 6.0;
    volume += v;
    sum += v * (a + b + c) / 4.0;
  }
  return sum / volume;
}
} // namespace

class GuiObjectTest : public QObject
{
  Q_OBJECT
  MainWindow* w = nullptr;
  QTemporaryDir tmp;

  Document* doc() const
  {
    return w->document();
  }
  const ObjectModel& object() const
  {
    return *doc()->workspace().object;
  }
  QString shot(const QString& name) const
  {
    return graspbox::test::screenshotPath(name);
  }
  template <class T>
  T* find(const char* name) const
  {
    T* child = w->objectPanel()->findChild<T*>(name);
    if (!child)
      qWarning("no %s in the object panel", name);
    return child;
  }

private slots:
  void initTestCase()
  {
    w = new MainWindow;
    QVERIFY(graspbox::test::showDefaultScene(w));
    QVERIFY(tmp.isValid());
    auto* dock = w->findChild<QDockWidget*>("objectDock");
    QVERIFY(dock);
    dock->raise(); // the screenshots show the panel
    QTest::qWait(100);
  }

  void thePanelShowsTheVasesPoseAndRests()
  {
    // The default scene stands the vase upright at (0.45, -0.28, 0.75).
    QCOMPARE(find<QDoubleSpinBox>("objectPose_x")->value(), 0.45);
    QCOMPARE(find<QDoubleSpinBox>("objectPose_y")->value(), -0.28);
    QCOMPARE(find<QDoubleSpinBox>("objectPose_z")->value(), 0.75);
    for (const char* a : { "objectPose_roll", "objectPose_pitch", "objectPose_yaw" })
      QCOMPARE(find<QDoubleSpinBox>(a)->value(), 0.0);
    QCOMPARE(find<QDoubleSpinBox>("objectPanelMass")->value(), object().mass);
    auto* rests = w->objectPanel()->restBox();
    QVERIFY(rests->count() >= 2); // "nearest" and at least the upright rest
    QVERIFY(rests->itemText(1).contains("Rest 0"));
    QVERIFY(find<QPushButton>("placeOnSupportButton")->isEnabled());
    QVERIFY(!doc()->isSceneModified());
    QVERIFY(!w->isWindowModified());
  }

  void aDragOfTheWidgetIsOneUndoableMove()
  {
    find<QCheckBox>("objectWidgetCheck")->setChecked(true);
    find<QCheckBox>("keepOnSupportCheck")->setChecked(false);
    ObjectMoveWidget& widget = w->sceneView()->objectWidget();
    QVERIFY(widget.enabled());
    const Eigen::Isometry3d start = object().pose;
    QVERIFY(widget.objectPose().isApprox(start, 1e-9));
    QUndoStack* undo = doc()->undoStack();
    const int count = undo->count();
    // Ten steps to 5 cm along x, 3 cm along y, turned 0.3 rad about z.
    std::vector<Eigen::Isometry3d> steps;
    for (int i = 1; i <= 10; ++i)
      steps.push_back(pose(rot(0.03 * i, Eigen::Vector3d::UnitZ()),
        start.translation() + Eigen::Vector3d(0.005, 0.003, 0) * i));
    widget.interact(steps);
    const Eigen::Isometry3d goal = steps.back();
    QVERIFY2(object().pose.isApprox(goal, 1e-9), "the object follows the widget");
    QCOMPARE(undo->count(), count + 1);
    QCOMPARE(undo->text(undo->count() - 1), QString("Move object"));
    QVERIFY(doc()->isSceneModified());
    QVERIFY(w->isWindowModified());
    QCOMPARE(find<QDoubleSpinBox>("objectPose_x")->value(), 0.5);
    QVERIFY(std::abs(find<QDoubleSpinBox>("objectPose_yaw")->value() - 0.3 * 180 / M_PI) < 0.01);
    QTest::qWait(200);
    QVERIFY(w->screenshot().save(shot("object_dragged.png")));
    undo->undo();
    QVERIFY(object().pose.isApprox(start, 1e-15));
    QVERIFY(widget.objectPose().isApprox(start, 1e-9));
    QVERIFY(!doc()->isSceneModified());
    undo->redo();
    QVERIFY(object().pose.isApprox(goal, 1e-9));
    undo->undo();
  }

  void aDragKeptOnTheSupportSlidesAndTurnsTheVaseOnTheTable()
  {
    find<QCheckBox>("keepOnSupportCheck")->setChecked(true);
    ObjectMoveWidget& widget = w->sceneView()->objectWidget();
    const Eigen::Isometry3d start = object().pose;
    const Eigen::Vector3d com = centreOfMass(object().mesh);
    // Dragged up by 10 cm and tipped by 0.3 rad about x while turned 0.4 about z: the tip and the
    // lift are not kept, the turn about z (the yaw of Rz(a) Rx(b) is a) and the centre's x-y are.
    const Eigen::Matrix3d R = rot(0.4, Eigen::Vector3d::UnitZ()) * rot(0.3, Eigen::Vector3d::UnitX());
    const Eigen::Isometry3d dragged = pose(R, start.translation() + Eigen::Vector3d(0.04, -0.02, 0.1));
    widget.interact({ dragged });
    const Eigen::Isometry3d& now = object().pose;
    QVERIFY2(std::abs(lowest(object(), now) - kTableTop) < 1e-9, "resting on the table");
    QVERIFY(now.linear().isApprox(rot(0.4, Eigen::Vector3d::UnitZ()), 1e-9));
    QVERIFY(((now * com).head<2>() - (dragged * com).head<2>()).norm() < 1e-9);
    QTest::qWait(200);
    QVERIFY(w->screenshot().save(shot("object_kept_on_support.png")));
    doc()->undoStack()->undo();
    QVERIFY(object().pose.isApprox(start, 1e-15));
  }

  void placeOnSupportStandsALiftedTippedVaseUpOnTheTable()
  {
    const Eigen::Isometry3d start = object().pose;
    find<QDoubleSpinBox>("objectPose_z")->setValue(0.95);
    find<QDoubleSpinBox>("objectPose_roll")->setValue(25.0);
    QVERIFY(std::abs(object().pose.translation().z() - 0.95) < 1e-12);
    QVERIFY(std::abs(rpyFromRotation(object().pose.linear()).x() - 25.0 * M_PI / 180) < 1e-9);
    QUndoStack* undo = doc()->undoStack();
    const int count = undo->count();
    w->objectPanel()->restBox()->setCurrentIndex(0); // the nearest rest: upright
    find<QPushButton>("placeOnSupportButton")->click();
    QCOMPARE(undo->count(), count + 1);
    QVERIFY(std::abs(lowest(object(), object().pose) - kTableTop) < 1e-9);
    QVERIFY(std::abs(object().pose.linear()(2, 2) - 1.0) < 1e-12); // its axis vertical again
    QCOMPARE(find<QDoubleSpinBox>("objectPose_roll")->value(), 0.0);
    while (undo->count() > 0 && undo->index() > 0)
      undo->undo();
    QVERIFY(object().pose.isApprox(start, 1e-15));
  }

  void massAndUnitsAreUndoableEdits()
  {
    const double mass = object().mass;
    const std::vector<Eigen::Vector3d> vertices = object().mesh.vertices;
    find<QDoubleSpinBox>("objectPanelMass")->setValue(0.8);
    QCOMPARE(object().mass, 0.8);
    QVERIFY(doc()->isSceneModified());
    // Centimetres: the mesh a hundredth of the file's, resting on the table.
    auto* units = find<QComboBox>("objectUnits");
    units->setCurrentIndex(units->findText("cm"));
    QMetaObject::invokeMethod(units, "activated", Q_ARG(int, units->currentIndex()));
    QCOMPARE(object().mesh.vertices.size(), vertices.size());
    for (std::size_t i = 0; i < vertices.size(); i += 97)
      QVERIFY((object().mesh.vertices[i] - 0.01 * vertices[i]).norm() < 1e-12);
    QVERIFY(std::abs(lowest(object(), object().pose) - kTableTop) < 1e-9);
    QCOMPARE(object().mass, 0.8); // the mass the user set stays
    QUndoStack* undo = doc()->undoStack();
    undo->undo();
    QVERIFY(object().mesh.vertices == vertices);
    undo->undo();
    QCOMPARE(object().mass, mass);
    QVERIFY(!doc()->isSceneModified());
  }

  void saveSceneKeepsTheObjectWhereTheUserPutItAndReopeningRestoresIt()
  {
    const Eigen::Isometry3d moved = pose(rot(0.5, Eigen::Vector3d::UnitZ()),
      object().pose.translation() + Eigen::Vector3d(0.06, 0.05, 0));
    doc()->moveObject(moved, "Move object");
    find<QDoubleSpinBox>("objectPanelMass")->setValue(1.25);
    QVERIFY(w->isWindowModified());
    const QString file = tmp.filePath("moved.scene.yaml");
    QVERIFY(w->saveSceneAs(file));
    QVERIFY(!doc()->isSceneModified());
    QVERIFY(!w->isWindowModified());
    QCOMPARE(QFileInfo(doc()->sceneFile()).absoluteFilePath(), QFileInfo(file).absoluteFilePath());
    // The file holds the robot, hand, environment and the object with its pose and mass.
    const SceneDescription saved = loadSceneFile(file.toStdString());
    const SceneDescription original = loadSceneFile(defaultSceneFile());
    QCOMPARE(saved.robotFile, original.robotFile);
    QCOMPARE(saved.handFile, original.handFile);
    QVERIFY(saved.environmentFiles == original.environmentFiles);
    QCOMPARE(saved.objectFile, original.objectFile);
    QVERIFY(saved.initialPosture == original.initialPosture);
    QVERIFY(saved.objectPose && saved.objectPose->isApprox(moved, 1e-12));
    QCOMPARE(*saved.objectMass, 1.25);
    // Another scene, then the saved one again: the object is back where it was put.
    QVERIFY(w->openScene(QFileInfo(QString::fromStdString(defaultSceneFile())).absolutePath() + "/table_edge.scene.yaml"));
    QVERIFY(!object().pose.isApprox(moved, 1e-3));
    QVERIFY(w->openScene(file));
    QVERIFY(object().pose.isApprox(moved, 1e-12));
    QCOMPARE(object().mass, 1.25);
    QCOMPARE(find<QDoubleSpinBox>("objectPanelMass")->value(), 1.25);
    QTest::qWait(200);
    QVERIFY(w->screenshot().save(shot("object_scene_reopened.png")));
  }

  void unsavedObjectEditsAreAskedAboutBeforeAnotherSceneOpens()
  {
    doc()->moveObject(pose(Eigen::Matrix3d::Identity(), object().pose.translation() +
                                                          Eigen::Vector3d(0.02, 0, 0)),
      "Move object");
    QVERIFY(w->isWindowModified());
    auto cancel = graspbox::test::answerNextDialog(QMessageBox::Cancel);
    QVERIFY(!w->openScene());
    QVERIFY(cancel->shown);
    QVERIFY(cancel->text.contains("object's pose"));
    QVERIFY(doc()->isSceneModified()); // kept
    auto discard = graspbox::test::answerNextDialog(QMessageBox::Discard);
    QVERIFY(w->openScene());
    QVERIFY(discard->shown);
    QVERIFY(!w->isWindowModified());
  }

  void theReachabilityViewShowsCoresVerdictOnEveryNominalPalmPose()
  {
    // A style that reaches the vase where it stands, by core's own map.
    const Workspace& ws = doc()->workspace();
    int index = -1;
    for (int i = 0; index < 0 && i < static_cast<int>(ws.hand->styles.size()); ++i)
      if (reachability(ws, ws.hand->styles[i].id, ws.initialPosture).counts[0] > 0)
        index = i;
    QVERIFY(index >= 0);
    doc()->setSelectedStyle(index);
    auto* check = w->stylePanel()->findChild<QCheckBox*>("reachabilityCheck");
    QVERIFY(check);
    check->setChecked(true);
    ReachabilityOverlay* overlay = w->reachability();
    QTRY_VERIFY_WITH_TIMEOUT(!overlay->busy() && overlay->map(), 20000);
    // The marks are core's map, mark by mark: the palm pose and the outcome's colour.
    const ReachabilityMap expected =
      reachability(doc()->workspace(), ws.hand->styles[index].id, ws.initialPosture);
    const std::vector<ScenePalmMark>& marks = w->sceneView()->scene().palmMarks();
    QCOMPARE(marks.size(), expected.candidates.size());
    int ok = 0;
    for (std::size_t i = 0; i < marks.size(); ++i)
    {
      const PalmCandidate& c = expected.candidates[i];
      QVERIFY(marks[i].pose.isApprox(c.palmPose, 1e-12));
      QVERIFY(marks[i].color == palmOutcomeColor(palmOutcome(c)));
      QVERIFY(QString::fromStdString(marks[i].label).contains(
        c.reason.empty() ? QString("ok") : QString::fromStdString(c.reason)));
      ok += palmOutcome(c) == PalmOutcome::Ok;
    }
    QVERIFY(ok > 0);
    auto* summary = w->stylePanel()->findChild<QLabel*>("reachabilitySummary");
    QVERIFY(summary->text().contains(QString("ok: %1").arg(ok)));
    // A click on a mark names its verdict.
    w->sceneView()->render();
    bool picked = false;
    for (std::size_t i = 0; i < marks.size() && !picked; ++i)
    {
      const Eigen::Vector2d p = w->sceneView()->scene().worldToDisplay(marks[i].pose.translation());
      const PickResult r = w->sceneView()->scene().pick(p.x(), p.y());
      if (r.kind == PickResult::Kind::PalmPose)
      {
        picked = true;
        QCOMPARE(r.name, marks[r.index].label);
      }
    }
    QVERIFY2(picked, "no mark could be picked");
    QTest::qWait(200);
    // Looked at: the marks around the vase, framed, with the legend.
    find<QCheckBox>("objectWidgetCheck")->setChecked(false);
    w->findChild<QDockWidget*>("styleDock")->raise();
    Eigen::AlignedBox3d box;
    for (const ScenePalmMark& m : marks)
      box.extend(m.pose.translation());
    w->sceneView()->scene().frameBox(box);
    w->sceneView()->render();
    QTest::qWait(200);
    QVERIFY(w->screenshot().save(shot("reachability.png")));

    // The object moved 3 m away, beyond the arm: the view follows, nothing is reachable.
    const Eigen::Isometry3d start = object().pose;
    Eigen::Isometry3d far = start;
    far.translation().x() += 3.0;
    doc()->moveObject(far, "Move object");
    QTRY_VERIFY_WITH_TIMEOUT(!overlay->busy() && overlay->map() &&
        overlay->map()->candidates.front().palmPose.translation().x() > 2.0,
      20000);
    QCOMPARE(overlay->map()->counts[static_cast<int>(PalmOutcome::Ok)], 0);
    QVERIFY(overlay->map()->counts[static_cast<int>(PalmOutcome::ArmIk)] > 0);
    doc()->undoStack()->undo();
    QTRY_VERIFY_WITH_TIMEOUT(!overlay->busy() && overlay->map() &&
        overlay->map()->counts[static_cast<int>(PalmOutcome::Ok)] == ok,
      20000);
    check->setChecked(false);
    QVERIFY(w->sceneView()->scene().palmMarks().empty());
  }

  void anotherObjectLeavesTheOldObjectsEditsInertAndTheStyleEditsUndoable()
  {
    QUndoStack* undo = doc()->undoStack();
    std::vector<GraspStyle> styles = doc()->hand()->styles;
    const double mMax = styles[0].m_max;
    styles[0].m_max = mMax + 1.0;
    doc()->editStyles(styles, "Set m_max");
    doc()->moveObject(pose(Eigen::Matrix3d::Identity(),
                        object().pose.translation() + Eigen::Vector3d(0.03, 0, 0)),
      "Move object");
    const QString cylinder = QFileInfo(QString::fromStdString(defaultSceneFile())).absolutePath() +
      "/../objects/cylinder.object.yaml";
    QVERIFY(w->openObject(cylinder));
    QCOMPARE(QString::fromStdString(object().name), QString("cylinder"));
    QVERIFY(!doc()->isSceneModified());
    const Eigen::Isometry3d placed = object().pose;
    undo->undo(); // the vase's move: inert, the cylinder stays where it was put
    QCOMPARE(QString::fromStdString(object().name), QString("cylinder"));
    QVERIFY(object().pose.isApprox(placed, 0.0));
    undo->undo(); // the style edit still undoes
    QCOMPARE(doc()->hand()->styles[0].m_max, mMax);
    QVERIFY(!doc()->isModified());
  }

  void cleanupTestCase()
  {
    delete w;
  }
};

int main(int argc, char** argv)
{
  return graspbox::test::runGuiTest<GuiObjectTest>("test_gui_object", argc, argv);
}

#include "test_gui_object.moc"
