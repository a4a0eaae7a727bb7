#pragma once
// The path player: plans the approach path of the grasp selected in the planner panel (core's
// planGraspPath, paper Sec. V) on a worker thread, shows the roadmap (palm positions of its
// vertices, its edges) and the palm's path in the 3-D view, and plays or scrubs the trajectory on a
// time slider, naming the segment shown (approach, translate, close). Showing the path moves the
// robot but is not an edit (no undo entry). Selecting another grasp, a new grasp plan or another
// workspace drops the path (and one still being planned when it arrives).
#include "path/ApproachPlanner.h"

#include <Eigen/Core>
#include <QElapsedTimer>
#include <QString>
#include <QWidget>

#include <atomic>
#include <memory>
#include <vector>

class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QPushButton;
class QSlider;
class QThread;
class QTimer;

namespace graspbox::ui
{

class Document;
class PlannerPanel;
class SceneView;

/// The posture of a timed trajectory at time t (s): linear between the two points around t, the
/// first point before the start, the last after the end. Mimic joints are interpolated like the
/// others (they are linear in their leaders). Empty vector for an empty trajectory.
Eigen::VectorXd trajectoryPostureAt(const std::vector<TrajectoryPoint>& trajectory, double t);

/// The time (s) at which each of the result's segments ends on its trajectory: the first
/// trajectory point, after the previous segment's end, equal (1e-9) to the segment's last waypoint.
/// One entry per segment; empty when the result has no trajectory.
std::vector<double> segmentEndTimes(const PathResult& result);

/// Name of the segment shown at time t: the first segment whose end time is >= t ("" when none).
QString segmentAt(const PathResult& result, const std::vector<double>& endTimes, double t);

class PathPlayer : public QWidget
{
  Q_OBJECT
public:
  /// A player of the paths of `planner`'s grasps, drawn in `view`, moving `doc`'s posture.
  PathPlayer(Document* doc, SceneView* view, PlannerPanel* planner, QWidget* parent = nullptr);
  ~PathPlayer() override;

  /// True while the worker plans.
  bool running() const
  {
    return worker_ != nullptr;
  }
  /// The last path result (found or not), nullptr before the first one or after a new grasp plan.
  const PathResult* result() const
  {
    return result_.get();
  }
  /// The time shown (s).
  double time() const
  {
    return t_;
  }
  /// Duration of the trajectory (s), 0 without one.
  double duration() const;
  /// The name of the segment shown, "" when none.
  QString segment() const;
  bool playing() const;

public slots:
  /// Plans the path of the selected grasp, on a worker: from the workspace's initial posture, or
  /// with From set to "current posture" from the posture shown now.
  void planPath();
  /// Stops the path planner on the worker (PathRequest::cancelled): its result reads "cancelled".
  void cancel();
  /// Shows the trajectory at time t (s), clamped to [0, duration()].
  void setTime(double t);
  void play();
  void pause();

signals:
  /// The worker finished: found or not (status and reason shown in the panel).
  void pathFinished(bool found);
  /// An error (core threw): title and one-line message, for a dialog and the log.
  void failed(const QString& title, const QString& message);

private:
  void onFinished(std::shared_ptr<PathResult> result, QString error, int generation);
  /// Drops the path shown (roadmap, slider, labels).
  void clear();
  /// clear(), and a path still being planned will be dropped when it arrives (its grasp is gone).
  void invalidate();
  void updateEnabled();
  void tick();

  Document* doc_;
  SceneView* view_;
  PlannerPanel* planner_;
  QComboBox* algorithm_;
  QDoubleSpinBox* timeLimit_;
  QComboBox* from_; ///< initial posture (0) or current posture (1)
  QPushButton* planButton_;
  QPushButton* cancelButton_;
  QLabel* status_;
  QSlider* slider_;
  QPushButton* playButton_;
  QComboBox* speed_;
  QLabel* segmentLabel_;
  QLabel* timeLabel_;
  QTimer* timer_;
  QElapsedTimer clock_;
  QThread* worker_ = nullptr;
  std::shared_ptr<std::atomic<bool>> cancelFlag_; ///< the running worker's cancel request
  std::shared_ptr<PathResult> result_;
  std::vector<double> ends_;
  double t_ = 0.0;
  bool updating_ = false;
  int generation_ = 0; ///< counts invalidate(): a worker's result of an older one is dropped
};

} // namespace graspbox::ui
