#include "io/ContactsFile.h"

#include "io/JsonBounds.h"
#include "io/JsonValues.h"
#include "util/Error.h"

#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <sstream>

namespace graspbox
{
namespace
{
using Json = nlohmann::json;
using OrderedJson = nlohmann::ordered_json;

struct Reader
{
  std::string source;

  [[noreturn]] void fail(const std::string& fault) const
  {
    throw LoadError(source, fault);
  }

  double number(const Json& v, const std::string& what) const
  {
    if (!v.is_number())
      fail("\"" + what + "\" must be a number");
    const double d = v.get<double>();
    if (!std::isfinite(d))
      fail("\"" + what + "\" is not finite");
    return d;
  }
  int integer(const Json& v, const std::string& what) const
  {
    if (!v.is_number_integer())
      fail("\"" + what + "\" must be an integer");
    const auto i = v.get<long long>();
    if (i < -1000000 || i > 1000000)
      fail("\"" + what + "\" is out of range");
    return static_cast<int>(i);
  }
  Eigen::Vector3d vec3(const Json& v, const std::string& what) const
  {
    if (!v.is_array() || v.size() != 3)
      fail("\"" + what + "\" must be an array of 3 numbers");
    Eigen::Vector3d out;
    for (int i = 0; i < 3; ++i)
      out[i] = number(v[static_cast<std::size_t>(i)], what);
    return out;
  }
};

const char* finalTestName(ClosureParameters::FinalTest t)
{
  return t == ClosureParameters::FinalTest::FastExact ? "fast" : "combination";
}

/// The "contacts" array: each {position, normal, link?}, the normal made a unit vector.
std::vector<Contact> readContacts(const Reader& rd, const Json& v, const InputLimits& limits)
{
  std::vector<Contact> contacts;
  if (!v.is_array())
    rd.fail("\"contacts\" must be an array");
  if (v.size() > limits.maxListItems)
    rd.fail("\"contacts\" has " + std::to_string(v.size()) + " entries, more than the limit of " +
      std::to_string(limits.maxListItems) + " (InputLimits::maxListItems)");
  for (std::size_t i = 0; i < v.size(); ++i)
  {
    const std::string name = "contacts[" + std::to_string(i) + "]";
    const Json& c = v[i];
    if (!c.is_object())
      rd.fail(name + " must be an object");
    Contact contact;
    bool havePosition = false, haveNormal = false;
    for (auto ct = c.begin(); ct != c.end(); ++ct)
    {
      if (ct.key() == "position")
      {
        contact.position = rd.vec3(ct.value(), name + ".position");
        havePosition = true;
      }
      else if (ct.key() == "normal")
      {
        contact.normal = rd.vec3(ct.value(), name + ".normal");
        haveNormal = true;
      }
      else if (ct.key() == "link")
      {
        contact.link = rd.integer(ct.value(), name + ".link");
      }
      else
      {
        rd.fail("unknown key \"" + ct.key() + "\" in " + name);
      }
    }
    if (!havePosition)
      rd.fail(name + " has no \"position\"");
    if (!haveNormal)
      rd.fail(name + " has no \"normal\"");
    if (!(contact.normal.norm() > 1e-12))
      rd.fail(name + ".normal is zero");
    contact.normal.normalize();
    contacts.push_back(contact);
  }
  return contacts;
}
} // namespace

ContactsProblem parseContactsJson(const std::string& text, const std::string& source)
{
  const Reader rd{ source };
  const InputLimits limits;
  // Size, nesting depth and value count are bounded before nlohmann builds the document.
  checkJsonText(text, source, limits);
  Json root;
  try
  {
    root = Json::parse(text);
  }
  catch (const Json::exception& e)
  { // parse_error, and out_of_range for overflowing numbers
    rd.fail(std::string("malformed JSON: ") + e.what());
  }
  if (!root.is_object())
    rd.fail("the top level must be an object");
  ContactsProblem prob;
  ClosureParameters& p = prob.params;
  bool haveContacts = false;
  for (auto it = root.begin(); it != root.end(); ++it)
  {
    const std::string& key = it.key();
    const Json& v = it.value();
    if (key == "contacts")
    {
      prob.contacts = readContacts(rd, v, limits);
      haveContacts = true;
    }
    else if (key == "mu")
    {
      p.mu = rd.number(v, key);
    }
    else if (key == "k")
    {
      p.k = rd.integer(v, key);
    }
    else if (key == "f_max")
    {
      p.f_max = rd.number(v, key);
    }
    else if (key == "alpha")
    {
      p.alpha = rd.number(v, key);
    }
    else if (key == "delta_f")
    {
      p.delta_f = rd.number(v, key);
    }
    else if (key == "rho")
    {
      p.rho = rd.number(v, key);
    }
    else if (key == "center_of_mass")
    {
      p.centerOfMass = rd.vec3(v, key);
    }
    else if (key == "mass")
    {
      p.mass = rd.number(v, key);
    }
    else if (key == "gravity")
    {
      p.gravity = rd.vec3(v, key);
    }
    else if (key == "contact_model")
    {
      const std::string m = v.is_string() ? v.get<std::string>() : std::string();
      if (m != "point" && m != "soft_finger")
        rd.fail("\"contact_model\" must be \"point\" or \"soft_finger\"");
      p.contactModel = m == "point" ? ClosureParameters::ContactModel::Point
                                    : ClosureParameters::ContactModel::SoftFinger;
    }
    else if (key == "torsional_friction")
    {
      p.torsionalFriction = rd.number(v, key);
    }
    else if (key == "final_test")
    {
      if (!v.is_string())
        rd.fail("\"final_test\" must be \"fast\" or \"combination\"");
      const std::string s = v.get<std::string>();
      if (s == "fast")
        p.finalTest = ClosureParameters::FinalTest::FastExact;
      else if (s == "combination")
        p.finalTest = ClosureParameters::FinalTest::CombinationHull;
      else
        rd.fail("\"final_test\" must be \"fast\" or \"combination\", not \"" + s + "\"");
    }
    else
    {
      rd.fail("unknown key \"" + key + "\"");
    }
  }
  if (!haveContacts)
    rd.fail("no \"contacts\"");
  if (prob.contacts.empty())
    rd.fail("\"contacts\" is empty");
  try
  {
    validateClosureInput(prob.contacts, p);
  }
  catch (const InvalidArgument& e)
  {
    rd.fail(e.what());
  }
  return prob;
}

ContactsProblem loadContactsFile(const std::string& path)
{
  std::error_code ec;
  if (!std::filesystem::exists(path, ec))
    throw LoadError(path, "cannot open the file: no such file");
  const std::string text =
    readBoundedFile(path, InputLimits{}.maxJsonBytes, "JSON", "maxJsonBytes");
  return parseContactsJson(text, path);
}

std::string contactsProblemToJson(const ContactsProblem& prob)
{
  OrderedJson root;
  OrderedJson contacts = OrderedJson::array();
  for (const Contact& c : prob.contacts)
  {
    OrderedJson jc;
    jc["position"] = vectorJson<OrderedJson>(c.position);
    jc["normal"] = vectorJson<OrderedJson>(c.normal);
    if (c.link >= 0)
      jc["link"] = c.link;
    contacts.push_back(jc);
  }
  const ClosureParameters& p = prob.params;
  root["contacts"] = contacts;
  root["mu"] = p.mu;
  root["k"] = p.k;
  root["f_max"] = p.f_max;
  root["alpha"] = p.alpha;
  root["delta_f"] = p.delta_f;
  root["rho"] = p.rho;
  root["center_of_mass"] = vectorJson<OrderedJson>(p.centerOfMass);
  root["mass"] = p.mass;
  root["gravity"] = vectorJson<OrderedJson>(p.gravity);
  root["final_test"] = finalTestName(p.finalTest);
  if (p.contactModel == ClosureParameters::ContactModel::SoftFinger)
  {
    root["contact_model"] = "soft_finger";
    root["torsional_friction"] = p.torsionalFriction;
  }
  return root.dump(2) + "\n";
}

std::string closureReportToJson(const ClosureReport& r, bool withTiming)
{
  // Every number the tests produce is finite; guard anyway, as JSON has no NaN.
  auto num = [](double v) { return std::isfinite(v) ? v : 0.0; };
  OrderedJson root;
  root["closed"] = r.closed;
  root["force_closure"] = r.forceClosure;
  root["holds"] = r.holds;
  root["epsilon"] = num(r.epsilon);
  root["hold_margin"] = num(r.holdMargin);
  root["final_test"] = finalTestName(r.finalTest);
  root["rho"] = num(r.rho);
  root["hull_facets"] = r.hullFacets;
  root["combination_hull_facets"] = r.combinationHullFacets;
  root["reason"] = r.reason;
  OrderedJson e;
  e["value"] = num(r.ellipsoid.value);
  e["f"] = num(r.ellipsoid.f);
  e["ok"] = r.ellipsoid.ok;
  e["rcond"] = num(r.ellipsoid.rcond);
  e["sphere_value"] = num(r.ellipsoid.sphereValue);
  e["reason"] = r.ellipsoid.reason;
  root["ellipsoid"] = e;
  if (withTiming)
  {
    OrderedJson t;
    t["ellipsoid"] = num(r.timing.ellipsoidMs);
    t["union_hull"] = num(r.timing.unionHullMs);
    t["hold"] = num(r.timing.holdMs);
    t["total"] = num(r.timing.totalMs);
    root["timing_ms"] = t;
  }
  return root.dump(2) + "\n";
}

} // namespace graspbox
