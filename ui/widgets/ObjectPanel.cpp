#include "widgets/ObjectPanel.h"

#include "geometry/Rpy.h"
#include "widgets/Document.h"
#include "widgets/ErrorLabel.h"
#include "widgets/SceneView.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFileInfo>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QSignalBlocker>
#include <QVBoxLayout>

#include <cmath>
#include <optional>

namespace graspbox::ui
{

namespace
{
const char* const kPoseNames[6] = { "x", "y", "z", "roll", "pitch", "yaw" };

/// The unit choices: the file's, then metres per mesh unit.
struct UnitChoice
{
  const char* label;
  std::optional<double> scale;
};
const UnitChoice kUnits[] = { { "as the file says", std::nullopt }, { "m", 1.0 },
  { "cm", 0.01 }, { "mm", 0.001 }, { "inch", 0.0254 } };

QString restText(int i, const RestPose& r)
{
  const QString face = r.upright
    ? QString("upright")
    : QString("on face (%1, %2, %3)")
        .arg(r.faceNormal.x(), 0, 'f', 2)
        .arg(r.faceNormal.y(), 0, 'f', 2)
        .arg(r.faceNormal.z(), 0, 'f', 2);
  return QString("Rest %1: %2, centre of mass %3 mm high")
    .arg(i)
    .arg(face)
    .arg(r.comHeight * 1000, 0, 'f', 1);
}
} // namespace

ObjectPanel::ObjectPanel(Document* doc, SceneView* view, QWidget* parent)
  : QWidget(parent)
  , doc_(doc)
  , view_(view)
{
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(4, 4, 4, 4);
  name_ = new QLabel(this);
  name_->setObjectName("objectName");
  name_->setWordWrap(true);
  layout->addWidget(name_);
  auto* form = new QFormLayout();
  buildPoseFields(form);
  layout->addLayout(form);
  buildRestRow(layout);
  widget_ = new QCheckBox("Move with the widget in the view", this);
  widget_->setObjectName("objectWidgetCheck");
  widget_->setToolTip("A box around the object: drag its centre handle (or anywhere with the "
                      "middle button) to move it, a face to turn it; one undo entry per drag.");
  keep_ = new QCheckBox("Keep it resting on the support while dragging", this);
  keep_->setObjectName("keepOnSupportCheck");
  keep_->setChecked(view_->keepOnSupport());
  layout->addWidget(widget_);
  layout->addWidget(keep_);
  connect(widget_, &QCheckBox::toggled, view_, &SceneView::setObjectWidgetEnabled);
  connect(keep_, &QCheckBox::toggled, view_, &SceneView::setKeepOnSupport);
  error_ = makeErrorLabel(this, "objectError");
  layout->addWidget(error_);
  layout->addStretch(1);
  connect(doc_, &Document::workspaceChanged, this,
    [this]
    {
      refreshRests();
      refresh();
    });
  connect(doc_, &Document::objectChanged, this,
    [this](bool reshaped)
    {
      if (reshaped)
        refreshRests();
      refresh();
    });
  refreshRests();
  refresh();
}

void ObjectPanel::buildPoseFields(QFormLayout* form)
{
  for (int i = 0; i < 6; ++i)
  {
    auto* box = pose_[i] = new QDoubleSpinBox(this);
    box->setObjectName(QString("objectPose_%1").arg(kPoseNames[i]));
    box->setKeyboardTracking(false);
    if (i < 3)
    {
      box->setRange(-100.0, 100.0);
      box->setDecimals(4);
      box->setSingleStep(0.005);
      box->setSuffix(" m");
    }
    else
    {
      box->setRange(-180.0, 180.0);
      box->setDecimals(2);
      box->setSingleStep(1.0);
      box->setSuffix(" deg");
      box->setWrapping(true);
    }
    form->addRow(kPoseNames[i], box);
    connect(box, QOverload<double>::of(&QDoubleSpinBox::valueChanged), this,
      [this, i] { onPoseField(i); });
  }
  mass_ = new QDoubleSpinBox(this);
  mass_->setObjectName("objectPanelMass");
  mass_->setKeyboardTracking(false);
  mass_->setRange(0.0001, 1000.0);
  mass_->setDecimals(4);
  mass_->setSingleStep(0.01);
  mass_->setSuffix(" kg");
  form->addRow("mass", mass_);
  connect(mass_, QOverload<double>::of(&QDoubleSpinBox::valueChanged), this,
    [this](double kg)
    {
      if (updating_)
        return;
      try
      {
        doc_->setObjectMass(kg, "object:mass");
        error_->hide();
      }
      catch (const std::exception& e)
      {
        showError(e.what());
      }
    });
  units_ = new QComboBox(this);
  units_->setObjectName("objectUnits");
  for (const UnitChoice& u : kUnits)
    units_->addItem(u.label);
  units_->setToolTip("The mesh's units; changing them loads the object again at rest on the "
                     "support (undoable)");
  form->addRow("mesh units", units_);
  connect(units_, QOverload<int>::of(&QComboBox::activated), this, &ObjectPanel::onUnits);
}

void ObjectPanel::buildRestRow(QVBoxLayout* layout)
{
  rests_ = new QComboBox(this);
  rests_->setObjectName("objectRests");
  rests_->setToolTip("The object's stable rests on the support (core's): the face it stands on");
  place_ = new QPushButton("Place on support", this);
  place_->setObjectName("placeOnSupportButton");
  place_->setToolTip("Puts the object at rest on the support in the chosen rest, keeping where "
                     "it stands and its turn about the vertical (undoable)");
  auto* row = new QHBoxLayout();
  row->addWidget(rests_, 1);
  row->addWidget(place_);
  layout->addLayout(row);
  connect(place_, &QPushButton::clicked, this, [this] { placeOnSupport(); });
}

bool ObjectPanel::placeOnSupport()
{
  try
  {
    doc_->placeObjectOnSupport(rests_->currentIndex() - 1);
    error_->hide();
    return true;
  }
  catch (const std::exception& e)
  {
    showError(QString("Not placed: %1").arg(e.what()));
    return false;
  }
}

void ObjectPanel::refresh()
{
  const std::optional<ObjectModel>& object = doc_->workspace().object;
  setEnabled(object.has_value());
  if (!object)
  {
    name_->setText("No object loaded.");
    return;
  }
  updating_ = true;
  name_->setText(QString("<b>%1</b> (%2)")
                   .arg(QString::fromStdString(object->name).toHtmlEscaped(),
                     QFileInfo(QString::fromStdString(doc_->workspace().objectFile))
                       .fileName()
                       .toHtmlEscaped()));
  const Eigen::Vector3d t = object->pose.translation();
  const Eigen::Vector3d rpy = rpyFromRotation(object->pose.linear()) * (180.0 / M_PI);
  for (int i = 0; i < 6; ++i)
  {
    const QSignalBlocker block(pose_[i]);
    pose_[i]->setValue(i < 3 ? t[i] : rpy[i - 3]);
  }
  {
    const QSignalBlocker block(mass_);
    mass_->setValue(object->mass);
  }
  int unit = -1;
  for (int i = 0; i < static_cast<int>(std::size(kUnits)); ++i)
    if (kUnits[i].scale == doc_->objectUnitScale())
      unit = i;
  units_->setCurrentIndex(unit);
  updating_ = false;
}

void ObjectPanel::refreshRests()
{
  const QSignalBlocker block(rests_);
  rests_->clear();
  rests_->addItem("Nearest rest");
  QString reason;
  const ObjectPlacement* support = doc_->workspace().object ? doc_->objectSupport(&reason) : nullptr;
  place_->setEnabled(support != nullptr);
  rests_->setEnabled(support != nullptr);
  place_->setToolTip(support ? QString("Puts the object at rest on %1 in the chosen rest, keeping "
                                       "where it stands and its turn about the vertical (undoable)")
                                 .arg(QString::fromStdString(support->support.link))
                             : reason);
  if (!support)
    return;
  for (int i = 0; i < static_cast<int>(support->rests.size()); ++i)
    rests_->addItem(restText(i, support->rests[i]));
}

void ObjectPanel::onPoseField(int field)
{
  if (updating_ || !doc_->workspace().object)
    return;
  // Only what the field holds changes: the other coordinates keep their exact values, not the
  // fields' rounded ones.
  Eigen::Isometry3d pose = doc_->workspace().object->pose;
  if (field < 3)
    pose.translation()[field] = pose_[field]->value();
  else
  {
    Eigen::Vector3d rpy;
    for (int i = 0; i < 3; ++i)
      rpy[i] = pose_[i + 3]->value() * (M_PI / 180.0);
    pose.linear() = poseFromXyzRpy(Eigen::Vector3d::Zero(), rpy).linear();
  }
  doc_->moveObject(pose, QString("Move object (%1)").arg(kPoseNames[field]),
    QString("object:%1").arg(kPoseNames[field]));
  error_->hide();
}

void ObjectPanel::onUnits(int index)
{
  if (index < 0 || index >= static_cast<int>(std::size(kUnits)))
    return;
  try
  {
    doc_->setObjectUnitScale(kUnits[index].scale);
    error_->hide();
  }
  catch (const std::exception& e)
  {
    showError(QString("Units not changed: %1").arg(e.what()));
    refresh();
  }
}

void ObjectPanel::showError(const QString& text)
{
  error_->setText(text);
  error_->show();
  emit message(text);
}

} // namespace graspbox::ui
