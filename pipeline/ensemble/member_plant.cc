#include "pipeline/ensemble/member_plant.h"

#include <cmath>
#include <stdexcept>

#include "pipeline/ensemble/member_stream.h"

namespace smc::ensemble {
namespace {

constexpr double kTruncation = 3.0;  // |x| <= 3 for the normal draws

double StandardDraw(SpreadDistribution d, MemberStream& rng) {
  if (d == SpreadDistribution::kUniform) return 2.0 * rng.Uniform01() - 1.0;
  for (;;) {
    const double x = rng.Normal();
    if (std::abs(x) <= kTruncation) return x;
  }
}

std::string CheckOne(const std::string& name, double s, SpreadDistribution d) {
  if (!std::isfinite(s)) return name + " is not a finite number";
  if (s < 0) return name + " = " + std::to_string(s) + " is negative; spreads are >= 0";
  const double limit = d == SpreadDistribution::kNormal ? kMaxNormalRelativeSd : kMaxUniformHalfWidth;
  if (s > limit)
    return name + " = " + std::to_string(s) + " is wider than " + std::to_string(limit) +
           (d == SpreadDistribution::kNormal
                ? " (a relative sd beyond 0.3 lets a 3-sd draw flip the coefficient's sign)"
                : " (a uniform half-width beyond 0.9 lets a draw reach zero)");
  return "";
}

}  // namespace

const char* ToString(SpreadDistribution d) {
  return d == SpreadDistribution::kNormal ? "normal" : "uniform";
}

SpreadSpec SpreadSpec::Blanket(SpreadDistribution d, double relative) {
  SpreadSpec s;
  s.distribution = d;
  s.A.setConstant(relative);
  s.B.setConstant(relative);
  return s;
}

bool SpreadSpec::IsZero() const { return Widest() == 0.0; }

double SpreadSpec::Widest() const {
  return std::max({A.maxCoeff(), B.maxCoeff(), trim});
}

std::string ValidateSpread(const SpreadSpec& spread) {
  for (int r = 0; r < 2; ++r) {
    for (int c = 0; c < 4; ++c) {
      const std::string e = CheckOne("A[" + std::to_string(r) + "][" + std::to_string(c) + "]",
                                     spread.A(r, c), spread.distribution);
      if (!e.empty()) return e;
    }
    for (int c = 0; c < 2; ++c) {
      const std::string e = CheckOne("B[" + std::to_string(r) + "][" + std::to_string(c) + "]",
                                     spread.B(r, c), spread.distribution);
      if (!e.empty()) return e;
    }
  }
  return CheckOne("trim", spread.trim, spread.distribution);
}

MemberFactors StandardDraws(SpreadDistribution d, std::uint64_t seed, std::uint64_t member) {
  MemberStream rng(seed, member, Stream::kPlant);
  MemberFactors x;
  for (int r = 0; r < 2; ++r)
    for (int c = 0; c < 4; ++c) x.A(r, c) = StandardDraw(d, rng);
  for (int r = 0; r < 2; ++r)
    for (int c = 0; c < 2; ++c) x.B(r, c) = StandardDraw(d, rng);
  x.trim = StandardDraw(d, rng);
  return x;
}

MemberPlant DrawMemberPlant(const SuboffModel& nominal, double F_d_ft_s2, double M_d_rad_s2,
                            const SpreadSpec& spread, std::uint64_t seed, std::uint64_t member) {
  if (const std::string why = ValidateSpread(spread); !why.empty())
    throw std::invalid_argument("ensemble spread: " + why);
  const MemberFactors x = StandardDraws(spread.distribution, seed, member);
  MemberPlant p;
  p.member = member;
  p.model = nominal;
  for (int r = 0; r < 2; ++r) {
    for (int c = 0; c < 4; ++c) {
      p.factors.A(r, c) = 1.0 + spread.A(r, c) * x.A(r, c);
      p.model.A(r, c) = nominal.A(r, c) * p.factors.A(r, c);
    }
    for (int c = 0; c < 2; ++c) {
      p.factors.B(r, c) = 1.0 + spread.B(r, c) * x.B(r, c);
      p.model.B(r, c) = nominal.B(r, c) * p.factors.B(r, c);
    }
  }
  p.factors.trim = 1.0 + spread.trim * x.trim;
  p.F_d_ft_s2 = F_d_ft_s2 * p.factors.trim;
  p.M_d_rad_s2 = M_d_rad_s2 * p.factors.trim;
  return p;
}

}  // namespace smc::ensemble
