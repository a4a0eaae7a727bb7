#pragma once
// The order a batch's (object, seed) jobs are planned in (docs/batch.md, "Order of work"): objects
// opened (loaded) in job order by their first job, at most `window` at once while loaded objects
// still have jobs to hand out (a thread with nothing else to do opens the next object anyway, so at
// most window + threads - 1 are loaded); among the loaded objects, the
// jobs of the object whose finished jobs took longest on average first (an object none of whose
// jobs has finished yet counts as the longest), so that the long plans start early and the short
// ones fill the threads at the end: longest-processing-time-first with durations learned as the
// batch runs. The order changes only when a line is computed, never what it says or where it is
// written (BatchRunner writes lines in job order).
//
// Not thread-safe: BatchRunner calls it under its lock.
#include <cstddef>
#include <vector>

namespace graspbox
{

class JobSchedule
{
public:
  /// jobObject[i]: the object of job i, in job order; objects are numbered 0..objects-1.
  /// window >= 1: objects loaded at once.
  JobSchedule(std::vector<int> jobObject, int objects, int window);

  struct Pick
  {
    std::size_t job = 0;
    bool none = true;   ///< every job has been handed out
    bool opens = false; ///< the job's object is not loaded: the caller loads it
  };
  /// The next job to plan (see the file comment): a new object's first job while the window has
  /// room, else a job of the loaded object that takes longest, else a new object's first job,
  /// else a job of an object another thread is loading (the caller waits for that load).
  Pick next();
  /// The job has been planned in `seconds`. Returns true when it was its object's last job (the
  /// object is closed: the caller releases its workspace and the window has room again).
  bool finished(std::size_t job, double seconds);
  /// The object opened by a Pick with `opens` is loaded (or failed to load).
  void loaded(int object);

  std::size_t jobs() const
  {
    return jobObject_.size();
  }

private:
  enum class State
  {
    Closed,  ///< not opened yet
    Loading, ///< opened, its workspace being loaded
    Ready,   ///< loaded: its jobs can start
    Done     ///< every job finished
  };
  struct Object
  {
    State state = State::Closed;
    std::vector<std::size_t> jobs; ///< in job order
    std::size_t nextJob = 0;       ///< jobs[nextJob] is the first not handed out
    std::size_t unfinished = 0;
    double seconds = 0.0; ///< summed over finished jobs
    std::size_t timed = 0;
  };

  Pick take(int object, bool opens);
  int firstClosedWithJobs() const;
  int longestReady() const;
  int anyLoadingWithJobs() const;

  std::vector<int> jobObject_;
  std::vector<Object> objects_;
  int window_;
  int open_ = 0; ///< objects Loading or Ready
};

} // namespace graspbox
