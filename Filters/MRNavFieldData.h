// Field data as the MRNav filters record their findings: one tuple per
// named value, so that scripts, the report writer and the GUI panel read a
// value by name without knowing which filter made it.
#ifndef MRNavFieldData_h
#define MRNavFieldData_h

#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkNew.h"
#include "vtkStringArray.h"

#include <string>

namespace mrnav {

inline void AddFieldValue(vtkFieldData* field, const std::string& name, double value)
{
  vtkNew<vtkDoubleArray> array;
  array->SetName(name.c_str());
  array->InsertNextValue(value);
  field->AddArray(array);
}

inline void AddFieldVector(vtkFieldData* field, const std::string& name, const double value[3])
{
  vtkNew<vtkDoubleArray> array;
  array->SetName(name.c_str());
  array->SetNumberOfComponents(3);
  array->InsertNextTuple(value);
  field->AddArray(array);
}

inline void AddFieldString(vtkFieldData* field, const std::string& name, const std::string& value)
{
  vtkNew<vtkStringArray> array;
  array->SetName(name.c_str());
  array->InsertNextValue(value);
  field->AddArray(array);
}

/// What a run was made with is recorded as "Parameter.<key>", the key with
/// its unit, as report.json's "inputs" names it.
inline std::string ParameterName(const std::string& key)
{
  return "Parameter." + key;
}

} // namespace mrnav

#endif
