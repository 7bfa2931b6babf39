#pragma once
// One schema per options struct (after Drake's `Serialize(Archive*)`, docs/conventions.md): a
// struct lists its fields, with their rules, once, and every other description of it is derived
// from that list by an archive that visits it:
//   schema::Validate(o)        "" or the first broken rule as a sentence (the struct's Validate())
//   schema::Key(o)             every field as text (numbers to 17 digits): the Session cache keys
//   schema::Read(map, &o)      strict YAML reading (schema_yaml.h): every field under its key,
//                              defaults written back into the document `resolved` comes from
//   schema::ToJson(o)          every field as a JSON object (schema_json.h)
//
// A struct declares
//   struct Protocol {
//     static constexpr const char* kSchemaName = "Protocol";
//     double t_end_s = 400.0;
//     ...
//     template <class Archive>
//     void Serialize(Archive* a) {
//       a->Visit("t_end_s", &t_end_s, schema::Check([&] { return t_end_s > settle_s; },
//                                                   "a run end in s after settle_s"));
//       a->Choice("start", &start, {{StartCondition::kTrimmed, "trimmed"}, {StartCondition::kRest, "rest"}});
//       a->Visit("realisation", &realisation, schema::kInline);  // a struct with its own Serialize
//     }
//   };
// Field types: double, int, long, std::uint64_t, bool, std::string, std::optional<double>, a
// struct with Serialize (nested: a sub-map in YAML, braces in the key; kInline: its fields
// among the holder's), Choice (an enum, or a bool, spelt by names) and ChoiceList (a list of
// them). A Check's predicate is written positively and failed when false, so that a NaN fails
// every check (`t_end_s > 0` fails for NaN); its `expected` says what a valid value is, in the
// words an input error gives ("a positive run length in s").
// Flags of a field: kNotInKey (it cannot change the result: a thread count, a progress label),
// kDerived (not a scenario key: set by the caller or from other fields, e.g. a case's sea state
// from its name), kInline (a nested struct's fields read from the holder's own map).
#include <cstdint>
#include <optional>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "pipeline/common/number_text.h"

namespace smc::schema {

enum Flag : unsigned { kNotInKey = 1u, kDerived = 2u, kInline = 4u };

// A rule of one field (see above). `holds` is called with no argument after every field is set.
template <class Predicate>
struct CheckOf {
  Predicate holds;
  const char* expected;
};
template <class Predicate>
CheckOf<Predicate> Check(Predicate holds, const char* expected) {
  return {std::move(holds), expected};
}

// Names of the values of a Choice field, in the order the error message lists them.
template <class T>
using Names = std::vector<std::pair<T, const char*>>;

// The name of `value`; a text value outside the names is itself (a case named in a test), any
// other value outside them "?".
template <class T>
std::string NameOf(const Names<T>& names, const T& value) {
  for (const auto& [v, n] : names)
    if (v == value) return n;
  if constexpr (std::is_same_v<T, std::string>) return value;
  else return "?";
}

// Whether T lists its fields (has `template <class A> void Serialize(A*)`).
template <class T, class = void>
struct HasSchema : std::false_type {};
template <class T>
struct HasSchema<T, std::void_t<decltype(T::kSchemaName)>> : std::true_type {};

namespace detail {

// The flags and checks after a field's name and pointer, split apart.
inline unsigned FlagsOf() { return 0u; }
template <class First, class... Rest>
unsigned FlagsOf(const First& first, const Rest&... rest) {
  if constexpr (std::is_same_v<First, Flag> || std::is_same_v<First, unsigned>)
    return static_cast<unsigned>(first) | FlagsOf(rest...);
  else
    return FlagsOf(rest...);
}

// The expected text of the first check that fails, nullptr when every check holds.
inline const char* FirstFailed() { return nullptr; }
template <class First, class... Rest>
const char* FirstFailed(const First& first, const Rest&... rest) {
  if constexpr (!std::is_same_v<First, Flag> && !std::is_same_v<First, unsigned>) {
    if (!first.holds()) return first.expected;
  }
  return FirstFailed(rest...);
}

template <class T>
std::string ValueText(const T& v);

}  // namespace detail

template <class S>
std::string Key(const S& value);

namespace detail {

template <class T>
std::string ValueText(const T& v) {
  if constexpr (HasSchema<T>::value) return Key(v);
  else if constexpr (std::is_same_v<T, bool>) return v ? "true" : "false";
  else if constexpr (std::is_same_v<T, std::string>) return "'" + v + "'";
  else if constexpr (std::is_same_v<T, std::optional<double>>) return v ? Num(*v, 17) : "none";
  else if constexpr (std::is_floating_point_v<T>) return Num(v, 17);
  else return std::to_string(v);
}

}  // namespace detail

// The first broken rule of `value` (and of the structs it holds, in field order) as one
// sentence "<Struct>.<field> = <value>: expected <what>." ("" when every rule holds).
class ValidateArchive {
 public:
  template <class T, class... Extra>
  void Visit(const char* name, T* field, const Extra&... extra) {
    if (!why_.empty()) return;
    if constexpr (HasSchema<T>::value) Of(*field);  // the inner struct's sentence, unchanged
    if (!why_.empty()) return;
    if (const char* expected = detail::FirstFailed(extra...))
      why_ = std::string(struct_name_) + "." + name + " = " + detail::ValueText(*field) +
             ": expected " + expected + ".";
  }
  template <class T, class... Extra>
  void Choice(const char* name, T* field, const Names<T>& names, const Extra&... extra) {
    if (!why_.empty()) return;
    if (const char* expected = detail::FirstFailed(extra...))
      why_ = std::string(struct_name_) + "." + name + " = " + NameOf(names, *field) +
             ": expected " + expected + ".";
  }
  template <class T, class... Extra>
  void ChoiceList(const char* name, std::vector<T>* field, const Names<T>&, const Extra&... extra) {
    if (!why_.empty()) return;
    if (const char* expected = detail::FirstFailed(extra...))
      why_ = std::string(struct_name_) + "." + name + " (" + std::to_string(field->size()) +
             " entries): expected " + expected + ".";
  }
  // A sub-map of the YAML form whose fields are the holder's own (see schema_yaml.h).
  template <class Body>
  void Group(const char*, Body&& body) {
    body(this);
  }

  template <class S>
  std::string Of(const S& value) {
    const char* outer = struct_name_;
    struct_name_ = S::kSchemaName;
    const_cast<S&>(value).Serialize(this);  // visits only reads
    struct_name_ = outer;
    return why_;
  }

 private:
  const char* struct_name_ = "";
  std::string why_;
};

template <class S>
std::string Validate(const S& value) {
  ValidateArchive a;
  return a.Of(value);
}

// Every field but the kNotInKey ones as text: "{name value name value ...}", a nested struct in
// braces, numbers to 17 digits (so two keys are equal only when every input is).
class KeyArchive {
 public:
  template <class T, class... Extra>
  void Visit(const char* name, T* field, const Extra&... extra) {
    if (detail::FlagsOf(extra...) & kNotInKey) return;
    Name(name);
    if constexpr (HasSchema<T>::value) Of(*field);
    else text_ += detail::ValueText(*field);
  }
  template <class T, class... Extra>
  void Choice(const char* name, T* field, const Names<T>& names, const Extra&... extra) {
    if (detail::FlagsOf(extra...) & kNotInKey) return;
    Name(name);
    text_ += NameOf(names, *field);
  }
  template <class T, class... Extra>
  void ChoiceList(const char* name, std::vector<T>* field, const Names<T>& names,
                  const Extra&... extra) {
    if (detail::FlagsOf(extra...) & kNotInKey) return;
    Name(name);
    text_ += "[";
    for (std::size_t i = 0; i < field->size(); ++i)
      text_ += (i ? " " : "") + NameOf(names, (*field)[i]);
    text_ += "]";
  }
  template <class Body>
  void Group(const char*, Body&& body) {
    body(this);
  }

  template <class S>
  void Of(const S& value) {
    text_ += "{";
    first_ = true;
    const_cast<S&>(value).Serialize(this);  // visits only reads
    text_ += "}";
    first_ = false;
  }
  const std::string& text() const { return text_; }

 private:
  void Name(const char* name) {
    if (!first_) text_ += " ";
    first_ = false;
    text_ += name;
    text_ += " ";
  }
  std::string text_;
  bool first_ = true;
};

template <class S>
std::string Key(const S& value) {
  KeyArchive a;
  a.Of(value);
  return a.text();
}

// The names of the fields, in order, nested ones as "outer.inner" (kInline ones too: a test
// visits every field with them).
class NamesArchive {
 public:
  template <class T, class... Extra>
  void Visit(const char* name, T* field, const Extra&...) {
    if constexpr (HasSchema<T>::value) {
      const std::string outer = prefix_;
      prefix_ += std::string(name) + ".";
      field->Serialize(this);
      prefix_ = outer;
    } else {
      names_.push_back(prefix_ + name);
    }
  }
  template <class T, class... Extra>
  void Choice(const char* name, T*, const Names<T>&, const Extra&...) {
    names_.push_back(prefix_ + name);
  }
  template <class T, class... Extra>
  void ChoiceList(const char* name, std::vector<T>*, const Names<T>&, const Extra&...) {
    names_.push_back(prefix_ + name);
  }
  template <class Body>
  void Group(const char*, Body&& body) {
    body(this);
  }
  std::vector<std::string> names_;

 private:
  std::string prefix_;
};

template <class S>
std::vector<std::string> FieldNames(const S& value) {
  NamesArchive a;
  const_cast<S&>(value).Serialize(&a);  // visits only reads
  return a.names_;
}

}  // namespace smc::schema
