#include "pipeline/ensemble/member_json.h"

#include <cstdint>
#include <limits>
#include <stdexcept>

#include "pipeline/report/json_number.h"

namespace smc::ensemble {
namespace {

using nlohmann::json;

using report::JsonNumber;

double Get(const json& j, const char* key) {
  if (!j.contains(key)) throw std::invalid_argument(std::string("member record: missing '") + key + "'");
  const std::optional<double> v = report::FromJsonNumber(j.at(key));
  if (!v) throw std::invalid_argument(std::string("member record: '") + key + "' is not a number");
  return *v;
}

// A whole number of `j[key]` in [lo, hi]: never a cast of a double (1e300 as an integer is
// undefined behaviour) nor a negative number as unsigned.
template <typename T>
T Whole(const json& j, const char* key) {
  if (!j.contains(key)) throw std::invalid_argument(std::string("member record: missing '") + key + "'");
  const json& v = j.at(key);
  const bool fits = v.is_number_unsigned()   ? v.get<std::uint64_t>() <= std::uint64_t(std::numeric_limits<T>::max())
                    : v.is_number_integer() ? std::numeric_limits<T>::is_signed &&
                                                  v.get<std::int64_t>() >= std::int64_t(std::numeric_limits<T>::min())
                                            : false;
  if (!fits) throw std::invalid_argument(std::string("member record: '") + key + "' is not a whole number in range");
  return v.get<T>();
}

// The double fields of MemberMetrics, by name (one table for both directions).
template <typename M, typename F>
void ForEachNumber(M& m, F f) {
  f("rms_about_command_ft", m.rms_about_command_ft);
  f("rms_about_mean_ft", m.rms_about_mean_ft);
  f("mean_error_ft", m.mean_error_ft);
  f("max_abs_error_ft", m.max_abs_error_ft);
  f("within_fraction", m.within_fraction);
  f("saturation_fraction", m.saturation_fraction);
  f("rms_plane_rate_rad_s", m.rms_plane_rate_rad_s);
  f("max_abs_pitch_rad", m.max_abs_pitch_rad);
  f("time_to_reach_s", m.time_to_reach_s);
  f("overshoot_ft", m.overshoot_ft);
  f("steady_error_ft", m.steady_error_ft);
  f("min_depth_ft", m.min_depth_ft);
}

json FactorsJson(const MemberFactors& x) {
  json a = json::array(), b = json::array();
  for (int r = 0; r < 2; ++r) {
    json ra = json::array(), rb = json::array();
    for (int c = 0; c < 4; ++c) ra.push_back(x.A(r, c));
    for (int c = 0; c < 2; ++c) rb.push_back(x.B(r, c));
    a.push_back(ra);
    b.push_back(rb);
  }
  return {{"A", a}, {"B", b}, {"trim", x.trim}};
}

MemberFactors FactorsFromJson(const json& j) {
  MemberFactors x;
  for (int r = 0; r < 2; ++r) {
    for (int c = 0; c < 4; ++c) x.A(r, c) = j.at("A").at(r).at(c).get<double>();
    for (int c = 0; c < 2; ++c) x.B(r, c) = j.at("B").at(r).at(c).get<double>();
  }
  x.trim = j.at("trim").get<double>();
  return x;
}

json RecordJson(const Record& r) {
  json j = {{"status", r.metrics.StatusText()}, {"diverged", r.metrics.diverged},
            {"broached", r.metrics.broached}, {"settled", r.metrics.settled},
            {"eta_crit", JsonNumber(r.eta_crit)}, {"rhs_evaluations", r.rhs_evaluations}};
  ForEachNumber(r.metrics, [&](const char* k, double v) { j[k] = JsonNumber(v); });
  return j;
}

Record RecordFromJson(const json& j) {
  Record r;
  r.metrics.SetStatusText(j.at("status").get<std::string>());
  r.metrics.diverged = j.at("diverged").get<bool>();
  r.metrics.broached = j.at("broached").get<bool>();
  r.metrics.settled = j.at("settled").get<bool>();
  r.eta_crit = Get(j, "eta_crit");
  r.rhs_evaluations = Whole<long>(j, "rhs_evaluations");
  ForEachNumber(r.metrics, [&](const char* k, double& v) { v = Get(j, k); });
  return r;
}

}  // namespace

json ToJson(const MemberResult& m) {
  json cases = json::array();
  for (std::size_t c = 0; c < m.records.size(); ++c) {
    json designs = json::array();
    for (const Record& r : m.records[c]) designs.push_back(RecordJson(r));
    cases.push_back({{"factors", FactorsJson(m.factors[c])}, {"designs", designs}});
  }
  json j = {{"member", m.member}, {"cases", cases}};
  if (m.sea_seed != 0) j["sea_seed"] = m.sea_seed;  // periscope members: the member's sea
  return j;
}

MemberResult MemberFromJson(const json& j) {
  try {
    MemberResult m;
    m.member = Whole<std::uint64_t>(j, "member");
    if (j.contains("sea_seed")) m.sea_seed = Whole<std::uint64_t>(j, "sea_seed");
    for (const json& c : j.at("cases")) {
      m.factors.push_back(FactorsFromJson(c.at("factors")));
      std::vector<Record> row;
      for (const json& d : c.at("designs")) row.push_back(RecordFromJson(d));
      m.records.push_back(std::move(row));
    }
    return m;
  } catch (const json::exception& e) {
    throw std::invalid_argument(std::string("member record: ") + e.what());
  }
}

}  // namespace smc::ensemble
