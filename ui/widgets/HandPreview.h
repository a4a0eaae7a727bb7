#pragma once
// The New Hand wizard's view of the robot being described (NewHandWizard's side widget): the
// robot at its neutral posture, framed; the links the wizard names (the palm, the selected
// finger) highlighted; a click on a link reports it (the wizard takes it as the palm link). Its
// own GraspScene in its own VTK window: the main window's workspace stays as it is until Finish.
// On the robot page a box widget around the hand's links moves the hand as its mount would
// (showMountWidget): the wizard turns the hand root's new pose into the mount's fields.
#include "model/RobotModel.h"

#include <Eigen/Geometry>
#include <QImage>
#include <QPoint>
#include <QWidget>

#include <functional>
#include <memory>
#include <vector>

class QVTKOpenGLWindow;

namespace graspbox::ui
{

class GraspScene;
class ObjectMoveWidget;
class RobotReveal;

class HandPreview : public QWidget
{
  Q_OBJECT
public:
  explicit HandPreview(QWidget* parent = nullptr);
  ~HandPreview() override;

  /// Shows `robot` at its neutral posture and frames it, its links drawn over a few frames (the
  /// window's thread free in between); nullptr clears the view.
  void setRobot(std::shared_ptr<const RobotModel> robot);
  /// The robot's links are still appearing (setRobot).
  bool drawing() const;
  /// Highlights these RobotModel links (none: an empty list), frames them (their origins, 10 cm
  /// around) and redraws.
  void setHighlightedLinks(const std::vector<int>& links);
  const std::vector<int>& highlightedLinks() const
  {
    return highlighted_;
  }
  /// Picks at a point of the view (widget pixels), as a click does; the link index or -1.
  int pickAt(const QPoint& pos);
  /// The view's current frame, drawn now (empty before the view is shown).
  QImage frameImage();

  /// Called with the world pose of the mount widget's root link while it is dragged (finished:
  /// false) and when the drag ends (true).
  using MountMoved = std::function<void(const Eigen::Isometry3d& rootPose, bool finished)>;
  /// Shows a box around link `root` and the links below it (the hand: their collision geometry's
  /// bounds in the root's frame) at the root's neutral pose; dragging it moves those links rigidly
  /// in the view and calls `moved`. Frames the view on the box.
  void showMountWidget(int root, MountMoved moved);
  void hideMountWidget();
  /// The widget, for tests that drag it as a user would (nullptr before the first show).
  ObjectMoveWidget* mountWidget() const
  {
    return mount_.get();
  }

signals:
  /// A click hit link `link` of the robot (a RobotModel link index).
  void linkPicked(int link);
  /// setRobot's robot is drawn in full (its last batch of links on screen).
  void robotDrawn();

protected:
  bool eventFilter(QObject* watched, QEvent* event) override;

private:
  void redraw();
  void moveMounted(const Eigen::Isometry3d& rootPose);

  QVTKOpenGLWindow* window_ = nullptr;
  QWidget* container_ = nullptr;
  std::unique_ptr<GraspScene> scene_;
  std::shared_ptr<const RobotModel> robot_;
  std::vector<int> highlighted_;
  std::unique_ptr<ObjectMoveWidget> mount_;
  MountMoved mountMoved_;
  int mountRoot_ = -1;
  std::vector<int> mounted_;             ///< the root and the links below it
  std::vector<Eigen::Isometry3d> poses_; ///< every link at the neutral posture
  RobotReveal* reveal_ = nullptr;
  QPoint pressPos_;
  bool pressed_ = false;
};

} // namespace graspbox::ui
