// Picking in the 3-D view: a click on the object, an OCP, a link or a GRC shows its name and
// properties in the Selection panel and the status bar. The points clicked are computed from the
// models (object pose, forward kinematics), projected through the view's camera. Needs an X
// display (Xvfb in CI).
#include "GuiTestSupport.h"
#include "model/Kinematics.h"
#include "scene/GraspScene.h"
#include "widgets/Document.h"
#include "widgets/MainWindow.h"
#include "widgets/SceneView.h"

#include <QApplication>
#include <QDir>
#include <QLabel>
#include <QStatusBar>
#include <QSurfaceFormat>
#include <QVTKOpenGLWindow.h>
#include <QtTest>

using namespace graspbox;
using namespace graspbox::ui;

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
    w->show();
    QVERIFY(QTest::qWaitForWindowExposed(w));
    QVERIFY(w->openScene());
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
    int i = -1;
    for (int k = 0; k < static_cast<int>(doc->hand()->styles.size()); ++k)
      if (doc->hand()->styles[k].id == 229)
        i = k;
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
