#pragma once
/// The folder a run writes (`run --out DIR`, `rerun --out DIR`), checked and claimed before any
/// simulation starts (issue 17), so a run either fails at once with exit 2 or owns the folder:
///
/// - DIR must be a folder or not exist (it is created); an existing file there is refused.
/// - A non-empty DIR must be a tumbledock output folder (below) unless `force`: tumbledock never
///   writes its files among someone else's by accident. Even with `force` it deletes nothing of
///   theirs; files with tumbledock's names are replaced when written.
/// - DIR/.tumbledock is created (the marker) and locked with flock(LOCK_EX) for the whole run: a
///   second run into the same folder is refused while the first holds it (the lock goes with the
///   process, also on kill -9). The file is left in place (removing a lock file races with a
///   run that is opening it); it holds the pid of the last run that locked it, for the message.
/// - DIR must accept new files (a temporary file is created and removed), so a read-only folder
///   is refused before a search spends its budget.
/// - What a run killed by SIGKILL leaves in a tumbledock folder or its subfolders — gnuplot's
///   staging folders (.gnuplot-XXXXXX) and temporary files never renamed (NAME.tmp.<12 hex>) — is
///   removed, under the lock, before anything is written (also on `--resume`).
/// - A fresh run (not `--resume`) of a tumbledock folder first removes the previous run's
///   report.json, then report.html, and syncs the folder: a run killed later cannot leave an old
///   report beside its new journal (nor can `report DIR` rebuild the page from it).
///
/// What marks a tumbledock output folder: the file DIR/.tumbledock, which every run creates
/// before it writes anything else; for folders written before the marker existed, a
/// DIR/report.json whose provenance.tool is "tumbledock", or a DIR/campaign_study.json (a campaign
/// that never finished). An empty folder is free to use.
///
/// Under MPI only rank 0 writes DIR and so only rank 0 claims it (app/run_command.cpp).
#include <string>

namespace tumbledock::app {

/// The marker and lock file of an output folder.
inline constexpr const char kMarkerFile[] = ".tumbledock";

/// Whether `dir` (an existing folder) is a tumbledock output folder (see above).
bool IsTumbledockOutput(const std::string& dir);

class OutputFolder {
 public:
  /// Checks and claims `dir` as above. Throws ConfigError (exit 2) naming the folder: an existing
  /// non-folder, a foreign non-empty folder without `force`, a folder that cannot be written,
  /// one another run holds locked, a symbolic link planted at DIR/.tumbledock.
  OutputFolder(const std::string& dir, bool resume, bool force);
  /// Releases the lock.
  ~OutputFolder();
  OutputFolder(const OutputFolder&) = delete;
  OutputFolder& operator=(const OutputFolder&) = delete;

 private:
  int lock_fd_ = -1;
};

}  // namespace tumbledock::app
