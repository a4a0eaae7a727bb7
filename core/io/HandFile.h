#pragma once
// Hand description files (*.yaml with the key graspbox_hand: 1). Format: docs/hand-file.md.
#include "hand/HandDescription.h"
#include "model/RobotModel.h"

#include <string>

namespace graspbox
{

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
