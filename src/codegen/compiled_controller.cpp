// The generated controller built as a shared object and loaded with dlopen/dlsym (POSIX.1-2008,
// <dlfcn.h>), with a compiled probe that exports the header's dimensions and the state struct's
// size and counters, so the host never guesses the layout.
#include "quell/codegen/compiled_controller.hpp"

#include <dlfcn.h>
#include <fmt/format.h>

#include <cmath>
#include <fstream>
#include <limits>
#include <vector>

#include "codegen/temporary_directory.hpp"
#include "quell/base/error.hpp"
#include "quell/codegen/c_compiler.hpp"
#include "quell/codegen/fixed_point_scaling.hpp"

namespace quell::codegen {
namespace {

std::string probe_source(const std::string& p) {
  std::string P = p;
  for (char& c : P) c = char(std::toupper(static_cast<unsigned char>(c)));
  return fmt::format(
      "#include \"{p}.h\"\n"
      "unsigned quell_probe_nx(void) {{ return {P}_NX; }}\n"
      "unsigned quell_probe_ny(void) {{ return {P}_NY; }}\n"
      "unsigned quell_probe_nu(void) {{ return {P}_NU; }}\n"
      "unsigned quell_probe_size(void) {{ return (unsigned)sizeof({p}_state); }}\n"
      "uint32_t quell_probe_faults(const void* s) {{ return ((const {p}_state*)s)->faults; }}\n"
      "uint32_t quell_probe_saturated(const void* s) {{\n"
      "  return ((const {p}_state*)s)->saturated_steps;\n}}\n",
      fmt::arg("p", p), fmt::arg("P", P));
}

template <class Function>
Function symbol(void* handle, const std::string& name, const std::filesystem::path& library) {
  void* address = dlsym(handle, name.c_str());
  require<FileError>(address != nullptr, "{}: symbol '{}' not found", library.string(), name);
  return reinterpret_cast<Function>(address);
}

}  // namespace

struct CompiledController::Library {
  void* handle = nullptr;
  void (*init)(void*) = nullptr;
  void (*reset)(void*) = nullptr;
  void (*step)(void*, const float*, float*) = nullptr;
  void (*step_q15)(void*, const std::int16_t*, std::int16_t*) = nullptr;
  void (*step_q31)(void*, const std::int32_t*, std::int32_t*) = nullptr;
  Precision precision = Precision::float32;
  Vector input_lsb, output_lsb;  // fixed point
  std::uint32_t (*faults)(const void*) = nullptr;
  std::uint32_t (*saturated)(const void*) = nullptr;
  std::vector<std::max_align_t> state;
  std::vector<float> y, u;
  std::vector<std::int16_t> y16, u16;
  std::vector<std::int32_t> y32, u32;
  ~Library() {
    if (handle) dlclose(handle);
  }
};

CompiledController::CompiledController(const std::filesystem::path& directory,
                                       const std::string& prefix, double Ts,
                                       Eigen::Index measurements, Eigen::Index commands,
                                       const HostBuildOptions& options)
    : library_(std::make_unique<Library>()), Ts_(Ts), p_(measurements), m_(commands) {
  load(directory, prefix, options);
}

CompiledController::CompiledController(const std::filesystem::path& directory,
                                       const GeneratedCode& code, const HostBuildOptions& options)
    : library_(std::make_unique<Library>()),
      Ts_(code.Ts),
      p_(code.measurements),
      m_(code.commands) {
  require<FileError>(code.precision != Precision::float64,
                     "CompiledController: {}: the host step is float32 or fixed point, the code "
                     "is float64",
                     code.source_name);
  library_->precision = code.precision;
  library_->input_lsb = code.input_lsb;
  library_->output_lsb = code.output_lsb;
  load(directory, code.prefix, options);
}

void CompiledController::load(const std::filesystem::path& directory, const std::string& prefix,
                              const HostBuildOptions& options) {
  const double Ts = Ts_;
  const Eigen::Index measurements = p_, commands = m_;
  require(std::isfinite(Ts) && Ts > 0.0, "CompiledController: Ts must be > 0, found {}", Ts);
  require(measurements >= 1 && commands >= 1,
          "CompiledController: expected >= 1 measurement and command, found {} and {}",
          measurements, commands);
  const std::filesystem::path source = directory / (prefix + ".c");
  require<FileError>(std::filesystem::exists(source), "{}: generated source not found",
                     source.string());
  const detail::TemporaryDirectory build("quell-hil");
  const std::filesystem::path probe = build.path / "quell_probe.c", library = build.path / "k.so";
  std::ofstream(probe) << probe_source(prefix);
  CompilerCommand cc{
      .compiler = options.compiler,
      .flags = {"-std=c99", options.optimization, "-shared", "-fPIC", "-I" + directory.string()}};
  const CompileResult built = compile_c(cc, {source, probe}, library);
  require<FileError>(built.ok, "host build of {} failed ({}):\n{}", source.string(), built.command,
                     built.output);
  library_->handle = dlopen(library.c_str(), RTLD_NOW | RTLD_LOCAL);
  require<FileError>(library_->handle != nullptr, "dlopen {}: {}", library.string(), dlerror());
  void* h = library_->handle;
  library_->init = symbol<void (*)(void*)>(h, prefix + "_init", source);
  library_->reset = symbol<void (*)(void*)>(h, prefix + "_reset", source);
  const std::string step_name = prefix + "_step";
  if (library_->precision == Precision::q15)
    library_->step_q15 =
        symbol<void (*)(void*, const std::int16_t*, std::int16_t*)>(h, step_name, source);
  else if (library_->precision == Precision::q31)
    library_->step_q31 =
        symbol<void (*)(void*, const std::int32_t*, std::int32_t*)>(h, step_name, source);
  else
    library_->step = symbol<void (*)(void*, const float*, float*)>(h, step_name, source);
  library_->faults = symbol<std::uint32_t (*)(const void*)>(h, "quell_probe_faults", source);
  library_->saturated = symbol<std::uint32_t (*)(const void*)>(h, "quell_probe_saturated", source);
  const auto dimension = [&](const char* name) {
    return Eigen::Index(symbol<unsigned (*)()>(h, name, source)());
  };
  require<FileError>(dimension("quell_probe_ny") == p_ && dimension("quell_probe_nu") == m_,
                     "{}: the code has {} measurements and {} commands, expected {} and {}",
                     source.string(), dimension("quell_probe_ny"), dimension("quell_probe_nu"), p_,
                     m_);
  const auto bytes = std::size_t(dimension("quell_probe_size"));
  library_->state.resize(bytes / sizeof(std::max_align_t) + 1);
  library_->y.resize(std::size_t(p_));
  library_->u.resize(std::size_t(m_));
  library_->y16.resize(std::size_t(p_));
  library_->u16.resize(std::size_t(m_));
  library_->y32.resize(std::size_t(p_));
  library_->u32.resize(std::size_t(m_));
  library_->init(library_->state.data());
}

CompiledController::~CompiledController() = default;

void CompiledController::reset() { library_->reset(library_->state.data()); }

void CompiledController::step(const Vector& y, Vector& u) {
  require(y.size() == p_, "CompiledController::step: y has {} entries, expected {}", y.size(), p_);
  u.resize(m_);
  Library& l = *library_;
  if (l.precision == Precision::q15 || l.precision == Precision::q31) {
    const FixedPointFormat format =
        l.precision == Precision::q15 ? FixedPointFormat::q15 : FixedPointFormat::q31;
    for (Eigen::Index i = 0; i < p_; ++i) {
      const std::int64_t q = to_fixed(y[i], l.input_lsb[i], format);
      l.y16[std::size_t(i)] = std::int16_t(q);
      l.y32[std::size_t(i)] = std::int32_t(q);
    }
    if (l.step_q15) l.step_q15(l.state.data(), l.y16.data(), l.u16.data());
    if (l.step_q31) l.step_q31(l.state.data(), l.y32.data(), l.u32.data());
    for (Eigen::Index i = 0; i < m_; ++i)
      u[i] = double(l.step_q15 ? l.u16[std::size_t(i)] : l.u32[std::size_t(i)]) * l.output_lsb[i];
    return;
  }
  for (Eigen::Index i = 0; i < p_; ++i) {
    require(!(std::abs(y[i]) > double(std::numeric_limits<float>::max())),
            "CompiledController::step: y[{}] = {} overflows float32", i, y[i]);
    l.y[std::size_t(i)] = float(y[i]);
  }
  l.step(l.state.data(), l.y.data(), l.u.data());
  for (Eigen::Index i = 0; i < m_; ++i) u[i] = double(l.u[std::size_t(i)]);
}

std::uint32_t CompiledController::faults() const {
  return library_->faults(library_->state.data());
}

std::uint32_t CompiledController::saturated_steps() const {
  return library_->saturated(library_->state.data());
}

}  // namespace quell::codegen
