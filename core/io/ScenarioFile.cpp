#include "io/ScenarioFile.h"

#include "geometry/Rpy.h"
#include "io/YamlBounds.h"
#include "util/Error.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <yaml-cpp/yaml.h>

namespace graspbox
{
namespace fs = std::filesystem;

const char* scenarioActionName(ScenarioAction action)
{
  switch (action)
  {
    case ScenarioAction::Show:
      return "show";
    case ScenarioAction::Plan:
      return "plan";
    case ScenarioAction::SearchEvent:
      return "search_event";
    case ScenarioAction::PathTime:
      return "path_time";
    case ScenarioAction::Style:
      return "style";
    case ScenarioAction::Joints:
      return "joints";
    case ScenarioAction::Reachability:
      return "reachability";
  }
  return "?";
}

std::vector<std::string> Scenario::screenshots() const
{
  std::vector<std::string> out;
  if (steps.empty())
  {
    out.push_back(screenshot.empty() ? name + ".png" : screenshot);
    return out;
  }
  for (const ScenarioStep& s : steps)
    if (!s.screenshot.empty())
      out.push_back(s.screenshot);
  return out;
}

namespace
{

constexpr double kPi = 3.14159265358979323846;

/// Parses with the source name and a line for every fault.
class Parser
{
public:
  Parser(std::string source, fs::path baseDir)
    : source_(std::move(source))
    , dir_(std::move(baseDir))
  {
  }

  [[noreturn]] void fail(const YAML::Node& node, const std::string& fault) const
  {
    const int line = node.Mark().line;
    if (line >= 0)
      throw LoadError(source_, "line " + std::to_string(line + 1) + ": " + fault);
    throw LoadError(source_, fault);
  }

  // Refuses a list or map longer than InputLimits::maxListItems before anything is built from it.
  void bounded(const YAML::Node& n, const std::string& what) const
  {
    const std::uint64_t max = InputLimits{}.maxListItems;
    if ((n.IsSequence() || n.IsMap()) && n.size() > max)
      fail(n,
        what + " has " + std::to_string(n.size()) + " entries, more than the limit of " +
          std::to_string(max) + " (InputLimits::maxListItems)");
  }

  void onlyKeys(
    const YAML::Node& map, const std::set<std::string>& keys, const std::string& what) const
  {
    for (const auto& kv : map)
    {
      const std::string k = kv.first.as<std::string>();
      if (!keys.count(k))
      {
        std::string list;
        for (const auto& name : keys)
          list += (list.empty() ? "" : ", ") + name;
        fail(kv.first, "unknown key '" + k + "' in " + what + " (known: " + list + ")");
      }
    }
  }

  double number(const YAML::Node& n, const std::string& what) const
  {
    if (!n.IsScalar())
      fail(n, what + " must be a number");
    double v = 0;
    try
    {
      v = n.as<double>();
    }
    catch (const YAML::Exception&)
    {
      fail(n, what + " must be a number, not '" + n.Scalar() + "'");
    }
    if (!std::isfinite(v))
      fail(n, what + " must be finite");
    return v;
  }

  int integer(const YAML::Node& n, const std::string& what) const
  {
    const double v = number(n, what);
    if (v != std::floor(v) || std::abs(v) > 1e9)
      fail(n, what + " must be an integer");
    return static_cast<int>(v);
  }

  bool boolean(const YAML::Node& n, const std::string& what) const
  {
    try
    {
      return n.as<bool>();
    }
    catch (const YAML::Exception&)
    {
      fail(n, what + " must be true or false");
    }
  }

  std::string text(const YAML::Node& n, const std::string& what) const
  {
    if (!n.IsScalar() || n.Scalar().empty())
      fail(n, what + " must be a non-empty string");
    return n.Scalar();
  }

  Eigen::Vector3d vec3(const YAML::Node& n, const std::string& what) const
  {
    if (!n.IsSequence() || n.size() != 3)
      fail(n, what + " must be a list of 3 numbers");
    return { number(n[0], what), number(n[1], what), number(n[2], what) };
  }

  std::string file(const YAML::Node& n, const std::string& key) const
  {
    fs::path p(text(n, "'" + key + "'"));
    if (p.is_relative())
      p = dir_ / p;
    p = p.lexically_normal();
    std::error_code ec;
    if (!fs::is_regular_file(p, ec))
      fail(n, "'" + key + "' names a missing file: " + p.string());
    return p.string();
  }

  ScenarioCamera camera(const YAML::Node& n) const
  {
    if (n.IsScalar()) // shorthand: camera: iso
    {
      ScenarioCamera c;
      c.preset = text(n, "camera");
      return c;
    }
    if (!n.IsMap())
      fail(n, "'camera' must be a preset name or a mapping");
    onlyKeys(
      n, { "preset", "position", "offset", "focal_point", "up", "view_angle", "zoom" }, "camera");
    ScenarioCamera c;
    if (n["preset"])
      c.preset = text(n["preset"], "camera preset");
    if (n["position"])
      c.position = vec3(n["position"], "camera position");
    if (n["offset"])
      c.offset = vec3(n["offset"], "camera offset");
    if (const YAML::Node f = n["focal_point"])
    {
      if (f.IsSequence())
        c.focalPoint = vec3(f, "camera focal_point");
      else
        c.focalTarget = text(f, "camera focal_point");
    }
    if (n["up"])
    {
      c.up = vec3(n["up"], "camera up");
      if (c.up.norm() < 1e-9)
        fail(n["up"], "camera up must not be zero");
    }
    if (n["view_angle"])
    {
      c.viewAngleDeg = number(n["view_angle"], "camera view_angle");
      if (c.viewAngleDeg <= 0 || c.viewAngleDeg >= 180)
        fail(n["view_angle"], "camera view_angle must be in (0, 180) degrees");
    }
    if (n["zoom"])
    {
      c.zoom = number(n["zoom"], "camera zoom");
      if (c.zoom <= 0)
        fail(n["zoom"], "camera zoom must be > 0");
    }
    const bool explicitView = c.position || c.offset || c.focalPoint || !c.focalTarget.empty();
    if (!c.preset.empty() && explicitView)
      fail(n, "camera: give either a preset or position/offset/focal_point, not both");
    if (c.preset.empty())
    {
      if (c.position && c.offset)
        fail(n, "camera: give either position or offset, not both");
      if (!c.position && !c.offset)
        fail(n, "camera: needs a preset, or a position (or offset) and a focal_point");
      if (!c.focalPoint && c.focalTarget.empty())
        fail(n, "camera: an explicit view needs a focal_point");
      if (c.position && c.focalPoint && (*c.position - *c.focalPoint).norm() < 1e-9)
        fail(n, "camera: position and focal_point coincide");
      if (c.offset && c.offset->norm() < 1e-9)
        fail(n, "camera: offset must not be zero");
    }
    return c;
  }

  std::vector<std::string> layers(const YAML::Node& n) const
  {
    if (!n.IsSequence())
      fail(n, "'layers' must be a list of layer names");
    bounded(n, "'layers'");
    std::vector<std::string> out;
    for (const auto& l : n)
      out.push_back(text(l, "a layer name"));
    return out;
  }

  std::string screenshot(const YAML::Node& n, std::set<std::string>& used) const
  {
    const std::string name = text(n, "'screenshot'");
    const bool plain = name.find('/') == std::string::npos &&
      name.find('\\') == std::string::npos && name != ".png" && name.size() > 4 &&
      name.compare(name.size() - 4, 4, ".png") == 0 && name[0] != '.';
    if (!plain)
      fail(n, "screenshot '" + name + "' must be a plain file name ending in .png");
    if (!used.insert(name).second)
      fail(n, "screenshot '" + name + "' is written twice");
    return name;
  }

  Eigen::Isometry3d pose(const YAML::Node& n) const
  {
    if (!n.IsMap())
      fail(n, "'object_pose' must be a mapping {position: [x, y, z], rpy: [r, p, y] (degrees)}");
    onlyKeys(n, { "position", "rpy" }, "object_pose");
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    if (n["position"])
      T.translation() = vec3(n["position"], "object_pose position");
    if (n["rpy"])
    {
      const Eigen::Vector3d rpy = vec3(n["rpy"], "object_pose rpy") * kPi / 180.0;
      T.linear() = rotationFromRpy(rpy);
    }
    return T;
  }

  ScenarioStep step(const YAML::Node& n, std::set<std::string>& used) const
  {
    if (!n.IsMap())
      fail(n, "a step must be a mapping (e.g. '- plan: {seed: 1}')");
    onlyKeys(n,
      { "plan", "search_event", "path_time", "style", "joints", "reachability", "camera", "layers",
        "screenshot" },
      "a step");
    ScenarioStep s;
    s.line = n.Mark().line + 1;
    int actions = 0;
    if (const YAML::Node p = n["plan"])
    {
      ++actions;
      s.action = ScenarioAction::Plan;
      if (!p.IsNull())
      {
        if (!p.IsMap())
          fail(p, "'plan' must be a mapping {seed, style, max_samples, require_grasp}");
        onlyKeys(p, { "seed", "style", "max_samples", "require_grasp" }, "plan");
        if (p["seed"])
        {
          const int seed = integer(p["seed"], "plan seed");
          if (seed < 0)
            fail(p["seed"], "plan seed must be >= 0");
          s.seed = static_cast<std::uint64_t>(seed);
        }
        if (p["style"])
          s.planStyle = integer(p["style"], "plan style (a Kapandji id)");
        if (p["max_samples"])
        {
          s.maxSamples = integer(p["max_samples"], "plan max_samples");
          if (*s.maxSamples < 1)
            fail(p["max_samples"], "plan max_samples must be >= 1");
        }
        if (p["require_grasp"])
          s.requireGrasp = boolean(p["require_grasp"], "plan require_grasp");
      }
    }
    if (const YAML::Node e = n["search_event"])
    {
      ++actions;
      s.action = ScenarioAction::SearchEvent;
      s.event = integer(e, "search_event");
    }
    if (const YAML::Node t = n["path_time"])
    {
      ++actions;
      s.action = ScenarioAction::PathTime;
      s.time = number(t, "path_time");
      if (s.time < 0)
        fail(t, "path_time must be >= 0 seconds");
    }
    if (const YAML::Node st = n["style"])
    {
      ++actions;
      s.action = ScenarioAction::Style;
      s.style = text(st, "style");
    }
    if (const YAML::Node r = n["reachability"])
    {
      ++actions;
      s.action = ScenarioAction::Reachability;
      s.style = text(r, "reachability");
    }
    if (const YAML::Node j = n["joints"])
    {
      ++actions;
      s.action = ScenarioAction::Joints;
      if (!j.IsMap() || j.size() == 0)
        fail(j, "'joints' must map joint names to values (degrees; metres for prismatic joints)");
      bounded(j, "'joints'");
      for (const auto& kv : j)
        s.joints[text(kv.first, "a joint name")] =
          number(kv.second, "joint '" + kv.first.Scalar() + "'");
    }
    if (actions > 1)
      fail(n, "a step does one thing: plan, search_event, path_time, style, joints or reachability");
    if (n["camera"])
      s.camera = camera(n["camera"]);
    if (n["layers"])
      s.layers = layers(n["layers"]);
    if (n["screenshot"])
      s.screenshot = screenshot(n["screenshot"], used);
    if (actions == 0 && !s.camera && !s.layers && s.screenshot.empty())
      fail(n, "an empty step");
    return s;
  }

  Scenario scenario(const YAML::Node& root) const
  {
    if (!root.IsMap())
      throw LoadError(source_, "a scenario file is a YAML mapping");
    onlyKeys(root,
      { "graspbox_scenario", "name", "scene", "robot", "hand", "object", "mass", "object_pose",
        "camera", "image", "layers", "screenshot", "steps" },
      "the scenario");
    if (!root["graspbox_scenario"])
      throw LoadError(source_, "missing 'graspbox_scenario: 1' (format version)");
    if (integer(root["graspbox_scenario"], "graspbox_scenario") != 1)
      fail(root["graspbox_scenario"],
        "unsupported graspbox_scenario version " + root["graspbox_scenario"].Scalar());
    Scenario sc;
    sc.camera.preset = "iso";
    if (root["name"])
      sc.name = text(root["name"], "'name'");
    if (root["scene"])
      sc.sceneFile = file(root["scene"], "scene");
    if (root["robot"])
      sc.robotFile = file(root["robot"], "robot");
    if (root["hand"])
      sc.handFile = file(root["hand"], "hand");
    if (root["object"])
      sc.objectFile = file(root["object"], "object");
    if (!sc.robotFile.empty() && !sc.sceneFile.empty())
      fail(root["robot"], "give either 'scene' or 'robot' (with 'hand' and 'object'), not both");
    if (!sc.handFile.empty() && sc.robotFile.empty())
      fail(root["hand"], "'hand' needs 'robot' (a scene file names its own hand)");
    if (root["mass"])
    {
      sc.mass = number(root["mass"], "'mass'");
      if (*sc.mass <= 0)
        fail(root["mass"], "'mass' must be > 0 kg");
    }
    if (root["object_pose"])
      sc.objectPose = pose(root["object_pose"]);
    if (root["camera"])
      sc.camera = camera(root["camera"]);
    if (const YAML::Node im = root["image"])
    {
      if (!im.IsMap())
        fail(im, "'image' must be a mapping {width, height}");
      onlyKeys(im, { "width", "height" }, "image");
      if (im["width"])
        sc.width = integer(im["width"], "image width");
      if (im["height"])
        sc.height = integer(im["height"], "image height");
      if (sc.width < 16 || sc.width > 4096 || sc.height < 16 || sc.height > 4096)
        fail(im, "image width and height must be between 16 and 4096 pixels");
    }
    if (root["layers"])
    {
      sc.layers = layers(root["layers"]);
      sc.layersGiven = true;
    }
    std::set<std::string> used;
    if (const YAML::Node steps = root["steps"])
    {
      if (!steps.IsSequence())
        fail(steps, "'steps' must be a list");
      bounded(steps, "'steps'");
      for (const auto& s : steps)
        sc.steps.push_back(step(s, used));
      if (root["screenshot"])
        fail(root["screenshot"], "with 'steps', each step names its own screenshot");
      bool any = false;
      for (const auto& s : sc.steps)
        any = any || !s.screenshot.empty();
      if (!any)
        fail(steps, "no step writes a screenshot");
    }
    else if (root["screenshot"])
    {
      sc.screenshot = screenshot(root["screenshot"], used);
    }
    return sc;
  }

private:
  std::string source_;
  fs::path dir_;
};

std::string stemOf(const std::string& file)
{
  std::string name = fs::path(file).filename().string();
  for (const char* suffix : { ".scenario.yaml", ".yaml", ".yml" })
  {
    const std::string s(suffix);
    if (name.size() > s.size() && name.compare(name.size() - s.size(), s.size(), s) == 0)
      return name.substr(0, name.size() - s.size());
  }
  return name;
}

} // namespace

Scenario parseScenario(
  const std::string& text, const std::string& sourceName, const std::string& baseDir)
{
  const InputLimits limits;
  if (text.size() > limits.maxYamlBytes)
    throw LoadError(sourceName,
      "the YAML text is " + std::to_string(text.size()) + " bytes, more than the limit of " +
        std::to_string(limits.maxYamlBytes) + " bytes (InputLimits::maxYamlBytes)");
  // Nesting depth and alias expansion are bounded before yaml-cpp builds the document.
  checkYamlText(text, sourceName, limits);
  YAML::Node root;
  try
  {
    root = YAML::Load(text);
  }
  catch (const YAML::Exception& e)
  {
    throw LoadError(
      sourceName, "malformed YAML: " + e.msg + " (line " + std::to_string(e.mark.line + 1) + ")");
  }
  try
  {
    Scenario sc = Parser(sourceName, fs::path(baseDir)).scenario(root);
    if (sc.name.empty())
      sc.name = stemOf(sourceName);
    return sc;
  }
  catch (const YAML::Exception& e)
  {
    throw LoadError(sourceName, std::string("bad value: ") + e.msg);
  }
}

Scenario loadScenarioFile(const std::string& file)
{
  std::error_code ec;
  if (!fs::is_regular_file(file, ec))
    throw LoadError(file, "no such file");
  const std::string text =
    readBoundedFile(file, InputLimits{}.maxYamlBytes, "YAML", "maxYamlBytes");
  const std::string absolute = fs::absolute(file).lexically_normal().string();
  Scenario sc = parseScenario(text, file, fs::path(absolute).parent_path().string());
  sc.sourceFile = absolute;
  return sc;
}

} // namespace graspbox
