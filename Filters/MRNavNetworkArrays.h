// What the vessel network filters (MRNav Vessel Network, MRNav Vessel
// Routes) share: named arrays for their outputs, and lengths in the words
// their errors use.
#ifndef MRNavNetworkArrays_h
#define MRNavNetworkArrays_h

#include "vtkDoubleArray.h"
#include "vtkIntArray.h"
#include "vtkSmartPointer.h"

#include <cstdio>
#include <string>

namespace mrnav {

inline vtkSmartPointer<vtkDoubleArray> NamedDoubleArray(const char* name)
{
  auto array = vtkSmartPointer<vtkDoubleArray>::New();
  array->SetName(name);
  return array;
}

inline vtkSmartPointer<vtkIntArray> NamedIntArray(const char* name)
{
  auto array = vtkSmartPointer<vtkIntArray>::New();
  array->SetName(name);
  return array;
}

/// A length in metres as "12.3 mm".
inline std::string MillimetresText(double metres)
{
  char text[32];
  std::snprintf(text, sizeof text, "%.1f mm", metres * 1e3);
  return text;
}

} // namespace mrnav

#endif
