#pragma once
// Resolution of the resource references a URDF makes: package://NAME/rest, file:// URIs, absolute
// and relative paths.
#include <string>
#include <vector>

namespace graspbox
{

/// The folders searched for package://NAME, in order: `extra` (e.g. the --package-path options),
/// then, when useEnvironment is true, the entries of $ROS_PACKAGE_PATH (colon separated; empty
/// entries skipped). Duplicates are kept once, at their first position.
std::vector<std::string> packageSearchPath(
  const std::vector<std::string>& extra, bool useEnvironment = true);

/// Turns a reference from a URDF into a file path (lexically normalised, absolute when baseDir is).
///  - package://NAME/rest: <dir>/NAME/rest for the first dir of searchPath holding a folder NAME;
///    a dir that is itself the package (its last component is NAME) also matches, ROS style.
///  - file:///abs/path (percent escapes decoded); file://rel/path is taken relative to baseDir.
///  - an absolute path stays; a relative one is taken relative to baseDir.
/// Does not check that the file exists. Throws InvalidArgument (one line, naming the package and
/// the folders searched) when no folder of searchPath provides the package, or the URI is empty.
std::string resolveResourcePath(
  const std::string& uri, const std::string& baseDir, const std::vector<std::string>& searchPath);

} // namespace graspbox
