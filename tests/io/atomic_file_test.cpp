// AtomicFile: an output appears whole or not at all, and no temporary file outlives its
// writer, even one killed with SIGKILL (both schemes: unnamed O_TMPFILE and named files).
#include <gtest/gtest.h>

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "sinew/error.hpp"
#include "sinew/io/atomic_file.hpp"

namespace sinew {
namespace {

namespace fs = std::filesystem;

class AtomicFileTest : public ::testing::TestWithParam<AtomicFile::Scheme> {
 protected:
  void SetUp() override {
    dir = fs::temp_directory_path() / ("sinew_atomic_" + std::to_string(::getpid()) + "_" +
                                       std::to_string(static_cast<int>(GetParam())));
    fs::remove_all(dir);
    fs::create_directories(dir);
    path = (dir / "out.sto").string();
    std::ofstream(path) << "old";
  }
  void TearDown() override { fs::remove_all(dir); }
  std::string contents() const {
    std::ifstream in(path);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
  }
  size_t entries() const { return static_cast<size_t>(std::distance(fs::directory_iterator(dir), fs::directory_iterator{})); }
  fs::path dir;
  std::string path;
};

TEST_P(AtomicFileTest, AppearsOnlyWhenCommitted) {
  {
    AtomicFile f(path, GetParam());
    f.write("new, but never finished");
    if (GetParam() == AtomicFile::Scheme::named) {
      EXPECT_TRUE(fs::exists(f.temporary_path()));
      EXPECT_EQ(fs::path(f.temporary_path()).parent_path(), dir);
    }
  }  // destroyed uncommitted, as when an error unwinds a run
  EXPECT_EQ(contents(), "old");
  EXPECT_EQ(entries(), 1u) << "temporary file left behind";
  {
    AtomicFile f(path, GetParam());
    f.write("new");
    f.commit();
  }
  EXPECT_EQ(contents(), "new");
  EXPECT_EQ(entries(), 1u);
  EXPECT_EQ(fs::status(path).permissions() & fs::perms::owner_read, fs::perms::owner_read);
  EXPECT_THROW(AtomicFile((dir / "no/such/folder/out.sto").string(), GetParam()), InputError);
  try {
    AtomicFile folder(dir.string(), GetParam());
    FAIL() << "a folder was taken for an output file";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("is a folder"), std::string::npos) << e.what();
  }
}

// A child process writes through an AtomicFile and reports through a pipe when it has; the
// parent kills it with SIGKILL, so nothing of the child's runs after the write.
pid_t start_killable_writer(const std::string& path, AtomicFile::Scheme scheme) {
  int ready[2];
  if (::pipe(ready) != 0) return -1;
  const pid_t child = ::fork();
  if (child == 0) {
    ::close(ready[0]);
    AtomicFile f(path, scheme);
    f.write("half of a result");
    const char done = 1;
    if (::write(ready[1], &done, 1) != 1) ::_exit(1);
    ::pause();
    ::_exit(0);
  }
  ::close(ready[1]);
  char done = 0;
  const bool ok = ::read(ready[0], &done, 1) == 1;
  ::close(ready[0]);
  return ok ? child : -1;
}

void kill_and_reap(pid_t child) {
  ::kill(child, SIGKILL);
  int raw = 0;
  ::waitpid(child, &raw, 0);
}

TEST_P(AtomicFileTest, KilledWriterLeavesNothingOnceTheNextWriterStarts) {
  const pid_t child = start_killable_writer(path, GetParam());
  ASSERT_GT(child, 0);
  kill_and_reap(child);
  EXPECT_EQ(contents(), "old");
  // The unnamed scheme leaves nothing at all; the named one leaves its hidden file, which the
  // next writer of the same output removes before it starts.
  if (GetParam() == AtomicFile::Scheme::named) EXPECT_EQ(entries(), 2u);
  else EXPECT_EQ(entries(), 1u);
  {
    AtomicFile next(path, GetParam());
    EXPECT_EQ(entries(), GetParam() == AtomicFile::Scheme::named ? 2u : 1u);  // only its own
    next.write("complete");
    next.commit();
  }
  EXPECT_EQ(contents(), "complete");
  EXPECT_EQ(entries(), 1u);
}

TEST_P(AtomicFileTest, LiveWritersKeepTheirFiles) {
  // Two writers of one output at once: starting the second must not remove the first's file.
  const pid_t child = start_killable_writer(path, AtomicFile::Scheme::named);
  ASSERT_GT(child, 0);
  {
    AtomicFile second(path, GetParam());
    EXPECT_EQ(remove_stale_partials(path), 0);
    EXPECT_GE(entries(), 2u) << "the live writer's file was removed";
  }
  kill_and_reap(child);
  EXPECT_EQ(remove_stale_partials(path), 1);
  EXPECT_EQ(entries(), 1u);
}

TEST_P(AtomicFileTest, OnlyItsOwnLeftOversAreRemoved) {
  // Files of the same shape for another output, a folder and a symbolic link are never touched.
  std::ofstream(dir / ".other.sto.partial-abcdef") << "x";
  fs::create_directory(dir / ".out.sto.partial-folder");
  fs::create_symlink(path, dir / ".out.sto.partial-link");
  std::ofstream(dir / ".out.sto.partial-stale1") << "left by a killed run";
  EXPECT_EQ(remove_stale_partials(path), 1);
  EXPECT_TRUE(fs::exists(dir / ".other.sto.partial-abcdef"));
  EXPECT_TRUE(fs::exists(dir / ".out.sto.partial-folder"));
  EXPECT_TRUE(fs::is_symlink(dir / ".out.sto.partial-link"));
  EXPECT_FALSE(fs::exists(dir / ".out.sto.partial-stale1"));
  EXPECT_EQ(contents(), "old");
}

INSTANTIATE_TEST_SUITE_P(Schemes, AtomicFileTest,
                         ::testing::Values(AtomicFile::Scheme::automatic, AtomicFile::Scheme::named),
                         [](const auto& info) {
                           return std::string(info.param == AtomicFile::Scheme::named ? "named" : "automatic");
                         });

}  // namespace
}  // namespace sinew
