#pragma once
// The JSON-lines file of a grasp batch (docs/batch.md): one line per (object, seed),
//   {"object": PATH, "seed": S, "plan": <the plan --json document>}
// or, when the object cannot be loaded or planned, {"object": PATH, "seed": S, "error": MESSAGE}.
// graspbox-cli batch and the Python batch (on threads or on Dask) write it through this class, so
// their lines are the same bytes. Resumable: opening an existing file reads which (object, seed)
// pairs are written; a last line cut short by a crash is dropped. Each line is appended with one
// write(2) on a descriptor opened with O_APPEND, so a reader never sees half a line of a
// finished write, and a killed batch leaves only whole lines (or one cut line, dropped on resume).
#include <cstdint>
#include <map>
#include <set>
#include <string>
#include <utility>
#include <vector>

namespace graspbox
{

/// Per object: the lines written (this run or an earlier one) and what they say.
struct BatchObjectSummary
{
  std::string object;
  int plans = 0;            ///< lines with a plan
  int found = 0;            ///< of which found a grasp
  int errors = 0;           ///< lines with an error
  double bestEpsilon = 0.0; ///< of the found grasps' best grasps
};

class BatchFile
{
public:
  /// Opens (creates) `path` for appending and reads its lines. Throws LoadError naming the file
  /// and the line for a line that is not a batch line (not JSON, or no object/seed), and Error
  /// when the file cannot be opened or a cut last line cannot be dropped.
  explicit BatchFile(const std::string& path);
  ~BatchFile();
  BatchFile(const BatchFile&) = delete;
  BatchFile& operator=(const BatchFile&) = delete;

  bool written(const std::string& object, std::uint64_t seed) const;
  /// Appends the line of a plan (planJson: a plan --json document). Throws Error on a failed write.
  void appendPlan(const std::string& object, std::uint64_t seed, const std::string& planJson);
  void appendError(const std::string& object, std::uint64_t seed, const std::string& message);
  /// Appends a line made by batchPlanLine or batchErrorLine. Throws LoadError when it is not one.
  void appendLine(const std::string& line);
  /// Lines read at opening (0 for a new file).
  int resumedLines() const
  {
    return resumed_;
  }
  /// One summary per object, in the order `objects` names them (objects without lines included).
  std::vector<BatchObjectSummary> summary(const std::vector<std::string>& objects) const;

private:
  void record(const std::string& line, int lineNumber);
  std::string path_;
  int fd_ = -1;
  int resumed_ = 0;
  std::set<std::pair<std::string, std::uint64_t>> written_;
  std::map<std::string, BatchObjectSummary> summaries_;
};

/// The lines of a plan or an error (no trailing newline), as BatchFile writes them.
std::string batchPlanLine(
  const std::string& object, std::uint64_t seed, const std::string& planJson);
std::string batchErrorLine(
  const std::string& object, std::uint64_t seed, const std::string& message);

/// The summary as a table: object, plans, found, errors, best epsilon.
std::string batchSummaryText(const std::vector<BatchObjectSummary>& summary);

} // namespace graspbox
