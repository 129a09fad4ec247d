// The generated C controller compiled for the host and loaded into the process: the
// host-in-the-loop view of the code that will run on the microcontroller. The source is built
// with the system C compiler (`cc -std=c99 -O2 -shared -fPIC`, in a fresh temporary directory,
// removed again) and opened with dlopen; step() converts y to float, calls PREFIX_step and converts
// u back (fixed-point code: y to the integers of code.input_lsb, rounded and clipped to the word
// as to_fixed, and u from code.output_lsb).
//
//   CompiledController k(directory, "lqg", 1e-3, 1, 1);   // dir/lqg.c and dir/lqg.h
//   k.step(y, u);                                         // the float32 code, one sample
#pragma once

#include <filesystem>
#include <memory>
#include <string>

#include "quell/codegen/c99_emitter.hpp"
#include "quell/simulation/sampled_controller.hpp"

namespace quell::codegen {

struct HostBuildOptions {
  std::string compiler = "cc";  // or $CC
  std::string optimization = "-O2";
};

class CompiledController final : public SampledController {
 public:
  // Builds directory/PREFIX.c (with directory/PREFIX.h) together with a probe that exports the
  // header's #defines and sizeof(PREFIX_state), and loads it; the dimensions must match. Throws
  // FileError when the source is missing, the compiler is not found, the build fails (the message
  // carries the compiler's output) or a symbol is missing; InvalidArgument for Ts ≤ 0 or dimensions
  // < 1.
  CompiledController(const std::filesystem::path& directory, const std::string& prefix, double Ts,
                     Eigen::Index measurements, Eigen::Index commands,
                     const HostBuildOptions& options = {});
  // The same for directory/CODE.prefix.c written from `code`, in its precision (float32, q15 or
  // q31; FileError for float64: the host step is float or integer).
  CompiledController(const std::filesystem::path& directory, const GeneratedCode& code,
                     const HostBuildOptions& options = {});
  ~CompiledController() override;
  CompiledController(const CompiledController&) = delete;
  CompiledController& operator=(const CompiledController&) = delete;

  Eigen::Index measurements() const override { return p_; }
  Eigen::Index commands() const override { return m_; }
  double Ts() const override { return Ts_; }
  void reset() override;
  // Throws InvalidArgument for a y of the wrong length or with an entry that overflows float
  // (float32 code; fixed-point code clips y to its word instead).
  void step(const Vector& y, Vector& u) override;

  std::uint32_t faults() const;           // the state's fault counter (non-finite y)
  std::uint32_t saturated_steps() const;  // steps with a clamped command

 private:
  void load(const std::filesystem::path& directory, const std::string& prefix,
            const HostBuildOptions& options);
  struct Library;
  std::unique_ptr<Library> library_;
  double Ts_;
  Eigen::Index p_, m_;
};

}  // namespace quell::codegen
