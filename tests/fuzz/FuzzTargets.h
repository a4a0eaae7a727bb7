#pragma once
// The loader entries the fuzz harnesses drive (tests/fuzz/fuzz_<target>.cpp), shared with the unit
// test that replays tests/fuzz/regressions/ (tests/unit/test_fuzz_regressions.cpp), so that a
// regression input runs through exactly the code path that found it.
//
// Each entry feeds one input to one loader. A graspbox::Error is an expected refusal and is
// swallowed; anything else escaping (std::bad_alloc, a std:: or third-party exception) is a
// finding: the entry prints it and aborts, so that libFuzzer keeps the input. Loaders that read
// files get the input through a per-process work folder that mirrors the resources folder (the
// inputs' relative references to robots, scenes and objects resolve as they do in resources/).
//
// GRASPBOX_SOURCE_DIR (the repository root) must be defined by the build.
#include "io/ContactsFile.h"
#include "io/HandFile.h"
#include "io/MeshLoader.h"
#include "io/ObjectLoader.h"
#include "io/ScenarioFile.h"
#include "io/SceneFile.h"
#include "io/UrdfLoader.h"
#include "util/Error.h"
#include "util/Log.h"

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <string>
#include <unistd.h>

namespace graspbox::fuzz
{

namespace fs = std::filesystem;

inline fs::path resourcesDir()
{
  return fs::path(GRASPBOX_SOURCE_DIR) / "resources";
}

// Mirrors resources/<folder>/ into the work folder: a real folder of symbolic links, one per entry,
// so that inputs can be written beside the resource files without touching the repository.
inline void mirrorFolder(const fs::path& work, const std::string& folder)
{
  fs::create_directories(work / folder);
  std::error_code ec;
  for (const fs::directory_entry& e : fs::directory_iterator(resourcesDir() / folder, ec))
    fs::create_symlink(e.path(), work / folder / e.path().filename(), ec);
}

// One-link URDF an object sidecar can name ("mesh: block.urdf").
constexpr const char* kBlockUrdf = R"(<robot name="block"><link name="block">
<inertial><mass value="0.2"/><inertia ixx="1e-4" iyy="1e-4" izz="1e-4" ixy="0" ixz="0" iyz="0"/>
</inertial><visual><geometry><box size="0.05 0.04 0.03"/></geometry></visual></link></robot>
)";

inline void removeWorkDir();

/// The per-process work folder ($TMPDIR or the system's temporary folder,
/// graspbox_fuzz_<pid>), created with its resource mirror on first use, removed at normal exit.
/// Logging is turned off at the same time: loaders' warnings are not findings.
inline const fs::path& workDir()
{
  static const fs::path dir = []
  {
    log::setLevel(log::Level::Off);
    const fs::path d = fs::temp_directory_path() / ("graspbox_fuzz_" + std::to_string(::getpid()));
    fs::remove_all(d);
    for (const char* folder : { "robots", "scenes", "objects", "scenarios" })
      mirrorFolder(d, folder);
    fs::create_directories(d / "meshes");
    std::ofstream(d / "objects" / "block.urdf") << kBlockUrdf;
    std::atexit(removeWorkDir);
    return d;
  }();
  return dir;
}

inline void removeWorkDir()
{
  std::error_code ec;
  fs::remove_all(workDir(), ec);
}

/// Writes the input to work/<relative> and returns the full path.
inline std::string writeInput(const std::string& relative, const std::string& bytes)
{
  const fs::path p = workDir() / relative;
  std::ofstream out(p, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  out.close();
  if (!out)
  {
    std::fprintf(stderr, "fuzz: cannot write %s\n", p.c_str());
    std::abort();
  }
  return p.string();
}

/// Runs one load: a graspbox::Error is a clean refusal (returns false), success returns true,
/// anything else is reported and aborts.
inline bool runLoad(const char* target, const std::function<void()>& load)
{
  try
  {
    load();
    return true;
  }
  catch (const Error&)
  {
    return false;
  }
  catch (const std::exception& e)
  {
    std::fprintf(
      stderr, "fuzz %s: escaped exception (not graspbox::Error): %s\n", target, e.what());
  }
  catch (...)
  {
    std::fprintf(stderr, "fuzz %s: escaped exception of unknown type\n", target);
  }
  std::fflush(stderr);
  std::abort();
}

/// Mesh of one format: `extension` with its dot (".stl"), as loadMesh dispatches on it.
inline bool loadMeshInput(const std::string& extension, const std::string& bytes)
{
  const std::string file = writeInput("meshes/input" + extension, bytes);
  return runLoad("mesh", [&] { (void)loadMesh(file); });
}

/// A URDF from memory; relative mesh paths resolve in the objects folder, no ROS package path.
inline bool loadUrdfInput(const std::string& bytes)
{
  UrdfLoadOptions options;
  options.useRosPackagePath = false;
  const std::string base = (workDir() / "objects").string();
  return runLoad("urdf", [&] { (void)loadUrdfFromString(bytes, "input.urdf", base, options); });
}

/// The built-in arm/hand, loaded once, that hand files are checked against.
inline const RobotModel& builtinRobot()
{
  static const RobotModel robot =
    loadUrdf((resourcesDir() / "robots/graspbox_arm_hand/arm_hand.urdf").string());
  return robot;
}

/// A hand file, checked against the built-in arm/hand.
inline bool loadHandInput(const std::string& bytes)
{
  const RobotModel& robot = builtinRobot();
  const std::string file = writeInput("robots/input.hand.yaml", bytes);
  return runLoad("hand", [&] { (void)loadHandFile(file, robot); });
}

/// A scene file beside the resource scenes.
inline bool loadSceneInput(const std::string& bytes)
{
  const std::string file = writeInput("scenes/input.scene.yaml", bytes);
  return runLoad("scene", [&] { (void)loadSceneFile(file); });
}

/// An object sidecar beside the resource objects (and block.urdf).
inline bool loadObjectInput(const std::string& bytes)
{
  const std::string file = writeInput("objects/input.object.yaml", bytes);
  return runLoad("object", [&] { (void)loadObject(file); });
}

/// A contacts file from memory.
inline bool loadContactsInput(const std::string& bytes)
{
  return runLoad("contacts", [&] { (void)parseContactsJson(bytes, "input.json"); });
}

/// A headless scenario from memory, its paths resolved in the scenarios folder.
inline bool loadScenarioInput(const std::string& bytes)
{
  const std::string base = (workDir() / "scenarios").string();
  return runLoad("scenario", [&] { (void)parseScenario(bytes, "input.yaml", base); });
}

/// Every target by its name (the folder names under tests/fuzz/corpus and tests/fuzz/regressions).
inline const std::map<std::string, std::function<bool(const std::string&)>>& targets()
{
  using Entry = std::function<bool(const std::string&)>;
  static const std::map<std::string, Entry> all = {
    { "mesh_stl", [](const std::string& b) { return loadMeshInput(".stl", b); } },
    { "mesh_obj", [](const std::string& b) { return loadMeshInput(".obj", b); } },
    { "mesh_ply", [](const std::string& b) { return loadMeshInput(".ply", b); } },
    { "mesh_off", [](const std::string& b) { return loadMeshInput(".off", b); } },
    { "mesh_dae", [](const std::string& b) { return loadMeshInput(".dae", b); } },
    { "mesh_gltf", [](const std::string& b) { return loadMeshInput(".gltf", b); } },
    { "mesh_glb", [](const std::string& b) { return loadMeshInput(".glb", b); } },
    { "urdf", loadUrdfInput },
    { "hand", loadHandInput },
    { "scene", loadSceneInput },
    { "object", loadObjectInput },
    { "contacts", loadContactsInput },
    { "scenario", loadScenarioInput },
  };
  return all;
}

} // namespace graspbox::fuzz
