// Nodal assembly of a frame structure: element matrices rotated to global axes (Tᵀ·k·T, block
// by block), gathered through each element end's DOF functionals (a double node at revolute
// joints), plus lumped masses, springs, joint springs/dampers and prismatic joints' bearings;
// rigid-body motions from the kinematics. Cook, Malkus, Plesha and Witt, "Concepts and Applications
// of Finite Element Analysis", 4th ed., §2.5 (assembly) and §9.2 (constraints by transformation).
#include <fmt/format.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cassert>
#include <numeric>
#include <optional>
#include <thread>

#include "fem/clique_assembly.hpp"
#include "fem/mesh.hpp"
#include "fem/prismatic_joint.hpp"
#include "fem/rigid_body_modes.hpp"
#include "quell/base/error.hpp"
#include "quell/base/run_tasks.hpp"
#include "quell/fem/fe_model.hpp"

namespace quell::fem {
namespace {

using Triplets = std::vector<Eigen::Triplet<double>>;
using RawFunctional = DofMap::RawFunctional;

RawFunctional difference(RawFunctional a, const RawFunctional& b) {
  for (const auto& [r, c] : b) a.emplace_back(r, -c);
  return a;
}

// Elements per thread below which another thread does not pay: an element costs ~5 µs of the
// whole assembly (16 k instructions per element on the 1e5-DOF grillage, callgrind), so 2000 are
// ~10 ms, against ~0.1 ms to start a thread and the imbalance of a loaded machine.
constexpr std::size_t kElementsPerThread = 2000;

// Builds the k-th element of link l, whose frame is `frame`; `components` are the dimension's
// node components.
FeElement make_element(const Structure& s, const Mesh& mesh, int l, std::size_t k,
                       const Eigen::Matrix3d& frame, std::span<const Component> components) {
  const Link& link = s.links[std::size_t(l)];
  const std::vector<int>& nodes = mesh.dofs.link_nodes(l);
  const int a = nodes[k], b = nodes[k + 1];
  const Material& mat = s.materials[std::size_t(link.material)];
  FeElement e;
  e.link = l;
  e.length = (mesh.position[std::size_t(b)] - mesh.position[std::size_t(a)]).norm();
  e.frame = frame;
  e.beam = {mat.E, mat.G, mat.rho, s.sections[std::size_t(link.section)].properties};
  e.theory = link.theory;
  e.mass = link.mass;
  std::array<DofMap::RawTerms, 12> rows;
  std::array<int, 12> terms{};
  std::size_t count = 0;
  for (int end = 0; end < 2; ++end) {
    const bool link_end = (end == 0 && k == 0) || (end == 1 && k + 2 == nodes.size());
    for (Component c : components) {
      terms[count] = mesh.dofs.raw_terms(end == 0 ? a : b, link_end ? l : -1, end, c, rows[count]);
      ++count;
    }
  }
  // The free DOFs in order of first appearance, then G(r, column of DOF) = coefficient.
  std::array<int, kMaxCliqueDofs> free{};
  std::size_t size = 0;
  auto column = [&](int i) {
    return std::find(free.begin(), free.begin() + size, i) - free.begin();
  };
  for (std::size_t r = 0; r < count; ++r)
    for (int t = 0; t < terms[r]; ++t)
      if (const int i = mesh.dofs.free_index(rows[r][std::size_t(t)].first);
          i >= 0 && column(i) == std::ptrdiff_t(size)) {
        assert(size < free.size());  // 7 raw DOFs per end at most (DofMap::kMaxTerms)
        free[size++] = i;
      }
  e.dofs.assign(free.begin(), free.begin() + size);
  e.gather = Eigen::MatrixXd::Zero(Eigen::Index(count), Eigen::Index(size));
  for (std::size_t r = 0; r < count; ++r)
    for (int t = 0; t < terms[r]; ++t)
      if (const int i = mesh.dofs.free_index(rows[r][std::size_t(t)].first); i >= 0)
        e.gather(Eigen::Index(r), column(i)) += rows[r][std::size_t(t)].second;
  return e;
}

// The elements of every link, in link order, built by `threads` threads.
std::vector<FeElement> make_elements(const Structure& s, const Mesh& mesh, int threads) {
  std::vector<std::size_t> first{0};  // per link: the index of its first element
  for (std::size_t l = 0; l < s.links.size(); ++l)
    first.push_back(first.back() + mesh.dofs.link_nodes(int(l)).size() - 1);
  std::vector<Eigen::Matrix3d> frames;
  for (const Link& link : s.links) frames.push_back(link_frame(s, link));
  const std::vector<Component> components = node_components(s.dimension);
  std::vector<FeElement> elements(first.back());
  run_tasks(threads, [&](int t) {
    const std::size_t lo = elements.size() * std::size_t(t) / std::size_t(threads);
    const std::size_t hi = elements.size() * std::size_t(t + 1) / std::size_t(threads);
    std::size_t l = std::size_t(std::upper_bound(first.begin(), first.end(), lo) - first.begin());
    for (std::size_t i = lo; i < hi; ++i) {
      while (first[l] <= i) ++l;  // element i belongs to link l − 1
      elements[i] = make_element(s, mesh, int(l - 1), i - first[l - 1], frames[l - 1], components);
    }
  });
  return elements;
}

// The 3 × 3 block of the element rotation: the frame, in a plane its x–y part and rz unchanged.
Eigen::Matrix3d block_rotation(const Eigen::Matrix3d& frame, Dimension d) {
  if (d == Dimension::space) return frame;
  Eigen::Matrix3d t = Eigen::Matrix3d::Identity();
  t.topLeftCorner<2, 2>() = frame.topLeftCorner<2, 2>();
  return t;
}

template <int N>
FixedElementMatrices<N> local_fixed(const FeElement& e) {
  if constexpr (N == 6)
    return frame2d_element_fixed(e.beam, e.length, e.theory, e.mass);
  else
    return frame3d_element_fixed(e.beam, e.length, e.theory, e.mass);
}

// Copies the upper triangle of A to its lower one.
template <class Matrix>
void mirror_upper(Matrix& A) {
  for (Eigen::Index j = 0; j < A.cols(); ++j)
    for (Eigen::Index i = j + 1; i < A.rows(); ++i) A(i, j) = A(j, i);
}

// Tᵀ·k·T for T = diag(t, …, t) (3 × 3 blocks t), block by block: the upper blocks tᵀ·k_ab·t,
// the lower triangle mirrored, so the result is exactly symmetric.
template <int N>
FixedElementMatrices<N> global_fixed(const FeElement& e) {
  constexpr Dimension d = N == 6 ? Dimension::plane : Dimension::space;
  const FixedElementMatrices<N> local = local_fixed<N>(e);
  const Eigen::Matrix3d t = block_rotation(e.frame, d);
  FixedElementMatrices<N> g;
  for (int a = 0; a < N / 3; ++a)
    for (int b = a; b < N / 3; ++b) {
      g.K.template block<3, 3>(3 * a, 3 * b).noalias() =
          t.transpose() * local.K.template block<3, 3>(3 * a, 3 * b) * t;
      g.M.template block<3, 3>(3 * a, 3 * b).noalias() =
          t.transpose() * local.M.template block<3, 3>(3 * a, 3 * b) * t;
    }
  mirror_upper(g.K);
  mirror_upper(g.M);
  return g;
}

// Gᵀ·g·G over the element's free DOFs (G = e.gather). When each column of G is a unit vector (no
// hinge with an oblique axis), a selection of g's entries.
// The row of G's only nonzero in each column when that nonzero is 1 (G selects entries), or
// nothing.
std::optional<std::array<Eigen::Index, kMaxCliqueDofs>> selected_rows(const Eigen::MatrixXd& G) {
  std::array<Eigen::Index, kMaxCliqueDofs> row{};
  for (Eigen::Index c = 0; c < G.cols(); ++c) {
    const double* column = G.data() + c * G.rows();
    Eigen::Index hit = -1;
    for (Eigen::Index r = 0; r < G.rows(); ++r)
      if (column[r] != 0.0) {
        if (hit >= 0 || column[r] != 1.0) return std::nullopt;
        hit = r;
      }
    if (hit < 0) return std::nullopt;
    row[std::size_t(c)] = hit;
  }
  return row;
}

// Gᵀ·g·G over the element's free DOFs (G = e.gather). When each column of G is a unit vector (no
// hinge with an oblique axis), a selection of g's entries: g itself for an element whose DOFs are
// all free and in order.
template <int N>
void gathered_blocks(const FeElement& e, CliqueMatrix& K, CliqueMatrix& M) {
  const FixedElementMatrices<N> g = global_fixed<N>(e);
  const Eigen::Index size = Eigen::Index(e.dofs.size());
  if (const auto row = selected_rows(e.gather)) {
    bool identity = size == N;
    for (Eigen::Index c = 0; c < size && identity; ++c) identity = (*row)[std::size_t(c)] == c;
    if (identity) {
      K = g.K;
      M = g.M;
      return;
    }
    K.resize(size, size);
    M.resize(size, size);
    for (Eigen::Index b = 0; b < size; ++b)
      for (Eigen::Index a = 0; a < size; ++a) {
        K(a, b) = g.K((*row)[std::size_t(a)], (*row)[std::size_t(b)]);
        M(a, b) = g.M((*row)[std::size_t(a)], (*row)[std::size_t(b)]);
      }
    return;
  }
  const Eigen::Matrix<double, N, Eigen::Dynamic, Eigen::ColMajor, N, kMaxCliqueDofs> G = e.gather;
  K.noalias() = G.transpose().lazyProduct(g.K.lazyProduct(G).eval());
  M.noalias() = G.transpose().lazyProduct(g.M.lazyProduct(G).eval());
  mirror_upper(K);
  mirror_upper(M);
}

// A weighted outer product w·f·fᵀ over the free DOFs.
struct Outer {
  std::vector<int> dofs;             // distinct free DOFs
  std::vector<double> coefficients;  // f on them
  double weight = 0.0;
  bool mass = false;  // adds to M (true) or K
};

// f over the free DOFs: fixed DOFs dropped, repeated ones summed.
Outer free_outer(const DofMap& dofs, const RawFunctional& f, double w, bool mass) {
  Outer o{{}, {}, w, mass};
  for (const auto& [raw, coefficient] : f)
    if (const int i = dofs.free_index(raw); i >= 0) {
      const auto at = std::find(o.dofs.begin(), o.dofs.end(), i) - o.dofs.begin();
      if (at == Eigen::Index(o.dofs.size())) {
        o.dofs.push_back(i);
        o.coefficients.push_back(coefficient);
      } else {
        o.coefficients[std::size_t(at)] += coefficient;
      }
    }
  return o;
}

// Adds w·f·fᵀ (f over free DOFs) to a triplet list.
void add_outer(const Outer& o, Triplets& t) {
  for (std::size_t a = 0; a < o.dofs.size(); ++a)
    for (std::size_t b = 0; b < o.dofs.size(); ++b)
      t.emplace_back(o.dofs[a], o.dofs[b], o.weight * (o.coefficients[a] * o.coefficients[b]));
}

// Relative rotation of each released link at a revolute joint: θ_link − a·r_node.
std::vector<std::pair<const Joint*, RawFunctional>> hinge_rotations(const Structure& s,
                                                                    const DofMap& dofs) {
  std::vector<std::pair<const Joint*, RawFunctional>> out;
  for (const Joint& j : s.joints)
    for (int l : j.released) {
      const Link& link = s.links[std::size_t(l)];
      const int end = link.from == j.node ? 0 : 1;
      RawFunctional own, node;
      if (s.dimension == Dimension::plane) {
        own = dofs.raw_functional(j.node, l, end, Component::rz);
        node = dofs.raw_functional(j.node, -1, end, Component::rz);
      } else {
        for (int k = 0; k < 3; ++k) {
          const Component c = Component(3 + k);
          for (auto [r, v] : dofs.raw_functional(j.node, l, end, c))
            own.emplace_back(r, j.axis[k] * v);
          for (auto [r, v] : dofs.raw_functional(j.node, -1, end, c))
            node.emplace_back(r, j.axis[k] * v);
        }
      }
      out.emplace_back(&j, difference(own, node));
    }
  return out;
}

void check_connected(const Structure& s) {
  std::vector<int> parent(s.nodes.size());
  std::iota(parent.begin(), parent.end(), 0);
  auto root = [&](int i) {
    while (parent[std::size_t(i)] != i)
      i = parent[std::size_t(i)] = parent[std::size_t(parent[std::size_t(i)])];
    return i;
  };
  auto node_of = [&](const PointRef& p) {
    return p.node >= 0 ? p.node : s.links[std::size_t(p.link)].from;
  };
  for (const Link& l : s.links) parent[std::size_t(root(l.from))] = root(l.to);
  for (const Spring& sp : s.springs)
    if (sp.b) parent[std::size_t(root(node_of(sp.a.at)))] = root(node_of(sp.b->at));
  for (const PrismaticJoint& j : s.prismatic_joints)
    parent[std::size_t(root(s.links[std::size_t(j.outer)].from))] =
        root(s.links[std::size_t(j.inner)].from);
  for (std::size_t n = 1; n < s.nodes.size(); ++n)
    if (root(int(n)) != root(0)) {
      const Node& node = s.nodes[n];
      throw FileError(fmt::format(
          "{}:{}:{}: nodes.{}: the structure is disconnected: node '{}' is not connected to "
          "node '{}' by links or springs",
          s.file, node.where.line, node.where.column, node.name, node.name, s.nodes[0].name));
    }
}

void check_mechanisms(const Structure& s, Eigen::Index rigid) {
  if (rigid == s.mechanisms) return;
  const SourceLocation w = s.mechanisms_where;
  throw FileError(fmt::format(
      "{}:{}:{}: mechanisms: the structure has {} rigid-body mode(s) but declares {}; {}", s.file,
      w.line, w.column, rigid, s.mechanisms,
      rigid > s.mechanisms
          ? fmt::format("it is under-constrained: add supports, springs or joint stiffness, or "
                        "declare `mechanisms: {}`",
                        rigid)
          : fmt::format("declare `mechanisms: {}`", rigid)));
}

}  // namespace

Eigen::MatrixXd element_rotation(const FeElement& e, Dimension d) {
  const Eigen::Matrix3d t = block_rotation(e.frame, d);
  const int blocks = d == Dimension::plane ? 2 : 4;
  Eigen::MatrixXd T = Eigen::MatrixXd::Zero(3 * blocks, 3 * blocks);
  for (int b = 0; b < blocks; ++b) T.block<3, 3>(3 * b, 3 * b) = t;
  return T;
}

ElementMatrices local_element_matrices(const FeElement& e, Dimension d) {
  return d == Dimension::plane ? frame2d_element(e.beam, e.length, e.theory, e.mass)
                               : frame3d_element(e.beam, e.length, e.theory, e.mass);
}

ElementMatrices global_element_matrices(const FeElement& e, Dimension d) {
  if (d == Dimension::plane) {
    const FixedElementMatrices<6> g = global_fixed<6>(e);
    return {g.K, g.M};
  }
  const FixedElementMatrices<12> g = global_fixed<12>(e);
  return {g.K, g.M};
}

FeModel assemble(const Structure& s, const AssemblyOptions& options) {
  require(options.threads >= 0, "assemble: options.threads: expected >= 0, got {}",
          options.threads);
  check_connected(s);
  std::size_t element_estimate = 0;  // before stations split links: enough to pick a count
  for (const Link& link : s.links) element_estimate += std::size_t(std::max(link.elements, 1));
  const int threads =
      options.threads > 0
          ? options.threads
          : int(std::clamp<std::size_t>(element_estimate / kElementsPerThread, 1,
                                        std::max(1u, std::thread::hardware_concurrency())));
  Mesh mesh = MeshBuilder::build(s, threads);
  FeModel fe;
  fe.dimension = s.dimension;
  fe.elements = make_elements(s, mesh, threads);
  fe.element_damping.reserve(fe.elements.size());
  for (const FeElement& e : fe.elements)
    fe.element_damping.push_back(
        s.materials[std::size_t(s.links[std::size_t(e.link)].material)].damping_ratio);

  std::vector<Outer> outers;  // lumped masses, springs, stiff hinges; after the elements
  for (const LumpedMass& m : s.masses)
    for (Component c : node_components(s.dimension)) {
      const double w = int(c) < 3 ? m.mass : m.inertia[int(c) - 3];
      if (w > 0.0)
        outers.push_back(free_outer(mesh.dofs, mesh.dofs.raw_functional(m.at, c), w, true));
    }
  std::vector<RawFunctional> held;
  for (const Spring& sp : s.springs) {
    RawFunctional f = mesh.dofs.raw_functional(sp.a.at, sp.a.component);
    if (sp.b) f = difference(f, mesh.dofs.raw_functional(sp.b->at, sp.b->component));
    outers.push_back(free_outer(mesh.dofs, f, sp.stiffness, false));
    held.push_back(f);
  }
  for (BearingSpring& b : bearing_springs(s, mesh.dofs)) {
    outers.push_back(free_outer(mesh.dofs, b.f, b.stiffness, false));
    held.push_back(std::move(b.f));
  }
  Triplets C;
  for (const auto& [joint, f] : hinge_rotations(s, mesh.dofs)) {
    if (joint->stiffness > 0.0) {
      outers.push_back(free_outer(mesh.dofs, f, joint->stiffness, false));
      held.push_back(f);
    }
    if (joint->damping > 0.0) add_outer(free_outer(mesh.dofs, f, joint->damping, false), C);
  }

  Cliques cliques;
  cliques.reserve(fe.elements.size() + outers.size(),
                  fe.elements.size() * std::size_t(kMaxCliqueDofs));
  for (const FeElement& e : fe.elements) cliques.add(e.dofs);
  for (const Outer& o : outers) cliques.add(o.dofs);
  const int elements = int(fe.elements.size());
  auto blocks = [&](int c, CliqueMatrix& K, CliqueMatrix& M) {
    if (c < elements) {
      const FeElement& e = fe.elements[std::size_t(c)];
      if (s.dimension == Dimension::plane)
        gathered_blocks<6>(e, K, M);
      else
        gathered_blocks<12>(e, K, M);
      return;
    }
    const Outer& o = outers[std::size_t(c - elements)];
    const Eigen::Index size = Eigen::Index(o.dofs.size());
    K.setZero(size, size);
    M.setZero(size, size);
    CliqueMatrix& A = o.mass ? M : K;
    for (Eigen::Index b = 0; b < size; ++b)
      for (Eigen::Index a = 0; a < size; ++a)
        A(a, b) = o.weight * (o.coefficients[std::size_t(a)] * o.coefficients[std::size_t(b)]);
  };
  const Eigen::Index n = mesh.dofs.size();
  Eigen::SparseMatrix<double> pattern = clique_pattern(n, cliques, threads);
  fe.K = pattern;
  fe.M.swap(pattern);
  assemble_cliques(cliques, blocks, threads, fe.K, fe.M);
  fe.C.resize(n, n);
  fe.C.setFromTriplets(C.begin(), C.end());
  fe.rigid_modes = rigid_body_modes(s, mesh, held);
  check_mechanisms(s, fe.rigid_modes.cols());
  fe.dofs = std::move(mesh.dofs);
  return fe;
}

}  // namespace quell::fem
