#pragma once
// Reading back what a VTK render window shows: used by the offscreen scene render, the headless
// scenarios, the window's "Export view" and its screenshots.
#include "scene/ImageCompare.h"

#include <string>

class vtkRenderWindow;

namespace graspbox::ui
{

/// The window's back buffer as drawn by its last render (RGB, rows top to bottom); empty when the
/// window has no pixels.
RgbImage captureWindow(vtkRenderWindow* window);

/// Renders the window once and writes its back buffer (RGB) to `file`. False when it cannot write.
bool writeWindowPng(vtkRenderWindow* window, const std::string& file);

} // namespace graspbox::ui
