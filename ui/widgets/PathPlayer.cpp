#include "widgets/PathPlayer.h"

#include "model/Kinematics.h"
#include "planner/MotionPlanner.h"
#include "scene/GraspScene.h"
#include "widgets/Document.h"
#include "widgets/PlannerPanel.h"
#include "widgets/SceneView.h"

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QSignalBlocker>
#include <QSlider>
#include <QThread>
#include <QTimer>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>

namespace graspbox::ui
{

namespace
{
constexpr int kSliderStepsPerSecond = 1000; ///< the time slider's resolution: 1 ms
constexpr int kFrameMs = 33;                ///< the player's frame interval while playing
} // namespace

Eigen::VectorXd trajectoryPostureAt(const std::vector<TrajectoryPoint>& trajectory, double t)
{
  if (trajectory.empty())
    return {};
  if (!(t > trajectory.front().t))
    return trajectory.front().q;
  if (t >= trajectory.back().t)
    return trajectory.back().q;
  // The first point at or after t; t lies in (prev.t, next.t].
  const auto next = std::lower_bound(trajectory.begin(), trajectory.end(), t,
    [](const TrajectoryPoint& p, double value) { return p.t < value; });
  const auto prev = next - 1;
  const double span = next->t - prev->t;
  const double a = span > 0 ? (t - prev->t) / span : 1.0;
  return (1.0 - a) * prev->q + a * next->q;
}

std::vector<double> segmentEndTimes(const PathResult& result)
{
  std::vector<double> ends;
  if (result.trajectory.empty())
    return ends;
  std::size_t from = 0;
  for (const PathSegment& s : result.segments)
  {
    if (s.waypoints.empty())
    {
      ends.push_back(result.trajectory[from].t);
      continue;
    }
    const Eigen::VectorXd& last = s.waypoints.back();
    std::size_t k = from;
    while (k < result.trajectory.size() &&
      !(result.trajectory[k].q.size() == last.size() &&
        (result.trajectory[k].q - last).cwiseAbs().maxCoeff() <= 1e-9))
      ++k;
    if (k == result.trajectory.size())
      k = result.trajectory.size() -
        1; // not found (cannot happen for core's trajectories): to the end
    ends.push_back(result.trajectory[k].t);
    from = k;
  }
  return ends;
}

QString segmentAt(const PathResult& result, const std::vector<double>& endTimes, double t)
{
  for (std::size_t i = 0; i < endTimes.size() && i < result.segments.size(); ++i)
    if (t <= endTimes[i])
      return QString::fromStdString(result.segments[i].name);
  return result.segments.empty() || endTimes.empty()
    ? QString()
    : QString::fromStdString(result.segments.back().name);
}

PathPlayer::PathPlayer(Document* doc, SceneView* view, PlannerPanel* planner, QWidget* parent)
  : QWidget(parent)
  , doc_(doc)
  , view_(view)
  , planner_(planner)
{
  auto* layout = new QVBoxLayout(this);
  auto* form = new QFormLayout;
  algorithm_ = new QComboBox(this);
  algorithm_->setObjectName("pathPlanner");
  for (auto p :
    { PathRequest::Planner::PRM, PathRequest::Planner::LazyPRM, PathRequest::Planner::RRTConnect })
    algorithm_->addItem(plannerName(p), static_cast<int>(p));
  algorithm_->setToolTip(
    "Planner of the approach segment when the straight line is blocked (the paper uses a PRM)");
  timeLimit_ = new QDoubleSpinBox(this);
  timeLimit_->setObjectName("pathTimeLimit");
  timeLimit_->setRange(0.1, 600.0);
  timeLimit_->setDecimals(1);
  timeLimit_->setValue(5.0);
  timeLimit_->setSuffix(" s");
  from_ = new QComboBox(this);
  from_->setObjectName("pathFrom");
  from_->addItem("initial posture", 0);
  from_->addItem("current posture", 1);
  from_->setToolTip("Where the path starts: the scene's initial posture, or the posture shown "
                    "when Plan path is pressed (set it with the posture panel or the palm target "
                    "after selecting the grasp)");
  form->addRow("Planner", algorithm_);
  form->addRow("Time limit", timeLimit_);
  form->addRow("From", from_);
  layout->addLayout(form);
  planButton_ = new QPushButton("Plan path", this);
  planButton_->setObjectName("planPathButton");
  planButton_->setToolTip(
    "Plans the approach path (Sec. V) of the grasp selected in the planner panel, "
    "from the posture chosen in From");
  cancelButton_ = new QPushButton("Cancel", this);
  cancelButton_->setObjectName("cancelPathButton");
  cancelButton_->setToolTip("Stops the path planner (the result then reads \"cancelled\")");
  auto* planRow = new QHBoxLayout;
  planRow->addWidget(planButton_, 1);
  planRow->addWidget(cancelButton_);
  layout->addLayout(planRow);
  status_ = new QLabel("Select a grasp in the planner panel, then plan its path.", this);
  status_->setObjectName("pathStatus");
  status_->setWordWrap(true);
  layout->addWidget(status_);

  slider_ = new QSlider(Qt::Horizontal, this);
  slider_->setObjectName("pathTime");
  slider_->setRange(0, 0);
  layout->addWidget(slider_);
  auto* controls = new QHBoxLayout;
  playButton_ = new QPushButton("Play", this);
  playButton_->setObjectName("pathPlay");
  speed_ = new QComboBox(this);
  speed_->setObjectName("pathSpeed");
  for (double s : { 0.25, 0.5, 1.0, 2.0, 4.0 })
    speed_->addItem(QString("%1x").arg(s), s);
  speed_->setCurrentIndex(2);
  timeLabel_ = new QLabel(this);
  timeLabel_->setObjectName("pathTimeLabel");
  controls->addWidget(playButton_);
  controls->addWidget(new QLabel("Speed", this));
  controls->addWidget(speed_);
  controls->addWidget(timeLabel_, 1);
  layout->addLayout(controls);
  segmentLabel_ = new QLabel(this);
  segmentLabel_->setObjectName("pathSegment");
  layout->addWidget(segmentLabel_);
  layout->addStretch(1);

  timer_ = new QTimer(this);
  timer_->setInterval(kFrameMs);
  connect(timer_, &QTimer::timeout, this, &PathPlayer::tick);
  connect(planButton_, &QPushButton::clicked, this, &PathPlayer::planPath);
  connect(cancelButton_, &QPushButton::clicked, this, &PathPlayer::cancel);
  connect(playButton_, &QPushButton::clicked, this, [this] { playing() ? pause() : play(); });
  connect(slider_, &QSlider::valueChanged, this,
    [this](int v)
    {
      if (!updating_)
        setTime(static_cast<double>(v) / kSliderStepsPerSecond);
    });
  // Scrubbing is a moving sequence of frames, like playing.
  connect(slider_, &QSlider::sliderPressed, this,
    [this] { view_->setMoving(SceneView::Motion::Path, true); });
  connect(slider_, &QSlider::sliderReleased, this,
    [this] { view_->setMoving(SceneView::Motion::Path, playing()); });
  // Another grasp selected: the path shown (or being planned) is not its path.
  connect(planner_, &PlannerPanel::graspSelected, this, &PathPlayer::invalidate);
  connect(planner_, &PlannerPanel::planFinished, this, &PathPlayer::invalidate);
  connect(doc_, &Document::workspaceChanged, this, &PathPlayer::invalidate);
  clear();
}

PathPlayer::~PathPlayer()
{
  if (worker_)
  {
    cancel();
    worker_->wait();
    delete worker_;
  }
}

void PathPlayer::cancel()
{
  if (cancelFlag_)
    *cancelFlag_ = true;
}

double PathPlayer::duration() const
{
  return result_ && !result_->trajectory.empty() ? result_->trajectory.back().t : 0.0;
}

QString PathPlayer::segment() const
{
  return result_ ? segmentAt(*result_, ends_, t_) : QString();
}

bool PathPlayer::playing() const
{
  return timer_->isActive();
}

void PathPlayer::updateEnabled()
{
  planButton_->setEnabled(!worker_ && planner_->selectedGrasp() != nullptr);
  cancelButton_->setEnabled(worker_ != nullptr);
  const bool haveTrajectory = duration() > 0.0;
  slider_->setEnabled(haveTrajectory && !worker_);
  playButton_->setEnabled(haveTrajectory && !worker_);
}

void PathPlayer::clear()
{
  pause();
  result_.reset();
  ends_.clear();
  t_ = 0.0;
  {
    QSignalBlocker block(slider_);
    slider_->setRange(0, 0);
  }
  view_->scene().setRoadmap({}, {}, {});
  segmentLabel_->clear();
  timeLabel_->clear();
  if (!worker_)
    status_->setText("Select a grasp in the planner panel, then plan its path.");
  updateEnabled();
  view_->requestRender();
}

void PathPlayer::invalidate()
{
  ++generation_;
  cancel(); // a path still being planned is for a grasp no longer shown
  clear();
}

void PathPlayer::planPath()
{
  const Grasp* grasp = planner_->selectedGrasp();
  if (worker_ || !grasp || !doc_->hasWorkspace())
    return;
  pause();
  PathRequest request;
  request.planner = static_cast<PathRequest::Planner>(algorithm_->currentData().toInt());
  request.timeLimit = timeLimit_->value();
  request.seed = planner_->seed();
  cancelFlag_ = std::make_shared<std::atomic<bool>>(false);
  request.cancelled = [flag = cancelFlag_] { return flag->load(); };
  // The worker gets its own copies, so edits in the window cannot race with it.
  auto ws = std::make_shared<Workspace>(doc_->workspace());
  auto g = std::make_shared<Grasp>(*grasp);
  const Eigen::VectorXd start =
    from_->currentData().toInt() == 1 ? doc_->posture() : ws->initialPosture;
  status_->setText(QString("Planning the path (%1, at most %2 s)...")
                     .arg(algorithm_->currentText())
                     .arg(request.timeLimit));
  const int generation = generation_;
  worker_ = QThread::create(
    [this, ws, g, start, request, generation]
    {
      std::shared_ptr<PathResult> result;
      QString error;
      try
      {
        result = std::make_shared<PathResult>(planGraspPath(*ws, *g, start, request));
      }
      catch (const std::exception& e)
      {
        error = e.what();
      }
      QMetaObject::invokeMethod(
        this, [this, result, error, generation] { onFinished(result, error, generation); },
        Qt::QueuedConnection);
    });
  updateEnabled();
  worker_->start();
}

void PathPlayer::onFinished(std::shared_ptr<PathResult> result, QString error, int generation)
{
  if (worker_)
  {
    worker_->wait();
    worker_->deleteLater();
    worker_ = nullptr;
  }
  cancelFlag_.reset();
  clear();
  if (generation != generation_)
  {
    // Planned for a grasp (or workspace) that is no longer shown.
    status_->setText("The path planned was for a grasp no longer shown: dropped.");
    emit pathFinished(false);
    return;
  }
  if (!result)
  {
    status_->setText("Path planning failed: " + error);
    updateEnabled();
    emit failed("Path planning failed", error);
    emit pathFinished(false);
    return;
  }
  result_ = result;
  const Workspace& ws = doc_->workspace();
  const PathStats& st = result_->stats;
  QString text = QString("%1 (%2)").arg(
    pathStatusName(result_->status), QString::fromStdString(result_->planner));
  if (!result_->found())
    text += ": " + QString::fromStdString(result_->reason);
  else
    text += QString(": %1 trajectory points, %2 s")
              .arg(result_->trajectory.size())
              .arg(duration(), 0, 'f', 2);
  text += QString("\nroadmap %1 vertices, %2 edges; %3 ms")
            .arg(st.roadmapVertices)
            .arg(st.roadmapEdges)
            .arg(st.totalMs, 0, 'f', 0);
  status_->setText(text);

  // The roadmap's palm positions and edges, and the palm's path along the trajectory.
  std::vector<Eigen::Vector3d> palmPath;
  if (ws.hand && ws.hand->palmLinkIndex >= 0)
    for (const TrajectoryPoint& p : result_->trajectory)
      palmPath.push_back(linkPose(*ws.robot, p.q, ws.hand->palmLinkIndex).translation());
  view_->scene().setRoadmap(result_->roadmap.palmPositions, result_->roadmap.edges, palmPath);
  ends_ = segmentEndTimes(*result_);
  {
    QSignalBlocker block(slider_);
    slider_->setRange(0, static_cast<int>(std::ceil(duration() * kSliderStepsPerSecond)));
  }
  updateEnabled();
  if (result_->found())
    setTime(0.0);
  view_->render();
  emit pathFinished(result_->found());
}

void PathPlayer::setTime(double t)
{
  if (!result_ || result_->trajectory.empty())
    return;
  t_ = std::clamp(t, 0.0, duration());
  {
    updating_ = true;
    slider_->setValue(static_cast<int>(std::lround(t_ * kSliderStepsPerSecond)));
    updating_ = false;
  }
  doc_->setPosture(trajectoryPostureAt(result_->trajectory, t_)); // a view, not an edit
  // The segment shown: the first whose end is at or after t (segmentAt).
  int index = static_cast<int>(ends_.size()) - 1;
  for (int i = 0; i < static_cast<int>(ends_.size()); ++i)
    if (t_ <= ends_[i])
    {
      index = i;
      break;
    }
  if (index >= 0 && index < static_cast<int>(result_->segments.size()))
    segmentLabel_->setText(QString("Segment %1 of %2: %3 (%4 - %5 s)")
                             .arg(index + 1)
                             .arg(result_->segments.size())
                             .arg(QString::fromStdString(result_->segments[index].name))
                             .arg(index > 0 ? ends_[index - 1] : 0.0, 0, 'f', 2)
                             .arg(ends_[index], 0, 'f', 2));
  timeLabel_->setText(QString("%1 / %2 s").arg(t_, 0, 'f', 2).arg(duration(), 0, 'f', 2));
}

void PathPlayer::play()
{
  if (duration() <= 0.0)
    return;
  if (t_ >= duration())
    setTime(0.0);
  clock_.start();
  timer_->start();
  view_->setMoving(SceneView::Motion::Path, true);
  playButton_->setText("Pause");
}

void PathPlayer::pause()
{
  timer_->stop();
  view_->setMoving(SceneView::Motion::Path, false);
  playButton_->setText("Play");
}

void PathPlayer::tick()
{
  // Real time times the speed, whatever the frame rate.
  const double dt = clock_.restart() / 1000.0 * speed_->currentData().toDouble();
  setTime(t_ + dt);
  if (t_ >= duration())
    pause();
}

} // namespace graspbox::ui
