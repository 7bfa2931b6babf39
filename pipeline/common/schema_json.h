#pragma once
// Every field of a struct with a schema (schema.h) as a JSON object, kDerived and kNotInKey
// fields included: a nested struct is an object, a Choice its name, a ChoiceList a list of
// names, an empty optional null. Non-finite numbers are written as report::JsonNumber writes
// them ("inf", "-inf", null for NaN; docs/report_diff.md).
#include <cmath>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "pipeline/common/schema.h"

namespace smc::schema {

class JsonArchive {
 public:
  template <class T, class... Extra>
  void Visit(const char* name, T* field, const Extra&...) {
    if constexpr (HasSchema<T>::value) json_[name] = ToJsonOf(*field);
    else if constexpr (std::is_same_v<T, std::optional<double>>)
      json_[name] = *field ? Number(**field) : nlohmann::json(nullptr);
    else if constexpr (std::is_floating_point_v<T>) json_[name] = Number(*field);
    else json_[name] = *field;
  }
  template <class T, class... Extra>
  void Choice(const char* name, T* field, const Names<T>& names, const Extra&...) {
    json_[name] = NameOf(names, *field);
  }
  template <class T, class... Extra>
  void ChoiceList(const char* name, std::vector<T>* field, const Names<T>& names, const Extra&...) {
    nlohmann::json list = nlohmann::json::array();
    for (const T& v : *field) list.push_back(NameOf(names, v));
    json_[name] = list;
  }
  template <class Body>
  void Group(const char*, Body&& body) {
    body(this);
  }

  template <class S>
  static nlohmann::json ToJsonOf(const S& value) {
    JsonArchive a;
    const_cast<S&>(value).Serialize(&a);  // visits only reads
    return a.json_;
  }

 private:
  static nlohmann::json Number(double v) {
    if (std::isnan(v)) return nullptr;
    if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
    return v;
  }
  nlohmann::json json_ = nlohmann::json::object();
};

template <class S>
nlohmann::json ToJson(const S& value) {
  return JsonArchive::ToJsonOf(value);
}

}  // namespace smc::schema
