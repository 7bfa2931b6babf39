#pragma once
// Every field of a struct with a schema (pipeline/common/schema.h) reaches what is derived from
// its field list: ExpectEveryFieldReaches(base, how) changes one field of `base` at a time
// (a number halved, else one and a half times, else plus one, an integer plus one, else two, a flag
// flipped, a choice the next one; whichever keeps the struct valid) and checks that
//   - the cache key changes (schema::Key), or stays equal for a kNotInKey field;
//   - a scenario field (not kDerived, not skipped by `how`) written into a YAML map under its
//     key is read back by schema::Read (the whole struct compared through schema::ToJson);
//   - the YAML document after reading an empty map holds every scenario field with its value
//     (what `resolved` in result.json is built from), so the changed field shows there.
// Returns the fields that are not scenario keys (kDerived or skipped), for the test to list. A
// member of the struct that its Serialize does not visit fails the test (MemberCount).
#include <gtest/gtest.h>

#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>
#include <yaml-cpp/yaml.h>

#include "pipeline/common/schema.h"
#include "pipeline/common/schema_json.h"
#include "pipeline/common/schema_yaml.h"

namespace smc::test_support {

// Changes the leaf field number `target` (in visiting order, nested ones included) by `step`
// (0: halve, 1: times 1.5, 2: plus one; integers always plus one) and records its name and flags.
class PerturbArchive {
 public:
  PerturbArchive(int target, int step) : target_(target), step_(step) {}

  template <class T, class... Extra>
  void Visit(const char* name, T* field, const Extra&... extra) {
    const unsigned flags = schema::detail::FlagsOf(extra...);
    if constexpr (schema::HasSchema<T>::value) {
      const unsigned outer_flags = inherited_;
      const std::string outer_prefix = prefix_;
      inherited_ |= flags & (schema::kDerived | schema::kNotInKey);
      prefix_ += std::string(name) + ".";
      field->Serialize(this);
      inherited_ = outer_flags;
      prefix_ = outer_prefix;
    } else if (Hit(name, flags)) {
      Change(field);
    }
  }
  template <class T, class... Extra>
  void Choice(const char* name, T* field, const schema::Names<T>& names, const Extra&... extra) {
    if (!Hit(name, schema::detail::FlagsOf(extra...))) return;
    for (std::size_t i = 0; i < names.size(); ++i)
      if (names[i].first == *field) {
        *field = names[(i + 1) % names.size()].first;
        return;
      }
    *field = names.front().first;
  }
  template <class T, class... Extra>
  void ChoiceList(const char* name, std::vector<T>* field, const schema::Names<T>& names,
                  const Extra&... extra) {
    if (!Hit(name, schema::detail::FlagsOf(extra...))) return;
    if (field->size() > 1) field->pop_back();
    else *field = {names.back().first};
  }
  template <class Body>
  void Group(const char*, Body&& body) {
    body(this);
  }

  int leaves() const { return index_; }
  const std::string& name() const { return name_; }
  const std::string& leaf() const { return leaf_; }
  unsigned flags() const { return flags_; }

 private:
  bool Hit(const char* name, unsigned flags) {
    if (index_++ != target_) return false;
    name_ = prefix_ + name;
    leaf_ = name;
    flags_ = flags | inherited_;
    return true;
  }
  void Change(double* v) {
    if (step_ == 0) *v = *v == 0.0 ? 0.5 : 0.5 * *v;
    else if (step_ == 1) *v = *v == 0.0 ? 1.5 : 1.5 * *v;
    else *v += 1.0;
  }
  void Change(std::optional<double>* v) { *v = *v ? **v + 1.0 : 1.0; }
  void Change(bool* v) { *v = !*v; }
  void Change(std::string* v) { *v += "_changed"; }
  template <class I>
  void Change(I* v) {
    *v += static_cast<I>(step_ + 1);  // 1, else 2 (an odd count stays odd), else 3
  }

  int target_, step_;
  int index_ = 0;
  unsigned inherited_ = 0u;
  std::string prefix_, name_, leaf_;
  unsigned flags_ = 0u;
};

// Writes the scenario fields of a struct into a YAML map, as a scenario would state them.
class YamlWriteArchive {
 public:
  YamlWriteArchive(YAML::Node node, const schema::ReadOptions* how) : node_(node), how_(how) {}

  template <class T, class... Extra>
  void Visit(const char* name, T* field, const Extra&... extra) {
    const unsigned flags = schema::detail::FlagsOf(extra...);
    if (Skip(name, flags)) return;
    if constexpr (schema::HasSchema<T>::value) {
      if (flags & schema::kInline) {
        field->Serialize(this);
      } else {
        YamlWriteArchive inner(Sub(KeyOf(name)), how_);
        field->Serialize(&inner);
      }
    } else if constexpr (std::is_same_v<T, std::optional<double>>) {
      if (*field) node_[KeyOf(name)] = **field;
      else node_[KeyOf(name)] = YAML::Node(YAML::NodeType::Null);
    } else if constexpr (std::is_same_v<T, std::uint64_t>) {
      node_[KeyOf(name)] = static_cast<unsigned long long>(*field);
    } else {
      node_[KeyOf(name)] = *field;
    }
  }
  template <class T, class... Extra>
  void Choice(const char* name, T* field, const schema::Names<T>& names, const Extra&... extra) {
    if (!Skip(name, schema::detail::FlagsOf(extra...))) node_[KeyOf(name)] = schema::NameOf(names, *field);
  }
  template <class T, class... Extra>
  void ChoiceList(const char* name, std::vector<T>* field, const schema::Names<T>& names,
                  const Extra&... extra) {
    if (Skip(name, schema::detail::FlagsOf(extra...))) return;
    YAML::Node seq(YAML::NodeType::Sequence);
    for (const T& v : *field) seq.push_back(schema::NameOf(names, v));
    node_[KeyOf(name)] = seq;
  }
  template <class Body>
  void Group(const char* name, Body&& body) {
    YamlWriteArchive inner(Sub(KeyOf(name)), how_);
    body(&inner);
  }

 private:
  bool Skip(const char* name, unsigned flags) const {
    if (flags & schema::kDerived) return true;
    for (const auto& s : how_->skip)
      if (s == name) return true;
    return false;
  }
  std::string KeyOf(const char* name) const {
    for (const auto& [field, key] : how_->keys)
      if (field == name) return key;
    return name;
  }
  YAML::Node Sub(const std::string& key) {
    node_[key] = YAML::Node(YAML::NodeType::Map);
    return node_[key];
  }
  YAML::Node node_;
  const schema::ReadOptions* how_;
};

// A YAML tree as JSON (numbers as numbers), to compare two documents whatever their key order.
inline nlohmann::json NodeJson(const YAML::Node& node) {
  if (node.IsNull()) return nullptr;
  if (node.IsScalar()) {
    if (node.Scalar() == "true" || node.Scalar() == "false") return node.Scalar() == "true";
    try {
      std::size_t used = 0;
      const double v = std::stod(node.Scalar(), &used);
      if (used == node.Scalar().size()) return v;
    } catch (const std::exception&) {
    }
    return node.Scalar();
  }
  if (node.IsSequence()) {
    nlohmann::json a = nlohmann::json::array();
    for (const auto& item : node) a.push_back(NodeJson(item));
    return a;
  }
  nlohmann::json o = nlohmann::json::object();
  for (const auto& kv : node) o[kv.first.Scalar()] = NodeJson(kv.second);
  return o;
}

template <class S>
YAML::Node ScenarioYaml(const S& value, const schema::ReadOptions& how) {
  YAML::Node doc(YAML::NodeType::Map);
  YamlWriteArchive w(doc, &how);
  const_cast<S&>(value).Serialize(&w);
  return doc;
}

// How many members an aggregate struct has (static members aside): the largest N for which
// S{f1, ..., fN} compiles with initialisers that convert to anything. A struct whose schema
// (Serialize) visits fewer top-level fields than this has a member the schema misses.
struct AnyMember {
  template <class T>
  operator T() const;                             // declared only: unevaluated contexts
  operator std::optional<double>() const;         // preferred over optional's converting constructor
};
template <class S, class... Initialisers>
constexpr std::size_t MemberCount() {
  if constexpr (requires { S{Initialisers{}..., AnyMember{}}; })
    return MemberCount<S, Initialisers..., AnyMember>();
  else
    return sizeof...(Initialisers);
}

// The top-level fields a schema visits (a Group's fields are the holder's own).
class TopLevelCount {
 public:
  template <class T, class... Extra>
  void Visit(const char*, T*, const Extra&...) { ++n; }
  template <class T, class... Extra>
  void Choice(const char*, T*, const schema::Names<T>&, const Extra&...) { ++n; }
  template <class T, class... Extra>
  void ChoiceList(const char*, std::vector<T>*, const schema::Names<T>&, const Extra&...) { ++n; }
  template <class Body>
  void Group(const char*, Body&& body) { body(this); }
  std::size_t n = 0;
};

template <class S>
std::vector<std::string> ExpectEveryFieldReaches(const S& base, schema::ReadOptions how = {}) {
  EXPECT_EQ(schema::Validate(base), "") << "the base of the test must be valid";
  TopLevelCount top;
  const_cast<S&>(base).Serialize(&top);
  EXPECT_EQ(top.n, MemberCount<S>()) << S::kSchemaName << " has a member its Serialize does not visit";
  PerturbArchive count(-1, 0);
  const_cast<S&>(base).Serialize(&count);
  std::vector<std::string> not_scenario_keys;
  how.required.clear();  // the test reads maps that state every key, or none
  for (int k = 0; k < count.leaves(); ++k) {
    S changed = base;
    PerturbArchive p(k, 0);
    for (int step = 0; step < 3; ++step) {
      changed = base;
      p = PerturbArchive(k, step);
      changed.Serialize(&p);
      if (schema::Validate(changed).empty()) break;
    }
    SCOPED_TRACE("field " + p.name());
    if (!schema::Validate(changed).empty()) {
      ADD_FAILURE() << "no valid change of this field was found: " << schema::Validate(changed);
      continue;
    }
    if (p.flags() & schema::kNotInKey)
      EXPECT_EQ(schema::Key(changed), schema::Key(base)) << "a kNotInKey field changed the key";
    else
      EXPECT_NE(schema::Key(changed), schema::Key(base)) << "the field does not reach the cache key";
    bool skipped = false;
    for (const auto& s : how.skip) skipped |= s == p.leaf();
    if ((p.flags() & schema::kDerived) || skipped) {
      not_scenario_keys.push_back(p.name());
      continue;
    }
    // Read from a map that states it.
    const YAML::Node stated = ScenarioYaml(changed, how);
    S read = base;
    YAML::Node doc = YAML::Clone(stated);
    YamlMap map(doc, "fields.yaml", "");
    schema::Read(map, &read, how);
    EXPECT_EQ(schema::ToJson(read), schema::ToJson(changed)) << "the field is not read from its key";
    // Every default written back, this field's value too.
    S defaulted = changed;
    YAML::Node empty(YAML::NodeType::Map);
    YamlMap empty_map(empty, "fields.yaml", "");
    schema::Read(empty_map, &defaulted, how);
    EXPECT_EQ(NodeJson(empty), NodeJson(stated)) << "a default is not written back";
    EXPECT_NE(NodeJson(stated), NodeJson(ScenarioYaml(base, how))) << "the field does not show in the document";
  }
  return not_scenario_keys;
}

}  // namespace smc::test_support
