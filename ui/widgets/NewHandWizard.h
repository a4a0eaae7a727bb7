#pragma once
// File > New Hand...: a wizard from URDFs to a first hand description, calling core for every
// step (the window never re-implements them): the robot (one URDF, or an arm URDF and a hand URDF
// with the mount's parent link from a list, its transform and the arm base's pose in fields;
// core's loadWorkspace composes them on a worker thread, the window's thread staying free), the
// palm link from the robot's links and the style kinds to start with (core's startHand, as
// `graspbox-cli hand init`), then what core found (fingers, contact links, closing joints and
// signs) in an editable table checked by core's resolveHandDescription. A step core refuses shows
// core's one-line reason beside its fields and keeps what the user entered. Beside the pages a
// HandPreview shows the robot, the palm link and the selected finger highlighted; a click on a
// link picks the palm. The result (request() and hand()) is opened by the window as an unsaved
// workspace (MainWindow::openNewHand, core's part on a worker thread too).
#include "hand/HandDescription.h"
#include "planner/Workspace.h"

#include <QWizard>

#include <memory>
#include <optional>

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QLineEdit;
class QListWidget;
class QPlainTextEdit;
class QRadioButton;
class QTableWidget;
class QThread;

namespace graspbox::ui
{

class HandPreview;

class NewHandWizard : public QWizard
{
  Q_OBJECT
public:
  enum Page
  {
    RobotPage,
    PalmPage,
    FingersPage
  };
  explicit NewHandWizard(QWidget* parent = nullptr);
  ~NewHandWizard() override;

  /// The robot as the user composed it (robotFile, armFile, mount, basePose), valid after the
  /// first page.
  const WorkspaceRequest& request() const
  {
    return request_;
  }
  /// The hand description with the user's edits, valid after the last page (resolved against the
  /// robot).
  const HandDescription& hand() const
  {
    return hand_;
  }
  /// The robot loaded for the first page (composed, floated when the hand has no arm joints).
  const std::shared_ptr<const RobotModel>& robot() const
  {
    return robot_;
  }
  /// The reason core gave on the current page ("" when none).
  QString errorText() const;

  // The fields, for tests and for the window's own defaults.
  void setSingleUrdf(const QString& urdf);
  void setComposed(const QString& arm, const QString& hand, const QString& mountLink,
    const Eigen::Vector3d& mountXyz, const Eigen::Vector3d& mountRpyDeg,
    const Eigen::Vector3d& baseXyz = Eigen::Vector3d::Zero(),
    const Eigen::Vector3d& baseRpyDeg = Eigen::Vector3d::Zero());
  /// Selects the palm link by name; false when the robot has no such link.
  bool setPalmLink(const QString& link);
  void setStyleKinds(const QStringList& kinds);
  /// The fingers table (one row per finger: name, joints, contact links, closing joint, sign).
  QTableWidget* fingerTable() const
  {
    return fingers_;
  }
  /// The view of the robot beside the pages: the palm link and the selected finger highlighted,
  /// a click on a link selects it as the palm link (on the palm page).
  HandPreview* preview() const
  {
    return preview_;
  }

  bool validateCurrentPage() override;

  /// "Show in the view" on the robot page: core composes the robot from the fields on a worker
  /// thread and the view then shows it with the mount widget around the hand; dragging the widget
  /// writes the mount's transform into its fields. False when a field is missing (the reason
  /// beside the fields); core's refusal shows beside them once it is done (composing()).
  bool previewComposition();
  /// Core is composing the robot on a worker thread: the robot page's Next and "Show in the view"
  /// act when it is done; the window's thread stays free meanwhile.
  bool composing() const
  {
    return composer_ != nullptr || finishing_;
  }
  /// The mount's transform in its fields (parent frame).
  Eigen::Isometry3d mountTransform() const;

private:
  /// What to do once core has composed the robot: nothing more, show the mount widget, or go on
  /// to the palm page.
  enum class AfterComposing
  {
    Nothing,
    Show,
    Next
  };
  QWizardPage* buildRobotPage();
  QWizardPage* buildPalmPage();
  QWizardPage* buildFingersPage();
  void fillArmLinks();
  void fillPalmPage();
  void fillFingersPage();
  std::optional<WorkspaceRequest> requestFromFields();
  bool composedFromFields();
  bool startComposition(AfterComposing then);
  void takeComposition(
    std::shared_ptr<const RobotModel> robot, const QString& error, const WorkspaceRequest& request);
  void finishComposition();
  void showMountWidget();
  void takeMountDrag(const Eigen::Isometry3d& rootPose);
  bool startHand();
  bool applyTable();
  void showError(QLabel* label, const QString& text);
  void highlightPalm();
  void highlightFinger(int row);
  void takePickedLink(int link);

  QRadioButton* single_ = nullptr;
  QRadioButton* composed_ = nullptr;
  QLineEdit* robotFile_ = nullptr;
  QLineEdit* armFile_ = nullptr;
  QLineEdit* handFile_ = nullptr;
  QComboBox* mountLink_ = nullptr;
  QDoubleSpinBox* mount_[6] = {}; ///< x, y, z (m), roll, pitch, yaw (deg)
  QDoubleSpinBox* base_[6] = {};
  QLabel* robotError_ = nullptr;
  QLabel* robotBusy_ = nullptr;
  QListWidget* links_ = nullptr;
  QCheckBox* kinds_[4] = {}; ///< power, pinch, tripod, lateral
  QLabel* palmError_ = nullptr;
  QTableWidget* fingers_ = nullptr;
  QLabel* armInfo_ = nullptr;
  QPlainTextEdit* notes_ = nullptr;
  QLabel* fingersError_ = nullptr;
  HandPreview* preview_ = nullptr;

  WorkspaceRequest request_;
  std::shared_ptr<const RobotModel> robot_;
  QThread* composer_ = nullptr; ///< core composing `composing_` (loadWorkspace, the actors' data)
  WorkspaceRequest composing_;
  AfterComposing then_ = AfterComposing::Nothing;
  bool fieldsChanged_ = false; ///< composing_ is stale: compose again when it is done
  bool finishing_ = false;     ///< composed; afterComposing_ runs once the preview has drawn it
  AfterComposing afterComposing_ = AfterComposing::Nothing;
  HandDescription hand_;
  Eigen::Vector3d palmNormal_ = Eigen::Vector3d::UnitZ();
};

} // namespace graspbox::ui
