#pragma once
// The plant one ensemble member runs: the nominal model with its uncertain
// hydrodynamic coefficients (rows w', q' of A and B, Eq. 169-170 / 204-205) and the
// steady trim load [F_d, M_d] scaled by factors drawn from the member's own stream
// (member_stream.h). Rows theta', z' of A are kinematics (replaced by the exact
// theta' = q, z' = w cos(theta) - u sin(theta) in Eq. 171-172) and are never perturbed.
//
//   coefficient_k = nominal_k * (1 + s_k * x_k),
//     normal:  x_k ~ N(0,1) truncated to |x_k| <= 3 (rejection, from the same stream)
//     uniform: x_k ~ U(-1, 1)
// s_k is the entry's relative spread (per entry, or the blanket one for every
// hydrodynamic entry). Every member draws all 13 numbers in a fixed order (A row 0,
// A row 1, B row 0, B row 1, trim), whether or not their spreads are zero, so that
// changing one spread never reshuffles the others; the same (seed, member) with a
// spread twice as wide gives the same x_k (common random numbers across spread levels).
#include <Eigen/Dense>
#include <cstdint>
#include <string>

#include "models/suboff_model.h"

namespace smc::ensemble {

enum class SpreadDistribution { kNormal, kUniform };
const char* ToString(SpreadDistribution d);  // normal | uniform

// Upper limits that keep a perturbed coefficient on the nominal side of zero:
// a truncated normal reaches 1 - 3 s, a uniform one 1 - s.
constexpr double kMaxNormalRelativeSd = 0.3;
constexpr double kMaxUniformHalfWidth = 0.9;

struct SpreadSpec {
  SpreadDistribution distribution = SpreadDistribution::kNormal;
  Eigen::Matrix<double, 2, 4> A = Eigen::Matrix<double, 2, 4>::Zero();  // rows w', q'
  Eigen::Matrix<double, 2, 2> B = Eigen::Matrix<double, 2, 2>::Zero();  // rows w', q'; [bow, stern]
  double trim = 0.0;  // relative spread of the steady load [F_d, M_d] (one factor for both)

  // The same spread on every hydrodynamic entry of A and B (trim unchanged).
  static SpreadSpec Blanket(SpreadDistribution d, double relative);
  bool IsZero() const;
  double Widest() const;
};

// Empty when valid; otherwise one sentence naming the entry ("A[1][2]", "trim"), its
// value and the limit (negative, non-finite, or wider than the model stays meaningful).
std::string ValidateSpread(const SpreadSpec& spread);

struct MemberFactors {
  Eigen::Matrix<double, 2, 4> A = Eigen::Matrix<double, 2, 4>::Ones();
  Eigen::Matrix<double, 2, 2> B = Eigen::Matrix<double, 2, 2>::Ones();
  double trim = 1.0;
};

struct MemberPlant {
  std::uint64_t member = 0;
  MemberFactors factors;  // what was drawn (stored with the member's record)
  SuboffModel model;
  double F_d_ft_s2 = 0.0, M_d_rad_s2 = 0.0;
};

// The standard draws x_k of member `member` (spread-independent).
MemberFactors StandardDraws(SpreadDistribution d, std::uint64_t seed, std::uint64_t member);

// Member `member`'s plant. Requires ValidateSpread(spread) to be empty (checked: throws
// std::invalid_argument with its sentence otherwise).
MemberPlant DrawMemberPlant(const SuboffModel& nominal, double F_d_ft_s2, double M_d_rad_s2,
                            const SpreadSpec& spread, std::uint64_t seed, std::uint64_t member);

}  // namespace smc::ensemble
