// Editing in the main window, driven like a user would: joint moves and style edits go through the
// undo stack (Edit > Undo / Redo), the grasp style editor's fields and the GRC box widget stay in
// sync with the document, and the hand file is saved (Save As), guarded against loss (close, open)
// and kept when a save fails. Needs an X display (Xvfb in CI).
#include "GuiTestSupport.h"
#include "io/HandFile.h"
#include "model/Kinematics.h"
#include "scene/GraspScene.h"
#include "scene/GrcBoxWidget.h"
#include "widgets/Document.h"
#include "widgets/MainWindow.h"
#include "widgets/PosturePanel.h"
#include "widgets/SceneView.h"
#include "widgets/StylePanel.h"

#include <QAbstractButton>
#include <QAction>
#include <QApplication>
#include <QComboBox>
#include <QDir>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QListWidget>
#include <QMessageBox>
#include <QPointer>
#include <QPushButton>
#include <QSignalSpy>
#include <QSlider>
#include <QSpinBox>
#include <QSurfaceFormat>
#include <QTemporaryDir>
#include <QTimer>
#include <QUndoStack>
#include <QVTKOpenGLWindow.h>
#include <QtTest>

#include <cmath>
#include <functional>
#include <memory>

using namespace graspbox;
using namespace graspbox::ui;
using graspbox::test::answerNextDialog;

namespace
{

double maxAbs(const Eigen::MatrixXd& m)
{
  return m.cwiseAbs().maxCoeff();
}

} // namespace

class GuiEditingTest : public QObject
{
  Q_OBJECT
  MainWindow* w = nullptr;
  QTemporaryDir tmp;

  Document* doc() const
  {
    return w->document();
  }
  const RobotModel& robot() const
  {
    return *doc()->workspace().robot;
  }
  int styleIndex(int id) const
  {
    return graspbox::test::styleIndex(*w->document()->hand(), id);
  }
  template<class T>
  T* find(const char* name) const
  {
    T* c = w->findChild<T*>(name);
    if (!c)
      qFatal("no widget %s", name);
    return c;
  }
  QString shot(const QString& name) const
  {
    return graspbox::test::screenshotPath(name);
  }
  /// Reloads the default scene without asking (the previous test's edits are discarded).
  void freshScene()
  {
    WorkspaceRequest r;
    doc()->load(r);
  }

private slots:
  void initTestCase()
  {
    QVERIFY(tmp.isValid());
    w = new MainWindow;
    QVERIFY(graspbox::test::showDefaultScene(w));
    QVERIFY(doc()->hand());
  }

  void init()
  {
    freshScene();
  }

  // --- 1. undo / redo ---------------------------------------------------------------------------

  void jointMovesMergeAndUndo()
  {
    const int joint = robot().jointIndex("r_elbow_pitch");
    const int v = robot().joint(joint).variable;
    const double lo = robot().joint(joint).lower, hi = robot().joint(joint).upper;
    const double before = doc()->posture()[v];
    QSlider* s = w->posturePanel()->slider(v);
    QUndoStack* undo = doc()->undoStack();
    QCOMPARE(undo->count(), 0);
    // A drag: many consecutive moves of one joint make one command.
    for (int k = 100; k <= 400; k += 50)
      s->setValue(k);
    QCOMPARE(undo->count(), 1);
    QCOMPARE(doc()->posture()[v], lo + (hi - lo) * 0.4);
    // Another joint: a second command.
    const int wrist = robot().joint(robot().jointIndex("r_wrist_pitch")).variable;
    w->posturePanel()->spinBox(wrist)->setValue(20.0);
    QCOMPARE(undo->count(), 2);
    QVERIFY(std::abs(doc()->posture()[wrist] - 20.0 * M_PI / 180) < 1e-12);
    // Edit > Undo and Redo carry the standard shortcuts (the window is never active under Xvfb
    // without a window manager, so the actions are triggered directly).
    QAction* undoAction = find<QAction>("undoAction");
    QAction* redoAction = find<QAction>("redoAction");
    QCOMPARE(undoAction->shortcut(), QKeySequence(QKeySequence::Undo));
    QCOMPARE(redoAction->shortcut(), QKeySequence(QKeySequence::Redo));
    QCOMPARE(undoAction->text(), QString("&Undo Move r_wrist_pitch"));
    undoAction->trigger();
    QCOMPARE(doc()->posture()[wrist], 0.0);
    QCOMPARE(doc()->posture()[v], lo + (hi - lo) * 0.4);
    undoAction->trigger();
    QCOMPARE(doc()->posture()[v], before);
    // The view follows: the slider shows the old value again.
    QCOMPARE(s->value(), static_cast<int>(std::lround((before - lo) / (hi - lo) * s->maximum())));
    redoAction->trigger();
    QCOMPARE(doc()->posture()[v], lo + (hi - lo) * 0.4);
    // Joint moves do not modify the hand file.
    QVERIFY(!doc()->isModified());
  }

  void applyPostureAsReferenceOfSelectedStyle()
  {
    const int i = styleIndex(229);
    QVERIFY(i >= 0);
    const double old = doc()->hand()->styles[i].referencePosture.at("index_flex1");
    auto* apply = find<QPushButton>("applyPostureButton");
    QVERIFY(!apply->isEnabled()); // no style selected yet
    doc()->setSelectedStyle(i);
    QVERIFY(apply->isEnabled());
    const int v = robot().joint(robot().jointIndex("index_flex1")).variable;
    w->posturePanel()->spinBox(v)->setValue(30.0);
    apply->click();
    QVERIFY(
      std::abs(doc()->hand()->styles[i].referencePosture.at("index_flex1") - M_PI / 6) < 1e-12);
    QVERIFY(doc()->isModified());
    QCOMPARE(doc()->undoStack()->undoText(), QString("Apply posture to style 229"));
    doc()->undoStack()->undo();
    QCOMPARE(doc()->hand()->styles[i].referencePosture.at("index_flex1"), old);
    QVERIFY(!doc()->isModified());
  }

  // --- 2. grasp style editor --------------------------------------------------------------------

  void editGrcEdgeThenUndo()
  {
    const int i = styleIndex(229);
    find<QListWidget>("styleList")->setCurrentRow(i);
    QCOMPARE(doc()->selectedStyle(), i);
    const Eigen::Vector3d old = doc()->hand()->styles[i].grc.edges;
    auto* ex = find<QDoubleSpinBox>("grcEdgeX");
    QCOMPARE(ex->value(), old.x() * 1000.0);
    ex->setValue(123.0);
    QCOMPARE(doc()->hand()->styles[i].grc.edges.x(), 0.123);
    QCOMPARE(doc()->hand()->styles[i].grc.edges.y(), old.y());
    QVERIFY(w->isWindowModified());
    // The view's box widget shows the new edge.
    QVERIFY(std::abs(w->sceneView()->grcWidget().edges().x() - 0.123) < 1e-9);
    doc()->undoStack()->undo();
    QCOMPARE(doc()->hand()->styles[i].grc.edges, old);
    QCOMPARE(ex->value(), old.x() * 1000.0);
    QVERIFY(std::abs(w->sceneView()->grcWidget().edges().x() - old.x()) < 1e-9);
    QVERIFY(!w->isWindowModified());
  }

  void rejectedEditShowsCoreReasonAndChangesNothing()
  {
    const int i = styleIndex(213);
    doc()->setSelectedStyle(i);
    const HandDescription before = *doc()->hand();
    find<QDoubleSpinBox>("grcEdgeZ")->setValue(0.0);
    QVERIFY2(w->stylePanel()->errorText().contains("GRC edges must be > 0"),
      qPrintable(w->stylePanel()->errorText()));
    QVERIFY(*doc()->hand() == before);
    QCOMPARE(doc()->undoStack()->count(), 0);
    QCOMPARE(find<QDoubleSpinBox>("grcEdgeZ")->value(), before.styles[i].grc.edges.z() * 1000.0);
    find<QDoubleSpinBox>("styleMass")->setValue(0.0);
    QVERIFY(w->stylePanel()->errorText().contains("m_max must be > 0 kg"));
    // Two styles may not share an id.
    find<QSpinBox>("styleId")->setValue(214);
    QVERIFY2(
      w->stylePanel()->errorText().contains("214"), qPrintable(w->stylePanel()->errorText()));
    QVERIFY(*doc()->hand() == before);
    // An accepted edit clears the message.
    find<QDoubleSpinBox>("styleMass")->setValue(0.25);
    QVERIFY(w->stylePanel()->errorText().isEmpty());
    QCOMPARE(doc()->hand()->styles[i].m_max, 0.25);
  }

  void addDuplicateRenameDeleteStyles()
  {
    const int n = static_cast<int>(doc()->hand()->styles.size());
    int maxId = 0;
    for (const GraspStyle& s : doc()->hand()->styles)
      maxId = std::max(maxId, s.id);
    auto* list = find<QListWidget>("styleList");
    list->setCurrentRow(0);
    find<QPushButton>("addStyle")->click();
    QCOMPARE(static_cast<int>(doc()->hand()->styles.size()), n + 1);
    QCOMPARE(doc()->selectedStyle(), 1);
    const GraspStyle& added = doc()->hand()->styles[1];
    QCOMPARE(added.id, maxId + 1);
    QCOMPARE(added.fingers.size(), doc()->hand()->fingers.size());
    QCOMPARE(list->count(), n + 1);
    // Rename by editing the list item.
    list->item(1)->setText("my pinch");
    QCOMPARE(doc()->hand()->styles[1].name, std::string("my pinch"));
    QCOMPARE(list->item(1)->text(), QString("%1  my pinch").arg(maxId + 1));
    // Duplicate it: the copy follows under the next id.
    find<QPushButton>("duplicateStyle")->click();
    QCOMPARE(static_cast<int>(doc()->hand()->styles.size()), n + 2);
    QCOMPARE(doc()->hand()->styles[2].id, maxId + 2);
    QCOMPARE(doc()->hand()->styles[2].name, std::string("my pinch (copy)"));
    QCOMPARE(doc()->hand()->styles[2].grc, doc()->hand()->styles[1].grc);
    // Type, fingers and approach face of the copy.
    find<QComboBox>("styleType")->activated(1);
    QCOMPARE(doc()->hand()->styles[2].type, GraspType::Enveloping);
    auto* fingers = find<QListWidget>("styleFingers");
    QCOMPARE(fingers->item(3)->text(), QString("third"));
    fingers->item(3)->setCheckState(Qt::Unchecked);
    QVERIFY(doc()->hand()->styles[2].finger("third") == nullptr);
    QCOMPARE(doc()->hand()->styles[2].fingers.size(), std::size_t(3));
    find<QComboBox>("grcApproach")->activated(1); // -x
    QCOMPARE(doc()->hand()->styles[2].grc.approach, Eigen::Vector3d(-1, 0, 0));
    // Delete the copy, then undo everything back to the loaded styles.
    find<QPushButton>("deleteStyle")->click();
    QCOMPARE(static_cast<int>(doc()->hand()->styles.size()), n + 1);
    QVERIFY(doc()->isModified());
    while (doc()->undoStack()->canUndo())
      doc()->undoStack()->undo();
    QCOMPARE(static_cast<int>(doc()->hand()->styles.size()), n);
    QCOMPARE(list->count(), n);
    QVERIFY(!doc()->isModified());
  }

  // --- 3. GRC box widget ------------------------------------------------------------------------

  void grcWidgetFollowsFieldsAndEditsThePalmFrameGrc()
  {
    const int i = styleIndex(228);
    doc()->setSelectedStyle(i);
    GrcBoxWidget& box = w->sceneView()->grcWidget();
    QVERIFY(box.enabled());
    const GraspRectangularConvex old = doc()->hand()->styles[i].grc;
    const int palmLink = doc()->hand()->palmLinkIndex;
    Eigen::Isometry3d palm = linkPose(robot(), doc()->posture(), palmLink);
    // Document -> widget: the box sits on the palm.
    QVERIFY(maxAbs((box.pose().matrix() - (palm * old.pose()).matrix())) < 1e-9);
    QVERIFY(maxAbs(box.edges() - old.edges) < 1e-9);
    // Moving the arm moves the box with the palm.
    const int elbow = robot().joint(robot().jointIndex("r_elbow_pitch")).variable;
    doc()->moveJoint(elbow, -0.5);
    palm = linkPose(robot(), doc()->posture(), palmLink);
    QVERIFY(maxAbs((box.pose().matrix() - (palm * old.pose()).matrix())) < 1e-9);
    // Widget -> document: 10 mm along the palm's x axis and 20 mm longer along the GRC's z.
    const int before = doc()->undoStack()->count();
    Eigen::Isometry3d moved = box.pose();
    moved.translation() += palm.linear().col(0) * 0.01;
    box.interact(moved, old.edges + Eigen::Vector3d(0, 0, 0.02));
    const GraspRectangularConvex& now = doc()->hand()->styles[i].grc;
    QVERIFY(maxAbs(now.position - (old.position + Eigen::Vector3d(0.01, 0, 0))) < 1e-9);
    QCOMPARE(now.rpy, old.rpy); // not rotated: kept exactly
    QVERIFY(std::abs(now.edges.z() - (old.edges.z() + 0.02)) < 1e-9);
    QCOMPARE(now.edges.x(), old.edges.x());
    // The fields show it, in mm.
    QVERIFY(std::abs(find<QDoubleSpinBox>("grcPosX")->value() - (old.position.x() + 0.01) * 1000) <
      0.006);
    QVERIFY(
      std::abs(find<QDoubleSpinBox>("grcEdgeZ")->value() - (old.edges.z() + 0.02) * 1000) < 0.006);
    // A second drag step of the same drag merges; undo brings the GRC and the widget back.
    moved.translation() += palm.linear().col(1) * 0.005;
    box.interact(moved, old.edges + Eigen::Vector3d(0, 0, 0.02));
    QCOMPARE(doc()->undoStack()->count(), before + 1);
    doc()->undoStack()->undo();
    QCOMPARE(doc()->hand()->styles[i].grc, old);
    QVERIFY(maxAbs((box.pose().matrix() - (palm * old.pose()).matrix())) < 1e-9);
    // A rotation of the widget about the palm's z axis by 90 degrees changes R_r accordingly.
    Eigen::Isometry3d turned =
      palm * Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()) * old.pose();
    box.interact(turned, old.edges);
    const Eigen::Matrix3d expected =
      Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()).toRotationMatrix() * old.rotation();
    QVERIFY(maxAbs(doc()->hand()->styles[i].grc.rotation() - expected) < 1e-9);
    // A close look at the palm for the screenshot.
    const Eigen::Vector3d at = palm.translation();
    w->sceneView()->scene().setCamera(
      at + Eigen::Vector3d(0.9, -0.7, 0.6), at, Eigen::Vector3d::UnitZ(), 30.0);
    w->sceneView()->render();
    QVERIFY(w->exportView(shot("grc_widget.png")));
    w->sceneView()->setCamera(CameraPreset::Iso);
  }

  // --- 4. save, save as, guards -----------------------------------------------------------------

  void saveAsWritesWhatCoreLoadsBack()
  {
    const int i = styleIndex(229);
    doc()->setSelectedStyle(i);
    find<QDoubleSpinBox>("grcEdgeY")->setValue(77.0);
    QVERIFY(w->isWindowModified());
    const QString file = tmp.filePath("edited.hand.yaml");
    QVERIFY(w->saveHandAs(file));
    QVERIFY(!w->isWindowModified());
    QVERIFY(!doc()->isModified());
    QCOMPARE(doc()->handFile(), file);
    QVERIFY(w->windowTitle().contains("edited.hand.yaml"));
    // Core's loader reads back an equal description, with the edited edge.
    const HandDescription loaded = loadHandFile(file.toStdString(), robot());
    QVERIFY(loaded == *doc()->hand());
    QCOMPARE(loaded.style(229)->grc.edges.y(), 0.077);
    // The robot path in the new file still names the same URDF.
    QCOMPARE(
      QFileInfo(QString::fromStdString(handFileRobotPath(file.toStdString()))).canonicalFilePath(),
      QFileInfo(QString::fromStdString(doc()->workspace().robotFile)).canonicalFilePath());
    // Undo after a save: modified again (the file has the edge, the document not).
    doc()->undoStack()->undo();
    QVERIFY(doc()->isModified());
    doc()->undoStack()->redo();
    QVERIFY(!doc()->isModified());
    // Save (not As) now writes to the new file.
    find<QDoubleSpinBox>("styleMass")->setValue(0.9);
    QVERIFY(w->saveHand());
    QCOMPARE(loadHandFile(file.toStdString(), robot()).style(229)->m_max, 0.9);
  }

  void failedSaveShowsErrorAndKeepsEdits()
  {
    const int i = styleIndex(213);
    doc()->setSelectedStyle(i);
    find<QDoubleSpinBox>("styleMass")->setValue(0.42);
    auto d = answerNextDialog(QMessageBox::Ok, 5000);
    QVERIFY(!w->saveHandAs(tmp.filePath("no/such/folder/hand.yaml")));
    QVERIFY(d->shown);
    QVERIFY2(d->text.contains("cannot write"), qPrintable(d->text));
    QVERIFY(doc()->isModified());
    QVERIFY(w->isWindowModified());
    QCOMPARE(doc()->hand()->styles[i].m_max, 0.42);
    QVERIFY(!QFileInfo::exists(tmp.filePath("no/such/folder/hand.yaml")));
  }

  void openAndCloseAskWhenModified()
  {
    doc()->setSelectedStyle(0);
    find<QDoubleSpinBox>("styleMass")->setValue(0.11);
    // Open with unsaved edits, Cancel: nothing is loaded, the edit stays.
    auto d = answerNextDialog(QMessageBox::Cancel, 5000);
    QVERIFY(!w->openScene());
    QVERIFY(d->shown);
    QVERIFY(d->text.contains("unsaved"));
    QCOMPARE(doc()->hand()->styles[0].m_max, 0.11);
    // Close, Cancel: the window stays open.
    auto c = answerNextDialog(QMessageBox::Cancel, 5000);
    QVERIFY(!w->close());
    QVERIFY(c->shown);
    QVERIFY(w->isVisible());
    // Open, Discard: the scene is loaded again, the edit is gone.
    auto e = answerNextDialog(QMessageBox::Discard, 5000);
    QVERIFY(w->openScene());
    QVERIFY(e->shown);
    QVERIFY(doc()->hand()->styles[0].m_max != 0.11);
    QVERIFY(!doc()->isModified());
    // Unmodified: no question.
    auto f = answerNextDialog(QMessageBox::Cancel, 5000);
    QVERIFY(w->openScene());
    QTest::qWait(60);
    QVERIFY(!f->shown);
    f->stop();
  }

  void closeWithSaveWritesTheFile()
  {
    // A second window, closed for good: Save in the guard writes the hand file, then closes.
    auto* other = new MainWindow;
    QVERIFY(graspbox::test::showDefaultScene(other));
    const QString file = tmp.filePath("closing.hand.yaml");
    QVERIFY(other->saveHandAs(file));
    other->document()->setSelectedStyle(1);
    other->findChild<QDoubleSpinBox*>("styleMass")->setValue(0.33);
    auto d = answerNextDialog(QMessageBox::Save, 5000);
    QVERIFY(other->close());
    QVERIFY(d->shown);
    const int id = other->document()->hand()->styles[1].id;
    QCOMPARE(
      loadHandFile(file.toStdString(), *other->document()->workspace().robot).style(id)->m_max,
      0.33);
    delete other;
  }

  void cleanupTestCase()
  {
    // Leave without a question.
    freshScene();
    delete w;
  }
};

int main(int argc, char** argv)
{
  return graspbox::test::runGuiTest<GuiEditingTest>("test_gui_editing", argc, argv);
}

#include "test_gui_editing.moc"
