#pragma once
// Runs a scenario (io/ScenarioFile.h) on a GraspScene without a window: loads its models, applies
// camera and layers, performs its steps in order and writes the screenshots. VTK only, no Qt; the
// headless mode (`graspbox --headless`) and the render tests use it. Rendering needs an X display
// (Debian's VTK is built for X only); the caller provides one.
#include "io/ScenarioFile.h"
#include "util/Error.h"

#include <functional>
#include <string>
#include <vector>

namespace graspbox::ui
{

/// A screenshot that could not be rendered or written (as opposed to a bad scenario, which throws
/// LoadError, or a bad value met while running, which throws Error).
class RenderError : public Error
{
public:
  using Error::Error;
};

struct ScenarioRunOptions
{
  std::string outputDir = "."; ///< created when missing
  /// Progress lines ("plan: found style 229 after 12 samples", "wrote x.png"); may be empty.
  std::function<void(const std::string&)> log;
  /// An open X connection (Xlib Display*) to render on, kept by the caller until runScenario
  /// returns; one render window on it serves every screenshot. Null: VTK opens the display named
  /// by $DISPLAY itself (which aborts when that fails). Opening a connection to Xvfb fails now and
  /// then on a loaded machine (EAGAIN), so the headless mode opens it with retries and passes it.
  void* displayId = nullptr;
};

struct ScenarioRunResult
{
  std::vector<std::string> images; ///< the files written, in order (outputDir/name)
};

/// Runs `scenario`. Throws LoadError for a model file that cannot be loaded, an unknown layer or
/// camera preset, or a step that cannot be carried out (no plan before search_event, an event out
/// of range, an unknown style or joint, a joint value outside its limits, a plan that found no
/// grasp when one is required), each naming the scenario file and the step's line; RenderError
/// when a screenshot cannot be rendered or written.
ScenarioRunResult runScenario(const Scenario& scenario, const ScenarioRunOptions& options);

/// The layer names a scenario may list (GraspScene's layers).
std::vector<std::string> scenarioLayerNames();

} // namespace graspbox::ui
