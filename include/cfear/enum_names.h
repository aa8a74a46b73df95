#pragma once
// One way to name the values of an enum (a dataset, a loss, a pose format, a scene): a table of
// {value, name} pairs, looked up both ways, and the list of names an error message offers.
#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <utility>

namespace cfear {

template <typename Enum>
struct EnumName {
  Enum value;
  const char* name;
};

template <typename Enum, std::size_t N>
using EnumNames = std::array<EnumName<Enum>, N>;

// The name of `value`, or `fallback` when the table has none (a value added to the enum but not
// to its table).
template <typename Enum, std::size_t N>
const char* nameOf(Enum value, const EnumNames<Enum, N>& table, const char* fallback = "?") {
  for (const EnumName<Enum>& entry : table)
    if (entry.value == value) return entry.name;
  return fallback;
}

template <typename Enum, std::size_t N>
std::optional<Enum> valueNamed(std::string_view name, const EnumNames<Enum, N>& table) {
  for (const EnumName<Enum>& entry : table)
    if (name == entry.name) return entry.value;
  return std::nullopt;
}

// "a, b or c": the names, in table order, for "expected ..." in an error message.
template <typename Enum, std::size_t N>
std::string nameList(const EnumNames<Enum, N>& table, const char* last_separator = " or ") {
  std::string list;
  for (std::size_t i = 0; i < N; ++i) {
    if (i > 0) list += i + 1 == N ? last_separator : ", ";
    list += table[i].name;
  }
  return list;
}

}  // namespace cfear
