#include "PatientFrame.h"

#include <array>
#include <stdexcept>

namespace mrnav {

namespace {

struct PositionEntry
{
  PatientPosition position;
  // Scanner y (down) and z (bore) in LPS; x = y × z keeps the frame right-handed.
  Eigen::Vector3d down;
  Eigen::Vector3d bore;
};

const std::array<PositionEntry, 8>& positions()
{
  static const Eigen::Vector3d L = Eigen::Vector3d::UnitX();
  static const Eigen::Vector3d P = Eigen::Vector3d::UnitY();
  static const Eigen::Vector3d S = Eigen::Vector3d::UnitZ();
  static const std::array<PositionEntry, 8> table{ {
    { PatientPosition::HFS, P, S },
    { PatientPosition::HFP, -P, S },
    { PatientPosition::FFS, P, -S },
    { PatientPosition::FFP, -P, -S },
    { PatientPosition::HFDL, L, S },  // left side down
    { PatientPosition::HFDR, -L, S }, // right side down
    { PatientPosition::FFDL, L, -S },
    { PatientPosition::FFDR, -L, -S },
  } };
  return table;
}

const PositionEntry& entry(PatientPosition position)
{
  for (const PositionEntry& e : positions()) {
    if (e.position == position)
      return e;
  }
  throw std::invalid_argument("invalid PatientPosition value");
}

} // namespace

Eigen::Matrix3d scannerFromPatient(PatientPosition position)
{
  const PositionEntry& e = entry(position);
  Eigen::Matrix3d rows;
  rows.row(0) = e.down.cross(e.bore).transpose();
  rows.row(1) = e.down.transpose();
  rows.row(2) = e.bore.transpose();
  return rows;
}

Eigen::Vector3d gravityDirectionInPatient(PatientPosition position)
{
  return entry(position).down;
}

PatientPosition parsePatientPosition(const std::string& name)
{
  return parseNamed(kPatientPositionNames, name, "patient position");
}

std::string patientPositionName(PatientPosition position)
{
  return namedEntry(kPatientPositionNames, position, "patient position").name;
}

} // namespace mrnav
