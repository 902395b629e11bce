#include "sinew/io/atomic_file.hpp"

#include <dirent.h>
#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <random>

#include "sinew/error.hpp"
#include "sinew/io/text_file.hpp"

namespace sinew {

namespace {
std::string system_error() { return std::strerror(errno); }

struct PathParts {
  std::string folder;  // "" or ending in '/'
  std::string base;
};
PathParts split(const std::string& path) {
  const auto slash = path.find_last_of('/');
  if (slash == std::string::npos) return {"", path};
  return {path.substr(0, slash + 1), path.substr(slash + 1)};
}

// Hidden and named after the target, so a left-over is easy to recognise.
std::string partial_prefix(const PathParts& p) { return p.folder + "." + p.base + ".partial-"; }

bool same_file(const struct stat& a, const struct stat& b) { return a.st_dev == b.st_dev && a.st_ino == b.st_ino; }

// True when `name` still names the file open as `fd` (no one removed or replaced it).
bool names_open_file(const std::string& name, int fd) {
  struct stat by_name {}, by_fd {};
  return ::lstat(name.c_str(), &by_name) == 0 && ::fstat(fd, &by_fd) == 0 && same_file(by_name, by_fd);
}

std::string random_suffix() {
  static thread_local std::mt19937_64 generator{std::random_device{}()};
  static constexpr char kAlphabet[] = "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789";
  std::string s(6, 'x');
  for (char& c : s) c = kAlphabet[generator() % (sizeof kAlphabet - 1)];
  return s;
}

// A named temporary file `prefix`XXXXXX, locked; retried when a concurrent clean-up removed it
// between its creation and the lock.
int create_named(const std::string& prefix, std::string& name) {
  for (int attempt = 0; attempt < 100; ++attempt) {
    name = prefix + "XXXXXX";
    const int fd = ::mkstemp(name.data());
    if (fd < 0) return -1;
    if (::flock(fd, LOCK_EX) == 0 && names_open_file(name, fd)) {
      // mkstemp makes the file private (0600); give it the permissions a plain new file gets.
      const mode_t mask = ::umask(0);
      ::umask(mask);
      ::fchmod(fd, 0666 & ~mask);
      return fd;
    }
    ::close(fd);
  }
  errno = EEXIST;
  return -1;
}

// Gives the unnamed (O_TMPFILE) file open as `fd` the name `prefix`XXXXXX.
bool link_unnamed(int fd, const std::string& prefix, std::string& name) {
  const std::string proc = "/proc/self/fd/" + std::to_string(fd);
  for (int attempt = 0; attempt < 100; ++attempt) {
    name = prefix + random_suffix();
    if (::linkat(AT_FDCWD, proc.c_str(), AT_FDCWD, name.c_str(), AT_SYMLINK_FOLLOW) == 0) return true;
    if (errno == EEXIST) continue;
    // Without /proc: AT_EMPTY_PATH (needs CAP_DAC_READ_SEARCH before Linux 6.10).
    if (::linkat(fd, "", AT_FDCWD, name.c_str(), AT_EMPTY_PATH) == 0) return true;
    if (errno != EEXIST) return false;
  }
  return false;
}
}  // namespace

int remove_stale_partials(const std::string& path) {
  const PathParts parts = split(path);
  const std::string hidden = "." + parts.base + ".partial-";
  DIR* dir = ::opendir(parts.folder.empty() ? "." : parts.folder.c_str());
  if (!dir) return 0;
  int removed = 0;
  while (const dirent* entry = ::readdir(dir)) {
    const std::string name = entry->d_name;
    if (name.rfind(hidden, 0) != 0) continue;
    const std::string full = parts.folder + name;
    const int fd = ::open(full.c_str(), O_RDONLY | O_NOFOLLOW | O_NONBLOCK | O_CLOEXEC);
    if (fd < 0) continue;
    struct stat info {};
    // A writer holds its lock until it has renamed the file away or died: unlocked = left over.
    if (::fstat(fd, &info) == 0 && S_ISREG(info.st_mode) && ::flock(fd, LOCK_EX | LOCK_NB) == 0 &&
        names_open_file(full, fd) && ::unlink(full.c_str()) == 0)
      ++removed;
    ::close(fd);
  }
  ::closedir(dir);
  return removed;
}

AtomicFile::AtomicFile(const std::string& path, Scheme scheme) : path_(path) {
  check_output_file(path, "");  // a folder, or a folder that is missing, named as such
  const PathParts parts = split(path);
  folder_ = parts.folder;
  prefix_ = partial_prefix(parts);
  remove_stale_partials(path);
  int fd = -1;
  if (scheme == Scheme::automatic) {
    fd = ::open(folder_.empty() ? "." : folder_.c_str(), O_TMPFILE | O_WRONLY | O_CLOEXEC, 0666);  // umask applies
    if (fd >= 0 && ::flock(fd, LOCK_EX) != 0) {
      ::close(fd);
      fd = -1;
    }
    // Kernels or file systems without O_TMPFILE say EISDIR, EOPNOTSUPP or EINVAL: use a name.
    if (fd < 0 && errno != EISDIR && errno != EOPNOTSUPP && errno != EINVAL)
      throw InputError(path, 0, "", "cannot create a file in its folder: " + system_error());
  }
  if (fd < 0) {
    fd = create_named(prefix_, temporary_);
    if (fd < 0) throw InputError(path, 0, "", "cannot create a file in its folder: " + system_error());
  }
  file_ = ::fdopen(fd, "wb");
  if (!file_) {
    const std::string error = system_error();
    ::close(fd);
    if (!temporary_.empty()) ::unlink(temporary_.c_str());
    throw InputError(path, 0, "", "cannot open a temporary file: " + error);
  }
}

AtomicFile::~AtomicFile() {
  if (!committed_ && !temporary_.empty()) ::unlink(temporary_.c_str());  // before the lock goes
  if (file_) std::fclose(file_);
}

void AtomicFile::write(const std::string& text) {
  if (std::fwrite(text.data(), 1, text.size(), file_) != text.size())
    throw InputError(path_, 0, "", "write failed: " + system_error());
}

void AtomicFile::commit() {
  // Flush to disk before the rename so the new name never points at incomplete data.
  if (std::fflush(file_) != 0 || ::fsync(fileno(file_)) != 0)
    throw InputError(path_, 0, "", "write failed: " + system_error());
  if (temporary_.empty() && !link_unnamed(fileno(file_), prefix_, temporary_)) {
    temporary_.clear();
    throw InputError(path_, 0, "", "cannot name the finished output in its folder: " + system_error());
  }
  // Renamed while still open and locked, so a clean-up never takes it for a left-over.
  if (std::rename(temporary_.c_str(), path_.c_str()) != 0)
    throw InputError(path_, 0, "", "cannot move the finished output into place: " + system_error());
  committed_ = true;
  const int closed = std::fclose(file_);
  file_ = nullptr;
  if (closed != 0) throw InputError(path_, 0, "", "write failed: " + system_error());
}

}  // namespace sinew
