// Hand description files: YAML in, YAML out (docs/hand-file.md). yaml-cpp stays in this file.
#include "io/HandFile.h"

#include "io/InputLimits.h"
#include "io/YamlBounds.h"
#include "model/RobotComposition.h"
#include "util/AtomicFile.h"
#include "util/Error.h"
#include "util/Format.h"
#include "util/Log.h"

#include <cmath>
#include <filesystem>
#include <set>
#include <yaml-cpp/yaml.h>

namespace graspbox
{

namespace fs = std::filesystem;

namespace
{

constexpr int kVersion = 1;

// ------------------------------------------------------------------------------------------ read

struct Reader
{
  std::string file;
  InputLimits limits = {};

  [[noreturn]] void fail(const std::string& fault) const
  {
    throw LoadError(file, fault);
  }

  // Refuses a list or map longer than `max` before anything is built from it.
  void bound(
    const YAML::Node& n, std::uint64_t max, const std::string& what, const char* limitName) const
  {
    if ((n.IsSequence() || n.IsMap()) && n.size() > max)
      fail(what + " has " + std::to_string(n.size()) + " entries, more than the limit of " +
        std::to_string(max) + " (InputLimits::" + limitName + ")");
  }

  void warnUnknown(
    const YAML::Node& map, const std::set<std::string>& known, const std::string& where) const
  {
    for (const auto& kv : map)
    {
      const std::string key = kv.first.Scalar();
      if (!known.count(key))
        log::warn(file + ": " + where + "unknown key '" + key + "' ignored");
    }
  }

  YAML::Node need(const YAML::Node& map, const char* key, const std::string& where) const
  {
    const YAML::Node n = map[key];
    if (!n.IsDefined() || n.IsNull())
      fail(where + "missing '" + key + "'");
    return n;
  }

  std::string str(const YAML::Node& n, const std::string& what) const
  {
    if (!n.IsScalar())
      fail(what + " must be a string");
    return n.Scalar();
  }

  double num(const YAML::Node& n, const std::string& what) const
  {
    double v = 0.0;
    if (!n.IsScalar() || !YAML::convert<double>::decode(n, v))
      fail(what + " must be a number");
    if (!std::isfinite(v))
      fail(what + " must be finite");
    return v;
  }

  int integer(const YAML::Node& n, const std::string& what) const
  {
    int v = 0;
    if (!n.IsScalar() || !YAML::convert<int>::decode(n, v))
      fail(what + " must be an integer");
    return v;
  }

  Eigen::Vector3d vec3(const YAML::Node& n, const std::string& what) const
  {
    if (!n.IsSequence() || n.size() != 3)
      fail(what + " must be a list of 3 numbers");
    return Eigen::Vector3d(num(n[0], what), num(n[1], what), num(n[2], what));
  }

  std::vector<std::string> names(const YAML::Node& n, const std::string& what) const
  {
    std::vector<std::string> out;
    bound(n, limits.maxListItems, what, "maxListItems");
    if (n.IsScalar())
      out.push_back(n.Scalar());
    else if (n.IsSequence())
      for (const auto& e : n)
        out.push_back(str(e, what));
    else
      fail(what + " must be a name or a list of names");
    return out;
  }

  std::map<std::string, double> posture(const YAML::Node& n, const std::string& what) const
  {
    if (!n.IsMap())
      fail(what + " must be a map joint: value");
    bound(n, limits.maxListItems, what, "maxListItems");
    std::map<std::string, double> out;
    for (const auto& kv : n)
      out[kv.first.Scalar()] = num(kv.second, what + " '" + kv.first.Scalar() + "'");
    return out;
  }
};

YAML::Node parseFile(const std::string& file)
{
  std::error_code ec;
  if (!fs::is_regular_file(file, ec))
    throw LoadError(file, "cannot read: no such file");
  // Size, nesting depth and alias expansion are bounded before yaml-cpp builds the document.
  const std::string text = readCheckedYamlFile(file, InputLimits{});
  try
  {
    YAML::Node root = YAML::Load(text);
    if (!root.IsMap())
      throw LoadError(file, "not a hand file (expected a YAML map)");
    return root;
  }
  catch (const YAML::ParserException& e)
  {
    throw LoadError(file, "malformed YAML: line " + std::to_string(e.mark.line + 1) + ": " + e.msg);
  }
  catch (const YAML::BadFile&)
  {
    throw LoadError(file, "cannot read");
  }
}

// `contact_model: point | soft_finger` and `torsional_friction: GAMMA` (m, > 0), both optional.
void readContactModel(const Reader& r, const YAML::Node& node, const std::string& w,
  std::optional<ContactModel>& model, std::optional<double>& gamma)
{
  if (node["contact_model"].IsDefined())
  {
    const std::string m = r.str(node["contact_model"], w + "contact_model");
    if (m != "point" && m != "soft_finger")
      r.fail(w + "contact_model must be 'point' or 'soft_finger', not '" + m + "'");
    model = m == "point" ? ContactModel::Point : ContactModel::SoftFinger;
  }
  if (node["torsional_friction"].IsDefined())
  {
    gamma = r.num(node["torsional_friction"], w + "torsional_friction");
    if (!(*gamma > 0.0))
      r.fail(w + "torsional_friction must be > 0 (m)");
  }
}

// `closure: {mu, f_max, k, alpha, delta_f}`, every key optional, each > 0 (k in 3..64; delta_f
// any finite number).
void readClosure(const Reader& r, const YAML::Node& node, const std::string& w, ClosureDefaults& c)
{
  const YAML::Node n = node["closure"];
  if (!n.IsDefined() || n.IsNull())
    return;
  if (!n.IsMap())
    r.fail(w + "closure must be a map {mu, f_max, k, alpha, delta_f}");
  r.warnUnknown(n, { "mu", "f_max", "k", "alpha", "delta_f" }, w + "closure: ");
  auto positive = [&](const char* key, std::optional<double>& out)
  {
    if (!n[key].IsDefined())
      return;
    out = r.num(n[key], w + "closure: " + key);
    if (!(*out > 0.0))
      r.fail(w + "closure: " + key + " must be > 0");
  };
  positive("mu", c.mu);
  positive("f_max", c.fMax);
  positive("alpha", c.alpha);
  if (n["delta_f"].IsDefined())
    c.deltaF = r.num(n["delta_f"], w + "closure: delta_f");
  if (n["k"].IsDefined())
  {
    c.k = r.integer(n["k"], w + "closure: k");
    if (*c.k < 3 || *c.k > 64)
      r.fail(w + "closure: k must be in [3, 64]");
  }
}

GraspStyle parseStyle(const Reader& r, const YAML::Node& sn)
{
  if (!sn.IsMap())
    r.fail("styles: each style must be a map");
  GraspStyle s;
  s.id = r.integer(r.need(sn, "id", "styles: "), "styles: id");
  const std::string w = "style " + std::to_string(s.id) + ": ";
  r.warnUnknown(sn,
    { "id", "name", "type", "m_max", "grc", "fingers", "contact_links", "closing_joints",
      "closing_signs", "reference_posture", "open_posture", "contact_model", "torsional_friction" },
    w);
  s.name = r.str(r.need(sn, "name", w), w + "name");
  const std::string type = r.str(r.need(sn, "type", w), w + "type");
  if (type == "fingertip")
    s.type = GraspType::Fingertip;
  else if (type == "enveloping")
    s.type = GraspType::Enveloping;
  else
    r.fail(w + "type must be 'fingertip' or 'enveloping', not '" + type + "'");
  s.m_max = r.num(r.need(sn, "m_max", w), w + "m_max");
  const YAML::Node grc = r.need(sn, "grc", w);
  if (!grc.IsMap())
    r.fail(w + "grc must be a map");
  r.warnUnknown(grc, { "position", "rpy", "edges", "approach" }, w + "grc: ");
  s.grc.position = r.vec3(r.need(grc, "position", w + "grc: "), w + "grc position");
  s.grc.rpy = grc["rpy"].IsDefined() ? r.vec3(grc["rpy"], w + "grc rpy") : Eigen::Vector3d::Zero();
  s.grc.edges = r.vec3(r.need(grc, "edges", w + "grc: "), w + "grc edges");
  s.grc.approach = r.vec3(r.need(grc, "approach", w + "grc: "), w + "grc approach");
  r.bound(sn["fingers"], r.limits.maxFingers, w + "fingers", "maxFingers");
  for (const auto& name : r.names(r.need(sn, "fingers", w), w + "fingers"))
  {
    StyleFinger sf;
    sf.finger = name;
    s.fingers.push_back(sf);
  }
  // Optional per-finger overrides; keys must be fingers of this style.
  auto perFinger = [&](const char* key)
  {
    const YAML::Node m = sn[key];
    if (!m.IsDefined() || m.IsNull())
      return std::map<std::string, YAML::Node>();
    if (!m.IsMap())
      r.fail(w + key + " must be a map finger: value");
    r.bound(m, r.limits.maxFingers, w + key, "maxFingers");
    std::map<std::string, YAML::Node> out;
    for (const auto& kv : m)
    {
      bool found = false;
      for (const auto& sf : s.fingers)
        found = found || sf.finger == kv.first.Scalar();
      if (!found)
        r.fail(w + key + ": finger '" + kv.first.Scalar() + "' is not one of the style's fingers");
      out[kv.first.Scalar()] = kv.second;
    }
    return out;
  };
  const auto contacts = perFinger("contact_links");
  const auto closing = perFinger("closing_joints");
  const auto signs = perFinger("closing_signs");
  for (auto& sf : s.fingers)
  {
    if (contacts.count(sf.finger))
      sf.contactLinks = r.names(contacts.at(sf.finger), w + "contact_links");
    if (closing.count(sf.finger))
      sf.closingJoint = r.str(closing.at(sf.finger), w + "closing_joints");
    if (signs.count(sf.finger))
      sf.closingSign = r.num(signs.at(sf.finger), w + "closing_signs");
  }
  s.referencePosture = r.posture(r.need(sn, "reference_posture", w), w + "reference_posture");
  if (sn["open_posture"].IsDefined() && !sn["open_posture"].IsNull())
    s.openPosture = r.posture(sn["open_posture"], w + "open_posture");
  readContactModel(r, sn, w, s.contactModel, s.torsionalFriction);
  readClosure(r, sn, w, s.closure);
  return s;
}

// Force closure in 3-D takes at least three point contacts (two leave the torque about the line
// through them free: rank 5 of 6), or two soft-finger ones. An enveloping style's palm counts.
void warnUnclosableStyles(const std::string& file, const HandDescription& hand)
{
  for (const GraspStyle& s : hand.styles)
  {
    const int contacts =
      static_cast<int>(s.fingers.size()) + (s.type == GraspType::Enveloping ? 1 : 0);
    const bool soft = hand.contactModelOf(s, ContactModel::Point) == ContactModel::SoftFinger;
    if (contacts >= (soft ? 2 : 3))
      continue;
    log::warn(file + ": style " + std::to_string(s.id) + " (" + s.name + ") has " +
      std::to_string(contacts) + (soft ? " soft-finger contact" : " point contact") +
      (contacts == 1 ? "" : "s") + " and can never reach force closure" +
      (soft ? ""
            : " (two point contacts leave the torque about their line free); "
              "contact_model: soft_finger lets a two-finger pinch hold"));
  }
}

/// `mimic: {FOLLOWER: LEADER}` or `{FOLLOWER: {joint: LEADER, multiplier: M, offset: O}}`.
std::vector<MimicCoupling> parseMimics(const Reader& r, const YAML::Node& n)
{
  std::vector<MimicCoupling> out;
  if (!n.IsDefined() || n.IsNull())
    return out;
  if (!n.IsMap())
    r.fail("mimic must be a map joint: leader, or joint: {joint, multiplier, offset}");
  r.bound(n, r.limits.maxListItems, "mimic", "maxListItems");
  for (const auto& kv : n)
  {
    MimicCoupling c;
    c.joint = r.str(kv.first, "mimic: joint name");
    const std::string w = "mimic: " + c.joint + ": ";
    if (kv.second.IsScalar())
      c.leader = kv.second.Scalar();
    else if (kv.second.IsMap())
    {
      r.warnUnknown(kv.second, { "joint", "multiplier", "offset" }, w);
      c.leader = r.str(r.need(kv.second, "joint", w), w + "joint");
      if (kv.second["multiplier"].IsDefined())
        c.multiplier = r.num(kv.second["multiplier"], w + "multiplier");
      if (kv.second["offset"].IsDefined())
        c.offset = r.num(kv.second["offset"], w + "offset");
    }
    else
      r.fail(w + "must be a leader joint's name or a map {joint, multiplier, offset}");
    out.push_back(c);
  }
  return out;
}

HandDescription parseHand(const Reader& r, const YAML::Node& root)
{
  HandDescription hand;
  r.warnUnknown(root,
    { "graspbox_hand", "robot", "palm_link", "arm", "mimic", "fingers", "open_posture", "styles",
      "contact_model", "torsional_friction", "closure" },
    "");
  readContactModel(r, root, "", hand.contactModel, hand.torsionalFriction);
  readClosure(r, root, "", hand.closure);
  const YAML::Node version = root["graspbox_hand"];
  if (!version.IsDefined())
    r.fail("missing 'graspbox_hand' (format version); not a hand file?");
  hand.version = r.integer(version, "graspbox_hand");
  if (hand.version < 1 || hand.version > kVersion)
    r.fail("unsupported graspbox_hand version " + std::to_string(hand.version) +
      " (this build reads " + std::to_string(kVersion) + ")");
  hand.robotFile = r.str(r.need(root, "robot", ""), "robot");
  hand.palmLink = r.str(r.need(root, "palm_link", ""), "palm_link");

  const YAML::Node arm = root["arm"];
  if (!arm.IsDefined())
  {
    // No arm: a free-floating hand, its palm moved by the virtual joints of floatingRobot.
    hand.floating = true;
    hand.arm.baseLink = kWorldLinkName;
    hand.arm.joints = floatingJointNames();
  }
  else
  {
    if (!arm.IsMap())
      r.fail("arm must be a map");
    r.warnUnknown(arm, { "base_link", "joints", "wrist_joints" }, "arm: ");
    hand.arm.baseLink = r.str(r.need(arm, "base_link", "arm: "), "arm: base_link");
    hand.arm.joints = r.names(r.need(arm, "joints", "arm: "), "arm: joints");
    if (arm["wrist_joints"].IsDefined())
      hand.arm.wristJoints = r.names(arm["wrist_joints"], "arm: wrist_joints");
  }

  hand.mimics = parseMimics(r, root["mimic"]);

  const YAML::Node fingers = r.need(root, "fingers", "");
  if (!fingers.IsSequence())
    r.fail("fingers must be a list");
  r.bound(fingers, r.limits.maxFingers, "fingers", "maxFingers");
  for (const auto& fn : fingers)
  {
    if (!fn.IsMap())
      r.fail("fingers: each finger must be a map");
    FingerDescription f;
    f.name = r.str(r.need(fn, "name", "fingers: "), "fingers: name");
    const std::string w = "finger '" + f.name + "': ";
    r.warnUnknown(fn, { "name", "joints", "contact_links", "closing_joint" }, w);
    f.joints = r.names(r.need(fn, "joints", w), w + "joints");
    f.contactLinks = r.names(r.need(fn, "contact_links", w), w + "contact_links");
    f.closingJoint = r.str(r.need(fn, "closing_joint", w), w + "closing_joint");
    hand.fingers.push_back(std::move(f));
  }

  hand.openPosture = r.posture(r.need(root, "open_posture", ""), "open_posture");

  const YAML::Node styles = r.need(root, "styles", "");
  if (!styles.IsSequence())
    r.fail("styles must be a list");
  r.bound(styles, r.limits.maxStyles, "styles", "maxStyles");
  for (const auto& sn : styles)
    hand.styles.push_back(parseStyle(r, sn));
  return hand;
}

// ----------------------------------------------------------------------------------------- write

// The shortest decimal that reads back as exactly `v`.
std::string number(double v)
{
  if (!std::isfinite(v))
    throw InvalidArgument("saveHandFile: non-finite number");
  return formatExact(v);
}

void emitVec(YAML::Emitter& out, const Eigen::Vector3d& v)
{
  out << YAML::Flow << YAML::BeginSeq << number(v.x()) << number(v.y()) << number(v.z())
      << YAML::EndSeq;
}

void emitNames(YAML::Emitter& out, const std::vector<std::string>& names)
{
  if (names.size() == 1)
  {
    out << names.front();
    return;
  }
  out << YAML::Flow << YAML::BeginSeq;
  for (const auto& n : names)
    out << n;
  out << YAML::EndSeq;
}

void emitPosture(YAML::Emitter& out, const std::map<std::string, double>& posture)
{
  out << YAML::Flow << YAML::BeginMap;
  for (const auto& [name, value] : posture)
    out << YAML::Key << name << YAML::Value << number(value);
  out << YAML::EndMap;
}

void emitContactModel(
  YAML::Emitter& out, const std::optional<ContactModel>& model, const std::optional<double>& gamma)
{
  if (model)
    out << YAML::Key << "contact_model" << YAML::Value << contactModelName(*model);
  if (gamma)
    out << YAML::Key << "torsional_friction" << YAML::Value << number(*gamma);
}

void emitClosure(YAML::Emitter& out, const ClosureDefaults& c)
{
  if (c.empty())
    return;
  out << YAML::Key << "closure" << YAML::Value << YAML::Flow << YAML::BeginMap;
  if (c.mu)
    out << YAML::Key << "mu" << YAML::Value << number(*c.mu);
  if (c.fMax)
    out << YAML::Key << "f_max" << YAML::Value << number(*c.fMax);
  if (c.k)
    out << YAML::Key << "k" << YAML::Value << *c.k;
  if (c.alpha)
    out << YAML::Key << "alpha" << YAML::Value << number(*c.alpha);
  if (c.deltaF)
    out << YAML::Key << "delta_f" << YAML::Value << number(*c.deltaF);
  out << YAML::EndMap;
}

std::string emitHand(const HandDescription& hand, const std::string& robotFile)
{
  YAML::Emitter out;
  out << YAML::BeginMap;
  out << YAML::Key << "graspbox_hand" << YAML::Value << kVersion;
  out << YAML::Key << "robot" << YAML::Value << robotFile;
  out << YAML::Key << "palm_link" << YAML::Value << hand.palmLink;
  if (!hand.floating)
  {
    out << YAML::Key << "arm" << YAML::Value << YAML::Flow << YAML::BeginMap;
    out << YAML::Key << "base_link" << YAML::Value << hand.arm.baseLink;
    out << YAML::Key << "joints" << YAML::Value << YAML::Flow << hand.arm.joints;
    out << YAML::Key << "wrist_joints" << YAML::Value << YAML::Flow << hand.arm.wristJoints;
    out << YAML::EndMap;
  }
  if (!hand.mimics.empty())
  {
    out << YAML::Key << "mimic" << YAML::Value << YAML::BeginMap;
    for (const MimicCoupling& c : hand.mimics)
    {
      out << YAML::Key << c.joint << YAML::Value << YAML::Flow << YAML::BeginMap;
      out << YAML::Key << "joint" << YAML::Value << c.leader;
      out << YAML::Key << "multiplier" << YAML::Value << number(c.multiplier);
      out << YAML::Key << "offset" << YAML::Value << number(c.offset);
      out << YAML::EndMap;
    }
    out << YAML::EndMap;
  }
  out << YAML::Key << "fingers" << YAML::Value << YAML::BeginSeq;
  for (const auto& f : hand.fingers)
  {
    out << YAML::Flow << YAML::BeginMap;
    out << YAML::Key << "name" << YAML::Value << f.name;
    out << YAML::Key << "joints" << YAML::Value << YAML::Flow << f.joints;
    out << YAML::Key << "contact_links" << YAML::Value << YAML::Flow << f.contactLinks;
    out << YAML::Key << "closing_joint" << YAML::Value << f.closingJoint;
    out << YAML::EndMap;
  }
  out << YAML::EndSeq;
  out << YAML::Key << "open_posture" << YAML::Value;
  emitPosture(out, hand.openPosture);
  emitContactModel(out, hand.contactModel, hand.torsionalFriction);
  emitClosure(out, hand.closure);
  out << YAML::Key << "styles" << YAML::Value << YAML::BeginSeq;
  for (const auto& s : hand.styles)
  {
    out << YAML::BeginMap;
    out << YAML::Key << "id" << YAML::Value << s.id;
    out << YAML::Key << "name" << YAML::Value << s.name;
    out << YAML::Key << "type" << YAML::Value << graspTypeName(s.type);
    out << YAML::Key << "m_max" << YAML::Value << number(s.m_max);
    out << YAML::Key << "grc" << YAML::Value << YAML::Flow << YAML::BeginMap;
    out << YAML::Key << "position" << YAML::Value;
    emitVec(out, s.grc.position);
    out << YAML::Key << "rpy" << YAML::Value;
    emitVec(out, s.grc.rpy);
    out << YAML::Key << "edges" << YAML::Value;
    emitVec(out, s.grc.edges);
    out << YAML::Key << "approach" << YAML::Value;
    emitVec(out, s.grc.approach);
    out << YAML::EndMap;
    out << YAML::Key << "fingers" << YAML::Value << YAML::Flow << YAML::BeginSeq;
    for (const auto& sf : s.fingers)
      out << sf.finger;
    out << YAML::EndSeq;
    // Written in full (defaults resolved), so the file does not depend on the finger defaults.
    out << YAML::Key << "contact_links" << YAML::Value << YAML::Flow << YAML::BeginMap;
    for (const auto& sf : s.fingers)
    {
      out << YAML::Key << sf.finger << YAML::Value;
      emitNames(out, sf.contactLinks);
    }
    out << YAML::EndMap;
    out << YAML::Key << "closing_joints" << YAML::Value << YAML::Flow << YAML::BeginMap;
    for (const auto& sf : s.fingers)
      out << YAML::Key << sf.finger << YAML::Value << sf.closingJoint;
    out << YAML::EndMap;
    bool anySign = false;
    for (const auto& sf : s.fingers)
      anySign = anySign || sf.closingSign != 1.0;
    if (anySign)
    {
      out << YAML::Key << "closing_signs" << YAML::Value << YAML::Flow << YAML::BeginMap;
      for (const auto& sf : s.fingers)
        if (sf.closingSign != 1.0)
          out << YAML::Key << sf.finger << YAML::Value << number(sf.closingSign);
      out << YAML::EndMap;
    }
    out << YAML::Key << "reference_posture" << YAML::Value;
    emitPosture(out, s.referencePosture);
    if (!s.openPosture.empty())
    {
      out << YAML::Key << "open_posture" << YAML::Value;
      emitPosture(out, s.openPosture);
    }
    emitContactModel(out, s.contactModel, s.torsionalFriction);
    emitClosure(out, s.closure);
    out << YAML::EndMap;
  }
  out << YAML::EndSeq;
  out << YAML::EndMap;
  if (!out.good())
    throw InvalidArgument(std::string("saveHandFile: ") + out.GetLastError());
  return std::string("# Graspbox hand description (docs/hand-file.md)\n") + out.c_str() + "\n";
}

/// A hand file's robot path resolved against the file's folder.
std::string robotPathOf(const std::string& handFile, const std::string& robot)
{
  const fs::path p(robot);
  if (p.is_absolute())
    return robot;
  return (fs::path(handFile).parent_path() / p).lexically_normal().string();
}

} // namespace

HandFileDraft readHandFile(const std::string& file)
{
  const YAML::Node root = parseFile(file);
  const Reader r{ file };
  HandFileDraft draft;
  draft.file = file;
  try
  {
    draft.hand = parseHand(r, root);
  }
  catch (const YAML::Exception& e)
  {
    r.fail(std::string("malformed hand file: ") + e.what());
  }
  draft.floating = !root["arm"].IsDefined();
  draft.robotPath = robotPathOf(file, draft.hand.robotFile);
  return draft;
}

bool handFileIsFloating(const std::string& handFile)
{
  return !parseFile(handFile)["arm"].IsDefined();
}

std::string handFileRobotPath(const std::string& handFile)
{
  const YAML::Node root = parseFile(handFile);
  Reader r{ handFile };
  return robotPathOf(handFile, r.str(r.need(root, "robot", ""), "robot"));
}

HandDescription loadHandFile(const std::string& file, const RobotModel& robot)
{
  return loadHandFile(readHandFile(file), robot);
}

HandDescription loadHandFile(const HandFileDraft& draft, const RobotModel& robot)
{
  const std::string& file = draft.file;
  const Reader r{ file };
  HandDescription hand = draft.hand;
  hand.sourceFile = file;
  try
  {
    resolveHandDescription(hand, robot);
  }
  catch (const InvalidArgument& e)
  {
    r.fail(e.what());
  }
  warnUnclosableStyles(file, hand);
  if (robot.link(hand.palmLinkIndex).collisions.empty())
    log::warn(file + ": palm_link '" + hand.palmLink +
      "' has no collision geometry: the palm is never a contact (enveloping styles grasp with "
      "the fingertips alone) and is not checked against the object or the environment");
  return hand;
}

void saveHandFile(const HandDescription& hand, const std::string& file)
{
  std::string robotFile = hand.robotFile;
  if (!hand.sourceFile.empty() && !robotFile.empty() && fs::path(robotFile).is_relative())
  {
    const fs::path target =
      (fs::absolute(fs::path(hand.sourceFile)).parent_path() / robotFile).lexically_normal();
    const fs::path rel = target.lexically_relative(fs::absolute(fs::path(file)).parent_path());
    robotFile = rel.empty() ? target.string() : rel.string();
  }
  writeFileAtomically(file, emitHand(hand, robotFile));
}

} // namespace graspbox
