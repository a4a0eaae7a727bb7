#include "widgets/RobotReveal.h"

#include "scene/GraspScene.h"

#include <QTimer>

namespace graspbox::ui
{

RobotReveal::RobotReveal(GraspScene& scene, std::function<void()> draw, QObject* parent)
  : QObject(parent)
  , scene_(scene)
  , draw_(std::move(draw))
{
}

void RobotReveal::start()
{
  ends_.clear();
  std::size_t sum = 0;
  const std::vector<std::size_t> triangles = scene_.robotActorTriangles();
  for (std::size_t k = 0; k < triangles.size(); ++k)
  {
    sum += triangles[k];
    if (sum >= kTrianglesPerFrame || k + 1 == triangles.size())
    {
      ends_.push_back(static_cast<int>(k + 1));
      sum = 0;
    }
  }
  // Every actor hidden now; the first batch in the next turn, as the others (the caller's own
  // work, a new workspace's adoption, is a turn of its own).
  scene_.setRobotActorsShown(0);
  running_ = true;
  const int generation = ++generation_;
  QTimer::singleShot(0, this, [this, generation] { show(0, generation); });
}

void RobotReveal::finishNow()
{
  if (!running_)
    return;
  ++generation_; // the pending batch is dropped
  running_ = false;
  scene_.setRobotActorsShown(-1);
  emit finished();
}

void RobotReveal::show(std::size_t batch, int generation)
{
  if (generation != generation_)
    return; // another robot was set meanwhile
  const bool last = batch + 1 >= ends_.size();
  scene_.setRobotActorsShown(last ? -1 : ends_[batch]);
  running_ = !last;
  draw_();
  // Posted from this turn, the next batch runs in the next one: one frame per turn.
  if (!last)
    QTimer::singleShot(0, this, [this, batch, generation] { show(batch + 1, generation); });
  else
    emit finished();
}

} // namespace graspbox::ui
