// Robust analysis (include/quell/robust/): the structured singular value of a matrix and over
// frequency (mussv.hpp, mussv_frequency.hpp: SLICOT AB13MD and quell's D/G scaling for the upper
// bound, the Packard–Doyle power iteration for the lower), robust stability of an M–Δ loop or of
// an uncertain plant under a controller (robstab.hpp), and the worst-case gain (wcgain.hpp). The
// uncertain plants are second-order models M q'' + C q' + K q = F u with springs and lumped masses
// as uncertain parameters (uncertain_model.hpp: the exact LFT, one real block per parameter), with
// the Monte-Carlo check of a controller on them (monte_carlo.hpp) and μ-synthesis by D–K
// iteration (musyn.hpp); the same analyses of an uncertain model array, one result per member
// and the worst (uncertain_model_array.hpp, robstab_array.hpp, wcgain_array.hpp,
// monte_carlo_array.hpp).
#include <nanobind/eigen/dense.h>
#include <nanobind/eigen/sparse.h>
#include <nanobind/stl/optional.h>
#include <nanobind/stl/string.h>
#include <nanobind/stl/string_view.h>
#include <nanobind/stl/vector.h>

#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "bindings.hpp"
#include "quell/lti/second_order_system.hpp"
#include "quell/lti/state_space.hpp"
#include "quell/robust/block_structure.hpp"
#include "quell/robust/monte_carlo.hpp"
#include "quell/robust/monte_carlo_array.hpp"
#include "quell/robust/mussv.hpp"
#include "quell/robust/mussv_frequency.hpp"
#include "quell/robust/musyn.hpp"
#include "quell/robust/robstab.hpp"
#include "quell/robust/robstab_array.hpp"
#include "quell/robust/ucover.hpp"
#include "quell/robust/uncertain_model.hpp"
#include "quell/robust/uncertain_model_array.hpp"
#include "quell/robust/uncertain_parameter.hpp"
#include "quell/robust/wcgain.hpp"
#include "quell/robust/wcgain_array.hpp"

namespace quell::python {

using namespace nb::literals;

namespace {

MussvOptions mussv_options(int restarts, std::uint64_t seed) {
  return {.restarts = restarts, .seed = seed};
}

void bind_mussv(nb::module_& m) {
  nb::class_<MussvResult>(m, "MussvResult",
                          "Bounds of the structured singular value: lower <= mu <= upper.")
      .def_ro("upper", &MussvResult::upper)
      .def_ro("lower", &MussvResult::lower, "1/sigma_max(Delta) of the perturbation found")
      .def_ro("Delta", &MussvResult::Delta,
              "a worst perturbation, block diagonal, det(I - M Delta) = 0 (zero if lower = 0)")
      .def_ro("D", &MussvResult::D, "the scalings certifying the upper bound, one per block")
      .def_ro("G", &MussvResult::G);
  m.def(
      "mussv",
      [](const ComplexMatrix& M, std::string_view blocks, int restarts, std::uint64_t seed) {
        const BlockStructure structure = parse_block_structure(blocks);
        return without_gil([&] { return mussv(M, structure, mussv_options(restarts, seed)); });
      },
      "M"_a, "blocks"_a, "restarts"_a = 4, "seed"_a = 1,
      "MATLAB mussv of a constant complex matrix M for the block structure in mussv notation, "
      "one block per ';'-separated row: 'n,m' a full complex n x m block, 'n,0' a repeated "
      "complex scalar, '-n,0' a repeated real scalar (e.g. '1,1;-2,0'). Seeded: the same inputs "
      "give the same bounds. Raises InvalidArgument naming the structure or the size that "
      "disagrees.");

  nb::class_<MussvFrequencyResult>(m, "MussvFrequencyResult",
                                   "mu bounds over frequency and their peaks (rad/s).")
      .def_ro("frequency", &MussvFrequencyResult::frequency)
      .def_ro("upper", &MussvFrequencyResult::upper)
      .def_ro("lower", &MussvFrequencyResult::lower)
      .def_ro("peak_upper", &MussvFrequencyResult::peak_upper)
      .def_ro("peak_upper_frequency", &MussvFrequencyResult::peak_upper_frequency)
      .def_ro("peak_lower", &MussvFrequencyResult::peak_lower)
      .def_ro("peak_lower_frequency", &MussvFrequencyResult::peak_lower_frequency)
      .def_ro("worst", &MussvFrequencyResult::worst)
      .def_prop_ro("gap", &MussvFrequencyResult::gap, "peak_upper / peak_lower");
  m.def(
      "mussv_frequency",
      [](const StateSpace& M, std::string_view blocks, const Vector& w) {
        const BlockStructure structure = parse_block_structure(blocks);
        return without_gil([&] { return mussv_frequency(M, structure, w); });
      },
      "M"_a, "blocks"_a, "w"_a,
      "mussv of M(jw) (discrete: M(e^{jwTs})) at the frequencies w (rad/s, ascending), refined "
      "by golden-section search around the largest peaks of the upper bound.");
}

void bind_robstab(nb::module_& m) {
  nb::class_<CertifiedMargin>(m, "CertifiedMargin",
                              "The lower margin certified over every frequency, not a grid.")
      .def_ro("lower", &CertifiedMargin::lower,
              "stable for every ||Delta|| < lower at every frequency (0: the cover stopped short)")
      .def_ro("intervals", &CertifiedMargin::intervals)
      .def_ro("frequency_covered", &CertifiedMargin::frequency_covered,
              "rad/s: the cover reached [0, frequency_covered] (inf: the whole axis)")
      .def_ro("worst_from", &CertifiedMargin::worst_from, "rad/s")
      .def_ro("worst_to", &CertifiedMargin::worst_to, "rad/s");
  nb::class_<RobustStabilityMargin>(
      m, "RobustStabilityMargin",
      "MATLAB robstab: stable for every ||Delta|| < lower; a Delta of norm upper destabilizes.")
      .def_ro("lower", &RobustStabilityMargin::lower, "on the grid of frequencies")
      .def_ro("upper", &RobustStabilityMargin::upper, "inf if no destabilizing Delta was found")
      .def_ro("critical_frequency", &RobustStabilityMargin::critical_frequency, "rad/s")
      .def_ro("Delta", &RobustStabilityMargin::Delta)
      .def_ro("mu", &RobustStabilityMargin::mu)
      .def_ro("certified", &RobustStabilityMargin::certified,
              "the margin certified over all frequencies (None if not computed)");
  nb::class_<PhysicalRobustStability>(
      m, "PhysicalRobustStability",
      "robstab of an uncertain plant under a controller, the worst case in physical values.")
      .def_ro("margin", &PhysicalRobustStability::margin,
              "for each parameter normalized to [-1, 1] over its range")
      .def_ro("destabilizing", &PhysicalRobustStability::destabilizing,
              "the parameter values of margin.Delta (empty if none was found)")
      .def_ro("poles", &PhysicalRobustStability::poles,
              "of the closed loop with the plant at those values")
      .def_ro("delay_Delta", &PhysicalRobustStability::delay_Delta,
              "per delay channel its complex Delta (destabilizing holds its equivalent delay)")
      .def_ro("critical_pole", &PhysicalRobustStability::critical_pole)
      .def_ro("axis_distance", &PhysicalRobustStability::axis_distance);
  m.def(
      "robstab",
      [](const StateSpace& M, std::string_view blocks, bool certify) {
        const BlockStructure structure = parse_block_structure(blocks);
        return without_gil([&] { return robstab(M, structure, {.certify = certify}); });
      },
      "M"_a, "blocks"_a, "certify"_a = false,
      "Robust stability margin of the loop M - Delta (M stable, Delta in the block structure, "
      "mussv notation): 1 / peak mu over frequency, lower and upper bound; certify: also the "
      "lower margin certified over every frequency (certified).");
}

void bind_uncertain_models(nb::module_& m) {
  nb::class_<UncertainParameter>(m, "UncertainParameter",
                                 "A real parameter: nominal value in [lower, upper].")
      .def_ro("name", &UncertainParameter::name)
      .def_ro("nominal", &UncertainParameter::nominal)
      .def_ro("lower", &UncertainParameter::lower)
      .def_ro("upper", &UncertainParameter::upper);
  m.def("ureal", &uncertain_range, "name"_a, "nominal"_a, "lower"_a, "upper"_a,
        "MATLAB ureal with a 'Range'. Raises InvalidArgument for an empty or inverted range or a "
        "nominal value outside it.");
  m.def("ureal_percent", &uncertain_percent, "name"_a, "nominal"_a, "percent"_a,
        "MATLAB ureal with 'Percentage': nominal +- percent %.");

  nb::class_<AffineParameter>(m, "AffineParameter",
                              "An uncertain parameter and where it enters M or K.")
      .def_ro("parameter", &AffineParameter::parameter)
      .def_ro("pattern", &AffineParameter::pattern);
  m.def("lumped_mass", &lumped_mass, "parameter"_a, "dofs"_a, "n"_a,
        "A lumped mass on the DOFs (0-based) of an n-DOF model: M + m * sum e_i e_i^T.");
  m.def("spring", &spring, "parameter"_a, "a"_a, "b"_a, "n"_a,
        "A spring between DOFs a and b (0-based; b = -1: to ground) of an n-DOF model.");
  m.def("actuator_gain", &actuator_gain, "parameter"_a, "input"_a,
        "The gain of plant input `input` (0-based) relative to the model's: its column of F "
        "times p / nominal.");

  nb::class_<UncertainModel>(
      m, "UncertainModel",
      "The exact LFT of a second-order model with affine uncertain parameters: P with the "
      "perturbation channels first (one real repeated block per parameter).")
      .def_ro("P", &UncertainModel::P)
      .def_ro("parameters", &UncertainModel::parameters)
      .def_ro("repetitions", &UncertainModel::repetitions)
      .def_ro("delays", &UncertainModel::delays)
      .def_prop_ro("blocks", [](const UncertainModel& u) { return to_string(u.blocks()); })
      .def_prop_ro(
          "value_names", [](const UncertainModel& u) { return value_names(u); },
          "the names of the values of instantiate, usample and the worst cases");
  nb::class_<LoopDelay>(m, "LoopDelay", "A loop delay of at most max_delay s at plant inputs.")
      .def_ro("name", &LoopDelay::name)
      .def_ro("max_delay", &LoopDelay::max_delay)
      .def_ro("inputs", &LoopDelay::inputs);
  m.def(
      "add_loop_delay",
      [](const UncertainModel& model, std::string name, double max_delay,
         std::vector<Eigen::Index> inputs) {
        return add_loop_delay(
            model, {.name = std::move(name), .max_delay = max_delay, .inputs = std::move(inputs)});
      },
      "model"_a, "name"_a, "max_delay"_a, "inputs"_a,
      "The model with a loop delay of at most max_delay s at the plant inputs (0-based): "
      "multiplicative input uncertainty (1 + W(s) Delta) u, W the delay's first-order cover, "
      "one complex 1,1 block per input after the parameters' blocks. Its values follow the "
      "parameters' (one delay per input). Raises InvalidArgument naming the delay.");
  m.def(
      "uncertain_second_order",
      [](const Eigen::SparseMatrix<double>& M, const Eigen::SparseMatrix<double>& C,
         const Eigen::SparseMatrix<double>& K, const Matrix& F, const Matrix& Cd,
         const std::vector<AffineParameter>& parameters, const std::optional<Matrix>& Cv,
         const std::optional<Matrix>& Ca) {
        const Matrix zero = Matrix::Zero(Cd.rows(), Cd.cols());
        const Matrix no_base = Matrix::Zero(Cd.rows(), F.cols());
        const SecondOrderSystem system{.M = M,
                                       .C = C,
                                       .K = K,
                                       .F = F,
                                       .Cd = Cd,
                                       .Cv = Cv.value_or(zero),
                                       .Ca = Ca.value_or(zero),
                                       .base_displacement = no_base,
                                       .base_velocity = no_base,
                                       .base_acceleration = no_base,
                                       .input_names = numbered_names("u", F.cols()),
                                       .output_names = numbered_names("y", Cd.rows())};
        return without_gil([&] { return uncertain_second_order(system, parameters); });
      },
      "M"_a, "C"_a, "K"_a, "F"_a, "Cd"_a, "parameters"_a, "Cv"_a = nb::none(), "Ca"_a = nb::none(),
      "M q'' + C q' + K q = F u, y = Cd q + Cv q' + Ca q'' (M, C, K scipy.sparse; Cv, Ca zero "
      "when None) with the uncertain springs and masses: the uncertain plant that "
      "robstab_plant, wcgain and usample take. Raises InvalidArgument naming the matrix whose "
      "size disagrees.");
  m.def(
      "instantiate",
      [](const UncertainModel& model, const std::vector<double>& values) {
        return without_gil([&] { return instantiate(model, values); });
      },
      "model"_a, "values"_a,
      "The plant at the parameter values (physical units, one each), then the delays (s, as "
      "Pade approximants of order 8).");
  m.def("usample", &usample, "model"_a, "count"_a, "seed"_a = 1,
        nb::call_guard<nb::gil_scoped_release>(),
        "count seeded samples of the parameters, uniform in their ranges (MATLAB usample).");
  m.def(
      "robstab_plant",
      [](const UncertainModel& plant, const StateSpace& K) {
        return without_gil([&] { return robstab(plant, K); });
      },
      "plant"_a, "K"_a,
      "Robust stability of the uncertain plant in negative feedback with the controller K, the "
      "destabilizing parameter values and the closed-loop poles at them.");
}

void bind_wcgain(nb::module_& m) {
  nb::class_<WorstCaseGain>(m, "WorstCaseGain",
                            "MATLAB wcgain: lower <= worst-case H-infinity gain <= upper.")
      .def_ro("lower", &WorstCaseGain::lower, "the gain of the loop at `worst`")
      .def_ro("upper", &WorstCaseGain::upper)
      .def_ro("lower_frequency", &WorstCaseGain::lower_frequency)
      .def_ro("upper_frequency", &WorstCaseGain::upper_frequency)
      .def_ro("worst", &WorstCaseGain::worst, "the parameter values, physical units")
      .def_ro("nominal", &WorstCaseGain::nominal)
      .def_ro("nominal_frequency", &WorstCaseGain::nominal_frequency)
      .def_ro("frequency", &WorstCaseGain::frequency)
      .def_ro("nominal_sigma", &WorstCaseGain::nominal_sigma)
      .def_ro("worst_sigma", &WorstCaseGain::worst_sigma)
      .def_ro("upper_sigma", &WorstCaseGain::upper_sigma)
      .def_prop_ro("gap", &WorstCaseGain::gap);
  m.def(
      "wcgain",
      [](const UncertainModel& plant, const StateSpace& K) {
        return without_gil([&] { return wcgain(plant, K); });
      },
      "plant"_a, "K"_a,
      "Worst-case gain of the channel d -> e of the uncertain plant's loop with the controller "
      "K (u = -K y; y the plant's last K.nu() outputs, u its last K.ny() inputs; d and e the "
      "others) over the parameter ranges, with the worst parameter values.");
}

void bind_monte_carlo(nb::module_& m) {
  nb::class_<GainDistribution>(m, "GainDistribution", "Over the stable samples.")
      .def_ro("min", &GainDistribution::min)
      .def_ro("median", &GainDistribution::median)
      .def_ro("p95", &GainDistribution::p95)
      .def_ro("max", &GainDistribution::max)
      .def_ro("mean", &GainDistribution::mean);
  nb::class_<MonteCarloResult>(m, "MonteCarloResult", "Seeded random plants under a controller.")
      .def_ro("values", &MonteCarloResult::values, "per sample the parameter values")
      .def_ro("stable", &MonteCarloResult::stable, "per sample: the loop is stable")
      .def_ro("hinf", &MonteCarloResult::hinf, "per sample the channel's H-infinity norm")
      .def_ro("h2", &MonteCarloResult::h2)
      .def_ro("stable_count", &MonteCarloResult::stable_count)
      .def_ro("hinf_distribution", &MonteCarloResult::hinf_distribution)
      .def_ro("h2_distribution", &MonteCarloResult::h2_distribution)
      .def_prop_ro("stable_fraction", &MonteCarloResult::stable_fraction);
  m.def(
      "monte_carlo",
      [](const UncertainModel& plant, const StateSpace& K, int samples, std::uint64_t seed,
         double scale) {
        return without_gil([&] {
          return monte_carlo(plant, K, {.samples = samples, .seed = seed, .scale = scale});
        });
      },
      "plant"_a, "K"_a, "samples"_a = 1000, "seed"_a = 1, "scale"_a = 1.0,
      "`samples` seeded plants with each parameter uniform in its range grown by scale about "
      "its nominal, "
      "closed with K (u = -K y, as wcgain): stability and the d -> e channel's norms per "
      "sample, as `quell robstab --samples`.");
}

void bind_musyn(nb::module_& m) {
  nb::class_<MusynIteration>(m, "MusynIteration", "One D-K iteration.")
      .def_ro("gamma", &MusynIteration::gamma, "hinfsyn's gamma on the scaled plant")
      .def_ro("peak_mu", &MusynIteration::peak_mu)
      .def_ro("peak_frequency", &MusynIteration::peak_frequency)
      .def_ro("controller_states", &MusynIteration::controller_states);
  nb::class_<MusynResult>(m, "MusynResult", "MATLAB musyn: the controller of least peak mu.")
      .def_ro("K", &MusynResult::K)
      .def_ro("gamma", &MusynResult::gamma)
      .def_ro("peak_mu", &MusynResult::peak_mu, "never above the first iteration's")
      .def_ro("best", &MusynResult::best, "the iteration K comes from")
      .def_ro("history", &MusynResult::history)
      .def_prop_ro("stop", [](const MusynResult& r) { return std::string(to_string(r.stop)); })
      .def_ro("stop_message", &MusynResult::stop_message)
      .def_ro("frequency", &MusynResult::frequency)
      .def_ro("mu_upper", &MusynResult::mu_upper, "of the returned loop on the grid");
  m.def(
      "musyn",
      [](const StateSpace& P, std::string_view blocks, Eigen::Index nmeas, Eigen::Index ncon,
         int order, int max_iterations, const Vector& w) {
        const BlockStructure structure = parse_block_structure(blocks);
        MusynOptions options;
        options.order = order;
        options.max_iterations = max_iterations;
        options.frequencies = w;
        return without_gil([&] { return musyn(P, structure, nmeas, ncon, options); });
      },
      "P"_a, "blocks"_a, "nmeas"_a, "ncon"_a, "order"_a = 2, "max_iterations"_a = 10,
      "w"_a = Vector(),
      "mu-synthesis by D-K iteration (MATLAB musyn): hinfsyn on the D-scaled plant, the scales "
      "of mu's upper bound fitted by stable minimum-phase functions of `order` (SLICOT SB10YD), "
      "while the peak of mu falls by 1 %. P's inputs [w; u], outputs [z; y] (the last nmeas "
      "outputs measured, the last ncon inputs controlled); blocks covers w <- z (mussv "
      "notation, a full performance block last). w: the grid (empty: the default).");
}

void bind_ucover(nb::module_& m) {
  nb::class_<UncertaintyCover>(
      m, "UncertaintyCover",
      "MATLAB ucover: |W(jw)| >= envelope (max over the members of the kind's error) on the grid.")
      .def_prop_ro("kind", [](const UncertaintyCover& c) { return std::string(to_string(c.kind)); })
      .def_ro("W", &UncertaintyCover::W, "SISO, stable, minimum phase")
      .def_ro("frequency", &UncertaintyCover::frequency, "rad/s")
      .def_ro("envelope", &UncertaintyCover::envelope)
      .def_ro("weight", &UncertaintyCover::weight, "|W(jw)| on the grid")
      .def_ro("min_ratio", &UncertaintyCover::min_ratio, "min of weight / envelope (>= 1)")
      .def_ro("worst_member", &UncertaintyCover::worst_member, "0-based: where W touches")
      .def_ro("worst_frequency", &UncertaintyCover::worst_frequency, "rad/s");
  m.def(
      "ucover",
      [](const StateSpace& nominal, const std::vector<StateSpace>& members, std::string_view kind,
         int order, const Vector& w) {
        const UcoverOptions options{
            .kind = parse_cover_kind(kind), .order = order, .frequencies = w};
        return without_gil([&] { return ucover(nominal, members, options); });
      },
      "nominal"_a, "members"_a, "kind"_a = "additive", "order"_a = 2, "w"_a = Vector(),
      "The cover of the members about the nominal (MATLAB ucover): kind 'additive' G = G0 + W "
      "Delta, 'input' G = G0 (I + W Delta), 'output' G = (I + W Delta) G0; W of `order` fitted "
      "to the envelope (SLICOT SB10YD) and scaled to cover it at every frequency of w (empty: "
      "the plants' default grid with each resonance's half-power band). Raises InvalidArgument "
      "naming a member of other sizes, a bad order or a nominal not invertible at a frequency.");
  nb::class_<CoverPlant>(m, "CoverPlant", "The cover as the M-Delta plant [w; u] -> [z; y].")
      .def_ro("P", &CoverPlant::P)
      .def_prop_ro("blocks", [](const CoverPlant& c) { return to_string(c.blocks); });
  m.def("cover_plant", &cover_plant, "nominal"_a, "cover"_a,
        "The M-Delta plant of the cover: inputs [w; u], outputs [z; y], w = Delta z with Delta "
        "one full complex block (blocks, mussv notation): Fu(P, Delta) is the covered plant. "
        "lft(P, K) and robstab(M, blocks) take it.");
}

// The array overloads of robstab_plant, wcgain and monte_carlo (after the single ones).
void bind_model_arrays(nb::module_& m) {
  nb::class_<UncertainModelArray>(
      m, "UncertainModelArray",
      "Uncertain models of one family of Delta (a grid or sample of what does not enter "
      "affinely): per member its model and its variables' values.")
      .def_ro("variables", &UncertainModelArray::variables)
      .def_ro("members", &UncertainModelArray::members)
      .def_ro("values", &UncertainModelArray::values);
  m.def(
      "model_array",
      [](std::vector<UncertainModel> members, std::vector<std::string> variables,
         std::optional<std::vector<std::vector<double>>> values) {
        const std::size_t count = members.size();
        UncertainModelArray array{
            .variables = std::move(variables),
            .members = std::move(members),
            .values = values.value_or(std::vector<std::vector<double>>(count))};
        check(array);
        return array;
      },
      "members"_a, "variables"_a = std::vector<std::string>(), "values"_a = nb::none(),
      "The array of the uncertain models (the same inputs, outputs and uncertainty; states may "
      "differ), values[i] the variables' values of member i (None: no variables). Raises "
      "InvalidArgument naming the member and what differs.");
  m.def("plant_array", &plant_array, "plants"_a,
        "The array of plain plants (no uncertainty): one controller against a set of plants.");

  nb::class_<MemberRobustStability>(m, "MemberRobustStability", "robstab of one member.")
      .def_ro("robust", &MemberRobustStability::robust,
              "its PhysicalRobustStability, None when its nominal loop is unstable")
      .def_ro("rightmost_pole", &MemberRobustStability::rightmost_pole,
              "of its loop at the nominal values");
  nb::class_<ArrayRobustStability>(m, "ArrayRobustStability", "robstab of a model array.")
      .def_ro("members", &ArrayRobustStability::members)
      .def_ro("worst", &ArrayRobustStability::worst, "the member of least margin")
      .def_ro("lower", &ArrayRobustStability::lower, "min over the members (0: one unstable)")
      .def_ro("upper", &ArrayRobustStability::upper);
  m.def(
      "robstab_plant",
      [](const UncertainModelArray& array, const StateSpace& K, int threads) {
        return without_gil([&] { return robstab(array, K, {}, threads); });
      },
      "plant"_a, "K"_a, "threads"_a = 1,
      "Robust stability of each member of the array under K, on `threads` threads; a member "
      "whose nominal loop is unstable is reported (robust None), not raised.");

  nb::class_<MemberWorstCaseGain>(m, "MemberWorstCaseGain", "wcgain of one member.")
      .def_ro("gain", &MemberWorstCaseGain::gain, "None when it could not be computed")
      .def_ro("error", &MemberWorstCaseGain::error, "why not")
      .def_ro("centre_unstable", &MemberWorstCaseGain::centre_unstable);
  nb::class_<ArrayWorstCaseGain>(m, "ArrayWorstCaseGain", "wcgain of a model array.")
      .def_ro("members", &ArrayWorstCaseGain::members)
      .def_ro("worst", &ArrayWorstCaseGain::worst, "the member of the largest lower bound")
      .def_ro("lower", &ArrayWorstCaseGain::lower)
      .def_ro("upper", &ArrayWorstCaseGain::upper);
  m.def(
      "wcgain",
      [](const UncertainModelArray& array, const StateSpace& K, int threads) {
        return without_gil([&] { return wcgain(array, K, {}, threads); });
      },
      "plant"_a, "K"_a, "threads"_a = 1,
      "Worst-case gain of each member of the array under K, the worst member and the largest "
      "bounds.");

  nb::class_<ArrayMonteCarloResult>(m, "ArrayMonteCarloResult",
                                    "The Monte-Carlo check of a model array: the same samples "
                                    "in every member, the counts and gains pooled.")
      .def_ro("members", &ArrayMonteCarloResult::members)
      .def_ro("samples", &ArrayMonteCarloResult::samples)
      .def_ro("stable_count", &ArrayMonteCarloResult::stable_count)
      .def_ro("hinf_distribution", &ArrayMonteCarloResult::hinf_distribution)
      .def_ro("h2_distribution", &ArrayMonteCarloResult::h2_distribution)
      .def_ro("worst", &ArrayMonteCarloResult::worst, "the member of fewest stable samples")
      .def_prop_ro("stable_fraction", &ArrayMonteCarloResult::stable_fraction);
  m.def(
      "monte_carlo",
      [](const UncertainModelArray& array, const StateSpace& K, int samples, std::uint64_t seed,
         double scale, int threads) {
        return without_gil([&] {
          return monte_carlo(array, K, {.samples = samples, .seed = seed, .scale = scale}, threads);
        });
      },
      "plant"_a, "K"_a, "samples"_a = 1000, "seed"_a = 1, "scale"_a = 1.0, "threads"_a = 1,
      "monte_carlo of each member of the array at the same samples, pooled.");
}

}  // namespace

void bind_robust(nb::module_& m) {
  bind_monte_carlo(m);
  bind_musyn(m);
  bind_mussv(m);
  bind_robstab(m);
  bind_uncertain_models(m);
  bind_wcgain(m);
  bind_ucover(m);
  bind_model_arrays(m);
}

}  // namespace quell::python
