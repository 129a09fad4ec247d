// The cover of a set of plants by a weighted full block (MATLAB ucover; Skogestad &
// Postlethwaite 2005, §7.4.3 and §8.2.3): l(ω) = max over the members of σ̄ of the additive or
// multiplicative error, W fitted to l (SLICOT SB10YD) and scaled so that |W| ≥ l on the grid.
#include "quell/robust/ucover.hpp"

#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "quell/analysis/freqresp.hpp"
#include "quell/analysis/poles.hpp"
#include "quell/base/error.hpp"
#include "quell/control/augw.hpp"
#include "quell/linalg/minimum_phase_fit.hpp"
#include "quell/lti/interconnect.hpp"
#include "quell/robust/musyn.hpp"

namespace quell {
namespace {

using Index = Eigen::Index;

// G₀(jω) is not invertible from the kind's side where σ_min ≤ this × σ̄ (its inverse would
// amplify rounding by 1e10).
constexpr double kRankTolerance = 1e-10;
// A member's error must lie in G₀'s range (input kind) or row space (output kind) to this
// relative accuracy: otherwise no Δ gives G = G₀(I + WΔ) (or (I + WΔ)G₀).
constexpr double kRangeTolerance = 1e-8;
// The envelope is fitted no lower than this fraction of its peak (SB10YD needs positive data).
constexpr double kEnvelopeFloor = 1e-12;
// The half-power band of a resonance, Im λ + k·|Re λ| for k = −kBand…kBand.
constexpr int kBand = 2;

double largest_singular_value(const ComplexMatrix& E) {
  return Eigen::JacobiSVD<ComplexMatrix>(E).singularValues()(0);
}

void require_plants(const StateSpace& nominal, const std::vector<StateSpace>& members) {
  require(nominal.Ts() == 0.0, "ucover: the nominal is discrete (Ts = {}), expected continuous",
          nominal.Ts());
  require(nominal.nu() >= 1 && nominal.ny() >= 1,
          "ucover: the nominal has {} inputs and {} outputs (expected at least one of each)",
          nominal.nu(), nominal.ny());
  require(!members.empty(), "ucover: no members (expected at least one plant to cover)");
  for (std::size_t i = 0; i < members.size(); ++i) {
    const StateSpace& m = members[i];
    require(m.Ts() == 0.0, "ucover: member {} is discrete (Ts = {}), expected continuous", i,
            m.Ts());
    require(m.nu() == nominal.nu() && m.ny() == nominal.ny(),
            "ucover: member {} has {} inputs and {} outputs but the nominal {} and {} (expected "
            "the same)",
            i, m.nu(), m.ny(), nominal.nu(), nominal.ny());
  }
}

void require_frequencies(const Vector& w) {
  require(w.size() >= 2, "ucover: {} frequencies (expected at least 2)", w.size());
  for (Index k = 0; k < w.size(); ++k)
    require(std::isfinite(w(k)) && w(k) >= 0.0,
            "ucover: frequency {} is {} rad/s (expected finite and ≥ 0)", k, w(k));
  // (From k = 1: the message's w(k − 1) is evaluated before require tests the condition.)
  for (Index k = 1; k < w.size(); ++k)
    require(w(k) > w(k - 1), "ucover: frequency {} is {} rad/s after {} (expected ascending)", k,
            w(k), w(k - 1));
}

// G₀⁺ for the kind's side, after checking that G₀(jω) has full rank on that side.
ComplexMatrix pseudo_inverse(const ComplexMatrix& G0, CoverKind kind, double w) {
  const Eigen::JacobiSVD<ComplexMatrix> svd(G0, Eigen::ComputeThinU | Eigen::ComputeThinV);
  const Vector& s = svd.singularValues();
  require(s(0) > 0.0 && s(s.size() - 1) > kRankTolerance * s(0),
          "ucover: the nominal is not invertible at {} rad/s (σ_min/σ̄ = {:.3g} ≤ {:g}): no {} "
          "multiplicative cover there (use --kind additive or other frequencies)",
          w, s(0) > 0.0 ? s(s.size() - 1) / s(0) : 0.0, kRankTolerance, to_string(kind));
  return svd.matrixV() * s.cwiseInverse().asDiagonal() * svd.matrixU().adjoint();
}

// σ̄ of the kind's error of G about G₀ at ω.
double error_norm(const ComplexMatrix& G0, const ComplexMatrix& G, CoverKind kind, double w,
                  std::size_t member) {
  const ComplexMatrix E = G - G0;
  if (kind == CoverKind::additive) return largest_singular_value(E);
  const ComplexMatrix pinv = pseudo_inverse(G0, kind, w);
  const ComplexMatrix relative =
      kind == CoverKind::input ? ComplexMatrix(pinv * E) : ComplexMatrix(E * pinv);
  const ComplexMatrix rebuilt =
      kind == CoverKind::input ? ComplexMatrix(G0 * relative) : ComplexMatrix(relative * G0);
  const double size = largest_singular_value(E);
  require(largest_singular_value(rebuilt - E) <= kRangeTolerance * size,
          "ucover: member {} at {} rad/s differs from the nominal outside its {} (no Δ makes it "
          "{}): use --kind additive",
          member, w, kind == CoverKind::input ? "range" : "row space",
          kind == CoverKind::input ? "G0 (I + W Δ)" : "(I + W Δ) G0");
  return largest_singular_value(relative);
}

// musyn's grid of every plant's poles with the half-power band of each resonant pole added.
Vector default_grid(const StateSpace& nominal, const std::vector<StateSpace>& members,
                    Index points) {
  require(points >= 2, "ucover: points is {} (expected ≥ 2)", points);
  StateSpace all = nominal;
  for (const StateSpace& m : members) all = append(all, m);
  const Vector base = musyn_frequencies(all, points);
  const double lo = base(0), hi = base(base.size() - 1);
  std::vector<double> w(base.begin(), base.end());
  for (const Complex& p : poles(all)) {
    if (!(p.imag() > 0.0) || !(-p.real() < kCoverResonantDamping * std::abs(p))) continue;
    for (int k = -kBand; k <= kBand; ++k) {
      const double x = p.imag() + k * std::abs(p.real());
      if (x >= lo && x <= hi) w.push_back(x);
    }
  }
  std::sort(w.begin(), w.end());
  w.erase(std::unique(w.begin(), w.end()), w.end());
  return Eigen::Map<const Vector>(w.data(), Index(w.size()));
}

Vector magnitude(const StateSpace& W, const Vector& w) {
  const FrequencyResponse r = freqresp(W, w);
  Vector out(w.size());
  for (Index k = 0; k < w.size(); ++k) out(k) = std::abs(r.response[std::size_t(k)](0, 0));
  return out;
}

// W fitted to the envelope (SB10YD, floored at kEnvelopeFloor of its peak) and scaled by
// max(envelope / |W|): |W| ≥ envelope on the grid, equal at `touching`.
struct ScaledWeight {
  StateSpace W;
  Vector weight;  // |W(jω)|
  Index touching = 0;
};

ScaledWeight scaled_fit(const Vector& w, const Vector& envelope, int order) {
  const double peak = envelope.maxCoeff();
  require(peak > 0.0, "ucover: every member equals the nominal on the grid (the envelope is 0)");
  const MinimumPhaseFit f = fit_minimum_phase(w, envelope.cwiseMax(kEnvelopeFloor * peak), order);
  const StateSpace fitted(f.A, f.B, f.C.transpose(), Matrix::Constant(1, 1, f.D));
  const Vector fitted_magnitude = magnitude(fitted, w);
  Index touching = 0;
  const double scale = envelope.cwiseQuotient(fitted_magnitude).maxCoeff(&touching);
  return {.W = StateSpace(fitted.A(), fitted.B(), scale * fitted.C(), scale * fitted.D()),
          .weight = scale * fitted_magnitude,
          .touching = touching};
}

}  // namespace

const char* to_string(CoverKind kind) {
  switch (kind) {
    case CoverKind::additive:
      return "additive";
    case CoverKind::input:
      return "input";
    case CoverKind::output:
      return "output";
  }
  return "";
}

CoverKind parse_cover_kind(std::string_view text) {
  for (const CoverKind kind : {CoverKind::additive, CoverKind::input, CoverKind::output})
    if (text == to_string(kind)) return kind;
  throw InvalidArgument(
      fmt::format("ucover: kind '{}' (expected additive, input or output)", std::string(text)));
}

Matrix cover_errors(const StateSpace& nominal, const std::vector<StateSpace>& members,
                    CoverKind kind, const Vector& frequencies) {
  require_plants(nominal, members);
  require_frequencies(frequencies);
  if (kind == CoverKind::input)
    require(nominal.ny() >= nominal.nu(),
            "ucover: the nominal has {} inputs and {} outputs: G0⁺ G0 ≠ I, no input "
            "multiplicative cover (expected at least as many outputs as inputs)",
            nominal.nu(), nominal.ny());
  if (kind == CoverKind::output)
    require(nominal.nu() >= nominal.ny(),
            "ucover: the nominal has {} inputs and {} outputs: G0 G0⁺ ≠ I, no output "
            "multiplicative cover (expected at least as many inputs as outputs)",
            nominal.nu(), nominal.ny());
  const FrequencyResponse g0 = freqresp(nominal, frequencies);
  Matrix errors(Index(members.size()), frequencies.size());
  for (std::size_t i = 0; i < members.size(); ++i) {
    const FrequencyResponse g = freqresp(members[i], frequencies);
    for (Index k = 0; k < frequencies.size(); ++k)
      errors(Index(i), k) = error_norm(g0.response[std::size_t(k)], g.response[std::size_t(k)],
                                       kind, frequencies(k), i);
  }
  return errors;
}

UncertaintyCover ucover(const StateSpace& nominal, const std::vector<StateSpace>& members,
                        const UcoverOptions& options) {
  require_plants(nominal, members);
  require(options.order >= 0, "ucover: order is {} (expected ≥ 0)", options.order);
  const Vector w = options.frequencies.size() > 0 ? options.frequencies
                                                  : default_grid(nominal, members, options.points);
  require(w.size() > options.order,
          "ucover: {} frequencies for a weight of order {} (expected at least {})", w.size(),
          options.order, options.order + 1);
  const Matrix errors = cover_errors(nominal, members, options.kind, w);
  const Vector envelope = errors.colwise().maxCoeff().transpose();
  const ScaledWeight fit = scaled_fit(w, envelope, options.order);
  Index worst = 0;
  errors.col(fit.touching).maxCoeff(&worst);
  double min_ratio = std::numeric_limits<double>::infinity();
  for (Index k = 0; k < w.size(); ++k)
    if (envelope(k) > 0.0) min_ratio = std::min(min_ratio, fit.weight(k) / envelope(k));
  return {.kind = options.kind,
          .W = fit.W,
          .frequency = w,
          .envelope = envelope,
          .weight = fit.weight,
          .min_ratio = min_ratio,
          .worst_member = worst,
          .worst_frequency = w(fit.touching)};
}

CoverPlant cover_plant(const StateSpace& nominal, const UncertaintyCover& cover) {
  require(nominal.Ts() == 0.0,
          "cover_plant: the nominal is discrete (Ts = {}), expected continuous", nominal.Ts());
  require(cover.W.nu() == 1 && cover.W.ny() == 1,
          "cover_plant: W is {}x{} (expected a SISO weight)", cover.W.ny(), cover.W.nu());
  const Index nu = nominal.nu(), ny = nominal.ny(), nx = nominal.nx();
  const bool output = cover.kind == CoverKind::output, input = cover.kind == CoverKind::input;
  const Index nw = input ? nu : ny, nz = output ? ny : nu;
  const StateSpace Wz = diagonal_weight(std::vector<StateSpace>(std::size_t(nz), cover.W));
  const Index nxw = Wz.nx();
  // W's input v = Cv x₀ + Dv u: u (additive, input) or G₀ u without w (output).
  const Matrix Cv = output ? nominal.C() : Matrix::Zero(nz, nx);
  const Matrix Dv = output ? nominal.D() : Matrix::Identity(nz, nu);
  // G₀'s input is u + w (input) or u; w adds to y otherwise.
  const Matrix B0w = input ? nominal.B() : Matrix::Zero(nx, nw);
  const Matrix D0w = input ? nominal.D() : Matrix::Identity(ny, nw);
  Matrix A = Matrix::Zero(nx + nxw, nx + nxw), B(nx + nxw, nw + nu), C(nz + ny, nx + nxw),
         D(nz + ny, nw + nu);
  A.topLeftCorner(nx, nx) = nominal.A();
  A.bottomLeftCorner(nxw, nx) = Wz.B() * Cv;
  A.bottomRightCorner(nxw, nxw) = Wz.A();
  B << B0w, nominal.B(), Matrix::Zero(nxw, nw), Wz.B() * Dv;
  C << Wz.D() * Cv, Wz.C(), nominal.C(), Matrix::Zero(ny, nxw);
  D << Matrix::Zero(nz, nw), Wz.D() * Dv, D0w, nominal.D();
  return {.P = StateSpace(std::move(A), std::move(B), std::move(C), std::move(D)),
          .blocks = {
              UncertaintyBlock{.kind = BlockKind::full_complex, .rows = int(nw), .cols = int(nz)}}};
}

}  // namespace quell
