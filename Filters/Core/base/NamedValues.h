#pragma once

// One table per enumeration: each value with its name and its label.
//   name  – what the command line, the reports and the core's parse/name
//           functions use ("schiller-naumann");
//   label – what a ParaView panel shows (the server-manager XML's Entry
//           text, "Schiller-Naumann").
// The filters export their enumerations' tables as text (GetEnumerationTable:
// a line "Property<TAB>value<TAB>name<TAB>label" per entry, appendEnumeration
// below), the pvpython package reads names and labels from there, and the
// defaults test (tests/pvpython/test_defaults_one_owner.py) checks the XML's
// Entry values and texts against them.

#include <cstddef>
#include <stdexcept>
#include <string>

namespace mrnav {

template<class Enum>
struct NamedValue
{
  Enum value;
  const char* name;
  const char* label;
};

/// The value named `name`; throws std::invalid_argument "unknown <what>
/// '<name>' (expected a, b, c)" for any other.
template<class Enum, std::size_t N>
Enum parseNamed(const NamedValue<Enum> (&table)[N], const std::string& name, const char* what)
{
  std::string choices;
  for (const NamedValue<Enum>& entry : table) {
    if (name == entry.name)
      return entry.value;
    choices += (choices.empty() ? "" : ", ") + std::string(entry.name);
  }
  throw std::invalid_argument(std::string("unknown ") + what + " '" + name + "' (expected " +
                              choices + ")");
}

/// The table's entry of `value`; throws std::invalid_argument for a value
/// outside the enumeration.
template<class Enum, std::size_t N>
const NamedValue<Enum>& namedEntry(const NamedValue<Enum> (&table)[N], Enum value, const char* what)
{
  for (const NamedValue<Enum>& entry : table) {
    if (entry.value == value)
      return entry;
  }
  throw std::invalid_argument(std::string("invalid ") + what + " value " +
                              std::to_string(static_cast<long>(value)));
}

/// Appends one property's entries to an exported table (see above).
template<class Enum, std::size_t N>
void appendEnumeration(std::string& table,
                       const char* property,
                       const NamedValue<Enum> (&entries)[N])
{
  for (const NamedValue<Enum>& entry : entries) {
    table += std::string(property) + "\t" + std::to_string(static_cast<int>(entry.value)) + "\t" +
             entry.name + "\t" + entry.label + "\n";
  }
}

} // namespace mrnav
