#pragma once
// The 3-D view: a QVTKOpenGLWindow (in a window container) showing a GraspScene that follows the
// Document. A native child window rather than a QVTKOpenGLNativeWidget: the frame goes straight to
// the screen instead of through Qt's composition of the whole main window, which on software
// OpenGL cost more than drawing the scene (docs/PERFORMANCE.md, "GUI"). The
// selected grasp style's GRC is drawn on the palm with a box widget that moves and resizes it; the
// widget's changes go to the Document as undoable edits (palm frame), and the Document's changes
// move the widget. A palm target (PalmTargetWidget) moves the arm through core's IK. The object's
// transform widget (ObjectMoveWidget) moves and turns the object, one undoable edit per drag,
// resting on its support while dragged when asked (core's settleOnSupport). A click (press and
// release without a drag) picks what is under the mouse.
#include "geometry/ObjectConvexPolygon.h"
#include "hand/GraspStyle.h"

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <QImage>
#include <QWidget>

#include <memory>
#include <optional>
#include <vector>

class QVTKOpenGLWindow;
class QTimer;

namespace graspbox::ui
{

class Document;
class GraspScene;
struct PickResult;
class GrcBoxWidget;
class PalmTargetWidget;
class RobotReveal;
class ObjectMoveWidget;
struct ObjectState;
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
  /// The object's transform widget (world frame): a drag moves and turns the object, one undoable
  /// edit per drag.
  ObjectMoveWidget& objectWidget()
  {
    return *objectWidget_;
  }
  /// Shows the object's transform widget (needs an object), or hides it.
  void setObjectWidgetEnabled(bool enabled);
  bool objectWidgetEnabled() const
  {
    return objectWidgetWanted_;
  }
  /// While dragged, the object stays at rest on its support in the rest it started in (its yaw and
  /// x-y follow the drag; core's settleOnSupport). On by default; without a support it is ignored.
  void setKeepOnSupport(bool keep)
  {
    keepOnSupport_ = keep;
  }
  bool keepOnSupport() const
  {
    return keepOnSupport_;
  }
  /// A suggested GRC (palm frame) drawn in grey beside the selected style's, before it is applied;
  /// nullopt removes it.
  void setGhostGrc(const std::optional<GraspRectangularConvex>& grc);
  const std::optional<GraspRectangularConvex>& ghostGrc() const
  {
    return ghost_;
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
  /// while something moves (see Motion) are drawn without it unless setSmoothWhileMoving(true);
  /// the still frame once everything has stopped has it again.
  void setMultiSamples(int samples);
  /// The samples per pixel asked for (after a render: the context's limit applied), whether or not
  /// something moves.
  int multiSamples() const;
  /// Keeps multisampling on while something moves (off by default: on software OpenGL it more
  /// than doubles the frame time).
  void setSmoothWhileMoving(bool on);
  bool smoothWhileMoving() const
  {
    return smoothWhileMoving_;
  }
  /// What can make the view's frames a moving sequence.
  enum class Motion
  {
    Camera = 1,  ///< an orbit, pan or zoom with the mouse or the wheel
    Stepper = 2, ///< the search stepper playing, or its slider dragged
    Path = 4,    ///< the path player playing, or its time slider dragged
    Widget = 8,  ///< a drag of the GRC box or the palm target
    Loading = 16, ///< a new workspace's robot appearing over a few frames (RobotReveal)
  };
  /// `what` started or stopped moving. While anything moves, frames go without multisampling
  /// (unless smoothWhileMoving); 120 ms after the last stops, the still frame is drawn with it.
  void setMoving(Motion what, bool moving);
  /// Draws one frame of `what` at once as a moving frame, and the still frame 120 ms later unless
  /// something moves by then: a single step (the stepper's next event) shows without waiting for
  /// multisampling. While `what` already moves (playing), just the frame.
  void renderStep(Motion what);
  /// Something moves, or has stopped less than 120 ms ago (the still frame is not drawn yet).
  bool moving() const;
  /// A new workspace's robot is still appearing (RobotReveal).
  bool loading() const;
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
  /// The object moved, or its units changed (`reshaped`): its actor, OCPs and widget follow.
  void onObjectChanged(bool reshaped);
  /// The OCPs of the object (object frame) drawn at its pose; recomputed when `recompute`.
  void showObjectOcps(bool recompute);
  void placeObjectWidget();
  /// The object pose for a drag of the widget to `pose` (settled on the support when kept there).
  Eigen::Isometry3d draggedObjectPose(const Eigen::Isometry3d& pose) const;

  Document* doc_;
  std::unique_ptr<GraspScene> scene_;
  RobotReveal* reveal_ = nullptr;
  std::unique_ptr<GrcBoxWidget> box_;
  std::unique_ptr<PalmTargetWidget> target_;
  bool targetWanted_ = false;
  std::unique_ptr<ObjectMoveWidget> objectWidget_;
  bool objectWidgetWanted_ = false;
  bool keepOnSupport_ = true;
  std::unique_ptr<ObjectState> objectDragStart_; ///< the object when its drag began
  int dragRest_ = -1;                            ///< the rest it is kept in during the drag
  std::vector<ObjectConvexPolygon> ocps_;        ///< the object's OCPs, object frame
  std::optional<GraspRectangularConvex> ghost_;  ///< a suggested GRC, palm frame
  Eigen::VectorXd dragStart_; ///< the posture when the palm-target drag began
  QVTKOpenGLWindow* window_ = nullptr;
  QWidget* container_ = nullptr;
  int multiSamples_ = 8; ///< asked for still frames
  bool smoothWhileMoving_ = false;
  int motions_ = 0;              ///< the Motion bits now moving
  QTimer* stillTimer_ = nullptr; ///< the still frame once nothing moves
  QPoint pressPos_;
  bool renderPending_ = false;
  bool pressed_ = false;
};

} // namespace graspbox::ui
