// Paths as users name them (io/text_file.hpp): a missing file, a folder, an empty name and a
// file beyond the size limit are named as such; a byte-order mark is dropped; outputs that are
// folders (or inside missing folders) are refused before anything is computed.
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "sinew/error.hpp"
#include "sinew/io/text_file.hpp"

namespace sinew {
namespace {

namespace fs = std::filesystem;

fs::path temp_dir() {
  const auto dir = fs::temp_directory_path() / ("sinew_text_file_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  return dir;
}

std::string message(auto&& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(TextFile, SaysWhatIsWrongWithThePath) {
  const fs::path dir = temp_dir();
  EXPECT_NE(message([&] { read_text_file((dir / "absent.yaml").string(), "--model"); }).find("no such file"), std::string::npos);
  EXPECT_NE(message([&] { read_text_file(dir.string(), "--model"); }).find("is a folder, not a file"), std::string::npos);
  EXPECT_NE(message([&] { read_text_file("", "--model"); }).find("empty file name"), std::string::npos);
  std::ofstream(dir / "big.txt") << std::string(5000, 'x');
  EXPECT_NE(message([&] { read_text_file((dir / "big.txt").string(), "", 4096); }).find("larger than"), std::string::npos);
  EXPECT_EQ(read_text_file((dir / "big.txt").string(), "", 5000).size(), 5000u);
}

TEST(TextFile, DropsAByteOrderMarkOnly) {
  const fs::path dir = temp_dir();
  std::ofstream(dir / "marked.txt", std::ios::binary) << "\xEF\xBB\xBFtime,UH\n";
  EXPECT_EQ(read_text_file((dir / "marked.txt").string(), ""), "time,UH\n");
  EXPECT_EQ(without_byte_order_mark("\xEF\xBB\xBF\xEF\xBB\xBFx"), "\xEF\xBB\xBFx");  // one mark, once
  EXPECT_EQ(without_byte_order_mark("\xEF\xBBx"), "\xEF\xBBx");
  EXPECT_EQ(without_byte_order_mark(""), "");
}

TEST(TextFile, ReadsFromPipes) {
  // Process substitution, <(...), gives a pipe: read to its end, not refused as "not a file".
  int fds[2];
  ASSERT_EQ(::pipe(fds), 0);
  ASSERT_EQ(::write(fds[1], "a: 1\n", 5), 5);
  ::close(fds[1]);
  EXPECT_EQ(read_text_file("/dev/fd/" + std::to_string(fds[0]), ""), "a: 1\n");
  ::close(fds[0]);
}

TEST(TextFile, OutputsThatCannotBeWrittenAreRefused) {
  const fs::path dir = temp_dir();
  EXPECT_NE(message([&] { check_output_file(dir.string(), "--out"); }).find("is a folder"), std::string::npos);
  EXPECT_NE(message([&] { check_output_file((dir / "no/such/out.sto").string(), "--out"); }).find("does not exist"),
            std::string::npos);
  std::ofstream(dir / "a_file") << "x";
  EXPECT_NE(message([&] { check_output_file((dir / "a_file/out.sto").string(), "--out"); }).find("is not a folder"),
            std::string::npos);
  EXPECT_NE(message([&] { check_output_folder((dir / "a_file").string(), "--plots"); }).find("is a file, not a folder"),
            std::string::npos);
  EXPECT_EQ(message([&] { check_output_file((dir / "out.sto").string(), "--out"); }), "");
  EXPECT_EQ(message([&] { check_output_folder((dir / "new_folder").string(), "--plots"); }), "");
}

}  // namespace
}  // namespace sinew
