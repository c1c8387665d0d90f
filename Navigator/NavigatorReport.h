#pragma once

// The navigator's JSON report (CLI.md, `navigate --json`): written by
// `mrnav-navigator --demo` and by the simulator filter on the wall clock
// (`navigate --plan`), so both say the same things under the same keys.

#include "RealtimeNavigator.h"
#include "ScannerSimulator.h"

#include <string>

namespace mrnav {

/// The report as JSON text; `scanner` (the built-in scanner simulator's own
/// account) may be null, `offlineMaxDeviation_m` negative when not known.
std::string navigatorReportJson(const RealtimeReport& report,
                                const ScannerReport* scanner,
                                double offlineMaxDeviation_m,
                                const std::string& fault,
                                const std::string& trackingFilter);

/// `navigate`'s exit status for a run that connected (CLI.md): 0 at the
/// target, 2 for a refused start, 1 after any other stop.
int navigatorExitStatus(const RealtimeReport& report);

/// Writes text to path through a temporary file renamed into place, so a
/// failure leaves no half-written file. Returns an error message, empty on
/// success.
std::string writeFileAtomically(const std::string& path, const std::string& text);

} // namespace mrnav
