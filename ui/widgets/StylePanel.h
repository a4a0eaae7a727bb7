#pragma once
// The grasp style editor: the hand's styles as a list (add, duplicate, delete, rename by editing an
// item), and fields for the selected style's id, name, type, m_max, fingers and GRC (position p_r
// in mm, orientation R_r as roll/pitch/yaw in degrees, edges e_r in mm, approach face d_r). Every
// change is an undoable edit of the Document; core checks it (resolveHandDescription) and its
// reason is shown when it rejects the edit.
#include <QWidget>

#include <array>
#include <functional>
#include <vector>

class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QLineEdit;
class QListWidget;
class QPushButton;
class QSpinBox;
class QVBoxLayout;

namespace graspbox
{
struct GraspStyle;
}

namespace graspbox::ui
{

class Document;

class StylePanel : public QWidget
{
  Q_OBJECT
public:
  /// The editor of `doc`'s styles; follows its hand and selected style.
  StylePanel(Document* doc, QWidget* parent = nullptr);

  /// The text of the last rejected edit ("" after an accepted one).
  QString errorText() const;

public slots:
  /// Adds a style (next free id, all fingers, the current hand posture as reference posture, a
  /// 5 cm GRC approached along +z) after the selected one and selects it.
  void addStyle();
  /// Copies the selected style under the next free id, after it, and selects the copy.
  void duplicateStyle();
  /// Deletes the selected style.
  void deleteStyle();
  /// The reachability view's legend and counts (ReachabilityOverlay::updated).
  void setReachabilitySummary(const QString& text);

signals:
  /// "View hand" was pressed: the window frames the hand and the selected style's GRC.
  void viewHandRequested();
  /// "Reachability" was switched on or off.
  void reachabilityToggled(bool on);

private:
  void buildStyleList(QVBoxLayout* layout);
  void buildFields(QVBoxLayout* layout);
  void connectEdits();
  void rebuild();
  void refreshFields();
  /// Applies `change` to a copy of the selected style and submits the styles as one edit.
  void edit(
    const QString& text, const QString& mergeKey, const std::function<void(GraspStyle&)>& change);
  void submit(
    std::vector<GraspStyle> styles, const QString& text, const QString& mergeKey, int select);
  int nextFreeId() const;

  Document* doc_;
  QListWidget* list_;
  QPushButton* add_;
  QPushButton* duplicate_;
  QPushButton* delete_;
  QPushButton* viewHand_;
  QLabel* reachability_ = nullptr;
  QWidget* fields_;
  QSpinBox* id_;
  QLineEdit* name_;
  QComboBox* type_;
  QDoubleSpinBox* mass_;
  QListWidget* fingers_;
  std::array<QDoubleSpinBox*, 3> position_{};
  std::array<QDoubleSpinBox*, 3> rpy_{};
  std::array<QDoubleSpinBox*, 3> edges_{};
  QComboBox* approach_;
  QLabel* error_;
  bool updating_ = false;
};

} // namespace graspbox::ui
