// Segment simulation (src/ski/README.md §Segment simulation; paper eq. 22): zeta'' = a - k zeta'^2
// along a straight segment. The closed form is written without cancellation: with E = exp(-2kl) and
// L2 = -expm1(-2kl)/k, v1^2 = v0^2 E + a L2 and the time is (L2 R / s) * phi(z) where phi is
// atanh(z)/z (a > 0) or atan(z)/z (a < 0); z < 1/2 keeps atanh well conditioned, beyond it the
// position form cosh(p1) = cosh(p0) e^{kl} (sinh above terminal speed) is used instead.
#include "ski/segment_model.hpp"

#include <cmath>
#include <limits>

#include "ski/closed_form.hpp"
#include "ski/segment_integrator.hpp"
#include "ski/skier_physics.hpp"

namespace optiline::ski {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

class ClosedModel final : public SegmentModel {
 public:
  SegmentResult simulate(double l, double a, double k, double v0) const noexcept override {
    return simulate_closed(l, a, k, v0);
  }
  SegmentModelKind kind() const noexcept override { return SegmentModelKind::kClosed; }
};

class NumericModel final : public SegmentModel {
 public:
  explicit NumericModel(double rel_tol) : rel_tol_(rel_tol) {}
  SegmentResult simulate(double l, double a, double k, double v0) const noexcept override {
    return simulate_numeric(l, a, k, v0, rel_tol_);
  }
  SegmentModelKind kind() const noexcept override { return SegmentModelKind::kNumeric; }

 private:
  double rel_tol_;
};

}  // namespace

double segment_acceleration(double g_mps2, double slope_deg, double mu, double cos_beta) {
  Skier skier;
  skier.g_mps2 = g_mps2;
  skier.mu = mu;
  return SkierPhysics::make(slope_deg, skier).acceleration(cos_beta);
}

ClosedSegment ClosedSegment::make(double l_m, double a_mps2, double k_per_m) noexcept {
  ClosedSegment c;
  c.l_m = l_m;
  c.a_mps2 = a_mps2;
  c.k_per_m = k_per_m;
  if (k_per_m > 0) {
    c.e = std::exp(-2 * k_per_m * l_m);
    c.l2 = -std::expm1(-2 * k_per_m * l_m) / k_per_m;
    c.vt_mps = std::sqrt(std::fabs(a_mps2) / k_per_m);
  } else {
    c.e = 1;
    c.l2 = 2 * l_m;
    c.vt_mps = 0;
  }
  c.a_l2 = a_mps2 * c.l2;
  return c;
}

SegmentResult ClosedSegment::evaluate(double v0) const noexcept {
  return closed_evaluate(*this, v0);
}

SegmentResult simulate_closed(double l_m, double a_mps2, double k_per_m, double v0_mps) noexcept {
  return ClosedSegment::make(l_m, a_mps2, k_per_m).evaluate(v0_mps);
}

SegmentResult simulate_numeric(double l_m, double a_mps2, double k_per_m, double v0_mps,
                               double rel_tol) noexcept {
  const auto r = detail::integrate_segment<double>(l_m, a_mps2, k_per_m, v0_mps, rel_tol);
  SegmentResult out;
  out.feasible = r.feasible;
  out.t_s = r.feasible ? r.t_s : kInf;
  out.v1_mps = r.feasible ? r.v1_mps : 0;
  return out;
}

std::unique_ptr<SegmentModel> make_segment_model(SegmentModelKind kind) {
  if (kind == SegmentModelKind::kNumeric) return std::make_unique<NumericModel>(1e-13);
  return std::make_unique<ClosedModel>();
}

}  // namespace optiline::ski
