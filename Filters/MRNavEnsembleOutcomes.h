// The ensemble's members one by one, as they leave a process that judged a
// share of them (field arrays EnsembleMember...) and come back merged into
// the process that gives the verdict (JSON text, the simulator's
// EnsembleOutcomes): `mrnav plan --np N` judges the members on MPI ranks.
#ifndef MRNavEnsembleOutcomes_h
#define MRNavEnsembleOutcomes_h

#include "Ensemble.h"

#include <string>
#include <vector>

class vtkFieldData;

namespace mrnav {

constexpr const char* kEnsembleMemberArray = "EnsembleMember";
constexpr const char* kEnsembleMemberSucceededArray = "EnsembleMemberSucceeded";
constexpr const char* kEnsembleMemberDeviationArray = "EnsembleMemberMaxDeviation"; ///< mm
constexpr const char* kEnsembleMemberAbscissaArray = "EnsembleMemberAbscissa";      ///< mm
constexpr const char* kEnsembleMemberReasonArray = "EnsembleMemberReason";
constexpr const char* kEnsembleMemberMismatchArray = "EnsembleMemberMismatch";

/// One row per outcome in field arrays of that many tuples.
void AddEnsembleMembers(vtkFieldData* field, const std::vector<EnsembleMemberOutcome>& outcomes);

/// `plants` (every member, by member: ensemblePlants) with the judgements of
/// `json`, which must name each member exactly once (and, where a row gives
/// its "mismatch", on the plant `plants` has for it). Throws
/// std::invalid_argument naming what is wrong.
std::vector<EnsembleMemberOutcome> ParseEnsembleOutcomes(const std::string& json,
                                                         std::vector<EnsembleMemberOutcome> plants);

} // namespace mrnav

#endif
