#include "batch/BatchRunner.h"

#include "batch/JobSchedule.h"
#include "collision/CollisionWorld.h"
#include "util/Error.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <exception>
#include <memory>
#include <mutex>
#include <optional>
#include <set>
#include <thread>

namespace graspbox
{

namespace
{

struct Job
{
  int object = 0; ///< index into the run's objects
  std::uint64_t seed = 0;
};

// One object's workspace, loaded by the job that opens it (JobSchedule), released after its last.
struct ObjectSlot
{
  std::once_flag loaded;
  std::shared_ptr<const Workspace> ws;
  std::string error;
};

struct Line
{
  std::string text;
  bool found = false;
};

class Run
{
public:
  Run(const BatchRequest& request, BatchFile& out)
    : request_(request)
    , out_(out)
    , slots_(request.objects.size())
    , schedule_({}, 0, 1)
    , start_(std::chrono::steady_clock::now())
  {
    // A pair listed twice (the same object or seed named twice) is planned once.
    std::set<std::pair<std::string, std::uint64_t>> queued;
    for (std::size_t o = 0; o < request.objects.size(); ++o)
      for (std::uint64_t seed : request.seeds)
        if (!out.written(request.objects[o], seed) &&
          queued.insert({ request.objects[o], seed }).second)
        {
          jobs_.push_back({ static_cast<int>(o), seed });
        }
        else
        {
          ++result_.skipped;
        }
    lines_.resize(jobs_.size());
    std::vector<int> jobObject;
    for (const Job& j : jobs_)
      jobObject.push_back(j.object);
    const int window = request.window > 0 ? request.window : 4 * std::max(1, request.threads);
    schedule_ = JobSchedule(std::move(jobObject), static_cast<int>(slots_.size()), window);
  }

  BatchRunResult operator()()
  {
    const int n = std::max(1, std::min<int>(request_.threads, static_cast<int>(jobs_.size())));
    if (!jobs_.empty())
    {
      base(); // its LoadError ends the batch before any thread starts
    }
    std::vector<std::thread> threads;
    for (int t = 1; t < n; ++t)
      threads.emplace_back([this] { work(); });
    work();
    for (std::thread& t : threads)
      t.join();
    if (failure_)
      std::rethrow_exception(failure_);
    result_.cancelled = stopped();
    return result_;
  }

private:
  bool stopped() const
  {
    return failed_ || (request_.cancelled && request_.cancelled());
  }

  void work()
  {
    while (!stopped())
    {
      JobSchedule::Pick pick;
      {
        std::lock_guard<std::mutex> lock(pickMutex_);
        pick = schedule_.next();
      }
      if (pick.none)
        return;
      const Job& job = jobs_[pick.job];
      const Workspace* ws = workspace(job.object);
      const auto t0 = std::chrono::steady_clock::now();
      Line line = plan(job, ws);
      bool last = false;
      {
        std::lock_guard<std::mutex> lock(pickMutex_);
        last = schedule_.finished(
          pick.job, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
      }
      if (last)
        slots_[job.object].ws.reset();
      write(pick.job, std::move(line));
    }
  }

  // The robot, hand and environment without an object, loaded once for every object (the
  // first thread to need it loads it; a bad scene or robot ends the batch with its error).
  const Workspace& base()
  {
    std::call_once(baseLoaded_,
      [&]
      {
        WorkspaceRequest r = request_.models;
        r.objectFile.clear();
        r.noObject = true;
        base_ = loadWorkspace(r);
      });
    return base_;
  }

  const Workspace* workspace(int object)
  {
    ObjectSlot& slot = slots_[object];
    std::call_once(slot.loaded,
      [&]
      {
        WorkspaceRequest r = request_.models;
        r.objectFile = request_.objects[object];
        try
        {
          // withObject builds the object's OCPs and collision geometry (Workspace::models) while
          // the object counts as loading: a free thread takes another object's job meanwhile.
          slot.ws = std::make_shared<const Workspace>(withObject(base(), r));
        }
        catch (const Error& e)
        {
          slot.error = e.what();
        }
        std::lock_guard<std::mutex> lock(pickMutex_);
        schedule_.loaded(object);
      });
    return slot.ws.get();
  }

  Line plan(const Job& job, const Workspace* ws)
  {
    const std::string& object = request_.objects[job.object];
    if (!ws)
      return { batchErrorLine(object, job.seed, slots_[job.object].error), false };
    PlanRequest r = request_.plan;
    r.search.seed = job.seed;
    r.trace = false;
    r.cancelled = [this] { return stopped(); };
    try
    {
      const PlanResult result = planGrasp(*ws, r);
      return { batchPlanLine(object, job.seed, planResultToJson(*ws, result, request_.withTiming)),
        result.search.found() };
    }
    catch (const Error& e)
    {
      return { batchErrorLine(object, job.seed, e.what()), false };
    }
  }

  // Stores line i and writes every line from the first unwritten one on that is ready.
  void write(std::size_t i, Line line)
  {
    std::lock_guard<std::mutex> lock(mutex_);
    const bool found = line.found;
    lines_[i] = std::move(line);
    try
    {
      for (; flushed_ < lines_.size() && lines_[flushed_]; ++flushed_)
        writeLine(*lines_[flushed_]);
    }
    catch (...)
    {
      failure_ = std::current_exception();
      failed_ = true;
      return;
    }
    // Progress counts the plans done, not the lines written: a line waits for the ones before it
    // (JobSchedule runs long plans first), and the count should not.
    ++progress_.done;
    progress_.total = static_cast<int>(jobs_.size());
    progress_.found += found;
    progress_.elapsedS =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    if (request_.progress)
      request_.progress(progress_);
  }

  void writeLine(const Line& line)
  {
    // The pair is in the line; BatchFile reads it back for the summary and the resume.
    out_.appendLine(line.text);
    ++result_.planned;
    lines_[flushed_]->text.clear();
  }

  const BatchRequest& request_;
  BatchFile& out_;
  std::vector<Job> jobs_;
  std::vector<ObjectSlot> slots_;
  std::vector<std::optional<Line>> lines_;
  std::once_flag baseLoaded_;
  Workspace base_;
  std::mutex pickMutex_; ///< guards schedule_
  JobSchedule schedule_;
  std::size_t flushed_ = 0;
  std::mutex mutex_;
  std::exception_ptr failure_;
  std::atomic<bool> failed_{ false };
  BatchRunResult result_;
  BatchProgress progress_;
  std::chrono::steady_clock::time_point start_;
};

} // namespace

BatchRunResult runBatch(const BatchRequest& request, BatchFile& out)
{
  if (request.objects.empty())
    throw InvalidArgument("batch: no objects");
  if (request.seeds.empty())
    throw InvalidArgument("batch: no seeds");
  if (request.threads < 1)
    throw InvalidArgument("batch: threads must be >= 1");
  return Run(request, out)();
}

} // namespace graspbox
