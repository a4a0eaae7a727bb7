#include "widgets/PosturePanel.h"

#include "widgets/Document.h"
#include "widgets/ErrorLabel.h"

#include <QCheckBox>
#include <QDoubleSpinBox>
#include <QGridLayout>
#include <QLabel>
#include <QPushButton>
#include <QScrollArea>
#include <QSignalBlocker>
#include <QSlider>
#include <QVBoxLayout>

#include <cmath>

namespace graspbox::ui
{

namespace
{
constexpr int kSliderSteps = 1000;
}

PosturePanel::PosturePanel(Document* doc, QWidget* parent)
  : QWidget(parent)
  , doc_(doc)
{
  auto* outer = new QVBoxLayout(this);
  outer->setContentsMargins(2, 2, 2, 2);
  auto* scroll = new QScrollArea(this);
  scroll->setWidgetResizable(true);
  content_ = new QWidget(scroll);
  rows_ = new QVBoxLayout(content_);
  scroll->setWidget(content_);
  outer->addWidget(scroll);
  auto* target = new QCheckBox("Palm target (drag it in the view: the arm follows by IK)", this);
  target->setObjectName("palmTargetCheck");
  target->setToolTip(
    "A box at the palm: drag its centre handle (or anywhere with the middle button) to move it, "
    "a face to turn it; the arm joints follow through core's IK. Red: out of reach.");
  outer->addWidget(target);
  connect(target, &QCheckBox::toggled, this, &PosturePanel::palmTargetToggled);
  applyButton_ = new QPushButton("Apply as reference posture of the selected style", this);
  applyButton_->setObjectName("applyPostureButton");
  applyButton_->setEnabled(false);
  applyButton_->setToolTip(
    "Sets the selected grasp style's reference posture to the hand joints shown (undoable)");
  outer->addWidget(applyButton_);
  error_ = makeErrorLabel(this, "postureError");
  outer->addWidget(error_);
  connect(applyButton_, &QPushButton::clicked, this,
    [this]
    {
      try
      {
        doc_->applyPostureToStyle(doc_->selectedStyle());
        error_->hide();
      }
      catch (const std::exception& e)
      {
        error_->setText(e.what());
        error_->show();
      }
    });
  connect(doc_, &Document::selectedStyleChanged, this,
    [this](int index)
    {
      applyButton_->setEnabled(index >= 0);
      if (index >= 0 && doc_->hand())
        applyButton_->setText(
          QString("Apply as reference posture of style %1").arg(doc_->hand()->styles[index].id));
      else
        applyButton_->setText("Apply as reference posture of the selected style");
    });
  connect(doc_, &Document::workspaceChanged, this, &PosturePanel::rebuild);
  connect(doc_, &Document::postureChanged, this, &PosturePanel::refresh);
}

QSlider* PosturePanel::slider(int v) const
{
  return v >= 0 && v < static_cast<int>(rowsByVariable_.size()) ? rowsByVariable_[v].slider
                                                                : nullptr;
}

QDoubleSpinBox* PosturePanel::spinBox(int v) const
{
  return v >= 0 && v < static_cast<int>(rowsByVariable_.size()) ? rowsByVariable_[v].spin : nullptr;
}

void PosturePanel::rebuild()
{
  rowsByVariable_.clear();
  QWidget* grid = new QWidget(content_);
  auto* g = new QGridLayout(grid);
  g->setContentsMargins(0, 0, 0, 0);
  while (QLayoutItem* item = rows_->takeAt(0))
  {
    delete item->widget();
    delete item;
  }
  rows_->addWidget(grid);
  rows_->addStretch(1);
  if (!doc_->hasWorkspace())
    return;
  const RobotModel& robot = *doc_->workspace().robot;
  for (int v = 0; v < robot.dof(); ++v)
  {
    const Joint& j = robot.joint(robot.variableJoint(v));
    const bool prismatic = j.type == JointType::Prismatic;
    const double scale = prismatic ? 1000.0 : 180.0 / M_PI;
    const double lo = j.type == JointType::Continuous ? -M_PI : j.lower;
    const double hi = j.type == JointType::Continuous ? M_PI : j.upper;
    auto* label = new QLabel(QString::fromStdString(j.name), grid);
    auto* slider = new QSlider(Qt::Horizontal, grid);
    slider->setRange(0, kSliderSteps);
    slider->setObjectName(QString::fromStdString("slider_" + j.name));
    auto* spin = new QDoubleSpinBox(grid);
    spin->setObjectName(QString::fromStdString("spin_" + j.name));
    spin->setRange(lo * scale, hi * scale);
    spin->setDecimals(prismatic ? 1 : 1);
    spin->setSuffix(prismatic ? " mm" : QString::fromUtf8(" \u00b0"));
    spin->setKeyboardTracking(false);
    if (j.isMimic())
    {
      slider->setEnabled(false);
      spin->setEnabled(false);
      label->setToolTip(
        QString("follows %1").arg(QString::fromStdString(robot.joint(j.mimicJoint).name)));
    }
    g->addWidget(label, v, 0);
    g->addWidget(slider, v, 1);
    g->addWidget(spin, v, 2);
    rowsByVariable_.push_back({ slider, spin, scale });
    connect(slider, &QSlider::valueChanged, this,
      [this, v, lo, hi, scale](int s)
      {
        if (!updating_)
          setVariableFromUi(v, (lo + (hi - lo) * s / kSliderSteps) * scale);
      });
    connect(spin, qOverload<double>(&QDoubleSpinBox::valueChanged), this,
      [this, v](double d)
      {
        if (!updating_)
          setVariableFromUi(v, d);
      });
  }
  refresh();
}

void PosturePanel::refresh()
{
  if (!doc_->hasWorkspace())
    return;
  const RobotModel& robot = *doc_->workspace().robot;
  const Eigen::VectorXd& q = doc_->posture();
  updating_ = true;
  for (int v = 0; v < static_cast<int>(rowsByVariable_.size()) && v < q.size(); ++v)
  {
    const Joint& j = robot.joint(robot.variableJoint(v));
    const double lo = j.type == JointType::Continuous ? -M_PI : j.lower;
    const double hi = j.type == JointType::Continuous ? M_PI : j.upper;
    const Row& r = rowsByVariable_[v];
    r.spin->setValue(q[v] * r.scale);
    const double t = hi > lo ? (q[v] - lo) / (hi - lo) : 0.0;
    r.slider->setValue(static_cast<int>(std::lround(t * kSliderSteps)));
  }
  updating_ = false;
}

void PosturePanel::setVariableFromUi(int v, double displayValue)
{
  if (v >= doc_->posture().size())
    return;
  doc_->moveJoint(v, displayValue / rowsByVariable_[v].scale);
}

} // namespace graspbox::ui
