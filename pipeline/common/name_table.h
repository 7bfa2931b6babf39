#pragma once
// One name table per enum of names that scenarios and reports spell (the metrics and claim
// quantities of an ensemble, ...): the enum value, its spelling, in report order. The look-ups
// both ways and the list of spellings are the three functions below, for every such table.
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace smc {

template <class Enum>
struct NameEntry {
  Enum value;
  const char* name;
};

// The spelling of `value`; "?" when the table lacks it.
template <class Enum, std::size_t N>
const char* NameOf(const NameEntry<Enum> (&table)[N], Enum value) {
  for (const NameEntry<Enum>& e : table)
    if (e.value == value) return e.name;
  return "?";
}

// The value spelled `name`, if the table has it.
template <class Enum, std::size_t N>
std::optional<Enum> ValueNamed(const NameEntry<Enum> (&table)[N], std::string_view name) {
  for (const NameEntry<Enum>& e : table)
    if (name == e.name) return e.value;
  return std::nullopt;
}

// Every value, or every spelling, in table order.
template <class Enum, std::size_t N>
std::vector<Enum> ValuesOf(const NameEntry<Enum> (&table)[N]) {
  std::vector<Enum> v;
  for (const NameEntry<Enum>& e : table) v.push_back(e.value);
  return v;
}
template <class Enum, std::size_t N>
std::vector<std::string> NamesOf(const NameEntry<Enum> (&table)[N]) {
  std::vector<std::string> v;
  for (const NameEntry<Enum>& e : table) v.push_back(e.name);
  return v;
}

}  // namespace smc
