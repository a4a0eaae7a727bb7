#include "io/GraspSet.h"

#include "util/Error.h"

#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <sstream>

namespace graspbox
{

namespace
{

using nlohmann::json;

constexpr std::uintmax_t kMaxBytes = std::uintmax_t(1) << 30;

Eigen::Vector3d vec3(const json& a)
{
  return { a.at(0).get<double>(), a.at(1).get<double>(), a.at(2).get<double>() };
}

// The rows of one plan document: one per grasp, or one saying why there is none.
void rowsOfPlan(const json& plan, GraspSetRow base, std::vector<GraspSetRow>& out)
{
  base.centerOfMass = vec3(plan.at("center_of_mass"));
  base.rho = plan.at("rho").get<double>();
  const json& grasps = plan.at("grasps");
  if (grasps.empty())
  {
    base.why = plan.at("status").get<std::string>();
    out.push_back(base);
    return;
  }
  int rank = 0;
  for (const json& g : grasps)
  {
    GraspSetRow r = base;
    r.rank = rank++;
    r.found = true;
    r.style = g.at("style").get<int>();
    r.epsilon = g.at("epsilon").get<double>();
    r.ellipsoidValue = g.at("ellipsoid").at("value").get<double>();
    r.mu = g.at("closure").at("mu").get<double>();
    r.fMax = g.at("closure").at("f_max").get<double>();
    r.k = g.at("closure").at("k").get<int>();
    r.graspJson = g.dump();
    out.push_back(std::move(r));
  }
}

void rowsOfLine(const json& line, std::vector<GraspSetRow>& out)
{
  GraspSetRow base;
  base.object = line.at("object").get<std::string>();
  base.seed = line.at("seed").get<std::uint64_t>();
  if (line.contains("error"))
  {
    base.why = line.at("error").get<std::string>();
    out.push_back(base);
    return;
  }
  rowsOfPlan(line.at("plan"), base, out);
}

std::string readBounded(const std::string& file)
{
  std::error_code ec;
  const std::uintmax_t size = std::filesystem::file_size(file, ec);
  if (ec)
    throw LoadError(file, "no such file");
  if (size > kMaxBytes)
    throw LoadError(file, "larger than 1 GiB");
  std::ifstream in(file, std::ios::binary);
  if (!in)
    throw LoadError(file, "cannot read");
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

} // namespace

std::vector<GraspSetRow> loadGraspSet(const std::string& file, std::size_t maxRows)
{
  const std::string text = readBounded(file);
  std::vector<GraspSetRow> rows;
  // One document (a plan) first; else JSON lines (a batch).
  json plan = json::parse(text, nullptr, false);
  const bool batchLine = plan.is_object() && plan.contains("object") && plan.contains("seed");
  if (!plan.is_discarded() && plan.is_object() && !batchLine)
  {
    try
    {
      rowsOfPlan(plan, {}, rows);
    }
    catch (const json::exception& e)
    {
      throw LoadError(file, std::string("not a plan document: ") + e.what());
    }
    return rows;
  }
  std::istringstream lines(text);
  std::string line;
  for (int n = 1; std::getline(lines, line); ++n)
  {
    if (line.empty())
      continue;
    try
    {
      rowsOfLine(json::parse(line), rows);
    }
    catch (const json::exception& e)
    {
      throw LoadError(file,
        "line " + std::to_string(n) + " is neither a plan document nor a batch line: " + e.what());
    }
    if (rows.size() > maxRows)
      throw LoadError(file, "more than " + std::to_string(maxRows) + " grasps");
  }
  if (rows.empty())
    throw LoadError(file, "no plan and no batch line");
  return rows;
}

Grasp graspOfRow(const GraspSetRow& row, const PlanContext& context, const std::string& source)
{
  if (!row.found)
    throw LoadError(source, "this plan found no grasp (" + row.why + ")");
  return graspFromPlanJson(row.graspJson, source, context);
}

} // namespace graspbox
