#pragma once
// The plumbing shared by the 3-D view's box widgets (the GRC editor's box, the palm target): a
// vtkBoxWidget2 with its vtkBoxRepresentation, attached to a window and enabled on request, its
// drag reported in three phases, and its box read and placed in Eigen terms. VTK only, no Qt; the
// widgets configure the representation (colours, handles, which motions are allowed) themselves.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <vtkSmartPointer.h>

#include <functional>

class vtkBoxRepresentation;
class vtkBoxWidget2;
class vtkCallbackCommand;
class vtkRenderer;
class vtkRenderWindowInteractor;

namespace graspbox::ui
{

class InteractiveBox
{
public:
  enum class Phase
  {
    Start,
    Move,
    End
  };
  using Listener = std::function<void(Phase)>;

  /// A box placed as a cube of edge `placedEdge` (m) centred at the origin, not attached, disabled.
  explicit InteractiveBox(double placedEdge);
  /// Disables the widget (removing it from its window).
  ~InteractiveBox();
  InteractiveBox(const InteractiveBox&) = delete;
  InteractiveBox& operator=(const InteractiveBox&) = delete;

  vtkBoxWidget2& widget();
  vtkBoxRepresentation& representation();

  /// Connects the widget to a window's interactor and renderer; enables it when it was enabled.
  void attach(vtkRenderWindowInteractor* interactor, vtkRenderer* renderer);
  /// Shows (and makes interactive) or hides the widget; remembered until attach().
  void setEnabled(bool enabled);
  bool enabled() const;
  /// True between a drag's start and its end.
  bool interacting() const;
  /// Told about every drag phase (after interacting() is updated).
  void setListener(Listener listener);
  /// Raises `phase` through the widget's own interaction events, as a mouse drag does.
  void raise(Phase phase);

  /// World pose of the box's centre, its axes along the box's edges (orthonormalised: the widget
  /// keeps the box rectangular up to rounding).
  Eigen::Isometry3d pose() const;
  /// Edge lengths along those axes (m).
  Eigen::Vector3d edges() const;
  /// A box that moves and turns but keeps its size (scaling and face moves off), its outline,
  /// faces and handles in `rgb`: the palm target's and the object's.
  void makeRigid();
  void setColour(const Eigen::Vector3d& rgb);
  /// Moves the placed cube to `pose`, its edges scaled by `scale` along its own axes.
  void place(const Eigen::Isometry3d& pose, const Eigen::Vector3d& scale = Eigen::Vector3d::Ones());

private:
  vtkSmartPointer<vtkBoxWidget2> widget_;
  vtkSmartPointer<vtkBoxRepresentation> rep_;
  vtkSmartPointer<vtkCallbackCommand> observer_;
  Listener listener_;
  bool attached_ = false;
  bool enabled_ = false;
  bool interacting_ = false;
};

} // namespace graspbox::ui
