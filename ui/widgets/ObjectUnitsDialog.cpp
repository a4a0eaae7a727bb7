#include "widgets/ObjectUnitsDialog.h"

#include <QComboBox>
#include <QDialogButtonBox>
#include <QDir>
#include <QDoubleSpinBox>
#include <QFileInfo>
#include <QFormLayout>
#include <QLabel>
#include <QVBoxLayout>

namespace graspbox::ui
{

bool meshNeedsUnits(const QString& file)
{
  const QFileInfo info(file);
  static const QStringList meshes = { "stl", "obj", "ply", "off", "dae", "gltf", "glb" };
  if (!meshes.contains(info.suffix().toLower()))
    return false;
  const QDir dir = info.absoluteDir();
  for (const char* ext : { ".object.yaml", ".object.yml" })
    if (QFileInfo(dir.filePath(info.completeBaseName() + ext)).isFile())
      return false;
  return true;
}

ObjectUnitsDialog::ObjectUnitsDialog(const QString& file, QWidget* parent)
  : QDialog(parent)
{
  setWindowTitle("Object mass and units");
  setObjectName("objectUnitsDialog");
  auto* layout = new QVBoxLayout(this);
  auto* text =
    new QLabel(QString("<b>%1</b> is a plain mesh: there is no %2.object.yaml beside it to give "
                       "the object's mass and the unit of its coordinates.")
                 .arg(QFileInfo(file).fileName().toHtmlEscaped(),
                   QFileInfo(file).completeBaseName().toHtmlEscaped()),
      this);
  text->setWordWrap(true);
  layout->addWidget(text);
  auto* form = new QFormLayout;
  mass_ = new QDoubleSpinBox(this);
  mass_->setObjectName("objectMass");
  mass_->setRange(0.001, 1000.0);
  mass_->setDecimals(3);
  mass_->setValue(0.5);
  mass_->setSuffix(" kg");
  unit_ = new QComboBox(this);
  unit_->setObjectName("objectUnit");
  unit_->addItem("m", 1.0);
  unit_->addItem("cm", 0.01);
  unit_->addItem("mm", 0.001);
  unit_->addItem("inch", 0.0254);
  form->addRow("Mass", mass_);
  form->addRow("Mesh unit", unit_);
  layout->addLayout(form);
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
  connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
  connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
  layout->addWidget(buttons);
}

double ObjectUnitsDialog::mass() const
{
  return mass_->value();
}

double ObjectUnitsDialog::unitScale() const
{
  return unit_->currentData().toDouble();
}

} // namespace graspbox::ui
