#pragma once
// Where Graspbox finds its resources (built-in hand/arm, styles, sample objects, scenarios).
#include <string>

namespace graspbox
{

/// The resource folder: $GRASPBOX_DATA_DIR when set, else <dir of the executable>/../share/graspbox
/// (the build tree and the install tree both have that layout). Throws Error when neither exists.
std::string resourceDir();
/// resourceDir() + "/" + relative.
std::string resourcePath(const std::string& relative);
/// The running executable's absolute path (from /proc/self/exe).
std::string executablePath();

} // namespace graspbox
