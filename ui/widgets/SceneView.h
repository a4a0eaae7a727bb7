#pragma once
// The 3-D view: a QVTKOpenGLWindow (in a window container) showing a GraspScene that follows the
// Document. A native child window rather than a QVTKOpenGLNativeWidget: the frame goes straight to
// the screen instead of through Qt's composition of the whole main window, which on software
// OpenGL cost more than drawing the scene (docs/PERFORMANCE.md, "GUI"). The
// selected grasp style's GRC is drawn on the palm with a box widget that moves and resizes it; the
// widget's changes go to the Document as undoable edits (palm frame), and the Document's changes
// move the widget. A palm target (PalmTargetWidget) moves the arm through core's IK. A click (press
// and release without a drag) picks what is under the mouse.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <QImage>
#include <QWidget>

#include <memory>

class QVTKOpenGLWindow;
class QTimer;

namespace graspbox::ui
{

class Document;
class GraspScene;
struct PickResult;
class GrcBoxWidget;
class PalmTargetWidget;
enum class CameraPreset;
enum class Layer;

class SceneView : public QWidget
{
  Q_OBJECT
public:
  /// A view of `doc`, redrawn when it changes.
  SceneView(Document* doc, QWidget* parent = nullptr);
  ~SceneView() override;
  GraspScene& scene()
  {
    return *scene_;
  }
  /// The box widget over the selected style's GRC (world frame).
  GrcBoxWidget& grcWidget()
  {
    return *box_;
  }
  /// The palm target (world frame): dragging it moves the arm through core's IK (solveIk with the
  /// hand's arm joints, seeded from the current posture); one drag is one undoable edit. When the
  /// IK fails the target turns red, message() says so and the posture stays.
  PalmTargetWidget& palmTarget()
  {
    return *target_;
  }
  /// Shows the palm target at the palm (needs a hand description), or hides it.
  void setPalmTargetEnabled(bool enabled);
  bool palmTargetEnabled() const
  {
    return targetWanted_;
  }
  void setCamera(CameraPreset preset);
  void setLayerVisible(Layer layer, bool visible);
  /// Renders the window's current frame into a PNG file.
  bool grab(const QString& file, QString* error);
  /// Re-renders now (and drops a pending requestRender()).
  void render();
  /// Re-renders once control returns to the event loop: several changes in one pass (a posture,
  /// its GRC, the contacts) make one frame.
  void requestRender();
  /// Multisample antialiasing of the view: 0 (off) or the number of samples per pixel asked for;
  /// VTK lowers it to what the OpenGL context supports (llvmpipe: 4) when it renders. Frames drawn
  /// while the camera moves (an orbit, pan or zoom with the mouse) are drawn without it unless
  /// setSmoothWhileMoving(true); the still frame at the end of the move has it again.
  void setMultiSamples(int samples);
  /// The samples per pixel asked for (after a render: the context's limit applied), whether or not
  /// the camera is moving.
  int multiSamples() const;
  /// Keeps multisampling on while the camera moves (off by default: it doubles the frame time on
  /// software OpenGL).
  void setSmoothWhileMoving(bool on);
  bool smoothWhileMoving() const
  {
    return smoothWhileMoving_;
  }
  /// A camera move with the mouse is in progress.
  bool cameraMoving() const
  {
    return cameraMoving_;
  }
  /// The native window VTK draws into (for tests that click into the view, and --measure).
  QVTKOpenGLWindow* vtkWindow() const
  {
    return window_;
  }
  /// The widget that holds it in the layout (its geometry is the view's).
  QWidget* viewWidget() const
  {
    return container_;
  }
  /// The frame the view shows, read back from VTK (a QWidget::grab of the main window leaves the
  /// native view blank; MainWindow::screenshot puts this in its place).
  QImage frameImage();
  /// Picks what is drawn at widget position `pos` (Qt coordinates, origin at the upper left) and
  /// emits picked().
  PickResult pickAt(const QPoint& pos);

signals:
  /// A message for the status bar and the log (e.g. why a widget edit was rejected).
  void message(const QString& text);
  /// A click picked `pick` (Kind::None on the background).
  void picked(const PickResult& pick);

protected:
  bool eventFilter(QObject* watched, QEvent* event) override;

private:
  void onWorkspaceChanged();
  void onPostureChanged();
  /// Draws the selected style's GRC at the current posture and places the widget on it.
  void showSelectedGrc();
  /// The widget was dragged to world `pose` with `edges`: the GRC edit in the palm frame.
  void onWidgetMoved(const Eigen::Isometry3d& pose, const Eigen::Vector3d& edges);
  /// Puts the palm target on the palm at the current posture (not during its drag).
  void placePalmTarget();
  /// The palm target was dragged to world `pose`: the arm IK, the posture shown when it succeeds.
  void onPalmTargetMoved(const Eigen::Isometry3d& pose);
  void onPalmTargetEnded(const Eigen::Isometry3d& pose);
  /// The interactor style began or ended a camera move: multisampling off during it, unless
  /// smoothWhileMoving.
  void onCameraMotion(bool moving);

  Document* doc_;
  std::unique_ptr<GraspScene> scene_;
  std::unique_ptr<GrcBoxWidget> box_;
  std::unique_ptr<PalmTargetWidget> target_;
  bool targetWanted_ = false;
  Eigen::VectorXd dragStart_; ///< the posture when the palm-target drag began
  QVTKOpenGLWindow* window_ = nullptr;
  QWidget* container_ = nullptr;
  int multiSamples_ = 8; ///< asked for still frames
  bool smoothWhileMoving_ = false;
  bool cameraMoving_ = false;
  QTimer* stillTimer_ = nullptr; ///< the still frame after a camera move
  QPoint pressPos_;
  bool renderPending_ = false;
  bool pressed_ = false;
};

} // namespace graspbox::ui
