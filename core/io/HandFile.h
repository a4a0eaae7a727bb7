#pragma once
// Hand description files (*.yaml with the key graspbox_hand: 1). Format: docs/hand-file.md.
#include "hand/HandDescription.h"
#include "model/RobotModel.h"

#include <string>

namespace graspbox
{

/// A hand file read and parsed but not yet checked against a robot: what a workspace needs to
/// know before its robot is loaded (which URDF, whether the hand floats), so that the file is
/// parsed once for all three uses (yaml-cpp takes about 4 ms for the built-in hand's 7.6 kB,
/// a third of a cold plan's loading).
struct HandFileDraft
{
  std::string file;
  std::string robotPath; ///< as handFileRobotPath gives it
  bool floating = false; ///< as handFileIsFloating gives it
  HandDescription hand;  ///< parsed, unresolved
};
/// Reads and parses a hand file; throws LoadError as loadHandFile does for a missing or malformed
/// file or a missing or mistyped key (the checks against the robot come with loadHandFile).
HandFileDraft readHandFile(const std::string& file);
/// loadHandFile of a draft: resolves it against `robot`, with the same checks and warnings.
HandDescription loadHandFile(const HandFileDraft& draft, const RobotModel& robot);

/// The robot URDF a hand file names (its `robot` key), resolved against the hand file's folder
/// (lexically normalised; an absolute path is returned as it is), so that a caller can load the
/// URDF before the hand file. Throws LoadError when the file cannot be read, is not YAML or has no
/// `robot` string.
std::string handFileRobotPath(const std::string& handFile);
/// True when the hand file has no `arm`: a free-floating hand, to be loaded against
/// floatingRobot(its URDF) (model/RobotComposition.h). Throws LoadError as loadHandFile.
bool handFileIsFloating(const std::string& handFile);

/// Reads a hand file and checks it against `robot` (resolveHandDescription): every joint and link
/// name, the arm chain, GRCs (edges > 0, d_r an axis unit vector), m_max > 0, unique style ids,
/// postures complete, consistent with the mimic joints and within the limits. Unknown keys are
/// warned about (util/Log.h), not rejected, so that newer files still load.
/// Throws LoadError ("FILE: FAULT", one line, e.g. "hand.yaml: style 229: unknown joint 'x'") for
/// a missing or malformed file, a missing or unsupported `graspbox_hand` version, a missing or
/// mistyped key, and every failed check.
HandDescription loadHandFile(const std::string& file, const RobotModel& robot);

/// Writes `hand` in the format loadHandFile reads, so that loading the result against the same
/// robot gives an equal description. When hand.sourceFile is set and hand.robotFile is relative,
/// the robot path is rewritten relative to the new file's folder so that it names the same URDF.
/// Atomic (util/AtomicFile.h): a failure, a kill or a full disk leaves either the old `file` or the
/// new one, complete; on a failure the temporary file is removed and an existing `file` is left
/// untouched. Throws Error ("FILE: cannot write: REASON (the old file is kept)") on failure.
void saveHandFile(const HandDescription& hand, const std::string& file);

} // namespace graspbox
