#pragma once
// The posture editor: a slider and a spin box (degrees, or millimetres for prismatic joints) per
// movable joint, within its limits. Mimic joints are shown, follow their leader, and cannot be
// edited. Every move is an undoable edit of the Document (consecutive moves of one joint merge);
// a button applies the hand joints as the reference posture of the selected grasp style.
#include <QWidget>

#include <vector>

class QSlider;
class QDoubleSpinBox;
class QVBoxLayout;
class QLabel;
class QPushButton;
class QCheckBox;

namespace graspbox::ui
{

class Document;

class PosturePanel : public QWidget
{
  Q_OBJECT
public:
  PosturePanel(Document* doc, QWidget* parent = nullptr);
  /// The slider of variable v (nullptr when out of range), for tests and shortcuts.
  QSlider* slider(int variable) const;
  QDoubleSpinBox* spinBox(int variable) const;

signals:
  /// The "Palm target" box was checked or unchecked: show or hide the IK target in the view.
  void palmTargetToggled(bool on);

private:
  void rebuild();
  void refresh();
  void setVariableFromUi(int variable, double displayValue);

  Document* doc_;
  QVBoxLayout* rows_ = nullptr;
  QWidget* content_ = nullptr;
  QPushButton* applyButton_ = nullptr;
  QLabel* error_ = nullptr;
  struct Row
  {
    QSlider* slider;
    QDoubleSpinBox* spin;
    double scale; ///< display units per joint unit
  };
  std::vector<Row> rowsByVariable_;
  bool updating_ = false;
};

} // namespace graspbox::ui
