#pragma once
// The Graspbox main window: a 3-D view of the document's scene, with docks for the posture
// editor, the grasp style editor, the planner, the undo history and the log. Saves the hand file
// (Save, Save As), marks the title with '*' while the styles are unsaved and asks before they are
// lost (close, open). Notices when a loaded file changes on disk (reloads it, or asks first when
// there are unsaved styles) and opens files dropped on it by their kind.
#include <QByteArray>
#include <QMainWindow>
#include <QSet>

#include <functional>
#include <map>
#include <memory>
#include <optional>

class QAction;
class QCloseEvent;
class QDockWidget;
class QDragEnterEvent;
class QDropEvent;
class QFileSystemWatcher;
class QThread;
class QTimer;
class QMenu;
class QPixmap;
class QPlainTextEdit;

namespace graspbox
{
class RobotModel;
struct HandDescription;
struct Workspace;
struct WorkspaceRequest;
} // namespace graspbox

namespace graspbox::ui
{

class Document;
class GraspScene;
class GraspSetPanel;
class NewHandWizard;
class ObjectPanel;
class PathPlayer;
class PlannerPanel;
class PosturePanel;
class ReachabilityOverlay;
class SceneView;
class StylePanel;
class StyleTools;

class MainWindow : public QMainWindow
{
  Q_OBJECT
public:
  explicit MainWindow(QWidget* parent = nullptr);
  ~MainWindow() override;

  Document* document() const
  {
    return doc_;
  }
  SceneView* sceneView() const
  {
    return view_;
  }
  PosturePanel* posturePanel() const
  {
    return posture_;
  }
  ObjectPanel* objectPanel() const
  {
    return objectPanel_;
  }
  PlannerPanel* plannerPanel() const
  {
    return planner_;
  }
  ReachabilityOverlay* reachability() const
  {
    return reachability_;
  }
  StylePanel* stylePanel() const
  {
    return styles_;
  }
  StyleTools* styleTools() const
  {
    return styleTools_;
  }
  PathPlayer* pathPlayer() const
  {
    return path_;
  }
  GraspSetPanel* graspSetPanel() const
  {
    return graspSet_;
  }
  /// Opens a plan JSON or batch JSON-lines file in the grasp-set panel (File > Open Grasps) and
  /// shows the panel; shows a dialog and keeps the current set on failure.
  bool openGrasps(const QString& file);
  /// Loads the built-in default scene, or a scene file; shows a dialog on failure.
  bool openScene(const QString& file = {});
  bool openRobot(const QString& urdf, const QString& handFile = {});
  /// Opens an object file; for a plain mesh without a sidecar it first asks for the mass and the
  /// unit (ObjectUnitsDialog), and Cancel keeps the current object (returns false).
  bool openObject(const QString& file);
  /// Opens a file by its kind (fileKind): scene, robot URDF, hand file (with the robot it names),
  /// object or grasp set. Shows a dialog and returns false for a file Graspbox does not open.
  bool openFile(const QString& file);
  /// The files watched for changes on disk (robot, hand, object, scene).
  QStringList watchedFiles() const;
  /// The whole window as it looks, the 3-D view included (QWidget::grab alone leaves the view's
  /// native window blank).
  QPixmap screenshot();
  /// Saves the 3-D view as PNG; returns false (and says why in the log) on failure.
  bool exportView(const QString& file);
  /// Saves the hand file where it was loaded from (Save As when there is none). On failure shows
  /// an error dialog, keeps the edits and returns false.
  bool saveHand();
  /// Saves the hand file as `file` and makes it the document's hand file; like saveHand().
  bool saveHandAs(const QString& file);
  /// File > New Hand...: the wizard (NewHandWizard), then its hand opened as the current
  /// workspace, unsaved. With `drive`, the wizard is shown and `drive` steps it (next(), accept())
  /// instead of a modal loop. False when cancelled or core refused (a dialog says why).
  bool runNewHandWizard(const std::function<void(NewHandWizard&)>& drive = {});
  /// Opens a new hand description on the robot `robot` names as the current workspace, unsaved
  /// (`loaded`: that robot already loaded, not floated). Core builds the new workspace's models
  /// on a worker thread and the window adopts it when done (openingNewHand() until then; a dialog
  /// with core's reason if it refuses, the current workspace kept). False when another is still
  /// being opened.
  bool openNewHand(const WorkspaceRequest& robot, const HandDescription& hand,
    std::shared_ptr<const RobotModel> loaded = nullptr);
  bool openingNewHand() const
  {
    return opener_ != nullptr;
  }
  /// Saves the scene where it was loaded from (Save As when it is a built-in scene, not writable,
  /// or none). On failure shows an error dialog, keeps the edits and returns false.
  bool saveScene();
  /// Saves the scene (robot, hand file, environment, the object with its pose, mass and units) as
  /// `file` and makes it the document's scene file; like saveScene().
  bool saveSceneAs(const QString& file);
  /// Selects the grasp style with this id and shows its editor; false when there is none.
  bool selectStyle(int id);
  /// When the styles or the object's edits are unsaved, asks Save / Discard / Cancel for each. True
  /// when the caller may go on (saved, discarded or nothing to save), false on Cancel or a failed
  /// save.
  bool maybeSave();

public slots:
  void appendLog(int level, const QString& message);

protected:
  void closeEvent(QCloseEvent* event) override;
  void dragEnterEvent(QDragEnterEvent* event) override;
  void dropEvent(QDropEvent* event) override;

private:
  void takeNewHand(
    const WorkspaceRequest& robot, std::shared_ptr<Workspace> ws, const QString& error);
  QThread* opener_ = nullptr; ///< core building a new hand's workspace (openNewHand)

  void buildPanels();
  void buildMenus();
  void buildFileMenu();
  void buildEditAndViewMenus();
  void updateTitle();
  /// Save Scene must ask for a file: no scene file, a built-in one, or one not writable.
  bool sceneSaveNeedsName() const;
  QString askSceneFile();
  /// Watches the workspace's files, remembering their contents to tell real changes from touches
  /// and from the window's own saves.
  void watchWorkspaceFiles();
  void rememberContent(const QString& file);
  /// Handles the files that changed on disk since the last call.
  void onFilesChanged();
  void showError(const QString& title, const QString& message);
  /// Loads the object with these overrides (shows a dialog on failure).
  bool loadObjectFile(
    const QString& file, std::optional<double> mass, std::optional<double> unitScale);
  void rememberFile(const QString& file);
  void updateRecentMenu();

  Document* doc_ = nullptr;
  SceneView* view_ = nullptr;
  PosturePanel* posture_ = nullptr;
  PlannerPanel* planner_ = nullptr;
  ObjectPanel* objectPanel_ = nullptr;
  ReachabilityOverlay* reachability_ = nullptr;
  PathPlayer* path_ = nullptr;
  GraspSetPanel* graspSet_ = nullptr;
  QDockWidget* graspSetDock_ = nullptr;
  StylePanel* styles_ = nullptr;
  StyleTools* styleTools_ = nullptr;
  QPlainTextEdit* log_ = nullptr;
  QMenu* recentMenu_ = nullptr;
  QDockWidget* styleDock_ = nullptr;
  QFileSystemWatcher* watcher_ = nullptr;
  QTimer* changeTimer_ = nullptr; ///< collects a burst of change notifications
  QSet<QString> changed_;
  std::map<QString, QByteArray> content_; ///< file -> content hash when loaded or saved
  bool asking_ = false;
};

} // namespace graspbox::ui
