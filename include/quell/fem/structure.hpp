// Structure: a beam structure as a person describes it in a YAML file (docs/structure-format.md)
// — materials, sections, nodes, links meshed into elements, joints, supports, lumped masses,
// springs and named points. read_structure() parses and validates it; assemble() (fe_model.hpp)
// turns it into K, M and a DOF map.
//
//   const quell::fem::Structure s = quell::fem::read_structure("examples/two_link/structure.yaml");
//   const quell::fem::FeModel fe = quell::fem::assemble(s);
#pragma once

#include <Eigen/Core>
#include <array>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "quell/base/source_location.hpp"
#include "quell/fem/frame_element.hpp"
#include "quell/fem/section.hpp"

namespace quell::fem {

// Two stations of a link closer than this fraction of its length are the same point.
inline constexpr double kStationTolerance = 1e-9;

// Where an item was written in Structure::file.
using quell::SourceLocation;

// plane: a 2D frame in the global x–y plane, DOFs ux, uy, rz per node;
// space: a 3D frame, DOFs ux, uy, uz, rx, ry, rz per node.
enum class Dimension { plane, space };

struct Material {
  std::string name;
  double E = 0.0;              // Young's modulus [Pa]
  double rho = 0.0;            // density [kg/m³]
  double nu = 0.3;             // Poisson's ratio
  double G = 0.0;              // shear modulus [Pa], default E/(2(1+ν))
  double damping_ratio = 0.0;  // modal damping ratio ζ this material contributes
  SourceLocation where;
};

struct Section {
  std::string name;
  SectionProperties properties;
  SourceLocation where;
};

struct Node {
  std::string name;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  // [m]; z = 0 for a plane structure
  SourceLocation where;
  int frame = -1;  // the joint variable whose frame the node is given in (−1: global axes)
  Eigen::Vector3d local = Eigen::Vector3d::Zero();  // the coordinates in that frame [m]
};

// A straight member from node `from` to node `to`, meshed into `elements` elements (more if a
// station must fall on a node, see `stations`).
struct Link {
  std::string name;
  int from = -1, to = -1;  // indices into Structure::nodes
  int material = -1;       // index into Structure::materials
  int section = -1;        // index into Structure::sections
  int elements = 1;
  Eigen::Vector3d up = Eigen::Vector3d::UnitZ();  // 3D: direction of the section's local z
  BeamTheory theory = BeamTheory::euler_bernoulli;
  MassModel mass = MassModel::consistent;
  std::vector<double> stations;  // fractions in (0, 1) that must be mesh nodes, ascending
  SourceLocation where;
  // 3D: `up` in the frame of the `to` node (its Node::frame; global axes when −1), so that the
  // section turns with the frame at another pose (forward_kinematics.hpp).
  Eigen::Vector3d local_up = Eigen::Vector3d::UnitZ();
  // The part of the structure the link belongs to ("" for none): a mode with most of its kinetic
  // energy in one part's links is of that part's kind (quell/modal/mode_classification.hpp).
  std::string part;
};

// A point of the structure: a node, or a station along a link (fraction of its length).
// A station at 0 or 1 of a link is that link's end, which at a hinge carries the link's own
// rotation.
struct PointRef {
  int node = -1;          // ≥ 0 for a node (or a joint's node, or a link end resolved to it)
  int link = -1;          // ≥ 0 for a station along a link
  double fraction = 0.0;  // station along `link`, 0..1
};

// A revolute hinge at a node: the listed links get their own rotation about `axis` (a double
// node: translations shared, rotations independent), coupled to the node's rotation by a
// torsional spring `stiffness` and damper `damping` (both ≥ 0; 0 is a free hinge).
struct Joint {
  std::string name;
  int node = -1;
  bool revolute = false;                            // false: rigid joint (nothing released)
  std::vector<int> released;                        // links released at the node
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();  // 3D hinge axis (unit); plane: z
  double stiffness = 0.0;                           // [N·m/rad]
  double damping = 0.0;                             // [N·m·s/rad]
  SourceLocation where;
};

// DOF components: ux, uy, uz, rx, ry, rz (global axes).
enum class Component { ux = 0, uy, uz, rx, ry, rz };

// A support fixes the listed global components of a point (a node or link station).
struct Support {
  PointRef at;
  std::array<bool, 6> fixed{};  // indexed by Component
  SourceLocation where;
};

struct LumpedMass {
  PointRef at;
  double mass = 0.0;                                  // [kg]
  Eigen::Vector3d inertia = Eigen::Vector3d::Zero();  // rotary inertia about x, y, z [kg·m²]
  SourceLocation where;
};

// A DOF address `point:component`, e.g. `tip:uy`, `link1@L/6:rz`.
struct DofAddress {
  PointRef at;
  Component component = Component::ux;
};

// A linear spring on one DOF (to ground) or between two DOFs.
struct Spring {
  DofAddress a;
  std::optional<DofAddress> b;
  double stiffness = 0.0;  // [N/m] or [N·m/rad], > 0
  SourceLocation where;
};

struct NamedPoint {
  std::string name;
  PointRef at;
  SourceLocation where;
};

// A joint variable (`joint_variables:`): a revolute angle or a prismatic extension that places a
// frame of the kinematic chain (forward_kinematics.hpp). The frame of variable i at value q is
// T_parent · Trans(origin) · Rot(axis, q) (revolute) or T_parent · Trans(origin + q·axis)
// (prismatic), with origin and axis in the parent's frame (the global axes when parent = −1).
enum class JointVariableType { revolute, prismatic };

struct JointVariable {
  std::string name;
  JointVariableType type = JointVariableType::revolute;
  int parent = -1;  // index into Structure::joint_variables (declared before), −1: global axes
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();  // [m], in the parent's frame
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();   // unit, in the parent's frame
  double lower = 0.0, upper = 0.0;                   // the range [rad] or [m], lower ≤ upper
  double value = 0.0;  // the structure's pose: the value its node positions are placed at
  int joint = -1;      // revolute: the hinge (index into Structure::joints) whose axis it turns
  SourceLocation where;
};

// A prismatic (telescopic) joint: link `inner` slides inside link `outer` along their common
// axis (both drawn from their root to their tip, coaxial, the same direction). They overlap from
// the inner's root to the outer's tip, over a length that follows the extension, and are coupled
// at two bearings: the front one at the outer's tip, the rear one at the inner's root (each
// couples the point of one member to the coincident point of the other: the mesh gets a node
// there, at every pose). Per bearing: `translation` across the axis, `rotation` (tilt) about the
// two transverse axes, `torsion` about the axis (3D); the axial motion is free (a mechanism) or
// held at the rear bearing by the `drive` stiffness (a ball screw and its nut).
struct PrismaticJoint {
  std::string name;
  int outer = -1, inner = -1;  // indices into Structure::links
  double translation = 0.0;    // [N/m], > 0, each transverse direction, each bearing
  double rotation = 0.0;       // [N·m/rad], ≥ 0, tilt, each bearing
  double torsion = 0.0;        // [N·m/rad], ≥ 0, twist about the axis, each bearing (3D)
  double drive = 0.0;          // [N/m], ≥ 0, axial, at the rear bearing; 0: free (a mechanism)
  SourceLocation where;
};

struct Structure {
  std::string file;  // the file it was read from (for messages)
  Dimension dimension = Dimension::plane;
  std::vector<Material> materials;
  std::vector<Section> sections;
  std::vector<Node> nodes;
  std::vector<Link> links;
  std::vector<Joint> joints;
  std::vector<Support> supports;
  std::vector<LumpedMass> masses;
  std::vector<Spring> springs;
  std::vector<NamedPoint> points;  // user-declared names (`points:` section)
  int mechanisms = 0;              // declared number of rigid-body modes
  SourceLocation mechanisms_where;
  std::vector<JointVariable> joint_variables;  // the kinematic chain, parents first
  std::vector<PrismaticJoint> prismatic_joints;
  // 3D, `lateral_axis`: the direction out of the structure's plane of motion (an arm's vertical
  // plane) in global axes at the structure's pose; modes are then `lateral` or `vertical` by the
  // share of their kinetic energy along it (quell/modal/mode_classification.hpp). Zero when not
  // given. Written in the frame of joint variable `lateral_frame` (−1: global axes, fixed), as
  // `lateral_local`, it turns with that frame (an arm's plane yaws with its joint 1).
  Eigen::Vector3d lateral_axis = Eigen::Vector3d::Zero();
  int lateral_frame = -1;
  Eigen::Vector3d lateral_local = Eigen::Vector3d::Zero();
};

// Reads and validates a structure file. Throws quell::FileError with one message
// "FILE:LINE:COLUMN: FIELD: what is wrong" for a YAML syntax error, a missing or unknown key,
// an unknown name (naming the nearest valid one), a duplicate name, a zero-length link,
// non-positive E, ρ, A or I, or a link count < 1. Connectivity and constraint checks happen
// in assemble().
Structure read_structure(const std::filesystem::path& file);
// The same from text; `file` only names the source in messages.
Structure parse_structure(std::string_view text, std::string_view file = "<string>");

// Parses a point reference: a node, joint or declared point name, or `LINK@STATION` where
// STATION is `0`, `L`, `L/n`, `kL/n`, `xL` (a fraction of the length) or a plain number
// (distance from the link's first node in metres). Throws InvalidArgument naming the nearest
// valid name when the name is unknown.
PointRef parse_point(const Structure& s, std::string_view text);
// Parses `POINT:COMPONENT`; components ux, uy, rz in a plane structure, ux..rz in space.
DofAddress parse_dof_address(const Structure& s, std::string_view text);

// Component names ("ux", …) and the components a structure's nodes carry.
std::string_view component_name(Component c);
std::vector<Component> node_components(Dimension d);

// The mesh of a link: its node fractions along the link, 0 … 1. Uniform with link.elements
// elements when every station falls on a node; otherwise split at the stations, each part
// getting its rounded share of the elements (at least one).
std::vector<double> link_mesh(const Link& link);

}  // namespace quell::fem
