// The verdict under model error (mrnav::judgeEnsemble) as it travels in
// field data, from the trajectory simulator through the waveform filter to
// report.json's "robust" and "verdict" (CLI.md). Absent when the plan was
// judged on its nominal run alone (an ensemble of 0 members).
#ifndef MRNavRobustFields_h
#define MRNavRobustFields_h

#include "Ensemble.h"
#include "MRNavFieldData.h"

#include "vtkFieldData.h"

#include <string>

namespace mrnav {

constexpr const char* kRobustMembersArray = "RobustMembers";
constexpr const char* kRobustSucceededArray = "RobustSucceeded";
constexpr const char* kRobustProbabilityArray = "RobustSuccessProbability";
constexpr const char* kRobustLowArray = "RobustCI95Low"; ///< Wilson, 95 %
constexpr const char* kRobustHighArray = "RobustCI95High";
constexpr const char* kRobustWorstMemberArray = "RobustWorstMember";
constexpr const char* kRobustWorstDeviationArray = "RobustWorstMaxDeviation"; ///< mm
constexpr const char* kRobustWorstAbscissaArray = "RobustWorstAbscissa";      ///< mm
constexpr const char* kRobustWorstReasonArray = "RobustWorstReason";
constexpr const char* kRobustWorstMismatchArray = "RobustWorstMismatch";
constexpr const char* kRobustUncertaintyArray = "RobustUncertainty";
constexpr const char* kRobustVerdictArray = "RobustVerdict"; ///< safe | marginal | unsafe

inline void AddRobustVerdict(vtkFieldData* field,
                             const EnsembleVerdict& verdict,
                             const UncertaintySet& uncertainty)
{
  AddFieldValue(field, kRobustMembersArray, verdict.members);
  AddFieldValue(field, kRobustSucceededArray, verdict.succeeded);
  AddFieldValue(field, kRobustProbabilityArray, verdict.successProbability);
  AddFieldValue(field, kRobustLowArray, verdict.ci95Low);
  AddFieldValue(field, kRobustHighArray, verdict.ci95High);
  AddFieldValue(field, kRobustWorstMemberArray, verdict.worst);
  if (verdict.worst >= 0) {
    const EnsembleMemberOutcome& worst = verdict.outcomes[static_cast<std::size_t>(verdict.worst)];
    AddFieldValue(field, kRobustWorstDeviationArray, worst.maxDeviation_m * 1e3);
    AddFieldValue(field, kRobustWorstAbscissaArray, worst.maxDeviationAbscissa_m * 1e3);
    AddFieldString(field, kRobustWorstReasonArray, worst.reason);
    AddFieldString(field, kRobustWorstMismatchArray, worst.mismatch.text());
  }
  AddFieldString(field, kRobustUncertaintyArray, uncertainty.text());
  AddFieldString(
    field, kRobustVerdictArray, namedEntry(kRobustVerdictNames, verdict.verdict, "verdict").name);
}

} // namespace mrnav

#endif
