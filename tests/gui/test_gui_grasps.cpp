// File > Open Grasps: a batch file written here by core's batch runner (and a plan JSON) opens in
// the grasp-set panel as a table of its rows; filtering and sorting work; selecting a row loads its
// object and shows its grasp without planning: the posture is the line's joints, read here with
// Qt's own JSON parser. Rows without a grasp say why; a file that is not a grasp set is refused
// with a dialog and the current set kept. Needs an X display (Xvfb in CI).
#include "GuiTestSupport.h"
#include "batch/BatchRunner.h"
#include "util/Paths.h"
#include "widgets/Document.h"
#include "widgets/GraspSetPanel.h"
#include "widgets/MainWindow.h"

#include <QCheckBox>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QLabel>
#include <QLineEdit>
#include <QMimeData>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QUrl>
#include <QtTest>

using namespace graspbox;
using namespace graspbox::ui;

class GuiGraspsTest : public QObject
{
  Q_OBJECT
  MainWindow* w = nullptr;
  QTemporaryDir tmp;
  QString batchFile, phone, vase;
  QList<QJsonObject> lines; ///< the batch file's lines, parsed by Qt

  GraspSetPanel* panel() const
  {
    return w->graspSetPanel();
  }
  QTableWidget* table() const
  {
    return panel()->findChild<QTableWidget*>("graspSetTable");
  }
  /// The table row (as shown) of set row `setRow`.
  int tableRowOf(int setRow) const
  {
    for (int i = 0; i < table()->rowCount(); ++i)
      if (table()->item(i, 0)->data(Qt::UserRole).toInt() == setRow)
        return i;
    return -1;
  }

private slots:
  void initTestCase()
  {
    w = new MainWindow;
    w->resize(1280, 900);
    QVERIFY(graspbox::test::showDefaultScene(w));
    const QString res = QString::fromStdString(resourceDir());
    vase = res + "/objects/vase.object.yaml";
    phone = res + "/objects/cellular_phone.object.yaml";
    batchFile = tmp.filePath("set.jsonl");
    BatchRequest r;
    r.objects = { vase.toStdString(), phone.toStdString(), tmp.filePath("missing.stl").toStdString() };
    r.seeds = { 1, 2 };
    r.plan.search.maxSamples = 40;
    r.plan.search.timeBudgetMs = 900000;
    BatchFile out(batchFile.toStdString());
    runBatch(r, out);
    QFile f(batchFile);
    QVERIFY(f.open(QIODevice::ReadOnly));
    for (const QByteArray& l : f.readAll().split('\n'))
      if (!l.isEmpty())
        lines.append(QJsonDocument::fromJson(l).object());
    QCOMPARE(lines.size(), 6);
  }

  void aBatchFileOpensAsATableOfItsRows()
  {
    QVERIFY(w->openGrasps(batchFile));
    int expected = 0, found = 0;
    for (const QJsonObject& l : lines)
    {
      const int grasps = l.contains("error") ? 0 : l["plan"].toObject()["grasps"].toArray().size();
      expected += std::max(1, grasps);
      found += grasps;
    }
    QCOMPARE(static_cast<int>(panel()->rows().size()), expected);
    QCOMPARE(table()->rowCount(), expected);
    QVERIFY(found >= 3); // the vase and the phone are grasped on most seeds
    QCOMPARE(panel()->visibleRows(), expected);
    panel()->findChild<QLineEdit*>("graspSetFilter")->setText("phone");
    int phoneRows = 0;
    for (const GraspSetRow& r : panel()->rows())
      phoneRows += QString::fromStdString(r.object).contains("phone");
    QCOMPARE(panel()->visibleRows(), phoneRows);
    panel()->findChild<QLineEdit*>("graspSetFilter")->clear();
    panel()->findChild<QCheckBox*>("graspSetFoundOnly")->setChecked(true);
    QCOMPARE(panel()->visibleRows(), found);
    panel()->findChild<QCheckBox*>("graspSetFoundOnly")->setChecked(false);
    // Sorting by epsilon, descending: the best grasp first.
    table()->sortByColumn(3, Qt::DescendingOrder);
    double best = -1;
    for (const GraspSetRow& r : panel()->rows())
      best = std::max(best, r.found ? r.epsilon : -1.0);
    const int top = table()->item(0, 0)->data(Qt::UserRole).toInt();
    QCOMPARE(panel()->rows()[top].epsilon, best);
  }

  void selectingARowShowsItsGraspOnItsObject()
  {
    int setRow = -1;
    for (int i = 0; i < static_cast<int>(panel()->rows().size()); ++i)
      if (panel()->rows()[i].found && QString::fromStdString(panel()->rows()[i].object) == phone)
        setRow = i;
    QVERIFY(setRow >= 0);
    const GraspSetRow& row = panel()->rows()[setRow];
    QSignalSpy shown(panel(), &GraspSetPanel::rowShown);
    table()->selectRow(tableRowOf(setRow));
    QCOMPARE(shown.count(), 1);
    QCOMPARE(QString::fromStdString(w->document()->workspace().objectFile), phone);
    // The posture is the line's joints, as Qt reads the file.
    QJsonObject grasp;
    for (const QJsonObject& l : lines)
      if (l["object"].toString() == phone && l["seed"].toInt() == static_cast<int>(row.seed))
        grasp = l["plan"].toObject()["grasps"].toArray()[row.rank].toObject();
    QVERIFY(!grasp.isEmpty());
    const RobotModel& robot = *w->document()->workspace().robot;
    const QJsonObject joints = grasp["joints"].toObject();
    QVERIFY(joints.size() >= 20);
    for (auto it = joints.begin(); it != joints.end(); ++it)
    {
      const int v = robot.joint(robot.jointIndex(it.key().toStdString())).variable;
      QVERIFY(std::abs(w->document()->posture()[v] - it.value().toDouble()) < 1e-12);
    }
    const HandDescription* hand = w->document()->hand();
    QCOMPARE(hand->styles[w->document()->selectedStyle()].id, grasp["style"].toInt());
    QVERIFY(w->screenshot().save(graspbox::test::screenshotPath("grasp_set.png")));
  }

  void aRowWithoutAGraspSaysWhy()
  {
    int setRow = -1;
    for (int i = 0; i < static_cast<int>(panel()->rows().size()); ++i)
      if (!panel()->rows()[i].found)
        setRow = i;
    QVERIFY(setRow >= 0);
    QVERIFY(!panel()->showRow(setRow));
    const QString status = panel()->findChild<QLabel*>("graspSetStatus")->text();
    QVERIFY2(status.contains("no such file") || status.contains("budget"), qPrintable(status));
  }

  void aPlanFileAndADroppedFileOpenToo()
  {
    QFile f(batchFile);
    QVERIFY(f.open(QIODevice::ReadOnly));
    const QJsonObject plan = QJsonDocument::fromJson(f.readLine()).object()["plan"].toObject();
    const QString planFile = tmp.filePath("plan.json");
    QFile p(planFile);
    QVERIFY(p.open(QIODevice::WriteOnly));
    p.write(QJsonDocument(plan).toJson());
    p.close();
    QVERIFY(w->openFile(planFile));
    QCOMPARE(static_cast<int>(panel()->rows().size()), std::max(1, static_cast<int>(plan["grasps"].toArray().size())));
    QVERIFY(panel()->rows()[0].object.empty());
    QMimeData mime;
    mime.setUrls({ QUrl::fromLocalFile(batchFile) });
    QDragEnterEvent enter(QPoint(10, 10), Qt::CopyAction, &mime, Qt::LeftButton, Qt::NoModifier);
    QApplication::sendEvent(w, &enter);
    QVERIFY(enter.isAccepted());
    QDropEvent drop(QPointF(10, 10), Qt::CopyAction, &mime, Qt::LeftButton, Qt::NoModifier);
    QApplication::sendEvent(w, &drop);
    QCOMPARE(panel()->file(), batchFile);
  }

  void aFileThatIsNoGraspSetIsRefusedAndTheSetKept()
  {
    const std::size_t before = panel()->rows().size();
    const QString bad = tmp.filePath("notes.jsonl");
    QFile f(bad);
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write("hello\n");
    f.close();
    auto dialog = graspbox::test::answerNextDialog(QMessageBox::Ok);
    QVERIFY(!w->openGrasps(bad));
    QVERIFY(dialog->shown);
    QVERIFY2(dialog->text.contains("notes.jsonl") && dialog->text.contains("line 1"),
      qPrintable(dialog->text));
    QCOMPARE(panel()->rows().size(), before);
    QCOMPARE(panel()->file(), batchFile);
  }

  void cleanupTestCase()
  {
    delete w;
  }
};

int main(int argc, char** argv)
{
  return graspbox::test::runGuiTest<GuiGraspsTest>("test_gui_grasps", argc, argv);
}

#include "test_gui_grasps.moc"
