#pragma once
// An output file that appears whole or not at all. The text goes to a temporary file in the
// same folder, which commit() flushes to disk and renames over `path` (rename is atomic within
// a file system), so an error or an interrupted run never leaves a truncated output and an
// existing file is kept until the new one is complete.
//
// Nothing is left behind even when the process is killed outright (SIGKILL, power loss):
// - Where the file system supports it (Linux O_TMPFILE: ext4, xfs, btrfs, tmpfs), the
//   temporary file has no name until commit() links it in, just before the rename; a killed
//   run's file simply vanishes.
// - Elsewhere it is a hidden `.<name>.partial-XXXXXX` beside the output. Every temporary file
//   is locked (flock) while its writer lives, and making an AtomicFile for `path` removes the
//   unlocked ones, which only a killed writer leaves: the next run cleans up after the last.
#include <cstdio>
#include <string>

namespace sinew {

class AtomicFile {
 public:
  enum class Scheme {
    automatic,  // unnamed where supported, else named
    named,      // always a named hidden file (what file systems without O_TMPFILE get)
  };
  // Throws InputError if `path` is a folder, or its folder does not exist or is not writable.
  explicit AtomicFile(const std::string& path, Scheme scheme = Scheme::automatic);
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  void write(const std::string& text);
  void commit();
  // The temporary file's name while writing; empty while it has none (O_TMPFILE).
  const std::string& temporary_path() const { return temporary_; }

 private:
  std::string path_, folder_, prefix_, temporary_;  // prefix_: folder_ + ".<name>.partial-"
  std::FILE* file_ = nullptr;
  bool committed_ = false;
};

// Removes the temporary files that killed writers left beside `path` (unlocked
// `.<name>.partial-*`); returns how many. AtomicFile calls it; exposed for tests.
int remove_stale_partials(const std::string& path);

}  // namespace sinew
