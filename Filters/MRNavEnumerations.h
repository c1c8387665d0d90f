#pragma once

// A filter's enumerations as one text table, GetEnumerationTable(): a line
// "Property<TAB>value<TAB>name<TAB>label" per entry, from the core's tables
// (NamedValues.h) and the filter's own. The pvpython package sets the
// properties by these names and labels; the defaults test checks the XML's
// Entry values and texts against them.

#include "NamedValues.h"

#include <cstddef>
#include <string>

namespace mrnav {

inline void AppendEnumerationEntry(std::string& table,
                                   const char* property,
                                   int value,
                                   const char* name,
                                   const char* label)
{
  table += std::string(property) + "\t" + std::to_string(value) + "\t" + name + "\t" + label + "\n";
}

template<class Enum, std::size_t N>
void AppendEnumeration(std::string& table,
                       const char* property,
                       const NamedValue<Enum> (&entries)[N])
{
  for (const NamedValue<Enum>& entry : entries) {
    AppendEnumerationEntry(table, property, static_cast<int>(entry.value), entry.name, entry.label);
  }
}

} // namespace mrnav
