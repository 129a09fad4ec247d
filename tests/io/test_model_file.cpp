// read_model / write_model. Oracles: the model written (round trips, compared bit for bit);
// the values GNU Octave saved in the fixtures (tests/io/data/README.md); the matrices typed into
// each JSON text; the sizes each bad input must report.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <matio.h>

#include <bit>
#include <random>

#include "matrix_compare.hpp"
#include "quell/base/error.hpp"
#include "quell/io/model_file.hpp"
#include "quell_test/temp_dir.hpp"

namespace quell {
namespace model_file_test {
namespace {

using ::testing::AllOf;
using ::testing::ElementsAre;
using ::testing::HasSubstr;
using ::testing::ThrowsMessage;
namespace fs = std::filesystem;

const fs::path data_dir = QUELL_IO_TEST_DATA;

using quell::testing::same_bits;

void expect_identical(const StateSpace& a, const StateSpace& b) {
  EXPECT_TRUE(same_bits(a.A(), b.A()));
  EXPECT_TRUE(same_bits(a.B(), b.B()));
  EXPECT_TRUE(same_bits(a.C(), b.C()));
  EXPECT_TRUE(same_bits(a.D(), b.D()));
  EXPECT_EQ(std::bit_cast<std::uint64_t>(a.Ts()), std::bit_cast<std::uint64_t>(b.Ts()));
  EXPECT_EQ(a.input_names(), b.input_names());
  EXPECT_EQ(a.output_names(), b.output_names());
  EXPECT_EQ(a.state_names(), b.state_names());
}

// A seeded random model whose entries need all 17 digits, spread over 2e-300 .. 2.5e9 (the
// thesis's ω² reaches 2.5e9), with a -0.0 and a subnormal number.
StateSpace random_model() {
  std::mt19937 generator(20261213);
  std::normal_distribution<double> normal;
  std::uniform_int_distribution<int> exponent(-300, 9);
  const auto entry = [&] { return normal(generator) * std::pow(10.0, exponent(generator)); };
  Matrix A = Matrix::NullaryExpr(4, 4, entry), B = Matrix::NullaryExpr(4, 2, entry),
         C = Matrix::NullaryExpr(3, 4, entry), D = Matrix::NullaryExpr(3, 2, entry);
  A(0, 0) = -0.0;
  B(1, 1) = 4.9e-324;
  return StateSpace(A, B, C, D, 1e-3)
      .with_input_names({"force", "torque"})
      .with_output_names({"tip", "strain", "angle"})
      .with_state_names({"q1", "dq1", "q2", "dq2"});
}

TEST(ModelFile, RoundTripMatJsonMatIsBitExact) {
  const testing::TempDir dir;
  const StateSpace sys = random_model();
  write_model(sys, dir / "a.mat");
  const StateSpace from_mat = read_model(dir / "a.mat");
  expect_identical(from_mat, sys);
  write_model(from_mat, dir / "b.json");
  const StateSpace from_json = read_model(dir / "b.json");
  expect_identical(from_json, sys);
  write_model(from_json, dir / "c.mat");
  expect_identical(read_model(dir / "c.mat"), sys);
}

TEST(ModelFile, StaticGainRoundTrips) {
  const testing::TempDir dir;
  Matrix D(2, 3);
  D << 1, 2, 3, 4, 5, 6;
  const StateSpace gain = StateSpace::gain(D, 0.5);
  for (const char* name : {"g.json", "g.mat"}) {
    write_model(gain, dir / name);
    expect_identical(read_model(dir / name), gain);
  }
}

TEST(ModelFile, OctaveFixtures) {
  // README.md: A = [0 1 0; -4 -0.4 0; 0 0 -2.5], B = [0; 1; 0.5], C = [1 0 -1], D = 0.25.
  Matrix A(3, 3), B(3, 1), C(1, 3);
  A << 0, 1, 0, -4, -0.4, 0, 0, 0, -2.5;
  B << 0, 1, 0.5;
  C << 1, 0, -1;
  for (const char* name : {"octave_sys_v7.mat", "octave_sys_v6.mat"}) {
    const StateSpace sys = read_model(data_dir / name);
    EXPECT_EQ(sys.A(), A) << name;
    EXPECT_EQ(sys.B(), B) << name;
    EXPECT_EQ(sys.C(), C) << name;
    EXPECT_EQ(sys.D(), Matrix::Constant(1, 1, 0.25)) << name;
    EXPECT_EQ(sys.Ts(), 0.0) << name;
  }
  // Only the v7 file holds the name cells {"force"} and {"tip"}.
  const StateSpace named = read_model(data_dir / "octave_sys_v7.mat");
  EXPECT_THAT(named.input_names(), ElementsAre("force"));
  EXPECT_THAT(named.output_names(), ElementsAre("tip"));
  EXPECT_THAT(read_model(data_dir / "octave_sys_v6.mat").input_names(), ElementsAre("u1"));
}

TEST(ModelFile, FlatListsAsJsonencodeWritesThem) {
  // MATLAB: jsonencode(struct('A', [0 1; -4 -0.4], 'B', [0; 1], 'C', [1 0], 'D', 0)).
  const testing::TempDir dir;
  const auto file = dir.write("m.json", R"({"A":[[0,1],[-4,-0.4]],"B":[0,1],"C":[1,0],"D":0})");
  const StateSpace sys = read_model(file);
  Matrix A(2, 2), B(2, 1), C(1, 2);
  A << 0, 1, -4, -0.4;
  B << 0, 1;
  C << 1, 0;
  EXPECT_EQ(sys.A(), A);
  EXPECT_EQ(sys.B(), B);
  EXPECT_EQ(sys.C(), C);
  EXPECT_EQ(sys.D(), Matrix::Zero(1, 1));
  EXPECT_EQ(sys.Ts(), 0.0);
}

TEST(ModelFile, FlatListsOfOneStateAndFlatD) {
  // One state, two inputs, two outputs: B is the row [1, 2], C the column [3; 4]; with two
  // inputs and outputs a scalar D = 0 is the zero matrix (as in MATLAB's ss(A, B, C, 0)).
  const testing::TempDir dir;
  const StateSpace sys = read_model(dir.write("m.json", R"({"A":-1,"B":[1,2],"C":[3,4],"D":0})"));
  EXPECT_EQ(sys.B(), (Matrix(1, 2) << 1, 2).finished());
  EXPECT_EQ(sys.C(), (Matrix(2, 1) << 3, 4).finished());
  EXPECT_EQ(sys.D(), Matrix::Zero(2, 2));
  // A flat D of a single-output model is its row.
  const StateSpace row = read_model(
      dir.write("r.json", R"({"A":[[-1,0],[0,-2]],"B":[[1,0],[0,1]],"C":[1,1],"D":[5,6]})"));
  EXPECT_EQ(row.D(), (Matrix(1, 2) << 5, 6).finished());
}

TEST(ModelFile, DAndTsAreOptionalNamesAreRead) {
  const testing::TempDir dir;
  const StateSpace sys = read_model(dir.write("m.json", R"({"A":[[-1]],"B":[[2]],"C":[[3]],
      "Ts": 0.1, "InputName": ["f"], "OutputName": "y", "StateName": ["q"]})"));
  EXPECT_EQ(sys.D(), Matrix::Zero(1, 1));
  EXPECT_EQ(sys.Ts(), 0.1);
  EXPECT_THAT(sys.input_names(), ElementsAre("f"));
  EXPECT_THAT(sys.output_names(), ElementsAre("y"));
  EXPECT_THAT(sys.state_names(), ElementsAre("q"));
}

// --- bad input: each message names the file and says what was expected and found ----------

void expect_model_error(const testing::TempDir& dir, const std::string& json,
                        const std::string& message) {
  const auto file = dir.write("bad.json", json);
  EXPECT_THAT([&] { read_model(file); },
              ThrowsMessage<FileError>(AllOf(HasSubstr(file.string() + ": "), HasSubstr(message))))
      << json;
}

// A 3-input model with MATLAB-style input groups.
StateSpace grouped_model() {
  return StateSpace(Matrix::Identity(2, 2), Matrix::Ones(2, 3), Matrix::Ones(1, 2))
      .with_input_groups({{"control", {1, 2}}, {"disturbance", {0}}, {"none", {}}});
}

// Oracle: round trip (the groups written are the groups read, in both formats).
TEST(ModelFile, InputGroupsRoundTrip) {
  const testing::TempDir dir;
  const StateSpace sys = grouped_model();
  for (const char* name : {"g.json", "g.mat"}) {
    write_model(sys, dir / name);
    EXPECT_EQ(read_model(dir / name).input_groups(), sys.input_groups()) << name;
  }
  write_model(random_model(), dir / "plain.json");
  EXPECT_TRUE(read_model(dir / "plain.json").input_groups().empty());
}

// Oracle: the JSON text typed here, with MATLAB's 1-based input numbers.
TEST(ModelFile, InputGroupsFromJsonText) {
  const testing::TempDir dir;
  const StateSpace sys = read_model(dir.write("g.json", R"({"A":[[1]],"B":[[1,2,3]],"C":[[1]],
                    "InputGroup":{"control":[2,3],"disturbance":1,"other":[]}})"));
  EXPECT_EQ(sys.input_group("control"), (std::vector<Eigen::Index>{1, 2}));
  EXPECT_EQ(sys.input_group("disturbance"), std::vector<Eigen::Index>{0});
  EXPECT_TRUE(sys.input_group("other").empty());
}

// Oracle: the .mat layout MATLAB uses for ss.InputGroup (a 1×1 struct whose fields are 1×k
// double rows of 1-based input numbers), read back with matio directly.
TEST(ModelFile, InputGroupsInMatAreAStructOfDoubleRows) {
  const testing::TempDir dir;
  write_model(grouped_model(), dir / "g.mat");
  mat_t* file = Mat_Open((dir / "g.mat").c_str(), MAT_ACC_RDONLY);
  ASSERT_NE(file, nullptr);
  matvar_t* group = Mat_VarRead(file, "InputGroup");
  ASSERT_NE(group, nullptr);
  EXPECT_EQ(group->class_type, MAT_C_STRUCT);
  const matvar_t* control = Mat_VarGetStructFieldByName(group, "control", 0);
  ASSERT_NE(control, nullptr);
  EXPECT_EQ(control->class_type, MAT_C_DOUBLE);
  ASSERT_EQ(control->dims[0], 1u);
  ASSERT_EQ(control->dims[1], 2u);
  EXPECT_EQ(static_cast<const double*>(control->data)[0], 2.0);
  EXPECT_EQ(static_cast<const double*>(control->data)[1], 3.0);
  Mat_VarFree(group);
  Mat_Close(file);
}

TEST(ModelFileErrors, BadInputGroups) {
  const testing::TempDir dir;
  const auto error = [&](const char* groups) {
    try {
      read_model(dir.write(
          "g.json",
          std::string(R"({"A":[[1]],"B":[[1,2]],"C":[[1]],"InputGroup":)") + groups + "}"));
    } catch (const FileError& e) {
      return std::string(e.what());
    }
    return std::string("no FileError");
  };
  EXPECT_THAT(error(R"({"control":[3]})"),
              AllOf(HasSubstr("g.json"), HasSubstr("InputGroup.control: entry 1 is 3, expected an "
                                                   "input number 1..2")));
  EXPECT_THAT(error(R"({"control":[1.5]})"), HasSubstr("entry 1 is 1.5"));
  EXPECT_THAT(error(R"({"control":[1,1]})"), HasSubstr("repeats input 1"));
  EXPECT_THAT(error("[1,2]"), HasSubstr("InputGroup must be a struct"));
}

TEST(ModelFileErrors, MissingMatrices) {
  const testing::TempDir dir;
  const std::string needs = "(a state-space model needs A, B, C; D and Ts are optional)";
  expect_model_error(dir, R"({"B":[[1]],"C":[[1]]})", "missing variable 'A' " + needs);
  expect_model_error(dir, R"({"A":[[1]],"C":[[1]]})", "missing variable 'B' " + needs);
  expect_model_error(dir, R"({"A":[[1]],"B":[[1]]})", "missing variable 'C' " + needs);
}

TEST(ModelFileErrors, DimensionMismatchGivesExpectedAndGot) {
  const testing::TempDir dir;
  expect_model_error(dir, R"({"A":[[1,0],[0,1]],"B":[[1],[2],[3]],"C":[[1,0]]})",
                     "B must be 2x1, got 3x1");
  expect_model_error(dir, R"({"A":[[1,0],[0,1]],"B":[[1],[2]],"C":[[1,0]],"D":[[1,2]]})",
                     "D must be 1x1, got 1x2");
  expect_model_error(dir, R"({"A":[[1,0],[0,1]],"B":[1,2,3],"C":[1,0]})",
                     "B is a flat list of 3 numbers, expected 2");
  expect_model_error(dir, R"({"A":[[1,0],[0,1]],"B":[1,2],"C":[1,0,0]})",
                     "C is a flat list of 3 numbers, expected 2");
  expect_model_error(dir, R"({"A":[[1,0],[0,1]],"B":[[1,0],[0,1]],"C":[[1,0],[0,1]],"D":[1,2]})",
                     "D is a flat list of 2 numbers, expected a 2x2 matrix");
  expect_model_error(dir, R"({"A":[1,2,3,4],"B":[1,2],"C":[1,0]})",
                     "A is a flat list of 4 numbers, expected a square matrix");
  expect_model_error(dir, R"({"A":[[1]],"B":[[1]],"C":[[1]],"Ts":[0.1,0.2]})",
                     "Ts must be a scalar, got a 2x1 matrix");
}

TEST(ModelFileErrors, NonSquareA) {
  const testing::TempDir dir;
  expect_model_error(dir, R"({"A":[[1,2,3],[4,5,6]],"B":[[1],[2]],"C":[[1,0,0]]})",
                     "A must be square, got 2x3");
}

TEST(ModelFileErrors, NonFiniteEntriesNameVariableAndEntry) {
  const testing::TempDir dir;
  expect_model_error(dir, R"({"A":[[1,"nan"],[0,1]],"B":[1,2],"C":[1,0]})", "A(1,2) is nan");
  expect_model_error(dir, R"({"A":[[1,0],[0,1]],"B":[1,"-inf"],"C":[1,0]})", "B(2,1) is -inf");
  expect_model_error(dir, R"({"A":[[1]],"B":[[1]],"C":[[1]],"Ts":"inf"})",
                     "sample time Ts must be 0 (continuous) or positive, got inf");
}

TEST(ModelFileErrors, BadNames) {
  const testing::TempDir dir;
  expect_model_error(dir, R"({"A":[[1]],"B":[[1]],"C":[[1]],"InputName":["a","b"]})",
                     "expected 1 input names, got 2");
  expect_model_error(dir, R"({"A":[[1]],"B":[[1]],"C":[[1]],"OutputName":[1]})",
                     "OutputName must be a list of strings, got numbers");
}

TEST(ModelFileErrors, NonModelFiles) {
  const testing::TempDir dir;
  EXPECT_THAT([&] { read_model(dir / "none.mat"); },
              ThrowsMessage<FileError>(HasSubstr("cannot open")));
  EXPECT_THAT([&] { read_model(dir.write("sys.txt", "")); },
              ThrowsMessage<FileError>(HasSubstr("unsupported extension '.txt'")));
  EXPECT_THAT([&] { write_model(StateSpace::gain(Matrix::Ones(1, 1)), dir / "sys.m"); },
              ThrowsMessage<FileError>(HasSubstr("unsupported extension '.m'")));
}

}  // namespace
}  // namespace model_file_test
}  // namespace quell
