#include "core/safe_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <memory>
#include <random>
#include <stdexcept>
#include <utility>
#include <vector>

#include "core/error.h"

namespace tumbledock {
namespace {

namespace fs = std::filesystem;

/// Closes a descriptor on every path out of a scope.
class Descriptor {
 public:
  explicit Descriptor(int fd) : fd_(fd) {}
  ~Descriptor() {
    if (fd_ >= 0) ::close(fd_);
  }
  Descriptor(const Descriptor&) = delete;
  Descriptor& operator=(const Descriptor&) = delete;
  int get() const { return fd_; }
  /// Hands the descriptor on: it is no longer closed here.
  int release() {
    const int fd = fd_;
    fd_ = -1;
    return fd;
  }

 private:
  int fd_;
};

[[noreturn]] void ThrowSymlink(const std::string& path) {
  throw ConfigError(path, "",
                    "is a symbolic link: tumbledock does not write or read through a symbolic "
                    "link inside an output folder; remove it (or choose another --out)");
}

/// 12 hex digits from the system's random source: a temporary name nobody can guess ahead.
std::string RandomSuffix() {
  static thread_local std::random_device device;
  const unsigned long long bits =
      (static_cast<unsigned long long>(device()) << 32 | device()) & 0xffffffffffffULL;
  char text[16];
  std::snprintf(text, sizeof text, "%012llx", bits);
  return text;
}

/// One read(2) of up to `size` bytes, retried on EINTR; 0 at the end of the file.
std::size_t ReadSome(int fd, char* data, std::size_t size, const std::string& path) {
  for (;;) {
    const ssize_t n = ::read(fd, data, size);
    if (n >= 0) return static_cast<std::size_t>(n);
    if (errno != EINTR) throw std::runtime_error(FileError("cannot read", path, errno));
  }
}

std::string ReadAll(int fd, const std::string& path) {
  std::string text;
  std::vector<char> buffer(1 << 16);
  for (;;) {
    const std::size_t n = ReadSome(fd, buffer.data(), buffer.size(), path);
    if (n == 0) return text;
    text.append(buffer.data(), n);
  }
}

}  // namespace

void WriteAll(int fd, const std::string& text, const std::string& path) {
  std::size_t written = 0;
  while (written < text.size()) {
    const ssize_t n = ::write(fd, text.data() + written, text.size() - written);
    if (n < 0) {
      if (errno == EINTR) continue;
      throw std::runtime_error(FileError("cannot write", path, errno));
    }
    written += static_cast<std::size_t>(n);
  }
}

std::string FileError(const std::string& what, const std::string& path, int error_number) {
  return what + " " + path + ": " + std::strerror(error_number);
}

int OpenNoFollow(const std::string& path, int flags, mode_t mode) {
  const int fd = ::open(path.c_str(), flags | O_NOFOLLOW | O_CLOEXEC, mode);
  if (fd >= 0) return fd;
  const int error = errno;
  // ELOOP is what O_NOFOLLOW gives for a link (open(2)); with O_CREAT | O_EXCL it is EEXIST.
  struct stat st {};
  if (::lstat(path.c_str(), &st) == 0 && S_ISLNK(st.st_mode)) ThrowSymlink(path);
  throw std::runtime_error(FileError("cannot open", path, error));
}

TemporaryFile::TemporaryFile(const std::string& final_path) : final_path_(final_path) {
  // O_EXCL fails on any existing entry, a link included, so a name taken is only retried.
  constexpr int kAttempts = 16;
  for (int attempt = 0; attempt < kAttempts && fd_ < 0; ++attempt) {
    path_ = final_path + ".tmp." + RandomSuffix();
    fd_ = ::open(path_.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0644);
    if (fd_ < 0 && errno != EEXIST) {
      throw std::runtime_error(FileError("cannot create", path_, errno));
    }
  }
  if (fd_ < 0) throw std::runtime_error(FileError("cannot create", path_, EEXIST));
}

TemporaryFile::~TemporaryFile() {
  if (fd_ >= 0) ::close(fd_);
  if (!committed_) ::unlink(path_.c_str());
}

void TemporaryFile::Write(const std::string& text) {
  WriteAll(fd_, text, committed_ ? final_path_ : path_);
}

void TemporaryFile::Commit(bool keep_open) {
  if (::fsync(fd_) != 0) throw std::runtime_error(FileError("cannot write", path_, errno));
  if (!keep_open) {
    const int fd = fd_;
    fd_ = -1;
    if (::close(fd) != 0) throw std::runtime_error(FileError("cannot write", path_, errno));
  }
  if (std::rename(path_.c_str(), final_path_.c_str()) != 0) {
    throw std::runtime_error(FileError("cannot rename " + path_ + " to", final_path_, errno));
  }
  committed_ = true;
}

namespace {

/// A descriptor of the regular file `path` for reading and the file's size; fd −1 when nothing
/// has that name. The caller closes the descriptor.
std::pair<int, off_t> OpenRegularForReading(const std::string& path) {
  // O_NONBLOCK: opening a FIFO planted under the name must not wait for a writer.
  const int fd = ::open(path.c_str(), O_RDONLY | O_NOFOLLOW | O_CLOEXEC | O_NONBLOCK);
  if (fd < 0) {
    const int error = errno;
    if (error == ENOENT) return {-1, 0};
    struct stat st {};
    if (::lstat(path.c_str(), &st) == 0 && S_ISLNK(st.st_mode)) ThrowSymlink(path);
    throw std::runtime_error(FileError("cannot open", path, error));
  }
  Descriptor file(fd);
  struct stat st {};
  if (::fstat(fd, &st) != 0) throw std::runtime_error(FileError("cannot read", path, errno));
  if (!S_ISREG(st.st_mode)) {
    throw ConfigError(path, "", "is not a regular file (tumbledock reads only its own files here)");
  }
  return {file.release(), st.st_size};
}

}  // namespace

std::optional<std::string> ReadRegularFile(const std::string& path) {
  const int fd = OpenRegularForReading(path).first;
  if (fd < 0) return std::nullopt;
  const Descriptor file(fd);
  return ReadAll(fd, path);
}

std::optional<off_t> ForEachLineOfRegularFile(
    const std::string& path, const std::function<bool(const std::string&, off_t)>& line,
    std::string* unterminated) {
  const auto [fd, size] = OpenRegularForReading(path);
  if (fd < 0) return std::nullopt;
  const Descriptor file(fd);
  std::string block(1 << 20, '\0');
  std::string pending;     // the line read so far
  off_t pending_at = 0;    // its first byte
  off_t read_so_far = 0;
  for (;;) {
    const std::size_t got = ReadSome(fd, block.data(), block.size(), path);
    if (got == 0) {
      if (unterminated != nullptr) *unterminated = std::move(pending);
      return size;
    }
    std::size_t start = 0;
    for (std::size_t i = 0; i < got; ++i) {
      if (block[i] != '\n') continue;
      pending.append(block, start, i - start);
      if (!line(pending, pending_at)) return size;
      pending.clear();
      start = i + 1;
      pending_at = read_so_far + static_cast<off_t>(start);
    }
    pending.append(block, start, got - start);
    read_so_far += static_cast<off_t>(got);
  }
}

void TruncateRegularFile(const std::string& path, off_t size) {
  const Descriptor file(OpenNoFollow(path, O_WRONLY));
  if (::ftruncate(file.get(), size) != 0) {
    throw std::runtime_error(FileError("cannot truncate", path, errno));
  }
}

void RemoveIfPresent(const std::string& path) {
  if (::unlink(path.c_str()) != 0 && errno != ENOENT) {
    throw std::runtime_error(FileError("cannot remove", path, errno));
  }
}

void SyncFolder(const std::string& folder) {
  const Descriptor dir(::open(folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC));
  if (dir.get() < 0 || ::fsync(dir.get()) != 0) {
    throw std::runtime_error(FileError("cannot sync the folder", folder, errno));
  }
}

std::optional<std::string> ReadFileInside(const std::string& root, const std::string& relative,
                                          std::string* why) {
  const fs::path path(relative);
  if (relative.empty() || path.is_absolute()) {
    *why = "not a relative path inside the run folder";
    return std::nullopt;
  }
  std::vector<std::string> parts;
  for (const fs::path& part : path) {
    const std::string name = part.string();
    if (name.empty()) continue;  // a trailing or doubled separator
    if (name == "." || name == "..") {
      *why = "a path with \"" + name + "\" in it (only paths inside the run folder are read)";
      return std::nullopt;
    }
    parts.push_back(name);
  }
  if (parts.empty()) {
    *why = "not a file name";
    return std::nullopt;
  }
  // The root may be a link the user chose; below it nothing is followed.
  auto dir = std::make_unique<Descriptor>(::open(root.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC));
  if (dir->get() < 0) {
    *why = errno == ENOENT ? std::string(kMissing)
                           : std::string("the run folder cannot be opened: ") + std::strerror(errno);
    return std::nullopt;
  }
  for (std::size_t i = 0; i + 1 < parts.size(); ++i) {
    const int next = ::openat(dir->get(), parts[i].c_str(),
                              O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC);
    if (next < 0) {
      *why = errno == ENOENT ? std::string(kMissing)
             : errno == ELOOP || errno == ENOTDIR
                 ? "\"" + parts[i] + "\" is a symbolic link or not a folder"
                 : "\"" + parts[i] + "\": " + std::strerror(errno);
      return std::nullopt;
    }
    dir = std::make_unique<Descriptor>(next);
  }
  const Descriptor file(::openat(dir->get(), parts.back().c_str(),
                                 O_RDONLY | O_NOFOLLOW | O_NONBLOCK | O_CLOEXEC));
  if (file.get() < 0) {
    *why = errno == ENOENT ? std::string(kMissing)
           : errno == ELOOP ? std::string("a symbolic link")
                            : std::string(std::strerror(errno));
    return std::nullopt;
  }
  struct stat st {};
  if (::fstat(file.get(), &st) != 0 || !S_ISREG(st.st_mode)) {
    *why = "not a regular file";
    return std::nullopt;
  }
  try {
    return ReadAll(file.get(), relative);
  } catch (const std::runtime_error& e) {
    *why = e.what();
    return std::nullopt;
  }
}

}  // namespace tumbledock
