#include "io/SceneFile.h"

#include "geometry/Rpy.h"
#include "io/YamlBounds.h"
#include "util/AtomicFile.h"
#include "util/Error.h"
#include "util/Format.h"
#include "util/Log.h"

#include <cmath>
#include <filesystem>
#include <yaml-cpp/yaml.h>

namespace graspbox
{
namespace fs = std::filesystem;

namespace
{
std::string resolve(
  const std::string& file, const fs::path& dir, const std::string& value, const char* key)
{
  if (value.empty())
    throw LoadError(file, std::string("'") + key + "' is empty");
  fs::path p(value);
  if (p.is_relative())
    p = dir / p;
  p = p.lexically_normal();
  std::error_code ec;
  if (!fs::exists(p, ec))
    throw LoadError(file, std::string("'") + key + "' names a missing file: " + p.string());
  return p.string();
}

/// `support: {link: NAME, spot: [x, y]}`, both optional.
void readSupport(const std::string& file, const YAML::Node& support, SceneDescription& scene)
{
  if (!support.IsMap())
    throw LoadError(file, "'support' must be a map {link: NAME, spot: [x, y]}");
  for (const auto& kv : support)
  {
    const std::string key = kv.first.as<std::string>();
    if (key == "link")
      scene.supportLink = kv.second.as<std::string>();
    else if (key == "spot")
    {
      if (!kv.second.IsSequence() || kv.second.size() != 2)
        throw LoadError(file, "'support.spot' must be [x, y] (world, m)");
      const Eigen::Vector2d spot(kv.second[0].as<double>(), kv.second[1].as<double>());
      if (!spot.allFinite())
        throw LoadError(file, "'support.spot' is not finite");
      scene.supportSpot = spot;
    }
    else
      log::warn(file + ": unknown key 'support." + key + "' ignored");
  }
}
/// `{xyz: [x, y, z], rpy: [r, p, y]}`, both optional (m, rad; R = Rz(y) Ry(p) Rx(r)).
Eigen::Isometry3d readPose(const std::string& file, const YAML::Node& node, const std::string& key)
{
  if (!node.IsMap())
    throw LoadError(file, "'" + key + "' must be a map {xyz: [x, y, z], rpy: [r, p, y]}");
  Eigen::Vector3d xyz = Eigen::Vector3d::Zero(), rpy = Eigen::Vector3d::Zero();
  for (const auto& kv : node)
  {
    const std::string k = kv.first.as<std::string>();
    if (k != "xyz" && k != "rpy" && k != "link")
      log::warn(file + ": unknown key '" + key + "." + k + "' ignored");
    if (k != "xyz" && k != "rpy")
      continue;
    if (!kv.second.IsSequence() || kv.second.size() != 3)
      throw LoadError(file, "'" + key + "." + k + "' must be 3 numbers");
    Eigen::Vector3d& v = k == "xyz" ? xyz : rpy;
    for (int i = 0; i < 3; ++i)
      v[i] = kv.second[i].as<double>();
    if (!v.allFinite())
      throw LoadError(file, "'" + key + "." + k + "' is not finite");
  }
  return poseFromXyzRpy(xyz, rpy);
}

/// A number > 0 and finite at `key` of `node`.
double readPositive(const std::string& file, const YAML::Node& node, const std::string& key)
{
  const double v = node.as<double>();
  if (!std::isfinite(v) || v <= 0.0)
    throw LoadError(file, "'" + key + "' must be a number > 0");
  return v;
}

/// `object: FILE` or `object: {file: FILE, pose: {xyz, rpy}, mass: KG, unit_scale: S}`.
void readObject(
  const std::string& file, const fs::path& dir, const YAML::Node& node, SceneDescription& scene)
{
  if (node.IsScalar())
  {
    scene.objectFile = resolve(file, dir, node.as<std::string>(), "object");
    return;
  }
  if (!node.IsMap() || !node["file"])
    throw LoadError(
      file, "'object' must be an object file or a map {file, pose: {xyz, rpy}, mass, unit_scale}");
  for (const auto& kv : node)
  {
    const std::string k = kv.first.as<std::string>();
    if (k != "file" && k != "pose" && k != "mass" && k != "unit_scale")
      log::warn(file + ": unknown key 'object." + k + "' ignored");
  }
  scene.objectFile = resolve(file, dir, node["file"].as<std::string>(), "object.file");
  if (node["pose"])
    scene.objectPose = readPose(file, node["pose"], "object.pose");
  if (node["mass"])
    scene.objectMass = readPositive(file, node["mass"], "object.mass");
  if (node["unit_scale"])
    scene.objectUnitScale = readPositive(file, node["unit_scale"], "object.unit_scale");
}

/// `robot: FILE` or `robot: {urdf: FILE | arm: ARM, hand: HAND, mount: {...}, base: {...}}`.
void readRobot(
  const std::string& file, const fs::path& dir, const YAML::Node& node, SceneDescription& scene)
{
  if (node.IsScalar())
  {
    scene.robotFile = resolve(file, dir, node.as<std::string>(), "robot");
    return;
  }
  if (!node.IsMap())
    throw LoadError(file, "'robot' must be a URDF file or a map {arm, hand, mount, base}");
  for (const auto& kv : node)
  {
    const std::string k = kv.first.as<std::string>();
    if (k != "urdf" && k != "arm" && k != "hand" && k != "mount" && k != "base")
      log::warn(file + ": unknown key 'robot." + k + "' ignored");
  }
  if (node["base"])
    scene.basePose = readPose(file, node["base"], "robot.base");
  if (node["urdf"])
  {
    if (node["arm"] || node["hand"] || node["mount"])
      throw LoadError(file, "'robot' has 'urdf' and 'arm'/'hand'/'mount': one robot or two parts");
    scene.robotFile = resolve(file, dir, node["urdf"].as<std::string>(), "robot.urdf");
    return;
  }
  if (!node["arm"] || !node["hand"])
    throw LoadError(file, "'robot' needs 'urdf', or 'arm' and 'hand' (with 'mount')");
  scene.armFile = resolve(file, dir, node["arm"].as<std::string>(), "robot.arm");
  scene.robotFile = resolve(file, dir, node["hand"].as<std::string>(), "robot.hand");
  const YAML::Node mount = node["mount"];
  if (!mount || !mount.IsMap() || !mount["link"])
    throw LoadError(file,
      "'robot.mount' must name the arm link the hand goes on: "
      "{link: NAME, xyz: [x, y, z], rpy: [r, p, y]}");
  scene.mount.link = mount["link"].as<std::string>();
  scene.mount.transform = readPose(file, mount, "robot.mount");
}
} // namespace

SceneDescription loadSceneFile(const std::string& file)
{
  std::error_code ec;
  if (!fs::is_regular_file(file, ec))
    throw LoadError(file, "no such file");
  // Size, nesting depth and alias expansion are bounded before yaml-cpp builds the document.
  const InputLimits limits;
  const std::string text = readCheckedYamlFile(file, limits);
  YAML::Node root;
  try
  {
    root = YAML::Load(text);
  }
  catch (const YAML::Exception& e)
  {
    throw LoadError(file, std::string("malformed YAML: ") + e.what());
  }
  if (!root.IsMap())
    throw LoadError(file, "a scene file is a YAML mapping");
  SceneDescription scene;
  scene.sourceFile = fs::absolute(file).lexically_normal().string();
  const fs::path dir = fs::path(scene.sourceFile).parent_path();
  try
  {
    if (!root["graspbox_scene"])
      throw LoadError(file, "missing 'graspbox_scene: 1' (format version)");
    if (root["graspbox_scene"].as<int>() != 1)
      throw LoadError(
        file, "unsupported graspbox_scene version " + root["graspbox_scene"].as<std::string>());
    if (!root["robot"])
      throw LoadError(file, "missing 'robot'");
    readRobot(file, dir, root["robot"], scene);
    if (root["hand"] && !root["hand"].IsNull())
      scene.handFile = resolve(file, dir, root["hand"].as<std::string>(), "hand");
    if (root["object"] && !root["object"].IsNull())
      readObject(file, dir, root["object"], scene);
    if (const YAML::Node env = root["environment"]; env && !env.IsNull())
    {
      if (!env.IsSequence())
        throw LoadError(file, "'environment' must be a list of URDF files");
      if (env.size() > limits.maxListItems)
        throw LoadError(file,
          "'environment' has " + std::to_string(env.size()) + " entries, more than the limit of " +
            std::to_string(limits.maxListItems) + " (InputLimits::maxListItems)");
      for (const auto& e : env)
        scene.environmentFiles.push_back(resolve(file, dir, e.as<std::string>(), "environment"));
    }
    if (const YAML::Node post = root["initial_posture"]; post && !post.IsNull())
    {
      if (!post.IsMap())
        throw LoadError(file, "'initial_posture' must map joint names to angles");
      if (post.size() > limits.maxListItems)
        throw LoadError(file,
          "'initial_posture' has " + std::to_string(post.size()) +
            " entries, more than the limit of " + std::to_string(limits.maxListItems) +
            " (InputLimits::maxListItems)");
      for (const auto& kv : post)
      {
        const double v = kv.second.as<double>();
        if (!std::isfinite(v))
          throw LoadError(
            file, "initial_posture: joint '" + kv.first.as<std::string>() + "' is not finite");
        scene.initialPosture[kv.first.as<std::string>()] = v;
      }
    }
    if (const YAML::Node support = root["support"]; support && !support.IsNull())
      readSupport(file, support, scene);
    for (const auto& kv : root)
    {
      const std::string key = kv.first.as<std::string>();
      if (key != "graspbox_scene" && key != "robot" && key != "hand" && key != "object" &&
        key != "environment" && key != "initial_posture" && key != "support")
        log::warn(file + ": unknown key '" + key + "' ignored");
    }
  }
  catch (const YAML::Exception& e)
  {
    throw LoadError(file, std::string("wrong value type: ") + e.what());
  }
  return scene;
}

// ----------------------------------------------------------------------------------------- write

namespace
{
/// `value` (absolute, or relative to the working folder) as seen from the folder `dir`.
std::string relativeTo(const fs::path& dir, const std::string& value)
{
  const fs::path target = fs::absolute(fs::path(value)).lexically_normal();
  const fs::path rel = target.lexically_relative(dir);
  return rel.empty() ? target.string() : rel.string();
}

void writePose(YAML::Emitter& out, const Eigen::Isometry3d& T, const std::string* link = nullptr)
{
  if (!T.matrix().allFinite())
    throw InvalidArgument("saveSceneFile: a pose is not finite");
  const Eigen::Vector3d rpy = rpyFromRotation(T.linear());
  out << YAML::Flow << YAML::BeginMap;
  if (link)
    out << YAML::Key << "link" << YAML::Value << *link;
  out << YAML::Key << "xyz" << YAML::Value << YAML::Flow << YAML::BeginSeq
      << formatExact(T.translation().x()) << formatExact(T.translation().y())
      << formatExact(T.translation().z()) << YAML::EndSeq;
  out << YAML::Key << "rpy" << YAML::Value << YAML::Flow << YAML::BeginSeq << formatExact(rpy.x())
      << formatExact(rpy.y()) << formatExact(rpy.z()) << YAML::EndSeq;
  out << YAML::EndMap;
}

void writeRobot(YAML::Emitter& out, const fs::path& dir, const SceneDescription& scene)
{
  out << YAML::Key << "robot" << YAML::Value;
  if (scene.armFile.empty() && !scene.basePose)
  {
    out << relativeTo(dir, scene.robotFile);
    return;
  }
  out << YAML::BeginMap;
  if (scene.armFile.empty())
    out << YAML::Key << "urdf" << YAML::Value << relativeTo(dir, scene.robotFile);
  else
  {
    out << YAML::Key << "arm" << YAML::Value << relativeTo(dir, scene.armFile);
    out << YAML::Key << "hand" << YAML::Value << relativeTo(dir, scene.robotFile);
    out << YAML::Key << "mount" << YAML::Value;
    writePose(out, scene.mount.transform, &scene.mount.link);
  }
  if (scene.basePose)
  {
    out << YAML::Key << "base" << YAML::Value;
    writePose(out, *scene.basePose);
  }
  out << YAML::EndMap;
}

/// `object: FILE`, or the map with the pose, mass and unit scale the scene gives.
void writeObject(YAML::Emitter& out, const fs::path& dir, const SceneDescription& scene)
{
  out << YAML::Key << "object" << YAML::Value;
  if (!scene.objectPose && !scene.objectMass && !scene.objectUnitScale)
  {
    out << relativeTo(dir, scene.objectFile);
    return;
  }
  out << YAML::BeginMap << YAML::Key << "file" << YAML::Value << relativeTo(dir, scene.objectFile);
  if (scene.objectPose)
  {
    out << YAML::Key << "pose" << YAML::Value;
    writePose(out, *scene.objectPose);
  }
  const std::pair<const char*, const std::optional<double>*> numbers[] = {
    { "mass", &scene.objectMass }, { "unit_scale", &scene.objectUnitScale }
  };
  for (const auto& [key, value] : numbers)
    if (*value)
    {
      if (!std::isfinite(**value) || **value <= 0.0)
        throw InvalidArgument(std::string("saveSceneFile: object.") + key + " must be > 0");
      out << YAML::Key << key << YAML::Value << formatExact(**value);
    }
  out << YAML::EndMap;
}

void writeSupport(YAML::Emitter& out, const SceneDescription& scene)
{
  if (scene.supportLink.empty() && !scene.supportSpot)
    return;
  out << YAML::Key << "support" << YAML::Value << YAML::Flow << YAML::BeginMap;
  if (!scene.supportLink.empty())
    out << YAML::Key << "link" << YAML::Value << scene.supportLink;
  if (scene.supportSpot)
  {
    if (!scene.supportSpot->allFinite())
      throw InvalidArgument("saveSceneFile: support.spot is not finite");
    out << YAML::Key << "spot" << YAML::Value << YAML::Flow << YAML::BeginSeq
        << formatExact(scene.supportSpot->x()) << formatExact(scene.supportSpot->y())
        << YAML::EndSeq;
  }
  out << YAML::EndMap;
}
} // namespace

void saveSceneFile(const SceneDescription& scene, const std::string& file)
{
  if (scene.robotFile.empty())
    throw InvalidArgument("saveSceneFile: the scene has no robot file");
  const fs::path dir = fs::absolute(fs::path(file)).lexically_normal().parent_path();
  YAML::Emitter out;
  out << YAML::BeginMap;
  out << YAML::Key << "graspbox_scene" << YAML::Value << 1;
  writeRobot(out, dir, scene);
  if (!scene.handFile.empty())
    out << YAML::Key << "hand" << YAML::Value << relativeTo(dir, scene.handFile);
  if (!scene.environmentFiles.empty())
  {
    out << YAML::Key << "environment" << YAML::Value << YAML::Flow << YAML::BeginSeq;
    for (const auto& e : scene.environmentFiles)
      out << relativeTo(dir, e);
    out << YAML::EndSeq;
  }
  if (!scene.objectFile.empty())
    writeObject(out, dir, scene);
  if (!scene.initialPosture.empty())
  {
    out << YAML::Key << "initial_posture" << YAML::Value << YAML::Flow << YAML::BeginMap;
    for (const auto& [joint, angle] : scene.initialPosture)
    {
      if (!std::isfinite(angle))
        throw InvalidArgument(
          "saveSceneFile: initial_posture: joint '" + joint + "' is not finite");
      out << YAML::Key << joint << YAML::Value << formatExact(angle);
    }
    out << YAML::EndMap;
  }
  writeSupport(out, scene);
  out << YAML::EndMap;
  if (!out.good())
    throw InvalidArgument(std::string("saveSceneFile: ") + out.GetLastError());
  writeFileAtomically(file,
    std::string("# Graspbox scene (docs/builtin-model.md, \"Scene files\"); paths relative to this "
                "file.\n") +
      out.c_str() + "\n");
}

} // namespace graspbox
