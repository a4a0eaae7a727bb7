#include "widgets/SceneView.h"

#include "geometry/Rpy.h"
#include "hand/HandBounds.h"
#include "model/InverseKinematics.h"
#include "model/Kinematics.h"
#include "scene/GraspScene.h"
#include "scene/GrcBoxWidget.h"
#include "scene/ObjectMoveWidget.h"
#include "scene/PalmTargetWidget.h"
#include "scene/WindowCapture.h"
#include "scene/WorkspaceScene.h"
#include "widgets/Document.h"
#include "widgets/FrameImage.h"
#include "widgets/RobotReveal.h"

#include <QApplication>
#include <QMouseEvent>
#include <QTimer>
#include <QVBoxLayout>
#include <QVTKInteractor.h>
#include <QVTKOpenGLWindow.h>
#include <vtkCallbackCommand.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkInteractorStyleTrackballCamera.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>

#include <algorithm>
#include <cmath>

namespace graspbox::ui
{

SceneView::SceneView(Document* doc, QWidget* parent)
  : QWidget(parent)
  , doc_(doc)
  , scene_(std::make_unique<GraspScene>())
  , box_(std::make_unique<GrcBoxWidget>())
  , target_(std::make_unique<PalmTargetWidget>())
  , objectWidget_(std::make_unique<ObjectMoveWidget>())
{
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  window_ = new QVTKOpenGLWindow();
  container_ = QWidget::createWindowContainer(window_, this); // owns window_
  container_->setFocusPolicy(Qt::StrongFocus);
  auto renderWindow = vtkSmartPointer<vtkGenericOpenGLRenderWindow>::New();
  renderWindow->SetMultiSamples(multiSamples_);
  window_->setRenderWindow(renderWindow);
  scene_->attachTo(renderWindow);
  layout->addWidget(container_);
  // Left drag orbits, middle drag (or shift + left) pans, the wheel zooms. A camera move is moving
  // from its first step (the style's InteractionEvent: a press alone, e.g. a click that picks,
  // leaves the frame as it is) to its end (setMoving).
  auto style = vtkSmartPointer<vtkInteractorStyleTrackballCamera>::New();
  window_->interactor()->SetInteractorStyle(style);
  auto motion = vtkSmartPointer<vtkCallbackCommand>::New();
  motion->SetClientData(this);
  motion->SetCallback(
    [](vtkObject*, unsigned long event, void* self, void*)
    {
      auto* view = static_cast<SceneView*>(self);
      const bool camera = (view->motions_ & static_cast<int>(Motion::Camera)) != 0;
      if (event == vtkCommand::InteractionEvent && !camera)
        view->setMoving(Motion::Camera, true);
      else if (event == vtkCommand::EndInteractionEvent && camera)
        view->setMoving(Motion::Camera, false);
    });
  style->AddObserver(vtkCommand::InteractionEvent, motion);
  style->AddObserver(vtkCommand::EndInteractionEvent, motion);
  // A wheel step zooms and renders at once, with no interaction event before its frame: moving
  // from the wheel event on (observed before the style acts on it), stopped once the event has
  // been handled (also when the wheel turned over no renderer and nothing moved).
  auto wheel = vtkSmartPointer<vtkCallbackCommand>::New();
  wheel->SetClientData(this);
  wheel->SetCallback(
    [](vtkObject*, unsigned long, void* self, void*)
    {
      auto* view = static_cast<SceneView*>(self);
      view->setMoving(Motion::Camera, true);
      QTimer::singleShot(0, view, [view] { view->setMoving(Motion::Camera, false); });
    });
  window_->interactor()->AddObserver(vtkCommand::MouseWheelForwardEvent, wheel, 1.0f);
  window_->interactor()->AddObserver(vtkCommand::MouseWheelBackwardEvent, wheel, 1.0f);
  reveal_ = new RobotReveal(
    *scene_, [this] { render(); }, this);
  connect(reveal_, &RobotReveal::finished, this, [this] { setMoving(Motion::Loading, false); });
  stillTimer_ = new QTimer(this);
  stillTimer_->setSingleShot(true);
  stillTimer_->setInterval(120);
  connect(stillTimer_, &QTimer::timeout, this,
    [this]
    {
      window_->renderWindow()->SetMultiSamples(multiSamples_);
      render();
    });
  box_->attach(window_->interactor(), scene_->renderer());
  target_->attach(window_->interactor(), scene_->renderer());
  target_->setCallbacks(
    [this](const Eigen::Isometry3d&)
    {
      dragStart_ = doc_->posture();
      setMoving(Motion::Widget, true);
    },
    [this](const Eigen::Isometry3d& pose) { onPalmTargetMoved(pose); },
    [this](const Eigen::Isometry3d& pose)
    {
      onPalmTargetEnded(pose);
      setMoving(Motion::Widget, false);
    });
  box_->setDragCallback([this](bool dragging) { setMoving(Motion::Widget, dragging); });
  objectWidget_->attach(window_->interactor(), scene_->renderer());
  objectWidget_->setCallbacks(
    [this](const Eigen::Isometry3d&)
    {
      objectDragStart_ = std::make_unique<ObjectState>(doc_->objectState());
      const ObjectPlacement* support = doc_->objectSupport();
      dragRest_ = support && doc_->workspace().object
        ? nearestRest(support->rests, doc_->workspace().object->pose.linear())
        : -1;
      setMoving(Motion::Widget, true);
    },
    [this](const Eigen::Isometry3d& pose) { doc_->setObjectPose(draggedObjectPose(pose)); },
    [this](const Eigen::Isometry3d& pose)
    {
      doc_->setObjectPose(draggedObjectPose(pose));
      if (objectDragStart_)
        doc_->commitObject(*objectDragStart_, "Move object");
      objectDragStart_.reset();
      placeObjectWidget();
      setMoving(Motion::Widget, false);
    });
  connect(doc_, &Document::objectChanged, this, &SceneView::onObjectChanged);
  window_->installEventFilter(this);
  box_->setCallback([this](const Eigen::Isometry3d& pose, const Eigen::Vector3d& edges)
    { onWidgetMoved(pose, edges); });
  connect(doc_, &Document::workspaceChanged, this, &SceneView::onWorkspaceChanged);
  connect(doc_, &Document::postureChanged, this, &SceneView::onPostureChanged);
  connect(doc_, &Document::handChanged, this,
    [this]
    {
      showSelectedGrc();
      requestRender();
    });
  connect(doc_, &Document::selectedStyleChanged, this,
    [this]
    {
      showSelectedGrc();
      requestRender();
    });
}

SceneView::~SceneView() = default;

void SceneView::onWorkspaceChanged()
{
  showWorkspace(*scene_, doc_->workspace());
  showObjectOcps(true);
  scene_->setContacts({});
  showSelectedGrc();
  placePalmTarget();
  placeObjectWidget();
  scene_->setCamera(CameraPreset::Iso);
  // The robot's actors over a few moving frames, the still frame after them.
  setMoving(Motion::Loading, true);
  reveal_->start();
}

void SceneView::showObjectOcps(bool recompute)
{
  const Workspace& ws = doc_->workspace();
  if (recompute)
  {
    ocps_.clear();
    try
    {
      if (ws.object)
        ocps_ = workspaceOcps(ws);
    }
    catch (const std::exception&)
    {
      // an object that cannot be split: no OCPs to show
    }
  }
  if (ws.object)
    showOcps(*scene_, ws, ocps_);
  else
    scene_->setOcps({});
}

void SceneView::onObjectChanged(bool reshaped)
{
  const Workspace& ws = doc_->workspace();
  if (reshaped || !ws.object)
  {
    if (ws.object)
      scene_->setObject(*ws.object);
    else
      scene_->setObject(ObjectModel{});
  }
  else
    scene_->setObjectPose(ws.object->pose);
  showObjectOcps(reshaped);
  scene_->setContacts({}); // a grasp shown was on the object where it stood
  placeObjectWidget();
  requestRender();
}

void SceneView::setObjectWidgetEnabled(bool enabled)
{
  objectWidgetWanted_ = enabled;
  placeObjectWidget();
  render();
}

void SceneView::placeObjectWidget()
{
  const std::optional<ObjectModel>& object = doc_->workspace().object;
  if (!objectWidgetWanted_ || !object)
  {
    objectWidget_->setEnabled(false);
    return;
  }
  if (!objectWidget_->interacting())
  {
    objectWidget_->setMesh(object->mesh);
    objectWidget_->setObjectPose(object->pose);
  }
  objectWidget_->setEnabled(true);
}

Eigen::Isometry3d SceneView::draggedObjectPose(const Eigen::Isometry3d& pose) const
{
  return keepOnSupport_ && dragRest_ >= 0 ? doc_->settledPose(pose, dragRest_) : pose;
}

void SceneView::onPostureChanged()
{
  showPosture(*scene_, doc_->workspace(), doc_->posture());
  showSelectedGrc();
  placePalmTarget();
  requestRender();
}

void SceneView::showSelectedGrc()
{
  const HandDescription* hand = doc_->hand();
  const int sel = doc_->selectedStyle();
  if (!hand || sel < 0 || hand->palmLinkIndex < 0 ||
    doc_->posture().size() != doc_->workspace().robot->dof())
  {
    scene_->setGrcs({});
    box_->setEnabled(false);
    return;
  }
  const GraspStyle& s = hand->styles[sel];
  showGrcs(*scene_, doc_->workspace(), doc_->posture(), { s.id }, ghost_ ? &*ghost_ : nullptr);
  if (!box_->interacting())
  {
    const Eigen::Isometry3d palm =
      linkPose(*doc_->workspace().robot, doc_->posture(), hand->palmLinkIndex);
    box_->setBox(palm * s.grc.pose(), s.grc.edges);
  }
  box_->setEnabled(scene_->layerVisible(Layer::Grcs));
}

void SceneView::onWidgetMoved(const Eigen::Isometry3d& pose, const Eigen::Vector3d& edges)
{
  const HandDescription* hand = doc_->hand();
  const int sel = doc_->selectedStyle();
  if (!hand || sel < 0)
    return;
  const Eigen::Isometry3d palm =
    linkPose(*doc_->workspace().robot, doc_->posture(), hand->palmLinkIndex);
  const Eigen::Isometry3d local = palm.inverse() * pose; // the GRC in the palm frame
  std::vector<GraspStyle> styles = hand->styles;
  GraspRectangularConvex& grc = styles[sel].grc;
  // Keep the values the widget did not change exactly as they were (no rounding noise).
  if ((local.translation() - grc.position).norm() > 1e-9)
    grc.position = local.translation();
  if ((local.linear() - grc.rotation()).norm() > 1e-9)
    grc.rpy = rpyFromRotation(local.linear());
  if ((edges - grc.edges).norm() > 1e-9)
    grc.edges = edges;
  try
  {
    doc_->editStyles(std::move(styles), QString("Drag GRC (style %1)").arg(hand->styles[sel].id),
      QString("style%1:widget").arg(sel));
  }
  catch (const std::exception& e)
  {
    emit message(QString("GRC not changed: %1").arg(e.what()));
  }
}

void SceneView::setGhostGrc(const std::optional<GraspRectangularConvex>& grc)
{
  ghost_ = grc;
  showSelectedGrc();
  requestRender();
}

void SceneView::setPalmTargetEnabled(bool enabled)
{
  targetWanted_ = enabled;
  placePalmTarget();
  render();
}

void SceneView::placePalmTarget()
{
  const HandDescription* hand = doc_->hand();
  const bool usable = targetWanted_ && hand && hand->palmLinkIndex >= 0 && doc_->hasWorkspace() &&
    doc_->posture().size() == doc_->workspace().robot->dof();
  if (!usable)
  {
    target_->setEnabled(false);
    return;
  }
  if (!target_->interacting())
  {
    target_->setPose(linkPose(*doc_->workspace().robot, doc_->posture(), hand->palmLinkIndex));
    target_->setUnreachable(false);
  }
  target_->setEnabled(true);
}

void SceneView::onPalmTargetMoved(const Eigen::Isometry3d& pose)
{
  const HandDescription* hand = doc_->hand();
  if (!hand || hand->palmLinkIndex < 0 || !doc_->hasWorkspace())
    return;
  const RobotModel& robot = *doc_->workspace().robot;
  IkRequest request;
  request.tipLink = hand->palmLinkIndex;
  request.target = pose;
  for (int v : hand->arm.variables)
    if (!robot.joint(robot.variableJoint(v)).isMimic())
      request.variables.push_back(v);
  // From the posture shown, without random restarts: the arm follows the drag continuously.
  request.restarts = 0;
  request.maxIterations = 200;
  Random rng(1);
  IkResult ik = solveIk(robot, doc_->posture(), request, rng);
  if (!ik.success)
  {
    // Stuck (e.g. the stretched arm, a singularity): core's random restarts, which may change the
    // arm's configuration.
    request.restarts = 8;
    ik = solveIk(robot, doc_->posture(), request, rng);
  }
  const bool wasUnreachable = target_->unreachable();
  target_->setUnreachable(!ik.success);
  if (!ik.success)
  {
    if (!wasUnreachable) // once per failure, not for every move of the mouse
      emit message(QString(
        "Palm target out of reach: the arm IK failed (%1 mm, %2 deg off); the posture stays")
                     .arg(ik.positionError * 1000, 0, 'f', 1)
                     .arg(ik.orientationError * 180 / M_PI, 0, 'f', 1));
    requestRender();
    return;
  }
  doc_->setPosture(ik.q); // shown during the drag; recorded as one edit when it ends
}

void SceneView::onPalmTargetEnded(const Eigen::Isometry3d& pose)
{
  const bool failed = target_->unreachable();
  doc_->commitPosture(dragStart_, "Move palm target (IK)");
  if (failed)
  {
    // Leave the target where the user wanted it, in red, until the posture changes.
    target_->setPose(pose);
    target_->setUnreachable(true);
  }
  else
    placePalmTarget();
  requestRender();
}

bool SceneView::eventFilter(QObject* watched, QEvent* event)
{
  if (watched == window_)
  {
    const QEvent::Type type = event->type();
    if (type == QEvent::DragEnter || type == QEvent::DragMove || type == QEvent::DragLeave ||
      type == QEvent::Drop)
    {
      // Files dropped on the view: to the widgets around it (the main window opens them). Not to
      // the container, which hands drag events back to its window. The container fills this
      // widget, so the positions carry over.
      QApplication::sendEvent(this, event);
      return true;
    }
    if (event->type() == QEvent::MouseButtonPress)
    {
      auto* e = static_cast<QMouseEvent*>(event);
      pressed_ = e->button() == Qt::LeftButton;
      pressPos_ = e->pos();
    }
    else if (event->type() == QEvent::MouseButtonRelease && pressed_)
    {
      auto* e = static_cast<QMouseEvent*>(event);
      pressed_ = false;
      // A click, not the end of an orbit or a widget drag.
      if (e->button() == Qt::LeftButton && (e->pos() - pressPos_).manhattanLength() <= 3 &&
        !box_->interacting() && !target_->interacting())
        pickAt(e->pos());
    }
  }
  return QWidget::eventFilter(watched, event);
}

PickResult SceneView::pickAt(const QPoint& pos)
{
  const double ratio = window_->devicePixelRatio();
  const PickResult r = scene_->pick(pos.x() * ratio, (window_->height() - 1 - pos.y()) * ratio);
  emit picked(r);
  return r;
}

void SceneView::setCamera(CameraPreset preset)
{
  const HandDescription* hand = doc_->hand();
  if (preset == CameraPreset::Hand && hand && doc_->hasWorkspace() &&
    doc_->posture().size() == doc_->workspace().robot->dof())
  {
    // The palm, the fingers and the selected style's GRC (core's handBounds).
    const int sel = doc_->selectedStyle();
    const GraspStyle* style =
      sel >= 0 && sel < static_cast<int>(hand->styles.size()) ? &hand->styles[sel] : nullptr;
    scene_->frameBox(handBounds(*doc_->workspace().robot, *hand, doc_->posture(), style));
  }
  else
    scene_->setCamera(preset);
  render();
}

void SceneView::setLayerVisible(Layer layer, bool visible)
{
  scene_->setLayerVisible(layer, visible);
  if (layer == Layer::Grcs)
    box_->setEnabled(visible && doc_->selectedStyle() >= 0);
  render();
}

void SceneView::requestRender()
{
  if (renderPending_)
    return;
  renderPending_ = true;
  QTimer::singleShot(0, this,
    [this]
    {
      if (renderPending_)
        render();
    });
}

void SceneView::setMultiSamples(int samples)
{
  multiSamples_ = std::max(samples, 0);
  if (!moving() || smoothWhileMoving_)
    window_->renderWindow()->SetMultiSamples(multiSamples_);
  render();
}

int SceneView::multiSamples() const
{
  // After a render VTK has lowered the window's value to the context's limit.
  if (moving() && !smoothWhileMoving_)
    return multiSamples_;
  return window_->renderWindow()->GetMultiSamples();
}

void SceneView::setSmoothWhileMoving(bool on)
{
  smoothWhileMoving_ = on;
}

void SceneView::setMoving(Motion what, bool moving)
{
  const int bit = static_cast<int>(what);
  const int before = motions_;
  motions_ = moving ? (motions_ | bit) : (motions_ & ~bit);
  if (motions_ != 0)
  {
    stillTimer_->stop();
    if (!smoothWhileMoving_)
      window_->renderWindow()->SetMultiSamples(0);
  }
  else if (before != 0)
    stillTimer_->start(); // the still frame, unless something moves again first
}

bool SceneView::loading() const
{
  return reveal_->running();
}

bool SceneView::moving() const
{
  return motions_ != 0 || stillTimer_->isActive();
}

void SceneView::renderStep(Motion what)
{
  const bool alreadyMoving = (motions_ & static_cast<int>(what)) != 0;
  if (!alreadyMoving)
    setMoving(what, true);
  render();
  if (!alreadyMoving)
    setMoving(what, false); // the still frame follows
}

void SceneView::render()
{
  renderPending_ = false;
  window_->renderWindow()->Render();
  window_->update();
}

QImage SceneView::frameImage()
{
  reveal_->finishNow();
  render();
  return frameOf(window_->renderWindow());
}

bool SceneView::grab(const QString& file, QString* error)
{
  reveal_->finishNow();
  render();
  const RgbImage frame = captureWindow(window_->renderWindow()); // the frame just drawn
  if (frame.width <= 0 || !writePng(file.toLocal8Bit().constData(), frame, nullptr))
  {
    if (error)
      *error = "cannot write " + file;
    return false;
  }
  return true;
}

} // namespace graspbox::ui
