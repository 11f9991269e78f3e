#include "app/output_folder.h"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string_view>
#include <vector>

#include "analysis/campaign.h"
#include "core/error.h"
#include "core/safe_file.h"
#include "report/html_report.h"

namespace tumbledock::app {
namespace {

namespace fs = std::filesystem;

constexpr const char kReportFile[] = "report.json";

std::string In(const std::string& dir, const std::string& name) {
  return (fs::path(dir) / name).string();
}

bool IsRegularEntry(const std::string& path) {
  std::error_code ignored;
  return fs::is_regular_file(fs::symlink_status(path, ignored));
}

/// A report.json that tumbledock wrote: its provenance says so (report/provenance.cpp).
bool HoldsTumbledockReport(const std::string& dir) {
  try {
    const std::optional<std::string> text = ReadRegularFile(In(dir, kReportFile));
    if (!text) return false;
    const nlohmann::json report = nlohmann::json::parse(*text, nullptr, /*allow_exceptions=*/false);
    return report.is_object() && report.contains("provenance") && report["provenance"].is_object() &&
           report["provenance"].value("tool", "") == "tumbledock";
  } catch (const std::exception&) {
    return false;  // a link, a FIFO, an unreadable file: not evidence of a tumbledock folder
  }
}

/// DIR exists as a folder afterwards (created when absent); an existing non-folder is refused.
void EnsureFolder(const std::string& dir) {
  std::error_code error;
  const fs::file_status status = fs::status(dir, error);  // follows a link the user chose
  if (fs::exists(status) && !fs::is_directory(status)) {
    throw ConfigError(dir, "",
                      "the output folder names an existing file, not a folder; choose a new or "
                      "empty folder, or a previous tumbledock output folder, with --out");
  }
  fs::create_directories(dir, error);
  if (error) {
    throw ConfigError(dir, "", "cannot create the output folder: " + error.message());
  }
}

/// The pid a lock file names ("pid N" line), or "" when it names none.
std::string LockHolder(int fd) {
  char buffer[256] = {};
  const ssize_t n = ::pread(fd, buffer, sizeof buffer - 1, 0);
  if (n <= 0) return "";
  const std::string text(buffer, static_cast<std::size_t>(n));
  const std::size_t at = text.find("pid ");
  if (at == std::string::npos) return "";
  return text.substr(at + 4, text.find('\n', at) - at - 4);
}

/// Opens and locks DIR/.tumbledock; returns the descriptor that holds the lock.
int LockFolder(const std::string& dir) {
  const std::string path = In(dir, kMarkerFile);
  int fd = -1;
  try {
    fd = OpenNoFollow(path, O_RDWR | O_CREAT);
  } catch (const ConfigError&) {
    throw;
  } catch (const std::exception& e) {
    throw ConfigError(dir, "", std::string("the output folder cannot be written: ") + e.what());
  }
  if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
    const int error = errno;
    const std::string holder = LockHolder(fd);
    ::close(fd);
    if (error == EWOULDBLOCK) {
      throw ConfigError(dir, "",
                        "the output folder is in use by another tumbledock run (" +
                            (holder.empty() ? std::string("a process") : "pid " + holder) +
                            " holds the lock on " + path +
                            "); wait for it to finish, or choose another --out");
    }
    throw std::runtime_error(FileError("cannot lock", path, error));
  }
  // The holder's pid, for the message a second run gives. Under the lock: no one else writes it.
  const std::string text = "tumbledock output folder; a run holds flock on this file while it "
                           "writes the folder\npid " + std::to_string(::getpid()) + "\n";
  if (::ftruncate(fd, 0) != 0 ||
      ::pwrite(fd, text.data(), text.size(), 0) != static_cast<ssize_t>(text.size())) {
    const int error = errno;
    ::close(fd);
    throw ConfigError(dir, "", "the output folder cannot be written: " +
                                   FileError("cannot write", path, error));
  }
  return fd;
}

/// Creating a file is what every writer needs; the marker may exist from an earlier run and open
/// although the folder has since become read-only.
void CheckAcceptsNewFiles(const std::string& dir) {
  try {
    const TemporaryFile probe(In(dir, kMarkerFile));
  } catch (const std::exception& e) {
    throw ConfigError(dir, "", std::string("the output folder cannot be written: ") + e.what());
  }
}

/// The previous run's report goes before this run writes its journal: report.json first (the
/// source `report DIR` rebuilds from), then report.html, then the folder is synced so the removals
/// are on disk before anything new is.
void RemovePreviousReport(const std::string& dir) {
  RemoveIfPresent(In(dir, kReportFile));
  RemoveIfPresent(In(dir, report::kHtmlReportFile));
  SyncFolder(dir);
}

/// NAME.tmp.<12 hex digits>: a temporary file of core/safe_file.h that was never renamed.
bool IsTemporaryFileName(const std::string& name) {
  constexpr std::size_t kDigits = 12;
  const std::size_t at = name.rfind(".tmp.");
  if (at == std::string::npos || at == 0 || name.size() != at + 5 + kDigits) return false;
  return name.find_first_not_of("0123456789abcdef", at + 5) == std::string::npos;
}

/// .gnuplot-XXXXXX: a staging folder of report/gnuplot.cpp (mkdtemp's six letters or digits).
bool IsStagingFolderName(const std::string& name) {
  constexpr std::string_view kPrefix = ".gnuplot-";
  if (name.size() != kPrefix.size() + 6 || name.compare(0, kPrefix.size(), kPrefix) != 0) return false;
  return std::all_of(name.begin() + kPrefix.size(), name.end(),
                     [](unsigned char c) { return std::isalnum(c) != 0; });
}

/// What only a run killed by SIGKILL (or a power cut) leaves: gnuplot's staging folders and
/// temporary files never renamed, in DIR and in its subfolders (a feasibility study's parts),
/// neither a link nor reached through one. Under the folder's lock no live run owns them.
void RemoveLeftovers(const std::string& dir, int depth) {
  std::error_code error;
  std::vector<fs::path> leftovers, subfolders;
  for (fs::directory_iterator it(dir, error), end; !error && it != end; it.increment(error)) {
    const std::string name = it->path().filename().string();
    const fs::file_status status = it->symlink_status(error);
    if (error) break;
    if (fs::is_directory(status)) {
      if (IsStagingFolderName(name)) {
        leftovers.push_back(it->path());
      } else if (depth > 0) {
        subfolders.push_back(it->path());
      }
    } else if (fs::is_regular_file(status) && IsTemporaryFileName(name)) {
      leftovers.push_back(it->path());
    }
  }
  for (const fs::path& p : leftovers) {
    fs::remove_all(p, error);  // never follows a link inside a staging folder
    if (error) {
      throw ConfigError(dir, "", "cannot remove what an interrupted run left: " +
                                     FileError("cannot remove", p.string(), error.value()));
    }
  }
  for (const fs::path& p : subfolders) RemoveLeftovers(p.string(), depth - 1);
}

}  // namespace

bool IsTumbledockOutput(const std::string& dir) {
  return IsRegularEntry(In(dir, kMarkerFile)) || HoldsTumbledockReport(dir) ||
         IsRegularEntry(In(dir, analysis::kStudyCopyFile));
}

OutputFolder::OutputFolder(const std::string& dir, bool resume, bool force) {
  EnsureFolder(dir);
  std::error_code error;
  const bool empty = fs::is_empty(dir, error);
  if (error) throw ConfigError(dir, "", "cannot read the output folder: " + error.message());
  const bool ours = empty || IsTumbledockOutput(dir);
  if (!ours && !force) {
    throw ConfigError(dir, "",
                      "the output folder is not empty and is not a tumbledock output folder (no " +
                          std::string(kMarkerFile) + " marker, no report.json written by "
                          "tumbledock), so tumbledock will not write its files among these; "
                          "choose a new or empty folder, or pass --force to write into it anyway "
                          "(nothing in it is deleted; files with tumbledock's names are replaced)");
  }
  lock_fd_ = LockFolder(dir);
  try {
    CheckAcceptsNewFiles(dir);
    // Under --force a foreign folder's files are someone else's: never deleted.
    if (ours) RemoveLeftovers(dir, 1);
    if (!resume && ours) RemovePreviousReport(dir);
  } catch (...) {
    ::close(lock_fd_);
    throw;
  }
}

OutputFolder::~OutputFolder() {
  if (lock_fd_ >= 0) ::close(lock_fd_);  // closing the last descriptor releases the flock
}

}  // namespace tumbledock::app
