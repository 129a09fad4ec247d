// Structure parameters by path (Friswell and Mottershead 1995, ch. 7: the physical parameters of
// the sensitivity method): parsing `materials.NAME.E`, `springs[i].stiffness`, `masses.POINT.mass`
// into a typed address, and reading or writing the scalar it names.
#include "quell/fem/structure_parameter.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <utility>
#include <vector>

#include "quell/base/error.hpp"
#include "quell/base/utf8.hpp"
#include "quell/yaml/nearest_name.hpp"

namespace quell::fem {
namespace {

struct FieldName {
  std::string_view name;
  ParameterField field;
};

constexpr FieldName kMaterialFields[] = {
    {"E", ParameterField::E}, {"rho", ParameterField::rho}, {"G", ParameterField::G}};
constexpr FieldName kSectionFields[] = {{"A", ParameterField::A},
                                        {"Iy", ParameterField::Iy},
                                        {"I", ParameterField::Iy},
                                        {"Iz", ParameterField::Iz},
                                        {"J", ParameterField::J},
                                        {"kappa_y", ParameterField::kappa_y},
                                        {"kappa_z", ParameterField::kappa_z}};
constexpr FieldName kJointFields[] = {{"stiffness", ParameterField::joint_stiffness}};
constexpr FieldName kPrismaticFields[] = {{"translation", ParameterField::bearing_translation},
                                          {"rotation", ParameterField::bearing_rotation},
                                          {"torsion", ParameterField::bearing_torsion},
                                          {"drive", ParameterField::drive_stiffness}};
constexpr FieldName kSpringFields[] = {{"stiffness", ParameterField::spring_stiffness}};
constexpr FieldName kMassFields[] = {{"mass", ParameterField::mass},
                                     {"inertia", ParameterField::inertia_z},
                                     {"inertia_x", ParameterField::inertia_x},
                                     {"inertia_y", ParameterField::inertia_y},
                                     {"inertia_z", ParameterField::inertia_z}};

[[noreturn]] void fail(std::string_view path, std::string_view message) {
  throw InvalidArgument(fmt::format("parameter '{}': {}", path, message));
}

template <class Items>
std::vector<std::string> listed_names(const Items& items) {
  std::vector<std::string> names;
  for (const auto& i : items) names.emplace_back(i.name);
  return names;
}

template <std::size_t N>
ParameterField field_of(std::string_view path, std::string_view name, std::string_view kind,
                        const FieldName (&fields)[N]) {
  for (const FieldName& f : fields)
    if (f.name == name) return f.field;
  fail(path, fmt::format("unknown property '{}' of a {}{}", name, kind,
                         suggestion(name, listed_names(fields))));
}

template <class Items>
int named_index(std::string_view path, const Items& items, std::string_view name,
                std::string_view kind) {
  const auto it =
      std::find_if(items.begin(), items.end(), [&](const auto& i) { return i.name == name; });
  if (it == items.end())
    fail(path, fmt::format("unknown {} '{}'{}", kind, name, suggestion(name, listed_names(items))));
  return int(it - items.begin());
}

// `springs[3]` → 3, checked against the list's size.
int list_index(std::string_view path, std::string_view item, std::string_view kind,
               std::size_t size) {
  const std::string_view digits = item.substr(kind.size() + 1, item.size() - kind.size() - 2);
  int i = -1;
  const auto [end, error] = std::from_chars(digits.data(), digits.data() + digits.size(), i);
  if (error != std::errc() || end != digits.data() + digits.size() || digits.empty())
    fail(path, fmt::format("expected {}[INDEX] with a whole number INDEX, got '{}'", kind, item));
  if (i < 0 || std::size_t(i) >= size)
    fail(path, size == 0 ? fmt::format("the structure has no {}", kind)
                         : fmt::format("index {} outside the structure's {} {} ({}[0] … {}[{}])", i,
                                       size, kind, kind, kind, size - 1));
  return i;
}

bool same_point(const PointRef& a, const PointRef& b) {
  return a.node == b.node && a.link == b.link && a.fraction == b.fraction;
}

int mass_at(std::string_view path, const Structure& s, std::string_view point) {
  PointRef at;
  try {
    at = parse_point(s, point);
  } catch (const InvalidArgument& e) {
    fail(path, e.what());
  }
  int found = -1;
  for (std::size_t i = 0; i < s.masses.size(); ++i) {
    if (!same_point(s.masses[i].at, at)) continue;
    if (found >= 0)
      fail(path, fmt::format("masses[{}] and masses[{}] are both at '{}': name one by index", found,
                             i, point));
    found = int(i);
  }
  if (found < 0)
    fail(path, fmt::format("no lumped mass at '{}' (masses: {})", point, s.masses.size()));
  return found;
}

std::string_view canonical_name(ParameterField f) {
  for (const FieldName& n : kSectionFields)
    if (n.field == f) return n.name;  // Iy before I
  for (const FieldName& n : kMaterialFields)
    if (n.field == f) return n.name;
  for (const FieldName& n : kPrismaticFields)
    if (n.field == f) return n.name;
  return f == ParameterField::mass        ? "mass"
         : f == ParameterField::inertia_x ? "inertia_x"
         : f == ParameterField::inertia_y ? "inertia_y"
         : f == ParameterField::inertia_z ? "inertia_z"
                                          : "stiffness";
}

template <class S>
auto& value_slot(S& s, const StructureParameter& p) {
  auto in = [&](auto& items, std::string_view kind) -> auto& {
    require(p.index >= 0 && std::size_t(p.index) < items.size(),
            "parameter '{}': index {} outside the structure's {} {}", p.path, p.index, items.size(),
            kind);
    return items[std::size_t(p.index)];
  };
  switch (p.field) {
    case ParameterField::E:
      return in(s.materials, "materials").E;
    case ParameterField::rho:
      return in(s.materials, "materials").rho;
    case ParameterField::G:
      return in(s.materials, "materials").G;
    case ParameterField::A:
      return in(s.sections, "sections").properties.A;
    case ParameterField::Iy:
      return in(s.sections, "sections").properties.Iy;
    case ParameterField::Iz:
      return in(s.sections, "sections").properties.Iz;
    case ParameterField::J:
      return in(s.sections, "sections").properties.J;
    case ParameterField::kappa_y:
      return in(s.sections, "sections").properties.kappa_y;
    case ParameterField::kappa_z:
      return in(s.sections, "sections").properties.kappa_z;
    case ParameterField::joint_stiffness:
      return in(s.joints, "joints").stiffness;
    case ParameterField::spring_stiffness:
      return in(s.springs, "springs").stiffness;
    case ParameterField::mass:
      return in(s.masses, "masses").mass;
    case ParameterField::inertia_x:
      return in(s.masses, "masses").inertia.x();
    case ParameterField::inertia_y:
      return in(s.masses, "masses").inertia.y();
    case ParameterField::bearing_translation:
      return in(s.prismatic_joints, "prismatic joints").translation;
    case ParameterField::bearing_rotation:
      return in(s.prismatic_joints, "prismatic joints").rotation;
    case ParameterField::bearing_torsion:
      return in(s.prismatic_joints, "prismatic joints").torsion;
    case ParameterField::drive_stiffness:
      return in(s.prismatic_joints, "prismatic joints").drive;
    case ParameterField::inertia_z:
      break;
  }
  return in(s.masses, "masses").inertia.z();
}

}  // namespace

StructureParameter parse_structure_parameter(const Structure& s, std::string_view path) {
  require(is_valid_utf8(path), "parameter '{}': not UTF-8 text", valid_utf8(path));
  const std::size_t first = path.find_first_of(".[");
  const std::size_t last = path.rfind('.');
  if (first == std::string_view::npos || last == std::string_view::npos || last < first)
    fail(path,
         "expected KIND.NAME.PROPERTY or KIND[INDEX].PROPERTY, e.g. materials.steel.E, "
         "springs[0].stiffness");
  const std::string_view kind = path.substr(0, first);
  const std::string_view field = path.substr(last + 1);
  StructureParameter p;
  if (kind == "materials" || kind == "sections" || kind == "joints") {
    if (path[first] != '.' || last == first)
      fail(path, fmt::format("expected {}.NAME.PROPERTY", kind));
    const std::string_view name = path.substr(first + 1, last - first - 1);
    if (kind == "materials") {
      p.index = named_index(path, s.materials, name, "material");
      p.field = field_of(path, field, "material", kMaterialFields);
    } else if (kind == "sections") {
      p.index = named_index(path, s.sections, name, "section");
      p.field = field_of(path, field, "section", kSectionFields);
    } else if (const auto prismatic =
                   std::find_if(s.prismatic_joints.begin(), s.prismatic_joints.end(),
                                [&](const PrismaticJoint& j) { return j.name == name; });
               prismatic != s.prismatic_joints.end()) {
      p.index = int(prismatic - s.prismatic_joints.begin());
      p.field = field_of(path, field, "prismatic joint", kPrismaticFields);
    } else {
      p.index = named_index(path, s.joints, name, "joint");
      p.field = field_of(path, field, "joint", kJointFields);
      if (!s.joints[std::size_t(p.index)].revolute)
        fail(path, fmt::format("joint '{}' is rigid: it has no stiffness", name));
    }
    p.path = fmt::format("{}.{}.{}", kind, name, canonical_name(p.field));
    return p;
  }
  if (kind != "springs" && kind != "masses")
    fail(path,
         fmt::format("unknown kind '{}'{}", kind,
                     suggestion(kind, {"materials", "sections", "joints", "springs", "masses"})));
  const std::string_view item = path.substr(0, last);
  if (path[first] == '[') {
    if (item.back() != ']') fail(path, fmt::format("expected {}[INDEX].PROPERTY", kind));
    p.index = list_index(path, item, kind, kind == "springs" ? s.springs.size() : s.masses.size());
  } else if (kind == "masses" && last > first + 1) {
    p.index = mass_at(path, s, path.substr(first + 1, last - first - 1));
  } else {
    fail(path, fmt::format("expected {}[INDEX].PROPERTY", kind));
  }
  p.field = kind == "springs" ? field_of(path, field, "spring", kSpringFields)
                              : field_of(path, field, "lumped mass", kMassFields);
  if (field == "inertia" && s.dimension == Dimension::space)
    fail(path, "in 3d name the axis: inertia_x, inertia_y or inertia_z");
  if ((p.field == ParameterField::inertia_x || p.field == ParameterField::inertia_y) &&
      s.dimension == Dimension::plane)
    fail(path, "a 2d structure has only the rotary inertia about z (inertia)");
  p.path = fmt::format("{}[{}].{}", kind, p.index, canonical_name(p.field));
  return p;
}

double parameter_value(const Structure& s, const StructureParameter& p) { return value_slot(s, p); }

void set_parameter_value(Structure& s, const StructureParameter& p, double value) {
  const bool zero = may_be_zero(p.field);
  if (!std::isfinite(value) || value < 0.0 || (!zero && value == 0.0))
    fail(p.path, fmt::format("must be {} 0, got {}", zero ? ">=" : ">", value));
  value_slot(s, p) = value;
}

bool may_be_zero(ParameterField field) {
  return field == ParameterField::joint_stiffness || field == ParameterField::mass ||
         field == ParameterField::inertia_x || field == ParameterField::inertia_y ||
         field == ParameterField::inertia_z;
}

bool is_affine(const Structure& s, const StructureParameter& p) {
  const bool material = p.field <= ParameterField::G;
  const bool section = p.field >= ParameterField::A && p.field <= ParameterField::kappa_z;
  if (!material && !section) return true;
  return std::none_of(s.links.begin(), s.links.end(), [&](const Link& l) {
    return l.theory == BeamTheory::timoshenko && (material ? l.material : l.section) == p.index;
  });
}

}  // namespace quell::fem
