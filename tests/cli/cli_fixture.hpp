// The fixture of the CLI tests: runs the real `quell` binary in a fresh temporary directory and
// captures its exit status, stdout and stderr.
#pragma once

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <random>
#include <string>

namespace quell {

namespace fs = std::filesystem;

// The source tree (examples, data) and the cantilever model several CLI tests use.
inline const std::string kSource = QUELL_SOURCE_DIR;
inline const std::string kCantilever = "'" + kSource + "/examples/cantilever/cantilever.json'";

struct CliResult {
  int status = -1;
  std::string out;  // stdout
  std::string err;  // stderr
};

class CliTest : public ::testing::Test {
 protected:
  void SetUp() override {
    std::random_device device;
    dir_ = fs::temp_directory_path() / ("quell-cli-" + std::to_string(device()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  fs::path file(const std::string& name, const std::string& content) const {
    const fs::path path = dir_ / name;
    std::ofstream(path) << content;
    return path;
  }

  // Runs `quell ARGS` in the test directory; stdout and stderr are captured separately.
  CliResult quell(const std::string& args) const { return shell_command(QUELL_EXE " " + args); }

  // Runs the shell command `line` in the test directory, stdout and stderr captured separately.
  CliResult shell_command(const std::string& line) const {
    const fs::path err = dir_ / "stderr.txt";
    const std::string command =
        "cd '" + dir_.string() + "' && " + line + " 2>'" + err.string() + "'";
    CliResult run;
    FILE* pipe = popen(command.c_str(), "r");
    std::array<char, 4096> buffer{};
    std::size_t n = 0;
    while ((n = fread(buffer.data(), 1, buffer.size(), pipe)) > 0) run.out.append(buffer.data(), n);
    const int status = pclose(pipe);
    run.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    std::ifstream in(err);
    run.err.assign(std::istreambuf_iterator<char>(in), {});
    return run;
  }

  fs::path dir_;
};

}  // namespace quell
