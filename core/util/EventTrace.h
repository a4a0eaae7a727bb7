#pragma once
// The one tracing mechanism of Graspbox's planners: a run appends timed events to a list the caller
// owns, or to nothing when the caller asked for no trace. The grasp search's events
// (search/SearchTrace.h SearchEvent) and the path planner's (path/ApproachPlanner.h PathEvent),
// OMPL's messages during a path included, all go through one of these. An event type has a
// `double timeMs` field, which add() sets to the milliseconds since the run started.
#include "util/Elapsed.h"

#include <utility>
#include <vector>

namespace graspbox
{

using TraceClock = SteadyClock;

template<class Event>
class EventTrace
{
public:
  /// `events` null: tracing off (add() does nothing).
  EventTrace(std::vector<Event>* events, TraceClock::time_point start)
    : events_(events)
    , start_(start)
  {
  }
  bool enabled() const
  {
    return events_ != nullptr;
  }
  TraceClock::time_point start() const
  {
    return start_;
  }
  /// Appends `e` stamped with the time since the start; the appended event, or null when off.
  Event* add(Event e)
  {
    if (!events_)
      return nullptr;
    e.timeMs = msSince(start_);
    events_->push_back(std::move(e));
    return &events_->back();
  }

private:
  std::vector<Event>* events_;
  TraceClock::time_point start_;
};

} // namespace graspbox
