#include "io/TraceJson.h"

#include "io/JsonValues.h"

namespace graspbox
{

std::string traceToJson(const RobotModel& robot, const SearchTrace& trace, bool withTiming)
{
  using nlohmann::json;
  json events = json::array();
  for (const SearchEvent& e : trace)
  {
    json j = { { "stage", stageName(e.stage) }, { "style", e.style }, { "ok", e.ok },
      { "reason", e.reason }, { "sample", e.sample }, { "candidate", e.candidate },
      { "finger", e.finger }, { "delta", vectorJson(e.delta) }, { "value", e.value } };
    if (e.q.size() > 0)
      j["q"] = jointMapJson(robot, e.q);
    j["contacts"] = contactsJson(robot, e.contacts);
    if (withTiming)
      j["time_ms"] = e.timeMs;
    events.push_back(j);
  }
  return json{ { "events", events } }.dump(1) + "\n";
}

} // namespace graspbox
