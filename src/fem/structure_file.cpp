// Reader of the YAML structure file (docs/structure-format.md), with yaml-cpp. Every error is a
// quell::FileError "FILE:LINE:COLUMN: FIELD: message"; yaml-cpp's Mark gives line and column.
#include <fmt/format.h>
#include <fmt/ranges.h>
#include <yaml-cpp/yaml.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <map>
#include <string_view>
#include <unordered_map>
#include <unordered_set>

#include "fem/prismatic_joint.hpp"
#include "quell/base/error.hpp"
#include "quell/fem/forward_kinematics.hpp"
#include "quell/fem/pose.hpp"
#include "quell/fem/structure.hpp"
#include "quell/yaml/nearest_name.hpp"
#include "quell/yaml/yaml_reader.hpp"

namespace quell::fem {
namespace {

// Two nodes closer than this (relative to the structure's size) make a zero-length link.
constexpr double kZeroLength = 1e-12;

template <class Items>
int index_of(const Items& items, std::string_view name) {
  const auto it =
      std::find_if(items.begin(), items.end(), [&](const auto& i) { return i.name == name; });
  return it == items.end() ? -1 : int(it - items.begin());
}

template <class Items>
std::vector<std::string> names_of(const Items& items) {
  std::vector<std::string> names;
  for (const auto& i : items) names.push_back(i.name);
  return names;
}

// Positions of items by name (a structure may have 10⁴ nodes, each link naming two); the items
// must outlive it.
using NameIndex = std::unordered_map<std::string_view, int>;
template <class Items>
NameIndex name_index(const Items& items) {
  NameIndex index;
  for (std::size_t i = 0; i < items.size(); ++i) index.emplace(items[i].name, int(i));
  return index;
}

// Looks `n`'s value up by name in `items` (through `index` if given); fails with the nearest
// valid name.
template <class Items>
int lookup(const YamlReader& r, const Items& items, const YAML::Node& n, std::string_view field,
           std::string_view kind, const NameIndex* index = nullptr) {
  const std::string name = r.scalar(n, field);
  int i = -1;
  if (!index)
    i = index_of(items, name);
  else if (const auto it = index->find(name); it != index->end())
    i = it->second;
  if (i < 0)
    r.fail(n, field,
           fmt::format("unknown {} '{}'{}", kind, name, suggestion(name, names_of(items))));
  return i;
}

// Iterates a map section `key` of the root: f(name, value node, field path).
// Names of supports may be link stations (`link1@L/2`); other names are plain.
template <class F>
void for_each_entry(const YamlReader& r, const YAML::Node& root, const char* key, F&& f,
                    bool stations = false) {
  const YAML::Node section = root[key];
  if (!section) return;
  if (!section.IsMap()) r.fail(section, key, "expected a map of name: definition");
  std::unordered_set<std::string> seen;
  for (const auto& kv : section) {
    const std::string name = kv.first.Scalar();
    const std::string field = fmt::format("{}.{}", key, name);
    if (name.empty() || name.find_first_of(stations ? ": " : "@: ") != std::string::npos)
      r.fail(kv.first, field, "a name must be non-empty without '@', ':' or spaces");
    if (!seen.insert(name).second)
      r.fail(kv.first, field, fmt::format("duplicate name '{}'", name));
    f(name, kv.second, field, source_location(kv.first));
  }
}

Material read_material(const YamlReader& r, const std::string& name, const YAML::Node& n,
                       const std::string& field, SourceLocation where) {
  r.only_keys(n, field, {"E", "rho", "nu", "G", "damping"});
  Material m;
  m.name = name;
  m.where = where;
  m.E = r.positive(r.required(n, "E", field), field + ".E");
  m.rho = r.positive(r.required(n, "rho", field), field + ".rho");
  if (n["nu"]) {
    m.nu = r.number(n["nu"], field + ".nu");
    if (!(m.nu > -1.0 && m.nu < 0.5))
      r.fail(n["nu"], field + ".nu", fmt::format("must be in (-1, 0.5), found {}", m.nu));
  }
  m.G = n["G"] ? r.positive(n["G"], field + ".G") : m.E / (2.0 * (1.0 + m.nu));
  if (n["damping"]) m.damping_ratio = r.non_negative(n["damping"], field + ".damping");
  return m;
}

SectionProperties direct_section(const YamlReader& r, const YAML::Node& n, const std::string& field,
                                 Dimension d) {
  SectionProperties s;
  s.A = r.positive(r.required(n, "A", field), field + ".A");
  if (d == Dimension::plane) {
    if (n["I"] && n["Iy"]) r.fail(n["I"], field + ".I", "give either I or Iy, not both");
    const YAML::Node I = n["I"] ? n["I"] : r.required(n, "Iy", field);
    s.Iy = r.positive(I, field + (n["I"] ? ".I" : ".Iy"));
    s.Iz = n["Iz"] ? r.positive(n["Iz"], field + ".Iz") : s.Iy;
    s.J = n["J"] ? r.positive(n["J"], field + ".J") : s.Iy + s.Iz;
  } else {
    s.Iy = r.positive(r.required(n, "Iy", field), field + ".Iy");
    s.Iz = r.positive(r.required(n, "Iz", field), field + ".Iz");
    s.J = r.positive(r.required(n, "J", field), field + ".J");
  }
  if (n["kappa_y"]) s.kappa_y = r.positive(n["kappa_y"], field + ".kappa_y");
  if (n["kappa_z"]) s.kappa_z = r.positive(n["kappa_z"], field + ".kappa_z");
  return s;
}

Section read_section(const YamlReader& r, const std::string& name, const YAML::Node& n,
                     const std::string& field, SourceLocation where, Dimension d) {
  if (!n.IsMap()) r.fail(n, field, "expected a map with 'shape' or A/I/J");
  const std::string shape = n["shape"] ? r.scalar(n["shape"], field + ".shape") : "direct";
  // ν for the shear coefficients: the Timoshenko option re-reads it per material, here 0.3.
  constexpr double kSectionNu = 0.3;
  auto dim = [&](const char* key) {
    return r.positive(r.required(n, key, field), field + "." + key);
  };
  Section s;
  s.name = name;
  s.where = where;
  try {
    if (shape == "rectangle") {
      r.only_keys(n, field, {"shape", "width", "height"});
      s.properties = rectangle_section(dim("width"), dim("height"), kSectionNu);
    } else if (shape == "circle") {
      r.only_keys(n, field, {"shape", "diameter"});
      s.properties = circle_section(dim("diameter"), kSectionNu);
    } else if (shape == "tube") {
      r.only_keys(n, field, {"shape", "diameter", "thickness"});
      s.properties = tube_section(dim("diameter"), dim("thickness"), kSectionNu);
    } else if (shape == "channel") {
      r.only_keys(n, field, {"shape", "height", "width", "web_thickness", "flange_thickness"});
      s.properties = channel_section(dim("height"), dim("width"), dim("web_thickness"),
                                     dim("flange_thickness"));
    } else if (shape == "direct") {
      r.only_keys(n, field, {"shape", "A", "I", "Iy", "Iz", "J", "kappa_y", "kappa_z"});
      s.properties = direct_section(r, n, field, d);
    } else {
      r.fail(n["shape"], field + ".shape",
             fmt::format("unknown shape '{}'{}", shape,
                         suggestion(shape, {"rectangle", "circle", "tube", "channel", "direct"})));
    }
  } catch (const InvalidArgument& e) {
    r.fail(n, field, e.what());
  }
  return s;
}

// A joint value (parse_joint_value) of a YAML scalar.
double joint_value(const YamlReader& r, const YAML::Node& n, JointVariableType type,
                   const std::string& field) {
  try {
    return parse_joint_value(r.scalar(n, field), type, field);
  } catch (const InvalidArgument& e) {
    r.fail(n, field, e.what());
  }
}

// A unit direction of `coordinates` numbers (non-zero).
Eigen::Vector3d unit_vector(const YamlReader& r, const YAML::Node& n, const std::string& field,
                            std::size_t coordinates) {
  const Eigen::Vector3d v = r.vector(n, field, coordinates);
  if (v.norm() == 0.0) r.fail(n, field, "must be non-zero");
  return v.normalized();
}

JointVariable read_joint_variable(const YamlReader& r, const Structure& s, const std::string& name,
                                  const YAML::Node& n, const std::string& field,
                                  SourceLocation where) {
  r.only_keys(n, field, {"type", "parent", "origin", "axis", "range", "value", "joint"});
  JointVariable v;
  v.name = name;
  v.where = where;
  const std::string type = r.scalar(r.required(n, "type", field), field + ".type");
  if (type == "prismatic")
    v.type = JointVariableType::prismatic;
  else if (type != "revolute")
    r.fail(n["type"], field + ".type",
           fmt::format("unknown joint variable type '{}'{}", type,
                       suggestion(type, {"revolute", "prismatic"})));
  if (n["parent"])
    v.parent = lookup(r, s.joint_variables, n["parent"], field + ".parent", "joint variable");
  const std::size_t coordinates = s.dimension == Dimension::plane ? 2 : 3;
  if (n["origin"]) v.origin = r.vector(n["origin"], field + ".origin", coordinates);
  if (s.dimension == Dimension::plane && v.type == JointVariableType::revolute && n["axis"])
    r.fail(n["axis"], field + ".axis", "a plane structure's revolute joints turn about z");
  if (v.type == JointVariableType::prismatic || n["axis"])
    v.axis = unit_vector(r, r.required(n, "axis", field), field + ".axis", coordinates);
  const YAML::Node range = r.required(n, "range", field);
  if (!range.IsSequence() || range.size() != 2)
    r.fail(range, field + ".range", "expected [lower, upper]");
  v.lower = joint_value(r, range[0], v.type, field + ".range");
  v.upper = joint_value(r, range[1], v.type, field + ".range");
  if (v.lower > v.upper)
    r.fail(range, field + ".range",
           fmt::format("lower {} is above upper {}", format_joint_value(v.type, v.lower),
                       format_joint_value(v.type, v.upper)));
  if (n["value"]) v.value = joint_value(r, n["value"], v.type, field + ".value");
  if (v.value < v.lower || v.value > v.upper)
    r.fail(n["value"] ? n["value"] : range, field + ".value",
           fmt::format("{} is outside the range [{}, {}]{}", format_joint_value(v.type, v.value),
                       format_joint_value(v.type, v.lower), format_joint_value(v.type, v.upper),
                       n["value"] ? "" : " (give the structure's value)"));
  return v;
}

// A node: `[x, y(, z)]` in global axes or `{frame: VARIABLE, at: [x, y(, z)]}` in the frame of a
// joint variable at the structure's pose (`frames`).
Node read_node(const YamlReader& r, const Structure& s,
               const std::vector<Eigen::Isometry3d>& frames, const std::string& name,
               const YAML::Node& n, const std::string& field, SourceLocation where) {
  const std::size_t coordinates = s.dimension == Dimension::plane ? 2 : 3;
  Node node{name, {}, where};
  if (!n.IsMap()) {
    node.position = r.vector(n, field, coordinates);
    node.local = node.position;
    return node;
  }
  r.only_keys(n, field, {"frame", "at"});
  node.frame = lookup(r, s.joint_variables, r.required(n, "frame", field), field + ".frame",
                      "joint variable");
  node.local = r.vector(r.required(n, "at", field), field + ".at", coordinates);
  node.position = frames[std::size_t(node.frame)] * node.local;
  return node;
}

// `lateral_axis`: `[x, y, z]` in global axes (fixed) or `{frame: VARIABLE, axis: [x, y, z]}` in
// the frame of a joint variable at the structure's pose (`frames`), turning with it.
void read_lateral_axis(const YamlReader& r, const YAML::Node& n,
                       const std::vector<Eigen::Isometry3d>& frames, Structure& s) {
  const std::string field = "lateral_axis";
  if (s.dimension == Dimension::plane) r.fail(n, field, "a plane structure has no lateral axis");
  if (!n.IsMap()) {
    s.lateral_axis = unit_vector(r, n, field, 3);
    s.lateral_local = s.lateral_axis;
    return;
  }
  r.only_keys(n, field, {"frame", "axis"});
  s.lateral_frame = lookup(r, s.joint_variables, r.required(n, "frame", field), field + ".frame",
                           "joint variable");
  s.lateral_local = unit_vector(r, r.required(n, "axis", field), field + ".axis", 3);
  s.lateral_axis = frames[std::size_t(s.lateral_frame)].linear() * s.lateral_local;
}

// What the links need of s.nodes, found once: their index by name, the structure's size and the
// rotation of each joint variable's frame at the structure's pose.
struct NodeTable {
  NameIndex names;
  double size = 0.0;  // max |position| [m]
  std::vector<Eigen::Matrix3d> rotations;
};

NodeTable node_table(const Structure& s, const std::vector<Eigen::Isometry3d>& frames) {
  NodeTable t{name_index(s.nodes)};
  for (const Node& node : s.nodes) t.size = std::max(t.size, node.position.norm());
  for (const Eigen::Isometry3d& frame : frames) t.rotations.emplace_back(frame.linear());
  return t;
}

Link read_link(const YamlReader& r, const Structure& s, const NodeTable& nodes,
               const std::string& name, const YAML::Node& n, const std::string& field,
               SourceLocation where) {
  r.only_keys(n, field,
              {"from", "to", "material", "section", "elements", "up", "theory", "mass", "part"});
  Link l;
  l.name = name;
  l.where = where;
  l.from = lookup(r, s.nodes, r.required(n, "from", field), field + ".from", "node", &nodes.names);
  l.to = lookup(r, s.nodes, r.required(n, "to", field), field + ".to", "node", &nodes.names);
  l.material =
      lookup(r, s.materials, r.required(n, "material", field), field + ".material", "material");
  l.section = lookup(r, s.sections, r.required(n, "section", field), field + ".section", "section");
  l.elements = r.count(r.required(n, "elements", field), field + ".elements");
  const Eigen::Vector3d axis =
      s.nodes[std::size_t(l.to)].position - s.nodes[std::size_t(l.from)].position;
  if (axis.norm() <= kZeroLength * std::max(nodes.size, 1.0))
    r.fail(n, field,
           fmt::format("zero length: nodes '{}' and '{}' coincide",
                       s.nodes[std::size_t(l.from)].name, s.nodes[std::size_t(l.to)].name));
  // `up` is written in the frame of the `to` node (global axes for a node without a frame).
  const int frame = s.nodes[std::size_t(l.to)].frame;
  const Eigen::Matrix3d R =
      frame < 0 ? Eigen::Matrix3d::Identity() : nodes.rotations[std::size_t(frame)];
  if (n["up"]) {
    l.up = R * r.vector(n["up"], field + ".up", 3);
    if (l.up.cross(axis.normalized()).norm() < 1e-6)
      r.fail(n["up"], field + ".up", "must not be parallel to the link");
  } else if (Eigen::Vector3d::UnitZ().cross(axis.normalized()).norm() < 1e-6) {
    l.up = Eigen::Vector3d::UnitY();
  }
  l.local_up = R.transpose() * l.up;
  if (n["theory"]) {
    const std::string t = r.scalar(n["theory"], field + ".theory");
    if (t == "timoshenko")
      l.theory = BeamTheory::timoshenko;
    else if (t != "euler_bernoulli")
      r.fail(n["theory"], field + ".theory",
             fmt::format("unknown theory '{}'{}", t,
                         suggestion(t, {"euler_bernoulli", "timoshenko"})));
  }
  if (n["part"]) {
    l.part = r.scalar(n["part"], field + ".part");
    if (l.part.empty() || l.part.find_first_of("@: ") != std::string::npos)
      r.fail(n["part"], field + ".part",
             "a part's name must be non-empty without '@', ':' or spaces");
  }
  if (n["mass"]) {
    const std::string m = r.scalar(n["mass"], field + ".mass");
    if (m == "lumped")
      l.mass = MassModel::lumped;
    else if (m != "consistent")
      r.fail(n["mass"], field + ".mass",
             fmt::format("unknown mass model '{}'{}", m, suggestion(m, {"consistent", "lumped"})));
  }
  return l;
}

// A point reference; a station along a link becomes one of the link's mesh stations.
PointRef read_point(const YamlReader& r, Structure& s, const std::string& text,
                    SourceLocation where, const std::string& field) {
  PointRef p;
  try {
    p = parse_point(s, text);
  } catch (const InvalidArgument& e) {
    r.fail(where, field, e.what());
  }
  if (p.node < 0) {
    std::vector<double>& st = s.links[std::size_t(p.link)].stations;
    st.insert(std::upper_bound(st.begin(), st.end(), p.fraction), p.fraction);
  }
  return p;
}

PointRef read_point(const YamlReader& r, Structure& s, const YAML::Node& n,
                    const std::string& field) {
  return read_point(r, s, r.scalar(n, field), source_location(n), field);
}

DofAddress read_address(const YamlReader& r, Structure& s, const YAML::Node& n,
                        const std::string& field) {
  const std::string text = r.scalar(n, field);
  DofAddress a;
  try {
    a = parse_dof_address(s, text);
  } catch (const InvalidArgument& e) {
    r.fail(n, field, e.what());
  }
  a.at = read_point(r, s, text.substr(0, text.rfind(':')), source_location(n), field);
  return a;
}

Component read_component(const YamlReader& r, const Structure& s, const YAML::Node& n,
                         const std::string& field) {
  const std::string name = r.scalar(n, field);
  std::vector<std::string> valid;
  for (Component c : node_components(s.dimension)) {
    if (component_name(c) == name) return c;
    valid.emplace_back(component_name(c));
  }
  r.fail(n, field, fmt::format("unknown component '{}'{}", name, suggestion(name, valid)));
}

Joint read_joint(const YamlReader& r, Structure& s, const std::string& name, const YAML::Node& n,
                 const std::string& field, SourceLocation where) {
  r.only_keys(n, field, {"type", "node", "release", "axis", "stiffness", "damping"});
  Joint j;
  j.name = name;
  j.where = where;
  j.node = lookup(r, s.nodes, r.required(n, "node", field), field + ".node", "node");
  const std::string type = r.scalar(r.required(n, "type", field), field + ".type");
  if (type != "rigid" && type != "revolute")
    r.fail(n["type"], field + ".type",
           fmt::format("unknown joint type '{}'{}", type,
                       suggestion(type, {"rigid", "revolute", "prismatic"})));
  j.revolute = type == "revolute";
  std::vector<int> at_node;
  for (std::size_t l = 0; l < s.links.size(); ++l)
    if (s.links[l].from == j.node || s.links[l].to == j.node) at_node.push_back(int(l));
  if (!j.revolute) {
    r.only_keys(n, field, {"type", "node"});
    return j;
  }
  if (at_node.size() < 2)
    r.fail(n, field,
           fmt::format("a revolute joint needs at least two links at node '{}', found {}",
                       s.nodes[std::size_t(j.node)].name, at_node.size()));
  if (n["release"]) {
    const YAML::Node rel = n["release"];
    if (!rel.IsSequence()) r.fail(rel, field + ".release", "expected a list of link names");
    for (const auto& item : rel) {
      const int l = lookup(r, s.links, item, field + ".release", "link");
      if (std::find(at_node.begin(), at_node.end(), l) == at_node.end())
        r.fail(item, field + ".release",
               fmt::format("link '{}' does not end at node '{}'", s.links[std::size_t(l)].name,
                           s.nodes[std::size_t(j.node)].name));
      j.released.push_back(l);
    }
    if (j.released.empty() || j.released.size() >= at_node.size())
      r.fail(rel, field + ".release",
             fmt::format("release between 1 and {} of the links at the node", at_node.size() - 1));
  } else {
    j.released.assign(at_node.begin() + 1, at_node.end());
  }
  if (s.dimension == Dimension::space && n["axis"]) {
    const Eigen::Vector3d axis = r.vector(n["axis"], field + ".axis", 3);
    if (axis.norm() == 0.0) r.fail(n["axis"], field + ".axis", "must be non-zero");
    j.axis = axis.normalized();
  } else if (n["axis"]) {
    r.fail(n["axis"], field + ".axis", "a plane structure's hinges turn about z");
  }
  if (n["stiffness"]) j.stiffness = r.non_negative(n["stiffness"], field + ".stiffness");
  if (n["damping"]) j.damping = r.non_negative(n["damping"], field + ".damping");
  return j;
}

// A prismatic joint `{type: prismatic, outer: LINK, inner: LINK, translation, rotation, torsion,
// drive}`, checked at the file's pose.
PrismaticJoint read_prismatic_joint(const YamlReader& r, const Structure& s,
                                    const std::string& name, const YAML::Node& n,
                                    const std::string& field, SourceLocation where) {
  r.only_keys(n, field, {"type", "outer", "inner", "translation", "rotation", "torsion", "drive"});
  PrismaticJoint j;
  j.name = name;
  j.where = where;
  j.outer = lookup(r, s.links, r.required(n, "outer", field), field + ".outer", "link");
  j.inner = lookup(r, s.links, r.required(n, "inner", field), field + ".inner", "link");
  if (j.outer == j.inner) r.fail(n["inner"], field + ".inner", "must differ from the outer link");
  j.translation = r.positive(r.required(n, "translation", field), field + ".translation");
  if (n["rotation"]) j.rotation = r.non_negative(n["rotation"], field + ".rotation");
  if (n["torsion"]) {
    if (s.dimension == Dimension::plane)
      r.fail(n["torsion"], field + ".torsion", "a plane structure has no torsion");
    j.torsion = r.non_negative(n["torsion"], field + ".torsion");
  }
  if (n["drive"]) j.drive = r.non_negative(n["drive"], field + ".drive");
  try {
    prismatic_geometry(s, j);
  } catch (const InvalidArgument& e) {
    r.fail(n, field, e.what());
  }
  return j;
}

std::array<bool, 6> support_fixity(const YamlReader& r, const Structure& s, const YAML::Node& n,
                                   const std::string& field) {
  std::array<bool, 6> fixed{};
  const std::vector<Component> comps = node_components(s.dimension);
  auto set_all = [&](bool value, bool translations_only) {
    for (Component c : comps) fixed[std::size_t(c)] = value && (!translations_only || int(c) < 3);
  };
  if (n.IsScalar()) {
    const std::string type = n.Scalar();
    if (type == "fixed")
      set_all(true, false);
    else if (type == "pinned")
      set_all(true, true);
    else if (type == "free")
      set_all(false, false);
    else
      r.fail(n, field,
             fmt::format("unknown support '{}'{}", type,
                         suggestion(type, {"fixed", "pinned", "free", "guided"})));
    return fixed;
  }
  r.only_keys(n, field, {"type", "free", "fixed"});
  if (n["type"] && r.scalar(n["type"], field + ".type") != "guided")
    r.fail(n["type"], field + ".type", "a support given as a map is 'guided' (list free or fixed)");
  if (n["free"].IsDefined() == n["fixed"].IsDefined())
    r.fail(n, field, "a guided support lists either 'free' or 'fixed' components");
  const bool listing_free = n["free"].IsDefined();
  const YAML::Node list = listing_free ? n["free"] : n["fixed"];
  const std::string list_field = field + (listing_free ? ".free" : ".fixed");
  if (!list.IsSequence()) r.fail(list, list_field, "expected a list of components, e.g. [uy]");
  set_all(listing_free, false);
  for (const auto& item : list)
    fixed[std::size_t(read_component(r, s, item, list_field))] = !listing_free;
  return fixed;
}

LumpedMass read_mass(const YamlReader& r, Structure& s, const YAML::Node& n,
                     const std::string& field) {
  r.only_keys(n, field, {"at", "mass", "inertia"});
  LumpedMass m;
  m.where = source_location(n);
  m.at = read_point(r, s, r.required(n, "at", field), field + ".at");
  if (n["mass"]) m.mass = r.non_negative(n["mass"], field + ".mass");
  if (n["inertia"]) {
    if (s.dimension == Dimension::plane)
      m.inertia.z() = r.non_negative(n["inertia"], field + ".inertia");
    else
      m.inertia = r.vector(n["inertia"], field + ".inertia", 3);
    if ((m.inertia.array() < 0.0).any())
      r.fail(n["inertia"], field + ".inertia", "rotary inertias must be >= 0");
  }
  return m;
}

Spring read_spring(const YamlReader& r, Structure& s, const YAML::Node& n,
                   const std::string& field) {
  r.only_keys(n, field, {"dof", "dofs", "stiffness"});
  Spring sp;
  sp.where = source_location(n);
  sp.stiffness = r.positive(r.required(n, "stiffness", field), field + ".stiffness");
  if (n["dof"].IsDefined() == n["dofs"].IsDefined())
    r.fail(n, field, "a spring has either 'dof' (to ground) or 'dofs' (a pair)");
  if (n["dof"]) {
    sp.a = read_address(r, s, n["dof"], field + ".dof");
    return sp;
  }
  const YAML::Node pair = n["dofs"];
  if (!pair.IsSequence() || pair.size() != 2)
    r.fail(pair, field + ".dofs", "expected two DOF addresses, e.g. [a:uy, b:uy]");
  sp.a = read_address(r, s, pair[0], field + ".dofs");
  sp.b = read_address(r, s, pair[1], field + ".dofs");
  return sp;
}

template <class F>
void for_each_item(const YamlReader& r, const YAML::Node& root, const char* key, F&& f) {
  const YAML::Node list = root[key];
  if (!list) return;
  if (!list.IsSequence()) r.fail(list, key, "expected a list");
  for (std::size_t i = 0; i < list.size(); ++i) f(list[i], fmt::format("{}[{}]", key, i));
}

void check_point_names_unique(const YamlReader& r, const Structure& s) {
  for (const Joint& j : s.joints) {
    const int node = index_of(s.nodes, j.name);
    if (node >= 0 && node != j.node)
      r.fail(j.where, "joints." + j.name,
             fmt::format("duplicate name: '{}' is also a node elsewhere", j.name));
  }
  for (const NamedPoint& p : s.points)
    if (index_of(s.nodes, p.name) >= 0 || index_of(s.joints, p.name) >= 0)
      r.fail(p.where, "points." + p.name,
             fmt::format("duplicate name: '{}' is also a node or joint", p.name));
}

// A revolute variable's `joint`: a revolute hinge at the variable's origin, about its axis.
void read_variable_joint(const YamlReader& r, Structure& s, const YAML::Node& root,
                         const std::vector<Eigen::Isometry3d>& frames, std::size_t variable) {
  JointVariable& v = s.joint_variables[variable];
  const std::string field = "joint_variables." + v.name + ".joint";
  const YAML::Node n = root["joint_variables"][v.name]["joint"];
  if (!n) return;
  if (v.type != JointVariableType::revolute)
    r.fail(n, field, "only a revolute variable turns a hinge");
  v.joint = lookup(r, s.joints, n, field, "joint");
  Joint& j = s.joints[std::size_t(v.joint)];
  if (!j.revolute) r.fail(n, field, fmt::format("joint '{}' is not revolute", j.name));
  const Eigen::Isometry3d parent =
      v.parent < 0 ? Eigen::Isometry3d::Identity() : frames[std::size_t(v.parent)];
  const Eigen::Vector3d origin = parent * v.origin;
  const Eigen::Vector3d axis = parent.linear() * v.axis;
  const Eigen::Vector3d at = s.nodes[std::size_t(j.node)].position;
  if ((at - origin).norm() > kZeroLength * std::max(1.0, origin.norm()))
    r.fail(n, field,
           fmt::format("joint '{}' is at node '{}' ({}), not at the variable's origin ({})", j.name,
                       s.nodes[std::size_t(j.node)].name, fmt::join(at, ", "),
                       fmt::join(origin, ", ")));
  const YAML::Node written_axis = root["joints"][j.name]["axis"];
  if (written_axis && j.axis.cross(axis).norm() > kZeroLength)
    r.fail(written_axis, "joints." + j.name + ".axis",
           fmt::format("differs from the axis of joint variable '{}' ({})", v.name,
                       fmt::join(axis, ", ")));
  j.axis = axis;
}

Structure read_root(const YamlReader& r, const YAML::Node& root, std::string file) {
  Structure s;
  s.file = std::move(file);
  r.only_keys(root, "structure",
              {"dimension", "mechanisms", "materials", "sections", "nodes", "links", "joints",
               "supports", "masses", "springs", "points", "joint_variables", "lateral_axis"});
  if (root["dimension"]) {
    const std::string d = r.scalar(root["dimension"], "dimension");
    if (d == "3d")
      s.dimension = Dimension::space;
    else if (d != "2d")
      r.fail(root["dimension"], "dimension", fmt::format("expected 2d or 3d, found '{}'", d));
  }
  // Without a `mechanisms` key, a mechanism count error points at the supports (or line 1).
  s.mechanisms_where = root["supports"] ? source_location(root["supports"]) : SourceLocation{1, 1};
  if (root["mechanisms"]) {
    s.mechanisms_where = source_location(root["mechanisms"]);
    const double m = r.number(root["mechanisms"], "mechanisms");
    if (m < 0 || m != std::floor(m))
      r.fail(root["mechanisms"], "mechanisms",
             fmt::format("expected a whole number >= 0, found {}", m));
    s.mechanisms = int(m);
  }
  for_each_entry(r, root, "materials", [&](auto& name, auto& n, auto& field, auto where) {
    s.materials.push_back(read_material(r, name, n, field, where));
  });
  for_each_entry(r, root, "sections", [&](auto& name, auto& n, auto& field, auto where) {
    s.sections.push_back(read_section(r, name, n, field, where, s.dimension));
  });
  for_each_entry(r, root, "joint_variables", [&](auto& name, auto& n, auto& field, auto where) {
    s.joint_variables.push_back(read_joint_variable(r, s, name, n, field, where));
  });
  const std::vector<Eigen::Isometry3d> frames = joint_frames(s, {});
  if (root["lateral_axis"]) read_lateral_axis(r, root["lateral_axis"], frames, s);
  for_each_entry(r, root, "nodes", [&](auto& name, auto& n, auto& field, auto where) {
    s.nodes.push_back(read_node(r, s, frames, name, n, field, where));
  });
  const NodeTable nodes = node_table(s, frames);
  for_each_entry(r, root, "links", [&](auto& name, auto& n, auto& field, auto where) {
    s.links.push_back(read_link(r, s, nodes, name, n, field, where));
  });
  if (s.links.empty()) r.fail(root, "links", "a structure needs at least one link");
  for_each_entry(r, root, "points", [&](auto& name, auto& n, auto& field, auto where) {
    s.points.push_back({name, read_point(r, s, n, field), where});
  });
  for_each_entry(r, root, "joints", [&](auto& name, auto& n, auto& field, auto where) {
    if (n.IsMap() && n["type"] && n["type"].IsScalar() && n["type"].Scalar() == "prismatic")
      s.prismatic_joints.push_back(read_prismatic_joint(r, s, name, n, field, where));
    else
      s.joints.push_back(read_joint(r, s, name, n, field, where));
  });
  check_point_names_unique(r, s);
  for (std::size_t v = 0; v < s.joint_variables.size(); ++v)
    read_variable_joint(r, s, root, frames, v);
  for_each_entry(
      r, root, "supports",
      [&](auto& name, auto& n, auto& field, auto where) {
        const PointRef at = read_point(r, s, name, where, field);
        s.supports.push_back({at, support_fixity(r, s, n, field), where});
      },
      true);
  for_each_item(r, root, "masses",
                [&](auto& n, auto field) { s.masses.push_back(read_mass(r, s, n, field)); });
  for_each_item(r, root, "springs",
                [&](auto& n, auto field) { s.springs.push_back(read_spring(r, s, n, field)); });
  return s;
}

}  // namespace

Structure parse_structure(std::string_view text, std::string_view file) {
  const YamlReader reader{std::string(file)};
  const YAML::Node root = parse_yaml(text, reader);
  if (!root.IsMap()) reader.fail(root, "structure", "expected a map at the top level");
  return read_root(reader, root, std::string(file));
}

Structure read_structure(const std::filesystem::path& file) {
  return parse_structure(read_text_file(file, "structure file"), file.string());
}

}  // namespace quell::fem
