// One libFuzzer harness per loader target: this file is compiled once per target, with
// GRASPBOX_FUZZ_TARGET naming it (tests/fuzz/CMakeLists.txt), into build-fuzz/bin/fuzz_<target>.
// The entries themselves are in FuzzTargets.h, shared with the regression unit test.
#include "FuzzTargets.h"

#include <cstddef>
#include <cstdint>
#include <string>

#ifndef GRASPBOX_FUZZ_TARGET
#error "GRASPBOX_FUZZ_TARGET must name the target, e.g. \"mesh_stl\""
#endif

namespace
{
const std::function<bool(const std::string&)>& entry()
{
  static const auto& e = graspbox::fuzz::targets().at(GRASPBOX_FUZZ_TARGET);
  return e;
}
} // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***)
{
  (void)graspbox::fuzz::workDir();
  if (std::string(GRASPBOX_FUZZ_TARGET) == "hand")
    (void)graspbox::fuzz::builtinRobot();
  (void)entry();
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  entry()(std::string(reinterpret_cast<const char*>(data), size));
  return 0;
}
