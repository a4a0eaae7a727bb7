#include "batch/JobSchedule.h"

#include "util/Error.h"

#include <limits>

namespace graspbox
{

JobSchedule::JobSchedule(std::vector<int> jobObject, int objects, int window)
  : jobObject_(std::move(jobObject))
  , objects_(static_cast<std::size_t>(objects))
  , window_(window)
{
  if (window < 1)
    throw InvalidArgument("batch: the window of loaded objects must be >= 1");
  for (std::size_t i = 0; i < jobObject_.size(); ++i)
  {
    const int o = jobObject_[i];
    if (o < 0 || o >= objects)
      throw InvalidArgument("batch: job " + std::to_string(i) + " names no object");
    objects_[o].jobs.push_back(i);
    ++objects_[o].unfinished;
  }
}

JobSchedule::Pick JobSchedule::next()
{
  const int closed = firstClosedWithJobs();
  if (closed >= 0 && open_ < window_)
    return take(closed, true);
  if (const int ready = longestReady(); ready >= 0)
    return take(ready, false);
  if (closed >= 0)
    return take(closed, true);
  if (const int loading = anyLoadingWithJobs(); loading >= 0)
    return take(loading, false);
  return {};
}

bool JobSchedule::finished(std::size_t job, double seconds)
{
  Object& o = objects_[jobObject_.at(job)];
  o.seconds += seconds;
  ++o.timed;
  if (--o.unfinished > 0)
    return false;
  o.state = State::Done;
  --open_;
  return true;
}

void JobSchedule::loaded(int object)
{
  Object& o = objects_.at(object);
  if (o.state == State::Loading)
    o.state = State::Ready;
}

JobSchedule::Pick JobSchedule::take(int object, bool opens)
{
  Object& o = objects_[object];
  if (opens)
  {
    o.state = State::Loading;
    ++open_;
  }
  Pick p;
  p.job = o.jobs[o.nextJob++];
  p.none = false;
  p.opens = opens;
  return p;
}

int JobSchedule::firstClosedWithJobs() const
{
  // Objects open in the order of their first jobs.
  int best = -1;
  for (std::size_t o = 0; o < objects_.size(); ++o)
    if (objects_[o].state == State::Closed && !objects_[o].jobs.empty() &&
      (best < 0 || objects_[o].jobs.front() < objects_[best].jobs.front()))
      best = static_cast<int>(o);
  return best;
}

int JobSchedule::longestReady() const
{
  int best = -1;
  double bestMean = -1.0;
  for (std::size_t o = 0; o < objects_.size(); ++o)
  {
    const Object& ob = objects_[o];
    if (ob.state != State::Ready || ob.nextJob >= ob.jobs.size())
      continue;
    const double mean = ob.timed == 0 ? std::numeric_limits<double>::infinity()
                                      : ob.seconds / static_cast<double>(ob.timed);
    // Ties (two objects not timed yet): the one whose next job comes first.
    if (best < 0 || mean > bestMean ||
      (mean == bestMean && ob.jobs[ob.nextJob] < objects_[best].jobs[objects_[best].nextJob]))
    {
      best = static_cast<int>(o);
      bestMean = mean;
    }
  }
  return best;
}

int JobSchedule::anyLoadingWithJobs() const
{
  for (std::size_t o = 0; o < objects_.size(); ++o)
    if (objects_[o].state == State::Loading && objects_[o].nextJob < objects_[o].jobs.size())
      return static_cast<int>(o);
  return -1;
}

} // namespace graspbox
