// Crash-safe file output: a file is written whole under a temporary name in
// its own folder, flushed to the disk and renamed over its final name, so that
// a process killed at any instant (or a full disk) leaves either the old or
// the new complete file, never a part of one.
#pragma once

#include <string>

namespace dem
{

/// Write content to path through path + ".tmp": written, fsync'ed, closed,
/// renamed over path, and the folder fsync'ed. Throws IoError naming the
/// file (cannot open, write failed, disk full, cannot rename); the temporary
/// file is removed on failure and path is left as it was.
void writeFileAtomically(const std::string& path, const std::string& content);

/// The name writeFileAtomically writes to before the rename.
std::string temporaryName(const std::string& path);

} // namespace dem
