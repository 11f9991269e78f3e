#pragma once
/// Files inside an output folder, written and read without following symbolic links (issue 17).
///
/// The output folder itself may be a symbolic link (the user chose it); an entry *inside* it is
/// never followed: a file written afresh is created under an unpredictable temporary name with
/// O_CREAT | O_EXCL | O_NOFOLLOW and renamed onto its final name, which replaces whatever entry
/// had that name (a planted link is replaced, its target untouched); a file opened to continue it
/// (a journal on resume) or to read it is opened with O_NOFOLLOW, and a link there is refused
/// (ConfigError, exit 2). Every failure message names the file and the system's reason
/// (strerror(errno)).
#include <sys/types.h>

#include <functional>
#include <optional>
#include <string>

namespace tumbledock {

/// "<what> <path>: <strerror(error_number)>", the form of every file error.
std::string FileError(const std::string& what, const std::string& path, int error_number);

/// open(path, flags | O_NOFOLLOW | O_CLOEXEC, mode). A symbolic link at `path` throws ConfigError
/// (exit 2: the folder holds something tumbledock will not write through); any other failure
/// throws std::runtime_error naming the path and errno's text. Returns the descriptor.
int OpenNoFollow(const std::string& path, int flags, mode_t mode = 0644);

/// Writes all of `text` to `fd` (short writes and EINTR retried); a failure throws
/// std::runtime_error naming `path` and errno's text. One call is one append of a journal line.
void WriteAll(int fd, const std::string& text, const std::string& path);

/// A new file in the folder of `final_path`, named "<final name>.tmp.<12 random hex digits>" and
/// created with O_CREAT | O_EXCL | O_NOFOLLOW (mode 0644 less the umask), so neither a planted
/// link nor a file that someone guessed can be opened in its place. Until Commit() renames it onto
/// `final_path`, the destructor closes and removes it: no failure path leaves a temporary behind.
class TemporaryFile {
 public:
  explicit TemporaryFile(const std::string& final_path);
  ~TemporaryFile();
  TemporaryFile(const TemporaryFile&) = delete;
  TemporaryFile& operator=(const TemporaryFile&) = delete;

  /// Writes all of `text` at the current offset (retrying short writes), before or after Commit.
  void Write(const std::string& text);
  /// fsync, then rename onto the final path (atomic; replaces an entry of that name without
  /// following it). With keep_open the descriptor stays valid for appending afterwards.
  void Commit(bool keep_open = false);

  const std::string& path() const { return path_; }
  int fd() const { return fd_; }

 private:
  std::string final_path_;
  std::string path_;
  int fd_ = -1;
  bool committed_ = false;
};

/// The whole content of the regular file `path`, opened with O_NOFOLLOW; nullopt when nothing has
/// that name. A symbolic link or a non-regular file (a FIFO, a folder) throws ConfigError.
std::optional<std::string> ReadRegularFile(const std::string& path);

/// Reads the regular file `path` (opened as ReadRegularFile opens it) in 1 MiB blocks and calls
/// line(text, offset) for each line that ends in a newline (text without it; offset: its first
/// byte), until line returns false. Memory: one block and one line, whatever the file's size (a
/// campaign journal of 10⁵ cases is ≈ 150 MB). A last line without its newline is not passed;
/// it is put in `unterminated` when given (empty when there is none; untouched when line stopped
/// the reading).
/// Returns the file's size when opened, or nullopt when nothing has that name.
std::optional<off_t> ForEachLineOfRegularFile(
    const std::string& path, const std::function<bool(const std::string& text, off_t offset)>& line,
    std::string* unterminated = nullptr);

/// Shortens the regular file `path` to `size` bytes through a descriptor opened with O_NOFOLLOW.
void TruncateRegularFile(const std::string& path, off_t size);

/// Removes the entry `path` (a link itself, never its target) if it exists.
void RemoveIfPresent(const std::string& path);

/// fsync of a folder, so the entries created, renamed or removed in it survive a power loss.
void SyncFolder(const std::string& folder);

/// What ReadFileInside gives as `why` when nothing has that name.
inline constexpr const char kMissing[] = "missing";

/// The bytes of the regular file `relative` inside the folder `root`, or nullopt with the reason
/// in `why` (kMissing when nothing has that name). `relative` must be a relative path with no "." or ".." component, and each component
/// is opened from the one before it with openat(O_NOFOLLOW), so neither an absolute path, "..",
/// nor a symbolic link anywhere below `root` can lead a read out of it.
std::optional<std::string> ReadFileInside(const std::string& root, const std::string& relative,
                                          std::string* why);

}  // namespace tumbledock
