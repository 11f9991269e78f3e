#pragma once
#include <string>

namespace tumbledock {

/// Writes `text` to `path` atomically: a temporary file in the same folder, fsync, rename.
/// A reader sees the old file or the new one, never a torn one. Throws std::runtime_error.
void WriteFileAtomically(const std::string& path, const std::string& text);

}  // namespace tumbledock
