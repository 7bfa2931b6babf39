#pragma once
// Strict YAML reading of a struct from its schema (schema.h): every field that is not kDerived
// is read from the scenario map under its name (or the name this section gives it), as
// YamlMap reads it: a wrong type, a non-finite number or an unknown choice is an InputError
// naming the file, the key, the line and what was expected. A key the section does not
// require takes the struct's value, which is written back into the YAML document (so
// `resolved` in result.json, built from that document, shows every default used). Once every
// field is read, the rules are checked in field order and the first broken one is an
// InputError at that field's key with the rule's expectation ("a positive run length in s").
//
// A nested struct is a sub-map under its name (created when absent, so its own fields take
// their defaults), finished here; with kInline its fields are read from the holder's map. A
// Group is a sub-map of the holder's own fields. The caller finishes the map it passes.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "pipeline/common/schema.h"
#include "pipeline/common/strict_yaml.h"

namespace smc::schema {

// How one scenario section spells a struct.
// (Default member initialisers: a designated initialiser may name any subset of them.)
struct ReadOptions {
  std::vector<std::string> required = {};  // keys the section must state (the rest take defaults)
  std::vector<std::pair<std::string, std::string>> keys = {};  // field name -> its key here
  std::vector<std::string> skip = {};  // fields this section does not state (the caller sets them)
};

class YamlArchive {
 public:
  // kRead sets every field from the map; kCheck then throws at the first broken rule.
  enum class Pass { kRead, kCheck };
  YamlArchive(YamlMap* map, const ReadOptions* how, Pass pass) : map_(map), how_(how), pass_(pass) {}

  template <class T, class... Extra>
  void Visit(const char* name, T* field, const Extra&... extra) {
    const unsigned flags = detail::FlagsOf(extra...);
    if ((flags & kDerived) || Skipped(name)) return;
    const std::string key = KeyOf(name);
    if constexpr (HasSchema<T>::value) {
      if (flags & kInline) {
        field->Serialize(this);
      } else {
        YamlMap sub = Sub(key);
        YamlArchive inner(&sub, how_, pass_);
        field->Serialize(&inner);
        if (pass_ == Pass::kRead) sub.Finish();
      }
    } else if (pass_ == Pass::kRead) {
      ReadLeaf(key, field);
    } else if (const char* expected = detail::FirstFailed(extra...)) {
      map_->Fail(key, expected);
    }
  }

  template <class T, class... Extra>
  void Choice(const char* name, T* field, const Names<T>& names, const Extra&... extra) {
    if ((detail::FlagsOf(extra...) & kDerived) || Skipped(name)) return;
    const std::string key = KeyOf(name);
    if (pass_ == Pass::kCheck) {
      if (const char* expected = detail::FirstFailed(extra...)) map_->Fail(key, expected);
      return;
    }
    std::vector<std::string> allowed;
    for (const auto& [v, n] : names) allowed.push_back(n);
    if (!map_->Has(key) && !Required(key)) {
      YAML::Node node = map_->node();  // a handle on the document's node
      node[key] = NameOf(names, *field);
    }
    const std::string chosen = map_->Choice(key, allowed);
    for (const auto& [v, n] : names)
      if (chosen == n) *field = v;
  }

  template <class T, class... Extra>
  void ChoiceList(const char* name, std::vector<T>* field, const Names<T>& names,
                  const Extra&... extra) {
    if ((detail::FlagsOf(extra...) & kDerived) || Skipped(name)) return;
    const std::string key = KeyOf(name);
    if (pass_ == Pass::kCheck) {
      if (const char* expected = detail::FirstFailed(extra...)) map_->Fail(key, expected);
      return;
    }
    std::string list;
    for (const auto& [v, n] : names) list += (list.empty() ? "" : " and/or ") + std::string(n);
    if (!map_->Has(key) && !Required(key) && !field->empty()) {
      YAML::Node node = map_->node();
      YAML::Node seq(YAML::NodeType::Sequence);
      for (const T& v : *field) seq.push_back(NameOf(names, v));
      node[key] = seq;
    }
    std::vector<T> values;
    for (const std::string& s : map_->Strings(key)) {  // missing or empty: an error
      bool known = false;
      for (const auto& [v, n] : names)
        if (s == n) {
          values.push_back(v);
          known = true;
        }
      if (!known) map_->Fail(key, "a list of " + list + ", got '" + s + "'");
    }
    *field = std::move(values);
  }

  template <class Body>
  void Group(const char* name, Body&& body) {
    YamlMap sub = Sub(KeyOf(name));
    YamlArchive inner(&sub, how_, pass_);
    body(&inner);
    if (pass_ == Pass::kRead) sub.Finish();
  }

 private:
  bool Skipped(const char* name) const {
    return std::find(how_->skip.begin(), how_->skip.end(), name) != how_->skip.end();
  }
  bool Required(const std::string& key) const {
    return std::find(how_->required.begin(), how_->required.end(), key) != how_->required.end();
  }
  std::string KeyOf(const char* name) const {
    for (const auto& [field, key] : how_->keys)
      if (field == name) return key;
    return name;
  }
  YamlMap Sub(const std::string& key) {
    if (!map_->Has(key) && !Required(key)) {
      YAML::Node node = map_->node();
      node[key] = YAML::Node(YAML::NodeType::Map);
    }
    return map_->Map(key);
  }
  template <class T>
  void Default(const std::string& key, const T& value) {
    if (map_->Has(key) || Required(key)) return;
    YAML::Node node = map_->node();
    node[key] = value;
  }

  void ReadLeaf(const std::string& key, double* v) {
    Default(key, *v);
    *v = map_->Number(key);
  }
  void ReadLeaf(const std::string& key, int* v) {
    Default(key, *v);
    *v = map_->Integer(key);
  }
  void ReadLeaf(const std::string& key, long* v) {
    Default(key, *v);
    *v = map_->Integer(key);
  }
  void ReadLeaf(const std::string& key, std::uint64_t* v) {
    Default(key, static_cast<unsigned long long>(*v));
    *v = map_->Unsigned(key);  // digits over the whole range (a seed)
  }
  void ReadLeaf(const std::string& key, bool* v) {
    Default(key, *v);
    *v = map_->Bool(key);
  }
  void ReadLeaf(const std::string& key, std::string* v) {
    Default(key, *v);
    *v = map_->String(key);
  }
  void ReadLeaf(const std::string& key, std::optional<double>* v) {
    if (!map_->Has(key) && !Required(key)) {  // the default, a number or null (none)
      YAML::Node node = map_->node();
      node[key] = *v ? YAML::Node(**v) : YAML::Node(YAML::NodeType::Null);
    }
    *v = map_->OptionalNumber(key);
  }

  YamlMap* map_;
  const ReadOptions* how_;
  Pass pass_;
};

// Reads every field of `value` from `map` (see above); `value` holds the defaults on entry.
// Does not finish `map`.
template <class S>
void Read(YamlMap& map, S* value, const ReadOptions& how = {}) {
  YamlArchive read(&map, &how, YamlArchive::Pass::kRead);
  value->Serialize(&read);
  // The rules once every field is set (a rule may name a later field), in field order.
  YamlArchive check(&map, &how, YamlArchive::Pass::kCheck);
  value->Serialize(&check);
}

}  // namespace smc::schema
