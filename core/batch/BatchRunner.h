#pragma once
// A grasp batch on one machine: every (object, seed) pair not yet in the batch file planned on
// `threads` threads, each object's workspace loaded once (by the job that opens it) and released
// after its last. A free thread takes its next job from batch/JobSchedule: a few
// objects loaded at once, the jobs of the object whose plans take longest first, so that two
// threads load two objects at once instead of one waiting for the other's load, and the batch does
// not end on one thread finishing a long plan while the other has nothing left. Each thread plans
// with its own state and seed on the shared const workspace, so a line is the same whatever the
// number of threads and whatever order the jobs ran in; lines are written in job order (objects as
// listed, seeds as listed), so the whole file is too.
#include "io/BatchFile.h"
#include "planner/GraspPlanner.h"
#include "planner/Workspace.h"

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace graspbox
{

struct BatchProgress
{
  int done = 0;  ///< plans done this run (their lines are written in job order, maybe later)
  int total = 0; ///< jobs of this run (pairs already in the file excluded)
  int found = 0; ///< of the done ones, plans that found a grasp
  double elapsedS = 0.0;
};

struct BatchRequest
{
  WorkspaceRequest models; ///< scene, robot, hand...; its objectFile is set per object
  std::vector<std::string> objects;
  std::vector<std::uint64_t> seeds;
  PlanRequest plan; ///< its search seed is set per job; trace and cancelled are ignored
  int threads = 1;
  /// Objects loaded at once while loaded ones still have jobs (JobSchedule); 0: 4 x threads.
  int window = 0;
  bool withTiming = false; ///< keep timing_ms in the plans (then lines differ between runs)
  /// Called after each plan is done (and the lines it let through are written), from the thread
  /// that planned it, one call at a time.
  std::function<void(const BatchProgress&)> progress;
  /// Polled between jobs and during plans; true stops the batch after the lines in flight.
  std::function<bool()> cancelled;
};

struct BatchRunResult
{
  int planned = 0; ///< lines written this run
  int skipped = 0; ///< (object, seed) pairs already in the file
  bool cancelled = false;
};

/// Runs the batch into `out`. Throws InvalidArgument for no objects, no seeds or threads < 1, and
/// rethrows a failed write of `out` (the lines before it stay).
BatchRunResult runBatch(const BatchRequest& request, BatchFile& out);

} // namespace graspbox
