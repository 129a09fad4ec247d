// Joint-coordinate model of a planar chain of flexible links: thesis section 3.2 and Appendix G
// (joint angles plus clamped Hermite coordinates per link, M = ∫ρA (∂r/∂q)ᵀ(∂r/∂q) dx),
// linearized about a joint configuration; see joint_coordinate_model.hpp for the kinematics.
#include "quell/fem/joint_coordinate_model.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <utility>

#include "quell/base/error.hpp"

namespace quell::fem {
namespace {

using Vector2 = Eigen::Vector2d;
using Vector3 = Eigen::Vector3d;  // (ux, uy, rz) of a point per unit coordinate

// ẑ × v: the velocity of a point at v from the centre of a unit rotation rate.
Vector2 perp(const Vector2& v) { return {-v.y(), v.x()}; }
Vector2 direction(double angle) { return {std::cos(angle), std::sin(angle)}; }
// A point's (ux, uy, rz) per unit coordinate from its translation and rotation.
Vector3 motion(const Vector2& translation, double rotation) {
  return {translation.x(), translation.y(), rotation};
}

// One column of ∂(ux, uy, rz)/∂q at a point.
using Jacobian = std::vector<std::pair<int, Vector3>>;

// Hermite cubics on an element of length l at s ∈ [0, l] for (w_a, w'_a, w_b, w'_b): values
// and slopes (thesis eq. 3-3).
struct Hermite {
  std::array<double, 4> N, dN;
};
Hermite hermite(double s, double l) {
  const double x = s / l, x2 = x * x, x3 = x2 * x;
  return {{1.0 - 3.0 * x2 + 2.0 * x3, l * (x - 2.0 * x2 + x3), 3.0 * x2 - 2.0 * x3, l * (x3 - x2)},
          {6.0 * (x2 - x) / l, 1.0 - 4.0 * x + 3.0 * x2, 6.0 * (x - x2) / l, 3.0 * x2 - 2.0 * x}};
}

// Coordinates (w, w') of mesh node k of a link, or −1 for the clamped root.
std::array<int, 2> node_coordinates(const ChainLink& link, std::size_t k) {
  if (k == 0) return {-1, -1};
  const int w = link.deflection + 2 * int(k - 1);
  return {w, w + 1};
}

// Element of `link` containing the fraction `f` (the last one at f = 1).
std::size_t element_at(const ChainLink& link, double f) {
  std::size_t e = 0;
  while (e + 2 < link.mesh.size() && f > link.mesh[e + 1]) ++e;
  return e;
}

// ∂(ux, uy, rz)/∂q at fraction f of link j, at the configuration (w = 0).
Jacobian point_jacobian(const std::vector<ChainLink>& links, std::size_t j, double f) {
  const ChainLink& link = links[j];
  const Vector2 r = link.root + f * link.length * direction(link.absolute_angle);
  Jacobian J;
  for (std::size_t i = 0; i <= j; ++i) {
    const ChainLink& li = links[i];
    if (li.angle >= 0) J.emplace_back(li.angle, motion(perp(r - li.root), 1.0));
    if (i == j) break;
    // Link i's tip deflection translates the distal links; its tip slope turns them.
    const auto [w, dw] = node_coordinates(li, li.mesh.size() - 1);
    J.emplace_back(w, motion(perp(direction(li.absolute_angle)), 0.0));
    J.emplace_back(dw, motion(perp(r - links[i + 1].root), 1.0));
  }
  const std::size_t e = element_at(link, f);
  const double l = (link.mesh[e + 1] - link.mesh[e]) * link.length;
  const Hermite h = hermite((f - link.mesh[e]) * link.length, l);
  const Vector2 n = perp(direction(link.absolute_angle));
  for (std::size_t end = 0; end < 2; ++end) {
    const std::array<int, 2> c = node_coordinates(link, e + end);
    for (std::size_t k = 0; k < 2; ++k) {
      if (c[k] < 0) continue;
      const double N = h.N[2 * end + k], dN = h.dN[2 * end + k];
      J.emplace_back(c[k], motion(N * n, dN));
    }
  }
  return J;
}

// Mass of one element of link j: ∫ ρA JᵀJ over the translations, 4-point Gauss–Legendre (exact:
// the integrand is a polynomial of degree 6).
void add_element_mass(const std::vector<ChainLink>& links, std::size_t j, std::size_t e,
                      Eigen::MatrixXd& M) {
  static constexpr std::array<double, 4> kPoint{-0.8611363115940526, -0.3399810435848563,
                                                0.3399810435848563, 0.8611363115940526};
  static constexpr std::array<double, 4> kWeight{0.3478548451374538, 0.6521451548625461,
                                                 0.6521451548625461, 0.3478548451374538};
  const ChainLink& link = links[j];
  const double a = link.mesh[e], b = link.mesh[e + 1];
  const double rhoA = link.beam.rho * link.beam.section.A;
  for (std::size_t g = 0; g < kPoint.size(); ++g) {
    const double f = 0.5 * (a + b) + 0.5 * (b - a) * kPoint[g];
    const double weight = rhoA * kWeight[g] * 0.5 * (b - a) * link.length;
    const Jacobian J = point_jacobian(links, j, f);
    for (const auto& [p, u] : J)
      for (const auto& [q, v] : J) M(p, q) += weight * u.head<2>().dot(v.head<2>());
  }
}

// Bending stiffness of one element (the (v, θ) block of thesis eq. 3-6) on its node coordinates.
void add_element_stiffness(const ChainLink& link, std::size_t e, Eigen::MatrixXd& K) {
  const double l = (link.mesh[e + 1] - link.mesh[e]) * link.length;
  const Eigen::MatrixXd k =
      frame2d_element(link.beam, l, BeamTheory::euler_bernoulli, MassModel::consistent).K;
  const std::array<int, 4> local{1, 2, 4, 5};  // v1, θ1, v2, θ2
  const std::array<int, 2> a = node_coordinates(link, e), b = node_coordinates(link, e + 1);
  const std::array<int, 4> dofs{a[0], a[1], b[0], b[1]};
  for (std::size_t r = 0; r < 4; ++r)
    for (std::size_t c = 0; c < 4; ++c)
      if (dofs[r] >= 0 && dofs[c] >= 0) K(dofs[r], dofs[c]) += k(local[r], local[c]);
}

// The support of the chain's base: true when it clamps θ_1.
bool base_clamped(const Structure& s) {
  require(s.supports.size() == 1,
          "joint-coordinate model: expected one support (at the base "
          "node '{}'), found {}",
          s.nodes[std::size_t(s.links[0].from)].name, s.supports.size());
  const Support& support = s.supports[0];
  const PointRef& at = support.at;
  const bool at_base = at.node == s.links[0].from || (at.link == 0 && at.fraction == 0.0);
  require(at_base, "joint-coordinate model: expected the support at the base node '{}'",
          s.nodes[std::size_t(s.links[0].from)].name);
  const auto fixed = [&](Component c) { return support.fixed[std::size_t(c)]; };
  require(fixed(Component::ux) && fixed(Component::uy),
          "joint-coordinate model: expected the base support `pinned` or `fixed`, found one that "
          "frees a translation");
  return fixed(Component::rz);
}

// The joint at the root of link j ≥ 1, or nullptr for a rigid connection.
const Joint* root_joint(const Structure& s, std::size_t j) {
  for (const Joint& joint : s.joints) {
    if (joint.node != s.links[j].from) continue;
    return joint.revolute ? &joint : nullptr;
  }
  return nullptr;
}

void check_chain(const Structure& s) {
  require(s.dimension == Dimension::plane, "joint-coordinate model: expected a plane structure");
  require(!s.links.empty(), "joint-coordinate model: expected at least one link");
  require(s.prismatic_joints.empty(),
          "joint-coordinate model: prismatic joints are not supported (joint '{}')",
          s.prismatic_joints.empty() ? "" : s.prismatic_joints[0].name);
  require(s.masses.empty() && s.springs.empty(),
          "joint-coordinate model: lumped masses and springs are not supported (found {} and {})",
          s.masses.size(), s.springs.size());
  for (std::size_t j = 0; j < s.links.size(); ++j) {
    const Link& l = s.links[j];
    require(j == 0 || l.from == s.links[j - 1].to,
            "joint-coordinate model: link '{}' must start at the end node of link '{}' (a serial "
            "chain in file order)",
            l.name, j == 0 ? l.name : s.links[j - 1].name);
    require(l.theory == BeamTheory::euler_bernoulli && l.mass == MassModel::consistent,
            "joint-coordinate model: link '{}': expected Euler–Bernoulli theory with consistent "
            "mass",
            l.name);
  }
  for (const Joint& joint : s.joints) {
    bool interior = false;
    for (std::size_t j = 1; j < s.links.size(); ++j) interior |= joint.node == s.links[j].from;
    require(interior, "joint-coordinate model: joint '{}' is not between two links of the chain",
            joint.name);
  }
}

// The links of `s` with their coordinates numbered: per link its root angle (when free), then
// (w, w') of each mesh node but the root.
std::vector<ChainLink> number_links(const Structure& s, std::vector<std::string>& names) {
  std::vector<ChainLink> links;
  const bool clamped = base_clamped(s);
  int n = 0;
  for (std::size_t j = 0; j < s.links.size(); ++j) {
    const Link& l = s.links[j];
    ChainLink c;
    const Material& material = s.materials[std::size_t(l.material)];
    c.beam = {material.E, material.G, material.rho, s.sections[std::size_t(l.section)].properties};
    c.length = (s.nodes[std::size_t(l.to)].position - s.nodes[std::size_t(l.from)].position).norm();
    c.mesh = link_mesh(l);
    const std::string& root = s.nodes[std::size_t(l.from)].name;
    const Joint* joint = j == 0 ? nullptr : root_joint(s, j);
    if ((j == 0 && !clamped) || joint != nullptr) {
      c.angle = n++;
      names.push_back(root + ":theta");
      if (joint != nullptr) {
        c.joint_stiffness = joint->stiffness;
        c.joint_damping = joint->damping;
      }
    }
    c.deflection = n;
    for (std::size_t k = 0; k < c.mesh.size(); ++k) {
      const bool end = k == 0 || k + 1 == c.mesh.size();
      c.node_names.push_back(end ? s.nodes[std::size_t(k == 0 ? l.from : l.to)].name
                                 : fmt::format("{}@{:.9g}L", l.name, c.mesh[k]));
      if (k == 0) continue;
      names.push_back(c.node_names.back() + ":w");
      names.push_back(c.node_names.back() + ":dw");
      n += 2;
    }
    links.push_back(std::move(c));
  }
  return links;
}

// The relative joint angles of the configuration drawn in the file.
Eigen::VectorXd drawn_angles(const Structure& s) {
  Eigen::VectorXd angles(Eigen::Index(s.links.size()));
  double previous = 0.0;
  for (std::size_t j = 0; j < s.links.size(); ++j) {
    const Link& l = s.links[j];
    const Eigen::Vector3d d =
        s.nodes[std::size_t(l.to)].position - s.nodes[std::size_t(l.from)].position;
    const double absolute = std::atan2(d.y(), d.x());
    angles[Eigen::Index(j)] = std::remainder(absolute - previous, 2.0 * std::numbers::pi);
    previous = absolute;
  }
  return angles;
}

// Places the links at the configuration `angles`, from the base node.
void place(const Structure& s, const Eigen::VectorXd& angles, std::vector<ChainLink>& links) {
  Vector2 root = s.nodes[std::size_t(s.links[0].from)].position.head<2>();
  double absolute = 0.0;
  for (std::size_t j = 0; j < links.size(); ++j) {
    absolute += angles[Eigen::Index(j)];
    links[j].absolute_angle = absolute;
    links[j].root = root;
    root += links[j].length * direction(absolute);
  }
}

void check_free_joints(const Structure& s, Eigen::Index rigid) {
  const SourceLocation w = s.mechanisms_where;
  require<FileError>(rigid == s.mechanisms,
                     "{}:{}:{}: mechanisms: the chain has {} free joint(s) without a spring but "
                     "declares {}",
                     s.file, w.line, w.column, rigid, s.mechanisms);
}

}  // namespace

JointCoordinateModel joint_coordinate_model(const Structure& structure) {
  check_chain(structure);
  return joint_coordinate_model(structure, drawn_angles(structure));
}

JointCoordinateModel joint_coordinate_model(const Structure& structure,
                                            const Eigen::VectorXd& angles) {
  check_chain(structure);
  require(angles.size() == Eigen::Index(structure.links.size()) && angles.allFinite(),
          "joint-coordinate model: angles: expected {} finite joint angles, found {}",
          structure.links.size(), angles.size());
  JointCoordinateModel jc;
  jc.structure = structure;
  jc.angles = angles;
  jc.links = number_links(structure, jc.names);
  place(structure, angles, jc.links);
  const Eigen::Index n = Eigen::Index(jc.names.size());
  Eigen::MatrixXd K = Eigen::MatrixXd::Zero(n, n), M = Eigen::MatrixXd::Zero(n, n);
  Eigen::MatrixXd C = Eigen::MatrixXd::Zero(n, n);
  std::vector<int> mechanisms;
  for (std::size_t j = 0; j < jc.links.size(); ++j) {
    const ChainLink& link = jc.links[j];
    for (std::size_t e = 0; e + 1 < link.mesh.size(); ++e) {
      add_element_mass(jc.links, j, e, M);
      add_element_stiffness(link, e, K);
    }
    if (link.angle < 0) continue;
    K(link.angle, link.angle) += link.joint_stiffness;
    C(link.angle, link.angle) += link.joint_damping;
    if (link.joint_stiffness == 0.0) mechanisms.push_back(link.angle);
  }
  check_free_joints(structure, Eigen::Index(mechanisms.size()));
  jc.rigid_modes = Eigen::MatrixXd::Zero(n, Eigen::Index(mechanisms.size()));
  for (std::size_t k = 0; k < mechanisms.size(); ++k)
    jc.rigid_modes(mechanisms[k], Eigen::Index(k)) = 1.0;
  jc.K = K.sparseView();
  jc.M = M.sparseView();
  jc.C = C.sparseView();
  return jc;
}

Eigen::SparseVector<double> JointCoordinateModel::functional(std::string_view address) const {
  const std::size_t colon = address.rfind(':');
  require(colon != std::string_view::npos,
          "DOF address '{}': expected POINT:COMPONENT (e.g. tip:uy, joint2:theta)", address);
  Eigen::SparseVector<double> f(size());
  if (address.substr(colon + 1) == "theta") {
    const PointRef p = parse_point(structure, address.substr(0, colon));
    std::size_t j = 0;
    while (j < links.size() && structure.links[j].from != p.node) ++j;
    require(p.node >= 0 && j < links.size(),
            "DOF address '{}': expected a joint node at the root of a link", address);
    if (links[j].angle >= 0) f.insert(links[j].angle) = 1.0;
    return f;
  }
  const DofAddress a = parse_dof_address(structure, address);
  std::size_t j = 0;
  double fraction = a.at.fraction;
  if (a.at.link >= 0) {
    j = std::size_t(a.at.link);
  } else {
    // A node: the end of the link arriving there, unless a hinge releases that link's rotation.
    while (j < links.size() && structure.links[j].to != a.at.node) ++j;
    const bool arriving = j < links.size();
    const Joint* hinge = arriving && j + 1 < links.size() ? root_joint(structure, j + 1) : nullptr;
    const bool released_arriving =
        hinge != nullptr &&
        std::find(hinge->released.begin(), hinge->released.end(), int(j)) != hinge->released.end();
    if (arriving && !(released_arriving && a.component == Component::rz)) {
      fraction = 1.0;
    } else {
      j = arriving ? j + 1 : 0;
      fraction = 0.0;
    }
  }
  const std::size_t row = a.component == Component::ux ? 0 : a.component == Component::uy ? 1 : 2;
  for (const auto& [c, v] : point_jacobian(links, j, fraction))
    f.coeffRef(c) += v[Eigen::Index(row)];
  return f;
}

}  // namespace quell::fem
