#include "MRNavEnsembleOutcomes.h"

#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkStringArray.h"

#include "vtk_nlohmannjson.h"
#include VTK_NLOHMANN_JSON(json.hpp)

#include <cmath>
#include <stdexcept>

namespace mrnav {

void AddEnsembleMembers(vtkFieldData* field, const std::vector<EnsembleMemberOutcome>& outcomes)
{
  vtkNew<vtkIntArray> member, succeeded;
  vtkNew<vtkDoubleArray> deviation, abscissa;
  vtkNew<vtkStringArray> reason, mismatch;
  member->SetName(kEnsembleMemberArray);
  succeeded->SetName(kEnsembleMemberSucceededArray);
  deviation->SetName(kEnsembleMemberDeviationArray);
  abscissa->SetName(kEnsembleMemberAbscissaArray);
  reason->SetName(kEnsembleMemberReasonArray);
  mismatch->SetName(kEnsembleMemberMismatchArray);
  for (const EnsembleMemberOutcome& outcome : outcomes) {
    member->InsertNextValue(outcome.member);
    succeeded->InsertNextValue(outcome.succeeded ? 1 : 0);
    deviation->InsertNextValue(outcome.maxDeviation_m * 1e3);
    abscissa->InsertNextValue(outcome.maxDeviationAbscissa_m * 1e3);
    reason->InsertNextValue(outcome.reason);
    mismatch->InsertNextValue(outcome.mismatch.text());
  }
  for (vtkAbstractArray* array : std::initializer_list<vtkAbstractArray*>{
         member, succeeded, deviation, abscissa, reason, mismatch }) {
    field->AddArray(array);
  }
}

namespace {

double finiteNumber(const nlohmann::json& row, const char* key, int member)
{
  const auto found = row.find(key);
  if (found == row.end() || !found->is_number() || !std::isfinite(found->get<double>())) {
    throw std::invalid_argument("ensemble outcomes: member " + std::to_string(member) +
                                " has no finite \"" + key + "\"");
  }
  return found->get<double>();
}

} // namespace

std::vector<EnsembleMemberOutcome> ParseEnsembleOutcomes(const std::string& json,
                                                         std::vector<EnsembleMemberOutcome> plants)
{
  const nlohmann::json rows = nlohmann::json::parse(json, nullptr, false);
  if (rows.is_discarded() || !rows.is_array()) {
    throw std::invalid_argument("ensemble outcomes: not a JSON array of members");
  }
  const int members = static_cast<int>(plants.size());
  if (static_cast<int>(rows.size()) != members) {
    throw std::invalid_argument("ensemble outcomes: " + std::to_string(rows.size()) + " of " +
                                std::to_string(members) + " members judged");
  }
  std::vector<bool> seen(plants.size(), false);
  for (const nlohmann::json& row : rows) {
    const auto index = row.is_object() ? row.find("member") : row.end();
    if (index == row.end() || !index->is_number_integer()) {
      throw std::invalid_argument("ensemble outcomes: a row without an integer \"member\"");
    }
    const int k = index->get<int>();
    if (k < 0 || k >= members || seen[static_cast<std::size_t>(k)]) {
      throw std::invalid_argument(
        "ensemble outcomes: member " + std::to_string(k) +
        (k < 0 || k >= members ? " is not in the ensemble" : " is judged twice"));
    }
    seen[static_cast<std::size_t>(k)] = true;
    const auto succeeded = row.find("succeeded");
    if (succeeded == row.end() || !succeeded->is_boolean()) {
      throw std::invalid_argument("ensemble outcomes: member " + std::to_string(k) +
                                  " has no boolean \"succeeded\"");
    }
    EnsembleMemberOutcome& outcome = plants[static_cast<std::size_t>(k)];
    // Judgements of another ensemble (seed, spreads, mismatch) are refused.
    const auto plant = row.find("mismatch");
    if (plant != row.end() &&
        (!plant->is_string() || plant->get<std::string>() != outcome.mismatch.text())) {
      throw std::invalid_argument("ensemble outcomes: member " + std::to_string(k) +
                                  " was judged on another plant (" + plant->dump() +
                                  ") than this ensemble's (" + outcome.mismatch.text() + ")");
    }
    outcome.succeeded = succeeded->get<bool>();
    outcome.maxDeviation_m = finiteNumber(row, "max_deviation_mm", k) * 1e-3;
    outcome.maxDeviationAbscissa_m = finiteNumber(row, "at_mm", k) * 1e-3;
    const auto reason = row.find("reason");
    outcome.reason = reason != row.end() && reason->is_string() ? reason->get<std::string>() : "";
  }
  return plants;
}

} // namespace mrnav
