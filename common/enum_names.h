// One pattern for an enum's names: a constexpr table of {value, "name"} pairs per enum, and to_name /
// from_name over it. The one fallback rule: a value or a text the table does not hold is an error, never
// a silent default (from_name: std::invalid_argument naming the text and the allowed names; to_name: a
// value outside the table is a bug, std::logic_error).
#pragma once

#include <array>
#include <cstddef>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace vsgrasp {

template <class Enum>
struct EnumName {
  Enum value;
  const char* name;
};

/// The names of one enum; `what` names the kind of value in messages ("learning rule").
template <class Enum, std::size_t N>
struct EnumNames {
  const char* what;
  std::array<EnumName<Enum>, N> names;
};

/// The allowed names joined for a message: "a", "a or b", "a, b or c".
template <class Enum, std::size_t N>
std::string names_text(const EnumNames<Enum, N>& table) {
  std::string text;
  for (std::size_t i = 0; i < N; ++i) {
    if (i > 0) text += i + 1 == N ? " or " : ", ";
    text += table.names[i].name;
  }
  return text;
}

/// The names in table order (what a scenario key's choices are).
template <class Enum, std::size_t N>
std::vector<std::string> names_of(const EnumNames<Enum, N>& table) {
  std::vector<std::string> out;
  for (const auto& entry : table.names) out.emplace_back(entry.name);
  return out;
}

template <class Enum, std::size_t N>
const char* to_name(const EnumNames<Enum, N>& table, Enum value) {
  for (const auto& entry : table.names)
    if (entry.value == value) return entry.name;
  throw std::logic_error(std::string(table.what) + " " + std::to_string(static_cast<long long>(value)) +
                         " has no name (expected " + names_text(table) + ")");
}

template <class Enum, std::size_t N>
Enum from_name(const EnumNames<Enum, N>& table, std::string_view text) {
  for (const auto& entry : table.names)
    if (text == entry.name) return entry.value;
  throw std::invalid_argument("unknown " + std::string(table.what) + " '" + std::string(text) +
                              "' (expected " + names_text(table) + ")");
}

}  // namespace vsgrasp
