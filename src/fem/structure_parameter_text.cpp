// A structure file's text with fitted parameter values written in (docs/structure-format.md; the
// updated model of FE model updating, Friswell and Mottershead 1995, ch. 7): the YAML tree read
// with yaml-cpp, the entries of the fitted items replaced, emitted again.
#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include <string>

#include "quell/base/error.hpp"
#include "quell/fem/structure_parameter.hpp"

namespace quell::fem {
namespace {

// The shortest decimal that reads back as v.
std::string decimal(double v) { return fmt::format("{}", v); }

YAML::Node entry(const YAML::Node& root, const char* kind, const std::string& name,
                 const Structure& s, const StructureParameter& p) {
  YAML::Node items = root[kind];
  if (!items || !items.IsMap() || !items[name])
    throw FileError(fmt::format("{}: {}.{}: not in the structure text (parameter '{}')", s.file,
                                kind, name, p.path));
  return items[name];
}

YAML::Node item(const YAML::Node& root, const char* kind, int index, const Structure& s,
                const StructureParameter& p) {
  YAML::Node items = root[kind];
  if (!items || !items.IsSequence() || std::size_t(index) >= items.size())
    throw FileError(fmt::format("{}: {}[{}]: not in the structure text (parameter '{}')", s.file,
                                kind, index, p.path));
  return items[std::size_t(index)];
}

void write_material(YAML::Node n, const Material& m) {
  n["E"] = decimal(m.E);
  n["rho"] = decimal(m.rho);
  n["nu"] = decimal(m.nu);
  n["G"] = decimal(m.G);
}

void write_section(YAML::Node n, const SectionProperties& p) {
  for (const char* key :
       {"width", "height", "diameter", "thickness", "web_thickness", "flange_thickness", "I"})
    n.remove(key);
  n["shape"] = "direct";
  n["A"] = decimal(p.A);
  n["Iy"] = decimal(p.Iy);
  n["Iz"] = decimal(p.Iz);
  n["J"] = decimal(p.J);
  n["kappa_y"] = decimal(p.kappa_y);
  n["kappa_z"] = decimal(p.kappa_z);
}

void write_mass(YAML::Node n, const LumpedMass& m, Dimension d) {
  n["mass"] = decimal(m.mass);
  if (d == Dimension::plane) {
    n["inertia"] = decimal(m.inertia.z());
    return;
  }
  YAML::Node inertia(YAML::NodeType::Sequence);
  inertia.SetStyle(YAML::EmitterStyle::Flow);
  for (int k = 0; k < 3; ++k) inertia.push_back(decimal(m.inertia[k]));
  n["inertia"] = inertia;
}

}  // namespace

std::string structure_text_with_values(std::string_view text, const Structure& s,
                                       std::span<const StructureParameter> parameters) {
  YAML::Node root;
  try {
    root = YAML::Load(std::string(text));
  } catch (const YAML::Exception& e) {
    throw FileError(fmt::format("{}:{}:{}: {}", s.file, e.mark.line + 1, e.mark.column + 1, e.msg));
  }
  for (const StructureParameter& p : parameters) {
    const auto i = std::size_t(p.index);
    switch (p.field) {
      case ParameterField::E:
      case ParameterField::rho:
      case ParameterField::G:
        write_material(entry(root, "materials", s.materials.at(i).name, s, p), s.materials[i]);
        break;
      case ParameterField::A:
      case ParameterField::Iy:
      case ParameterField::Iz:
      case ParameterField::J:
      case ParameterField::kappa_y:
      case ParameterField::kappa_z:
        write_section(entry(root, "sections", s.sections.at(i).name, s, p),
                      s.sections[i].properties);
        break;
      case ParameterField::joint_stiffness:
        entry(root, "joints", s.joints.at(i).name, s, p)["stiffness"] =
            decimal(s.joints[i].stiffness);
        break;
      case ParameterField::bearing_translation:
      case ParameterField::bearing_rotation:
      case ParameterField::bearing_torsion:
      case ParameterField::drive_stiffness:
        entry(root, "joints", s.prismatic_joints.at(i).name, s,
              p)[std::string(p.path.substr(p.path.rfind('.') + 1))] =
            decimal(parameter_value(s, p));
        break;
      case ParameterField::spring_stiffness:
        item(root, "springs", p.index, s, p)["stiffness"] = decimal(s.springs.at(i).stiffness);
        break;
      case ParameterField::mass:
      case ParameterField::inertia_x:
      case ParameterField::inertia_y:
      case ParameterField::inertia_z:
        write_mass(item(root, "masses", p.index, s, p), s.masses.at(i), s.dimension);
        break;
    }
  }
  YAML::Emitter out;
  out << root;
  return std::string(out.c_str()) + "\n";
}

}  // namespace quell::fem
