// Structures and their modal models: structure files and assembly (include/quell/fem/), modal
// analysis of K z = w^2 M z, modal tables, and the modal state-space model of thesis eqs. 3-32 to
// 3-35 (include/quell/modal/); configuration-dependent structures placed at a pose by forward
// kinematics (fem/forward_kinematics.hpp) and their modes tracked across poses by MAC
// (modal/mode_tracking.hpp). The package exposes them as quell.fem and quell.modal.
#include <nanobind/eigen/dense.h>
#include <nanobind/eigen/sparse.h>
#include <nanobind/stl/filesystem.h>
#include <nanobind/stl/map.h>
#include <nanobind/stl/string.h>
#include <nanobind/stl/string_view.h>
#include <nanobind/stl/vector.h>

#include <string_view>

#include "bindings.hpp"
#include "quell/base/error.hpp"
#include "quell/fem/fe_model.hpp"
#include "quell/fem/forward_kinematics.hpp"
#include "quell/fem/pose.hpp"
#include "quell/fem/structure.hpp"
#include "quell/modal/modal_analysis.hpp"
#include "quell/modal/modal_damping.hpp"
#include "quell/modal/modal_import.hpp"
#include "quell/modal/modal_model.hpp"
#include "quell/modal/modal_state_space.hpp"
#include "quell/modal/mode_tracking.hpp"
#include "quell/modal/plant_spec.hpp"

namespace quell::python {

using namespace nb::literals;

namespace {

EigenMethod parse_eigen_method(std::string_view method) {
  if (method == "automatic") return EigenMethod::automatic;
  if (method == "dense") return EigenMethod::dense;
  if (method == "sparse") return EigenMethod::sparse;
  throw InvalidArgument(fmt::format(
      "modal analysis: method must be 'automatic', 'dense' or 'sparse', got '{}'", method));
}

template <class Spec>
std::vector<Spec> parse_specs(const std::vector<std::string>& texts,
                              Spec (*parse)(std::string_view)) {
  std::vector<Spec> specs;
  specs.reserve(texts.size());
  for (const std::string& text : texts) specs.push_back(parse(text));
  return specs;
}

// One damping ratio for every mode, or one per mode.
ModalDamping damping_of(const Eigen::VectorXd& zeta) {
  return zeta.size() == 1 ? ModalDamping::uniform(zeta(0)) : ModalDamping::per_mode(zeta);
}

std::vector<std::string> names_of_nodes(const fem::Structure& s) {
  std::vector<std::string> names;
  for (const fem::Node& node : s.nodes) names.push_back(node.name);
  return names;
}

// The joint variables' names of a structure, in declaration order.
std::vector<std::string> joint_variable_names(const fem::Structure& s) {
  std::vector<std::string> names;
  for (const fem::JointVariable& variable : s.joint_variables) names.push_back(variable.name);
  return names;
}

void bind_poses(nb::module_& m) {
  nb::class_<fem::Pose>(m, "Pose", "Joint variable values: angles [rad], extensions [m].")
      .def_ro("values", &fem::Pose::values);
  m.def("parse_pose", &fem::parse_pose, "structure"_a, "text"_a,
        "A pose of the structure's joint variables from 'q2=30deg,q4=0.25' (angles with a deg "
        "suffix or in radians, extensions in metres; unnamed variables at 0). Raises "
        "InvalidArgument for an unknown name or a value outside the variable's range.");
  m.def("parse_pose_sweep", &fem::parse_pose_sweep, "structure"_a, "text"_a, "base"_a = fem::Pose{},
        "The poses of 'q3=0:15:90deg' (first:step:last) or 'q3=0,30deg' from the base pose.");
  m.def(
      "at_pose",
      [](const fem::Structure& s, const fem::Pose& pose) {
        return fem::structure_at_pose(s, pose);
      },
      "structure"_a, "pose"_a, nb::call_guard<nb::gil_scoped_release>(),
      "The structure with its nodes placed at the pose by forward kinematics (assemble it for "
      "K and M there).");
  m.def(
      "at_pose",
      [](const fem::Structure& s, std::string_view text) {
        return fem::structure_at_pose(s, fem::parse_pose(s, text));
      },
      "structure"_a, "pose"_a, nb::call_guard<nb::gil_scoped_release>(),
      "The structure at the pose 'q2=30deg,q4=0.25'.");

  nb::class_<TrackedPose>(m, "TrackedPose", "The tracked modes at one pose.")
      .def_ro("pose", &TrackedPose::pose)
      .def_ro("frequencies_hz", &TrackedPose::frequencies_hz, "tracked order")
      .def_ro("mac", &TrackedPose::mac, "with the same mode at the previous pose")
      .def_ro("order", &TrackedPose::order, "0-based place of each among this pose's modes");
  nb::class_<ModeTracking>(m, "ModeTracking", "Modes followed across poses by MAC.")
      .def_ro("rigid_modes", &ModeTracking::rigid_modes)
      .def_ro("poses", &ModeTracking::poses);
  m.def(
      "track_modes",
      [](const fem::Structure& s, const std::vector<fem::Pose>& poses, Eigen::Index modes) {
        return track_modes(s, poses, {.modes = modes});
      },
      "structure"_a, "poses"_a, "modes"_a = 10, nb::call_guard<nb::gil_scoped_release>(),
      "The lowest `modes` modes at each pose, each flexible mode paired with the mode of the "
      "next pose of largest MAC. Raises NumericalError naming the mode and the poses when a "
      "pairing falls below MAC 0.5 (take smaller steps).");
}

}  // namespace

void bind_structures(nb::module_& m) {
  nb::class_<fem::Structure>(m, "Structure",
                             "A beam structure read from a YAML file (docs/structure-format.md).")
      .def_ro("file", &fem::Structure::file)
      .def_prop_ro("node_names", &names_of_nodes)
      .def_prop_ro("dimension",
                   [](const fem::Structure& s) {
                     return s.dimension == fem::Dimension::plane ? "plane" : "space";
                   })
      .def_ro("mechanisms", &fem::Structure::mechanisms, "declared rigid-body modes")
      .def_prop_ro("joint_variables", &joint_variable_names,
                   "names of the joint variables (a pose gives their values)");
  m.def("read_structure", &fem::read_structure, "path"_a, nb::call_guard<nb::gil_scoped_release>(),
        "Reads and validates a structure file. Raises FileError 'FILE:LINE:COLUMN: FIELD: what "
        "is wrong' (a YAML error, a missing or unknown key or name, a zero-length link, ...).");

  nb::class_<fem::FeModel>(m, "FeModel", "An assembled structure: K, M, C (scipy.sparse), DOFs.")
      .def_ro("K", &fem::FeModel::K, "stiffness, n x n")
      .def_ro("M", &fem::FeModel::M, "mass, n x n, positive definite")
      .def_ro("C", &fem::FeModel::C, "damping of the joints' dampers, n x n")
      .def_prop_ro("dof_names", [](const fem::FeModel& fe) { return fe.dofs.names(); })
      .def_ro("rigid_modes", &fem::FeModel::rigid_modes, "n x r basis of the rigid motions");
  m.def(
      "assemble", [](const fem::Structure& s) { return fem::assemble(s); }, "structure"_a,
      nb::call_guard<nb::gil_scoped_release>(),
      "K, M, C of the frame elements, hinges, supports, masses and springs. Raises FileError "
      "for a disconnected structure or a mechanism count other than the declared one.");

  nb::class_<ModalSolution>(m, "ModalSolution", "Mass-normalized modes, lowest first.")
      .def_ro("omega", &ModalSolution::omega, "natural frequencies [rad/s], rigid ones 0")
      .def_ro("Z", &ModalSolution::Z, "n x modes, Z^T M Z = I")
      .def_ro("rigid_modes", &ModalSolution::rigid_modes)
      .def_ro("orthonormality_error", &ModalSolution::orthonormality_error);
  m.def(
      "modal_analysis",
      [](const fem::FeModel& fe, Eigen::Index modes, std::string_view method) {
        return modal_analysis(fe, {.modes = modes, .method = parse_eigen_method(method)});
      },
      "fe"_a, "modes"_a = 0, "method"_a = "automatic", nb::call_guard<nb::gil_scoped_release>(),
      "The lowest `modes` modes (0: all, dense) of K z = w^2 M z, with the structure's rigid-body "
      "motions as the first modes at w = 0. method 'dense' | 'sparse' (shift-invert Lanczos on "
      "a CHOLMOD factor) | 'automatic'. Raises InvalidArgument for modes > n or sparse without "
      "modes, NumericalError if M is not positive definite or Z^T M Z deviates from I.");

  nb::class_<ModalModel>(m, "ModalModel", "Natural frequencies and mode rows at named DOFs.")
      .def(nb::init<Eigen::VectorXd, std::vector<std::string>, Eigen::MatrixXd>(), "omega"_a,
           "dofs"_a, "rows"_a,
           "omega [rad/s] ascending (rigid modes exactly 0, first), dofs names, rows len(dofs) x "
           "len(omega) mass-normalized mode rows. Raises InvalidArgument naming the argument.")
      .def_prop_ro("omega", &ModalModel::omega)
      .def_prop_ro("dofs", &ModalModel::dofs)
      .def_prop_ro("rows", &ModalModel::rows)
      .def_prop_ro("rigid_modes", &ModalModel::rigid_modes);
  m.def(
      "modal_model",
      [](const ModalSolution& solution, const fem::FeModel& fe,
         const std::vector<std::string>& dofs) { return modal_model(solution, fe.dofs, dofs); },
      "solution"_a, "fe"_a, "dofs"_a, nb::call_guard<nb::gil_scoped_release>(),
      "The mode rows of `solution` at the named DOFs ('tip:uy', 'link1@L/6:rz', ...); raises "
      "InvalidArgument for an unknown DOF, naming the nearest valid one.");
  m.def(
      "read_modal_table",
      [](const std::filesystem::path& path, const std::vector<std::string>& dofs) {
        ModalTableOptions options;
        for (const std::string& text : dofs) options.dofs.push_back(parse_dof_source(text));
        return read_modal_table(path, options);
      },
      "path"_a, "dofs"_a = std::vector<std::string>(), nb::call_guard<nb::gil_scoped_release>(),
      "A modal table (CSV: omega_rad_s or f_hz, mode-row columns; docs/modal-import.md). dofs: "
      "'NAME=COLUMN' or 'COLUMN' (empty: every column). Raises FileError 'FILE:LINE: ...'.");

  m.def(
      "modal_table_rows",
      [](const ModalModel& imported, const std::vector<std::string>& dofs, Eigen::Index modes) {
        return modal_model(imported, dofs, modes);
      },
      "imported"_a, "dofs"_a, "modes"_a = 0, nb::call_guard<nb::gil_scoped_release>(),
      "The rows of an imported ModalModel at `dofs` for its lowest `modes` modes (0: all).");

  nb::class_<ModalPlant>(m, "ModalPlant", "A modal state-space model and its rigid/base states.")
      .def_ro("sys", &ModalPlant::sys, "states [q1, q1_dot, ...], input groups control/disturbance")
      .def_ro("rigid_modes", &ModalPlant::rigid_modes)
      .def_ro("base_states", &ModalPlant::base_states);
  m.def(
      "modal_state_space",
      [](const ModalModel& modal, const std::vector<std::string>& inputs,
         const std::vector<std::string>& outputs, const Eigen::VectorXd& zeta) {
        return modal_state_space(modal, parse_specs<InputSpec>(inputs, &parse_input_spec),
                                 parse_specs<OutputSpec>(outputs, &parse_output_spec),
                                 damping_of(zeta));
      },
      "modal"_a, "inputs"_a, "outputs"_a, "zeta"_a, nb::call_guard<nb::gil_scoped_release>(),
      "The modal state-space model of thesis eqs. 3-32 to 3-35: inputs like 'u=tip:uy', "
      "'tau=torque(a:rz,b:rz)', 'base(uy):disturbance'; outputs like 'y=tip:uy:acc'; zeta one "
      "damping ratio for all modes or one per mode. Raises InvalidArgument naming the spec.");
  bind_poses(m);
}

}  // namespace quell::python
