#include "widgets/HandPreview.h"

#include "model/Kinematics.h"
#include "scene/GraspScene.h"
#include "widgets/FrameImage.h"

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
  window_->setRenderWindow(renderWindow);
  scene_->attachTo(renderWindow);
  window_->interactor()->SetInteractorStyle(
    vtkSmartPointer<vtkInteractorStyleTrackballCamera>::New());
  window_->installEventFilter(this);
  layout->addWidget(container_);
}

HandPreview::~HandPreview() = default;

void HandPreview::setRobot(std::shared_ptr<const RobotModel> robot)
{
  robot_ = std::move(robot);
  highlighted_.clear();
  scene_->setHighlightedLinks({});
  scene_->setRobot(robot_);
  if (robot_)
  {
    scene_->setRobotPose(forwardKinematics(*robot_, robot_->neutral()));
    scene_->setCamera(CameraPreset::FitAll);
  }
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
