#pragma once
// The clock and the trace of one grasp search: stage timers that add their time to a StageTimes
// field, and a tracer that appends SearchEvents through util/EventTrace.h, the planners' one
// tracing mechanism (nothing at all when the trace is null; an event's optional parts are set on
// the handle that emit() returns).
#include "search/SearchTrace.h"
#include "util/EventTrace.h"

#include <chrono>
#include <string>
#include <vector>

namespace graspbox
{

using SearchClock = TraceClock;

/// Adds the time from its construction to its destruction to `acc`, ms.
class StageTimer
{
public:
  explicit StageTimer(double& acc)
    : acc_(acc)
    , start_(SearchClock::now())
  {
  }
  ~StageTimer()
  {
    acc_ += msSince(start_);
  }
  StageTimer(const StageTimer&) = delete;
  StageTimer& operator=(const StageTimer&) = delete;

private:
  double& acc_;
  SearchClock::time_point start_;
};

/// Where in Algorithm 1 an event happened (-1: not applicable).
struct EventSite
{
  int sample = -1;
  int candidate = -1;
  int finger = -1;
};

class SearchTracer
{
public:
  /// The optional parts of the event just emitted; every setter does nothing when not tracing.
  class Event
  {
  public:
    explicit Event(SearchEvent* e)
      : e_(e)
    {
    }
    Event& delta(const Eigen::Vector3d& d);
    Event& posture(const Eigen::VectorXd& q);
    Event& contacts(const std::vector<Contact>& c);
    Event& value(double v);

  private:
    SearchEvent* e_;
  };

  SearchTracer(SearchTrace* trace, SearchClock::time_point start)
    : trace_(trace, start)
  {
  }
  bool enabled() const
  {
    return trace_.enabled();
  }
  /// The style whose search the next events belong to.
  void setStyle(int styleId)
  {
    style_ = styleId;
  }
  Event emit(SearchStage stage, bool ok, std::string reason, EventSite site = {});

private:
  EventTrace<SearchEvent> trace_;
  int style_ = 0;
};

} // namespace graspbox
