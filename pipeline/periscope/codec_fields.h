#pragma once
// The field readers and writers of the Session's entry codecs (session_codec.h), shared by
// session_codec.cc (calibrations, optima) and study_codec.cc (realisation spreads, replicate
// searches). Numbers go through report/json_number.h (a finite double as the shortest JSON
// number that reads back to it, +-inf as "inf"/"-inf", NaN as null). A reader throws BadField
// with a sentence naming the field when it is missing or not of its type; Decode turns that
// (or text that is not JSON) into nullopt and `*why`.
#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "pipeline/periscope/optimise_design.h"
#include "pipeline/report/json_number.h"

namespace smc::periscope::codec_fields {

using Json = nlohmann::json;

// A field that is missing or not what it should be (the sentence of Decode*'s `why`).
class BadField : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

inline const Json& At(const Json& o, const char* name) {
  if (!o.is_object() || !o.contains(name)) throw BadField(std::string("no field ") + name);
  return o.at(name);
}
inline double Num(const Json& o, const char* name) {
  const std::optional<double> v = report::FromJsonNumber(At(o, name));
  if (!v) throw BadField(std::string(name) + " is not a number");
  return *v;
}
inline long long Int(const Json& o, const char* name) {
  const Json& j = At(o, name);
  if (!j.is_number_integer()) throw BadField(std::string(name) + " is not an integer");
  return j.get<long long>();
}
inline std::uint64_t Unsigned(const Json& o, const char* name) {
  const Json& j = At(o, name);
  if (!j.is_number_unsigned()) throw BadField(std::string(name) + " is not an unsigned integer");
  return j.get<std::uint64_t>();
}
inline bool Bool(const Json& o, const char* name) {
  const Json& j = At(o, name);
  if (!j.is_boolean()) throw BadField(std::string(name) + " is not true or false");
  return j.get<bool>();
}
inline std::string Text(const Json& o, const char* name) {
  const Json& j = At(o, name);
  if (!j.is_string()) throw BadField(std::string(name) + " is not a string");
  return j.get<std::string>();
}
inline const Json& Array(const Json& o, const char* name) {
  const Json& j = At(o, name);
  if (!j.is_array()) throw BadField(std::string(name) + " is not an array");
  return j;
}
template <class E>
E Enum(const Json& o, const char* name, int count) {
  const long long v = Int(o, name);
  if (v < 0 || v >= count) throw BadField(std::string(name) + " is not a known value");
  return static_cast<E>(v);
}

inline Json Numbers(const std::vector<double>& v) {
  Json a = Json::array();
  for (double x : v) a.push_back(report::JsonNumber(x));
  return a;
}
inline std::vector<double> NumbersOf(const Json& a, const char* name) {
  std::vector<double> v;
  for (const Json& x : a) {
    const std::optional<double> d = report::FromJsonNumber(x);
    if (!d) throw BadField(std::string(name) + " holds something that is not a number");
    v.push_back(*d);
  }
  return v;
}
inline std::vector<double> NumVec(const Json& o, const char* name) {
  return NumbersOf(Array(o, name), name);
}

inline Json MetricsJson(const periscope::ErrorMetrics& m) {
  return Numbers({m.mean_depth_ft, m.rms_error_ft, m.max_error_ft});
}
inline periscope::ErrorMetrics MetricsOf(const Json& o, const char* name) {
  const std::vector<double> v = NumVec(o, name);
  if (v.size() != 3) throw BadField(std::string(name) + " is not three numbers");
  return {v[0], v[1], v[2]};
}

// The text of `j` as a decoded value, or nullopt with `*why` (a torn entry, a bad field).
template <class T, class Of>
std::optional<T> Decode(const std::string& text, std::string* why, const Of& of) {
  const Json j = Json::parse(text, nullptr, false);
  try {
    if (j.is_discarded()) throw BadField("it is not JSON (a torn or foreign entry)");
    return of(j);
  } catch (const std::exception& e) {  // BadField, or nlohmann's on a value out of range
    if (why) *why = e.what();
    return std::nullopt;
  }
}

}  // namespace smc::periscope::codec_fields
