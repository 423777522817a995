#include "core/io/compressed_input.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include <unistd.h>

namespace psoloc {
namespace {

using namespace std::string_literals;

namespace fs = std::filesystem;

class CompressedInput : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("psoloc_compressed_"s + std::to_string(::getpid()) + "_"s +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  fs::path write(const std::string& name, const std::string& content) {
    const fs::path path = dir_ / name;
    std::ofstream(path, std::ios::binary) << content;
    return path;
  }
  // Compresses `path` in place with the command-line tool (gzip or xz); false if absent.
  static bool compress(const std::string& tool, const fs::path& path) {
    const std::string command = tool + " -kf '"s + path.string() + "' 2>/dev/null";
    return std::system(command.c_str()) == 0;
  }

  static std::string read_raw(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::string data(fs::file_size(path), '\0');
    in.read(data.data(), static_cast<std::streamsize>(data.size()));
    return data;
  }

  fs::path dir_;
};

std::string sample_text() {
  std::string text;
  for (int i = 0; i < 2000; ++i) text += "ODOM "s + std::to_string(i) + " 0 0 0 0 0 1.5 host 1.5\n";
  return text;
}

TEST_F(CompressedInput, ReadsPlainFile) {
  const fs::path path = write("plain.log", "hello\nworld\n");
  const Result<std::string> text = read_whole_file(path);
  ASSERT_TRUE(text.ok()) << text.error();
  EXPECT_EQ(*text, "hello\nworld\n");
}

TEST_F(CompressedInput, DecompressesGzip) {
  const std::string content = sample_text();
  const fs::path path = write("log.txt", content);
  if (!compress("gzip", path)) GTEST_SKIP() << "gzip command not available";
  const Result<std::string> text = read_whole_file(path.string() + ".gz");
  ASSERT_TRUE(text.ok()) << text.error();
  EXPECT_EQ(*text, content);
}

TEST_F(CompressedInput, DecompressesXz) {
  const std::string content = sample_text();
  const fs::path path = write("log.txt", content);
  if (!compress("xz", path)) GTEST_SKIP() << "xz command not available";
  const Result<std::string> text = read_whole_file(path.string() + ".xz");
  ASSERT_TRUE(text.ok()) << text.error();
  EXPECT_EQ(*text, content);
}

TEST_F(CompressedInput, DetectsFormatByContentNotName) {
  const std::string content = sample_text();
  const fs::path path = write("log.txt", content);
  if (!compress("xz", path)) GTEST_SKIP() << "xz command not available";
  const fs::path renamed = dir_ / "misnamed.log";
  fs::rename(path.string() + ".xz", renamed);
  const Result<std::string> text = read_whole_file(renamed);
  ASSERT_TRUE(text.ok()) << text.error();
  EXPECT_EQ(*text, content);
}

TEST_F(CompressedInput, TruncatedXzFailsNamingTheFile) {
  const fs::path path = write("log.txt", sample_text());
  if (!compress("xz", path)) GTEST_SKIP() << "xz command not available";
  std::string compressed = read_raw(path.string() + ".xz");
  const fs::path cut = write("cut.log.xz", compressed.substr(0, compressed.size() / 2));
  const Result<std::string> text = read_whole_file(cut);
  ASSERT_FALSE(text.ok());
  EXPECT_NE(text.error().find("cut.log.xz"), std::string::npos) << text.error();
}

TEST_F(CompressedInput, CorruptGzipFailsNamingTheFile) {
  const fs::path path = write("log.txt", sample_text());
  if (!compress("gzip", path)) GTEST_SKIP() << "gzip command not available";
  std::string compressed = read_raw(path.string() + ".gz");
  for (size_t i = 20; i < compressed.size() - 8; i += 7)
    compressed[i] = static_cast<char>(~compressed[i]);
  const fs::path bad = write("bad.log.gz", compressed);
  const Result<std::string> text = read_whole_file(bad);
  ASSERT_FALSE(text.ok());
  EXPECT_NE(text.error().find("bad.log.gz"), std::string::npos) << text.error();
}

TEST_F(CompressedInput, MissingFileFailsNamingTheFile) {
  const Result<std::string> text = read_whole_file(dir_ / "nope.clf");
  ASSERT_FALSE(text.ok());
  EXPECT_NE(text.error().find("nope.clf"), std::string::npos) << text.error();
}

TEST_F(CompressedInput, DirectoryIsAnError) {
  const Result<std::string> text = read_whole_file(dir_);
  ASSERT_FALSE(text.ok());
  EXPECT_NE(text.error().find("directory"), std::string::npos) << text.error();
}

}  // namespace
}  // namespace psoloc
