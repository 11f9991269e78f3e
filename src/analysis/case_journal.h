#pragma once
/// The journal of a campaign, DIR/cases.jsonl: one record (analysis/campaign.h) a line, the only
/// place a finished case is kept. Memory is flat in the number of cases: the journal remembers
/// where each case's line starts and how long it is (12 bytes a case), never the line itself, and
/// every read of it is streamed (core/safe_file.h: one 1 MiB block and one line at a time).
///
/// Crash safety: each record is appended with a single write(), so a kill (even -9) leaves every
/// finished case in the file (the kernel holds it) and at most one torn last line. The file is
/// fdatasync()'d at most every kSyncInterval and once more before the campaign returns, so a power
/// loss can take the cases of the last interval (resume runs them again). A sync per record cost
/// 0.4 ms on the quiet machine and ≈ 2 ms more when another job used its disk, under the engine's
/// serialised observer: the campaign ran at the disk's pace (docs/performance.md). Resume keeps
/// the complete records up to the first line that does not parse and truncates the rest.
/// Files are opened without following a symbolic link (core/safe_file.h): resume continues the
/// journal in place, so a link there would have its target truncated and appended to.
#include <sys/types.h>

#include <chrono>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "analysis/campaign.h"

namespace tumbledock::analysis {

class CaseJournal {
 public:
  /// Opens `path` for a campaign of `total_cases` cases. Without resume the journal is started
  /// afresh (an empty file, written atomically). With resume its records are read back streamed:
  /// each complete record whose index is a case of the campaign is passed to `check` (which may
  /// throw to refuse the journal, before anything in it is changed), the first of each index is
  /// kept and a torn or foreign tail is truncated so that appends start on a new line.
  CaseJournal(const std::string& path, long total_cases, bool resume,
              const std::function<void(const CaseRecord&)>& check = {});
  ~CaseJournal();
  CaseJournal(const CaseJournal&) = delete;
  CaseJournal& operator=(const CaseJournal&) = delete;

  /// Whether case `index` has a record.
  bool Has(long index) const { return offset_[static_cast<std::size_t>(index)] >= 0; }
  /// Cases with a record.
  long Count() const { return count_; }
  /// Appends case `index`'s line (no newline) with one write(): it survives any kill; fdatasync
  /// when the last one is kSyncInterval old. A second line of a case already recorded is a bug
  /// (InternalError).
  void Append(long index, const std::string& line);
  /// fdatasync of everything appended: it survives a power loss too.
  void Sync();
  /// Rewrites the journal in index order, atomically (streamed: each line is read back at its
  /// offset), so that the file is the same bytes for any thread count or interruption history.
  /// Lines of no case (duplicates, indices out of range) are left out. Requires every case.
  void RewriteInIndexOrder();

 private:
  std::string path_;
  int fd_ = -1;
  off_t size_ = 0;                   ///< bytes in the file [B]
  std::vector<off_t> offset_;        ///< per case: its line's first byte, −1 when none
  std::vector<std::uint32_t> length_;  ///< per case: its line's length without the newline [B]
  long count_ = 0;
  bool unsynced_ = false;                            ///< bytes written since the last sync
  std::chrono::steady_clock::time_point synced_at_;  ///< of the last sync
};

/// The longest a finished case waits for its fdatasync while the campaign runs: at most one
/// sync's latency (0.4–4 ms measured) per 100 ms of the observer's time, ≤ 4 %.
inline constexpr std::chrono::milliseconds kSyncInterval{100};

/// Calls `visit` for each record of the journal `path` in file order (index order once the
/// campaign is complete), streamed: one record in memory at a time. A line that is not a record
/// throws std::runtime_error naming the file and the line's byte offset.
void ForEachJournalRecord(const std::string& path, const RecordVisitor& visit);

}  // namespace tumbledock::analysis
