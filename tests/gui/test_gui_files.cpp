// Files and the window: a loaded file changed on disk is noticed (reloaded when nothing is unsaved,
// asked first otherwise, the window's own saves ignored), and files dropped on the window open as
// their kind. Needs an X display (Xvfb in CI).
#include "GuiTestSupport.h"
#include "io/HandFile.h"
#include "util/Paths.h"
#include "widgets/Document.h"
#include "widgets/FileKind.h"
#include "widgets/MainWindow.h"
#include "widgets/SceneView.h"

#include <QAbstractButton>
#include <QApplication>
#include <QDoubleSpinBox>
#include <QFile>
#include <QMessageBox>
#include <QMimeData>
#include <QPointer>
#include <QSignalSpy>
#include <QSurfaceFormat>
#include <QTemporaryDir>
#include <QTimer>
#include <QUndoStack>
#include <QUrl>
#include <QVTKOpenGLWindow.h>
#include <QtTest>

#include <memory>

using namespace graspbox;
using namespace graspbox::ui;
using graspbox::test::answerNextDialog;

namespace
{

/// Rewrites a hand file the way another program would: core's writer with style `id`'s m_max set.
void writeElsewhere(const QString& file, const RobotModel& robot, int id, double mMax)
{
  HandDescription h = loadHandFile(file.toStdString(), robot);
  for (GraspStyle& s : h.styles)
    if (s.id == id)
      s.m_max = mMax;
  saveHandFile(h, file.toStdString());
}

void drop(QObject* target, const QStringList& files, bool* accepted)
{
  QMimeData mime;
  QList<QUrl> urls;
  for (const QString& f : files)
    urls.append(QUrl::fromLocalFile(f));
  mime.setUrls(urls);
  QDragEnterEvent enter(QPoint(10, 10), Qt::CopyAction, &mime, Qt::LeftButton, Qt::NoModifier);
  QApplication::sendEvent(target, &enter);
  *accepted = enter.isAccepted();
  if (!*accepted)
    return;
  QDropEvent dropEvent(QPointF(10, 10), Qt::CopyAction, &mime, Qt::LeftButton, Qt::NoModifier);
  QApplication::sendEvent(target, &dropEvent);
}

} // namespace

class GuiFilesTest : public QObject
{
  Q_OBJECT
  MainWindow* w = nullptr;
  QTemporaryDir tmp;
  QString hand; ///< a copy of the built-in hand file in tmp, loaded with the built-in robot

  Document* doc() const
  {
    return w->document();
  }
  const RobotModel& robot() const
  {
    return *doc()->workspace().robot;
  }
  double mMax(int id) const
  {
    return doc()->hand()->style(id)->m_max;
  }

private slots:
  void initTestCase()
  {
    QVERIFY(tmp.isValid());
    w = new MainWindow;
    QVERIFY(graspbox::test::showDefaultScene(w));
    hand = tmp.filePath("hand.yaml");
    QVERIFY(w->saveHandAs(hand));
    QCOMPARE(doc()->handFile(), hand);
    QVERIFY(w->watchedFiles().contains(hand));
  }

  void fileKindsByNameAndContent()
  {
    const QString res = QString::fromStdString(resourceDir());
    QCOMPARE(fileKind(res + "/scenes/default.scene.yaml"), FileKind::Scene);
    QCOMPARE(fileKind(res + "/robots/graspbox_arm_hand/arm_hand.urdf"), FileKind::Robot);
    QCOMPARE(fileKind(res + "/robots/graspbox_arm_hand/hand.yaml"), FileKind::Hand);
    QCOMPARE(fileKind(res + "/objects/vase.object.yaml"), FileKind::Object);
    QCOMPARE(fileKind(res + "/objects/box.stl"), FileKind::Object);
    QCOMPARE(fileKind(hand), FileKind::Hand);
    QFile other(tmp.filePath("notes.yaml"));
    QVERIFY(other.open(QIODevice::WriteOnly));
    other.write("title: not a graspbox file\n");
    other.close();
    QCOMPARE(fileKind(other.fileName()), FileKind::Unknown);
    QCOMPARE(fileKind(tmp.filePath("readme.txt")), FileKind::Unknown);
  }

  void unmodifiedDocumentReloadsAChangedHandFile()
  {
    QVERIFY(!doc()->isModified());
    const double before = mMax(229);
    // A posture set before the change is kept through the reload.
    const int elbow = robot().joint(robot().jointIndex("r_elbow_pitch")).variable;
    doc()->moveJoint(elbow, -0.4);
    QSignalSpy reloaded(doc(), &Document::workspaceChanged);
    writeElsewhere(hand, robot(), 229, before + 1.0);
    QTRY_VERIFY_WITH_TIMEOUT(reloaded.count() > 0, 10000);
    QCOMPARE(mMax(229), before + 1.0);
    QCOMPARE(doc()->handFile(), hand);
    QCOMPARE(doc()->posture()[elbow], -0.4);
    // Still watched after the replacement (core's save renames a new file over the old one).
    QVERIFY(w->watchedFiles().contains(hand));
  }

  void ownSaveIsNotTakenForAChange()
  {
    doc()->setSelectedStyle(0);
    w->findChild<QDoubleSpinBox*>("styleMass")->setValue(0.123);
    QVERIFY(doc()->isModified());
    auto d = answerNextDialog(QMessageBox::No);
    QSignalSpy reloaded(doc(), &Document::workspaceChanged);
    QVERIFY(w->saveHand());
    QTest::qWait(800); // longer than the change notifications take to arrive (250 ms burst)
    QVERIFY(!d->shown);
    QCOMPARE(reloaded.count(), 0);
    QCOMPARE(doc()->undoStack()->count(), 1); // the edit history is kept
    d->stop();
  }

  void modifiedDocumentAsksBeforeReloading()
  {
    doc()->setSelectedStyle(0);
    w->findChild<QDoubleSpinBox*>("styleMass")->setValue(0.2);
    QVERIFY(doc()->isModified());
    // No: the edit stays.
    auto no = answerNextDialog(QMessageBox::No);
    writeElsewhere(hand, robot(), 228, 7.0);
    QTRY_VERIFY_WITH_TIMEOUT(no->shown, 10000);
    QVERIFY(no->text.contains("hand.yaml changed on disk"));
    QCOMPARE(doc()->hand()->styles[0].m_max, 0.2);
    QVERIFY(mMax(228) != 7.0);
    // Another change, Yes: the file's styles replace the edits.
    auto yes = answerNextDialog(QMessageBox::Yes);
    writeElsewhere(hand, robot(), 228, 8.0);
    QTRY_VERIFY_WITH_TIMEOUT(yes->shown, 10000);
    QTRY_COMPARE_WITH_TIMEOUT(mMax(228), 8.0, 5000);
    QVERIFY(!doc()->isModified());
  }

  void droppedFilesOpenAsTheirKind()
  {
    const QString res = QString::fromStdString(resourceDir());
    bool accepted = false;
    // An object mesh replaces the object, keeping the robot and the hand.
    drop(w, { res + "/objects/box.object.yaml" }, &accepted);
    QVERIFY(accepted);
    QCOMPARE(
      QString::fromStdString(doc()->workspace().objectFile), res + "/objects/box.object.yaml");
    QCOMPARE(doc()->handFile(), hand);
    // A hand file opens with the robot it names.
    const QString builtIn = res + "/robots/graspbox_arm_hand/hand.yaml";
    drop(w, { builtIn }, &accepted);
    QVERIFY(accepted);
    QCOMPARE(doc()->handFile(), builtIn);
    QCOMPARE(QFileInfo(QString::fromStdString(doc()->workspace().robotFile)).fileName(),
      QString("arm_hand.urdf"));
    // A scene opens the scene.
    drop(w, { res + "/scenes/default.scene.yaml" }, &accepted);
    QVERIFY(accepted);
    QVERIFY(QString::fromStdString(doc()->workspace().sceneFile).endsWith("default.scene.yaml"));
    // Files Graspbox does not open are refused when they are dragged in.
    drop(w, { tmp.filePath("readme.txt") }, &accepted);
    QVERIFY(!accepted);
  }

  void filesDroppedOnTheViewOpenToo()
  {
    // The 3-D view is a native window of its own: what is dropped on it reaches the main window.
    const QString res = QString::fromStdString(resourceDir());
    QWindow* view = w->sceneView()->vtkWindow();
    bool accepted = false;
    drop(view, { res + "/objects/cylinder.object.yaml" }, &accepted);
    QVERIFY(accepted);
    QCOMPARE(
      QString::fromStdString(doc()->workspace().objectFile), res + "/objects/cylinder.object.yaml");
    drop(view, { tmp.filePath("readme.txt") }, &accepted);
    QVERIFY(!accepted);
  }

  void cleanupTestCase()
  {
    doc()->load({});
    delete w;
  }
};

int main(int argc, char** argv)
{
  return graspbox::test::runGuiTest<GuiFilesTest>("test_gui_files", argc, argv);
}

#include "test_gui_files.moc"
