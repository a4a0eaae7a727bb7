#pragma once
// The palette's colours (scene/Palette.h) as Qt colours, for the panels.
#include "scene/Palette.h"

#include <QColor>

namespace graspbox::ui::palette
{

inline QColor qcolor(const Rgb& c)
{
  return QColor::fromRgbF(c.r, c.g, c.b);
}

} // namespace graspbox::ui::palette
