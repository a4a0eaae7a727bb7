#pragma once
// Asks for what a plain mesh file does not say: the object's mass (kg) and the unit its
// coordinates are in (m, cm, mm, inch). Used when an object is opened from a mesh with no
// *.object.yaml sidecar beside it; the answers become core's WorkspaceRequest mass and unitScale.
#include <QDialog>
#include <QString>

class QComboBox;
class QDoubleSpinBox;

namespace graspbox::ui
{

/// True when `file` is a mesh core loads (stl, obj, ply, off, dae, gltf, glb) with no sidecar
/// <stem>.object.yaml (or .object.yml) beside it, so that core knows neither its mass nor its unit.
bool meshNeedsUnits(const QString& file);

class ObjectUnitsDialog : public QDialog
{
  Q_OBJECT
public:
  /// A dialog for the mesh `file` (named in its text); mass 0.5 kg and metres preselected.
  explicit ObjectUnitsDialog(const QString& file, QWidget* parent = nullptr);
  /// The mass entered (kg, > 0).
  double mass() const;
  /// Metres per mesh unit of the unit chosen: 1 (m), 0.01 (cm), 0.001 (mm), 0.0254 (inch).
  double unitScale() const;

private:
  QDoubleSpinBox* mass_;
  QComboBox* unit_;
};

} // namespace graspbox::ui
