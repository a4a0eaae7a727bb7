#include "scene/WindowCapture.h"

#include <vtkImageData.h>
#include <vtkPointData.h>
#include <vtkRenderWindow.h>
#include <vtkSmartPointer.h>
#include <vtkUnsignedCharArray.h>
#include <vtkWindowToImageFilter.h>

#include <cstring>

namespace graspbox::ui
{

RgbImage captureWindow(vtkRenderWindow* window)
{
  auto grab = vtkSmartPointer<vtkWindowToImageFilter>::New();
  grab->SetInput(window);
  grab->SetInputBufferTypeToRGB();
  grab->ReadFrontBufferOff();
  grab->ShouldRerenderOff(); // what the last render drew
  grab->Update();
  vtkImageData* data = grab->GetOutput();
  int dims[3] = { 0, 0, 0 };
  data->GetDimensions(dims);
  auto* rgb = vtkUnsignedCharArray::SafeDownCast(data->GetPointData()->GetScalars());
  if (!rgb || dims[0] <= 0 || dims[1] <= 0 || rgb->GetNumberOfComponents() != 3)
    return {};
  RgbImage out(dims[0], dims[1]);
  const std::size_t row = 3 * static_cast<std::size_t>(dims[0]);
  for (int y = 0; y < dims[1]; ++y) // VTK's rows run bottom to top
    std::memcpy(out.pixel(0, dims[1] - 1 - y), rgb->GetPointer(3 * y * dims[0]), row);
  return out;
}

bool writeWindowPng(vtkRenderWindow* window, const std::string& file)
{
  window->Render();
  const RgbImage image = captureWindow(window);
  return image.width > 0 && writePng(file, image, nullptr);
}

} // namespace graspbox::ui
