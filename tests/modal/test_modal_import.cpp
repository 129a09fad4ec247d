// Importing an external FEA's modes: CSV modal tables (thesis Appendix J) and CalculiX .dat files.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <numbers>
#include <random>
#include <string>

#include "quell/base/error.hpp"
#include "quell/fem/fe_model.hpp"
#include "quell/fem/structure.hpp"
#include "quell/modal/modal_analysis.hpp"
#include "quell/modal/modal_import.hpp"
#include "quell_test/example_paths.hpp"
#include "quell_test/structures.hpp"

namespace quell {
namespace {

namespace fs = std::filesystem;
using ::testing::AllOf;
using ::testing::HasSubstr;

using testing::source_dir;
fs::path data(const std::string& name) { return source_dir() / "tests/modal/data" / name; }

// A scratch directory, removed with its content at the end of the test.
class ScratchDir {
 public:
  ScratchDir() {
    std::random_device seed;
    path_ = fs::temp_directory_path() / ("quell-modal-import-" + std::to_string(seed()));
    fs::create_directories(path_);
  }
  ~ScratchDir() { fs::remove_all(path_); }
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;
  const fs::path& path() const { return path_; }
  fs::path write(const std::string& name, const std::string& text) const {
    std::ofstream(path_ / name, std::ios::binary) << text;
    return path_ / name;
  }

 private:
  fs::path path_;
};

std::vector<DofSource> sources(const std::vector<std::string>& texts) {
  std::vector<DofSource> result;
  for (const auto& text : texts) result.push_back(parse_dof_source(text));
  return result;
}

// The message of the FileError that `read` throws (fails the test if none).
template <class Read>
std::string file_error(Read read) {
  try {
    read();
  } catch (const FileError& error) {
    return error.what();
  }
  ADD_FAILURE() << "no FileError";
  return {};
}

// ---------------------------------------------------------------------------------------------
// CSV modal tables

// Oracle: the file's own values (examples/cantilever/cantilever_modes.csv, typed here from it).
TEST(ModalTable, ThesisCantileverTable) {
  const ModalModel m = read_modal_table(source_dir() / "examples/cantilever/cantilever_modes.csv");
  ASSERT_EQ(m.modes(), 20);
  EXPECT_EQ(m.dofs(), (std::vector<std::string>{"tip_disp", "rot_L6"}));  // w2/damp ignored
  EXPECT_EQ(m.omega()[0], 51.2249939);
  EXPECT_EQ(m.omega()[7], 8000.0);
  EXPECT_EQ(m.omega()[19], 51900.0);
  EXPECT_EQ(m.row("tip_disp")[0], 2.26);
  EXPECT_EQ(m.row("rot_L6")[19], 86.73);
  EXPECT_EQ(m.rigid_modes(), 0);
}

// Oracle: the file's values; `dofs` renames and reorders the columns.
TEST(ModalTable, SelectsAndRenamesColumns) {
  const ModalModel m =
      read_modal_table(source_dir() / "examples/cantilever/cantilever_modes.csv",
                       {.dofs = sources({"actuator:rz = rot_L6", "tip:uy=tip_disp"})});
  EXPECT_EQ(m.dofs(), (std::vector<std::string>{"actuator:rz", "tip:uy"}));
  EXPECT_EQ(m.rows()(0, 1), -5.04);
  EXPECT_EQ(m.rows()(1, 1), 2.26);
}

// Oracle: the example transcriptions of thesis Tables J.2 (2L2JM; ω₁ = 0, ω₂ = 1 rad/s as
// Appendix L's A prints it) and J.3 (5-DOF arm, 30 modes), examples/two_link and five_dof.
TEST(ModalTable, ThesisTwoLinkAndFiveDofTables) {
  const ModalModel two_link =
      read_modal_table(source_dir() / "examples/two_link/twolink_modes.csv");
  EXPECT_EQ(two_link.modes(), 20);
  EXPECT_EQ(two_link.dofs(),
            (std::vector<std::string>{"tip_disp", "hinge_rot", "L6_disp", "middle_rot"}));
  EXPECT_EQ(two_link.rigid_modes(), 1);
  EXPECT_EQ(two_link.omega()[1], 1.0);
  EXPECT_EQ(two_link.row("middle_rot")[19], 56.23);
  const ModalModel five_dof =
      read_modal_table(source_dir() / "examples/five_dof/fivedof_modes.csv");
  EXPECT_EQ(five_dof.modes(), 30);
  EXPECT_EQ(five_dof.dofs().size(), 8u);
  EXPECT_EQ(five_dof.rigid_modes(), 1);
  EXPECT_EQ(five_dof.row("dof8")[29], 0.58);
}

// Oracle: the file's values; a participation column is attached per direction, not a DOF,
// and kept by modal_model(imported, ...) for the selected modes.
TEST(ModalTable, ParticipationColumns) {
  const ScratchDir dir;
  const fs::path file =
      dir.write("gamma.csv", "omega_rad_s,tip:uy,gamma_uy\n0,1.5,0.25\n10,-1,0.5\n20,2,-0.75\n");
  const ModalModel m = read_modal_table(file, {.participation = {{"uy", "gamma_uy"}}});
  EXPECT_EQ(m.dofs(), std::vector<std::string>{"tip:uy"});
  EXPECT_EQ(m.participation("uy"), Eigen::RowVector3d(0.25, 0.5, -0.75));
  EXPECT_EQ(modal_model(m, {"tip:uy"}, 2).participation("uy"), Eigen::RowVector2d(0.25, 0.5));
  EXPECT_THAT(file_error([&] {
                read_modal_table(file, {.participation = {{"uy", "g"}}});
              }),
              AllOf(HasSubstr("gamma.csv:1"), HasSubstr("participation factors of uy"),
                    HasSubstr("column 'g'")));
  EXPECT_THAT(file_error([&] {
                read_modal_table(file, {.participation = {{"rz", "gamma_uy"}}});
              }),
              AllOf(HasSubstr("gamma.csv"), HasSubstr("expected ux, uy or uz, got 'rz'")));
}

// Oracle: closed form ω = 2πf; ω = 0 rows are rigid; CRLF and spaces are accepted.
TEST(ModalTable, FrequenciesInHertzAndRigidModes) {
  const ScratchDir dir;
  const fs::path file = dir.write("hz.csv", "f_hz , a:uy\r\n0, 1.5\r\n0, -1\r\n2.5, 3\r\n\r\n");
  const ModalModel m = read_modal_table(file);
  EXPECT_EQ(m.rigid_modes(), 2);
  EXPECT_DOUBLE_EQ(m.omega()[2], 5.0 * std::numbers::pi);
  EXPECT_EQ(m.row("a:uy")[1], -1.0);
}

// Oracle: the messages documented in modal_import.hpp / docs/modal-import.md.
TEST(ModalTable, BadInputsNameFileLineColumn) {
  const ScratchDir dir;
  const auto read = [&](const std::string& text, ModalTableOptions options = {}) {
    const fs::path file = dir.write("bad.csv", text);
    return file_error([&] { read_modal_table(file, options); });
  };
  EXPECT_THAT(read("mode,omega_rad_s,a\n1,1,1\n", {.dofs = sources({"tip:uy=tip_disp"})}),
              AllOf(HasSubstr("bad.csv:1: DOF 'tip:uy': expected a column 'tip_disp'"),
                    HasSubstr("got columns mode, omega_rad_s, a")));
  EXPECT_THAT(read("mode,a,b\n1,1,1\n"),
              HasSubstr("bad.csv:1: expected exactly one frequency column 'omega_rad_s' or "
                        "'f_hz', got columns mode, a, b"));
  EXPECT_THAT(read("omega_rad_s,f_hz,a\n1,1,1\n"), HasSubstr("got both"));
  EXPECT_THAT(read("omega_rad_s,a\n1,2\n3,x4\n"),
              HasSubstr("bad.csv:3: column 'a': expected a number, got 'x4'"));
  EXPECT_THAT(read("omega_rad_s,a\n1,2\n3,\n"),
              HasSubstr("bad.csv:3: column 'a': expected a number, got ''"));
  EXPECT_THAT(read("omega_rad_s,a\n1,nan\n"),
              HasSubstr("bad.csv:2: column 'a': expected a finite number, got 'nan'"));
  EXPECT_THAT(read("omega_rad_s,a\n1,2\n3,4,5\n"),
              HasSubstr("bad.csv:3: expected 2 fields (as the header), got 3"));
  EXPECT_THAT(read("mode,omega_rad_s,a\n1,1,1\n3,2,1\n"),
              HasSubstr("bad.csv:3: column 'mode': expected 2, got '3'"));
  EXPECT_THAT(read("omega_rad_s,a\n5,1\n3,1\n"),
              HasSubstr("bad.csv:3: column 'omega_rad_s': expected ascending frequencies, got 3 "
                        "after 5"));
  EXPECT_THAT(read("f_hz,a\n-1,1\n"),
              HasSubstr("bad.csv:2: column 'f_hz': expected a frequency >= 0, got -1"));
  EXPECT_THAT(read("omega_rad_s,a,a\n1,1,1\n"), HasSubstr("bad.csv:1: column 'a' appears twice"));
  EXPECT_THAT(read("omega_rad_s,a\n"), HasSubstr("expected a header row and at least one mode"));
  EXPECT_THAT(file_error([&] { read_modal_table(dir.path() / "missing.csv"); }),
              HasSubstr("missing.csv: cannot open"));
}

// Oracle: the NAME=SOURCE syntax of modal_import.hpp.
TEST(ModalTable, ParseDofSource) {
  const DofSource plain = parse_dof_source("tip_disp");
  EXPECT_EQ(plain.name, "tip_disp");
  EXPECT_EQ(plain.source, "tip_disp");
  const DofSource mapped = parse_dof_source(" tip:uy = node 43 dof 2 ");
  EXPECT_EQ(mapped.name, "tip:uy");
  EXPECT_EQ(mapped.source, "node 43 dof 2");
  EXPECT_THROW(parse_dof_source("=x"), InvalidArgument);
  EXPECT_THROW(parse_dof_source("x="), InvalidArgument);
}

// Oracle: the selected rows and modes of the import, in the requested order.
TEST(ModalTable, ModalModelSelectsDofsAndModes) {
  const ModalModel all =
      read_modal_table(source_dir() / "examples/cantilever/cantilever_modes.csv");
  const ModalModel m = modal_model(all, {"rot_L6", "tip_disp"}, 6);
  EXPECT_EQ(m.modes(), 6);
  EXPECT_EQ(m.dofs(), (std::vector<std::string>{"rot_L6", "tip_disp"}));
  EXPECT_EQ(m.omega(), all.omega().head(6));
  EXPECT_EQ(m.rows().row(0), all.row("rot_L6").head(6));
  EXPECT_THROW(modal_model(all, {"tip:uy"}), InvalidArgument);
  EXPECT_THROW(modal_model(all, {"tip_disp"}, 21), InvalidArgument);
}

// ---------------------------------------------------------------------------------------------
// CalculiX .dat

// Printed with 7 significant digits: a value read back agrees with a typed one to 5e-7.
constexpr double kPrinted = 5e-7;

// Oracle: the numbers printed in tests/modal/data/tiny_cantilever.dat (made by ccx 2.20); the
// printed ω column (RAD/TIME) is a second, independent source for ω = √eigenvalue.
TEST(CalculixDat, TinyCantilever) {
  const ModalModel m = read_calculix_dat(
      data("tiny_cantilever.dat"),
      {.dofs = sources({"tip:uy=node 5 dof 2", "mid:uy=node 3 dof 2", "tip:ux=node 5 dof 1"})});
  ASSERT_EQ(m.modes(), 3);
  const std::vector<double> printed_omega{51.94059, 355.0743, 1175.934};
  for (Eigen::Index k = 0; k < 3; ++k)
    EXPECT_NEAR(m.omega()[k] / printed_omega[std::size_t(k)], 1.0, kPrinted) << "mode " << k + 1;
  EXPECT_EQ(m.row("tip:uy"), (Eigen::RowVector3d(-2.272463, 2.363767, -2.518431)));
  EXPECT_EQ(m.row("mid:uy"), (Eigen::RowVector3d(-0.7560412, -1.614436, -0.3049558)));
  EXPECT_EQ(m.row("tip:ux")[0], -1.799602e-14);
}

// Oracle: tiny_free_beam.dat prints three eigenvalues of order 1e-4 (two negative: rounding
// noise of the three in-plane rigid motions) before the first flexible mode at 338.1494 rad/s.
TEST(CalculixDat, RigidModesByTolerance) {
  const auto dofs = sources({"end:uy=node 5 dof 2"});
  const ModalModel m =
      read_calculix_dat(data("tiny_free_beam.dat"), {.dofs = dofs, .rigid_tolerance = 1.0});
  EXPECT_EQ(m.rigid_modes(), 3);
  EXPECT_NEAR(m.omega()[3] / 338.1494, 1.0, kPrinted);
  EXPECT_THAT(file_error([&] { read_calculix_dat(data("tiny_free_beam.dat"), {.dofs = dofs}); }),
              HasSubstr("mode 1: expected an eigenvalue >= -rigid_tolerance² = -0, got -9.45"));
}

// Oracle: the documented messages; a fixture with a static step appended must not overwrite
// the last mode.
TEST(CalculixDat, BadInputs) {
  EXPECT_THAT(file_error([] {
                read_calculix_dat(data("tiny_cantilever.dat"),
                                  {.dofs = sources({"tip:uy=node 7 dof 2"})});
              }),
              HasSubstr("tiny_cantilever.dat: DOF 'tip:uy': expected node 7 in the displacements "
                        "of mode 1 (*NODE PRINT U), got nodes 3, 5"));
  EXPECT_THAT(
      file_error([] {
        read_calculix_dat(data("tiny_cantilever.inp"), {.dofs = sources({"a=node 1 dof 1"})});
      }),
      HasSubstr("tiny_cantilever.inp: expected the eigenvalue output of a *FREQUENCY step"));
  const ScratchDir dir;
  const fs::path broken = dir.write("broken.dat",
                                    "     E I G E N V A L U E   O U T P U T\n\n"
                                    "      1   0.2697825E+04   0.5194059E+02   0.8266601E+01\n");
  EXPECT_THAT(file_error([&] { read_calculix_dat(broken, {.dofs = sources({"a=node 1 dof 1"})}); }),
              HasSubstr("broken.dat:3: expected 'MODE EIGENVALUE OMEGA FREQUENCY IMAGINARY' (5 "
                        "numbers), got '      1   0.2697825E+04"));
  std::ifstream fixture(data("tiny_cantilever.dat"));
  const std::string text((std::istreambuf_iterator<char>(fixture)), {});
  const fs::path appended = dir.write(  // a static step's displacements after the modes
      "appended.dat", text +
                          "\n displacements (vx,vy,vz) for set MASTERS and time  1.0\n\n"
                          "         5  1.0E-03  2.0E-03  0.0E+00\n");
  EXPECT_THAT(
      file_error([&] { read_calculix_dat(appended, {.dofs = sources({"a=node 5 dof 2"})}); }),
      HasSubstr("expected node 5 once per mode, printed again for mode 3"));
  for (const char* source : {"node 5 dof 4", "node x dof 2", "node 5", "5 2", "node 0 dof 1"})
    EXPECT_THROW(read_calculix_dat(data("tiny_cantilever.dat"), {.dofs = {{"tip:uy", source}}}),
                 InvalidArgument)
        << source;
  EXPECT_THROW(read_calculix_dat(data("tiny_cantilever.dat"), {}), InvalidArgument);
}

// ---------------------------------------------------------------------------------------------
// CalculiX against quell's FE

bool ccx_available() { return std::system("command -v ccx > /dev/null 2>&1") == 0; }

// The roots βₖL of cos βL · cosh βL = −1 (clamped–free beam), by bisection on [(k−½)π ± ½].
double clamped_free_root(int k) {
  double a = (k - 0.5) * std::numbers::pi - 0.5, b = a + 1.0;
  const auto g = [](double x) { return std::cos(x) + 1.0 / std::cosh(x); };
  for (int it = 0; it < 200; ++it) {
    const double m = 0.5 * (a + b);
    (g(a) * g(m) <= 0.0 ? b : a) = m;
  }
  return 0.5 * (a + b);
}

// Oracle: a second method — quell's Euler–Bernoulli FE (examples/cantilever/structure.yaml, 42
// Hermite elements, converged to 1e-4) against CalculiX's B31 beams (240 elements, expanded to
// solids, with shear and rotary inertia). Their difference for bending mode k is the Timoshenko
// correction, to first order δₖ = ½(βₖr)²(1 + E/(κG)) lower (r² = I/A, κ = 5/6, G = E/2(1+ν);
// Timoshenko & Young, Vibration Problems in Engineering, §5.12): 6e-5 on mode 1, 0.5% on mode 6.
// Bending bound: −2δₖ − 1e-3 ≤ f_ccx/f_quell − 1 ≤ 1e-3, where 1e-3 covers the meshes (the 240
// linear B31 are up to 6e-4 stiff on mode 10, measured against 480 elements). The axial mode has
// no such correction: 2e-4 (quell's linear axial elements are (πh/2L)²/12 = 1.2e-4 stiff).
// Measured: −6.5e-5 (mode 1), −4.7e-3 (mode 6), −1.1e-2 (mode 10), −1.3e-4 (axial, mode 8).
// Tip and L/6 rows (mass-normalized, up to sign): within the same bound relative to 2/√(ρAL).
TEST(CalculixCantilever, AgreesWithQuellFe) {
  if (!ccx_available()) GTEST_SKIP() << "ccx (CalculiX, Debian calculix-ccx) is not on PATH";
  const ScratchDir dir;
  fs::copy_file(source_dir() / "examples/cantilever/calculix/cantilever.inp",
                dir.path() / "cantilever.inp");
  const std::string command =
      "cd '" + dir.path().string() + "' && ccx -i cantilever > ccx.log 2>&1";
  ASSERT_EQ(std::system(command.c_str()), 0) << "see " << (dir.path() / "ccx.log");
  const std::vector<std::string> names{"tip:ux", "tip:uy", "actuator:uy"};
  const ModalModel ccx = modal_model(
      read_calculix_dat(dir.path() / "cantilever.dat",
                        {.dofs = sources({"tip:uy=node 241 dof 2", "tip:ux=node 241 dof 1",
                                          "actuator:uy=node 41 dof 2"})}),
      names);
  const fem::FeModel fe =
      fem::assemble(fem::read_structure(source_dir() / "examples/cantilever/structure.yaml"));
  const ModalModel own = modal_model(modal_analysis(fe, {.modes = 10}), fe.dofs, names);
  ASSERT_EQ(ccx.modes(), 10);
  ASSERT_EQ(ccx.dofs(), own.dofs());

  using testing::kArea, testing::kLength, testing::kRho;
  const double r2 = testing::kInertia / kArea, shear = 1.0 + 2.0 * 1.3 / (5.0 / 6.0);
  const double unit_row = 2.0 / std::sqrt(kRho * kArea * kLength);
  constexpr double kBendingMeshes = 1e-3, kAxial = 2e-4;
  int bending = 0;
  for (Eigen::Index k = 0; k < 10; ++k) {
    const bool axial = std::abs(own.rows()(0, k)) > std::abs(own.rows()(1, k));
    const double beta = axial ? 0.0 : clamped_free_root(++bending) / kLength;
    const double bound = axial ? kAxial : beta * beta * r2 * shear + kBendingMeshes;
    const double ratio = ccx.omega()[k] / own.omega()[k];
    const double sign = ccx.rows().col(k).dot(own.rows().col(k)) < 0.0 ? -1.0 : 1.0;
    const double row_error = (sign * ccx.rows().col(k) - own.rows().col(k)).cwiseAbs().maxCoeff();
    std::printf("mode %2td %-7s f_ccx/f_quell - 1 = %+.2e (bound %.1e), rows %.1e\n", k + 1,
                axial ? "axial" : "bending", ratio - 1.0, bound, row_error / unit_row);
    EXPECT_NEAR(ratio, 1.0, bound) << "mode " << k + 1;
    EXPECT_LE(ratio, 1.0 + (axial ? kAxial : kBendingMeshes)) << "mode " << k + 1;  // shear lowers
    EXPECT_LE(row_error, bound * unit_row) << "mode " << k + 1;
  }
}

}  // namespace
}  // namespace quell
