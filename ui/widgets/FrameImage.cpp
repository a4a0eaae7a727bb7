#include "widgets/FrameImage.h"

#include "scene/WindowCapture.h"

namespace graspbox::ui
{

QImage frameOf(vtkRenderWindow* window)
{
  const RgbImage frame = captureWindow(window);
  if (frame.width <= 0)
    return {};
  return QImage(frame.rgb.data(), frame.width, frame.height, 3 * frame.width,
    QImage::Format_RGB888)
    .copy(); // own the pixels
}

} // namespace graspbox::ui
