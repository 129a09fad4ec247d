// Gain schedules (include/quell/schedule/, docs/schedule.md): the schedule file of `quell
// schedule -o` read back, the scheduled controller at a point (the observer of the
// multilinearly interpolated plant and gains, Rugh & Shamma, Automatica 36(10), 2000, §4.2) and
// the sampled schedule that `quell codegen --schedule` generates, without files.
// python/quell/schedule.py re-exports it as quell.schedule.
#include <nanobind/eigen/dense.h>
#include <nanobind/stl/filesystem.h>
#include <nanobind/stl/string.h>
#include <nanobind/stl/vector.h>

#include "bindings.hpp"
#include "quell/schedule/discrete_schedule.hpp"
#include "quell/schedule/schedule_file.hpp"
#include "quell/schedule/schedule_grid.hpp"
#include "quell/schedule/scheduled_controller.hpp"

namespace quell::python {

using namespace nb::literals;

void bind_schedule(nb::module_& m) {
  nb::class_<ScheduleGrid>(m, "ScheduleGrid",
                           "The rectangular grid of a schedule: the scheduling variables and each "
                           "one's strictly increasing values; points numbered row-major.")
      .def_ro("variables", &ScheduleGrid::variables, "the scheduling variables ('q2', 'q3')")
      .def_ro("values", &ScheduleGrid::values, "each variable's grid values")
      .def_prop_ro(
          "name", [](const ScheduleGrid& g) { return grid_name(g); }, "'q2 × q3'")
      .def_prop_ro(
          "points", [](const ScheduleGrid& g) { return grid_points(g); },
          "the number of grid points")
      .def("point", &grid_point, "point"_a,
           "The variables' values at grid point `point` (< points), the last variable fastest.");

  nb::class_<ScheduledController>(
      m, "ScheduledController",
      "A gain-scheduled observer-based controller: at each grid point the design plant on the "
      "aligned modal basis and its gains K (u = -K x), L.")
      .def_ro("grid", &ScheduledController::grid)
      .def_ro("plants", &ScheduledController::plants, "StateSpace per grid point")
      .def_ro("K", &ScheduledController::K, "regulator gain per grid point")
      .def_ro("L", &ScheduledController::L, "estimator gain per grid point");
  m.def("read_schedule", &read_schedule, "path"_a, nb::call_guard<nb::gil_scoped_release>(),
        "The scheduled controller of a schedule file (quell schedule -o). Raises FileError "
        "naming the file and the field.");
  m.def("scheduled_controller_at",
        nb::overload_cast<const ScheduledController&, const std::vector<double>&>(
            &scheduled_controller_at),
        "schedule"_a, "values"_a, nb::call_guard<nb::gil_scoped_release>(),
        "The continuous controller at the point `values` (one per variable, inside its grid): "
        "the observer of the interpolated plant and gains, inputs the plant's outputs. Raises "
        "InvalidArgument naming the variable and the grid's range.");

  nb::class_<DiscreteSchedule>(m, "DiscreteSchedule",
                               "The sampled schedule: each grid point's controller discretized "
                               "by zoh (what quell codegen --schedule generates).")
      .def_ro("grid", &DiscreteSchedule::grid)
      .def_ro("controllers", &DiscreteSchedule::controllers, "discrete StateSpace per grid point");
  m.def("discretize_schedule", &discretize_schedule, "schedule"_a, "Ts"_a,
        nb::call_guard<nb::gil_scoped_release>(),
        "Each grid point's controller discretized by zoh at Ts [s]. Raises InvalidArgument.");
  m.def("discrete_controller_at", &discrete_controller_at, "schedule"_a, "values"_a,
        nb::call_guard<nb::gil_scoped_release>(),
        "The discrete controller at `values` (clamped to the grid): the point controllers' "
        "matrices interpolated on the cell's corners. Raises InvalidArgument.");
}

}  // namespace quell::python
