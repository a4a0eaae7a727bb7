#pragma once
// Replacing a file so that a crash, a kill or a full disk never leaves a mix of old and new text.
#include <string>

namespace graspbox
{

/// Replaces the content of `file` with exactly `text`, atomically: whatever happens during the call
/// (an error, the process killed, the disk full), `file` afterwards holds either its old content or
/// `text` in full, never a part of either, and it is never missing if it existed before.
///
/// How: the text goes to a new temporary file `FILE.tmp-XXXXXX` in the same folder (locked while it
/// is written), is flushed to disk (fsync), gets the old file's permission bits (a new file gets
/// rw-r--r--) and is renamed over `file`; then the folder is flushed so that the rename itself
/// survives a power loss. A short write is continued and an interrupted call (EINTR) retried.
/// On every failure the temporary file is removed. A process killed during the call cannot remove
/// its temporary file: the next call for the same `file` removes such leftovers (those no living
/// writer holds locked).
///
/// Throws Error with a one-line message naming the file and the system's reason, e.g.
/// "hand.yaml: cannot write: No space left on device (the old file is kept)"; the part in
/// parentheses appears when `file` existed before the call.
void writeFileAtomically(const std::string& file, const std::string& text);

} // namespace graspbox
