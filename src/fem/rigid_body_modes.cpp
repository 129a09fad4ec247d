// Kinematic rigid-body modes. Unknowns: the free DOFs at the structure's nodes and the hinges'
// own rotations (rotations scaled by the structure's size). Each link must move rigidly, which
// ties its end values: r₁ = r₀ and u₁ = u₀ + r₀ × (p₁ − p₀) (6 equations in space, 3 in a
// plane); springs and stiff hinges stay unstretched. These constraints form a sparse matrix C
// (a few entries per row); its null space spans the rigid-body motions. It comes from a
// rank-revealing sparse QR of Cᵀ = Q R (T. A. Davis, "Algorithm 915, SuiteSparseQR", ACM TOMS
// 38(1), 2011, with Heath's rank detection, SIAM J. Sci. Stat. Comput. 3(2), 1982): with rank k,
// the trailing columns of Q span null(C) orthonormally. Interior mesh nodes follow their link's
// rigid motion.
#include "fem/rigid_body_modes.hpp"

#include <Eigen/CholmodSupport>
#include <Eigen/SparseCore>
#include <algorithm>
#include <cmath>
#include <suitesparse/SuiteSparseQR.hpp>

#include "quell/base/error.hpp"

namespace quell::fem {
namespace {

// A column of Cᵀ (a constraint) whose part outside the span of the earlier columns has 2-norm
// below this fraction of the largest column norm is dependent (Heath's test). The constraints
// have entries ±1 and lever arms ≤ 1 after scaling rotations by the structure's size, so
// rounding leaves ~1e-15 and a genuine mechanism-removing constraint leaves O(1).
constexpr double kRankTolerance = 1e-9;

using Row = Eigen::SparseVector<double>;  // a linear functional of the unknowns
using LongSparse = Eigen::SparseMatrix<double, Eigen::ColMajor, SuiteSparse_long>;

// r × d for a rotation r given by its components (in a plane only rz = rot[2]): its translation
// components. Row is a functional of the unknowns or its values in the rigid modes.
template <class R>
std::vector<R> rotation_cross(const std::vector<R>& rot, const Eigen::Vector3d& d, int nt) {
  if (nt == 2) return {R(-d.y() * rot[2]), R(d.x() * rot[2])};  // rz ez × d = rz (−dy, dx)
  const R &rx = rot[3], &ry = rot[4], &rz = rot[5];
  return {R(ry * d.z() - rz * d.y()), R(rz * d.x() - rx * d.z()), R(rx * d.y() - ry * d.x())};
}

class Kinematics {
 public:
  Kinematics(const Structure& s, const Mesh& mesh) : s_(s), mesh_(mesh) {
    nd_ = s.dimension == Dimension::plane ? 3 : 6;
    nt_ = s.dimension == Dimension::plane ? 2 : 3;
    const int nodes = int(mesh.position.size());
    column_.assign(std::size_t(mesh.raw_size), -1);
    for (int r = 0; r < mesh.raw_size; ++r) {
      const bool node_dof = r < nodes * nd_;
      if (mesh.dofs.free_index(r) >= 0 && (!node_dof || mesh.owner[std::size_t(r / nd_)] < 0))
        column_[std::size_t(r)] = unknowns_++;
    }
    for (const Node& n : s.nodes)
      length_ = std::max(length_, (n.position - s.nodes[0].position).norm());
  }

  int unknowns() const { return unknowns_; }

  // Raw DOF r as a row over the unknowns: a structure-node or hinge DOF directly, an interior
  // node's DOF through its link's rigid motion from the link's first end.
  Row row(int r) const {
    Row x(unknowns_);
    if (mesh_.dofs.free_index(r) < 0) return x;
    if (const int c = column_[std::size_t(r)]; c >= 0) {
      x.insert(c) = is_rotation(r) ? 1.0 / length_ : 1.0;
      return x;
    }
    const int node = r / nd_, link = mesh_.owner[std::size_t(node)];
    return interior(end_rows(link, 0), link, node, r % nd_);
  }

  Row row(const DofMap::RawFunctional& f) const {
    Row x(unknowns_);
    for (const auto& [raw, coefficient] : f) x += coefficient * row(raw);
    return x;
  }

  // The link's rigidity: r₁ − r₀ = 0 and u₁ − u₀ − r₀ × d = 0.
  void link_constraints(int link, std::vector<Row>& rows) const {
    const Link& l = s_.links[std::size_t(link)];
    const std::vector<Row> a = end_rows(link, 0), b = end_rows(link, 1);
    const std::vector<Row> cross = rotation_cross(
        a, s_.nodes[std::size_t(l.to)].position - s_.nodes[std::size_t(l.from)].position, nt_);
    for (std::size_t i = 0; i < std::size_t(nd_); ++i)
      rows.push_back(i < std::size_t(nt_) ? Row(b[i] - a[i] - cross[i]) : Row(b[i] - a[i]));
  }

  // The rigid motions on the free DOFs (n_free × r) for the unknowns' values `null`
  // (unknowns × r). Each link's first end is evaluated once, so the cost is O(nnz · r).
  Eigen::MatrixXd motion(const Eigen::MatrixXd& null) const {
    std::vector<std::vector<Eigen::RowVectorXd>> ends(s_.links.size());
    for (std::size_t l = 0; l < ends.size(); ++l)
      for (const Row& e : end_rows(int(l), 0)) ends[l].push_back(value(e, null));
    Eigen::MatrixXd modes(mesh_.dofs.size(), null.cols());
    for (int r = 0; r < mesh_.raw_size; ++r) {
      const int i = mesh_.dofs.free_index(r);
      if (i < 0) continue;
      const int node = r / nd_;
      if (column_[std::size_t(r)] >= 0) {
        modes.row(i) = value(row(r), null);
      } else {
        const int link = mesh_.owner[std::size_t(node)];
        modes.row(i) = interior(ends[std::size_t(link)], link, node, r % nd_);
      }
    }
    return modes;
  }

 private:
  bool is_rotation(int r) const { return r >= int(mesh_.position.size()) * nd_ || r % nd_ >= nt_; }

  // The rows of the end `end` of `link`: its translations, then rotations.
  std::vector<Row> end_rows(int link, int end) const {
    const Link& l = s_.links[std::size_t(link)];
    std::vector<Row> rows;
    for (Component c : node_components(s_.dimension))
      rows.push_back(row(mesh_.dofs.raw_functional(end == 0 ? l.from : l.to, link, end, c)));
    return rows;
  }

  // DOF `slot` of interior `node` of `link` from the motion `end` of the link's first end.
  template <class R>
  R interior(const std::vector<R>& end, int link, int node, int slot) const {
    if (slot >= nt_) return end[std::size_t(slot)];
    const Link& l = s_.links[std::size_t(link)];
    const Eigen::Vector3d d =
        mesh_.position[std::size_t(node)] - s_.nodes[std::size_t(l.from)].position;
    return R(end[std::size_t(slot)] + rotation_cross(end, d, nt_)[std::size_t(slot)]);
  }

  // x · null for a sparse row x.
  static Eigen::RowVectorXd value(const Row& x, const Eigen::MatrixXd& null) {
    Eigen::RowVectorXd v = Eigen::RowVectorXd::Zero(null.cols());
    for (Row::InnerIterator it(x); it; ++it) v += it.value() * null.row(it.index());
    return v;
  }

  const Structure& s_;
  const Mesh& mesh_;
  int nd_ = 3, nt_ = 2;
  int unknowns_ = 0;
  double length_ = 1.0;
  std::vector<int> column_;  // raw → unknown (structure-node and hinge DOFs), −1 otherwise
};

// Cᵀ: column j is constraint row j (unknowns × constraints), built from triplets in O(nnz).
LongSparse constraints_transposed(const std::vector<Row>& rows, int unknowns) {
  std::vector<Eigen::Triplet<double, SuiteSparse_long>> t;
  for (std::size_t j = 0; j < rows.size(); ++j)
    for (Row::InnerIterator it(rows[j]); it; ++it)
      if (it.value() != 0.0) t.emplace_back(it.index(), SuiteSparse_long(j), it.value());
  LongSparse Ct(unknowns, SuiteSparse_long(rows.size()));
  Ct.setFromTriplets(t.begin(), t.end());
  return Ct;
}

// The workspace of SuiteSparseQR (its 64-bit-index CHOLMOD interface).
class QrCommon {
 public:
  QrCommon() { cholmod_l_start(&c_); }
  ~QrCommon() { cholmod_l_finish(&c_); }
  QrCommon(const QrCommon&) = delete;
  QrCommon& operator=(const QrCommon&) = delete;
  cholmod_common* get() { return &c_; }

 private:
  cholmod_common c_;
};

// Orthonormal basis (unknowns × (unknowns − rank)) of null(C) from the QR of Cᵀ, rank by
// Heath's test with tolerance kRankTolerance · max ‖Cᵀ(:, j)‖₂.
Eigen::MatrixXd null_space(LongSparse& Ct) {
  const Eigen::Index m = Ct.rows();
  double largest = 0.0;
  for (Eigen::Index j = 0; j < Ct.cols(); ++j) largest = std::max(largest, Ct.col(j).norm());
  if (largest == 0.0) return Eigen::MatrixXd::Identity(m, m);  // nothing constrains the motion
  QrCommon common;
  cholmod_sparse A = Eigen::viewAsCholmod(Eigen::Ref<LongSparse>(Ct));
  SuiteSparseQR_factorization<double>* qr = SuiteSparseQR_factorize<double>(
      SPQR_ORDERING_DEFAULT, kRankTolerance * largest, &A, common.get());
  require<NumericalError>(qr != nullptr,
                          "rigid-body modes: the sparse QR of the {}×{} kinematic constraints "
                          "failed (SuiteSparseQR status {})",
                          Ct.cols(), m, common.get()->status);
  const Eigen::Index nullity = m - Eigen::Index(qr->rank);
  Eigen::MatrixXd E = Eigen::MatrixXd::Zero(m, nullity);  // e_{rank+1} … e_m
  E.bottomRows(nullity).setIdentity();
  cholmod_dense X = Eigen::viewAsCholmod(E);
  cholmod_dense* Y = SuiteSparseQR_qmult<double>(SPQR_QX, qr, &X, common.get());
  SuiteSparseQR_free(&qr, common.get());
  require<NumericalError>(Y != nullptr, "rigid-body modes: applying Q failed (status {})",
                          common.get()->status);
  Eigen::MatrixXd null = Eigen::Map<const Eigen::MatrixXd>(static_cast<double*>(Y->x), m, nullity);
  cholmod_l_free_dense(&Y, common.get());
  // Heath's method drops columns of norm ≤ tol, so ‖C·null‖_F ≤ tol·√(constraints); twice that
  // leaves room for rounding. More means a rank decision went wrong.
  const double bound = 2.0 * kRankTolerance * largest * std::sqrt(double(Ct.cols()));
  const double residual = (Ct.transpose() * null).norm();
  require<NumericalError>(residual <= bound,
                          "rigid-body modes: the kinematic null space has residual ‖C·N‖ = {:.3g} "
                          "> {:.3g}: the rank of the constraints is ill-determined",
                          residual, bound);
  return null;
}

}  // namespace

Eigen::MatrixXd rigid_body_modes(const Structure& s, const Mesh& mesh,
                                 const std::vector<DofMap::RawFunctional>& held) {
  const Kinematics k(s, mesh);
  if (k.unknowns() == 0) return Eigen::MatrixXd(mesh.dofs.size(), 0);  // every node held
  std::vector<Row> rows;
  for (std::size_t l = 0; l < s.links.size(); ++l) k.link_constraints(int(l), rows);
  for (const auto& f : held) rows.push_back(k.row(f));
  LongSparse Ct = constraints_transposed(rows, k.unknowns());
  const Eigen::MatrixXd null = null_space(Ct);
  return k.motion(null);
}

}  // namespace quell::fem
