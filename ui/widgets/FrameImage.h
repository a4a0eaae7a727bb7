#pragma once
// The frame a VTK render window last drew, as a QImage (the views' frameImage()).
#include <QImage>

class vtkRenderWindow;

namespace graspbox::ui
{

/// The window's current frame (captureWindow), its pixels owned by the image; null when the
/// window has none.
QImage frameOf(vtkRenderWindow* window);

} // namespace graspbox::ui
