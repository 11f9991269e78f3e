#include "core/atomic_file.h"

#include "core/safe_file.h"

namespace tumbledock {

void WriteFileAtomically(const std::string& path, const std::string& text) {
  TemporaryFile file(path);  // removed again if anything below throws
  file.Write(text);
  file.Commit();
}

}  // namespace tumbledock
