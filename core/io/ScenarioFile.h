#pragma once
// Scenario files (*.scenario.yaml): what `graspbox --headless` renders. A scenario names the models
// (a scene file, or robot/hand/object, or nothing for the built-in scene), the camera, the image
// size and the visible layers, then an optional list of ordered steps (plan, go to a search event,
// go to a path time, select a style, set joints), each of which may write a named screenshot.
// Every angle in a scenario is in degrees; lengths are metres. Paths are relative to the scenario
// file. Full format with examples: docs/headless.md and resources/scenarios/.
//
//   graspbox_scenario: 1
//   scene: ../scenes/default.scene.yaml     # optional; default: the built-in scene
//   image: {width: 400, height: 300}
//   camera: {preset: iso, zoom: 1.2}
//   layers: [robot, object, environment]
//   steps:
//     - screenshot: overview.png
//     - plan: {seed: 1, style: 229}
//       screenshot: planned.png
//
// This header only describes the file; names of layers and camera presets are checked by the
// renderer (ui/scene/ScenarioRunner), which knows them.
#include <Eigen/Core>
#include <Eigen/Geometry>

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace graspbox
{

/// Where the camera looks from. Either a preset (framing everything visible) or an explicit view:
/// a focal point (a world point, or a target: "object" or a robot link name, resolved when the
/// scenario runs) and the camera position, absolute or as an offset from the focal point.
struct ScenarioCamera
{
  std::string preset; ///< "front", "top", "side", "iso", "fit", "hand"; "" explicit
  std::optional<Eigen::Vector3d> position;   ///< world, m (explicit view)
  std::optional<Eigen::Vector3d> offset;     ///< position - focal point, m (explicit view)
  std::optional<Eigen::Vector3d> focalPoint; ///< world, m
  std::string focalTarget;                   ///< "object" or a link name; "" when a point is given
  Eigen::Vector3d up = Eigen::Vector3d::UnitZ();
  double viewAngleDeg = 30.0; ///< vertical view angle, degrees, in (0, 180)
  double zoom = 1.0;          ///< > 0; applied after the preset or the explicit view
};

enum class ScenarioAction
{
  Show,        ///< nothing but the step's camera/layers/screenshot
  Plan,        ///< plan a grasp (planner/GraspPlanner) and show the best one
  SearchEvent, ///< show event K of the last plan's trace
  PathTime,    ///< show the approach path of the last plan at time T
  Style,       ///< show one style's GRC, the hand in that style's reference posture
  Joints,      ///< set joint values
  Reachability ///< show one style's reachability map (planner/Reachability.h) on the object
};
/// "show", "plan", "search_event", "path_time", "style", "joints", "reachability".
const char* scenarioActionName(ScenarioAction action);

struct ScenarioStep
{
  ScenarioAction action = ScenarioAction::Show;
  int line = 0; ///< 1-based line of the step in the file (for messages)

  // plan: {seed, style, max_samples, require_grasp}
  std::uint64_t seed = 1;
  std::optional<int> planStyle;  ///< Kapandji id forced on the search
  std::optional<int> maxSamples; ///< palm samples; default: the search's
  bool requireGrasp = true;      ///< a plan finding nothing is an error unless false

  int event = 0;     ///< search_event: index into the trace; negative counts from the end
  double time = 0.0; ///< path_time: seconds along the approach path
  std::string style; ///< style, reachability: a Kapandji id ("229") or a style name
  /// joints: name -> value as written: degrees for revolute/continuous joints, metres for
  /// prismatic ones.
  std::map<std::string, double> joints;

  std::optional<ScenarioCamera> camera;           ///< replaces the scenario's camera from here on
  std::optional<std::vector<std::string>> layers; ///< replaces the visible layers from here on
  std::string screenshot;                         ///< "name.png" written after the step; "" none
};

struct Scenario
{
  std::string sourceFile; ///< absolute
  std::string name;       ///< `name:`, else the file name without .yaml / .scenario.yaml
  /// Models, absolute paths. All empty: the built-in scene. A scene file may be combined with an
  /// object override; a robot file replaces the scene (hand file optional).
  std::string sceneFile, robotFile, handFile, objectFile;
  std::optional<double> mass;                  ///< kg, overrides the object's mass
  std::optional<Eigen::Isometry3d> objectPose; ///< overrides where the object stands (world)
  ScenarioCamera camera;                       ///< default: preset "iso"
  int width = 400, height = 300;               ///< pixels, 16..4096
  /// Visible layers (others hidden); empty with layersGiven false: the scene's defaults.
  std::vector<std::string> layers;
  bool layersGiven = false;
  std::vector<ScenarioStep> steps;
  /// Written when there are no steps ("" then means "<name>.png"); with steps, each step's own.
  std::string screenshot;

  /// Every screenshot the scenario writes, in order.
  std::vector<std::string> screenshots() const;
};

/// Reads a scenario file. Throws LoadError(file, fault) for a missing file, malformed YAML, a wrong
/// version, an unknown key, a bad value (with its line), a referenced file that does not exist, or
/// a screenshot name that is not a plain "*.png" file name or is used twice, and text over the YAML
/// limits of io/InputLimits.h (size, nesting depth, nodes with aliases expanded, list lengths).
Scenario loadScenarioFile(const std::string& file);

/// The same from text; relative paths resolve against `baseDir`, messages name `sourceName`.
Scenario parseScenario(
  const std::string& text, const std::string& sourceName, const std::string& baseDir);

} // namespace graspbox
