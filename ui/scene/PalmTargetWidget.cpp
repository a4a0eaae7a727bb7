#include "scene/PalmTargetWidget.h"

#include "scene/InteractiveBox.h"


namespace graspbox::ui
{

struct PalmTargetWidget::Impl
{
  InteractiveBox box;
  Callback started, moved, ended;
  bool unreachable = false;

  explicit Impl(double size)
    : box(size)
  {
    box.makeRigid();
    colour();
    box.setListener(
      [this](InteractiveBox::Phase phase)
      {
        const Callback& call = phase == InteractiveBox::Phase::Start ? started
          : phase == InteractiveBox::Phase::End                      ? ended
                                                                     : moved;
        if (call)
          call(box.pose());
      });
  }

  void colour()
  {
    box.setColour(unreachable ? Eigen::Vector3d(0.9, 0.1, 0.1) : Eigen::Vector3d(0.1, 0.75, 0.85));
  }
};

PalmTargetWidget::PalmTargetWidget(double size)
  : d_(std::make_unique<Impl>(size))
{
}

PalmTargetWidget::~PalmTargetWidget() = default;

void PalmTargetWidget::attach(vtkRenderWindowInteractor* interactor, vtkRenderer* renderer)
{
  d_->box.attach(interactor, renderer);
}

void PalmTargetWidget::setEnabled(bool enabled)
{
  d_->box.setEnabled(enabled);
}

bool PalmTargetWidget::enabled() const
{
  return d_->box.enabled();
}

void PalmTargetWidget::setPose(const Eigen::Isometry3d& pose)
{
  d_->box.place(pose);
}

Eigen::Isometry3d PalmTargetWidget::pose() const
{
  return d_->box.pose();
}

void PalmTargetWidget::setUnreachable(bool unreachable)
{
  if (unreachable == d_->unreachable)
    return;
  d_->unreachable = unreachable;
  d_->colour();
}

bool PalmTargetWidget::unreachable() const
{
  return d_->unreachable;
}

void PalmTargetWidget::setCallbacks(Callback started, Callback moved, Callback ended)
{
  d_->started = std::move(started);
  d_->moved = std::move(moved);
  d_->ended = std::move(ended);
}

bool PalmTargetWidget::interacting() const
{
  return d_->box.interacting();
}

void PalmTargetWidget::interact(const std::vector<Eigen::Isometry3d>& poses)
{
  d_->box.raise(InteractiveBox::Phase::Start);
  for (const Eigen::Isometry3d& p : poses)
  {
    d_->box.place(p);
    d_->box.raise(InteractiveBox::Phase::Move);
  }
  d_->box.raise(InteractiveBox::Phase::End);
}

} // namespace graspbox::ui
