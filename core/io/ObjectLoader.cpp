// loadObject: mesh files, *.object.yaml sidecars and one-link URDFs.
#include "io/ObjectLoader.h"

#include "geometry/Rpy.h"
#include "io/MeshLoader.h"
#include "io/UrdfLoader.h"
#include "io/YamlBounds.h"
#include "util/Error.h"
#include "util/Log.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <set>
#include <sstream>
#include <yaml-cpp/yaml.h>

namespace graspbox
{

namespace fs = std::filesystem;

namespace
{

bool endsWith(const std::string& s, const std::string& suffix)
{
  return s.size() >= suffix.size() &&
    s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

std::string lower(std::string s)
{
  std::transform(s.begin(), s.end(), s.begin(),
    [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

bool isUrdfName(const std::string& file)
{
  return endsWith(lower(file), ".urdf");
}

std::string numberText(double v)
{
  std::ostringstream s;
  s << v;
  return s.str();
}

Eigen::Matrix3d rpyMatrix(const Eigen::Vector3d& rpy)
{
  return rotationFromRpy(rpy); // URDF convention: fixed axes x (roll), y (pitch), z (yaw)
}

// What a sidecar says; every field optional.
struct Sidecar
{
  std::optional<std::string> name;
  std::optional<std::string> mesh; // resolved against the sidecar's folder
  std::optional<double> mass;
  std::optional<double> unitScale;
  std::optional<Eigen::Isometry3d> pose;
  std::vector<SplitPlane> splitPlanes;
};

class SidecarReader
{
public:
  SidecarReader(std::string file, const InputLimits& limits)
    : file_(std::move(file))
    , limits_(limits)
  {
  }

  Sidecar read()
  {
    // Size, nesting depth and alias expansion are bounded before yaml-cpp builds the document.
    const std::string content = readCheckedYamlFile(file_, limits_);
    YAML::Node root;
    try
    {
      root = YAML::Load(content);
    }
    catch (const YAML::ParserException& e)
    {
      throw LoadError(
        file_, "malformed YAML: line " + std::to_string(e.mark.line + 1) + ": " + e.msg);
    }
    catch (const YAML::Exception& e)
    {
      throw LoadError(file_, std::string("malformed YAML: ") + e.what());
    }
    if (!root.IsMap())
      throw LoadError(file_,
        "an object sidecar must be a YAML map of keys (graspbox_object: 1, "
        "mesh, mass, ...)");
    Sidecar out;
    bool versioned = false;
    for (const auto& kv : root)
    {
      const std::string key = kv.first.as<std::string>("");
      const YAML::Node& v = kv.second;
      if (key == "graspbox_object")
      {
        versioned = true;
        const double version = number(v, key);
        if (version != 1.0)
          throw LoadError(file_,
            "unsupported graspbox_object version " + numberText(version) +
              " (this build reads version 1)");
      }
      else if (key == "name")
        out.name = text(v, key);
      else if (key == "mesh")
        out.mesh = (fs::path(file_).parent_path() / text(v, key)).lexically_normal().string();
      else if (key == "mass")
        out.mass = number(v, key);
      else if (key == "unit_scale")
        out.unitScale = number(v, key);
      else if (key == "pose")
        out.pose = pose(v);
      else if (key == "split_planes")
        out.splitPlanes = planes(v);
      else
        log::warn(file_ + ": unknown key '" + key + "' (ignored)");
    }
    if (!versioned)
      log::warn(file_ + ": no 'graspbox_object: 1' line; reading it as version 1");
    return out;
  }

private:
  [[noreturn]] void bad(const std::string& key, const std::string& expected) const
  {
    throw LoadError(file_, "key '" + key + "': expected " + expected);
  }

  double number(const YAML::Node& v, const std::string& key) const
  {
    if (!v.IsScalar())
      bad(key, "a number");
    double d = 0.0;
    try
    {
      d = v.as<double>();
    }
    catch (const YAML::Exception&)
    {
      bad(key, "a number, got '" + v.Scalar() + "'");
    }
    if (!std::isfinite(d))
      bad(key, "a finite number, got '" + v.Scalar() + "'");
    return d;
  }

  std::string text(const YAML::Node& v, const std::string& key) const
  {
    if (!v.IsScalar() || v.Scalar().empty())
      bad(key, "a non-empty string");
    return v.Scalar();
  }

  Eigen::Vector3d vector3(const YAML::Node& v, const std::string& key) const
  {
    if (!v.IsSequence() || v.size() != 3)
      bad(key, "a list of 3 numbers");
    return Eigen::Vector3d(number(v[0], key), number(v[1], key), number(v[2], key));
  }

  Eigen::Isometry3d pose(const YAML::Node& v) const
  {
    if (!v.IsMap())
      bad("pose", "a map {position: [x, y, z], rpy: [r, p, y]}");
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    for (const auto& kv : v)
    {
      const std::string key = kv.first.as<std::string>("");
      if (key == "position")
        T.translation() = vector3(kv.second, "pose.position");
      else if (key == "rpy")
        T.linear() = rpyMatrix(vector3(kv.second, "pose.rpy"));
      else
        log::warn(file_ + ": unknown key 'pose." + key + "' (ignored)");
    }
    return T;
  }

  std::vector<SplitPlane> planes(const YAML::Node& v) const
  {
    if (!v.IsSequence())
      bad("split_planes", "a list of {normal: [x, y, z], offset: d}");
    if (v.size() > limits_.maxListItems)
      throw LoadError(file_,
        "split_planes has " + std::to_string(v.size()) + " entries, more than the limit of " +
          std::to_string(limits_.maxListItems) + " (InputLimits::maxListItems)");
    std::vector<SplitPlane> out;
    for (std::size_t i = 0; i < v.size(); ++i)
    {
      const YAML::Node& p = v[i];
      const std::string where = "split_planes[" + std::to_string(i) + "]";
      if (!p.IsMap() || !p["normal"])
        bad(where, "a map {normal: [x, y, z], offset: d}");
      SplitPlane plane;
      Eigen::Vector3d n = Eigen::Vector3d::Zero();
      double offset = 0.0;
      for (const auto& kv : p)
      {
        const std::string key = kv.first.as<std::string>("");
        if (key == "normal")
          n = vector3(kv.second, where + ".normal");
        else if (key == "offset")
          offset = number(kv.second, where + ".offset");
        else
          log::warn(file_ + ": unknown key '" + where + "." + key + "' (ignored)");
      }
      const double len = n.norm();
      if (!(len > 1e-12))
        throw LoadError(file_, where + ": the normal must not be zero");
      plane.normal = n / len;
      plane.offset = offset / len;
      out.push_back(plane);
    }
    return out;
  }

  std::string file_;
  InputLimits limits_;
};

// The surface and what the surface file itself says.
struct Surface
{
  Mesh mesh;
  std::string meshFile; // the file the triangles came from, for errors
  std::optional<double> mass;
  std::string name;
};

Mesh linkSurface(const Link& link)
{
  Mesh out;
  const std::vector<Geometry>& geoms = link.visuals.empty() ? link.collisions : link.visuals;
  for (const Geometry& g : geoms)
    out.append(g.toMesh().transformed(g.origin));
  return out;
}

Surface readSurface(const std::string& file, double unitScale, const ObjectLoadOptions& options)
{
  Surface s;
  s.name = fs::path(file).stem().string();
  s.meshFile = file;
  if (isUrdfName(file))
  {
    UrdfLoadOptions uo;
    uo.packagePaths = options.packagePaths;
    uo.limits = options.limits;
    // An object's meshes together are one object: the object size limit bounds them all.
    uo.limits.maxRobotTriangles = std::min(uo.limits.maxRobotTriangles, uo.limits.maxTriangles);
    const RobotModel robot = loadUrdf(file, uo);
    if (robot.links().size() != 1)
      throw LoadError(file,
        "an object URDF must have exactly one link, this one has " +
          std::to_string(robot.links().size()));
    const Link& link = robot.links().front();
    s.mesh = linkSurface(link);
    const std::vector<Geometry>& geoms = link.visuals.empty() ? link.collisions : link.visuals;
    if (geoms.size() == 1 && geoms.front().kind == Geometry::Kind::Mesh)
      s.meshFile = geoms.front().meshFile;
    if (s.mesh.empty())
      throw LoadError(file, "link '" + link.name + "' has no visual or collision geometry");
    if (unitScale != 1.0)
      s.mesh.scale(Eigen::Vector3d::Constant(unitScale));
    if (link.mass > 0.0)
      s.mass = link.mass;
    if (!robot.name().empty())
      s.name = robot.name();
    return s;
  }
  MeshLoadOptions mo;
  mo.unitScale = unitScale;
  mo.limits = options.limits;
  s.mesh = loadMesh(file, mo);
  return s;
}

} // namespace

bool isObjectSidecarName(const std::string& file)
{
  const std::string l = lower(file);
  return endsWith(l, ".yaml") || endsWith(l, ".yml");
}

ObjectModel loadObject(const std::string& file, const ObjectLoadOptions& options)
{
  std::error_code ec;
  if (!fs::exists(file, ec))
    throw LoadError(file, "no such file");

  // The sidecar: the file itself, or <stem>.object.yaml beside a mesh or URDF.
  Sidecar side;
  std::string surfaceFile = file;
  if (isObjectSidecarName(file))
  {
    side = SidecarReader(file, options.limits).read();
    if (!side.mesh)
      throw LoadError(file, "no 'mesh:' key naming the object's mesh file");
    surfaceFile = *side.mesh;
    if (isObjectSidecarName(surfaceFile))
      throw LoadError(file, "'mesh:' names another sidecar ('" + surfaceFile + "')");
    if (!fs::exists(surfaceFile, ec))
      throw LoadError(file, "mesh '" + surfaceFile + "' not found");
  }
  else
  {
    const fs::path p(file);
    for (const char* ext : { ".object.yaml", ".object.yml" })
    {
      const fs::path beside = p.parent_path() / (p.stem().string() + ext);
      if (fs::is_regular_file(beside, ec))
      {
        side = SidecarReader(beside.string(), options.limits).read();
        if (side.mesh && fs::path(*side.mesh).lexically_normal() != p.lexically_normal() &&
          fs::weakly_canonical(*side.mesh, ec) != fs::weakly_canonical(p, ec))
          log::warn(beside.string() + ": 'mesh:' names '" + *side.mesh + "', but '" + file +
            "' was given; using the given file");
        break;
      }
    }
  }

  const double unitScale = options.unitScale ? *options.unitScale : side.unitScale.value_or(1.0);
  if (!(std::isfinite(unitScale) && unitScale > 0.0))
    throw LoadError(file, "unit scale must be > 0, got " + numberText(unitScale));

  Surface surface = readSurface(surfaceFile, unitScale, options);

  ObjectModel object;
  object.sourceFile = file;
  object.name = options.name ? *options.name : side.name ? *side.name : surface.name;

  std::optional<double> mass = options.mass ? options.mass : side.mass ? side.mass : surface.mass;
  if (!mass)
    throw LoadError(file,
      "no mass given: pass --mass KG (or add 'mass:' to a sidecar " +
        fs::path(file).stem().string() + ".object.yaml)");
  if (!(std::isfinite(*mass) && *mass > 0.0))
    throw LoadError(file, "mass must be > 0 kg, got " + numberText(*mass));
  object.mass = *mass;

  if (options.pose)
    object.pose = *options.pose;
  else if (side.pose)
    object.pose = *side.pose;
  object.poseGiven = options.pose.has_value() || side.pose.has_value();
  if (!object.pose.matrix().allFinite())
    throw LoadError(file, "the pose is not finite");
  object.splitPlanes = side.splitPlanes;

  try
  {
    requireSolid(surface.mesh, surface.meshFile.c_str());
  }
  catch (const GeometryError& e)
  {
    throw LoadError(
      surface.meshFile, std::string("cannot serve as an object surface: ") + e.what());
  }
  if (const EdgeReport edges = checkEdges(surface.mesh); !edges.boundaryFree())
    log::warn(surface.meshFile + ": the surface is not closed (" +
      std::to_string(edges.boundaryEdges) + " open edges); its volume is approximate");
  else if (edges.nonManifoldEdges > 0)
    log::info(surface.meshFile + ": the surface is closed but pinched along " +
      std::to_string(edges.nonManifoldEdges) + " non-manifold edges");
  object.mesh = std::move(surface.mesh);
  return object;
}

} // namespace graspbox
