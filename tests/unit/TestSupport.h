#pragma once
// Helpers shared by the unit tests: where the project's resources and ../shared models are, and an
// Eigen comparison that prints both sides on failure.
#include "util/Log.h"

#include <Eigen/Core>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <mutex>
#include <string>
#include <unistd.h>
#include <vector>

namespace graspbox::test
{

inline std::string sourceDir()
{
  return GRASPBOX_SOURCE_DIR;
}
inline std::string resources()
{
  return sourceDir() + "/resources";
}

/// The shared models folder, or "" when this machine has none (tests then GTEST_SKIP()).
inline std::string sharedDir()
{
  if (const char* env = std::getenv("GRASPBOX_SHARED_DIR"); env && *env)
    return env;
  std::error_code ec;
  if (std::filesystem::is_directory(GRASPBOX_SHARED_DIR "/models", ec))
    return GRASPBOX_SHARED_DIR;
  return "";
}

#define GRASPBOX_REQUIRE_SHARED(var)                                                               \
  const std::string var = ::graspbox::test::sharedDir();                                           \
  if (var.empty())                                                                                 \
  GTEST_SKIP() << "no ../shared on this machine"

/// A fresh folder per test (named after the test), removed with everything in it at the end.
class TempDir
{
public:
  TempDir()
  {
    static int counter = 0;
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    path_ = std::filesystem::temp_directory_path() /
      ("graspbox_" + std::string(info->test_suite_name()) + "_" + info->name() + "_" +
        std::to_string(::getpid()) + "_" + std::to_string(counter++));
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~TempDir()
  {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  /// Writes text (bytes) to name inside the folder, creating sub-folders; returns the path.
  std::string write(const std::string& name, const std::string& text) const
  {
    const std::filesystem::path p = path_ / name;
    std::filesystem::create_directories(p.parent_path());
    std::ofstream(p, std::ios::binary) << text;
    return p.string();
  }
  std::string path(const std::string& name = "") const
  {
    return (path_ / name).lexically_normal().string();
  }

private:
  std::filesystem::path path_;
};

/// Collects the warnings and errors logged through util/Log.h while it lives.
class LogCapture
{
public:
  LogCapture()
  {
    previous_ = graspbox::log::setSink(
      [this](graspbox::log::Level l, const std::string& m)
      {
        std::lock_guard<std::mutex> lock(mutex_);
        if (l >= graspbox::log::Level::Warn)
          messages_.push_back(m);
      });
  }
  ~LogCapture()
  {
    graspbox::log::setSink(previous_);
  }
  std::vector<std::string> messages()
  {
    std::lock_guard<std::mutex> lock(mutex_);
    return messages_;
  }
  bool contains(const std::string& s)
  {
    for (const std::string& m : messages())
      if (m.find(s) != std::string::npos)
        return true;
    return false;
  }

private:
  std::mutex mutex_;
  std::vector<std::string> messages_;
  graspbox::log::Sink previous_;
};

template<typename A, typename B>
::testing::AssertionResult isApprox(
  const Eigen::MatrixBase<A>& a, const Eigen::MatrixBase<B>& b, double tol = 1e-9)
{
  if (a.rows() != b.rows() || a.cols() != b.cols())
    return ::testing::AssertionFailure()
      << "size " << a.rows() << "x" << a.cols() << " vs " << b.rows() << "x" << b.cols();
  const double err = (a - b).cwiseAbs().maxCoeff();
  if (err <= tol)
    return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "max |a-b| = " << err << " > " << tol << "\na =\n"
                                       << a << "\nb =\n"
                                       << b;
}

} // namespace graspbox::test
