#include "io/SceneFile.h"

#include "util/Error.h"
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
} // namespace

SceneDescription loadSceneFile(const std::string& file)
{
  std::error_code ec;
  if (!fs::is_regular_file(file, ec))
    throw LoadError(file, "no such file");
  YAML::Node root;
  try
  {
    root = YAML::LoadFile(file);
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
    scene.robotFile = resolve(file, dir, root["robot"].as<std::string>(), "robot");
    if (root["hand"] && !root["hand"].IsNull())
      scene.handFile = resolve(file, dir, root["hand"].as<std::string>(), "hand");
    if (root["object"] && !root["object"].IsNull())
      scene.objectFile = resolve(file, dir, root["object"].as<std::string>(), "object");
    if (const YAML::Node env = root["environment"]; env && !env.IsNull())
    {
      if (!env.IsSequence())
        throw LoadError(file, "'environment' must be a list of URDF files");
      for (const auto& e : env)
        scene.environmentFiles.push_back(resolve(file, dir, e.as<std::string>(), "environment"));
    }
    if (const YAML::Node post = root["initial_posture"]; post && !post.IsNull())
    {
      if (!post.IsMap())
        throw LoadError(file, "'initial_posture' must map joint names to angles");
      for (const auto& kv : post)
      {
        const double v = kv.second.as<double>();
        if (!std::isfinite(v))
          throw LoadError(
            file, "initial_posture: joint '" + kv.first.as<std::string>() + "' is not finite");
        scene.initialPosture[kv.first.as<std::string>()] = v;
      }
    }
    for (const auto& kv : root)
    {
      const std::string key = kv.first.as<std::string>();
      if (key != "graspbox_scene" && key != "robot" && key != "hand" && key != "object" &&
        key != "environment" && key != "initial_posture")
        log::warn(file + ": unknown key '" + key + "' ignored");
    }
  }
  catch (const YAML::Exception& e)
  {
    throw LoadError(file, std::string("wrong value type: ") + e.what());
  }
  return scene;
}

} // namespace graspbox
