#pragma once

// Patient LPS to the scanner's gradient axes (PHYSICS.md, "Scanner frame and
// duty cycle"). The scanner frame is Pulseq's and Siemens': z along the bore
// away from the table's front, y vertical pointing down, x = y × z. Head first
// supine maps L, P, S onto x, y, z; every other position is a rotation of the
// patient about the vertical (feet first) and the bore axis (prone,
// decubitus), so every mapping is a signed permutation: per-axis limits hold
// in either frame, while the nerve-stimulation weights (y 1.0, x 0.8, z 0.7)
// and the exported waveforms must be taken in the scanner's.

#include "ModelParameters.h"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <string>

namespace mrnav {

/// Rows are the scanner's x, y, z axes in patient LPS: g_scanner = M · g_lps.
/// Orthogonal with determinant +1.
Eigen::Matrix3d scannerFromPatient(PatientPosition position);

/// Gravity's direction in patient LPS: scanner +y (down) whatever the position
/// (+P for head- or feet-first supine, −P prone, ±L on a side).
Eigen::Vector3d gravityDirectionInPatient(PatientPosition position);

/// "HFS" | "HFP" | "FFS" | "FFP" | "HFDL" | "HFDR" | "FFDL" | "FFDR"
/// (upper case, as DICOM writes them). Throws std::invalid_argument naming
/// the choices for anything else.
inline constexpr NamedValue<PatientPosition> kPatientPositionNames[] = {
  { PatientPosition::HFS, "HFS", "HFS" },    { PatientPosition::HFP, "HFP", "HFP" },
  { PatientPosition::FFS, "FFS", "FFS" },    { PatientPosition::FFP, "FFP", "FFP" },
  { PatientPosition::HFDL, "HFDL", "HFDL" }, { PatientPosition::HFDR, "HFDR", "HFDR" },
  { PatientPosition::FFDL, "FFDL", "FFDL" }, { PatientPosition::FFDR, "FFDR", "FFDR" },
};
PatientPosition parsePatientPosition(const std::string& name);
std::string patientPositionName(PatientPosition position);

} // namespace mrnav
