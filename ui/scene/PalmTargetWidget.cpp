#include "scene/PalmTargetWidget.h"

#include "scene/InteractiveBox.h"
#include "scene/Palette.h"

namespace graspbox::ui
{

namespace
{
const Eigen::Vector3d kNormal = palette::kPalmTarget.vec(),
                      kRed = palette::kPalmTargetUnreachable.vec();
} // namespace

PalmTargetWidget::PalmTargetWidget(double size)
  : RigidBoxWidget(size, kNormal)
{
}

void PalmTargetWidget::setPose(const Eigen::Isometry3d& pose)
{
  box().place(pose);
}

Eigen::Isometry3d PalmTargetWidget::pose() const
{
  return box().pose();
}

void PalmTargetWidget::setUnreachable(bool unreachable)
{
  if (unreachable == unreachable_)
    return;
  unreachable_ = unreachable;
  box().setColour(unreachable ? kRed : kNormal);
}

void PalmTargetWidget::interact(const std::vector<Eigen::Isometry3d>& poses)
{
  box().raise(InteractiveBox::Phase::Start);
  for (const Eigen::Isometry3d& p : poses)
  {
    box().place(p);
    box().raise(InteractiveBox::Phase::Move);
  }
  box().raise(InteractiveBox::Phase::End);
}

} // namespace graspbox::ui
