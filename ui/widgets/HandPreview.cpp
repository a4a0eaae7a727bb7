#include "widgets/HandPreview.h"

#include "model/Kinematics.h"
#include "scene/GraspScene.h"
#include "scene/ObjectMoveWidget.h"
#include "widgets/FrameImage.h"
#include "widgets/RobotReveal.h"

#include <QEvent>
#include <QMouseEvent>
#include <QVBoxLayout>
#include <QVTKOpenGLWindow.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkInteractorStyleTrackballCamera.h>
#include <vtkRenderWindowInteractor.h>

namespace graspbox::ui
{

HandPreview::HandPreview(QWidget* parent)
  : QWidget(parent)
  , scene_(std::make_unique<GraspScene>())
{
  setObjectName("handPreview");
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  window_ = new QVTKOpenGLWindow();
  container_ = QWidget::createWindowContainer(window_, this); // owns window_
  container_->setMinimumSize(260, 260);
  container_->setToolTip("The robot being described: the palm link and the selected finger are "
                         "highlighted; click a link to make it the palm link");
  auto renderWindow = vtkSmartPointer<vtkGenericOpenGLRenderWindow>::New();
  // No multisampling: a frame of this small side view draws in well under one of the window's
  // frames (a multisampled one, on software OpenGL, in about two), so every wizard step and every
  // move of the mount widget stays responsive.
  renderWindow->SetMultiSamples(0);
  window_->setRenderWindow(renderWindow);
  scene_->attachTo(renderWindow);
  window_->interactor()->SetInteractorStyle(
    vtkSmartPointer<vtkInteractorStyleTrackballCamera>::New());
  window_->installEventFilter(this);
  layout->addWidget(container_);
  reveal_ = new RobotReveal(
    *scene_, [this] { redraw(); }, this);
  connect(reveal_, &RobotReveal::finished, this, &HandPreview::robotDrawn);
}

bool HandPreview::drawing() const
{
  return reveal_->running();
}

HandPreview::~HandPreview() = default;

void HandPreview::setRobot(std::shared_ptr<const RobotModel> robot)
{
  hideMountWidget();
  robot_ = std::move(robot);
  highlighted_.clear();
  poses_.clear();
  scene_->setHighlightedLinks({});
  scene_->setRobot(robot_);
  if (robot_)
  {
    poses_ = forwardKinematics(*robot_, robot_->neutral());
    scene_->setRobotPose(poses_);
    scene_->setCamera(CameraPreset::FitAll);
  }
  reveal_->start(); // the links over a few frames, robotDrawn() after the last
}

void HandPreview::showMountWidget(int root, MountMoved moved)
{
  if (!robot_ || root < 0 || root >= static_cast<int>(robot_->links().size()))
    return;
  if (!mount_)
  {
    mount_ = std::make_unique<ObjectMoveWidget>();
    mount_->attach(window_->interactor(), scene_->renderer());
    mount_->setCallbacks([this](const Eigen::Isometry3d& p) { moveMounted(p); },
      [this](const Eigen::Isometry3d& p) { moveMounted(p); },
      [this](const Eigen::Isometry3d& p)
      {
        moveMounted(p);
        if (mountMoved_)
          mountMoved_(p, true);
      });
  }
  mountRoot_ = root;
  mountMoved_ = std::move(moved);
  // The root and every link below it.
  mounted_ = { root };
  for (std::size_t k = 0; k < mounted_.size(); ++k)
    for (int j : robot_->link(mounted_[k]).childJoints)
      mounted_.push_back(robot_->joint(j).childLink);
  Mesh bounds; // vertices only: the widget takes their bounds
  const Eigen::Isometry3d rootInverse = poses_[root].inverse();
  for (int l : mounted_)
    for (const Geometry& g : robot_->link(l).collisions)
      for (const Eigen::Vector3d& v : g.toMesh().vertices)
        bounds.vertices.push_back(rootInverse * poses_[l] * g.origin * v);
  mount_->setMesh(bounds);
  mount_->setObjectPose(poses_[root]);
  mount_->setEnabled(true);
  Eigen::AlignedBox3d box;
  for (const Eigen::Vector3d& v : bounds.vertices)
    box.extend(poses_[root] * v);
  if (!box.isEmpty())
    scene_->frameBox(Eigen::AlignedBox3d(
      box.min() - Eigen::Vector3d::Constant(0.15), box.max() + Eigen::Vector3d::Constant(0.15)));
  redraw();
}

void HandPreview::hideMountWidget()
{
  if (mount_)
    mount_->setEnabled(false);
  mountRoot_ = -1;
  mounted_.clear();
  mountMoved_ = nullptr;
}

void HandPreview::moveMounted(const Eigen::Isometry3d& rootPose)
{
  if (mountRoot_ < 0)
    return;
  // The hand's links moved rigidly with the root; the arm stays.
  const Eigen::Isometry3d delta = rootPose * poses_[mountRoot_].inverse();
  std::vector<Eigen::Isometry3d> shown = poses_;
  for (int l : mounted_)
    shown[l] = delta * poses_[l];
  scene_->setRobotPose(shown);
  if (mountMoved_ && mount_->interacting())
    mountMoved_(rootPose, false);
  redraw();
}

void HandPreview::setHighlightedLinks(const std::vector<int>& links)
{
  highlighted_ = links;
  scene_->setHighlightedLinks(links);
  if (robot_ && !links.empty())
  {
    // Close up on them: their frames' origins, 10 cm around (a hand on a whole arm is a few
    // pixels wide when the robot is fitted).
    const std::vector<Eigen::Isometry3d> poses = forwardKinematics(*robot_, robot_->neutral());
    Eigen::AlignedBox3d box;
    for (int l : links)
      if (l >= 0 && l < static_cast<int>(poses.size()))
        box.extend(poses[l].translation());
    if (!box.isEmpty())
      scene_->frameBox(Eigen::AlignedBox3d(
        box.min() - Eigen::Vector3d::Constant(0.1), box.max() + Eigen::Vector3d::Constant(0.1)));
  }
  redraw();
}

int HandPreview::pickAt(const QPoint& pos)
{
  reveal_->finishNow();
  const double ratio = window_->devicePixelRatio();
  const PickResult r = scene_->pick(pos.x() * ratio, (window_->height() - 1 - pos.y()) * ratio);
  if (r.kind != PickResult::Kind::Link)
    return -1;
  emit linkPicked(r.index);
  return r.index;
}

bool HandPreview::eventFilter(QObject* watched, QEvent* event)
{
  if (watched == window_ && event->type() == QEvent::MouseButtonPress)
  {
    pressed_ = true;
    pressPos_ = static_cast<QMouseEvent*>(event)->pos();
  }
  else if (watched == window_ && event->type() == QEvent::MouseButtonRelease && pressed_)
  {
    pressed_ = false;
    auto* e = static_cast<QMouseEvent*>(event);
    // A click, not the end of an orbit.
    if (e->button() == Qt::LeftButton && (e->pos() - pressPos_).manhattanLength() <= 3)
      pickAt(e->pos());
  }
  return QWidget::eventFilter(watched, event);
}

QImage HandPreview::frameImage()
{
  if (!window_->isExposed())
    return {};
  reveal_->finishNow();
  window_->renderWindow()->Render();
  return frameOf(window_->renderWindow());
}

void HandPreview::redraw()
{
  // Before the window is first shown there is nothing to draw on; it renders when exposed.
  if (!window_->isExposed())
    return;
  window_->renderWindow()->Render();
  window_->update();
}

} // namespace graspbox::ui
