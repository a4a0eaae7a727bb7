// loadUrdf: TinyXML pre-checks (syntax with a line number, non-finite numbers), urdfdom for the
// URDF semantics (its console_bridge output captured instead of printed), then the mapping to
// RobotModel with meshes loaded through MeshLoader.
#include "io/UrdfLoader.h"

#include "io/MeshLoader.h"
#include "io/MeshPrescan.h"
#include "io/PackagePath.h"
#include "io/XmlBounds.h"
#include "util/Error.h"
#include "util/Log.h"

#include <array>
#include <cmath>
#include <console_bridge/console.h>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <set>
#include <sstream>
#include <tinyxml.h>
#include <urdf_parser/urdf_parser.h>

namespace graspbox
{

namespace fs = std::filesystem;

namespace
{

// --- console_bridge capture ---------------------------------------------------------------------

class CaptureHandler : public console_bridge::OutputHandler
{
public:
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override
  {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_ERROR)
      errors.push_back(text);
    else if (level == console_bridge::CONSOLE_BRIDGE_LOG_WARN)
      warnings.push_back(text);
  }
  std::vector<std::string> errors, warnings;
};

std::mutex& consoleBridgeMutex()
{
  static std::mutex m;
  return m;
}

std::string oneLine(std::string s)
{
  for (char& c : s)
    if (c == '\n' || c == '\r' || c == '\t')
      c = ' ';
  while (!s.empty() && s.back() == ' ')
    s.pop_back();
  return s;
}

// --- XML pre-checks
// -------------------------------------------------------------------------------

const std::set<std::string>& numericAttributes()
{
  static const std::set<std::string> names{ "xyz", "rpy", "value", "lower", "upper", "velocity",
    "effort", "size", "radius", "length", "scale", "rgba", "multiplier", "offset", "ixx", "ixy",
    "ixz", "iyy", "iyz", "izz", "damping", "friction", "soft_lower_limit", "soft_upper_limit",
    "k_position", "k_velocity", "rising", "falling" };
  return names;
}

// Returns the first token of `value` that reads as a number but is NaN or infinite.
std::string nonFiniteToken(const std::string& value)
{
  std::istringstream in(value);
  std::string token;
  while (in >> token)
  {
    char* end = nullptr;
    const double d = std::strtod(token.c_str(), &end);
    if (end != token.c_str() && *end == '\0' && !std::isfinite(d))
      return token;
  }
  return "";
}

// "<origin> of joint 'j'" for an element, naming its nearest named ancestor.
std::string describe(const TiXmlElement* e)
{
  std::string where = "<" + std::string(e->Value()) + ">";
  for (const TiXmlNode* n = e->Parent(); n; n = n->Parent())
  {
    const TiXmlElement* p = n->ToElement();
    if (!p)
      continue;
    const std::string tag = p->Value();
    if ((tag == "link" || tag == "joint" || tag == "material") && p->Attribute("name"))
      return where + " of " + tag + " '" + *p->Attribute(std::string("name")) + "'";
  }
  return where;
}

void checkFinite(const TiXmlElement* e, const std::string& file)
{
  for (const TiXmlAttribute* a = e->FirstAttribute(); a; a = a->Next())
  {
    if (!numericAttributes().count(a->Name()))
      continue;
    const std::string bad = nonFiniteToken(a->ValueStr());
    if (!bad.empty())
      throw LoadError(file,
        "non-finite number '" + bad + "' in attribute " + a->Name() + " of " + describe(e) +
          " (line " + std::to_string(e->Row()) + ")");
  }
  for (const TiXmlElement* c = e->FirstChildElement(); c; c = c->NextSiblingElement())
    checkFinite(c, file);
}

// --- mapping
// --------------------------------------------------------------------------------------

Eigen::Isometry3d toIsometry(const urdf::Pose& p)
{
  double x, y, z, w;
  p.rotation.getQuaternion(x, y, z, w);
  Eigen::Quaterniond q(w, x, y, z);
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  const double n = q.norm();
  if (n > 0.0 && std::isfinite(n))
    T.linear() = q.normalized().toRotationMatrix();
  else
    T.linear().setConstant(std::numeric_limits<double>::quiet_NaN());
  T.translation() = Eigen::Vector3d(p.position.x, p.position.y, p.position.z);
  return T;
}

const char* jointTypeName(int type)
{
  switch (type)
  {
    case urdf::Joint::REVOLUTE:
      return "revolute";
    case urdf::Joint::CONTINUOUS:
      return "continuous";
    case urdf::Joint::PRISMATIC:
      return "prismatic";
    case urdf::Joint::FLOATING:
      return "floating";
    case urdf::Joint::PLANAR:
      return "planar";
    case urdf::Joint::FIXED:
      return "fixed";
    default:
      return "unknown";
  }
}

class Builder
{
public:
  Builder(std::string file, std::string baseDir, const UrdfLoadOptions& options)
    : file_(std::move(file))
    , baseDir_(std::move(baseDir))
    , searchPath_(packageSearchPath(options.packagePaths, options.useRosPackagePath))
    , limits_(options.limits)
  {
  }

  // Pre-scans every mesh the links name, each distinct (file, scale) once, and refuses the robot
  // when their triangles together exceed limits.maxRobotTriangles, before any mesh is loaded.
  // Meshes that cannot be resolved or read are left to geometry(), which reports them in order.
  void checkMeshBudget(const urdf::ModelInterface& model)
  {
    std::set<std::pair<std::string, std::array<double, 3>>> seen;
    std::map<std::string, std::uint64_t> triangles;
    std::uint64_t total = 0;
    auto count = [&](const urdf::GeometrySharedPtr& g)
    {
      if (!g || g->type != urdf::Geometry::MESH)
        return;
      const auto& m = static_cast<const urdf::Mesh&>(*g);
      std::string path;
      try
      {
        path = resolveResourcePath(m.filename, baseDir_, searchPath_);
      }
      catch (const InvalidArgument&)
      {
        return;
      }
      if (!seen.insert({ path, { m.scale.x, m.scale.y, m.scale.z } }).second)
        return;
      if (!triangles.count(path))
      {
        try
        {
          triangles[path] = prescanMesh(path, limits_).triangles;
        }
        catch (const LoadError&)
        {
          triangles[path] = 0; // reported by geometry() with the link's name
        }
      }
      total += triangles[path];
      if (total > limits_.maxRobotTriangles)
        throw LoadError(file_,
          "more than " + std::to_string(limits_.maxRobotTriangles) +
            " triangles in all its meshes (InputLimits::maxRobotTriangles)");
    };
    for (const auto& [name, link] : model.links_)
    {
      if (!link)
        continue;
      for (const urdf::VisualSharedPtr& v : link->visual_array)
        if (v)
          count(v->geometry);
      for (const urdf::CollisionSharedPtr& c : link->collision_array)
        if (c)
          count(c->geometry);
    }
  }

  Geometry geometry(const urdf::GeometrySharedPtr& g, const urdf::Pose& origin,
    const std::string& link, const char* role)
  {
    const std::string where = "link '" + link + "' " + role + ": ";
    if (!g)
      throw LoadError(file_, where + "no geometry");
    Geometry out;
    out.origin = toIsometry(origin);
    switch (g->type)
    {
      case urdf::Geometry::BOX:
      {
        const auto& b = static_cast<const urdf::Box&>(*g);
        out.kind = Geometry::Kind::Box;
        out.size = Eigen::Vector3d(b.dim.x, b.dim.y, b.dim.z);
        break;
      }
      case urdf::Geometry::CYLINDER:
      {
        const auto& c = static_cast<const urdf::Cylinder&>(*g);
        out.kind = Geometry::Kind::Cylinder;
        out.radius = c.radius;
        out.length = c.length;
        break;
      }
      case urdf::Geometry::SPHERE:
      {
        out.kind = Geometry::Kind::Sphere;
        out.radius = static_cast<const urdf::Sphere&>(*g).radius;
        break;
      }
      case urdf::Geometry::MESH:
      {
        const auto& m = static_cast<const urdf::Mesh&>(*g);
        out.kind = Geometry::Kind::Mesh;
        const Eigen::Vector3d scale(m.scale.x, m.scale.y, m.scale.z);
        if (!scale.allFinite() || (scale.array() == 0.0).any())
          throw LoadError(
            file_, where + "mesh '" + m.filename + "' has a zero or non-finite scale");
        std::string path;
        try
        {
          path = resolveResourcePath(m.filename, baseDir_, searchPath_);
        }
        catch (const InvalidArgument& e)
        {
          throw LoadError(file_, where + "mesh '" + m.filename + "': " + e.what());
        }
        out.meshFile = path;
        out.mesh = mesh(path, scale, m.filename, where);
        break;
      }
    }
    return out;
  }

  // Each file is read once; each (file, scale) pair is scaled once.
  std::shared_ptr<const Mesh> mesh(const std::string& path, const Eigen::Vector3d& scale,
    const std::string& written, const std::string& where)
  {
    std::error_code ec;
    if (!fs::is_regular_file(path, ec))
      throw LoadError(
        file_, where + "mesh '" + written + "' not found (looked for '" + path + "')");
    const auto key = std::make_pair(path, std::array<double, 3>{ scale.x(), scale.y(), scale.z() });
    if (auto it = scaled_.find(key); it != scaled_.end())
      return it->second;
    std::shared_ptr<const Mesh> raw;
    if (auto it = raw_.find(path); it != raw_.end())
      raw = it->second;
    else
    {
      try
      {
        MeshLoadOptions mo;
        mo.limits = limits_;
        raw = std::make_shared<const Mesh>(loadMesh(path, mo));
      }
      catch (const LoadError& e)
      {
        throw LoadError(file_, where + "mesh " + e.what());
      }
      raw_[path] = raw;
    }
    std::shared_ptr<const Mesh> result = raw;
    if (scale != Eigen::Vector3d::Ones())
    {
      auto copy = std::make_shared<Mesh>(*raw);
      copy->scale(scale);
      result = copy;
    }
    scaled_[key] = result;
    return result;
  }

  void material(Geometry& g, const urdf::MaterialSharedPtr& m, const std::string& link)
  {
    if (!m)
      return;
    const Eigen::Vector4d rgba(m->color.r, m->color.g, m->color.b, m->color.a);
    // urdfdom leaves (0,0,0,1) when a material has a texture but no <color>: keep the default.
    const bool noColor = !m->texture_filename.empty() && rgba == Eigen::Vector4d(0, 0, 0, 1);
    if (!noColor)
      g.rgba = rgba.cwiseMax(0.0).cwiseMin(1.0);
    if (!m->texture_filename.empty())
    {
      std::string path;
      try
      {
        path = resolveResourcePath(m->texture_filename, baseDir_, searchPath_);
      }
      catch (const InvalidArgument&)
      {
      }
      std::error_code ec;
      if (path.empty() || !fs::exists(path, ec))
        log::warn(file_ + ": link '" + link + "': material '" + m->name + "' names texture '" +
          m->texture_filename + "' which is absent (ignored)");
    }
  }

  std::size_t meshFilesRead() const
  {
    return raw_.size();
  }

private:
  std::string file_;
  std::string baseDir_;
  std::vector<std::string> searchPath_;
  InputLimits limits_;
  std::map<std::string, std::shared_ptr<const Mesh>> raw_;
  std::map<std::pair<std::string, std::array<double, 3>>, std::shared_ptr<const Mesh>> scaled_;
};

urdf::ModelInterfaceSharedPtr parseWithUrdfdom(const std::string& xml, const std::string& file)
{
  CaptureHandler capture;
  urdf::ModelInterfaceSharedPtr model;
  {
    std::lock_guard<std::mutex> lock(consoleBridgeMutex());
    console_bridge::OutputHandler* previous = console_bridge::getOutputHandler();
    console_bridge::useOutputHandler(&capture);
    try
    {
      model = urdf::parseURDF(xml);
    }
    catch (const std::exception& e)
    {
      capture.errors.push_back(e.what());
      model.reset();
    }
    console_bridge::useOutputHandler(previous);
  }
  if (!model)
  {
    std::string reason =
      capture.errors.empty() ? std::string("urdfdom rejected it") : oneLine(capture.errors.front());
    throw LoadError(file, "malformed URDF: " + reason);
  }
  for (const std::string& w : capture.warnings)
    log::warn(file + ": " + oneLine(w));
  return model;
}

// Links and joints in document order (urdfdom keeps them in maps sorted by name).
struct DocumentOrder
{
  std::vector<std::string> links, joints;
};

// The checks before urdfdom: limits on the text (size, depth, elements) before any recursive XML
// parser sees it, the XML syntax with the line number urdfdom would not give, NaN and inf anywhere
// (urdfdom would only say it cannot parse the number); returns the document order.
DocumentOrder checkXml(const std::string& xml, const std::string& file, const InputLimits& limits)
{
  if (xml.size() > limits.maxUrdfBytes)
    throw LoadError(file,
      "the URDF is " + std::to_string(xml.size()) + " bytes, more than the limit of " +
        std::to_string(limits.maxUrdfBytes) + " bytes (InputLimits::maxUrdfBytes)");
  checkXmlText(xml, file, limits);
  TiXmlDocument doc;
  doc.Parse(xml.c_str());
  if (doc.Error())
    throw LoadError(file,
      "malformed URDF: line " + std::to_string(doc.ErrorRow()) + ": " + oneLine(doc.ErrorDesc()));
  const TiXmlElement* robot = doc.RootElement();
  if (!robot)
    throw LoadError(file, "malformed URDF: no root element");
  if (std::string(robot->Value()) != "robot")
    throw LoadError(file,
      "malformed URDF: root element is <" + std::string(robot->Value()) + ">, expected <robot>");
  checkFinite(robot, file);
  DocumentOrder order;
  for (const TiXmlElement* e = robot->FirstChildElement("link"); e;
       e = e->NextSiblingElement("link"))
    if (e->Attribute("name"))
      order.links.push_back(*e->Attribute(std::string("name")));
  for (const TiXmlElement* e = robot->FirstChildElement("joint"); e;
       e = e->NextSiblingElement("joint"))
    if (e->Attribute("name"))
      order.joints.push_back(*e->Attribute(std::string("name")));
  return order;
}

std::vector<Link> readLinks(const urdf::ModelInterface& model, const DocumentOrder& order,
  Builder& builder, std::map<std::string, int>& linkIndex)
{
  std::vector<Link> links;
  for (const std::string& name : order.links)
  {
    urdf::LinkConstSharedPtr ul = model.getLink(name);
    if (!ul || linkIndex.count(name))
      continue;
    Link link;
    link.name = name;
    for (const urdf::VisualSharedPtr& v : ul->visual_array)
    {
      if (!v)
        continue;
      Geometry g = builder.geometry(v->geometry, v->origin, name, "visual");
      builder.material(g, v->material, name);
      link.visuals.push_back(std::move(g));
    }
    for (const urdf::CollisionSharedPtr& c : ul->collision_array)
    {
      if (!c)
        continue;
      link.collisions.push_back(builder.geometry(c->geometry, c->origin, name, "collision"));
    }
    if (ul->inertial)
      link.mass = ul->inertial->mass;
    linkIndex[name] = static_cast<int>(links.size());
    links.push_back(std::move(link));
  }
  return links;
}

std::vector<Joint> readJoints(const urdf::ModelInterface& model, const DocumentOrder& order,
  const std::map<std::string, int>& linkIndex, const std::string& file)
{
  std::vector<Joint> joints;
  std::map<std::string, int> jointIndex;
  for (const std::string& name : order.joints)
  {
    urdf::JointConstSharedPtr uj = model.getJoint(name);
    if (!uj || jointIndex.count(name))
      continue;
    jointIndex[name] = static_cast<int>(joints.size());
    joints.emplace_back();
  }
  for (const auto& [name, index] : jointIndex)
  {
    urdf::JointConstSharedPtr uj = model.getJoint(name);
    Joint& j = joints[index];
    const std::string where = "joint '" + name + "': ";
    j.name = name;
    switch (uj->type)
    {
      case urdf::Joint::REVOLUTE:
        j.type = JointType::Revolute;
        break;
      case urdf::Joint::CONTINUOUS:
        j.type = JointType::Continuous;
        break;
      case urdf::Joint::PRISMATIC:
        j.type = JointType::Prismatic;
        break;
      case urdf::Joint::FIXED:
        j.type = JointType::Fixed;
        break;
      default:
        throw LoadError(file,
          where + "unsupported joint type '" + std::string(jointTypeName(uj->type)) +
            "' (revolute, continuous, prismatic and fixed are supported)");
    }
    const auto parent = linkIndex.find(uj->parent_link_name);
    const auto child = linkIndex.find(uj->child_link_name);
    if (parent == linkIndex.end() || child == linkIndex.end())
      throw LoadError(file, where + "unknown parent or child link");
    j.parentLink = parent->second;
    j.childLink = child->second;
    j.origin = toIsometry(uj->parent_to_joint_origin_transform);
    if (j.movable())
    {
      const Eigen::Vector3d axis(uj->axis.x, uj->axis.y, uj->axis.z);
      const double n = axis.norm();
      if (!(n > 1e-12) || !std::isfinite(n))
        throw LoadError(file, where + "zero or non-finite axis");
      j.axis = axis / n;
    }
    if (uj->limits)
    {
      j.velocity = uj->limits->velocity;
      j.effort = uj->limits->effort;
      if (j.type == JointType::Revolute || j.type == JointType::Prismatic)
      {
        j.lower = uj->limits->lower;
        j.upper = uj->limits->upper;
        if (j.lower > j.upper)
          throw LoadError(file,
            where + "lower limit " + std::to_string(j.lower) + " above upper limit " +
              std::to_string(j.upper));
      }
    }
    if (j.type == JointType::Continuous)
    {
      j.lower = -M_PI;
      j.upper = M_PI;
    }
    if (uj->mimic)
    {
      const auto leader = jointIndex.find(uj->mimic->joint_name);
      if (leader == jointIndex.end())
        throw LoadError(file, where + "mimics unknown joint '" + uj->mimic->joint_name + "'");
      j.mimicJoint = leader->second;
      j.mimicMultiplier = uj->mimic->multiplier;
      j.mimicOffset = uj->mimic->offset;
    }
  }
  return joints;
}

} // namespace

RobotModel loadUrdfFromString(const std::string& xml, const std::string& file,
  const std::string& baseDir, const UrdfLoadOptions& options)
{
  const DocumentOrder order = checkXml(xml, file, options.limits);
  const urdf::ModelInterfaceSharedPtr model = parseWithUrdfdom(xml, file);
  Builder builder(file, baseDir, options);
  builder.checkMeshBudget(*model);
  std::map<std::string, int> linkIndex;
  std::vector<Link> links = readLinks(*model, order, builder, linkIndex);
  std::vector<Joint> joints = readJoints(*model, order, linkIndex, file);
  try
  {
    return RobotModel(model->getName(), std::move(links), std::move(joints));
  }
  catch (const Error& e)
  {
    throw LoadError(file, std::string("invalid robot: ") + oneLine(e.what()));
  }
}

RobotModel loadUrdf(const std::string& file, const UrdfLoadOptions& options)
{
  std::error_code ec;
  if (!fs::exists(file, ec))
    throw LoadError(file, "no such file");
  if (!fs::is_regular_file(file, ec))
    throw LoadError(file, "not a regular file");
  const std::string text =
    readBoundedFile(file, options.limits.maxUrdfBytes, "URDF", "maxUrdfBytes");
  const fs::path base = fs::absolute(fs::path(file), ec).parent_path();
  return loadUrdfFromString(text, file, base.string(), options);
}

} // namespace graspbox
