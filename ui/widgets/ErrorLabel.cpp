#include "widgets/ErrorLabel.h"

#include <QLabel>

namespace graspbox::ui
{

QLabel* makeErrorLabel(QWidget* parent, const QString& objectName)
{
  auto* label = new QLabel(parent);
  label->setObjectName(objectName);
  label->setWordWrap(true);
  label->setStyleSheet("color: #b00020");
  label->hide();
  return label;
}

} // namespace graspbox::ui
