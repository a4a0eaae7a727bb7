#pragma once
// Saving what a VTK render window shows as a PNG: used by the offscreen scene render, the headless
// scenarios and the window's "Export view".
#include <string>

class vtkRenderWindow;

namespace graspbox::ui
{

/// Renders the window once and writes its back buffer (RGB) to `file`. False when it cannot write.
bool writeWindowPng(vtkRenderWindow* window, const std::string& file);

} // namespace graspbox::ui
