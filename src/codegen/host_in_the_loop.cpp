// The host-in-the-loop comparison (issue 8): two runs of one quell::hardware::HardwareLoop, the
// design controller (double) and the generated code (float32), compared sample by sample.
#include "quell/codegen/host_in_the_loop.hpp"

#include "quell/base/error.hpp"

namespace quell::codegen {
namespace {

double max_abs(const Matrix& M) { return M.size() > 0 ? M.cwiseAbs().maxCoeff() : 0.0; }

double ratio(double deviation, double peak) { return peak > 0.0 ? deviation / peak : 0.0; }

}  // namespace

ControllerDeviation controller_deviation(SampledController& a, SampledController& b,
                                         const Matrix& y) {
  require(a.measurements() == b.measurements() && a.commands() == b.commands() &&
              y.cols() == a.measurements(),
          "controller_deviation: controllers of {}→{} and {}→{} signals on {} measurement "
          "columns",
          a.measurements(), a.commands(), b.measurements(), b.commands(), y.cols());
  a.reset();
  b.reset();
  ControllerDeviation r;
  Vector ua, ub;
  for (Eigen::Index k = 0; k < y.rows(); ++k) {
    const Vector yk = y.row(k).transpose();
    a.step(yk, ua);
    b.step(yk, ub);
    r.max_command_deviation = std::max(r.max_command_deviation, (ua - ub).cwiseAbs().maxCoeff());
    r.max_measurement = std::max(r.max_measurement, yk.cwiseAbs().maxCoeff());
  }
  return r;
}

HilComparison host_in_the_loop(const hardware::HardwareLoop& loop, SampledController& design,
                               SampledController& generated, const Matrix& d) {
  require(!loop.signals().performance.empty(),
          "host_in_the_loop: the loop has no performance output to compare");
  HilComparison c{.design = loop.run(design, d), .generated = loop.run(generated, d)};
  for (const auto* run : {&c.design, &c.generated})
    require(!run->diverged, "host_in_the_loop: the {} run diverged at t = {} s",
            run == &c.design ? "design" : "generated", run->diverged_at);
  c.max_output_deviation = max_abs(c.generated.performance.col(0) - c.design.performance.col(0));
  c.peak_output = max_abs(c.design.performance.col(0));
  c.relative_to_peak = ratio(c.max_output_deviation, c.peak_output);
  c.max_effort_deviation = max_abs(c.generated.applied - c.design.applied);
  c.peak_effort = max_abs(c.design.applied);
  c.effort_relative_to_peak = ratio(c.max_effort_deviation, c.peak_effort);
  c.open_loop = controller_deviation(design, generated, c.design.measured);
  return c;
}

}  // namespace quell::codegen
