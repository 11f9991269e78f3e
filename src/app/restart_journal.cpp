#include "app/restart_journal.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <filesystem>
#include <optional>
#include <sstream>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <vector>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/safe_file.h"

namespace tumbledock::app {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

std::string Header(const std::string& study_text) {
  return json{{"restart_journal", 1}, {"study", json::parse(study_text)}}.dump();
}

}  // namespace

bool HasRestartJournal(const std::string& directory) {
  return fs::exists(fs::path(directory) / kRestartFile);
}

RestartJournal::RestartJournal(const std::string& directory, const std::string& study_text,
                               bool resume)
    : path_((fs::path(directory) / kRestartFile).string()),
      cache_([this](const std::string& line) { Append(line); }) {
  std::string text = Header(study_text) + "\n";
  if (resume) {
    // Read without following a link planted at the journal's name (core/safe_file.h).
    const std::optional<std::string> stored = ReadRegularFile(path_);
    if (!stored) {
      throw ConfigError(directory, "",
                        "nothing to resume: " + path_ + " does not exist (run without --resume "
                        "to start in this folder)");
    }
    std::istringstream in(*stored);
    std::string line;
    if (!std::getline(in, line) || json::parse(line, nullptr, false) != json::parse(text)) {
      throw ConfigError(path_, "",
                        "the study has changed since this run was started (its resolved form "
                        "differs from the one this journal was written for), so its answers "
                        "cannot be reused; run without --resume, or into a fresh --out folder");
    }
    // Every answer that reads back; a line that does not (the tail a kill tore) is dropped and
    // its point simulated again.
    while (std::getline(in, line)) {
      if (cache_.Load(line)) {
        text += line + "\n";
        ++loaded_;
      } else {
        ++dropped_;
      }
    }
  }
  WriteFileAtomically(path_, text);
  fd_ = OpenNoFollow(path_, O_WRONLY | O_APPEND);
}

RestartJournal::~RestartJournal() {
  if (fd_ >= 0) ::close(fd_);
}

void RestartJournal::Append(const std::string& line) {
  // One write() per answer: whole in the file, or (killed mid-write) a torn tail resume drops.
  WriteAll(fd_, line + "\n", path_);
}

}  // namespace tumbledock::app
