#include "io/BatchFile.h"

#include "util/Error.h"

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <nlohmann/json.hpp>
#include <sstream>
#include <sys/stat.h>
#include <unistd.h>

namespace graspbox
{

namespace
{

std::string systemError(const std::string& path, const char* what)
{
  return path + ": " + what + ": " + std::strerror(errno);
}

// The file's text; the length of its whole lines (up to the last newline).
std::string readAll(int fd, const std::string& path)
{
  std::string text;
  char buf[1 << 16];
  for (;;)
  {
    const ssize_t n = ::pread(fd, buf, sizeof buf, static_cast<off_t>(text.size()));
    if (n < 0)
      throw Error(systemError(path, "cannot read"));
    if (n == 0)
      return text;
    text.append(buf, static_cast<std::size_t>(n));
  }
}

} // namespace

std::string batchPlanLine(
  const std::string& object, std::uint64_t seed, const std::string& planJson)
{
  nlohmann::ordered_json j;
  j["object"] = object;
  j["seed"] = seed;
  j["plan"] = nlohmann::ordered_json::parse(planJson);
  return j.dump();
}

std::string batchErrorLine(
  const std::string& object, std::uint64_t seed, const std::string& message)
{
  nlohmann::ordered_json j;
  j["object"] = object;
  j["seed"] = seed;
  j["error"] = message;
  return j.dump();
}

BatchFile::BatchFile(const std::string& path)
  : path_(path)
{
  fd_ = ::open(path.c_str(), O_RDWR | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
  if (fd_ < 0)
    throw Error(systemError(path, "cannot open"));
  try
  {
    struct stat st;
    if (::fstat(fd_, &st) != 0 || !S_ISREG(st.st_mode))
      throw Error(path + ": not a regular file");
    const std::string text = readAll(fd_, path);
    const std::size_t whole = text.rfind('\n') == std::string::npos ? 0 : text.rfind('\n') + 1;
    if (whole < text.size() && ::ftruncate(fd_, static_cast<off_t>(whole)) != 0)
      throw Error(systemError(path, "cannot drop the cut last line"));
    std::istringstream lines(text.substr(0, whole));
    std::string line;
    for (int n = 1; std::getline(lines, line); ++n)
      if (!line.empty())
        record(line, n);
  }
  catch (...)
  {
    ::close(fd_);
    throw;
  }
}

BatchFile::~BatchFile()
{
  if (fd_ >= 0)
    ::close(fd_);
}

void BatchFile::record(const std::string& line, int lineNumber)
{
  nlohmann::json j;
  try
  {
    j = nlohmann::json::parse(line);
    const std::string object = j.at("object").get<std::string>();
    const std::uint64_t seed = j.at("seed").get<std::uint64_t>();
    written_.insert({ object, seed });
    BatchObjectSummary& s = summaries_[object];
    s.object = object;
    if (j.contains("error"))
    {
      ++s.errors;
    }
    else
    {
      const nlohmann::json& plan = j.at("plan");
      ++s.plans;
      if (plan.at("found").get<bool>())
      {
        ++s.found;
        s.bestEpsilon = std::max(s.bestEpsilon, plan.at("epsilon").get<double>());
      }
    }
    if (lineNumber > 0)
      ++resumed_;
  }
  catch (const nlohmann::json::exception& e)
  {
    throw LoadError(path_,
      "line " + std::to_string(lineNumber) +
        " is not a batch line (JSON with object, seed and plan or error): " + e.what());
  }
}

void BatchFile::appendLine(const std::string& line)
{
  if (line.find('\n') != std::string::npos)
    throw InvalidArgument("batch: a line must not contain a newline");
  const std::string text = line + "\n";
  // One write: with O_APPEND the kernel places it at the end whole.
  const ssize_t n = ::write(fd_, text.data(), text.size());
  if (n != static_cast<ssize_t>(text.size()))
    throw Error(systemError(path_, "cannot append a line"));
  record(line, 0);
}

bool BatchFile::written(const std::string& object, std::uint64_t seed) const
{
  return written_.count({ object, seed }) > 0;
}

void BatchFile::appendPlan(
  const std::string& object, std::uint64_t seed, const std::string& planJson)
{
  appendLine(batchPlanLine(object, seed, planJson));
}

void BatchFile::appendError(
  const std::string& object, std::uint64_t seed, const std::string& message)
{
  appendLine(batchErrorLine(object, seed, message));
}

std::vector<BatchObjectSummary> BatchFile::summary(const std::vector<std::string>& objects) const
{
  std::vector<BatchObjectSummary> out;
  std::set<std::string> seen;
  for (const std::string& o : objects)
  {
    if (!seen.insert(o).second)
      continue;
    const auto it = summaries_.find(o);
    BatchObjectSummary s = it == summaries_.end() ? BatchObjectSummary{} : it->second;
    s.object = o;
    out.push_back(s);
  }
  return out;
}

std::string batchSummaryText(const std::vector<BatchObjectSummary>& summary)
{
  std::ostringstream o;
  o << "object  plans  found  errors  best epsilon\n";
  int plans = 0, found = 0, errors = 0;
  for (const BatchObjectSummary& s : summary)
  {
    char eps[32];
    std::snprintf(eps, sizeof eps, "%.6g", s.bestEpsilon);
    o << s.object << "  " << s.plans << "  " << s.found << "  " << s.errors << "  "
      << (s.found > 0 ? eps : "-") << "\n";
    plans += s.plans;
    found += s.found;
    errors += s.errors;
  }
  o << "total: " << summary.size() << " objects, " << plans << " plans, " << found << " found, "
    << errors << " errors\n";
  return o.str();
}

} // namespace graspbox
