// The mouse in the 3-D view. Picking: a click on the object, an OCP, a link or a GRC shows its name
// and properties in the Selection panel and the status bar; the points clicked are computed from
// the models (object pose, forward kinematics), projected through the view's camera. Orbiting: a
// left drag turns the camera about its focal point, drawn without multisampling while it moves and
// with it once it stops. Needs an X display (Xvfb in CI).
#include "GuiTestSupport.h"
#include "model/Kinematics.h"
#include "scene/GraspScene.h"
#include "widgets/Document.h"
#include "widgets/MainWindow.h"
#include "widgets/SceneView.h"

#include <QApplication>
#include <QDir>
#include <QLabel>
#include <QPushButton>
#include <QStatusBar>
#include <QSurfaceFormat>
#include <QUndoStack>
#include <QVTKOpenGLWindow.h>
#include <QWheelEvent>
#include <QtTest>
#include <vtkCamera.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>

#include <functional>

using namespace graspbox;
using namespace graspbox::ui;

namespace
{

/// A left drag from the sky in the upper left corner, `steps` moves of 5 px to the right; checks
/// during the drag what `whileMoving` says, then releases.
void dragInTheSky(MainWindow* w, int steps, const std::function<void()>& whileMoving)
{
  QWindow* gl = w->sceneView()->vtkWindow();
  auto send = [gl](QEvent::Type type, const QPoint& pos, Qt::MouseButtons buttons)
  {
    QMouseEvent e(type, pos, gl->mapToGlobal(pos), Qt::LeftButton, buttons, Qt::NoModifier);
    QApplication::sendEvent(gl, &e);
  };
  const QPoint from(20, 20);
  send(QEvent::MouseButtonPress, from, Qt::LeftButton);
  for (int i = 1; i <= steps; ++i)
    send(QEvent::MouseMove, from + QPoint(5 * i, 0), Qt::LeftButton);
  whileMoving();
  send(QEvent::MouseButtonRelease, from + QPoint(5 * steps, 0), Qt::NoButton);
}

} // namespace

class GuiPickingTest : public QObject
{
  Q_OBJECT
  MainWindow* w = nullptr;

  GraspScene& scene() const
  {
    return w->sceneView()->scene();
  }
  const Workspace& ws() const
  {
    return w->document()->workspace();
  }
  int styleIndex(int id) const
  {
    return graspbox::test::styleIndex(*w->document()->hand(), id);
  }
  QString shot(const QString& name) const
  {
    return graspbox::test::screenshotPath(name);
  }
  /// Widget (Qt) position where world point p is drawn.
  QPoint widgetPos(const Eigen::Vector3d& p) const
  {
    const Eigen::Vector2d d = scene().worldToDisplay(p);
    const double ratio = w->sceneView()->vtkWindow()->devicePixelRatio();
    return QPoint(static_cast<int>(std::lround(d.x() / ratio)),
      w->sceneView()->vtkWindow()->height() - 1 - static_cast<int>(std::lround(d.y() / ratio)));
  }
  /// The vase's neck (OCP B: 0.10 < z < 0.32 in the object frame), on its axis.
  Eigen::Vector3d neck() const
  {
    return ws().object->pose * Eigen::Vector3d(0, 0, 0.21);
  }

private slots:
  void initTestCase()
  {
    w = new MainWindow;
    QVERIFY(graspbox::test::showDefaultScene(w));
    w->sceneView()->setLayerVisible(Layer::Ocps, true);
    w->sceneView()->render();
    QTest::qWait(100);
  }

  void clickOnTheVaseNeckPicksOcpB()
  {
    const Eigen::Vector2d d = scene().worldToDisplay(neck());
    const PickResult r = scene().pick(d.x(), d.y());
    QCOMPARE(r.kind, PickResult::Kind::Ocp);
    QCOMPARE(r.name, std::string("B"));
    // The box reported is the one drawn: its centre is on the vase axis, within the neck.
    const Eigen::Vector3d c = ws().object->pose.inverse() * r.boxPose.translation();
    QVERIFY(c.head<2>().norm() < 0.01);
    QVERIFY(c.z() > 0.10 && c.z() < 0.32);
  }

  void clickWithOcpsHiddenPicksTheObjectThroughTheWindow()
  {
    w->sceneView()->setLayerVisible(Layer::Ocps, false);
    const Eigen::Vector2d d = scene().worldToDisplay(neck());
    const PickResult r = scene().pick(d.x(), d.y());
    QCOMPARE(r.kind, PickResult::Kind::Object);
    QCOMPARE(r.name, ws().object->name);
    // The picked point is on the vase's surface at the height clicked, off the axis by its radius.
    const Eigen::Vector3d local = ws().object->pose.inverse() * r.point;
    QVERIFY2(std::abs(local.z() - 0.21) < 0.02, qPrintable(QString::number(local.z())));
    QVERIFY(local.head<2>().norm() > 0.005 && local.head<2>().norm() < 0.08);
    // The same click with the mouse: the Selection panel and the status bar tell.
    QTest::mouseClick(
      w->sceneView()->vtkWindow(), Qt::LeftButton, Qt::NoModifier, widgetPos(neck()));
    auto* info = w->findChild<QLabel*>("pickInfo");
    QVERIFY2(info->text().startsWith("object " + QString::fromStdString(ws().object->name)),
      qPrintable(info->text()));
    QVERIFY(info->text().contains(QString("mass %1 kg").arg(ws().object->mass)));
    QVERIFY(w->statusBar()->currentMessage().contains("object"));
    w->sceneView()->setLayerVisible(Layer::Ocps, true);
  }

  void clickOnTheTorsoPicksThatLink()
  {
    const RobotModel& robot = *ws().robot;
    const int torso = robot.linkIndex("torso");
    QVERIFY(torso >= 0);
    // The centre of the torso's last visual (the head sphere; the pedestal, its first visual, is
    // behind the table in the iso view).
    const Link& link = robot.link(torso);
    QVERIFY(!link.visuals.empty());
    const Eigen::Vector3d p =
      linkPose(robot, w->document()->posture(), torso) * link.visuals.back().origin.translation();
    const Eigen::Vector2d d = scene().worldToDisplay(p);
    const PickResult r = scene().pick(d.x(), d.y());
    QVERIFY2(r.kind == PickResult::Kind::Link && r.name == "torso",
      qPrintable(QString("%1 %2").arg(pickKindName(r.kind)).arg(QString::fromStdString(r.name))));
    QCOMPARE(r.index, torso);
    QTest::mouseClick(w->sceneView()->vtkWindow(), Qt::LeftButton, Qt::NoModifier, widgetPos(p));
    const QString text = w->findChild<QLabel*>("pickInfo")->text();
    QVERIFY2(text.startsWith("link torso"), qPrintable(text));
    QVERIFY(text.contains(QString("mass %1 kg").arg(link.mass, 0, 'g', 4)));
    QVERIFY(w->screenshot().save(shot("picked_link.png")));
  }

  void backgroundPicksNothing()
  {
    // The view's upper left corner shows the sky in the iso view.
    const auto* v = w->sceneView()->vtkWindow();
    const PickResult r = scene().pick(3, v->height() * v->devicePixelRatio() - 3);
    QCOMPARE(r.kind, PickResult::Kind::None);
  }

  void clickOnAGrcEdgePicksTheGrc()
  {
    Document* doc = w->document();
    const int i = styleIndex(229);
    doc->setSelectedStyle(i);
    w->sceneView()->render();
    const GraspStyle& s = doc->hand()->styles[i];
    const Eigen::Isometry3d box =
      linkPose(*ws().robot, doc->posture(), doc->hand()->palmLinkIndex) * s.grc.pose();
    // The middle of the GRC's far +x end edge (x = +e_x/2, y = +e_y/2): the wireframe is drawn
    // there.
    const Eigen::Vector3d p = box * Eigen::Vector3d(s.grc.edges.x() / 2, s.grc.edges.y() / 2, 0);
    const Eigen::Vector2d d = scene().worldToDisplay(p);
    const PickResult r = scene().pick(d.x(), d.y());
    QCOMPARE(r.kind, PickResult::Kind::Grc);
    QCOMPARE(r.name, std::string("229"));
    QVERIFY((r.boxEdges - s.grc.edges).norm() < 1e-12);
    doc->setSelectedStyle(-1);
  }

  void viewHandFramesThePalmTheFingersAndTheGrc()
  {
    Document* doc = w->document();
    const int i = styleIndex(221);
    doc->setSelectedStyle(i);
    w->findChild<QPushButton*>("viewHand")->click();
    // Every corner of the palm's, the fingers' and 221's GRC's box (poses computed here) is in the
    // window, and the box fills a good part of it: the whole robot and table ("fit") would leave
    // the hand a few dozen pixels wide.
    const Eigen::Isometry3d palm =
      linkPose(*ws().robot, doc->posture(), doc->hand()->palmLinkIndex);
    Eigen::AlignedBox3d box;
    box.extend(palm.translation());
    for (const FingerDescription& f : doc->hand()->fingers)
      for (int l : f.contactLinkIndices)
        box.extend(linkPose(*ws().robot, doc->posture(), l).translation());
    const GraspStyle& s = doc->hand()->styles[i];
    const Eigen::Vector3d h = 0.5 * s.grc.edges;
    for (int c = 0; c < 8; ++c)
      box.extend(palm * s.grc.pose() *
        Eigen::Vector3d(c & 1 ? h.x() : -h.x(), c & 2 ? h.y() : -h.y(), c & 4 ? h.z() : -h.z()));
    const int* size = w->sceneView()->vtkWindow()->renderWindow()->GetSize();
    Eigen::AlignedBox2d shown;
    for (int c = 0; c < 8; ++c)
    {
      const Eigen::Vector2d d = scene().worldToDisplay(box.corner(Eigen::AlignedBox3d::CornerType(c)));
      QVERIFY2(d.x() >= 0 && d.x() <= size[0] && d.y() >= 0 && d.y() <= size[1],
        qPrintable(QString("corner %1 at %2, %3").arg(c).arg(d.x()).arg(d.y())));
      shown.extend(d);
    }
    QVERIFY(shown.sizes().maxCoeff() > 0.5 * std::min(size[0], size[1]));
    QVERIFY(w->screenshot().save(shot("view_hand_221.png")));
    doc->setSelectedStyle(-1);
    w->sceneView()->setCamera(CameraPreset::Iso);
  }

  void aLeftDragOrbitsWithoutMultisamplingUntilItStops()
  {
    SceneView* view = w->sceneView();
    // A click (press and release, no move) is no camera move: the frame is not redrawn jagged.
    QTest::mouseClick(view->vtkWindow(), Qt::LeftButton, Qt::NoModifier, QPoint(20, 20));
    QVERIFY(!view->moving());
    view->setCamera(CameraPreset::Iso);
    view->setMultiSamples(8);
    vtkRenderWindow* rw = view->vtkWindow()->renderWindow();
    const int still = rw->GetMultiSamples(); // the context's limit, after the render
    QVERIFY(still > 0);
    vtkCamera* camera = scene().renderer()->GetActiveCamera();
    camera->OrthogonalizeViewUp(); // as the style does after each step: one axis for every step
    const Eigen::Vector3d focal(camera->GetFocalPoint());
    const Eigen::Vector3d start(camera->GetPosition());
    const Eigen::Vector3d up(camera->GetViewUp());
    const int steps = 10;
    dragInTheSky(w, steps,
      [&]
      {
        QVERIFY(view->moving());
        QCOMPARE(rw->GetMultiSamples(), 0);
        QCOMPARE(view->multiSamples(), 8); // what the view asks for when still
      });
    QTRY_VERIFY_WITH_TIMEOUT(!view->moving(), 2000);
    QCOMPARE(rw->GetMultiSamples(), still);
    // An orbit about the focal point: same focal point and distance, turned about the view-up
    // axis by MotionFactor (10) * 20 / width degrees per pixel (VTK's trackball camera, Rotate).
    const Eigen::Vector3d end(camera->GetPosition());
    QVERIFY((Eigen::Vector3d(camera->GetFocalPoint()) - focal).norm() < 1e-9);
    QVERIFY(std::abs((end - focal).norm() - (start - focal).norm()) < 1e-9);
    const int width = rw->GetSize()[0];
    const double expected = 5.0 * steps * 20.0 / width * 10.0 * M_PI / 180.0;
    const Eigen::Vector3d a = (start - focal) - (start - focal).dot(up) * up;
    const Eigen::Vector3d b = (end - focal) - (end - focal).dot(up) * up;
    const double turned = std::atan2(a.cross(b).norm(), a.dot(b));
    QVERIFY2(
      std::abs(turned - expected) < 1e-6, qPrintable(QString("%1 %2").arg(turned).arg(expected)));
    // Kept while moving when asked.
    view->setSmoothWhileMoving(true);
    dragInTheSky(w, 3, [&] { QCOMPARE(rw->GetMultiSamples(), still); });
    QTRY_VERIFY_WITH_TIMEOUT(!view->moving(), 2000);
    view->setSmoothWhileMoving(false);
    view->setCamera(CameraPreset::Iso);
  }

  void aWheelStepZoomsWithoutMultisamplingUntilItStops()
  {
    SceneView* view = w->sceneView();
    QTRY_VERIFY_WITH_TIMEOUT(!view->moving(), 2000);
    view->setCamera(CameraPreset::Iso);
    view->setMultiSamples(8);
    vtkRenderWindow* rw = view->vtkWindow()->renderWindow();
    const int still = rw->GetMultiSamples();
    vtkCamera* camera = scene().renderer()->GetActiveCamera();
    const Eigen::Vector3d focal(camera->GetFocalPoint());
    const double before = (Eigen::Vector3d(camera->GetPosition()) - focal).norm();
    // One notch forward (120 eighths of a degree) at the view's centre.
    QWindow* gl = view->vtkWindow();
    const QPointF at(gl->width() / 2.0, gl->height() / 2.0);
    QWheelEvent wheel(at, gl->mapToGlobal(at.toPoint()), QPoint(), QPoint(0, 120), Qt::NoButton,
      Qt::NoModifier, Qt::NoScrollPhase, false);
    QApplication::sendEvent(gl, &wheel);
    QVERIFY(view->moving());
    QCOMPARE(rw->GetMultiSamples(), 0);
    // VTK's trackball camera dollies by 1.1^(MotionFactor 10 * 0.2 * MouseWheelMotionFactor 1)
    // = 1.21 towards the focal point.
    const double after = (Eigen::Vector3d(camera->GetPosition()) - focal).norm();
    QVERIFY2(std::abs(before / after - 1.21) < 1e-9, qPrintable(QString::number(before / after)));
    QTRY_VERIFY_WITH_TIMEOUT(!view->moving(), 2000);
    QCOMPARE(rw->GetMultiSamples(), still);
    view->setCamera(CameraPreset::Iso);
  }

  void shortcutsWorkWithTheFocusInTheView()
  {
    QWindow* gl = w->sceneView()->vtkWindow();
    QUndoStack* undo = w->document()->undoStack();
    const int at = undo->index();
    Eigen::VectorXd q = w->document()->posture();
    const Eigen::VectorXd before = q;
    q[0] += 0.1;
    w->document()->setPosture(q);
    w->document()->commitPosture(before, "test move");
    QCOMPARE(undo->index(), at + 1);
    // The keyboard focus in the 3-D view (a native window of its own): the window's shortcuts
    // still work, Ctrl+Z undoes and Ctrl+Shift+Z redoes.
    w->activateWindow();
    gl->requestActivate();
    QTRY_COMPARE_WITH_TIMEOUT(QGuiApplication::focusWindow(), gl, 2000);
    QTest::keyClick(gl, Qt::Key_Z, Qt::ControlModifier);
    QCOMPARE(undo->index(), at);
    QVERIFY((w->document()->posture() - before).norm() < 1e-12);
    QTest::keyClick(gl, Qt::Key_Z, Qt::ControlModifier | Qt::ShiftModifier);
    QCOMPARE(undo->index(), at + 1);
    QVERIFY((w->document()->posture() - q).norm() < 1e-12);
    undo->undo();
  }

  void cleanupTestCase()
  {
    delete w;
  }
};

int main(int argc, char** argv)
{
  return graspbox::test::runGuiTest<GuiPickingTest>("test_gui_picking", argc, argv);
}

#include "test_gui_picking.moc"
