#pragma once
// The Graspbox main window: a 3-D view of the document's scene, with docks for the posture
// editor and the log.
#include <memory>

#include <QMainWindow>

class QMenu;
class QPlainTextEdit;

namespace graspbox::ui {

class Document;
class GraspScene;
class PlannerPanel;
class PosturePanel;
class SceneView;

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
  /// Loads the built-in default scene, or a scene file; shows a dialog on failure.
  bool openScene(const QString& file = {});
  bool openRobot(const QString& urdf, const QString& handFile = {});
  bool openObject(const QString& file);
  /// Saves the 3-D view as PNG; returns false (and says why in the log) on failure.
  bool exportView(const QString& file);

public slots:
  void appendLog(int level, const QString& message);

private:
  void buildMenus();
  void showError(const QString& title, const QString& message);
  void rememberFile(const QString& file);
  void updateRecentMenu();

  Document* doc_ = nullptr;
  SceneView* view_ = nullptr;
  PosturePanel* posture_ = nullptr;
  PlannerPanel* planner_ = nullptr;
  QPlainTextEdit* log_ = nullptr;
  QMenu* recentMenu_ = nullptr;
};

}  // namespace graspbox::ui
