// Authoring a style against its own hand in the window (issue "authoring in the window", grasp
// styles): "Suggest GRC from posture" shows core's suggestion as a grey ghost, applies it as one
// undoable edit (undone and redone here), or discards it; "Try on a box" shows core's trial (the
// closed fingers, their contacts, the final test's verdicts). Needs an X display.
#include "GuiTestSupport.h"
#include "geometry/Rpy.h"
#include "hand/HandStarter.h"
#include "io/UrdfLoader.h"
#include "model/Kinematics.h"
#include "model/RobotComposition.h"
#include "planner/StyleTrial.h"
#include "planner/Workspace.h"
#include "scene/GraspScene.h"
#include "scene/ObjectMoveWidget.h"
#include "util/Paths.h"
#include "widgets/Document.h"
#include "widgets/HandPreview.h"
#include "widgets/MainWindow.h"
#include "widgets/NewHandWizard.h"
#include "widgets/SceneView.h"
#include "widgets/StyleTools.h"

#include <QComboBox>
#include <QCoreApplication>
#include <QDockWidget>
#include <QFile>
#include <QFileInfo>
#include <QJsonDocument>
#include <QJsonObject>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QPainter>
#include <QProcess>
#include <QPushButton>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QUndoStack>
#include <QtTest>

#include <algorithm>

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
    return graspbox::test::styleIndex(*w->document()->hand(), id);
  }
  template<class T>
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
    const GraspRectangularConvex expected = suggestGrc(
      robot, *doc()->hand(), doc()->hand()->styles[i], detectPalmNormal(robot, *doc()->hand()));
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
    const StyleTrial t = tryStyleOnBox(doc()->workspace().robot, *doc()->hand(), 229, start);
    find<QPushButton>("tryOnBoxButton")->click();
    const QString report = w->styleTools()->trialReport();
    for (const StyleTrial::Finger& f : t.fingers)
      QVERIFY2(report.contains(QString::fromStdString(f.finger) +
                 (f.touched ? " touches with " + QString::fromStdString(f.link) : ": no contact")),
        qPrintable(report));
    QVERIFY(
      report.contains(QString("force closure: %1").arg(t.closure.forceClosure ? "yes" : "no")));
    QVERIFY(report.contains(QString("holds the box: %1").arg(t.closure.holds ? "yes" : "no")));
    // The closed fingers are shown, not recorded as an edit.
    QVERIFY(doc()->posture().isApprox(t.q, 1e-12));
    QVERIFY(!doc()->isModified());
    QTest::qWait(200);
    QVERIFY(w->screenshot().save(graspbox::test::screenshotPath("try_on_a_box.png")));
    doc()->setPosture(start);
  }

  void theMountWidgetMovesTheHandAndWritesTheMountsFields()
  {
    const QString robots = QString::fromStdString(resourcePath("robots/iiwa7_allegro"));
    const QString arm = robots + "/iiwa7/iiwa7.urdf";
    const QString hand = robots + "/allegro_hand/allegro_hand_right.urdf";
    const Eigen::Vector3d mountXyz(0.095, 0, 0), mountRpy(0, 90, 0), baseXyz(0.1, -0.15, 0.752);
    const Eigen::Isometry3d mount0 = poseFromXyzRpy(mountXyz, mountRpy * M_PI / 180);
    // Where the hand is to go, in the hand root's own frame: 3 cm along its x, 2 cm along its z,
    // turned 30 degrees about its z.
    Eigen::Isometry3d shift = Eigen::Isometry3d::Identity();
    shift.translate(Eigen::Vector3d(0.03, 0, 0.02));
    shift.rotate(Eigen::AngleAxisd(M_PI / 6, Eigen::Vector3d::UnitZ()));
    Eigen::Isometry3d root0, rootAfterNext;
    Eigen::Isometry3d fields;
    bool shown = false;
    w->runNewHandWizard(
      [&](NewHandWizard& wz)
      {
        wz.setComposed(arm, hand, "ee_link", mountXyz, mountRpy, baseXyz);
        wz.findChild<QPushButton*>("previewRobot")->click();
        // Core composes on a worker thread: the click returns at once (its result can only come
        // back through the event loop), the view shows the robot and the widget afterwards.
        QVERIFY(wz.composing());
        QTRY_VERIFY_WITH_TIMEOUT(!wz.composing(), 30000);
        QCOMPARE(wz.currentId(), int(NewHandWizard::RobotPage));
        ObjectMoveWidget* widget = wz.preview()->mountWidget();
        QVERIFY(widget && widget->enabled());
        shown = true;
        const int root = wz.robot()->joint(wz.robot()->jointIndex(kMountJointName)).childLink;
        root0 = forwardKinematics(*wz.robot(), wz.robot()->neutral())[root];
        QVERIFY(widget->objectPose().isApprox(root0, 1e-9));
        QTest::qWait(50);
        QVERIFY(wz.preview()->frameImage().save(
          graspbox::test::screenshotPath("new_hand_mount_before.png")));
        Eigen::Isometry3d half = root0;
        half.translate(Eigen::Vector3d(0.015, 0, 0.01));
        widget->interact({ half, root0 * shift });
        fields = wz.mountTransform();
        QTest::qWait(50);
        QVERIFY(wz.preview()->frameImage().save(
          graspbox::test::screenshotPath("new_hand_mount_dragged.png")));
        // Next: core composes the robot again from the fields, then the page changes.
        wz.next();
        QCOMPARE(wz.currentId(), int(NewHandWizard::RobotPage));
        QVERIFY(wz.composing());
        QTRY_COMPARE_WITH_TIMEOUT(wz.currentId(), int(NewHandWizard::PalmPage), 30000);
        QVERIFY(!widget->enabled());
        // The palm preselected: the hand URDF's root link (allegro_hand_right.urdf: base_link).
        QCOMPARE(
          wz.findChild<QListWidget*>("palmLinks")->currentItem()->text(), QString("base_link"));
        const int root1 = wz.robot()->joint(wz.robot()->jointIndex(kMountJointName)).childLink;
        rootAfterNext = forwardKinematics(*wz.robot(), wz.robot()->neutral())[root1];
        // Back, Show in the view again (the fields' robot is composed already: no worker), and
        // Next without a drag: the widget belongs to the robot page and is gone on the next.
        wz.back();
        QCOMPARE(wz.currentId(), int(NewHandWizard::RobotPage));
        wz.findChild<QPushButton*>("previewRobot")->click();
        QTRY_VERIFY_WITH_TIMEOUT(!wz.composing(), 30000);
        QVERIFY(widget->enabled());
        wz.next();
        QCOMPARE(wz.currentId(), int(NewHandWizard::PalmPage));
        QVERIFY(!widget->enabled());
        wz.reject();
      });
    QVERIFY(shown);
    // The hand's root sits at (flange) x mount: moving it by `shift` in its own frame makes the
    // mount mount0 x shift. The fields keep 0.1 mm and 0.01 degree.
    const Eigen::Isometry3d expected = mount0 * shift;
    QVERIFY2((fields.translation() - expected.translation()).norm() < 1e-4,
      qPrintable(QString("mount xyz %1 %2 %3")
                   .arg(fields.translation().x())
                   .arg(fields.translation().y())
                   .arg(fields.translation().z())));
    QVERIFY(Eigen::AngleAxisd(fields.linear().transpose() * expected.linear()).angle() < 1e-3);
    QVERIFY((rootAfterNext.translation() - (root0 * shift).translation()).norm() < 2e-4);
    QVERIFY(
      Eigen::AngleAxisd(rootAfterNext.linear().transpose() * (root0 * shift).linear()).angle() <
      1e-3);
  }

  void theNewHandWizardTurnsIiwa7AndAllegroIntoAnUnsavedHand()
  {
    QTemporaryDir tmp;
    QVERIFY(tmp.isValid());
    const QString robots = QString::fromStdString(resourcePath("robots/iiwa7_allegro"));
    const QString arm = robots + "/iiwa7/iiwa7.urdf";
    const QString hand = robots + "/allegro_hand/allegro_hand_right.urdf";
    const QString broken = tmp.filePath("broken.urdf");
    QFile f(broken);
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write("<robot name='x'><link name='a'/><joint name='j' type='revolute'>");
    f.close();
    // The iiwa7 on the project's pedestal, the Allegro on its flange
    // (resources/scenes/iiwa7_allegro).
    const Eigen::Vector3d mountXyz(0.095, 0, 0), mountRpy(0, 90, 0), baseXyz(0.1, -0.15, 0.752);
    QStringList errors;
    int fingerRows = 0;
    const std::shared_ptr<const RobotModel> robotBefore = doc()->workspace().robot;
    const bool ok = w->runNewHandWizard(
      [&](NewHandWizard& wz)
      {
        // Bad input: core's one-line reason beside the fields, the fields kept. Core composes on
        // a worker thread; its verdict comes back through the event loop.
        const auto composed = [&] { QTRY_VERIFY_WITH_TIMEOUT(!wz.composing(), 30000); };
        wz.setComposed(arm, broken, "ee_link", mountXyz, mountRpy, baseXyz);
        wz.next();
        composed();
        errors << wz.errorText();
        QCOMPARE(wz.currentId(), int(NewHandWizard::RobotPage));
        QCOMPARE(wz.findChild<QLineEdit*>("handUrdf")->text(), broken);
        wz.setComposed(arm, hand, "no_such_link", mountXyz, mountRpy, baseXyz);
        wz.next();
        composed();
        errors << wz.errorText();
        QCOMPARE(wz.currentId(), int(NewHandWizard::RobotPage));
        wz.setComposed(arm, arm, "ee_link", mountXyz, mountRpy, baseXyz); // every name clashes
        wz.next();
        composed();
        errors << wz.errorText();
        QCOMPARE(wz.currentId(), int(NewHandWizard::RobotPage));
        QTest::qWait(50);
        QVERIFY(wz.grab().save(graspbox::test::screenshotPath("new_hand_robot_error.png")));
        // Fields changed while core composes: its stale verdict is dropped, the fields' robot
        // composed and Next taken (the broken hand's error never shown).
        wz.setComposed(arm, broken, "ee_link", mountXyz, mountRpy, baseXyz);
        wz.next();
        QVERIFY(wz.composing());
        wz.setComposed(arm, hand, "ee_link", mountXyz, mountRpy, baseXyz);
        wz.next();
        QCOMPARE(wz.currentId(), int(NewHandWizard::RobotPage));
        QTRY_COMPARE_WITH_TIMEOUT(wz.currentId(), int(NewHandWizard::PalmPage), 30000);
        QVERIFY(wz.errorText().isEmpty());
        QCOMPARE(wz.robot()->dof(), 7 + 16);
        // A palm with no finger below it: a fingertip.
        QVERIFY(wz.setPalmLink("link_3.0_tip"));
        wz.next();
        errors << wz.errorText();
        QCOMPARE(wz.currentId(), int(NewHandWizard::PalmPage));
        QVERIFY(wz.setPalmLink("base_link"));
        // The preview shows the composed robot with the palm link highlighted; a link reported
        // by a click in it becomes the palm link (then back to base_link).
        const int palm = wz.robot()->linkIndex("base_link");
        QCOMPARE(wz.preview()->highlightedLinks(), std::vector<int>{ palm });
        emit wz.preview()->linkPicked(wz.robot()->linkIndex("link_9.0"));
        QCOMPARE(
          wz.findChild<QListWidget*>("palmLinks")->currentItem()->text(), QString("link_9.0"));
        QCOMPARE(
          wz.preview()->highlightedLinks(), std::vector<int>{ wz.robot()->linkIndex("link_9.0") });
        emit wz.preview()->linkPicked(palm);
        QTest::qWait(50);
        QVERIFY(wz.grab().save(graspbox::test::screenshotPath("new_hand_palm.png")));
        const QImage view = wz.preview()->frameImage();
        QVERIFY(!view.isNull());
        QVERIFY(view.save(graspbox::test::screenshotPath("new_hand_palm_preview.png")));
        // A real click: the view is framed on the palm's origin, where the palm's mesh is.
        const int hit = wz.preview()->pickAt(wz.preview()->rect().center());
        QVERIFY2(hit >= 0, "the click at the palm hit no link");
        QCOMPARE(wz.findChild<QListWidget*>("palmLinks")->currentItem()->text(),
          QString::fromStdString(wz.robot()->link(hit).name));
        qInfo("a click at the view's centre picked %s", wz.robot()->link(hit).name.c_str());
        emit wz.preview()->linkPicked(palm);
        wz.next();
        QCOMPARE(wz.currentId(), int(NewHandWizard::FingersPage));
        fingerRows = wz.fingerTable()->rowCount();
        // Selecting a finger's row highlights the links its joints move and its contact link.
        int thumbRow = -1;
        for (int r = 0; r < wz.fingerTable()->rowCount(); ++r)
          if (wz.fingerTable()->item(r, 0)->text() == "thumb")
            thumbRow = r;
        QVERIFY(thumbRow >= 0);
        wz.fingerTable()->setCurrentCell(thumbRow, 0);
        std::vector<int> thumbLinks;
        for (const char* l :
          { "link_12.0", "link_13.0", "link_14.0", "link_15.0", "link_15.0_tip" })
          thumbLinks.push_back(wz.robot()->linkIndex(l));
        std::vector<int> lit = wz.preview()->highlightedLinks();
        std::sort(lit.begin(), lit.end());
        std::sort(thumbLinks.begin(), thumbLinks.end());
        QCOMPARE(lit, thumbLinks);
        QVERIFY(wz.preview()->frameImage().save(
          graspbox::test::screenshotPath("new_hand_thumb_preview.png")));
        // An edit of what core found: the ring finger closes the other way.
        QTableWidget* table = wz.fingerTable();
        for (int r = 0; r < table->rowCount(); ++r)
          if (table->item(r, 0)->text() == "ring")
            qobject_cast<QComboBox*>(table->cellWidget(r, 4))->setCurrentIndex(1);
        QTest::qWait(50);
        // The window's grab leaves the preview's native GL window blank: its frame drawn in.
        QImage shot = wz.grab().toImage();
        QPainter painter(&shot);
        painter.drawImage(wz.preview()->mapTo(&wz, QPoint(0, 0)), wz.preview()->frameImage());
        painter.end();
        QVERIFY(shot.save(graspbox::test::screenshotPath("new_hand_fingers.png")));
        wz.accept();
      });
    QVERIFY(ok);
    // Finish: core builds the new workspace on a worker thread, the window adopts it afterwards
    // and shows its robot over a few frames.
    QVERIFY(w->openingNewHand());
    QVERIFY(doc()->workspace().robot == robotBefore); // the current workspace meanwhile
    QTRY_VERIFY_WITH_TIMEOUT(!w->openingNewHand(), 30000);
    QVERIFY(w->sceneView()->loading());
    QTRY_VERIFY_WITH_TIMEOUT(!w->sceneView()->loading(), 30000);
    QVERIFY(w->screenshot().save(graspbox::test::screenshotPath("new_hand_opened.png")));
    QCOMPARE(errors.size(), 4);
    QVERIFY2(errors[0].contains(broken), qPrintable(errors[0]));
    QVERIFY2(errors[1].contains("no_such_link"), qPrintable(errors[1]));
    QVERIFY2(!errors[2].isEmpty(), "a robot composed with itself is refused");
    QVERIFY2(errors[3].contains("link_3.0_tip"), qPrintable(errors[3]));
    QCOMPARE(fingerRows, 4); // thumb, index, middle, ring

    // What the window opened is core's starter hand on the composed robot, unsaved.
    QVERIFY(w->isWindowModified());
    QVERIFY(doc()->handFile().isEmpty());
    const RobotModel composed =
      composeRobots(loadUrdf(arm.toStdString()), arm.toStdString(), loadUrdf(hand.toStdString()),
        hand.toStdString(), { "ee_link", poseFromXyzRpy(mountXyz, mountRpy * M_PI / 180) },
        poseFromXyzRpy(baseXyz, Eigen::Vector3d::Zero()));
    HandStarterRequest req;
    req.palmLink = "base_link";
    HandStarter expected = startHand(composed, req);
    for (GraspStyle& st : expected.hand.styles)
      for (StyleFinger& sf : st.fingers)
        if (sf.finger == "ring")
          sf.closingSign = -sf.closingSign; // the edit made in the table
    QVERIFY(*doc()->hand() == expected.hand);
    QCOMPARE(doc()->workspace().robot->dof(), composed.dof());
    QVERIFY(!doc()->workspace().environment.empty()); // the scene's table stays

    // Saved as a hand file and a scene, which the CLI accepts and plans with.
    const QString handFile = tmp.filePath("allegro.hand.yaml");
    const QString scene = tmp.filePath("allegro.scene.yaml");
    QVERIFY(w->saveHandAs(handFile));
    QVERIFY(!doc()->isModified());
    QVERIFY(w->saveSceneAs(scene));
    QVERIFY(!w->isWindowModified());
    const QString cli = QCoreApplication::applicationDirPath() + "/graspbox-cli";
    QProcess info;
    info.start(cli, { "info", "--scene", scene });
    QVERIFY(info.waitForFinished(60000));
    QCOMPARE(info.exitCode(), 0);
    QVERIFY(info.readAllStandardOutput().contains("joint_12.0"));
    // It grasps a YCB scan without a pose, which core puts at rest on the scene's table: the
    // soup can, within 200 palm samples, both tests passed (the plan's own verdicts).
    QProcess plan;
    plan.start(cli,
      { "plan", "--scene", scene, "--object",
        QString(GRASPBOX_SOURCE_DIR "/tests/data/ycb/ycb/tomato_soup_can.urdf"), "--seed", "1",
        "--samples", "200", "--time", "600000", "--json" });
    QVERIFY(plan.waitForFinished(120000));
    QVERIFY2(plan.exitCode() == 0, plan.readAllStandardError().constData());
    const QJsonObject result = QJsonDocument::fromJson(plan.readAllStandardOutput()).object();
    QVERIFY2(result.value("found").toBool(), qPrintable(result.value("why").toString()));
    QVERIFY(result.value("force_closure").toBool());
    QVERIFY(result.value("holds").toBool());
    qInfo("the wizard's hand on the soup can: style %d, epsilon %g",
      result.value("selected_style").toObject().value("id").toInt(),
      result.value("epsilon").toDouble());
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
