#include "sinew/io/text_file.hpp"

#include <sys/stat.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <memory>

#include "sinew/error.hpp"

namespace sinew {

namespace {
std::string megabytes(std::size_t bytes) {
  char s[32];
  std::snprintf(s, sizeof s, "%.3g MiB", static_cast<double>(bytes) / (1024.0 * 1024.0));
  return s;
}

std::string parent_folder(const std::string& path) {
  const auto slash = path.find_last_of('/');
  if (slash == std::string::npos) return ".";
  return slash == 0 ? "/" : path.substr(0, slash);
}
}  // namespace

std::string_view without_byte_order_mark(std::string_view text) {
  if (text.size() >= 3 && text.substr(0, 3) == "\xEF\xBB\xBF") text.remove_prefix(3);
  return text;
}

std::string read_text_file(const std::string& path, const std::string& field, std::size_t max_bytes) {
  if (path.empty()) throw InputError("", 0, field, "an empty file name");
  struct stat info {};
  if (::stat(path.c_str(), &info) != 0)
    throw InputError(path, 0, field, errno == ENOENT ? "no such file" : std::string("cannot read: ") + std::strerror(errno));
  if (S_ISDIR(info.st_mode)) throw InputError(path, 0, field, "is a folder, not a file");
  // Anything else that reads (a file, a pipe such as <(...), a device) is read to its end.
  const std::unique_ptr<std::FILE, int (*)(std::FILE*)> file(std::fopen(path.c_str(), "rb"), std::fclose);
  if (!file) throw InputError(path, 0, field, std::string("cannot read: ") + std::strerror(errno));
  std::string text;
  char buffer[1 << 16];
  while (true) {
    const std::size_t got = std::fread(buffer, 1, sizeof buffer, file.get());
    if (got > max_bytes - std::min(max_bytes, text.size()))
      throw InputError(path, 0, field, "larger than " + megabytes(max_bytes) + ", the largest file of this kind sinew reads");
    text.append(buffer, got);
    if (got < sizeof buffer) break;
  }
  if (std::ferror(file.get())) throw InputError(path, 0, field, std::string("cannot read: ") + std::strerror(errno));
  const std::string_view body = without_byte_order_mark(text);
  return body.size() == text.size() ? text : std::string(body);
}

void check_output_file(const std::string& path, const std::string& field) {
  if (path.empty()) throw InputError("", 0, field, "an empty file name");
  struct stat info {};
  if (::stat(path.c_str(), &info) == 0 && S_ISDIR(info.st_mode))
    throw InputError(path, 0, field, "is a folder: give the name of the file to write");
  const std::string folder = parent_folder(path);
  if (::stat(folder.c_str(), &info) != 0) throw InputError(path, 0, field, "the folder " + folder + " does not exist");
  if (!S_ISDIR(info.st_mode)) throw InputError(path, 0, field, folder + " is not a folder");
}

void check_output_folder(const std::string& path, const std::string& field) {
  if (path.empty()) throw InputError("", 0, field, "an empty folder name");
  struct stat info {};
  if (::stat(path.c_str(), &info) == 0 && !S_ISDIR(info.st_mode))
    throw InputError(path, 0, field, "is a file, not a folder");
}

}  // namespace sinew
