// mussv against μ known exactly: one full block (μ = σ̄), rank-one matrices (closed forms for
// complex and real scalars), a single repeated scalar (μ = ρ), 2×2 cases worked by hand, the
// SLICOT AB13MD example; and invariants on random matrices: lower ≤ upper, the returned Δ makes
// I − MΔ singular with σ̄(Δ) = 1/lower, the returned scalings certify the upper bound.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

#include "quell/base/error.hpp"
#include "quell/robust/mussv.hpp"
#include "robust/mu_bounds.hpp"
#include "thrown_message.hpp"

namespace quell {
namespace {

// AB13MD iterates to its internal threshold; its bound on cases where the D/G bound is exact
// agrees with the closed forms to ~1e-6 relative (measured: see each test).
constexpr double kAb13mdTolerance = 1e-5;
// quell's smoothed BFGS minimization stops at a relative change of 1e-13 in the smoothed value;
// on non-smooth optima (coalescing eigenvalues) it reaches ~1e-6 relative.
constexpr double kDgTolerance = 1e-5;
// The power iteration's lower bound is an eigenvalue computed in double precision.
constexpr double kLowerTolerance = 1e-9;
// I − MΔ is singular to rounding: σ_min(I − MΔ) ≤ this for the returned Δ.
constexpr double kSingularTolerance = 1e-8;

ComplexMatrix random_complex(Eigen::Index rows, Eigen::Index cols, std::mt19937_64& generator) {
  std::normal_distribution<double> normal;
  ComplexMatrix M(rows, cols);
  for (Eigen::Index k = 0; k < M.size(); ++k) M(k) = Complex(normal(generator), normal(generator));
  return M;
}

double sigma_max(const ComplexMatrix& M) {
  return Eigen::JacobiSVD<ComplexMatrix>(M).singularValues()(0);
}

double spectral_radius(const ComplexMatrix& M) {
  return Eigen::ComplexEigenSolver<ComplexMatrix>(M, false).eigenvalues().cwiseAbs().maxCoeff();
}

// The checks every result must pass whatever μ is: lower ≤ upper, the scalings certify upper,
// and the returned Δ is in the structure, has σ̄(Δ) = 1/lower and makes I − MΔ singular.
void expect_consistent(const ComplexMatrix& M, const BlockStructure& blocks, const MussvResult& r) {
  EXPECT_LE(r.lower, r.upper * (1 + kDgTolerance)) << to_string(blocks);
  EXPECT_LE(mu_scaled_bound(M, blocks, r.D, r.G), r.upper * (1 + kDgTolerance))
      << to_string(blocks);
  ASSERT_EQ(r.Delta.rows(), perturbation_rows(blocks));
  ASSERT_EQ(r.Delta.cols(), perturbation_cols(blocks));
  if (r.lower == 0.0) return;
  EXPECT_NEAR(sigma_max(r.Delta) * r.lower, 1.0, kLowerTolerance) << to_string(blocks);
  const ComplexMatrix I = ComplexMatrix::Identity(M.rows(), M.rows());
  const Eigen::JacobiSVD<ComplexMatrix> svd(I - M * r.Delta);
  EXPECT_LE(svd.singularValues()(M.rows() - 1), kSingularTolerance * (1 + sigma_max(M) / r.lower))
      << to_string(blocks);
  // Δ block diagonal in the structure: zero off the blocks, δI for repeated scalars, real δ.
  ComplexMatrix rest = r.Delta;
  const std::vector<robust_detail::BlockOffset> at = robust_detail::block_offsets(blocks);
  for (std::size_t i = 0; i < blocks.size(); ++i) {
    auto Di = rest.block(at[i].r, at[i].c, blocks[i].rows, blocks[i].cols);
    if (blocks[i].kind != BlockKind::full_complex) {
      const Complex delta = Di(0, 0);
      EXPECT_NEAR((Di - delta * ComplexMatrix::Identity(blocks[i].rows, blocks[i].rows)).norm(),
                  0.0, 1e-12 * std::abs(delta));
      if (blocks[i].kind == BlockKind::repeated_real) {
        EXPECT_EQ(delta.imag(), 0.0);
      }
    }
    Di.setZero();
  }
  EXPECT_EQ(rest.norm(), 0.0);
}

// mussv of M for the structure, with both bounds at the exact μ and the result consistent.
MussvResult expect_exact(const ComplexMatrix& M, const char* structure, double exact,
                         MuUpperMethod method, double upper_tolerance) {
  const BlockStructure blocks = parse_block_structure(structure);
  const MussvResult r = mussv(M, blocks);
  EXPECT_EQ(r.method, method) << structure;
  EXPECT_NEAR(r.upper / exact, 1.0, upper_tolerance) << structure;
  EXPECT_NEAR(r.lower / exact, 1.0, kLowerTolerance) << structure;
  expect_consistent(M, blocks, r);
  return r;
}

// Oracle: μ = σ̄(M) for one full complex block (Packard & Doyle 1993), here 2×3 (M 3×2).
TEST(Mussv, OneFullBlockIsTheLargestSingularValue) {
  std::mt19937_64 generator(7);
  const ComplexMatrix M = random_complex(3, 2, generator);
  expect_exact(M, "2,3", sigma_max(M), MuUpperMethod::ab13md, kAb13mdTolerance);
}

// Oracle: for M = u vᴴ and complex scalars, det(I − MΔ) = 1 − Σ δᵢ v̄ᵢ uᵢ, so μ = Σ|uᵢ vᵢ|
// (Packard & Doyle 1993: rank-one μ equals its D-scaled upper bound).
TEST(Mussv, RankOneComplexScalarsClosedForm) {
  std::mt19937_64 generator(11);
  const ComplexVector u = random_complex(4, 1, generator), v = random_complex(4, 1, generator);
  const ComplexMatrix M = u * v.adjoint();
  const double exact = (u.array().abs() * v.array().abs()).sum();
  expect_exact(M, "1,1;1,1;1,1;1,1", exact, MuUpperMethod::ab13md, kAb13mdTolerance);
}

// Oracle: for M = u vᴴ and real scalars, Σ δᵢ zᵢ = 1 (zᵢ = v̄ᵢ uᵢ) with min max|δᵢ| is a linear
// program whose dual gives μ = min over x ∈ ℝ of Σ|Re zᵢ + x Im zᵢ| (Young, "The rank one mixed
// μ problem and 'Kharitonov-type' analysis", Automatica 30, 1994; Chen, Fan & Nett 1994), a
// convex piecewise-linear function minimized at one of its breakpoints. The D/G upper bound
// equals it as an infimum, approached as one scaling tends to 0: AB13MD stops at its threshold
// (measured 1.0023·μ on this case), quell's own minimization at its box on the scalings
// (measured 1.056·μ).
TEST(Mussv, RankOneRealScalarsClosedForm) {
  std::mt19937_64 generator(13);
  const ComplexVector u = random_complex(4, 1, generator), v = random_complex(4, 1, generator);
  const ComplexMatrix M = u * v.adjoint();
  const ComplexVector z = v.conjugate().cwiseProduct(u);
  double exact = std::numeric_limits<double>::infinity();
  for (Eigen::Index k = 0; k < z.size(); ++k) {
    const double x = -z(k).real() / z(k).imag();
    exact = std::min(exact, (z.real() + x * z.imag()).cwiseAbs().sum());
  }
  const BlockStructure blocks = parse_block_structure("-1,0;-1,0;-1,0;-1,0");
  const MussvResult r = mussv(M, blocks);
  EXPECT_EQ(r.method, MuUpperMethod::ab13md);
  constexpr double kAb13mdRankOne = 0.01, kOwnRankOne = 0.06;  // the infimum not attained
  EXPECT_GE(r.upper, exact * (1 - kAb13mdTolerance));
  EXPECT_LE(r.upper, exact * (1 + kAb13mdRankOne));
  EXPECT_NEAR(r.lower / exact, 1.0, kLowerTolerance);
  expect_consistent(M, blocks, r);
  // Second method: quell's own D/G minimization on the same structure.
  MussvResult own;
  robust_detail::mu_upper_bound_dg(M, blocks, 0.0, own);
  EXPECT_GE(own.upper, exact * (1 - kDgTolerance));
  EXPECT_LE(own.upper, exact * (1 + kOwnRankOne));
  EXPECT_NEAR(mu_scaled_bound(M, blocks, own.D, own.G) / own.upper, 1.0, kDgTolerance);
}

// Oracle: with u, v real, z is real and μ = Σ|zᵢ| for real as for complex scalars (δᵢ =
// sign(zᵢ)/Σ|zᵢ|), an optimum the D scalings attain (D = diag(√|vᵢ/uᵢ|)).
TEST(Mussv, RankOneRealVectorsRealScalarsClosedForm) {
  std::mt19937_64 generator(29);
  const ComplexVector u = random_complex(3, 1, generator).real().cast<Complex>();
  const ComplexVector v = random_complex(3, 1, generator).real().cast<Complex>();
  const ComplexMatrix M = u * v.adjoint();
  const double exact = (u.array().abs() * v.array().abs()).sum();
  for (const char* text : {"-1,0;-1,0;-1,0", "-1,0;1,1;-1,0"}) {
    expect_exact(M, text, exact, MuUpperMethod::ab13md, kAb13mdTolerance);
    MussvResult own;
    robust_detail::mu_upper_bound_dg(M, parse_block_structure(text), 0.0, own);
    EXPECT_NEAR(own.upper / exact, 1.0, kDgTolerance) << text;
  }
}

// Oracle: one repeated complex scalar δ I: det(I − δ M) = 0 at δ = 1/λ, so μ = ρ(M); the
// D-scaled bound tends to ρ(M) for a diagonalizable M (D the eigenvector basis).
TEST(Mussv, RepeatedComplexScalarIsTheSpectralRadius) {
  std::mt19937_64 generator(17);
  const ComplexMatrix M = random_complex(4, 4, generator);
  expect_exact(M, "4,0", spectral_radius(M), MuUpperMethod::dg_scaling, kDgTolerance);
}

// Oracle: structures of square complex blocks contain δI and are contained in the full block,
// so ρ(M) ≤ μ ≤ σ̄(M) (Packard & Doyle 1993); with repeated scalars and full blocks mixed.
TEST(Mussv, RepeatedComplexBetweenSpectralRadiusAndNorm) {
  std::mt19937_64 generator(19);
  for (const char* text : {"2,0;1,1;2,2", "3,0;2,0", "1,0;2,0;1,1"}) {
    const BlockStructure blocks = parse_block_structure(text);
    const ComplexMatrix M =
        random_complex(perturbation_cols(blocks), perturbation_rows(blocks), generator);
    const MussvResult r = mussv(M, blocks);
    EXPECT_GE(r.upper, spectral_radius(M) * (1 - kLowerTolerance)) << text;
    EXPECT_LE(r.upper, sigma_max(M) * (1 + kDgTolerance)) << text;
    expect_consistent(M, blocks, r);
  }
}

// Oracle, by hand: M = [0 4; 1 0] with two complex scalars: det(I − MΔ) = 1 − 4 δ₁ δ₂, so
// min max|δᵢ| = 1/2 and μ = 2 (σ̄ = 4); M = [1 2; 0 1]: det = (1 − δ₁)(1 − δ₂), μ = 1 (σ̄ =
// 1 + √2); the first with real scalars still μ = 2 (δ₁ = δ₂ = 1/2 real), and M = [0 1; j 0]
// with real scalars: 1 − j δ₁ δ₂ ≠ 0 for real δ, μ = 0, where the D/G bound is 1: with
// X = diag(x₁, x₂) and G = diag(g₁, g₂) the scaled pencil's matrix has trace x₂/x₁ + x₁/x₂ ≥ 2
// and determinant 1 − (g₁² + g₂²)/(x₁x₂), so its largest eigenvalue is ≥ 1, = 1 at X = I, G = 0.
TEST(Mussv, TwoByTwoDiagonalWorkedByHand) {
  const BlockStructure complex_scalars = parse_block_structure("1,1;1,1");
  const BlockStructure real_scalars = parse_block_structure("-1,0;-1,0");
  ComplexMatrix M(2, 2);
  M << 0.0, 4.0, 1.0, 0.0;
  MussvResult r = mussv(M, complex_scalars);
  EXPECT_NEAR(r.upper, 2.0, 2.0 * kAb13mdTolerance);
  EXPECT_NEAR(r.lower, 2.0, 2.0 * kLowerTolerance);
  expect_consistent(M, complex_scalars, r);
  r = mussv(M, real_scalars);
  EXPECT_NEAR(r.upper, 2.0, 2.0 * kAb13mdTolerance);
  EXPECT_NEAR(r.lower, 2.0, 2.0 * kLowerTolerance);
  expect_consistent(M, real_scalars, r);
  M << 1.0, 2.0, 0.0, 1.0;
  r = mussv(M, complex_scalars);
  EXPECT_NEAR(r.upper, 1.0, kAb13mdTolerance);
  EXPECT_NEAR(r.lower, 1.0, kLowerTolerance);
  expect_consistent(M, complex_scalars, r);
  M << 0.0, 1.0, Complex(0.0, 1.0), 0.0;
  r = mussv(M, real_scalars);
  EXPECT_EQ(r.lower, 0.0);
  EXPECT_NEAR(r.upper, 1.0, kAb13mdTolerance);
  expect_consistent(M, real_scalars, r);
}

// Published value: the SLICOT AB13MD documentation example (6×6, blocks 1 1 2 1 1 of types
// real, real, complex, complex, complex) gives 41.74753408; quell's own D/G minimization is the
// second method on it.
TEST(Mussv, SlicotExampleAndOwnMinimizationAgree) {
  ComplexMatrix M(6, 6);
  const Complex rows[3][6] = {
      {{-1, 6}, {2, -3}, {3, 8}, {3, 8}, {-5, -9}, {-6, 2}},
      {{4, 2}, {-2, 5}, {-6, -7}, {-4, 11}, {8, -7}, {12, -1}},
      {{5, -4}, {-4, -8}, {1, -3}, {-6, 14}, {2, -5}, {4, 16}},
  };
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j) M(i, j) = rows[i % 3][j];
  const BlockStructure blocks = parse_block_structure("-1,0;-1,0;2,2;1,1;1,1");
  const MussvResult r = mussv(M, blocks);
  constexpr double kPublished = 41.74753408;
  constexpr double kPublishedDigits = 1e-9;  // ten significant digits printed
  EXPECT_NEAR(r.upper / kPublished, 1.0, kPublishedDigits);
  expect_consistent(M, blocks, r);
  MussvResult own;
  robust_detail::mu_upper_bound_dg(M, blocks, 0.0, own);
  EXPECT_NEAR(own.upper / kPublished, 1.0, kDgTolerance);
}

// Invariants on 60 seeded random matrices and structures of every kind (non-square full
// blocks, repeated complex and real scalars, mixed).
TEST(Mussv, RandomStructuresAreConsistent) {
  std::mt19937_64 generator(23);
  const char* structures[] = {"1,2;2,1",      "2,0;-1,0;1,1", "-2,0;-1,0",    "3,2",
                              "1,1;-1,0;1,3", "-1,0;2,0",     "2,2;2,0;-2,0", "1,0;1,0;1,0"};
  int found = 0;
  for (int trial = 0; trial < 60; ++trial) {
    const BlockStructure blocks = parse_block_structure(structures[trial % 8]);
    ComplexMatrix M =
        random_complex(perturbation_cols(blocks), perturbation_rows(blocks), generator);
    if (trial % 3 == 0) M = M.real().cast<Complex>();  // real matrices: real eigenvalues exist
    const MussvResult r = mussv(M, blocks, {.restarts = 4, .seed = std::uint64_t(trial)});
    expect_consistent(M, blocks, r);
    found += r.lower > 0.0;
  }
  EXPECT_GE(found, 50);  // a perturbation found on most (real-only on complex M may have none)
}

TEST(Mussv, BadInputIsOneClearMessage) {
  const BlockStructure blocks = parse_block_structure("1,1;-1,0");
  EXPECT_EQ(
      testing::thrown_message<InvalidArgument>([&] { mussv(ComplexMatrix::Zero(3, 2), blocks); }),
      "mussv: M is 3x2 but the block structure '1,1;-1,0' needs 2x2 (the sum of the "
      "blocks' columns × the sum of their rows)");
  ComplexMatrix M = ComplexMatrix::Identity(2, 2);
  M(1, 0) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(testing::thrown_message<InvalidArgument>([&] { mussv(M, blocks); }),
            "mussv: M has non-finite entries (NaN or Inf)");
}

// Oracle: one real scalar, det(1 − mδ) = 0 at δ = 1/m for a real m (μ = |m|), never for a
// complex one (μ = 0); AB13MD returns 0 for the real case, so quell's own bound serves it.
TEST(Mussv, OneRealScalar) {
  ComplexMatrix M(1, 1);
  M << -0.676;
  expect_exact(M, "-1,0", 0.676, MuUpperMethod::dg_scaling, kDgTolerance);
  M << Complex(-0.676, 0.1);
  const MussvResult r = mussv(M, parse_block_structure("-1,0"));
  EXPECT_EQ(r.lower, 0.0);
  EXPECT_LE(r.upper, 1e-3);  // the G scaling drives it towards μ = 0, to the box on G
}

// M = 0: μ = 0 for every structure, without calling the solvers.
TEST(Mussv, ZeroMatrixHasZeroMu) {
  const BlockStructure blocks = parse_block_structure("2,0;1,2");
  const MussvResult r = mussv(ComplexMatrix::Zero(4, 3), blocks);
  EXPECT_EQ(r.upper, 0.0);
  EXPECT_EQ(r.lower, 0.0);
  expect_consistent(ComplexMatrix::Zero(4, 3), blocks, r);
}

}  // namespace
}  // namespace quell
