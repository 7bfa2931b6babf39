#include "pipeline/ensemble/member_stream.h"

#include <cmath>
#include <numbers>

namespace smc::ensemble {

double MemberStream::Uniform01() {
  constexpr double kUlp = 1.0 / 9007199254740992.0;  // 2^-53
  return static_cast<double>(engine_() >> 11) * kUlp + 0.5 * kUlp;
}

double MemberStream::Normal() {
  if (has_spare_) {
    has_spare_ = false;
    return spare_;
  }
  const double u1 = Uniform01(), u2 = Uniform01();
  const double r = std::sqrt(-2.0 * std::log(u1));
  const double a = 2.0 * std::numbers::pi * u2;
  spare_ = r * std::sin(a);
  has_spare_ = true;
  return r * std::cos(a);
}

}  // namespace smc::ensemble
