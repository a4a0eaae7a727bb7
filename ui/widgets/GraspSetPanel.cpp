#include "widgets/GraspSetPanel.h"

#include "planner/GraspPlanner.h"
#include "scene/WorkspaceScene.h"
#include "util/Error.h"
#include "widgets/Document.h"
#include "widgets/SceneView.h"

#include <QCheckBox>
#include <QComboBox>
#include <QFileInfo>
#include <QFormLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QTableWidget>
#include <QVBoxLayout>

namespace graspbox::ui
{

namespace
{

enum Column
{
  ObjectColumn,
  SeedColumn,
  StyleColumn,
  EpsilonColumn,
  EllipsoidColumn,
  ResultColumn,
  ColumnCount
};

constexpr int kSetRowRole = Qt::UserRole;   // the set row, whatever the sorting
constexpr int kSortRole = Qt::UserRole + 1; // the number a numeric column sorts by

// A cell showing `text` that sorts by `sortValue` when it has one (numbers), else by its text.
class Cell : public QTableWidgetItem
{
public:
  Cell(const QString& text, const QVariant& sortValue, int row)
    : QTableWidgetItem(text)
  {
    setData(kSetRowRole, row);
    setData(kSortRole, sortValue);
    setFlags(flags() & ~Qt::ItemIsEditable);
  }
  bool operator<(const QTableWidgetItem& other) const override
  {
    const QVariant a = data(kSortRole), b = other.data(kSortRole);
    if (a.isValid() && b.isValid())
      return a.toDouble() < b.toDouble();
    return text() < other.text();
  }
};

QTableWidgetItem* cell(const QString& text, const QVariant& sortValue, int row)
{
  return new Cell(text, sortValue, row);
}

} // namespace

GraspSetPanel::GraspSetPanel(Document* doc, SceneView* view, QWidget* parent)
  : QWidget(parent)
  , doc_(doc)
  , view_(view)
{
  auto* layout = new QVBoxLayout(this);
  status_ = new QLabel("File > Open Grasps: a plan --json file or a batch JSON-lines file.", this);
  status_->setObjectName("graspSetStatus");
  status_->setWordWrap(true);
  layout->addWidget(status_);
  auto* form = new QFormLayout;
  filter_ = new QLineEdit(this);
  filter_->setObjectName("graspSetFilter");
  filter_->setPlaceholderText("object name or style id");
  filter_->setClearButtonEnabled(true);
  form->addRow("Filter", filter_);
  foundOnly_ = new QCheckBox("Found grasps only", this);
  foundOnly_->setObjectName("graspSetFoundOnly");
  form->addRow(foundOnly_);
  wrench_ = new QComboBox(this);
  wrench_->addItem("force subspace", static_cast<int>(WrenchSubspace::Force));
  wrench_->addItem("torque subspace", static_cast<int>(WrenchSubspace::Torque));
  form->addRow("Wrench view", wrench_);
  layout->addLayout(form);
  table_ = new QTableWidget(0, ColumnCount, this);
  table_->setObjectName("graspSetTable");
  table_->setHorizontalHeaderLabels({ "Object", "Seed", "Style", "Epsilon", "n - f", "Result" });
  table_->setSelectionBehavior(QAbstractItemView::SelectRows);
  table_->setSelectionMode(QAbstractItemView::SingleSelection);
  table_->horizontalHeader()->setStretchLastSection(true);
  table_->verticalHeader()->hide();
  layout->addWidget(table_, 1);
  connect(filter_, &QLineEdit::textChanged, this, &GraspSetPanel::applyFilter);
  connect(foundOnly_, &QCheckBox::toggled, this, &GraspSetPanel::applyFilter);
  connect(table_, &QTableWidget::itemSelectionChanged, this,
    [this]
    {
      if (selectedRow() >= 0)
        showRow(selectedRow());
    });
  connect(wrench_, qOverload<int>(&QComboBox::currentIndexChanged), this,
    [this]
    {
      if (selectedRow() >= 0)
        showRow(selectedRow());
    });
}

void GraspSetPanel::open(const QString& file)
{
  std::vector<GraspSetRow> rows = loadGraspSet(file.toStdString());
  rows_ = std::move(rows);
  file_ = file;
  fillTable();
  int found = 0;
  for (const GraspSetRow& r : rows_)
    found += r.found;
  status_->setText(
    QString("%1: %2 rows, %3 grasps").arg(QFileInfo(file).fileName()).arg(rows_.size()).arg(found));
}

void GraspSetPanel::fillTable()
{
  table_->setSortingEnabled(false);
  table_->clearContents();
  table_->setRowCount(static_cast<int>(rows_.size()));
  for (int i = 0; i < static_cast<int>(rows_.size()); ++i)
  {
    const GraspSetRow& r = rows_[i];
    const QString object = r.object.empty()
      ? QString("(this plan)")
      : QFileInfo(QString::fromStdString(r.object)).fileName();
    table_->setItem(i, ObjectColumn, cell(object, {}, i));
    // Rows without a grasp sort below every grasp.
    auto number = [&](double v, double none) { return r.found ? QVariant(v) : QVariant(none); };
    table_->setItem(i, SeedColumn, cell(QString::number(r.seed), QVariant(double(r.seed)), i));
    table_->setItem(
      i, StyleColumn, cell(r.found ? QString::number(r.style) : "-", number(r.style, 0.0), i));
    table_->setItem(i, EpsilonColumn,
      cell(r.found ? QString::number(r.epsilon, 'g', 4) : "-", number(r.epsilon, -1.0), i));
    table_->setItem(i, EllipsoidColumn,
      cell(r.found ? QString::number(r.ellipsoidValue, 'g', 4) : "-",
        number(r.ellipsoidValue, -1e300), i));
    const QString result =
      r.found ? QString("found (grasp %1)").arg(r.rank + 1) : QString::fromStdString(r.why);
    table_->setItem(i, ResultColumn, cell(result, {}, i));
    table_->item(i, ObjectColumn)->setToolTip(QString::fromStdString(r.object));
  }
  // The file's order until the user sorts by a column.
  table_->horizontalHeader()->setSortIndicator(-1, Qt::AscendingOrder);
  table_->setSortingEnabled(true);
  table_->resizeColumnsToContents();
  applyFilter();
}

void GraspSetPanel::applyFilter()
{
  const QString f = filter_->text().trimmed();
  for (int i = 0; i < table_->rowCount(); ++i)
  {
    const GraspSetRow& r = rows_[table_->item(i, ObjectColumn)->data(kSetRowRole).toInt()];
    const bool text = f.isEmpty() ||
      QString::fromStdString(r.object).contains(f, Qt::CaseInsensitive) ||
      (r.found && QString::number(r.style) == f);
    table_->setRowHidden(i, !(text && (!foundOnly_->isChecked() || r.found)));
  }
}

int GraspSetPanel::visibleRows() const
{
  int n = 0;
  for (int i = 0; i < table_->rowCount(); ++i)
    n += !table_->isRowHidden(i);
  return n;
}

int GraspSetPanel::selectedRow() const
{
  const QList<QTableWidgetItem*> items = table_->selectedItems();
  return items.isEmpty() ? -1 : items.front()->data(kSetRowRole).toInt();
}

bool GraspSetPanel::showRow(int index)
{
  if (index < 0 || index >= static_cast<int>(rows_.size()))
    return false;
  const GraspSetRow& r = rows_[index];
  if (!r.found)
  {
    status_->setText(QString("No grasp: %1").arg(QString::fromStdString(r.why)));
    return false;
  }
  try
  {
    if (!r.object.empty() && r.object != doc_->workspace().objectFile)
      doc_->loadObject(QString::fromStdString(r.object));
    const Grasp g = graspOfRow(r, planContextOf(doc_->workspace()), file_.toStdString());
    if (const HandDescription* hand = doc_->hand())
      for (int i = 0; i < static_cast<int>(hand->styles.size()); ++i)
        if (hand->styles[i].id == g.styleId)
          doc_->setSelectedStyle(i);
    doc_->setPosture(g.q);
    ClosureParameters p;
    p.mu = r.mu;
    p.k = r.k;
    p.f_max = r.fMax;
    view_->scene().setContacts(sceneContacts(g.contacts));
    showWrenchView(view_->scene(), doc_->workspace(), g, r.centerOfMass, r.rho, p,
      static_cast<WrenchSubspace>(wrench_->currentData().toInt()));
    view_->render();
  }
  catch (const Error& e)
  {
    status_->setText(QString("Cannot show this grasp: %1").arg(e.what()));
    emit failed("Cannot show grasp", e.what());
    return false;
  }
  status_->setText(QString("%1, seed %2: style %3, epsilon %4")
                     .arg(r.object.empty() ? QString("this plan")
                                           : QFileInfo(QString::fromStdString(r.object)).fileName())
                     .arg(r.seed)
                     .arg(r.style)
                     .arg(r.epsilon, 0, 'g', 4));
  emit rowShown(index);
  return true;
}

} // namespace graspbox::ui
