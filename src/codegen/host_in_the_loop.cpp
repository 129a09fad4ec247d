// The host-in-the-loop comparison (issue 8): two runs of one quell::hardware::HardwareLoop, the
// design controller (double) and the generated code (float32), compared sample by sample.
#include "quell/codegen/host_in_the_loop.hpp"

#include "quell/base/error.hpp"

namespace quell::codegen {
namespace {

double max_abs(const Matrix& M) { return M.size() > 0 ? M.cwiseAbs().maxCoeff() : 0.0; }

double ratio(double deviation, double peak) { return peak > 0.0 ? deviation / peak : 0.0; }

}  // namespace

Matrix controller_commands(SampledController& controller, const Matrix& y) {
  require(y.cols() == controller.measurements(),
          "controller_commands: a controller of {} measurements on {} columns",
          controller.measurements(), y.cols());
  controller.reset();
  Matrix u(y.rows(), controller.commands());
  Vector uk;
  for (Eigen::Index k = 0; k < y.rows(); ++k) {
    controller.step(y.row(k).transpose(), uk);
    u.row(k) = uk.transpose();
  }
  return u;
}

ControllerDeviation command_deviation(const Matrix& u_a, const Matrix& u_b, const Matrix& y) {
  require(u_a.rows() == u_b.rows() && u_a.cols() == u_b.cols() && y.rows() == u_a.rows(),
          "command_deviation: records of {}×{} and {}×{} commands on {} samples", u_a.rows(),
          u_a.cols(), u_b.rows(), u_b.cols(), y.rows());
  return {.max_command_deviation = max_abs(u_a - u_b), .max_measurement = max_abs(y)};
}

ControllerDeviation controller_deviation(SampledController& a, SampledController& b,
                                         const Matrix& y) {
  require(a.measurements() == b.measurements() && a.commands() == b.commands() &&
              y.cols() == a.measurements(),
          "controller_deviation: controllers of {}→{} and {}→{} signals on {} measurement "
          "columns",
          a.measurements(), a.commands(), b.measurements(), b.commands(), y.cols());
  return command_deviation(controller_commands(a, y), controller_commands(b, y), y);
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
