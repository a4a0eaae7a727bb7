#pragma once
// The grasp-set panel (File > Open Grasps): the grasps of a plan JSON or a batch JSON-lines file
// (core's loadGraspSet) in a sortable, filterable table (object, seed, style, epsilon, n - f,
// result); selecting a row loads its object when it is another one and shows the grasp (posture,
// contacts, wrench view) as a planned grasp is shown, without planning again.
#include "io/GraspSet.h"

#include <QWidget>

#include <vector>

class QCheckBox;
class QComboBox;
class QLabel;
class QLineEdit;
class QTableWidget;

namespace graspbox::ui
{

class Document;
class SceneView;

class GraspSetPanel : public QWidget
{
  Q_OBJECT
public:
  GraspSetPanel(Document* doc, SceneView* view, QWidget* parent = nullptr);

  /// Reads `file` (core's loadGraspSet) and fills the table. On failure throws graspbox::Error
  /// and keeps the current set.
  void open(const QString& file);
  const std::vector<GraspSetRow>& rows() const
  {
    return rows_;
  }
  QString file() const
  {
    return file_;
  }
  /// Rows the filter shows.
  int visibleRows() const;
  /// Shows set row `row` (an index into rows()); false with the reason in the status line when it
  /// has no grasp or its object cannot be loaded.
  bool showRow(int row);

signals:
  /// A row's grasp is shown (index into rows()).
  void rowShown(int row);
  /// Loading a row's object failed (title, message), for the window's error dialog.
  void failed(const QString& title, const QString& message);

private:
  void fillTable();
  void applyFilter();
  int selectedRow() const;

  Document* doc_;
  SceneView* view_;
  QLabel* status_;
  QLineEdit* filter_;
  QCheckBox* foundOnly_;
  QComboBox* wrench_;
  QTableWidget* table_;
  std::vector<GraspSetRow> rows_;
  QString file_;
};

} // namespace graspbox::ui
