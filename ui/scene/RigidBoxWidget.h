#pragma once
// What the palm target and the object's transform widget share: a box widget (InteractiveBox) that
// moves and turns but keeps its size, in one colour, attached to a window on request and reporting
// a drag in three phases (start, moves, end) with a pose. VTK only, no Qt. Each widget says what
// pose it reports (reportedPose: the box's own, or the object frame the box stands for).
#include <Eigen/Core>
#include <Eigen/Geometry>

#include <functional>
#include <memory>

class vtkRenderer;
class vtkRenderWindowInteractor;

namespace graspbox::ui
{

class InteractiveBox;

class RigidBoxWidget
{
public:
  /// Called with the reported pose: when a drag starts, while it moves, when it ends.
  using Callback = std::function<void(const Eigen::Isometry3d& pose)>;

  virtual ~RigidBoxWidget();
  RigidBoxWidget(const RigidBoxWidget&) = delete;
  RigidBoxWidget& operator=(const RigidBoxWidget&) = delete;

  /// Connects the widget to the interactor and renderer of a window (before enabling it).
  void attach(vtkRenderWindowInteractor* interactor, vtkRenderer* renderer);
  /// Shows (and makes interactive) or hides the widget; no-op for the window before attach().
  void setEnabled(bool enabled);
  bool enabled() const;
  /// The functions told about a drag's start, its moves and its end.
  void setCallbacks(Callback started, Callback moved, Callback ended);
  /// True while the user drags the widget.
  bool interacting() const;

protected:
  /// A disabled widget placed as a cube of edge `placedEdge` (m), drawn in `rgb`.
  RigidBoxWidget(double placedEdge, const Eigen::Vector3d& rgb);
  InteractiveBox& box();
  const InteractiveBox& box() const;
  /// The pose the callbacks are given; the box's centre frame unless a widget says otherwise.
  virtual Eigen::Isometry3d reportedPose() const;

private:
  std::unique_ptr<InteractiveBox> box_;
  Callback started_, moved_, ended_;
};

} // namespace graspbox::ui
