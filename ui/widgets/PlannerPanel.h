#pragma once
// The planner panel: seed, sample budget and style override; Plan runs the grasp search of core
// on a worker thread (the window stays responsive; Cancel stops it); the result shows the
// style-selection table, the grasps found and their verdicts; the search stepper walks through the
// traced events (first, previous, next, last, a slider), showing each event's posture, contacts
// and test values in the 3-D view, with a plot of the ellipsoid value n - f per test
// (EllipsoidPlot).
#include "planner/GraspPlanner.h"

#include <QWidget>

#include <atomic>
#include <memory>

class QLabel;
class QPushButton;
class QSlider;
class QSpinBox;
class QComboBox;
class QCheckBox;
class QFormLayout;
class QVBoxLayout;
class QTableWidget;
class QPlainTextEdit;
class QProgressBar;
class QThread;
class QTimer;
class QDoubleSpinBox;

namespace graspbox::ui
{

class Document;
class EllipsoidPlot;
class SceneView;

class PlannerPanel : public QWidget
{
  Q_OBJECT
public:
  PlannerPanel(Document* doc, SceneView* view, QWidget* parent = nullptr);
  ~PlannerPanel() override;

  bool running() const
  {
    return worker_ != nullptr;
  }
  const PlanResult* result() const
  {
    return result_.get();
  }
  /// Whether the stepper is playing (advancing one event per 1 / speed seconds).
  bool playing() const;
  /// Index of the event shown by the stepper, -1 when none.
  int currentEvent() const
  {
    return event_;
  }
  /// The grasp selected in the grasp table, nullptr when none.
  const Grasp* selectedGrasp() const;
  /// The value of the seed box (the user's one seed, also used for the path planner).
  std::uint64_t seed() const;

public slots:
  void plan();
  void cancel();
  void showEvent(int index);
  /// Play the traced events from the current one at playSpeed() events per second, stopping at
  /// the last; pause when playing.
  void togglePlay();

signals:
  void planFinished(bool found);
  /// A grasp of the result was selected (index into result()->search.grasps) and is shown.
  void graspSelected(int index);

private:
  void onFinished(std::shared_ptr<PlanResult> result, QString error);
  void showGrasp(int index);

  Document* doc_;
  SceneView* view_;
  QSpinBox* seed_;
  QSpinBox* samples_;
  QComboBox* style_;
  /// The palm-contact and ellipsoid-gating check boxes.
  void addSearchOptions(QFormLayout* form);
  void addResultTables(QVBoxLayout* layout);
  void addStepper(QVBoxLayout* layout);
  QCheckBox* palm_;
  QCheckBox* prefilter_;
  QPushButton* planButton_;
  QPushButton* cancelButton_;
  QProgressBar* progress_;
  QTableWidget* styles_;
  QTableWidget* grasps_;
  QComboBox* wrench_; ///< the wrench view's subspace: force or torque
  QSlider* stepper_;
  QPushButton* playButton_;
  QDoubleSpinBox* speed_; ///< events per second while playing
  QTimer* playTimer_;
  QLabel* eventLabel_;
  EllipsoidPlot* plot_;                         ///< n - f per ellipsoid test, δ_f marked
  double deltaF_ = ClosureParameters{}.delta_f; ///< δ_f of the last plan
  QPlainTextEdit* summary_;
  QThread* worker_ = nullptr;
  std::shared_ptr<std::atomic<bool>> cancelFlag_;
  std::shared_ptr<PlanResult> result_;
  int event_ = -1;
};

} // namespace graspbox::ui
