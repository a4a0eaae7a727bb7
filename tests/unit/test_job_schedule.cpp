// The batch's order of work (batch/JobSchedule): every job handed out once, objects opened in job
// order within the window, the loaded object whose jobs take longest first; and, in a simulated
// two-thread batch shaped like the YCB benchmark set, a shorter batch than planning in job order.
#include "batch/JobSchedule.h"
#include "util/Error.h"

#include <algorithm>
#include <gtest/gtest.h>
#include <numeric>
#include <set>
#include <vector>

using namespace graspbox;

namespace
{

// objects x jobsEach, listed object by object (as BatchRunner lists them).
std::vector<int> objectByObject(int objects, int jobsEach)
{
  std::vector<int> jobObject;
  for (int o = 0; o < objects; ++o)
    for (int k = 0; k < jobsEach; ++k)
      jobObject.push_back(o);
  return jobObject;
}

// Makespan of a batch on `threads` threads, simulated event by event: a job that opens its object
// loads it first (`load` s; a thread whose job's object another thread is loading waits for that
// load), then plans for seconds[object]. `inOrder`: jobs in job order, each object loaded by its
// first job, instead of the schedule's order.
double simulate(const std::vector<double>& seconds, int jobsEach, int threads, double load,
  bool inOrder, int window)
{
  const int objects = static_cast<int>(seconds.size());
  JobSchedule schedule(objectByObject(objects, jobsEach), objects, window);
  std::vector<double> loadedAt(objects, -1.0);
  std::vector<double> freeAt(threads, 0.0);
  std::size_t nextInOrder = 0;
  struct Running
  {
    double end;
    std::size_t job;
  };
  std::vector<Running> running; // finished in time order before the next pick
  for (;;)
  {
    const int t = static_cast<int>(std::min_element(freeAt.begin(), freeAt.end()) - freeAt.begin());
    const double now = freeAt[t];
    // Jobs that ended by now report their times before this thread picks.
    std::sort(running.begin(), running.end(), [](auto& a, auto& b) { return a.end < b.end; });
    while (!running.empty() && running.front().end <= now)
    {
      const std::size_t job = running.front().job;
      schedule.finished(job, seconds[job / jobsEach]);
      running.erase(running.begin());
    }
    for (int o = 0; o < objects; ++o)
      if (loadedAt[o] >= 0 && loadedAt[o] <= now)
        schedule.loaded(o);
    std::size_t job = 0;
    bool opens = false;
    if (inOrder)
    {
      if (nextInOrder == schedule.jobs())
        break;
      job = nextInOrder++;
      opens = job % jobsEach == 0;
    }
    else
    {
      const JobSchedule::Pick p = schedule.next();
      if (p.none)
        break;
      job = p.job;
      opens = p.opens;
    }
    const int o = static_cast<int>(job / jobsEach);
    double start = now;
    if (opens)
      loadedAt[o] = start = now + load;
    else
      start = std::max(now, loadedAt[o]);
    freeAt[t] = start + seconds[o];
    running.push_back({ freeAt[t], job });
  }
  return *std::max_element(freeAt.begin(), freeAt.end());
}

} // namespace

TEST(JobSchedule, HandsOutEveryJobOnceThenNone)
{
  JobSchedule s(objectByObject(3, 4), 3, 2);
  std::set<std::size_t> seen;
  for (int k = 0; k < 12; ++k)
  {
    const JobSchedule::Pick p = s.next();
    ASSERT_FALSE(p.none) << k;
    EXPECT_TRUE(seen.insert(p.job).second) << p.job;
    if (p.opens)
      s.loaded(static_cast<int>(p.job / 4));
  }
  EXPECT_TRUE(s.next().none);
  EXPECT_EQ(seen.size(), 12u);
}

TEST(JobSchedule, OpensObjectsInJobOrderWithinTheWindow)
{
  JobSchedule s(objectByObject(4, 3), 4, 2);
  const JobSchedule::Pick a = s.next(), b = s.next();
  EXPECT_TRUE(a.opens);
  EXPECT_TRUE(b.opens);
  EXPECT_EQ(a.job, 0u); // object 0's first job
  EXPECT_EQ(b.job, 3u); // object 1's first job
  s.loaded(0);
  // The window is full: object 0's next job, not a new object.
  const JobSchedule::Pick c = s.next();
  EXPECT_FALSE(c.opens);
  EXPECT_EQ(c.job, 1u);
  // Nothing loaded left to hand out (object 0's last job and object 1 loading): a thread with
  // nothing else to do opens object 2 rather than wait.
  EXPECT_EQ(s.next().job, 2u);
  const JobSchedule::Pick d = s.next();
  EXPECT_TRUE(d.opens);
  EXPECT_EQ(d.job, 6u);
}

TEST(JobSchedule, TheLoadedObjectWhoseJobsTakeLongestGoesFirst)
{
  JobSchedule s(objectByObject(3, 3), 3, 3);
  for (int k = 0; k < 3; ++k)
    s.loaded(static_cast<int>(s.next().job / 3)); // opens 0, 1, 2 (jobs 0, 3, 6)
  // Nothing has finished: the untimed objects in job order.
  EXPECT_EQ(s.next().job, 1u);
  s.finished(0, 1.0);
  s.finished(3, 3.0);
  // Object 2 has no finished job yet: it counts as the longest.
  EXPECT_EQ(s.next().job, 7u);
  s.finished(6, 2.0);
  // Means: object 0 1 s (its job 1 unfinished), object 1 3 s, object 2 2 s.
  EXPECT_EQ(s.next().job, 4u);
  EXPECT_EQ(s.next().job, 5u);
  EXPECT_EQ(s.next().job, 8u);
  EXPECT_EQ(s.next().job, 2u);
  EXPECT_TRUE(s.next().none);
}

TEST(JobSchedule, TheLastJobClosesItsObjectAndFreesTheWindow)
{
  JobSchedule s(objectByObject(2, 2), 2, 1);
  s.loaded(static_cast<int>(s.next().job / 2)); // opens 0
  EXPECT_EQ(s.next().job, 1u);
  EXPECT_FALSE(s.finished(0, 0.5));
  EXPECT_TRUE(s.finished(1, 0.5)); // object 0 done: released
  const JobSchedule::Pick p = s.next();
  EXPECT_TRUE(p.opens);
  EXPECT_EQ(p.job, 2u);
}

TEST(JobSchedule, RefusesABadWindowAndJobsOfNoObject)
{
  EXPECT_THROW((void)JobSchedule(objectByObject(1, 1), 1, 0), InvalidArgument);
  EXPECT_THROW((void)JobSchedule(std::vector<int>{ 0, 2 }, 2, 1), InvalidArgument);
}

TEST(JobSchedule, ALongObjectLateInTheListNoLongerEndsTheBatchOnOneThread)
{
  // Per-plan seconds of the ten YCB objects on the iiwa7 + Allegro, seed 1 (timing_ms.total of
  // graspbox-cli plan --samples 20, measured in session 12): the sugar box, 9th of 10, takes 1.27
  // s.
  const std::vector<double> seconds = { 0.063, 0.001, 0.001, 0.225, 0.250, 0.240, 0.016, 0.040,
    1.270, 0.088 };
  const int jobsEach = 5;
  const double load = 0.1;
  const double work = jobsEach * std::accumulate(seconds.begin(), seconds.end(), 0.0) +
    load * static_cast<double>(seconds.size());
  const double inOrder = simulate(seconds, jobsEach, 2, load, true, 8);
  const double scheduled = simulate(seconds, jobsEach, 2, load, false, 8);
  // In job order the sugar box's five plans come last: one thread ends with the odd one alone.
  EXPECT_GT(inOrder, work / 2 + 0.5);
  // Longest first: no thread idles for longer than the shortest work left when it ran out, here
  // well under a tenth of a second beyond the even split.
  EXPECT_LT(scheduled, work / 2 + 0.1) << "in order " << inOrder << ", work " << work;
  // One thread: the same work whatever the order.
  EXPECT_NEAR(simulate(seconds, jobsEach, 1, load, false, 8), work, 1e-9);
}
