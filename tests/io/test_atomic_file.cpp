// write_atomically: the oracle is the directory listing and the file's bytes after each outcome.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "quell/base/error.hpp"
#include "quell/io/atomic_file.hpp"
#include "quell_test/temp_dir.hpp"

namespace quell {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;
namespace fs = std::filesystem;

std::string content_of(const fs::path& path) {
  std::ostringstream text;
  text << std::ifstream(path).rdbuf();
  return text.str();
}

void write_text(const fs::path& path, const std::string& text) { std::ofstream(path) << text; }

TEST(AtomicFile, SuccessLeavesOnlyTheTarget) {
  const testing::TempDir dir;
  const auto target = dir / "out.txt";
  write_atomically(target, [&](const fs::path& temporary) {
    EXPECT_EQ(temporary.parent_path(), target.parent_path());  // same file system: rename works
    EXPECT_NE(temporary, target);
    write_text(temporary, "new");
  });
  EXPECT_EQ(content_of(target), "new");
  EXPECT_EQ(dir.entries(), std::set<std::string>{"out.txt"});
}

TEST(AtomicFile, ThrowingWriterLeavesNoFile) {
  const testing::TempDir dir;
  const auto target = dir / "out.txt";
  EXPECT_THROW(write_atomically(target,
                                [](const fs::path& temporary) {
                                  write_text(temporary, "partial");
                                  throw std::runtime_error("writer failed");
                                }),
               std::runtime_error);
  EXPECT_TRUE(dir.entries().empty());  // neither the target nor the temporary file
}

TEST(AtomicFile, ThrowingWriterKeepsExistingTarget) {
  const testing::TempDir dir;
  const auto target = dir.write("out.txt", "old content");
  EXPECT_THROW(write_atomically(target,
                                [](const fs::path& temporary) {
                                  write_text(temporary, "partial");
                                  throw FileError("writer failed");
                                }),
               FileError);
  EXPECT_EQ(content_of(target), "old content");
  EXPECT_EQ(dir.entries(), std::set<std::string>{"out.txt"});
}

TEST(AtomicFile, ReplacesExistingTarget) {
  const testing::TempDir dir;
  const auto target = dir.write("out.txt", "old content");
  write_atomically(target, [](const fs::path& temporary) { write_text(temporary, "new"); });
  EXPECT_EQ(content_of(target), "new");
  EXPECT_EQ(dir.entries(), std::set<std::string>{"out.txt"});
}

TEST(AtomicFile, MissingDirectoryIsNamed) {
  const testing::TempDir dir;
  const auto missing = dir / "no_such_dir";
  bool called = false;
  EXPECT_THAT(
      [&] { write_atomically(missing / "out.txt", [&](const fs::path&) { called = true; }); },
      ThrowsMessage<FileError>(HasSubstr("directory '" + missing.string() + "' does not exist")));
  EXPECT_FALSE(called);
}

TEST(AtomicFile, WriterThatCreatesNothingIsAnError) {
  const testing::TempDir dir;
  EXPECT_THAT([&] { write_atomically(dir / "out.txt", [](const fs::path&) {}); },
              ThrowsMessage<FileError>(HasSubstr("created no file")));
  EXPECT_TRUE(dir.entries().empty());
}

}  // namespace
}  // namespace quell
