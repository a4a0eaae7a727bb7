#pragma once
// Helpers shared by the unit tests: where the project's resources and ../shared models are, and an
// Eigen comparison that prints both sides on failure.
#include <cstdlib>
#include <filesystem>
#include <string>

#include <Eigen/Core>
#include <gtest/gtest.h>

namespace graspbox::test {

inline std::string sourceDir() { return GRASPBOX_SOURCE_DIR; }
inline std::string resources() { return sourceDir() + "/resources"; }

/// The shared models folder, or "" when this machine has none (tests then GTEST_SKIP()).
inline std::string sharedDir() {
  if (const char* env = std::getenv("GRASPBOX_SHARED_DIR"); env && *env) return env;
  std::error_code ec;
  if (std::filesystem::is_directory(GRASPBOX_SHARED_DIR "/models", ec)) return GRASPBOX_SHARED_DIR;
  return "";
}

#define GRASPBOX_REQUIRE_SHARED(var)                                        \
  const std::string var = ::graspbox::test::sharedDir();                    \
  if (var.empty()) GTEST_SKIP() << "no ../shared on this machine"

template <typename A, typename B>
::testing::AssertionResult isApprox(const Eigen::MatrixBase<A>& a, const Eigen::MatrixBase<B>& b,
                                    double tol = 1e-9) {
  if (a.rows() != b.rows() || a.cols() != b.cols())
    return ::testing::AssertionFailure() << "size " << a.rows() << "x" << a.cols() << " vs " << b.rows()
                                         << "x" << b.cols();
  const double err = (a - b).cwiseAbs().maxCoeff();
  if (err <= tol) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "max |a-b| = " << err << " > " << tol << "\na =\n"
                                       << a << "\nb =\n"
                                       << b;
}

}  // namespace graspbox::test
