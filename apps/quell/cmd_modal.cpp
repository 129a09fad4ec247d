// quell modal STRUCTURE.yaml: natural frequencies and mass-normalized mode rows of a structure;
// quell fe export STRUCTURE.yaml -o DIR: its K and M (Matrix Market) and DOF map.
#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <memory>
#include <numbers>
#include <sstream>
#include <vector>

#include "commands.hpp"
#include "quell/base/error.hpp"
#include "quell/fem/fe_model.hpp"
#include "quell/fem/matrix_market.hpp"
#include "quell/fem/pose.hpp"
#include "quell/fem/structure.hpp"
#include "quell/io/atomic_file.hpp"
#include "quell/io/json_value.hpp"
#include "quell/modal/convergence.hpp"
#include "quell/modal/modal_analysis.hpp"
#include "quell/modal/modal_import.hpp"
#include "quell/modal/mode_classification.hpp"
#include "quell/modal/mode_tracking.hpp"
#include "quell/report/plots.hpp"
#include "quell/study/model_spec.hpp"

namespace quell::cli {
namespace {

struct ModalCommandOptions {
  std::string structure;
  Eigen::Index modes = 10;
  std::vector<std::string> dofs;
  std::vector<int> convergence;
  std::string pose;
  std::string poses;        // NAME=START:STEP:STOP: mode tracking across the sweep
  std::string free_joints;  // as study::ModelSpec::free_joints
  std::string plot;         // --poses: the modal map as an SVG (and its CSV beside it)
  bool json = false;
};

struct ImportOptions {
  std::string file;
  std::vector<std::string> dofs;
  Eigen::Index modes = 0;
  double rigid_tolerance = 0.0;
  bool json = false;
};

struct ExportOptions {
  std::string structure;
  std::string directory;
};

// Default master DOFs: the translations and the in-plane rotation of every node and named point.
std::vector<std::string> default_dofs(const fem::Structure& structure) {
  const std::vector<std::string> components = structure.dimension == fem::Dimension::plane
                                                  ? std::vector<std::string>{"ux", "uy", "rz"}
                                                  : std::vector<std::string>{"ux", "uy", "uz"};
  std::vector<std::string> names;
  for (const auto& node : structure.nodes) names.push_back(node.name);
  for (const auto& point : structure.points) names.push_back(point.name);
  std::vector<std::string> dofs;
  for (const auto& name : names)
    for (const auto& component : components) dofs.push_back(name + ":" + component);
  return dofs;
}

void run_convergence(const fem::Structure& structure, const ModalCommandOptions& options) {
  const ConvergenceStudy study = convergence_study(structure, options.convergence, options.modes);
  if (!options.json) return fmt::print("{}", format_convergence_table(study));
  print_json({{"elements", study.elements},
              {"frequencies_hz", json_matrix(study.frequencies_hz)},
              {"change_index", json_matrix(study.change_index)}});
}

// One row per mode: number, frequency, kind, then the mode rows, each under its DOF name.
void print_modes(const ModalModel& model, const std::vector<std::string_view>& kinds) {
  fmt::print("{} modes ({} rigid)\n{:>4} {:>12} {:>12}", model.modes(), model.rigid_modes(), "mode",
             "f [Hz]", "kind");
  std::vector<std::size_t> widths;
  for (const auto& dof : model.dofs()) {
    widths.push_back(std::max<std::size_t>(12, dof.size()));
    fmt::print(" {:>{}}", dof, widths.back());
  }
  const Vector f_hz = model.frequencies_hz();
  for (Eigen::Index k = 0; k < model.modes(); ++k) {
    fmt::print("\n{:>4} {:>12.6g} {:>12}", k + 1, f_hz(k), kinds[std::size_t(k)]);
    for (std::size_t i = 0; i < widths.size(); ++i)
      fmt::print(" {:>{}.5g}", model.rows()(Eigen::Index(i), k), widths[i]);
  }
  fmt::print("\n");
}

// The modes as text (a table) or as one JSON object: {"frequencies_hz", "rigid_modes", "modes"}.
void report_modes(const ModalModel& model, const std::vector<std::string_view>& kinds, bool json) {
  if (!json) return print_modes(model, kinds);
  const Vector f_hz = model.frequencies_hz();
  nlohmann::json list = nlohmann::json::array();
  for (Eigen::Index k = 0; k < model.modes(); ++k) {
    nlohmann::json rows = nlohmann::json::object();
    for (std::size_t i = 0; i < model.dofs().size(); ++i)
      rows[model.dofs()[i]] = json_number(model.rows()(Eigen::Index(i), k));
    list.push_back(
        {{"f_hz", json_number(f_hz(k))}, {"kind", kinds[std::size_t(k)]}, {"rows", rows}});
  }
  print_json({{"frequencies_hz", json_vector(f_hz)},
              {"rigid_modes", model.rigid_modes()},
              {"modes", list}});
}

// The modal map of a sweep: each tracked flexible mode's frequency against the swept variable
// (degrees for an angle), as an SVG with its CSV beside it (report::line_figure).
void plot_tracking(const fem::Structure& structure, const ModeTracking& tracking,
                   const std::string& sweep, const std::filesystem::path& svg) {
  const std::string name = sweep.substr(0, sweep.find('='));
  const auto variable =
      std::find_if(structure.joint_variables.begin(), structure.joint_variables.end(),
                   [&](const fem::JointVariable& v) { return v.name == name; });
  const bool angle = variable->type == fem::JointVariableType::revolute;
  Vector x(Eigen::Index(tracking.poses.size()));
  for (std::size_t k = 0; k < tracking.poses.size(); ++k)
    x(Eigen::Index(k)) =
        tracking.poses[k].pose.values.at(name) * (angle ? 180.0 / std::numbers::pi : 1.0);
  std::vector<report::Curve> curves;
  for (Eigen::Index j = tracking.rigid_modes; j < tracking.poses.front().frequencies_hz.size();
       ++j) {
    Vector f(x.size());
    for (std::size_t k = 0; k < tracking.poses.size(); ++k)
      f(Eigen::Index(k)) = tracking.poses[k].frequencies_hz(j);
    curves.push_back({fmt::format("mode {}", j + 1), f});
  }
  std::filesystem::path csv = svg;
  csv.replace_extension(".csv");
  report::line_figure(x, curves,
                      {.x = fmt::format("{} [{}]", name, angle ? "deg" : "m"),
                       .y = "f [Hz] (modes tracked by MAC)",
                       .style = "linespoints"},
                      csv, svg);
}

// The modes tracked by MAC across a sweep of one joint variable: per pose the tracked modes'
// frequencies, the MAC of each pairing and each mode's place in ascending order (1-based).
void run_tracking(const fem::Structure& structure, const ModalCommandOptions& options) {
  const fem::Pose base =
      options.pose.empty() ? fem::Pose{} : fem::parse_pose(structure, options.pose);
  const ModeTracking tracking = track_modes(
      structure, fem::parse_pose_sweep(structure, options.poses, base), {.modes = options.modes});
  if (!options.plot.empty()) plot_tracking(structure, tracking, options.poses, options.plot);
  if (options.json) {
    nlohmann::json poses = nlohmann::json::array();
    for (const TrackedPose& p : tracking.poses) {
      nlohmann::json values = nlohmann::json::object();
      for (const auto& [name, value] : p.pose.values) values[name] = json_number(value);
      std::vector<int> order;
      for (const int i : p.order) order.push_back(i + 1);
      poses.push_back({{"pose", values},
                       {"frequencies_hz", json_vector(p.frequencies_hz)},
                       {"mac", json_vector(p.mac)},
                       {"order", order}});
    }
    return print_json({{"rigid_modes", tracking.rigid_modes}, {"poses", poses}});
  }
  fmt::print(
      "modes tracked by MAC ({} rigid): frequencies [Hz], the mode's number at the pose "
      "in ()\n",
      tracking.rigid_modes);
  for (const TrackedPose& p : tracking.poses) {
    fmt::print("{}:", fem::format_pose(structure, p.pose));
    for (Eigen::Index j = 0; j < p.frequencies_hz.size(); ++j)
      fmt::print(" {:.6g} ({})", p.frequencies_hz(j), p.order[std::size_t(j)] + 1);
    fmt::print("\n");
  }
}

void run_modal(const ModalCommandOptions& options) {
  require(!options.structure.empty(),
          "modal: a STRUCTURE file is required (or: modal import FILE)");
  if (!options.poses.empty())
    return run_tracking(
        study::model_structure({.source = options.structure, .free_joints = options.free_joints}),
        options);
  const fem::Structure structure = study::model_structure(
      {.source = options.structure, .pose = options.pose, .free_joints = options.free_joints});
  if (!options.convergence.empty()) return run_convergence(structure, options);
  const fem::FeModel fe = fem::assemble(structure);
  const Eigen::Index modes = std::min<Eigen::Index>(options.modes, fe.dofs.size());
  const ModalSolution solution = modal_analysis(fe, {.modes = modes});
  const ModalModel model =
      modal_model(solution, fe.dofs, options.dofs.empty() ? default_dofs(structure) : options.dofs);
  const std::vector<ModeClass> classes =
      classify_modes(fe, solution, vertical_axis(structure.dimension));
  std::vector<std::string_view> kinds;
  for (const ModeClass& c : classes) kinds.push_back(mode_kind_name(c));
  report_modes(model, kinds, options.json);
}

// An imported table has no element data to classify its modes by: rigid or "unclassified".
void run_import(const ImportOptions& options) {
  std::vector<DofSource> dofs;
  for (const auto& text : options.dofs) dofs.push_back(parse_dof_source(text));
  const std::filesystem::path file = options.file;
  const ModalModel imported =
      file.extension() == ".dat"
          ? read_calculix_dat(file, {.dofs = dofs, .rigid_tolerance = options.rigid_tolerance})
          : read_modal_table(file, {.dofs = dofs});
  const ModalModel model = modal_model(imported, imported.dofs(), options.modes);
  std::vector<std::string_view> kinds;
  for (Eigen::Index k = 0; k < model.modes(); ++k)
    kinds.push_back(k < model.rigid_modes() ? "rigid" : "unclassified");
  report_modes(model, kinds, options.json);
}

void write_text(const std::filesystem::path& path,
                const std::function<void(std::ostream&)>& write) {
  write_atomically(path, [&](const std::filesystem::path& temporary) {
    std::ofstream out(temporary);
    write(out);
    out.close();
    require<FileError>(bool(out), "{}: cannot write", path.string());
  });
}

void run_export(const ExportOptions& options) {
  const fem::FeModel fe = fem::assemble(fem::read_structure(options.structure));
  const std::filesystem::path dir = options.directory;
  std::error_code error;
  std::filesystem::create_directories(dir, error);
  require<FileError>(!error, "{}: cannot create the output directory ({})", dir.string(),
                     error.message());
  write_text(dir / "K.mtx", [&](std::ostream& out) { fem::write_matrix_market(out, fe.K); });
  write_text(dir / "M.mtx", [&](std::ostream& out) { fem::write_matrix_market(out, fe.M); });
  write_text(dir / "dofs.txt", [&](std::ostream& out) { fem::write_dof_names(out, fe.dofs); });
  fmt::print(stderr, "fe export: {} DOFs, {} nonzeros in K, written to {}\n", fe.dofs.size(),
             fe.K.nonZeros(), dir.string());
}

}  // namespace

void add_modal_commands(CLI::App& app) {
  auto options = std::make_shared<ModalCommandOptions>();
  CLI::App* modal = app.add_subcommand("modal", "natural frequencies and mode rows of a structure");
  modal->add_option("STRUCTURE", options->structure, "structure file (.yaml)");
  modal->add_option("--modes", options->modes, "number of lowest modes (rigid included)")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  modal
      ->add_option("--dofs", options->dofs,
                   "master DOFs, e.g. tip:uy,joint1:rz (default: the named points)")
      ->delimiter(',');
  modal
      ->add_option("--convergence", options->convergence,
                   "elements per link to compare, e.g. 3,6,9,42,100: prints the convergence table")
      ->delimiter(',')
      ->check(CLI::PositiveNumber);
  modal->add_option("--pose", options->pose,
                    "joint values NAME=VALUE,... (angles in rad or with deg, extensions in m), "
                    "e.g. q2=30deg,q4=0.25");
  modal->add_option("--free-joints", options->free_joints,
                    "the joint variables whose hinges are free, e.g. q2,q3 (the others locked); "
                    "none: all locked");
  modal
      ->add_option("--poses", options->poses,
                   "NAME=START:STEP:STOP, e.g. q3=0:15:90deg: the modes tracked by MAC across the "
                   "poses (the others at --pose)")
      ->excludes("--convergence");
  modal
      ->add_option("--plot", options->plot,
                   "with --poses: the modal map (frequency against the swept variable) as an SVG, "
                   "its data as a CSV beside it")
      ->needs("--poses");
  modal->add_flag("--json", options->json, "print the result as one JSON object");
  auto import_options = std::make_shared<ImportOptions>();
  CLI::App* import = modal->add_subcommand(
      "import", "modes of an external FEA: a CSV modal table or a CalculiX .dat file");
  import->add_option("FILE", import_options->file, "modal table (.csv) or CalculiX output (.dat)")
      ->required();
  import
      ->add_option("--dofs", import_options->dofs,
                   "NAME=SOURCE,...: SOURCE a CSV column or 'node N dof D' (CalculiX)")
      ->delimiter(',');
  import->add_option("--modes", import_options->modes, "the lowest modes to keep (0: all)");
  import->add_option("--rigid-tolerance", import_options->rigid_tolerance,
                     "CalculiX: frequencies below this [rad/s] are rigid-body modes (0)");
  import->add_flag("--json", import_options->json, "print the result as one JSON object");
  import->callback([import_options] { run_import(*import_options);
});
modal->callback([options, modal, import] {
  if (import->parsed()) return;
  run_modal(*options);
});

auto export_options = std::make_shared<ExportOptions>();
CLI::App* fe = app.add_subcommand("fe", "finite-element model operations");
fe->require_subcommand(1);
CLI::App* fe_export =
    fe->add_subcommand("export", "write K.mtx, M.mtx (Matrix Market) and dofs.txt");
fe_export->add_option("STRUCTURE", export_options->structure, "structure file (.yaml)")->required();
fe_export->add_option("-o,--output", export_options->directory, "output directory")->required();
fe_export->callback([export_options] { run_export(*export_options); });
}  // namespace quell::cli

}  // namespace quell::cli
