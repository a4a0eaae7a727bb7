#include "widgets/MainWindow.h"

#include <QAction>
#include <QApplication>
#include <QCloseEvent>
#include <QDockWidget>
#include <QFileDialog>
#include <QFileInfo>
#include <QKeySequence>
#include <QMenuBar>
#include <QMessageBox>
#include <QMetaObject>
#include <QPlainTextEdit>
#include <QSettings>
#include <QStatusBar>

#include "scene/GraspScene.h"
#include "util/Error.h"
#include "util/Log.h"
#include "util/Version.h"
#include "widgets/Document.h"
#include "widgets/PlannerPanel.h"
#include "widgets/PosturePanel.h"
#include "widgets/SceneView.h"

namespace graspbox::ui {

MainWindow::MainWindow(QWidget* parent) : QMainWindow(parent)
{
  setWindowTitle("Graspbox");
  doc_ = new Document(this);
  view_ = new SceneView(doc_, this);
  setCentralWidget(view_);

  posture_ = new PosturePanel(doc_, this);
  auto* postureDock = new QDockWidget("Posture", this);
  postureDock->setObjectName("postureDock");
  postureDock->setWidget(posture_);
  addDockWidget(Qt::RightDockWidgetArea, postureDock);

  planner_ = new PlannerPanel(doc_, view_, this);
  auto* plannerDock = new QDockWidget("Planner", this);
  plannerDock->setObjectName("plannerDock");
  plannerDock->setWidget(planner_);
  addDockWidget(Qt::LeftDockWidgetArea, plannerDock);

  log_ = new QPlainTextEdit(this);
  log_->setReadOnly(true);
  log_->setMaximumBlockCount(5000);
  auto* logDock = new QDockWidget("Log", this);
  logDock->setObjectName("logDock");
  logDock->setWidget(log_);
  addDockWidget(Qt::BottomDockWidgetArea, logDock);

  // Core's log facade feeds the log panel, from any thread.
  log::setSink([this](log::Level level, const std::string& message) {
    QMetaObject::invokeMethod(this, "appendLog", Qt::QueuedConnection, Q_ARG(int, static_cast<int>(level)),
      Q_ARG(QString, QString::fromStdString(message)));
  });
  log::setLevel(log::Level::Info);

  buildMenus();
  QSettings settings;
  restoreGeometry(settings.value("window/geometry").toByteArray());
  restoreState(settings.value("window/state").toByteArray());
  if (!settings.contains("window/geometry"))
  {
    resize(1280, 860);
    resizeDocks({postureDock, plannerDock}, {380, 360}, Qt::Horizontal);
    resizeDocks({logDock}, {140}, Qt::Vertical);
  }
  statusBar()->showMessage("Ready");
}

MainWindow::~MainWindow()
{
  log::setSink(nullptr);
  QSettings settings;
  settings.setValue("window/geometry", saveGeometry());
  settings.setValue("window/state", saveState());
}

void MainWindow::appendLog(int level, const QString& message)
{
  log_->appendPlainText(QString("[%1] %2").arg(log::levelName(static_cast<log::Level>(level)), message));
}

void MainWindow::buildMenus()
{
  QMenu* file = menuBar()->addMenu("&File");
  QAction* openScene = file->addAction("Open &Scene...", this, [this] {
    const QString f = QFileDialog::getOpenFileName(this, "Open scene", QSettings().value("lastFolder").toString(),
      "Scene files (*.scene.yaml);;All files (*)");
    if (!f.isEmpty())
      this->openScene(f);
  });
  openScene->setShortcut(QKeySequence::Open);
  file->addAction("Open &Robot (URDF)...", this, [this] {
    const QString f = QFileDialog::getOpenFileName(this, "Open robot", QSettings().value("lastFolder").toString(),
      "URDF (*.urdf);;All files (*)");
    if (f.isEmpty())
      return;
    const QString hand = QFileDialog::getOpenFileName(this, "Hand description (optional)",
      QFileInfo(f).absolutePath(), "Hand files (*.yaml);;All files (*)");
    openRobot(f, hand);
  });
  file->addAction("Open &Object...", this, [this] {
    const QString f = QFileDialog::getOpenFileName(this, "Open object", QSettings().value("lastFolder").toString(),
      "Objects (*.object.yaml *.stl *.obj *.ply *.off *.dae *.gltf *.glb *.urdf);;All files (*)");
    if (!f.isEmpty())
      openObject(f);
  });
  recentMenu_ = file->addMenu("Recent Files");
  updateRecentMenu();
  file->addSeparator();
  file->addAction("&Export View as PNG...", this, [this] {
    const QString f = QFileDialog::getSaveFileName(this, "Export view", "graspbox.png", "PNG (*.png)");
    if (!f.isEmpty())
      exportView(f);
  });
  file->addSeparator();
  QAction* quit = file->addAction("&Quit", qApp, &QApplication::closeAllWindows);
  quit->setShortcut(QKeySequence::Quit);

  QMenu* view = menuBar()->addMenu("&View");
  const std::pair<const char*, CameraPreset> presets[] = {{"&Front", CameraPreset::Front},
    {"&Top", CameraPreset::Top}, {"&Side", CameraPreset::Side}, {"&Iso", CameraPreset::Iso},
    {"Fit &All", CameraPreset::FitAll}};
  int key = 1;
  for (const auto& [name, preset] : presets)
  {
    QAction* a = view->addAction(name, this, [this, p = preset] { view_->setCamera(p); });
    a->setShortcut(QKeySequence(Qt::CTRL | (Qt::Key_0 + key++)));
  }
  view->addSeparator();
  QMenu* layers = view->addMenu("&Layers");
  for (int i = 0; i < static_cast<int>(Layer::Count); ++i)
  {
    const Layer layer = static_cast<Layer>(i);
    QAction* a = layers->addAction(layerName(layer));
    a->setCheckable(true);
    a->setChecked(view_->scene().layerVisible(layer));
    connect(a, &QAction::toggled, this, [this, layer](bool on) { view_->setLayerVisible(layer, on); });
  }

  QMenu* help = menuBar()->addMenu("&Help");
  help->addAction("&About Graspbox", this, [this] {
    QMessageBox::about(this, "About Graspbox",
      QString("<b>Graspbox %1</b><p>Fast grasp planning for hand/arm systems based on convex models "
              "(Harada, Kaneko &amp; Kanehiro, ICRA 2008).</p>")
        .arg(kVersion));
  });
}

void MainWindow::showError(const QString& title, const QString& message)
{
  appendLog(static_cast<int>(log::Level::Error), message);
  statusBar()->showMessage(message, 10000);
  QMessageBox::critical(this, title, message);
}

bool MainWindow::openScene(const QString& file)
{
  WorkspaceRequest request;
  request.sceneFile = file.toStdString();
  try
  {
    doc_->load(request);
  }
  catch (const std::exception& e)
  {
    showError("Cannot open scene", e.what());
    return false;
  }
  if (!file.isEmpty())
    rememberFile(file);
  statusBar()->showMessage("Loaded " + QString::fromStdString(doc_->workspace().sceneFile), 5000);
  return true;
}

bool MainWindow::openRobot(const QString& urdf, const QString& handFile)
{
  WorkspaceRequest request;
  request.robotFile = urdf.toStdString();
  request.handFile = handFile.toStdString();
  try
  {
    doc_->load(request);
  }
  catch (const std::exception& e)
  {
    showError("Cannot open robot", e.what());
    return false;
  }
  rememberFile(urdf);
  return true;
}

bool MainWindow::openObject(const QString& file)
{
  try
  {
    doc_->loadObject(file);
  }
  catch (const std::exception& e)
  {
    showError("Cannot open object", e.what());
    return false;
  }
  rememberFile(file);
  return true;
}

bool MainWindow::exportView(const QString& file)
{
  QString error;
  if (!view_->grab(file, &error))
  {
    showError("Cannot export view", error);
    return false;
  }
  statusBar()->showMessage("Saved " + file, 5000);
  return true;
}

void MainWindow::rememberFile(const QString& file)
{
  QSettings settings;
  QStringList recent = settings.value("recentFiles").toStringList();
  const QString abs = QFileInfo(file).absoluteFilePath();
  recent.removeAll(abs);
  recent.prepend(abs);
  while (recent.size() > 10)
    recent.removeLast();
  settings.setValue("recentFiles", recent);
  settings.setValue("lastFolder", QFileInfo(abs).absolutePath());
  updateRecentMenu();
}

void MainWindow::updateRecentMenu()
{
  recentMenu_->clear();
  for (const QString& f : QSettings().value("recentFiles").toStringList())
    recentMenu_->addAction(f, this, [this, f] {
      if (f.endsWith(".scene.yaml"))
        openScene(f);
      else if (f.endsWith(".urdf") && !f.contains("object"))
        openRobot(f);
      else
        openObject(f);
    });
  recentMenu_->setEnabled(!recentMenu_->isEmpty());
}

}  // namespace graspbox::ui
