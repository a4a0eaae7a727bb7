#pragma once
// The Graspbox main window: a 3-D view of the document's scene, with docks for the posture
// editor, the grasp style editor, the planner, the undo history and the log. Saves the hand file
// (Save, Save As), marks the title with '*' while the styles are unsaved and asks before they are
// lost (close, open).
#include <memory>

#include <QMainWindow>

class QAction;
class QCloseEvent;
class QDockWidget;
class QMenu;
class QPlainTextEdit;

namespace graspbox::ui {

class Document;
class GraspScene;
class PlannerPanel;
class PosturePanel;
class SceneView;
class StylePanel;

class MainWindow : public QMainWindow
{
  Q_OBJECT
public:
  explicit MainWindow(QWidget* parent = nullptr);
  ~MainWindow() override;

  Document* document() const { return doc_; }
  SceneView* sceneView() const { return view_; }
  PosturePanel* posturePanel() const { return posture_; }
  PlannerPanel* plannerPanel() const { return planner_; }
  StylePanel* stylePanel() const { return styles_; }
  /// Loads the built-in default scene, or a scene file; shows a dialog on failure.
  bool openScene(const QString& file = {});
  bool openRobot(const QString& urdf, const QString& handFile = {});
  bool openObject(const QString& file);
  /// Saves the 3-D view as PNG; returns false (and says why in the log) on failure.
  bool exportView(const QString& file);
  /// Saves the hand file where it was loaded from (Save As when there is none). On failure shows
  /// an error dialog, keeps the edits and returns false.
  bool saveHand();
  /// Saves the hand file as `file` and makes it the document's hand file; like saveHand().
  bool saveHandAs(const QString& file);
  /// Selects the grasp style with this id and shows its editor; false when there is none.
  bool selectStyle(int id);
  /// When the styles are unsaved, asks Save / Discard / Cancel. True when the caller may go on
  /// (saved, discarded or nothing to save), false on Cancel or a failed save.
  bool maybeSave();

public slots:
  void appendLog(int level, const QString& message);

protected:
  void closeEvent(QCloseEvent* event) override;

private:
  void buildMenus();
  void updateTitle();
  void showError(const QString& title, const QString& message);
  void rememberFile(const QString& file);
  void updateRecentMenu();

  Document* doc_ = nullptr;
  SceneView* view_ = nullptr;
  PosturePanel* posture_ = nullptr;
  PlannerPanel* planner_ = nullptr;
  StylePanel* styles_ = nullptr;
  QPlainTextEdit* log_ = nullptr;
  QMenu* recentMenu_ = nullptr;
  QDockWidget* styleDock_ = nullptr;
};

}  // namespace graspbox::ui
