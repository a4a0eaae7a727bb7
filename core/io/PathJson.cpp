#include "io/PathJson.h"

#include "io/JsonValues.h"

#include <cstdio>
#include <string>

namespace graspbox
{

std::string pathResultToJson(const RobotModel& robot, const PathResult& result, bool withTiming)
{
  nlohmann::json j;
  j["found"] = result.found();
  j["status"] = pathStatusName(result.status);
  j["reason"] = result.reason;
  j["planner"] = result.planner;
  nlohmann::json segments = nlohmann::json::array();
  for (const auto& s : result.segments)
    segments.push_back({ { "name", s.name }, { "waypoints", s.waypoints.size() } });
  j["segments"] = segments;
  if (result.intermediateGoal.size() == robot.dof())
    j["intermediate_goal"] = jointMapJson(robot, result.intermediateGoal, JointDigits::Twelve);
  nlohmann::json trajectory = nlohmann::json::array();
  for (const auto& p : result.trajectory)
    trajectory.push_back(
      { { "t", round12(p.t) }, { "q", jointMapJson(robot, p.q, JointDigits::Twelve) } });
  j["trajectory"] = trajectory;
  nlohmann::json vertices = nlohmann::json::array(), edges = nlohmann::json::array();
  for (const auto& p : result.roadmap.palmPositions)
    vertices.push_back({ round12(p.x()), round12(p.y()), round12(p.z()) });
  for (const auto& [a, b] : result.roadmap.edges)
    edges.push_back({ a, b });
  j["roadmap"] = { { "vertices", vertices }, { "edges", edges } };
  j["stats"] = { { "roadmap_vertices", result.stats.roadmapVertices },
    { "roadmap_edges", result.stats.roadmapEdges },
    { "collision_checks", result.stats.collisionChecks },
    { "straight_line", result.stats.straightLine } };
  nlohmann::json trace = nlohmann::json::array();
  for (const auto& e : result.trace)
  {
    nlohmann::json ej = { { "segment", e.segment }, { "kind", e.kind }, { "message", e.message } };
    if (withTiming)
      ej["t_ms"] = round12(e.timeMs);
    trace.push_back(ej);
  }
  j["trace"] = trace;
  if (withTiming)
    j["timing_ms"] = { { "total", round12(result.stats.totalMs) },
      { "goal", round12(result.stats.goalMs) }, { "close", round12(result.stats.closeMs) },
      { "planning", round12(result.stats.planningMs) },
      { "simplify", round12(result.stats.simplifyMs) },
      { "timing", round12(result.stats.timingMs) } };
  return j.dump(2) + "\n";
}

std::string trajectoryToCsv(const RobotModel& robot, const std::vector<TrajectoryPoint>& trajectory)
{
  std::string out = "t";
  for (int v = 0; v < robot.dof(); ++v)
    out += "," + robot.joint(robot.variableJoint(v)).name;
  out += "\n";
  char buf[40];
  for (const auto& p : trajectory)
  {
    std::snprintf(buf, sizeof buf, "%.12g", p.t);
    out += buf;
    for (int v = 0; v < robot.dof(); ++v)
    {
      std::snprintf(buf, sizeof buf, ",%.12g", v < p.q.size() ? p.q[v] : 0.0);
      out += buf;
    }
    out += "\n";
  }
  return out;
}

} // namespace graspbox
