#include "widgets/MainWindow.h"

#include "io/HandFile.h"
#include "scene/GraspScene.h"
#include "util/Error.h"
#include "util/Log.h"
#include "util/Version.h"
#include "widgets/Document.h"
#include "widgets/FileKind.h"
#include "widgets/GraspSetPanel.h"
#include "widgets/NewHandWizard.h"
#include "widgets/ObjectPanel.h"
#include "widgets/ObjectUnitsDialog.h"
#include "widgets/PathPlayer.h"
#include "widgets/PickInfo.h"
#include "widgets/PlannerPanel.h"
#include "widgets/PosturePanel.h"
#include "widgets/ReachabilityOverlay.h"
#include "widgets/SceneView.h"
#include "widgets/StylePanel.h"
#include "widgets/StyleTools.h"

#include <QAction>
#include <QApplication>
#include <QCloseEvent>
#include <QCryptographicHash>
#include <QDockWidget>
#include <QDragEnterEvent>
#include <QDropEvent>
#include <QFile>
#include <QFileDialog>
#include <QFileInfo>
#include <QFileSystemWatcher>
#include <QKeySequence>
#include <QLabel>
#include <QMenuBar>
#include <QMessageBox>
#include <QMetaObject>
#include <QMimeData>
#include <QPainter>
#include <QPixmap>
#include <QPlainTextEdit>
#include <QRegularExpression>
#include <QSettings>
#include <QStatusBar>
#include <QThread>
#include <QTimer>
#include <QUndoStack>
#include <QUndoView>
#include <QUrl>
#include <QVBoxLayout>

namespace graspbox::ui
{

MainWindow::MainWindow(QWidget* parent)
  : QMainWindow(parent)
{
  setWindowTitle("Graspbox");
  doc_ = new Document(this);
  view_ = new SceneView(doc_, this);
  setCentralWidget(view_);

  buildPanels();

  auto* info = new QLabel("Click a link, the object, an OCP or a GRC in the view.", this);
  info->setObjectName("pickInfo");
  info->setWordWrap(true);
  info->setAlignment(Qt::AlignTop | Qt::AlignLeft);
  info->setTextInteractionFlags(Qt::TextSelectableByMouse);
  info->setMargin(4);
  auto* infoDock = new QDockWidget("Selection", this);
  infoDock->setObjectName("infoDock");
  infoDock->setWidget(info);
  addDockWidget(Qt::BottomDockWidgetArea, infoDock);
  connect(view_, &SceneView::picked, this,
    [this, info](const PickResult& pick)
    {
      if (pick.kind == PickResult::Kind::None)
      {
        info->setText("Nothing under the mouse.");
        statusBar()->clearMessage();
        return;
      }
      info->setText(pickDetails(pick, doc_->workspace(), doc_->posture()));
      statusBar()->showMessage(pickSummary(pick), 10000);
    });

  log_ = new QPlainTextEdit(this);
  log_->setReadOnly(true);
  log_->setMaximumBlockCount(5000);
  auto* logDock = new QDockWidget("Log", this);
  logDock->setObjectName("logDock");
  logDock->setWidget(log_);
  addDockWidget(Qt::BottomDockWidgetArea, logDock);
  splitDockWidget(logDock, infoDock, Qt::Horizontal);

  // Core's log facade feeds the log panel, from any thread.
  log::setSink(
    [this](log::Level level, const std::string& message)
    {
      QMetaObject::invokeMethod(this, "appendLog", Qt::QueuedConnection,
        Q_ARG(int, static_cast<int>(level)), Q_ARG(QString, QString::fromStdString(message)));
    });
  log::setLevel(log::Level::Info);

  connect(view_, &SceneView::message, this,
    [this](const QString& m)
    {
      appendLog(static_cast<int>(log::Level::Warn), m);
      statusBar()->showMessage(m, 10000);
    });
  watcher_ = new QFileSystemWatcher(this);
  changeTimer_ = new QTimer(this);
  changeTimer_->setSingleShot(true);
  changeTimer_->setInterval(250); // editors write in several steps: wait for the burst to end
  connect(watcher_, &QFileSystemWatcher::fileChanged, this,
    [this](const QString& f)
    {
      changed_.insert(f);
      changeTimer_->start();
    });
  connect(changeTimer_, &QTimer::timeout, this, &MainWindow::onFilesChanged);
  connect(doc_, &Document::workspaceChanged, this, &MainWindow::watchWorkspaceFiles);
  setAcceptDrops(true);
  connect(doc_, &Document::modifiedChanged, this, &MainWindow::updateTitle);
  connect(doc_, &Document::sceneModifiedChanged, this, &MainWindow::updateTitle);
  connect(doc_, &Document::workspaceChanged, this, &MainWindow::updateTitle);

  buildMenus();
  updateTitle();
  QSettings settings;
  restoreGeometry(settings.value("window/geometry").toByteArray());
  restoreState(settings.value("window/state").toByteArray());
  if (!settings.contains("window/geometry"))
  {
    resize(1280, 860);
    resizeDocks({ findChild<QDockWidget*>("postureDock"), findChild<QDockWidget*>("plannerDock") },
      { 380, 360 }, Qt::Horizontal);
    resizeDocks({ logDock }, { 140 }, Qt::Vertical);
  }
  statusBar()->showMessage("Ready");
}

MainWindow::~MainWindow()
{
  if (opener_)
  {
    opener_->wait(); // its result goes nowhere once the window is gone
    delete opener_;
  }
  log::setSink(nullptr);
  QSettings settings;
  settings.setValue("window/geometry", saveGeometry());
  settings.setValue("window/state", saveState());
}

void MainWindow::appendLog(int level, const QString& message)
{
  log_->appendPlainText(
    QString("[%1] %2").arg(log::levelName(static_cast<log::Level>(level)), message));
}

// The docks of the editors and tools, tabified in their areas.
void MainWindow::buildPanels()
{
  posture_ = new PosturePanel(doc_, this);
  auto* postureDock = new QDockWidget("Posture", this);
  postureDock->setObjectName("postureDock");
  postureDock->setWidget(posture_);
  addDockWidget(Qt::RightDockWidgetArea, postureDock);

  styles_ = new StylePanel(doc_, this);
  connect(styles_, &StylePanel::viewHandRequested, this,
    [this] { view_->setCamera(CameraPreset::Hand); });
  reachability_ = new ReachabilityOverlay(doc_, view_, this);
  connect(
    styles_, &StylePanel::reachabilityToggled, reachability_, &ReachabilityOverlay::setEnabled);
  connect(
    reachability_, &ReachabilityOverlay::updated, styles_, &StylePanel::setReachabilitySummary);
  styleTools_ = new StyleTools(doc_, view_, this);
  auto* styleBox = new QWidget(this);
  auto* styleLayout = new QVBoxLayout(styleBox);
  styleLayout->setContentsMargins(0, 0, 0, 0);
  styleLayout->addWidget(styles_, 1);
  styleLayout->addWidget(styleTools_);
  auto* styleDock = styleDock_ = new QDockWidget("Grasp styles", this);
  styleDock->setObjectName("styleDock");
  styleDock->setWidget(styleBox);
  addDockWidget(Qt::RightDockWidgetArea, styleDock);
  tabifyDockWidget(postureDock, styleDock);
  postureDock->raise();

  objectPanel_ = new ObjectPanel(doc_, view_, this);
  auto* objectDock = new QDockWidget("Object", this);
  objectDock->setObjectName("objectDock");
  objectDock->setWidget(objectPanel_);
  addDockWidget(Qt::RightDockWidgetArea, objectDock);
  tabifyDockWidget(styleDock, objectDock);
  postureDock->raise();
  connect(objectPanel_, &ObjectPanel::message, this,
    [this](const QString& m)
    {
      appendLog(static_cast<int>(log::Level::Warn), m);
      statusBar()->showMessage(m, 10000);
    });

  auto* history = new QUndoView(doc_->undoStack(), this);
  history->setObjectName("undoHistory");
  history->setEmptyLabel("<loaded>");
  auto* historyDock = new QDockWidget("Undo history", this);
  historyDock->setObjectName("historyDock");
  historyDock->setWidget(history);
  addDockWidget(Qt::LeftDockWidgetArea, historyDock);

  planner_ = new PlannerPanel(doc_, view_, this);
  auto* plannerDock = new QDockWidget("Planner", this);
  plannerDock->setObjectName("plannerDock");
  plannerDock->setWidget(planner_);
  addDockWidget(Qt::LeftDockWidgetArea, plannerDock);
  tabifyDockWidget(historyDock, plannerDock);

  path_ = new PathPlayer(doc_, view_, planner_, this);
  auto* pathDock = new QDockWidget("Path", this);
  pathDock->setObjectName("pathDock");
  pathDock->setWidget(path_);
  addDockWidget(Qt::LeftDockWidgetArea, pathDock);
  tabifyDockWidget(plannerDock, pathDock);
  plannerDock->raise();
  connect(path_, &PathPlayer::failed, this, &MainWindow::showError);

  graspSet_ = new GraspSetPanel(doc_, view_, this);
  graspSetDock_ = new QDockWidget("Grasp set", this);
  graspSetDock_->setObjectName("graspSetDock");
  graspSetDock_->setWidget(graspSet_);
  addDockWidget(Qt::LeftDockWidgetArea, graspSetDock_);
  tabifyDockWidget(pathDock, graspSetDock_);
  plannerDock->raise();
  connect(graspSet_, &GraspSetPanel::failed, this, &MainWindow::showError);
  connect(posture_, &PosturePanel::palmTargetToggled, view_, &SceneView::setPalmTargetEnabled);
}

void MainWindow::buildMenus()
{
  buildFileMenu();
  buildEditAndViewMenus();
  QMenu* help = menuBar()->addMenu("&Help");
  help->addAction("&About Graspbox", this,
    [this]
    {
      QMessageBox::about(this, "About Graspbox",
        QString(
          "<b>Graspbox %1</b><p>Fast grasp planning for hand/arm systems based on convex models "
          "(Harada, Kaneko &amp; Kanehiro, ICRA 2008).</p>")
          .arg(kVersion));
    });
}

void MainWindow::buildFileMenu()
{
  QMenu* file = menuBar()->addMenu("&File");
  QAction* openScene = file->addAction("Open &Scene...", this,
    [this]
    {
      const QString f = QFileDialog::getOpenFileName(this, "Open scene",
        QSettings().value("lastFolder").toString(), "Scene files (*.scene.yaml);;All files (*)");
      if (!f.isEmpty())
        this->openScene(f);
    });
  openScene->setShortcut(QKeySequence::Open);
  QAction* newHand = file->addAction("&New Hand...", this, [this] { runNewHandWizard(); });
  newHand->setObjectName("newHandAction");
  newHand->setShortcut(QKeySequence::New);
  file->addAction("Open &Robot (URDF)...", this,
    [this]
    {
      const QString f = QFileDialog::getOpenFileName(this, "Open robot",
        QSettings().value("lastFolder").toString(), "URDF (*.urdf);;All files (*)");
      if (f.isEmpty())
        return;
      const QString hand = QFileDialog::getOpenFileName(this, "Hand description (optional)",
        QFileInfo(f).absolutePath(), "Hand files (*.yaml);;All files (*)");
      openRobot(f, hand);
    });
  file->addAction("Open &Object...", this,
    [this]
    {
      const QString f = QFileDialog::getOpenFileName(this, "Open object",
        QSettings().value("lastFolder").toString(),
        "Objects (*.object.yaml *.stl *.obj *.ply *.off *.dae *.gltf *.glb *.urdf);;All files (*)");
      if (!f.isEmpty())
        openObject(f);
    });
  file->addAction("Open &Grasps...", this,
    [this]
    {
      const QString f = QFileDialog::getOpenFileName(this, "Open grasps",
        QSettings().value("lastFolder").toString(), "Grasp sets (*.json *.jsonl);;All files (*)");
      if (!f.isEmpty())
        openGrasps(f);
    });
  file->addSeparator();
  QAction* save = file->addAction("&Save Hand File", this, [this] { saveHand(); });
  save->setShortcut(QKeySequence::Save);
  QAction* saveAs = file->addAction("Save Hand File &As...", this,
    [this]
    {
      const QString f = QFileDialog::getSaveFileName(this, "Save hand file",
        doc_->handFile().isEmpty() ? QSettings().value("lastFolder").toString() : doc_->handFile(),
        "Hand files (*.yaml);;All files (*)");
      if (!f.isEmpty())
        saveHandAs(f);
    });
  saveAs->setShortcut(QKeySequence::SaveAs);
  QAction* saveScene = file->addAction("Save S&cene", this, [this] { this->saveScene(); });
  saveScene->setObjectName("saveSceneAction");
  saveScene->setShortcut(QKeySequence("Ctrl+Alt+S"));
  file->addAction("Save Scene As...", this,
    [this]
    {
      const QString f = askSceneFile();
      if (!f.isEmpty())
        saveSceneAs(f);
    });
  file->addSeparator();
  recentMenu_ = file->addMenu("Recent Files");
  updateRecentMenu();
  file->addSeparator();
  file->addAction("&Export View as PNG...", this,
    [this]
    {
      const QString f =
        QFileDialog::getSaveFileName(this, "Export view", "graspbox.png", "PNG (*.png)");
      if (!f.isEmpty())
        exportView(f);
    });
  file->addSeparator();
  QAction* quit = file->addAction("&Quit", qApp, &QApplication::closeAllWindows);
  quit->setShortcut(QKeySequence::Quit);
}

void MainWindow::buildEditAndViewMenus()
{
  QMenu* edit = menuBar()->addMenu("&Edit");
  QAction* undo = doc_->undoStack()->createUndoAction(this, "&Undo");
  undo->setShortcut(QKeySequence::Undo);
  undo->setObjectName("undoAction");
  QAction* redo = doc_->undoStack()->createRedoAction(this, "&Redo");
  redo->setShortcut(QKeySequence::Redo);
  redo->setObjectName("redoAction");
  edit->addAction(undo);
  edit->addAction(redo);

  QMenu* view = menuBar()->addMenu("&View");
  const std::pair<const char*, CameraPreset> presets[] = { { "&Front", CameraPreset::Front },
    { "&Top", CameraPreset::Top }, { "&Side", CameraPreset::Side }, { "&Iso", CameraPreset::Iso },
    { "Fit &All", CameraPreset::FitAll }, { "&Hand", CameraPreset::Hand } };
  int key = 1;
  for (const auto& [name, preset] : presets)
  {
    QAction* a = view->addAction(name, this, [this, p = preset] { view_->setCamera(p); });
    a->setShortcut(QKeySequence(Qt::CTRL | (Qt::Key_0 + key++)));
  }
  view->addSeparator();
  QAction* smooth = view->addAction("&Antialiasing (multisampling)");
  smooth->setObjectName("antialiasAction");
  smooth->setCheckable(true);
  smooth->setToolTip(
    "Smooth edges; off draws about twice as fast with software OpenGL (docs/PERFORMANCE.md)");
  smooth->setChecked(QSettings().value("view/antialiasing", true).toBool());
  view_->setMultiSamples(smooth->isChecked() ? 8 : 0);
  connect(smooth, &QAction::toggled, this,
    [this](bool on)
    {
      QSettings().setValue("view/antialiasing", on);
      view_->setMultiSamples(on ? 8 : 0);
    });
  QAction* smoothMoving = view->addAction("Antialiasing while &moving");
  smoothMoving->setObjectName("antialiasMovingAction");
  smoothMoving->setCheckable(true);
  smoothMoving->setToolTip("Keep antialiasing in the frames of an orbit, a drag or a player; "
                           "off (the default) they draw about twice as fast with software OpenGL "
                           "and the still frame after them is smooth");
  smoothMoving->setChecked(QSettings().value("view/antialiasingWhileMoving", false).toBool());
  view_->setSmoothWhileMoving(smoothMoving->isChecked());
  connect(smoothMoving, &QAction::toggled, this,
    [this](bool on)
    {
      QSettings().setValue("view/antialiasingWhileMoving", on);
      view_->setSmoothWhileMoving(on);
    });
  QMenu* layers = view->addMenu("&Layers");
  for (int i = 0; i < static_cast<int>(Layer::Count); ++i)
  {
    const Layer layer = static_cast<Layer>(i);
    QAction* a = layers->addAction(layerName(layer));
    a->setCheckable(true);
    a->setChecked(view_->scene().layerVisible(layer));
    connect(
      a, &QAction::toggled, this, [this, layer](bool on) { view_->setLayerVisible(layer, on); });
  }
}

void MainWindow::showError(const QString& title, const QString& message)
{
  appendLog(static_cast<int>(log::Level::Error), message);
  statusBar()->showMessage(message, 10000);
  QMessageBox::critical(this, title, message);
}

bool MainWindow::openScene(const QString& file)
{
  if (!maybeSave())
    return false;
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
  if (!maybeSave())
    return false;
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
  if (!meshNeedsUnits(file))
    return loadObjectFile(file, std::nullopt, std::nullopt);
  ObjectUnitsDialog dialog(file, this);
  if (dialog.exec() != QDialog::Accepted)
  {
    statusBar()->showMessage("Object not opened: " + file, 5000);
    return false;
  }
  return loadObjectFile(file, dialog.mass(), dialog.unitScale());
}

bool MainWindow::loadObjectFile(
  const QString& file, std::optional<double> mass, std::optional<double> unitScale)
{
  try
  {
    doc_->loadObject(file, mass, unitScale);
  }
  catch (const std::exception& e)
  {
    showError("Cannot open object", e.what());
    return false;
  }
  rememberFile(file);
  return true;
}

QPixmap MainWindow::screenshot()
{
  QPixmap shot = grab();
  const QImage frame = view_->frameImage();
  QWidget* area = view_->viewWidget();
  if (!frame.isNull() && area->isVisible())
  {
    QPainter painter(&shot);
    painter.drawImage(QRect(area->mapTo(this, QPoint(0, 0)), area->size()), frame);
  }
  return shot;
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

bool MainWindow::saveHand()
{
  if (doc_->handFile().isEmpty())
  {
    const QString f = QFileDialog::getSaveFileName(this, "Save hand file",
      QSettings().value("lastFolder").toString(), "Hand files (*.yaml);;All files (*)");
    return !f.isEmpty() && saveHandAs(f);
  }
  return saveHandAs(doc_->handFile());
}

bool MainWindow::saveHandAs(const QString& file)
{
  if (!doc_->hand())
  {
    showError("Cannot save", "The robot has no hand description to save.");
    return false;
  }
  try
  {
    doc_->saveHand(file);
  }
  catch (const std::exception& e)
  {
    showError("Cannot save hand file", e.what());
    return false;
  }
  rememberFile(file);
  watchWorkspaceFiles(); // the hand file may be a new one; its new content is the window's own
  updateTitle();
  statusBar()->showMessage("Saved " + file, 5000);
  return true;
}

bool MainWindow::runNewHandWizard(const std::function<void(NewHandWizard&)>& drive)
{
  if (!maybeSave())
    return false;
  NewHandWizard wizard(this);
  if (drive)
  {
    // Driven (tests, scripted): the wizard steps through without a modal loop of its own.
    wizard.show();
    drive(wizard);
    if (wizard.result() != QDialog::Accepted)
      return false;
  }
  else if (wizard.exec() != QDialog::Accepted)
    return false;
  return openNewHand(wizard.request(), wizard.hand(), wizard.robot());
}

bool MainWindow::openNewHand(const WorkspaceRequest& robot, const HandDescription& hand,
  std::shared_ptr<const RobotModel> loaded)
{
  if (opener_)
    return false;
  // Core builds the new workspace's models (the robot's collision model and self-collision
  // filter, the object's) from a copy of the current workspace, which stays usable meanwhile.
  auto base = std::make_shared<const Workspace>(doc_->workspace());
  statusBar()->showMessage("Opening the new hand...");
  opener_ = QThread::create(
    [this, base, robot, hand, loaded]
    {
      std::shared_ptr<Workspace> ws;
      QString error;
      try
      {
        ws = std::make_shared<Workspace>(withNewHand(*base, robot, hand, loaded));
      }
      catch (const std::exception& e)
      {
        error = e.what();
      }
      QMetaObject::invokeMethod(
        this, [this, robot, ws, error] { takeNewHand(robot, ws, error); }, Qt::QueuedConnection);
    });
  opener_->start();
  return true;
}

void MainWindow::takeNewHand(
  const WorkspaceRequest& robot, std::shared_ptr<Workspace> ws, const QString& error)
{
  opener_->wait();
  opener_->deleteLater();
  opener_ = nullptr;
  if (!ws)
  {
    statusBar()->clearMessage();
    showError("Cannot open the new hand", error);
    return;
  }
  doc_->adoptNewHandWorkspace(robot, std::move(*ws));
  styleDock_->show();
  styleDock_->raise();
  statusBar()->showMessage(
    "New hand: check the styles' m_max and postures, then File > Save Hand File As", 10000);
}

bool MainWindow::sceneSaveNeedsName() const
{
  // The built-in scenes are installed resources, not the user's files.
  const QString scene = doc_->sceneFile();
  const QString builtIn = QFileInfo(QString::fromStdString(defaultSceneFile())).absolutePath();
  return scene.isEmpty() || QFileInfo(scene).absolutePath() == builtIn ||
    !QFileInfo(scene).isWritable();
}

QString MainWindow::askSceneFile()
{
  const QString start = sceneSaveNeedsName()
    ? QSettings().value("lastFolder").toString() + "/my.scene.yaml"
    : doc_->sceneFile();
  return QFileDialog::getSaveFileName(
    this, "Save scene", start, "Scene files (*.scene.yaml);;All files (*)");
}

bool MainWindow::saveScene()
{
  if (sceneSaveNeedsName())
  {
    const QString f = askSceneFile();
    return !f.isEmpty() && saveSceneAs(f);
  }
  return saveSceneAs(doc_->sceneFile());
}

bool MainWindow::saveSceneAs(const QString& file)
{
  if (!doc_->hasWorkspace())
  {
    showError("Cannot save", "Nothing is loaded.");
    return false;
  }
  try
  {
    doc_->saveScene(file);
  }
  catch (const std::exception& e)
  {
    showError("Cannot save scene", e.what());
    return false;
  }
  rememberFile(file);
  watchWorkspaceFiles(); // the scene may be a new file; its new content is the window's own
  updateTitle();
  statusBar()->showMessage("Saved " + file, 5000);
  return true;
}

bool MainWindow::selectStyle(int id)
{
  if (!doc_->hand())
    return false;
  for (int i = 0; i < static_cast<int>(doc_->hand()->styles.size()); ++i)
    if (doc_->hand()->styles[i].id == id)
    {
      doc_->setSelectedStyle(i);
      styleDock_->show();
      styleDock_->raise();
      return true;
    }
  return false;
}

bool MainWindow::maybeSave()
{
  if (doc_->isModified())
  {
    const auto answer = QMessageBox::warning(this, "Unsaved changes",
      "The grasp styles have unsaved changes. Save them to the hand file?",
      QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel, QMessageBox::Save);
    if (answer == QMessageBox::Cancel || (answer == QMessageBox::Save && !saveHand()))
      return false;
  }
  if (doc_->isSceneModified())
  {
    const auto answer = QMessageBox::warning(this, "Unsaved changes",
      "The object's pose, mass or units have unsaved changes. Save them in a scene file?",
      QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel, QMessageBox::Save);
    if (answer == QMessageBox::Cancel || (answer == QMessageBox::Save && !saveScene()))
      return false;
  }
  return true;
}

void MainWindow::closeEvent(QCloseEvent* event)
{
  if (maybeSave())
    event->accept();
  else
    event->ignore();
}

void MainWindow::updateTitle()
{
  const QString hand = doc_->handFile();
  setWindowTitle(QString("%1[*] - Graspbox")
                   .arg(hand.isEmpty() ? QString("untitled") : QFileInfo(hand).fileName()));
  setWindowModified(doc_->isModified() || doc_->isSceneModified());
}

namespace
{
QByteArray contentHash(const QString& file)
{
  QFile f(file);
  if (!f.open(QIODevice::ReadOnly))
    return {};
  return QCryptographicHash::hash(f.readAll(), QCryptographicHash::Sha1);
}
} // namespace

QStringList MainWindow::watchedFiles() const
{
  return watcher_->files();
}

void MainWindow::rememberContent(const QString& file)
{
  content_[file] = contentHash(file);
}

void MainWindow::watchWorkspaceFiles()
{
  if (!watcher_->files().isEmpty())
    watcher_->removePaths(watcher_->files());
  content_.clear();
  const Workspace& ws = doc_->workspace();
  for (const std::string& f : { ws.sceneFile, ws.robotFile, ws.handFile, ws.objectFile })
  {
    if (f.empty())
      continue;
    const QString file = QFileInfo(QString::fromStdString(f)).absoluteFilePath();
    if (!QFileInfo::exists(file) || content_.count(file))
      continue;
    watcher_->addPath(file);
    rememberContent(file);
  }
}

void MainWindow::onFilesChanged()
{
  if (asking_)
  {
    changeTimer_->start(); // a question is open: look again when it is answered
    return;
  }
  QStringList changed;
  for (const QString& f : changed_)
  {
    // An atomic save replaces the file: watch the new one.
    if (QFileInfo::exists(f) && !watcher_->files().contains(f))
      watcher_->addPath(f);
    if (QFileInfo::exists(f) && contentHash(f) != content_[f])
      changed.append(f);
  }
  changed_.clear();
  if (changed.isEmpty())
    return;
  const Workspace& ws = doc_->workspace();
  const QString object = ws.objectFile.empty()
    ? QString()
    : QFileInfo(QString::fromStdString(ws.objectFile)).absoluteFilePath();
  const bool onlyObject = changed.size() == 1 && changed.front() == object;
  for (const QString& f : changed)
    rememberContent(f);
  const QString names =
    QStringList(changed).replaceInStrings(QRegularExpression(".*/"), "").join(", ");
  if (onlyObject)
  {
    // The hand edits are not affected: reload the object alone.
    if (loadObjectFile(object, doc_->objectMass(), doc_->objectUnitScale()))
      statusBar()->showMessage(names + " changed on disk: reloaded", 10000);
    return;
  }
  if (doc_->isModified() || doc_->isSceneModified())
  {
    asking_ = true;
    const auto answer = QMessageBox::question(this, "File changed on disk",
      QString("%1 changed on disk. Reload it? The unsaved changes of the %2 are then lost.")
        .arg(names, doc_->isModified() ? "grasp styles" : "object's pose, mass or units"),
      QMessageBox::Yes | QMessageBox::No, QMessageBox::No);
    asking_ = false;
    if (answer != QMessageBox::Yes)
    {
      statusBar()->showMessage(names + " changed on disk: not reloaded", 10000);
      return;
    }
  }
  try
  {
    doc_->reload();
  }
  catch (const std::exception& e)
  {
    showError("Cannot reload", e.what());
    return;
  }
  appendLog(static_cast<int>(log::Level::Info), names + " changed on disk: reloaded");
  statusBar()->showMessage(names + " changed on disk: reloaded", 10000);
}

bool MainWindow::openFile(const QString& file)
{
  switch (fileKind(file))
  {
    case FileKind::Scene:
      return openScene(file);
    case FileKind::Robot:
      return openRobot(file);
    case FileKind::Object:
      return openObject(file);
    case FileKind::Hand:
      try
      {
        return openRobot(QString::fromStdString(handFileRobotPath(file.toStdString())), file);
      }
      catch (const std::exception& e)
      {
        showError("Cannot open hand file", e.what());
        return false;
      }
    case FileKind::GraspSet:
      return openGrasps(file);
    case FileKind::Unknown:
      break;
  }
  showError("Cannot open file",
    QString("%1: not a scene, robot (URDF), hand file, object or grasp set Graspbox opens")
      .arg(file));
  return false;
}

bool MainWindow::openGrasps(const QString& file)
{
  try
  {
    graspSet_->open(file);
  }
  catch (const std::exception& e)
  {
    showError("Cannot open grasps", e.what());
    return false;
  }
  rememberFile(file);
  graspSetDock_->show();
  graspSetDock_->raise();
  appendLog(static_cast<int>(log::Level::Info),
    QString("opened %1 grasp-set rows from %2").arg(graspSet_->rows().size()).arg(file));
  return true;
}

void MainWindow::dragEnterEvent(QDragEnterEvent* event)
{
  if (!event->mimeData()->hasUrls())
    return;
  for (const QUrl& url : event->mimeData()->urls())
    if (url.isLocalFile() && fileKind(url.toLocalFile()) != FileKind::Unknown)
    {
      event->acceptProposedAction();
      return;
    }
}

void MainWindow::dropEvent(QDropEvent* event)
{
  // Workspaces first (a scene, robot or hand replaces everything), then objects.
  QStringList first, objects;
  for (const QUrl& url : event->mimeData()->urls())
  {
    if (!url.isLocalFile())
      continue;
    const FileKind kind = fileKind(url.toLocalFile());
    if (kind == FileKind::Object)
      objects.append(url.toLocalFile());
    else if (kind != FileKind::Unknown)
      first.append(url.toLocalFile());
  }
  if (first.isEmpty() && objects.isEmpty())
    return;
  event->acceptProposedAction();
  if (!first.isEmpty() && !openFile(first.front()))
    return;
  if (!objects.isEmpty())
    openObject(objects.front());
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
    recentMenu_->addAction(f, this, [this, f] { openFile(f); });
  recentMenu_->setEnabled(!recentMenu_->isEmpty());
}

} // namespace graspbox::ui
