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

#include <initializer_list>
#include <limits>
#include <vector>

namespace mrnav {

constexpr const char* kSuggestionParameterArray = "SuggestionParameter"; ///< "gmax", ...
constexpr const char* kSuggestionValueArray = "SuggestionValue";         ///< in the unit; NaN: none
constexpr const char* kSuggestionUnitArray = "SuggestionUnit";           ///< "mT/m", "mm", "s", ...
constexpr const char* kSuggestionFeasibleArray = "SuggestionFeasible";   ///< 1: safe then
constexpr const char* kSuggestionNoteArray = "SuggestionNote";
// The proof of each value (NaN, or 0 members, where there is none).
constexpr const char* kSuggestionMembersArray = "SuggestionMembers";
constexpr const char* kSuggestionSucceededArray = "SuggestionSucceeded";
constexpr const char* kSuggestionProbabilityArray = "SuggestionSuccessProbability";
constexpr const char* kSuggestionLowArray = "SuggestionCI95Low"; ///< Wilson, 95 %
constexpr const char* kSuggestionHighArray = "SuggestionCI95High";
constexpr const char* kSuggestionGradientMarginArray = "SuggestionGradientMargin"; ///< 1
constexpr const char* kSuggestionPnsMarginArray = "SuggestionPnsMargin";           ///< 1
constexpr const char* kSuggestionCorridorMarginArray = "SuggestionCorridorMargin"; ///< mm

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
  vtkNew<vtkIntArray> members, succeeded;
  vtkNew<vtkDoubleArray> probability, low, high, gradientMargin, pnsMargin, corridorMargin;
  members->SetName(kSuggestionMembersArray);
  succeeded->SetName(kSuggestionSucceededArray);
  probability->SetName(kSuggestionProbabilityArray);
  low->SetName(kSuggestionLowArray);
  high->SetName(kSuggestionHighArray);
  gradientMargin->SetName(kSuggestionGradientMarginArray);
  pnsMargin->SetName(kSuggestionPnsMarginArray);
  corridorMargin->SetName(kSuggestionCorridorMarginArray);
  const double none = std::numeric_limits<double>::quiet_NaN();
  for (const Suggestion& s : suggestions) {
    parameter->InsertNextValue(mrnav::suggestedParameterName(s.parameter));
    value->InsertNextValue(s.value);
    unit->InsertNextValue(s.unit);
    feasible->InsertNextValue(s.safeThen ? 1 : 0);
    note->InsertNextValue(s.note);
    const bool proved = s.proof.has_value();
    members->InsertNextValue(proved ? s.proof->robust.members : 0);
    succeeded->InsertNextValue(proved ? s.proof->robust.succeeded : 0);
    probability->InsertNextValue(proved ? s.proof->robust.successProbability : none);
    low->InsertNextValue(proved ? s.proof->robust.ci95Low : none);
    high->InsertNextValue(proved ? s.proof->robust.ci95High : none);
    gradientMargin->InsertNextValue(proved ? s.proof->gradientMargin : none);
    pnsMargin->InsertNextValue(proved ? s.proof->pnsMargin : none);
    corridorMargin->InsertNextValue(proved ? s.proof->corridorMargin_m * 1e3 : none);
  }
  for (vtkAbstractArray* array : std::initializer_list<vtkAbstractArray*>{ parameter,
                                                                           value,
                                                                           unit,
                                                                           feasible,
                                                                           note,
                                                                           members,
                                                                           succeeded,
                                                                           probability,
                                                                           low,
                                                                           high,
                                                                           gradientMargin,
                                                                           pnsMargin,
                                                                           corridorMargin }) {
    field->AddArray(array);
  }
}

} // namespace mrnav

#endif
