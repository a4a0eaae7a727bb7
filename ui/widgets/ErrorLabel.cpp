#include "widgets/ErrorLabel.h"

#include "widgets/PaletteQt.h"

#include <QLabel>

namespace graspbox::ui
{

QLabel* makeErrorLabel(QWidget* parent, const QString& objectName)
{
  auto* label = new QLabel(parent);
  label->setObjectName(objectName);
  label->setWordWrap(true);
  label->setStyleSheet("color: " + palette::qcolor(palette::kErrorText).name());
  label->hide();
  return label;
}

} // namespace graspbox::ui
