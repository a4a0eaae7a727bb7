#pragma once
// The panels' line for core's one-line reasons: a hidden, word-wrapped label in the error colour,
// shown when a panel has something to say (a rejected edit, a refused wizard step).
#include <QString>

class QLabel;
class QWidget;

namespace graspbox::ui
{

/// A new hidden error label named `objectName` (tests find it by that name).
QLabel* makeErrorLabel(QWidget* parent, const QString& objectName);

} // namespace graspbox::ui
