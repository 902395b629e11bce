#pragma once
// Runs the built `sinew` program (SINEW_CLI) as a user would and captures what it prints.
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <string>

namespace sinew::test {

struct CliRun {
  int status = -1;     // exit status; -1 if it did not exit normally
  std::string output;  // stdout and stderr together
};

inline CliRun run_cli(const std::string& args) {
  CliRun r;
  FILE* pipe = popen((std::string(SINEW_CLI) + " " + args + " 2>&1").c_str(), "r");
  if (!pipe) return r;
  std::array<char, 4096> buffer{};
  while (std::fgets(buffer.data(), static_cast<int>(buffer.size()), pipe)) r.output += buffer.data();
  const int raw = pclose(pipe);
  r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  return r;
}

// True when process `pid` has a file open for writing in `folder` that is not yet in place:
// an unnamed O_TMPFILE ("<folder>/#<inode> (deleted)" in /proc) or a hidden ".*.partial-*".
inline bool writes_temporary_in(pid_t pid, const std::filesystem::path& folder) {
  namespace fs = std::filesystem;
  std::error_code e;
  const std::string prefix = fs::canonical(folder, e).string() + "/";
  for (const auto& fd : fs::directory_iterator("/proc/" + std::to_string(pid) + "/fd", e)) {
    const std::string target = fs::read_symlink(fd.path(), e).string();
    if (target.rfind(prefix, 0) != 0) continue;
    const std::string name = target.substr(prefix.size());
    if (name.find(" (deleted)") != std::string::npos || name.find(".partial-") != std::string::npos) return true;
  }
  return false;
}

}  // namespace sinew::test
