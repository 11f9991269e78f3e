#include "analysis/case_journal.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <limits>
#include <stdexcept>
#include <utility>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/safe_file.h"

namespace tumbledock::analysis {
namespace {

/// Bytes gathered before each write() of the rewrite: few system calls, bounded memory.
constexpr std::size_t kRewriteBlock = 1 << 20;

/// Reads `length` bytes at `offset` of `fd` into `out` (appended).
void ReadAt(int fd, off_t offset, std::size_t length, const std::string& path, std::string* out) {
  const std::size_t start = out->size();
  out->resize(start + length);
  std::size_t got = 0;
  while (got < length) {
    const ssize_t n = ::pread(fd, out->data() + start + got, length - got,
                              offset + static_cast<off_t>(got));
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      throw std::runtime_error(FileError("cannot read back a record of", path, n < 0 ? errno : EIO));
    }
    got += static_cast<std::size_t>(n);
  }
}

}  // namespace

CaseJournal::CaseJournal(const std::string& path, long total_cases, bool resume,
                         const std::function<void(const CaseRecord&)>& check)
    : path_(path),
      offset_(static_cast<std::size_t>(total_cases), -1),
      length_(static_cast<std::size_t>(total_cases), 0) {
  if (!resume) WriteFileAtomically(path_, "");
  off_t good_end = 0;
  const std::optional<off_t> size =
      ForEachLineOfRegularFile(path_, [&](const std::string& line, off_t at) {
        const std::optional<CaseRecord> r = ParseRecord(line);
        if (!r) return false;  // a torn or foreign line: drop it and everything after it
        good_end = at + static_cast<off_t>(line.size()) + 1;
        if (r->index < 0 || r->index >= total_cases) return true;
        if (check) check(*r);
        const std::size_t k = static_cast<std::size_t>(r->index);
        if (offset_[k] >= 0) return true;  // a duplicate line: keep the first
        offset_[k] = at;
        length_[k] = static_cast<std::uint32_t>(line.size());
        ++count_;
        return true;
      });
  if (size && good_end < *size) TruncateRegularFile(path_, good_end);
  // O_RDWR: the rewrite reads the lines back through the same descriptor.
  fd_ = OpenNoFollow(path_, O_RDWR | O_APPEND | O_CREAT);
  size_ = good_end;
  synced_at_ = std::chrono::steady_clock::now();
}

CaseJournal::~CaseJournal() {
  if (fd_ >= 0) ::close(fd_);
}

void CaseJournal::Append(long index, const std::string& line) {
  const std::size_t k = static_cast<std::size_t>(index);
  if (index < 0 || k >= offset_.size() || offset_[k] >= 0) {
    throw InternalError("a second journal line, or one of no case, for case " +
                        std::to_string(index));
  }
  if (line.size() >= std::numeric_limits<std::uint32_t>::max()) {
    throw InternalError("a campaign record of " + std::to_string(line.size()) + " bytes");
  }
  WriteAll(fd_, line + "\n", path_);
  unsynced_ = true;
  if (std::chrono::steady_clock::now() - synced_at_ >= kSyncInterval) Sync();
  offset_[k] = size_;
  length_[k] = static_cast<std::uint32_t>(line.size());
  size_ += static_cast<off_t>(line.size()) + 1;
  ++count_;
}

void CaseJournal::Sync() {
  if (unsynced_ && ::fdatasync(fd_) != 0) {
    throw std::runtime_error(FileError("cannot sync", path_, errno));
  }
  unsynced_ = false;
  synced_at_ = std::chrono::steady_clock::now();
}

void CaseJournal::RewriteInIndexOrder() {
  if (count_ != static_cast<long>(offset_.size())) {
    throw InternalError("the journal rewritten before every case has a record");
  }
  TemporaryFile out(path_);  // removed again if anything below throws
  std::vector<off_t> rewritten(offset_.size());
  off_t at = 0;
  std::string block;
  block.reserve(kRewriteBlock + (1 << 16));
  for (std::size_t k = 0; k < offset_.size(); ++k) {
    ReadAt(fd_, offset_[k], length_[k], path_, &block);
    block += '\n';
    rewritten[k] = at;
    at += static_cast<off_t>(length_[k]) + 1;
    if (block.size() >= kRewriteBlock) {
      out.Write(block);
      block.clear();
    }
  }
  out.Write(block);
  out.Commit();
  // From here on the journal is the new file: its offsets, and appends (none are expected) to it.
  ::close(fd_);
  fd_ = -1;
  fd_ = OpenNoFollow(path_, O_RDWR | O_APPEND);
  offset_ = std::move(rewritten);
  size_ = at;
}

void ForEachJournalRecord(const std::string& path, const RecordVisitor& visit) {
  const std::optional<off_t> size =
      ForEachLineOfRegularFile(path, [&](const std::string& line, off_t at) {
        const std::optional<CaseRecord> r = ParseRecord(line);
        if (!r) {
          throw std::runtime_error(path + ": the line at byte " + std::to_string(at) +
                                   " is not a campaign record");
        }
        visit(*r);
        return true;
      });
  if (!size) throw std::runtime_error(FileError("cannot read", path, ENOENT));
}

}  // namespace tumbledock::analysis
