// The analysis functions of the control toolbox (issue 18) with MATLAB's and python-control's
// names: allmargin / margin (include/quell/analysis/allmargin.hpp), diskmargin (diskmargin.hpp,
// Seiler, Packard & Gahinet 2020), zero (zero.hpp, SLICOT AB08ND), damp (damp.hpp), ctrb / obsv
// (controllability.hpp). Results are typed; python-control's tuples come from unpacking them.
#include <nanobind/eigen/dense.h>
#include <nanobind/stl/vector.h>

#include <vector>

#include "bindings.hpp"
#include "quell/analysis/allmargin.hpp"
#include "quell/analysis/controllability.hpp"
#include "quell/analysis/damp.hpp"
#include "quell/analysis/diskmargin.hpp"
#include "quell/analysis/zero.hpp"

namespace quell::python {

using namespace nb::literals;

namespace {

// MATLAB's [DM, MM] = diskmargin(L) of a MIMO loop.
struct MimoDiskMargins {
  std::vector<DiskMargin> channels;  // loop at a time
  DiskMargin multiloop;              // all channels at once (a lower bound)
};

// python-control's damp: one entry per pole, as columns (the library's order, ascending ωn).
struct DampTable {
  Vector wn, zeta, time_constant;
  ComplexVector poles;
};

DampTable damp_table(const StateSpace& sys) {
  const std::vector<PoleDamping> rows = damp(sys);
  const auto n = static_cast<Eigen::Index>(rows.size());
  DampTable table{Vector(n), Vector(n), Vector(n), ComplexVector(n)};
  for (Eigen::Index i = 0; i < n; ++i) {
    const PoleDamping& row = rows[static_cast<std::size_t>(i)];
    table.wn[i] = row.natural_frequency;
    table.zeta[i] = row.damping;
    table.time_constant[i] = row.time_constant;
    table.poles[i] = row.pole;
  }
  return table;
}

void bind_stability_margins(nb::module_& m) {
  nb::class_<StabilityMargins>(
      m, "StabilityMargins",
      "MATLAB allmargin: every crossover of a SISO loop (frequencies in rad/s, ascending).")
      .def_ro("gain_margin", &StabilityMargins::gain_margin, "1/|L| at each phase crossover")
      .def_ro("gm_frequency", &StabilityMargins::gm_frequency, "the phase crossovers, rad/s")
      .def_ro("phase_margin_deg", &StabilityMargins::phase_margin_deg,
              "angle(L) + 180 deg at each gain crossover, in (-180, 180]")
      .def_ro("pm_frequency", &StabilityMargins::pm_frequency, "the gain crossovers, rad/s")
      .def_ro("delay_margin", &StabilityMargins::delay_margin,
              "extra loop delay at each gain crossover, seconds (also for a discrete loop)")
      .def_ro("stable", &StabilityMargins::stable, "feedback(L, 1) stable");
  m.def(
      "allmargin",
      [](const StateSpace& L) -> nb::object {
        if (L.nu() == 1 && L.ny() == 1) return nb::cast(without_gil([&] { return allmargin(L); }));
        return nb::cast(without_gil([&] { return loop_at_a_time_margins(L); }));
      },
      "L"_a, nb::sig("def allmargin(L: StateSpace) -> StabilityMargins | list[StabilityMargins]"),
      "MATLAB allmargin of the negative feedback loop with open loop L: the crossovers exactly "
      "(imaginary-axis zeros by SLICOT AB08ND, no grid). SISO L: a StabilityMargins; square "
      "MIMO L: a list of them, loop at a time (channel i opened, the others closed). Raises "
      "InvalidArgument for a non-square L, NumericalError if feedback(L, I) is singular.");

  nb::class_<Margin> margins(
      m, "Margin", "MATLAB margin; unpacks as gm, pm, wcg, wcp (python-control's margin).");
  def_unpacking(margins, "gain_margin", "phase_margin_deg", "gm_frequency", "pm_frequency");
  margins.def_ro("gain_margin", &Margin::gain_margin, "nearest 1 in log scale; inf: no crossover")
      .def_ro("gm_frequency", &Margin::gm_frequency, "wcg, rad/s (NaN: no crossover)")
      .def_ro("phase_margin_deg", &Margin::phase_margin_deg, "nearest 0 deg; inf: no crossover")
      .def_ro("pm_frequency", &Margin::pm_frequency, "wcp, rad/s (NaN: no crossover)")
      .def_ro("delay_margin", &Margin::delay_margin, "s, at wcp")
      .def_ro("stable", &Margin::stable);
  m.def("margin", &margin, "L"_a, nb::call_guard<nb::gil_scoped_release>(),
        "The smallest margins of allmargin(L) (SISO): gm, pm, wcg, wcp = margin(L) as "
        "python-control, plus delay_margin and stable. Raises as allmargin.");

  nb::class_<DiskMargin>(m, "DiskMargin",
                         "A disk margin (Seiler, Packard & Gahinet 2020) and the gain and phase "
                         "variations it guarantees.")
      .def_ro("alpha", &DiskMargin::alpha, "the disk margin (0: closed loop unstable)")
      .def_prop_ro(
          "gain_margin",
          [](const DiskMargin& d) { return nb::make_tuple(d.gain_margin[0], d.gain_margin[1]); },
          "(g_min, g_max): every real loop-gain factor in it keeps the loop stable")
      .def_ro("phase_margin_deg", &DiskMargin::phase_margin_deg, "+- this phase, degrees")
      .def_ro("frequency", &DiskMargin::frequency, "rad/s of the worst case (inf: high)")
      .def_ro("lower_bound", &DiskMargin::lower_bound,
              "True for the multi-loop margin (1/mu upper bound): the true margin is >= alpha");
  nb::class_<MimoDiskMargins> mimo(
      m, "MimoDiskMargins", "MATLAB [DM, MM] = diskmargin(L); unpacks as channels, multiloop.");
  def_unpacking(mimo, "channels", "multiloop");
  mimo.def_ro("channels", &MimoDiskMargins::channels, "loop-at-a-time margins (exact)")
      .def_ro("multiloop", &MimoDiskMargins::multiloop, "all channels at once (lower bound)");
  m.def(
      "diskmargin",
      [](const StateSpace& L, double skew, Eigen::Index grid_points) -> nb::object {
        const DiskMarginOptions options{.skew = skew, .grid_points = grid_points};
        if (L.nu() == 1 && L.ny() == 1)
          return nb::cast(without_gil([&] { return diskmargin(L, options); }));
        return nb::cast(without_gil([&] {
          return MimoDiskMargins{loop_at_a_time_disk_margins(L, options),
                                 multiloop_disk_margin(L, options)};
        }));
      },
      "L"_a, "skew"_a = 0.0, "grid_points"_a = 400,
      nb::sig("def diskmargin(L: StateSpace, skew: float = 0.0, grid_points: int = 400) -> "
              "DiskMargin | MimoDiskMargins"),
      "MATLAB diskmargin of the negative feedback loop with open loop L, skew sigma in [-1, 1] "
      "(0: balanced sensitivity). SISO: a DiskMargin; square MIMO: a MimoDiskMargins (the "
      "multi-loop margin from SLICOT AB13MD's mu bound on grid_points frequencies). Raises "
      "InvalidArgument for a non-square L or skew outside [-1, 1]; NumericalError if I + D is "
      "singular or AB13MD fails.");
}

void bind_system_structure(nb::module_& m) {
  m.def("zeros", nb::overload_cast<const StateSpace&>(&zero), "sys"_a,
        nb::call_guard<nb::gil_scoped_release>(),
        "Invariant zeros of (A, B, C, D) (SLICOT AB08ND; the transmission zeros of a minimal "
        "model), complex; empty for none; of a DescriptorSystem its finite zeros (SLICOT AG08BD). "
        "Also quell.zero. Raises NumericalError if QZ fails.");

  nb::class_<DampTable> table(m, "DampTable",
                              "MATLAB damp; unpacks as wn, zeta, poles (python-control's damp).");
  def_unpacking(table, "wn", "zeta", "poles");
  table.def_ro("wn", &DampTable::wn, "natural frequencies, rad/s, ascending")
      .def_ro("zeta", &DampTable::zeta, "damping ratios (-1 for a pole at s = 0)")
      .def_ro("time_constant", &DampTable::time_constant, "-1/Re s, seconds (inf: Re s = 0)")
      .def_ro("poles", &DampTable::poles, "as eigenvalues of A (z for a discrete model)");
  m.def("damp", &damp_table, "sys"_a, nb::call_guard<nb::gil_scoped_release>(),
        "Natural frequency, damping ratio and time constant of each pole, sorted by natural "
        "frequency as MATLAB's table (python-control keeps the eigenvalue order); a discrete "
        "pole through s = log(z)/dt. Raises NumericalError if the eigenvalue solver fails.");

  nb::class_<RankedMatrix> ranked(m, "RankedMatrix",
                                  "A controllability or observability matrix and its rank; "
                                  "numpy.asarray gives the matrix.");
  ranked.def_ro("matrix", &RankedMatrix::matrix)
      .def_ro("rank", &RankedMatrix::rank, "MATLAB rank: sigma > max(rows, cols) eps sigma_max");
  def_array_of(ranked, "matrix");
  m.def("_ctrb", &ctrb, "sys"_a, nb::call_guard<nb::gil_scoped_release>());
  m.def("_obsv", &obsv, "sys"_a, nb::call_guard<nb::gil_scoped_release>());
}

}  // namespace

void bind_toolbox_analysis(nb::module_& m) {
  bind_stability_margins(m);
  bind_system_structure(m);
}

}  // namespace quell::python
