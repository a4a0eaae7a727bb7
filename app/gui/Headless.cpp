// The headless mode of graspbox: scenarios rendered offscreen, compared with baselines, without Qt.
// Debian's VTK can only render through an X server, so without DISPLAY this starts a private Xvfb
// for the run and stops it at exit (and, through PR_SET_PDEATHSIG, if this process dies).
#include "Headless.h"

#include "io/ScenarioFile.h"
#include "scene/ImageCompare.h"
#include "scene/ScenarioRunner.h"
#include "util/Error.h"

#include <CLI/CLI.hpp>
#include <cerrno>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <fcntl.h>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <optional>
#include <poll.h>
#include <signal.h>
#include <string>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>
#include <vector>

// Last: Xlib defines macros (Success, Status, None...) that clash with Eigen and others.
#include <X11/Xlib.h>

namespace
{
namespace fs = std::filesystem;

constexpr int kExitFail = 1;
constexpr int kExitUsage = 2;
constexpr int kExitSkip = 77;
constexpr int kXvfbStartSeconds = 15;

/// Opens an X connection. Connecting to Xvfb fails now and then on a loaded machine (EAGAIN or a
/// reset, seen in about one attempt in ten here), so it is tried up to 50 times, 20 ms apart.
Display* openDisplay(const std::string& name)
{
  for (int attempt = 0; attempt < 50; ++attempt)
  {
    if (Display* d = XOpenDisplay(name.c_str()))
      return d;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return nullptr;
}

/// The X connection of the run, closed at exit.
struct DisplayConnection
{
  Display* display = nullptr;
  DisplayConnection() = default;
  DisplayConnection(const DisplayConnection&) = delete;
  DisplayConnection& operator=(const DisplayConnection&) = delete;
  ~DisplayConnection()
  {
    if (display)
      XCloseDisplay(display);
  }
};

std::string findOnPath(const std::string& program)
{
  const char* path = std::getenv("PATH");
  std::string dirs = path && *path ? path : "/usr/local/bin:/usr/bin:/bin";
  std::size_t start = 0;
  while (start <= dirs.size())
  {
    const std::size_t end = dirs.find(':', start);
    std::string dir =
      dirs.substr(start, end == std::string::npos ? std::string::npos : end - start);
    if (dir.empty())
      dir = ".";
    const std::string candidate = dir + "/" + program;
    if (::access(candidate.c_str(), X_OK) == 0)
      return candidate;
    if (end == std::string::npos)
      break;
    start = end + 1;
  }
  return {};
}

/// A private X server for this run: `Xvfb -displayfd FD -screen 0 1280x1024x24 -nolisten tcp
/// -noreset` (-noreset: the server does not reset when its last client leaves; a window opened
/// during such a reset fails, "bad X server connection", on a busy machine).
class PrivateXvfb
{
public:
  PrivateXvfb() = default;
  PrivateXvfb(const PrivateXvfb&) = delete;
  PrivateXvfb& operator=(const PrivateXvfb&) = delete;
  ~PrivateXvfb()
  {
    stop();
  }

  /// Starts it and returns its display name (":N"); "" with *error set on failure.
  std::string start(std::string* error)
  {
    const std::string exe = findOnPath("Xvfb");
    if (exe.empty())
    {
      *error = "DISPLAY is not set and Xvfb is not installed (Debian: apt-get install xvfb), "
               "so there is no X server to render with";
      return {};
    }
    char logName[] = "/tmp/graspbox-xvfb-XXXXXX";
    const int logFd = ::mkstemp(logName);
    if (logFd >= 0)
      logFile_ = logName;
    int fds[2];
    if (::pipe(fds) != 0)
    {
      *error = std::string("cannot create a pipe for Xvfb: ") + std::strerror(errno);
      if (logFd >= 0)
        ::close(logFd);
      return {};
    }
    const pid_t parent = ::getpid();
    pid_ = ::fork();
    if (pid_ < 0)
    {
      *error = std::string("cannot start Xvfb: ") + std::strerror(errno);
      ::close(fds[0]);
      ::close(fds[1]);
      if (logFd >= 0)
        ::close(logFd);
      return {};
    }
    if (pid_ == 0)
    {
      // Child: die with the parent, keep only the display pipe, log to the temporary file.
      ::prctl(PR_SET_PDEATHSIG, SIGTERM);
      if (::getppid() != parent)
        ::_exit(127);
      ::close(fds[0]);
      const int devnull = ::open("/dev/null", O_RDWR);
      if (devnull >= 0)
      {
        ::dup2(devnull, 0);
        ::dup2(logFd >= 0 ? logFd : devnull, 1);
        ::dup2(logFd >= 0 ? logFd : devnull, 2);
      }
      const std::string fd = std::to_string(fds[1]);
      ::execl(exe.c_str(), "Xvfb", "-displayfd", fd.c_str(), "-screen", "0", "1280x1024x24",
        "-nolisten", "tcp", "-noreset", static_cast<char*>(nullptr));
      ::_exit(127);
    }
    ::close(fds[1]);
    if (logFd >= 0)
      ::close(logFd);

    // Xvfb writes the display number and a newline once it accepts connections.
    std::string number;
    const auto deadline =
      std::chrono::steady_clock::now() + std::chrono::seconds(kXvfbStartSeconds);
    bool done = false;
    while (!done)
    {
      const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
        deadline - std::chrono::steady_clock::now())
                          .count();
      if (left <= 0)
        break;
      pollfd p{ fds[0], POLLIN, 0 };
      const int ready = ::poll(&p, 1, static_cast<int>(left));
      if (ready < 0 && errno == EINTR)
        continue;
      if (ready <= 0)
        break;
      char buf[32];
      const ssize_t got = ::read(fds[0], buf, sizeof buf);
      if (got <= 0)
        break;
      for (ssize_t i = 0; i < got; ++i)
      {
        if (buf[i] == '\n')
          done = true;
        else if (buf[i] >= '0' && buf[i] <= '9')
          number += buf[i];
      }
    }
    ::close(fds[0]);
    if (!done || number.empty())
    {
      int status = 0;
      const bool exited = ::waitpid(pid_, &status, WNOHANG) == pid_;
      if (exited)
        pid_ = -1;
      *error = exited
        ? "Xvfb exited before reporting its display"
        : "Xvfb did not report a display within " + std::to_string(kXvfbStartSeconds) + " s";
      const std::string last = lastLogLine();
      if (!last.empty())
        *error += " (its last message: " + last + ")";
      stop();
      return {};
    }
    return ":" + number;
  }

  void stop()
  {
    if (pid_ > 0)
    {
      ::kill(pid_, SIGTERM);
      int status = 0;
      bool gone = false;
      for (int i = 0; i < 50 && !gone; ++i)
      {
        gone = ::waitpid(pid_, &status, WNOHANG) == pid_;
        if (!gone)
          std::this_thread::sleep_for(std::chrono::milliseconds(50));
      }
      if (!gone)
      {
        ::kill(pid_, SIGKILL);
        ::waitpid(pid_, &status, 0);
      }
      pid_ = -1;
    }
    if (!logFile_.empty())
    {
      std::error_code ec;
      fs::remove(logFile_, ec);
      logFile_.clear();
    }
  }

private:
  std::string lastLogLine() const
  {
    std::ifstream in(logFile_);
    std::string line, last;
    while (std::getline(in, line))
      if (!line.empty())
        last = line;
    return last;
  }

  pid_t pid_ = -1;
  std::string logFile_;
};

struct Options
{
  std::vector<std::string> scenarios;
  std::string output = ".";
  std::string baselineDir;
  std::string updateDir;
  graspbox::ui::ImageCompareOptions compare;
  bool skipWithoutDisplay = false;
  bool quiet = false;
};

/// Exit code for "cannot render": a skip only when asked for and not in CI.
int renderImpossible(const Options& opt, const std::string& why)
{
  const char* ci = std::getenv("CI");
  const bool inCi = ci && std::string(ci) == "true";
  if (opt.skipWithoutDisplay && !inCi)
  {
    std::cout << "graspbox: skipped, rendering is impossible here: " << why << "\n";
    return kExitSkip;
  }
  std::cerr << "graspbox: cannot render: " << why
            << (inCi && opt.skipWithoutDisplay ? " (CI=true: render tests must not skip)" : "")
            << "\n";
  return kExitFail;
}

} // namespace

namespace
{

// A value that ends the run: the process's exit status.
using Exit = std::optional<int>;

// argv after "--headless" into opt (CLI11, as graspbox-cli); an exit status for --help and usage
// errors.
Exit parseHeadlessOptions(int argc, char** argv, Options& opt)
{
  CLI::App app{ "Renders each scenario's screenshots into the output folder without a window, and "
                "compares them with baselines when asked. Without DISPLAY a private Xvfb is "
                "started for the run. Format and examples: docs/headless.md",
    "graspbox --headless" };
  app.add_option("scenarios", opt.scenarios, "scenario files (*.yaml)")->required();
  app.add_option("-o,--output", opt.output, "folder of the rendered images")->capture_default_str();
  CLI::Option* baseline = app.add_option("--baseline-dir", opt.baselineDir,
    "compare every image with DIR/<name>.png; a mismatch writes <name>.diff.png next to the "
    "actual image and fails");
  CLI::Option* update = app.add_option("--update-baselines", opt.updateDir,
    "copy every rendered image into DIR (after an intended change)");
  baseline->excludes(update);
  app
    .add_option(
      "--threshold", opt.compare.threshold, "a pixel differs when a channel differs by more than N")
    ->check(CLI::Range(0, 255))
    ->capture_default_str();
  app
    .add_option(
      "--max-fraction", opt.compare.maxFraction, "images match when at most F of the pixels differ")
    ->check(CLI::Range(0.0, 1.0))
    ->capture_default_str();
  app.add_flag("--skip-without-display", opt.skipWithoutDisplay,
    "exit 77 (a skip for ctest) when rendering is impossible, unless CI=true");
  app.add_flag("-q,--quiet", opt.quiet, "no progress lines on stdout (errors still on stderr)");
  try
  {
    // argv[1] is "--headless": the rest are this mode's arguments.
    app.parse(argc - 1, argv + 1);
  }
  catch (const CLI::ParseError& e)
  {
    return app.exit(e) == 0 ? 0 : kExitUsage;
  }
  return std::nullopt;
}

// Every scenario read before anything starts: a bad file fails fast, with its line.
Exit loadScenarios(const Options& opt, std::vector<graspbox::Scenario>& scenarios)
{
  std::map<std::string, std::string> writer; // screenshot name -> scenario that writes it
  try
  {
    for (const std::string& file : opt.scenarios)
    {
      scenarios.push_back(graspbox::loadScenarioFile(file));
      for (const std::string& name : scenarios.back().screenshots())
      {
        const auto [it, fresh] = writer.emplace(name, file);
        if (!fresh)
        {
          std::cerr << "graspbox: screenshot " << name << " is written by both " << it->second
                    << " and " << file << "\n";
          return kExitFail;
        }
      }
    }
  }
  catch (const std::exception& e)
  {
    std::cerr << "graspbox: " << e.what() << "\n";
    return kExitFail;
  }
  return std::nullopt;
}

// An X server: the caller's, or a private Xvfb for this run.
Exit connectDisplay(const Options& opt, PrivateXvfb& xvfb, DisplayConnection& connection)
{
  const char* display = std::getenv("DISPLAY");
  if (display && *display)
  {
    connection.display = openDisplay(display);
    if (!connection.display)
      return renderImpossible(opt,
        std::string("cannot open the X display '") + display +
          "' (unset DISPLAY to let graspbox start its own Xvfb)");
    return std::nullopt;
  }
  std::string error;
  const std::string name = xvfb.start(&error);
  if (name.empty())
    return renderImpossible(opt, error);
  ::setenv("DISPLAY", name.c_str(), 1);
  connection.display = openDisplay(name);
  if (!connection.display)
    return renderImpossible(opt, "the private Xvfb on " + name + " accepts no connection");
  if (!opt.quiet)
    std::cout << "graspbox: started Xvfb on display " << name << " for this run\n";
  return std::nullopt;
}

// --update-baselines: the image copied into the update folder.
Exit updateBaseline(const Options& opt, const std::string& image)
{
  const std::string name = fs::path(image).filename().string();
  std::error_code ec;
  fs::create_directories(opt.updateDir, ec);
  const fs::path target = fs::path(opt.updateDir) / name;
  fs::copy_file(image, target, fs::copy_options::overwrite_existing, ec);
  if (ec)
  {
    std::cerr << "graspbox: cannot copy " << image << " to " << target.string() << ": "
              << ec.message() << "\n";
    return kExitFail;
  }
  std::cout << "graspbox: baseline " << target.string() << " updated\n";
  return std::nullopt;
}

// --baseline-dir: the image against its baseline; false (reported) when they differ.
bool matchesBaseline(const Options& opt, const std::string& image)
{
  const std::string name = fs::path(image).filename().string();
  const fs::path baseline = fs::path(opt.baselineDir) / name;
  std::error_code ec;
  if (!fs::exists(baseline, ec))
  {
    std::cerr << "graspbox: FAIL " << name << ": no baseline " << baseline.string()
              << "; the actual image is " << image
              << " (look at it, then copy it there or run the update-baselines target)\n";
    return false;
  }
  graspbox::ui::RgbImage actual, expected, diff;
  std::string error;
  if (!graspbox::ui::readPng(image, &actual, &error) ||
    !graspbox::ui::readPng(baseline.string(), &expected, &error))
  {
    std::cerr << "graspbox: FAIL " << name << ": " << error << "\n";
    return false;
  }
  const auto cmp = graspbox::ui::compareImages(actual, expected, opt.compare, &diff);
  if (cmp.match)
  {
    if (!opt.quiet)
      std::cout << "graspbox: ok " << name << ": " << cmp.summary << "\n";
    return true;
  }
  const std::string diffFile =
    (fs::path(image).parent_path() / (fs::path(image).stem().string() + ".diff.png")).string();
  std::string diffError;
  const bool wroteDiff = graspbox::ui::writePng(diffFile, diff, &diffError);
  std::cerr << "graspbox: FAIL " << name << ": " << cmp.summary << "; actual " << image
            << (wroteDiff ? ", diff " + diffFile : ", no diff image (" + diffError + ")")
            << ", baseline " << baseline.string() << "\n";
  return false;
}

// Renders one scenario and checks (or updates) its images; counts them.
Exit runOneScenario(
  const Options& opt, const graspbox::Scenario& sc, void* display, int& compared, int& failures)
{
  graspbox::ui::ScenarioRunOptions run;
  run.outputDir = opt.output;
  run.displayId = display;
  if (!opt.quiet)
    run.log = [&sc](const std::string& line) { std::cout << sc.name << ": " << line << "\n"; };
  graspbox::ui::ScenarioRunResult result;
  try
  {
    result = graspbox::ui::runScenario(sc, run);
  }
  catch (const graspbox::ui::RenderError& e)
  {
    std::cerr << "graspbox: " << sc.sourceFile << ": " << e.what() << "\n";
    return kExitFail;
  }
  catch (const std::exception& e)
  {
    std::cerr << "graspbox: " << e.what() << "\n";
    return kExitFail;
  }
  for (const std::string& image : result.images)
  {
    if (!opt.updateDir.empty())
    {
      if (Exit e = updateBaseline(opt, image))
        return e;
      continue;
    }
    if (opt.baselineDir.empty())
      continue;
    ++compared;
    failures += !matchesBaseline(opt, image);
  }
  return std::nullopt;
}

} // namespace

int runHeadless(int argc, char** argv)
{
  Options opt;
  if (Exit e = parseHeadlessOptions(argc, argv, opt))
    return *e;
  std::vector<graspbox::Scenario> scenarios;
  if (Exit e = loadScenarios(opt, scenarios))
    return *e;
  // Declared before the connection, so the connection closes before the server stops.
  PrivateXvfb xvfb;
  DisplayConnection connection;
  if (Exit e = connectDisplay(opt, xvfb, connection))
    return *e;
  int failures = 0;
  int compared = 0;
  for (const graspbox::Scenario& sc : scenarios)
    if (Exit e = runOneScenario(opt, sc, connection.display, compared, failures))
      return *e;
  if (compared > 0)
  {
    if (failures == 0)
      std::cout << "graspbox: all " << compared << " images match their baselines\n";
    else
      std::cerr << "graspbox: " << failures << " of " << compared
                << " images do not match their baselines\n";
  }
  return failures == 0 ? 0 : kExitFail;
}
