// `mpirun -n N quell sweep` (docs/sweep.md): the exports of `mpirun -n 2` and `mpirun -n 4
// --oversubscribe` byte-identical to the single-thread sweep's (the oracle), and ranks that
// disagree on the case file (MPMD: rank 1 given another file) stopped before any point with one
// message, exit 2, no store created; a pose sweep's tracked kinds sent from the ranks. The mpirun
// is the one CMake found (MPIEXEC_EXECUTABLE); run as root, OpenMPI needs OMPI_ALLOW_RUN_AS_ROOT
// and its confirmation, set here. Under AddressSanitizer (`make sanitize`) the ranks run without
// LeakSanitizer: OpenMPI's own allocations at MPI_Init (ompi_op_base_op_select, its dlopen'ed
// components) are never freed and made every rank exit 1; ASan's memory-error checks stay on.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <fstream>

#include "sweep_fixture.hpp"

namespace quell {
namespace {

class CliSweepMpiTest : public CliSweepFixture {
 protected:
  // `mpirun ARGS` with OpenMPI's consent to run as root when the test runs as root.
  CliResult mpirun(const std::string& args) const {
    const std::string root =
        ::geteuid() == 0 ? "OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 " : "";
    return shell_command(root + "ASAN_OPTIONS=detect_leaks=0 " MPIEXEC " " + args);
  }

  static constexpr const char* kGrid = "--over model.zeta=0.01:0.01:0.03 --over controller.r=1,10";

  std::string exported(const std::string& store) const {
    const CliResult run = quell("sweep export " + store + " --csv " + store + ".csv");
    EXPECT_EQ(run.status, 0) << run.err;
    return file_bytes(dir_ / (store + ".csv"));
  }
};

TEST_F(CliSweepMpiTest, RanksExportTheSameBytesAsOneThread) {
  const CliResult serial =
      quell("sweep small.yaml " + std::string(kGrid) + " -o one.db --threads 1");
  ASSERT_EQ(serial.status, 0) << serial.err;
  const std::string expected = exported("one.db");
  EXPECT_EQ(std::count(expected.begin(), expected.end(), '\n'), 7);  // header + 3 × 2 points
  for (const std::string ranks : {"-n 2", "-n 4 --oversubscribe"}) {
    const std::string store = ranks.size() > 4 ? "four.db" : "two.db";
    const CliResult run =
        mpirun(ranks + " " QUELL_EXE " sweep small.yaml " + kGrid + " -o " + store + " --json");
    ASSERT_EQ(run.status, 0) << ranks << ": " << run.err;
    EXPECT_NE(run.out.find("\"run\":6"), std::string::npos) << run.out;  // rank 0 alone prints
    EXPECT_EQ(std::count(run.out.begin(), run.out.end(), '\n'), 1) << run.out;
    EXPECT_EQ(exported(store), expected) << ranks;
  }
}

// A pose sweep's records carry the tracked modes' arrays and kinds (text) from the ranks to the
// writer: `mpirun -n 2` exports the single-thread bytes, kinds included.
TEST_F(CliSweepMpiTest, RanksSendTheTrackedKindsOfAPoseSweep) {
  file("arm.yaml", "title: 2L2JM over poses\nmodel:\n  source: '" + kSource +
                       "/examples/two_link/structure.yaml'\n  modes: 8\n  inputs: "
                       "[tau=joint1:rz]\n  outputs: [tip:uy]\n");
  const std::string grid = " sweep arm.yaml --over q2=0:30:90deg -o ";
  ASSERT_EQ(quell(grid.substr(1) + "one.db --threads 1").status, 0);
  const std::string expected = exported("one.db");
  EXPECT_NE(expected.find(",tracked_kinds[1],"), std::string::npos) << expected;
  const CliResult run = mpirun("-n 2 " QUELL_EXE + grid + "two.db");
  ASSERT_EQ(run.status, 0) << run.err;
  EXPECT_EQ(exported("two.db"), expected);
}

TEST_F(CliSweepMpiTest, RanksThatDisagreeOnTheCaseFileStopWithOneMessage) {
  file("other.yaml", file_bytes(dir_ / "small.yaml") + "# edited on one node\n");
  const std::string sweep = std::string(" " QUELL_EXE " sweep ");
  const CliResult run = mpirun("-n 1" + sweep + "small.yaml " + kGrid + " -o d.db : -n 1" + sweep +
                               "other.yaml " + kGrid + " -o d.db");
  EXPECT_EQ(run.status, 2) << run.err;
  const std::string line =
      "quell: error: the MPI ranks disagree on the case file: rank 1 has "
      "other.yaml with hash ";
  const std::size_t at = run.err.find(line);
  ASSERT_NE(at, std::string::npos) << run.err;
  EXPECT_EQ(run.err.find(line, at + 1), std::string::npos) << run.err;  // one message
  EXPECT_NE(run.err.find(", rank 0 small.yaml with hash ", at), std::string::npos) << run.err;
  EXPECT_FALSE(fs::exists(dir_ / "d.db"));
}

}  // namespace
}  // namespace quell
