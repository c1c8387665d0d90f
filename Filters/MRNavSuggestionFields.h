// What would make a plan navigable (mrnav::suggestChanges) as it travels in
// field data: one tuple per suggestion in five arrays of the same length,
// which report.json's "suggestions" and the Plan panel read back by name.
// Arrays with no tuples say that the search ran and found the plan safe.
#ifndef MRNavSuggestionFields_h
#define MRNavSuggestionFields_h

#include "Navigability.h"

#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkStringArray.h"

#include <vector>

namespace mrnav {

constexpr const char* kSuggestionParameterArray = "SuggestionParameter"; ///< "gmax", ...
constexpr const char* kSuggestionValueArray = "SuggestionValue";         ///< in the unit; NaN: none
constexpr const char* kSuggestionUnitArray = "SuggestionUnit";           ///< "mT/m", "mm", "s", ...
constexpr const char* kSuggestionFeasibleArray = "SuggestionFeasible";   ///< 1: safe then
constexpr const char* kSuggestionNoteArray = "SuggestionNote";

/// Adds (or replaces) the Suggestion* arrays.
inline void AddSuggestions(vtkFieldData* field, const std::vector<Suggestion>& suggestions)
{
  vtkNew<vtkStringArray> parameter, unit, note;
  vtkNew<vtkDoubleArray> value;
  vtkNew<vtkIntArray> feasible;
  parameter->SetName(kSuggestionParameterArray);
  value->SetName(kSuggestionValueArray);
  unit->SetName(kSuggestionUnitArray);
  feasible->SetName(kSuggestionFeasibleArray);
  note->SetName(kSuggestionNoteArray);
  for (const Suggestion& s : suggestions) {
    parameter->InsertNextValue(mrnav::suggestedParameterName(s.parameter));
    value->InsertNextValue(s.value);
    unit->InsertNextValue(s.unit);
    feasible->InsertNextValue(s.safeThen ? 1 : 0);
    note->InsertNextValue(s.note);
  }
  field->AddArray(parameter);
  field->AddArray(value);
  field->AddArray(unit);
  field->AddArray(feasible);
  field->AddArray(note);
}

} // namespace mrnav

#endif
