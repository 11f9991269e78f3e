#pragma once
#include <string>

namespace tumbledock {

/// Writes `text` to `path` atomically: a temporary file in the same folder under an unpredictable
/// name (core/safe_file.h: O_CREAT | O_EXCL | O_NOFOLLOW), fsync, rename. A reader sees the old
/// file or the new one, never a torn one; an entry already named `path` (a planted symbolic link
/// too) is replaced, never written through; on any failure the temporary file is removed. Throws
/// std::runtime_error naming the file and the system's reason.
void WriteFileAtomically(const std::string& path, const std::string& text);

}  // namespace tumbledock
