// Assembly of K and M: closed forms (the tip flexibilities of a cantilever, the total mass), an
// independent dense element-by-element assembly of seeded random 3D frames, exact symmetry and
// the same bits for every thread count.
#include <fmt/format.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <Eigen/SparseCholesky>
#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <random>
#include <string>

#include "quell/base/error.hpp"
#include "quell/fem/fe_model.hpp"
#include "quell/fem/structure.hpp"

namespace quell::fem {
namespace {

// Each assembled entry is a sum of a few products of rotated element entries; the dense
// reference sums them in another order. Measured ≤ 2e-16 of the largest entry; a few tens of ε
// (2.2e-16) allowed.
constexpr double kAssemblyRounding = 1e-14;
// Static tip motions from a sparse LDLᵀ of the cantilever's K: the Hermite element is exact for
// end loads, so only the solve's rounding remains, ~ε·cond(K) with cond(K) ~ 1e6 here (measured
// ≤ 2e-11 relative).
constexpr double kStaticTolerance = 1e-9;

using Sparse = Eigen::SparseMatrix<double>;

// max |A − B| / max |B| over all entries (A and B are n × n).
double relative_difference(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B) {
  return (A - B).cwiseAbs().maxCoeff() / B.cwiseAbs().maxCoeff();
}

// A 3D cantilever of length 1.5 m along (1, 2, 2)/3 with a 20 × 30 mm steel rectangle whose
// height points along `up`, clamped at `base`, 8 elements.
std::string cantilever_yaml(const char* theory) {
  return fmt::format(R"(
dimension: 3d
materials: {{steel: {{E: 2.1e11, rho: 7850, nu: 0.3}}}}
sections: {{bar: {{shape: rectangle, width: 0.02, height: 0.03}}}}
nodes: {{base: [0, 0, 0], tip: [0.5, 1.0, 1.0]}}
links: {{beam: {{from: base, to: tip, material: steel, section: bar, elements: 8, up: [1, 0, 0],
               theory: {}}}}}
supports: {{base: fixed}}
)",
                     theory);
}

// Oracle: beam theory's end flexibilities of a cantilever, exact for Hermite elements: axial
// FL/(EA), bending FL³/(3EI) (+ FL/(κGA) with shear deformation) in each principal plane, torsion
// TL/(GJ). Loads along the member's local axes, from the assembled K by a sparse solve.
TEST(Assembly, CantileverTipFlexibilitiesAreClosedForms) {
  for (const char* theory : {"euler_bernoulli", "timoshenko"}) {
    const Structure s = parse_structure(cantilever_yaml(theory));
    const FeModel fe = assemble(s);
    const Eigen::SimplicialLDLT<Sparse> ldlt(fe.K);
    ASSERT_EQ(ldlt.info(), Eigen::Success);
    const Material& steel = s.materials[0];
    const SectionProperties& p = s.sections[0].properties;
    const double L = 1.5, E = steel.E, G = steel.G;
    const bool shear = std::string(theory) == "timoshenko";
    // Local axes: x along the member, z the height (up projected off x), y = z × x.
    const Eigen::Vector3d x = Eigen::Vector3d(1, 2, 2) / 3.0;
    const Eigen::Vector3d z = (Eigen::Vector3d::UnitX() - x.x() * x).normalized();
    const Eigen::Vector3d y = z.cross(x);
    struct Case {
      const char* kind;  // "u" (force) or "r" (moment)
      Eigen::Vector3d direction;
      double flexibility;
    };
    const Case cases[] = {
        {"u", x, L / (E * p.A)},
        {"u", y, L * L * L / (3 * E * p.Iz) + (shear ? L / (p.kappa_y * G * p.A) : 0.0)},
        {"u", z, L * L * L / (3 * E * p.Iy) + (shear ? L / (p.kappa_z * G * p.A) : 0.0)},
        {"r", x, L / (G * p.J)},
    };
    for (const Case& c : cases) {
      Eigen::VectorXd f = Eigen::VectorXd::Zero(fe.dofs.size());
      std::array<Eigen::SparseVector<double>, 3> tip;
      for (int k = 0; k < 3; ++k) {
        tip[std::size_t(k)] = fe.dofs.functional(fmt::format("tip:{}{}", c.kind, "xyz"[k]));
        f += c.direction[k] * Eigen::VectorXd(tip[std::size_t(k)]);
      }
      const Eigen::VectorXd q = ldlt.solve(f);
      Eigen::Vector3d motion;
      for (int k = 0; k < 3; ++k) motion[k] = tip[std::size_t(k)].dot(q);
      EXPECT_LE((motion - c.flexibility * c.direction).norm(), kStaticTolerance * c.flexibility)
          << theory << " " << c.kind << " along " << c.direction.transpose();
    }
  }
}

// A seeded random 3D frame: `nodes` nodes in a 4 m cube joined by a random spanning tree and
// `extra` more links (1–4 elements each, random `up`, both theories and mass models, tube and
// rectangle sections, steel and aluminium), a stiff revolute joint with an oblique axis, lumped
// masses (one at a link station). Supported: node n0 fixed, plus springs between and to ground;
// free: no supports and no springs (mechanisms: 6). `total_mass` is Σ ρAL + Σ lumped masses.
struct RandomFrame {
  std::string yaml;
  double total_mass = 0.0;
};

RandomFrame random_frame(unsigned seed, int nodes, int extra, bool supported) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> coordinate(-2.0, 2.0);
  std::uniform_int_distribution<int> elements(1, 4);
  const double tube_area = std::numbers::pi / 4 * (0.05 * 0.05 - 0.042 * 0.042);
  const double rect_area = 0.02 * 0.03;
  const double density[] = {7850.0, 2700.0};
  std::vector<Eigen::Vector3d> position;
  RandomFrame frame;
  std::string text =
      "dimension: 3d\n"
      "materials: {steel: {E: 2.1e11, rho: 7850, nu: 0.3}, alu: {E: 7e10, rho: 2700, nu: 0.33}}\n"
      "sections: {tube: {shape: tube, diameter: 0.05, thickness: 0.004},\n"
      "           rect: {shape: rectangle, width: 0.02, height: 0.03}}\nnodes:\n";
  for (int i = 0; i < nodes; ++i) {
    position.emplace_back(coordinate(rng), coordinate(rng), coordinate(rng));
    text += fmt::format("  n{}: [{}, {}, {}]\n", i, position.back().x(), position.back().y(),
                        position.back().z());
  }
  std::vector<std::pair<int, int>> links;
  for (int i = 1; i < nodes; ++i)
    links.emplace_back(std::uniform_int_distribution<int>(0, i - 1)(rng), i);
  while (int(links.size()) < nodes - 1 + extra) {
    const int a = std::uniform_int_distribution<int>(0, nodes - 1)(rng);
    const int b = std::uniform_int_distribution<int>(0, nodes - 1)(rng);
    if (a != b && std::find(links.begin(), links.end(), std::pair(a, b)) == links.end() &&
        std::find(links.begin(), links.end(), std::pair(b, a)) == links.end())
      links.emplace_back(a, b);
  }
  text += "links:\n";
  for (std::size_t l = 0; l < links.size(); ++l) {
    const auto [a, b] = links[l];
    const Eigen::Vector3d d = (position[std::size_t(b)] - position[std::size_t(a)]).normalized();
    Eigen::Vector3d up;
    do up = Eigen::Vector3d(coordinate(rng), coordinate(rng), coordinate(rng)).normalized();
    while (up.cross(d).norm() < 0.3);
    const bool tube = l % 2 == 0, steel = l % 3 != 1;
    frame.total_mass += density[steel ? 0 : 1] * (tube ? tube_area : rect_area) *
                        (position[std::size_t(b)] - position[std::size_t(a)]).norm();
    text += fmt::format(
        "  l{}: {{from: n{}, to: n{}, material: {}, section: {}, elements: {}, "
        "up: [{}, {}, {}], theory: {}, mass: {}}}\n",
        l, a, b, steel ? "steel" : "alu", tube ? "tube" : "rect", elements(rng), up.x(), up.y(),
        up.z(), l % 4 == 3 ? "timoshenko" : "euler_bernoulli",
        l % 5 == 4 ? "lumped" : "consistent");
  }
  // The joint at the first node two links meet at, about an oblique axis.
  std::vector<int> degree(std::size_t(nodes), 0);
  for (const auto& [a, b] : links) ++degree[std::size_t(a)], ++degree[std::size_t(b)];
  const int hinge = int(std::find_if(degree.begin(), degree.end(), [](int d) { return d >= 2; }) -
                        degree.begin());
  text += fmt::format(
      "joints: {{hinge: {{type: revolute, node: n{}, axis: [0.48, -0.6, 0.64], stiffness: 3.0e4, "
      "damping: 2.0}}}}\n",
      hinge);
  text +=
      "masses:\n  - {at: n1, mass: 1.5, inertia: [0.1, 0.2, 0.3]}\n"
      "  - {at: l0@0.5L, mass: 0.7}\n";
  frame.total_mass += 1.5 + 0.7;
  if (supported)
    text +=
        "supports: {n0: fixed}\n"
        "springs:\n  - {dofs: [n2:ux, n3:uy], stiffness: 1.0e5}\n"
        "  - {dof: n2:rz, stiffness: 2.0e3}\n";
  else
    text += "mechanisms: 6\n";
  frame.yaml = text;
  return frame;
}

// Adds w·f·fᵀ to A (f over the free DOFs).
void add_outer(const Eigen::VectorXd& f, double w, Eigen::MatrixXd& A) {
  A += w * f * f.transpose();
}

// The functional of the hinge spring of released link l at joint j: θ_link − a·r_node over the
// free DOFs (as the structure format defines it; in a plane a = ez).
Eigen::VectorXd hinge_functional(const FeModel& fe, const Structure& s, const Joint& j, int l) {
  const int end = s.links[std::size_t(l)].from == j.node ? 0 : 1;
  Eigen::VectorXd f = Eigen::VectorXd::Zero(fe.dofs.size());
  for (int k = fe.dimension == Dimension::space ? 0 : 2; k < 3; ++k) {
    const Component c = Component(3 + k);
    for (const auto& [raw, v] : fe.dofs.raw_functional(j.node, l, end, c))
      if (const int i = fe.dofs.free_index(raw); i >= 0) f[i] += j.axis[k] * v;
    for (const auto& [raw, v] : fe.dofs.raw_functional(j.node, -1, end, c))
      if (const int i = fe.dofs.free_index(raw); i >= 0) f[i] -= j.axis[k] * v;
  }
  return f;
}

// The dense K, M, C assembled element by element from the public element matrices: for each
// element Gᵀ·Tᵀ·k·T·G (T = element_rotation, k = frame3d_element, G = the element's gather),
// then the masses, springs and hinge springs/dampers as w·f·fᵀ.
struct Dense {
  Eigen::MatrixXd K, M, C;
};

Dense dense_assembly(const FeModel& fe, const Structure& s) {
  const Eigen::Index n = fe.dofs.size();
  Dense d{Eigen::MatrixXd::Zero(n, n), Eigen::MatrixXd::Zero(n, n), Eigen::MatrixXd::Zero(n, n)};
  for (const FeElement& e : fe.elements) {
    const Eigen::MatrixXd TG = element_rotation(e, fe.dimension) * e.gather;
    const ElementMatrices local = fe.dimension == Dimension::space
                                      ? frame3d_element(e.beam, e.length, e.theory, e.mass)
                                      : frame2d_element(e.beam, e.length, e.theory, e.mass);
    const Eigen::MatrixXd Ke = TG.transpose() * local.K * TG;
    const Eigen::MatrixXd Me = TG.transpose() * local.M * TG;
    for (std::size_t a = 0; a < e.dofs.size(); ++a)
      for (std::size_t b = 0; b < e.dofs.size(); ++b) {
        d.K(e.dofs[a], e.dofs[b]) += Ke(Eigen::Index(a), Eigen::Index(b));
        d.M(e.dofs[a], e.dofs[b]) += Me(Eigen::Index(a), Eigen::Index(b));
      }
  }
  for (const LumpedMass& m : s.masses)
    for (const Component c : node_components(fe.dimension))
      add_outer(Eigen::VectorXd(fe.dofs.functional(DofAddress{m.at, c})),
                int(c) < 3 ? m.mass : m.inertia[int(c) - 3], d.M);
  for (const Spring& sp : s.springs) {
    Eigen::VectorXd f = fe.dofs.functional(sp.a);
    if (sp.b) f -= Eigen::VectorXd(fe.dofs.functional(*sp.b));
    add_outer(f, sp.stiffness, d.K);
  }
  for (const Joint& j : s.joints)
    for (const int l : j.released) {
      const Eigen::VectorXd f = hinge_functional(fe, s, j, l);
      add_outer(f, j.stiffness, d.K);
      add_outer(f, j.damping, d.C);
    }
  return d;
}

// Oracle: an independent dense assembly, element by element, of the same elements (see
// dense_assembly), on seeded random frames with and without supports.
TEST(Assembly, RandomFramesMatchDenseElementByElementAssembly) {
  for (const unsigned seed : {1u, 2u, 3u})
    for (const bool supported : {true, false}) {
      const Structure s = parse_structure(random_frame(seed, 9, 4, supported).yaml);
      const FeModel fe = assemble(s);
      const Dense d = dense_assembly(fe, s);
      EXPECT_LE(relative_difference(Eigen::MatrixXd(fe.K), d.K), kAssemblyRounding) << seed;
      EXPECT_LE(relative_difference(Eigen::MatrixXd(fe.M), d.M), kAssemblyRounding) << seed;
      EXPECT_LE(relative_difference(Eigen::MatrixXd(fe.C), d.C), kAssemblyRounding) << seed;
    }
}

// A plane frame: a portal with a hinged, spring-restrained beam, a lumped mass at a station and
// springs, two elements lumped and one link Timoshenko.
const char* kPlaneFrame = R"(
materials: {steel: {E: 2.1e11, rho: 7850, damping: 0.01}}
sections: {bar: {shape: rectangle, width: 0.02, height: 0.04}}
nodes: {a: [0, 0], b: [0.3, 1.1], c: [1.4, 1.3], d: [1.6, 0]}
links:
  ab: {from: a, to: b, material: steel, section: bar, elements: 3}
  bc: {from: b, to: c, material: steel, section: bar, elements: 4, theory: timoshenko}
  cd: {from: c, to: d, material: steel, section: bar, elements: 2, mass: lumped}
joints: {hinge: {type: revolute, node: c, stiffness: 5.0e3, damping: 0.5}}
supports: {a: fixed, d: pinned}
masses: [{at: bc@0.25L, mass: 0.8, inertia: 0.01}]
springs: [{dofs: [b:ux, c:uy], stiffness: 2.0e4}, {dof: bc@0.25L:rz, stiffness: 1.0e3}]
)";

// Oracle: the same dense element-by-element assembly in a plane (frame2d_element).
TEST(Assembly, PlaneFrameMatchesDenseElementByElementAssembly) {
  const Structure s = parse_structure(kPlaneFrame);
  const FeModel fe = assemble(s);
  const Dense d = dense_assembly(fe, s);
  EXPECT_LE(relative_difference(Eigen::MatrixXd(fe.K), d.K), kAssemblyRounding);
  EXPECT_LE(relative_difference(Eigen::MatrixXd(fe.M), d.M), kAssemblyRounding);
  EXPECT_LE(relative_difference(Eigen::MatrixXd(fe.C), d.C), kAssemblyRounding);
}

// Oracle: kinetic energy of a rigid translation r is the total mass, rᵀ·M·r = Σ ρAL + Σ m
// (consistent and lumped element masses both keep it), and K·r = 0: free random frames.
TEST(Assembly, RigidTranslationGivesTotalMass) {
  for (const unsigned seed : {4u, 5u}) {
    const RandomFrame frame = random_frame(seed, 12, 6, false);
    const FeModel fe = assemble(parse_structure(frame.yaml));
    for (const char* axis : {":ux", ":uy", ":uz"}) {
      Eigen::VectorXd r = Eigen::VectorXd::Zero(fe.dofs.size());
      for (Eigen::Index i = 0; i < r.size(); ++i)
        if (fe.dofs.names()[std::size_t(i)].ends_with(axis)) r[i] = 1.0;
      EXPECT_NEAR(r.dot(fe.M * r) / frame.total_mass, 1.0, kAssemblyRounding) << axis;
      EXPECT_LE((fe.K * r).norm(), kAssemblyRounding * fe.K.norm()) << axis;
    }
  }
}

// Oracle: the definitions — K and M equal their transposes entry by entry, and the same bits come
// out whatever the thread count (each entry sums its elements in element order).
TEST(Assembly, ExactlySymmetricAndTheSameForEveryThreadCount) {
  const Structure s = parse_structure(random_frame(6, 40, 20, true).yaml);
  const FeModel one = assemble(s, {.threads = 1});
  for (const Sparse* A : {&one.K, &one.M, &one.C}) {
    const Sparse At = A->transpose();
    EXPECT_EQ((*A - At).cwiseAbs().sum(), 0.0);
  }
  for (const int threads : {2, 3, 8}) {
    const FeModel many = assemble(s, {.threads = threads});
    for (const auto& [a, b] : {std::pair(&one.K, &many.K), std::pair(&one.M, &many.M)}) {
      ASSERT_EQ(a->nonZeros(), b->nonZeros()) << threads;
      EXPECT_TRUE(
          std::equal(a->outerIndexPtr(), a->outerIndexPtr() + a->cols() + 1, b->outerIndexPtr()));
      EXPECT_TRUE(
          std::equal(a->innerIndexPtr(), a->innerIndexPtr() + a->nonZeros(), b->innerIndexPtr()));
      EXPECT_TRUE(std::equal(a->valuePtr(), a->valuePtr() + a->nonZeros(), b->valuePtr()))
          << threads << " threads";
    }
  }
}

// An element error raised on a worker thread reaches the caller (a structure built in code, past
// the file reader's checks).
TEST(Assembly, ElementErrorsPropagateFromEveryThread) {
  Structure s = parse_structure(random_frame(7, 12, 4, true).yaml);
  s.materials[0].E = -1.0;
  for (const int threads : {1, 2, 3})
    EXPECT_THAT([&] { (void)assemble(s, {.threads = threads}); },
                ::testing::ThrowsMessage<InvalidArgument>(
                    ::testing::HasSubstr("frame element: need E, rho, A, Iy > 0, got -1")));
}

TEST(Assembly, NegativeThreadCountIsRejected) {
  EXPECT_THAT([] { (void)assemble(parse_structure(cantilever_yaml("euler_bernoulli")), {-1}); },
              ::testing::ThrowsMessage<InvalidArgument>(
                  ::testing::HasSubstr("options.threads: expected >= 0, got -1")));
}

}  // namespace
}  // namespace quell::fem
