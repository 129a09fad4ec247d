// Fault injection: every writer of src/io on a file system that fills up while it writes. The
// fault is RLIMIT_FSIZE (setrlimit(2)) with SIGXFSZ ignored, so that write(2) fails with EFBIG
// beyond the limit exactly as it fails with ENOSPC on a full disk. Oracle: the directory listing
// and the bytes of the target after the failure — the earlier file is untouched and no partial
// or temporary file is left — and the message names the file.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/resource.h>

#include <csignal>
#include <fstream>
#include <functional>
#include <sstream>

#include "quell/base/error.hpp"
#include "quell/io/atomic_file.hpp"
#include "quell/io/csv.hpp"
#include "quell/io/matrix_file.hpp"
#include "quell/io/model_file.hpp"
#include "quell/io/npy.hpp"
#include "quell_test/temp_dir.hpp"

namespace quell {
namespace {

using ::testing::HasSubstr;
namespace fs = std::filesystem;

// Files may grow to this many bytes while the limit holds: far below the outputs written below
// (≥ 80 kB of numbers), far above the file the test writes before the fault.
constexpr rlim_t kFileSizeLimit = 4096;

// The limit and the ignored SIGXFSZ for the lifetime of the object (ctest runs each test in a
// process of its own).
class FileSizeLimit {
 public:
  explicit FileSizeLimit(rlim_t bytes) {
    getrlimit(RLIMIT_FSIZE, &saved_);
    previous_handler_ = std::signal(SIGXFSZ, SIG_IGN);
    rlimit limit = saved_;
    limit.rlim_cur = bytes;
    setrlimit(RLIMIT_FSIZE, &limit);
  }
  ~FileSizeLimit() {
    setrlimit(RLIMIT_FSIZE, &saved_);
    std::signal(SIGXFSZ, previous_handler_);
  }
  FileSizeLimit(const FileSizeLimit&) = delete;
  FileSizeLimit& operator=(const FileSizeLimit&) = delete;

 private:
  rlimit saved_{};
  void (*previous_handler_)(int) = SIG_DFL;
};

std::string content_of(const fs::path& path) {
  std::ostringstream text;
  text << std::ifstream(path, std::ios::binary).rdbuf();
  return text.str();
}

void expect_full_disk_keeps_the_old_file(const char* name,
                                         const std::function<void(const fs::path&)>& write) {
  const testing::TempDir dir;
  const fs::path target = dir.write(name, "the earlier output");
  {
    const FileSizeLimit limit(kFileSizeLimit);
    try {
      write(target);
      ADD_FAILURE() << name << ": expected FileError on a full file system";
    } catch (const FileError& e) {
      EXPECT_THAT(e.what(), HasSubstr(name));
    }
  }
  EXPECT_EQ(content_of(target), "the earlier output") << name;
  EXPECT_EQ(dir.entries(), std::set<std::string>{name}) << name;
}

const Matrix& big_matrix() {
  static const Matrix M = Matrix::Random(100, 100);  // 10⁴ numbers, ≥ 80 kB in any format
  return M;
}

TEST(FullDisk, TextWriterFails) {
  expect_full_disk_keeps_the_old_file(
      "report.txt", [](const fs::path& p) { write_text_atomically(p, std::string(100000, 'x')); });
}

TEST(FullDisk, ModelWritersFail) {
  const StateSpace sys(big_matrix(), big_matrix().leftCols(3), big_matrix().topRows(2),
                       Matrix::Zero(2, 3));
  expect_full_disk_keeps_the_old_file("model.json",
                                      [&](const fs::path& p) { write_model(sys, p); });
  expect_full_disk_keeps_the_old_file("model.mat", [&](const fs::path& p) { write_model(sys, p); });
}

TEST(FullDisk, MatrixWritersFail) {
  expect_full_disk_keeps_the_old_file("m.npy",
                                      [](const fs::path& p) { write_npy(p, big_matrix()); });
  expect_full_disk_keeps_the_old_file("m.json", [](const fs::path& p) {
    write_matrices(p, {{"M", big_matrix()}});
  });
}

TEST(FullDisk, TimeSeriesWriterFails) {
  const TimeSeries series(Vector::LinSpaced(10000, 0.0, 1.0), Matrix::Random(10000, 2));
  expect_full_disk_keeps_the_old_file("u.csv", [&](const fs::path& p) { write_csv(p, series); });
}

}  // namespace
}  // namespace quell
