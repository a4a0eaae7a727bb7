#include "widgets/StylePanel.h"

#include "hand/HandDescription.h"
#include "widgets/Document.h"
#include "widgets/ErrorLabel.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QPushButton>
#include <QSignalBlocker>
#include <QSpinBox>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>

namespace graspbox::ui
{

namespace
{

constexpr double kDeg = 180.0 / M_PI;
const char* const kAxisNames[] = { "x", "y", "z" };
const char* const kApproachNames[] = { "+x", "-x", "+y", "-y", "+z", "-z" };

/// Index into kApproachNames of an axis vector d_r.
int approachIndex(const Eigen::Vector3d& d)
{
  int axis = 0;
  d.cwiseAbs().maxCoeff(&axis);
  return 2 * axis + (d[axis] < 0 ? 1 : 0);
}

Eigen::Vector3d approachVector(int index)
{
  Eigen::Vector3d d = Eigen::Vector3d::Zero();
  d[index / 2] = index % 2 == 0 ? 1.0 : -1.0;
  return d;
}

QDoubleSpinBox* spin(
  QWidget* parent, const QString& name, double lo, double hi, int decimals, const QString& suffix)
{
  auto* s = new QDoubleSpinBox(parent);
  s->setObjectName(name);
  s->setRange(lo, hi);
  s->setDecimals(decimals);
  s->setSuffix(suffix);
  s->setKeyboardTracking(false);
  return s;
}

QString styleLabel(const GraspStyle& s)
{
  return QString("%1  %2").arg(s.id).arg(QString::fromStdString(s.name));
}

} // namespace

StylePanel::StylePanel(Document* doc, QWidget* parent)
  : QWidget(parent)
  , doc_(doc)
{
  auto* layout = new QVBoxLayout(this);
  buildStyleList(layout);
  buildFields(layout);
  connectEdits();
}

// The list of styles with Add, Duplicate and Delete.
void StylePanel::buildStyleList(QVBoxLayout* layout)
{
  layout->setContentsMargins(2, 2, 2, 2);
  list_ = new QListWidget(this);
  list_->setObjectName("styleList");
  list_->setEditTriggers(QAbstractItemView::DoubleClicked | QAbstractItemView::EditKeyPressed);
  list_->setToolTip("Double-click (or F2) a style to rename it");
  layout->addWidget(list_, 1);
  auto* buttons = new QHBoxLayout;
  add_ = new QPushButton("Add", this);
  add_->setObjectName("addStyle");
  duplicate_ = new QPushButton("Duplicate", this);
  duplicate_->setObjectName("duplicateStyle");
  delete_ = new QPushButton("Delete", this);
  delete_->setObjectName("deleteStyle");
  viewHand_ = new QPushButton("View hand", this);
  viewHand_->setObjectName("viewHand");
  viewHand_->setToolTip("Frame the palm, the fingers and this style's GRC (View > Hand)");
  buttons->addWidget(add_);
  buttons->addWidget(duplicate_);
  buttons->addWidget(delete_);
  buttons->addWidget(viewHand_);
  layout->addLayout(buttons);
}

// The selected style's fields: id, name, type, m_max, fingers, the GRC and its approach.
void StylePanel::buildFields(QVBoxLayout* layout)
{
  fields_ = new QWidget(this);
  auto* form = new QFormLayout(fields_);
  form->setContentsMargins(0, 0, 0, 0);
  id_ = new QSpinBox(fields_);
  id_->setObjectName("styleId");
  id_->setRange(1, 999999);
  id_->setKeyboardTracking(false);
  id_->setToolTip("Kapandji's number; unique within the hand");
  name_ = new QLineEdit(fields_);
  name_->setObjectName("styleName");
  type_ = new QComboBox(fields_);
  type_->setObjectName("styleType");
  type_->addItem(graspTypeName(GraspType::Fingertip));
  type_->addItem(graspTypeName(GraspType::Enveloping));
  mass_ = spin(fields_, "styleMass", 0.0, 1000.0, 3, " kg");
  mass_->setSingleStep(0.05);
  mass_->setToolTip("m_max: heavier objects do not select this style");
  fingers_ = new QListWidget(fields_);
  fingers_->setObjectName("styleFingers");
  fingers_->setMaximumHeight(90);
  form->addRow("Id", id_);
  form->addRow("Name", name_);
  form->addRow("Type", type_);
  form->addRow("m_max", mass_);
  form->addRow("Fingers", fingers_);

  auto* grc = new QWidget(fields_);
  auto* g = new QGridLayout(grc);
  g->setContentsMargins(0, 0, 0, 0);
  g->addWidget(new QLabel("p_r", grc), 0, 0);
  g->addWidget(new QLabel("rpy", grc), 1, 0);
  g->addWidget(new QLabel("e_r", grc), 2, 0);
  for (int i = 0; i < 3; ++i)
  {
    const QString a = kAxisNames[i];
    position_[i] = spin(grc, "grcPos" + a.toUpper(), -2000.0, 2000.0, 2, " mm");
    rpy_[i] = spin(grc,
      QString("grc") +
        (i == 0      ? "Roll"
            : i == 1 ? "Pitch"
                     : "Yaw"),
      -180.0, 180.0, 2, QString::fromUtf8(" \u00b0"));
    edges_[i] = spin(grc, "grcEdge" + a.toUpper(), 0.0, 2000.0, 2, " mm");
    g->addWidget(position_[i], 0, i + 1);
    g->addWidget(rpy_[i], 1, i + 1);
    g->addWidget(edges_[i], 2, i + 1);
  }
  form->addRow(
    new QLabel("GRC in the palm frame (p_r, R_r as roll/pitch/yaw, edges e_r):", fields_));
  form->addRow(grc);
  approach_ = new QComboBox(fields_);
  approach_->setObjectName("grcApproach");
  for (const char* n : kApproachNames)
    approach_->addItem(n);
  approach_->setToolTip("d_r: the GRC face that meets the object first");
  form->addRow("Approach d_r", approach_);
  layout->addWidget(fields_);
  error_ = makeErrorLabel(this, "styleError");
  layout->addWidget(error_);
  auto* reach = new QCheckBox("Reachability: the nominal palm poses on the object", this);
  reach->setObjectName("reachabilityCheck");
  reach->setToolTip("This style's GRC on every face of every OCP in four rotations (Fig. 5), "
                    "coloured by what the search makes of each; click one for the reason");
  layout->addWidget(reach);
  reachability_ = new QLabel(this);
  reachability_->setObjectName("reachabilitySummary");
  reachability_->setWordWrap(true);
  reachability_->setTextFormat(Qt::RichText);
  reachability_->hide();
  layout->addWidget(reachability_);
  connect(reach, &QCheckBox::toggled, this,
    [this](bool on)
    {
      reachability_->setVisible(on);
      emit reachabilityToggled(on);
    });
}

void StylePanel::setReachabilitySummary(const QString& text)
{
  reachability_->setText(text);
}

// Every field's edit becomes one of the document's undoable style edits.
void StylePanel::connectEdits()
{
  connect(add_, &QPushButton::clicked, this, &StylePanel::addStyle);
  connect(duplicate_, &QPushButton::clicked, this, &StylePanel::duplicateStyle);
  connect(delete_, &QPushButton::clicked, this, &StylePanel::deleteStyle);
  connect(viewHand_, &QPushButton::clicked, this, &StylePanel::viewHandRequested);
  connect(list_, &QListWidget::currentRowChanged, this,
    [this](int row)
    {
      if (!updating_)
        doc_->setSelectedStyle(row);
    });
  connect(list_, &QListWidget::itemChanged, this,
    [this](QListWidgetItem* item)
    {
      if (updating_)
        return;
      // The item's text is "ID  NAME" when shown; a renamed item may hold only the new name.
      QString text = item->text().trimmed();
      const QString prefix = QString::number(doc_->hand()->styles[list_->row(item)].id) + " ";
      if (text.startsWith(prefix))
        text = text.mid(prefix.size()).trimmed();
      const int row = list_->row(item);
      if (row != doc_->selectedStyle())
        doc_->setSelectedStyle(row);
      edit("Rename style", {}, [&](GraspStyle& s) { s.name = text.toStdString(); });
    });
  connect(id_, qOverload<int>(&QSpinBox::valueChanged), this,
    [this](int v)
    {
      if (!updating_)
        edit("Change style id", "id", [v](GraspStyle& s) { s.id = v; });
    });
  connect(name_, &QLineEdit::editingFinished, this,
    [this]
    {
      if (!updating_)
        edit("Rename style", {},
          [this](GraspStyle& s) { s.name = name_->text().trimmed().toStdString(); });
    });
  connect(type_, qOverload<int>(&QComboBox::activated), this,
    [this](int i)
    {
      edit("Change style type", {},
        [i](GraspStyle& s) { s.type = i == 0 ? GraspType::Fingertip : GraspType::Enveloping; });
    });
  connect(mass_, qOverload<double>(&QDoubleSpinBox::valueChanged), this,
    [this](double v)
    {
      if (!updating_)
        edit("Change m_max", "m_max", [v](GraspStyle& s) { s.m_max = v; });
    });
  connect(fingers_, &QListWidget::itemChanged, this,
    [this](QListWidgetItem*)
    {
      if (updating_)
        return;
      edit("Change fingers", {},
        [this](GraspStyle& s)
        {
          std::vector<StyleFinger> used;
          for (int i = 0; i < fingers_->count(); ++i)
          {
            if (fingers_->item(i)->checkState() != Qt::Checked)
              continue;
            const std::string name = fingers_->item(i)->text().toStdString();
            const StyleFinger* old = s.finger(name);
            StyleFinger f;
            f.finger = name;
            used.push_back(old ? *old : f);
          }
          s.fingers = used;
        });
    });
  for (int i = 0; i < 3; ++i)
  {
    connect(position_[i], qOverload<double>(&QDoubleSpinBox::valueChanged), this,
      [this, i](double v)
      {
        if (!updating_)
          edit("Move GRC", QString("p_r%1").arg(i),
            [v, i](GraspStyle& s) { s.grc.position[i] = v / 1000.0; });
      });
    connect(rpy_[i], qOverload<double>(&QDoubleSpinBox::valueChanged), this,
      [this, i](double v)
      {
        if (!updating_)
          edit("Rotate GRC", QString("rpy%1").arg(i),
            [v, i](GraspStyle& s) { s.grc.rpy[i] = v / kDeg; });
      });
    connect(edges_[i], qOverload<double>(&QDoubleSpinBox::valueChanged), this,
      [this, i](double v)
      {
        if (!updating_)
          edit(QString("Change GRC edge %1").arg(kAxisNames[i]), QString("e_r%1").arg(i),
            [v, i](GraspStyle& s) { s.grc.edges[i] = v / 1000.0; });
      });
  }
  connect(approach_, qOverload<int>(&QComboBox::activated), this,
    [this](int i) {
      edit("Change approach face", {}, [i](GraspStyle& s) { s.grc.approach = approachVector(i); });
    });
  connect(doc_, &Document::handChanged, this, &StylePanel::rebuild);
  connect(doc_, &Document::selectedStyleChanged, this, &StylePanel::rebuild);
  rebuild();
}

QString StylePanel::errorText() const
{
  return error_->text();
}

int StylePanel::nextFreeId() const
{
  int id = 0;
  if (doc_->hand())
    for (const GraspStyle& s : doc_->hand()->styles)
      id = std::max(id, s.id);
  return id + 1;
}

void StylePanel::submit(
  std::vector<GraspStyle> styles, const QString& text, const QString& mergeKey, int select)
{
  try
  {
    doc_->editStyles(std::move(styles), text, mergeKey);
    error_->clear();
    error_->hide();
    if (select != doc_->selectedStyle())
      doc_->setSelectedStyle(select);
  }
  catch (const std::exception& e)
  {
    error_->setText(e.what());
    error_->show();
    refreshFields(); // back to the document's values
  }
}

void StylePanel::edit(
  const QString& text, const QString& mergeKey, const std::function<void(GraspStyle&)>& change)
{
  const int sel = doc_->selectedStyle();
  if (!doc_->hand() || sel < 0)
    return;
  std::vector<GraspStyle> styles = doc_->hand()->styles;
  change(styles[sel]);
  const QString key = mergeKey.isEmpty() ? QString() : QString("style%1:%2").arg(sel).arg(mergeKey);
  const QString name = QString("%1 (style %2)").arg(text).arg(styles[sel].id);
  submit(std::move(styles), name, key, sel);
}

void StylePanel::addStyle()
{
  const HandDescription* hand = doc_->hand();
  if (!hand)
    return;
  GraspStyle s;
  s.id = nextFreeId();
  s.name = "new style";
  s.type = GraspType::Fingertip;
  s.m_max = 0.5;
  s.grc.position = Eigen::Vector3d(0.05, 0.0, 0.05);
  s.grc.edges = Eigen::Vector3d(0.05, 0.05, 0.05);
  s.grc.approach = Eigen::Vector3d::UnitZ();
  for (const FingerDescription& f : hand->fingers)
  {
    StyleFinger sf;
    sf.finger = f.name;
    s.fingers.push_back(sf);
  }
  s.referencePosture = doc_->handPosture();
  std::vector<GraspStyle> styles = hand->styles;
  const int at =
    doc_->selectedStyle() < 0 ? static_cast<int>(styles.size()) : doc_->selectedStyle() + 1;
  styles.insert(styles.begin() + at, s);
  submit(std::move(styles), QString("Add style %1").arg(s.id), {}, at);
}

void StylePanel::duplicateStyle()
{
  const int sel = doc_->selectedStyle();
  if (!doc_->hand() || sel < 0)
    return;
  std::vector<GraspStyle> styles = doc_->hand()->styles;
  GraspStyle copy = styles[sel];
  copy.id = nextFreeId();
  copy.name += " (copy)";
  styles.insert(styles.begin() + sel + 1, copy);
  const QString name = QString("Duplicate style %1 as %2").arg(styles[sel].id).arg(copy.id);
  submit(std::move(styles), name, {}, sel + 1);
}

void StylePanel::deleteStyle()
{
  const int sel = doc_->selectedStyle();
  if (!doc_->hand() || sel < 0)
    return;
  std::vector<GraspStyle> styles = doc_->hand()->styles;
  const int id = styles[sel].id;
  styles.erase(styles.begin() + sel);
  const int select = std::min(sel, static_cast<int>(styles.size()) - 1);
  submit(std::move(styles), QString("Delete style %1").arg(id), {}, select);
}

void StylePanel::rebuild()
{
  updating_ = true;
  const HandDescription* hand = doc_->hand();
  const int sel = doc_->selectedStyle();
  const int n = hand ? static_cast<int>(hand->styles.size()) : 0;
  if (list_->count() != n)
  {
    list_->clear();
    for (int i = 0; i < n; ++i)
    {
      auto* item = new QListWidgetItem(list_);
      item->setFlags(item->flags() | Qt::ItemIsEditable);
    }
  }
  for (int i = 0; i < n; ++i)
    list_->item(i)->setText(styleLabel(hand->styles[i]));
  list_->setCurrentRow(sel);
  add_->setEnabled(hand != nullptr);
  duplicate_->setEnabled(sel >= 0);
  delete_->setEnabled(sel >= 0);
  updating_ = false;
  refreshFields();
}

void StylePanel::refreshFields()
{
  updating_ = true;
  const HandDescription* hand = doc_->hand();
  const int sel = doc_->selectedStyle();
  fields_->setEnabled(hand && sel >= 0);
  if (hand && sel >= 0)
  {
    const GraspStyle& s = hand->styles[sel];
    id_->setValue(s.id);
    name_->setText(QString::fromStdString(s.name));
    type_->setCurrentIndex(s.type == GraspType::Fingertip ? 0 : 1);
    mass_->setValue(s.m_max);
    fingers_->clear();
    for (const FingerDescription& f : hand->fingers)
    {
      auto* item = new QListWidgetItem(QString::fromStdString(f.name), fingers_);
      item->setFlags(item->flags() | Qt::ItemIsUserCheckable);
      item->setCheckState(s.finger(f.name) ? Qt::Checked : Qt::Unchecked);
    }
    for (int i = 0; i < 3; ++i)
    {
      position_[i]->setValue(s.grc.position[i] * 1000.0);
      rpy_[i]->setValue(s.grc.rpy[i] * kDeg);
      edges_[i]->setValue(s.grc.edges[i] * 1000.0);
    }
    approach_->setCurrentIndex(approachIndex(s.grc.approach));
  }
  updating_ = false;
}

} // namespace graspbox::ui
