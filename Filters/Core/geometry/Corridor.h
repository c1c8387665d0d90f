// The virtual fixture: the region the sphere's centre may occupy without the
// sphere touching the vessel wall, less a safety margin.
#pragma once

#include "ModelParameters.h"

#include <vector>

namespace mrnav {

struct CorridorParameters
{
  double sphereRadius_m = SphereParameters().radius_m;
  /// Extra distance kept from the wall, m.
  double safetyMargin_m = 0.1e-3;
};

/// An abscissa range where the corridor is closed (the sphere plus margin
/// does not fit), with the worst shortfall there.
struct ClosedSegment
{
  double from_m = 0.0;
  double to_m = 0.0;
  /// Most negative clearance minus margin in the range, m (< 0).
  double worstShortfall_m = 0.0;
};

struct CorridorProfile
{
  /// R − r_s: the room between sphere and wall when the sphere is centred, m.
  std::vector<double> clearance_m;
  /// max(0, R − r_s − margin): how far the centre may stray from the centerline, m.
  std::vector<double> corridorRadius_m;
  std::vector<bool> navigable;
  std::vector<ClosedSegment> closedSegments;
};

/// From the lumen radius along a path (abscissas increasing). Throws
/// std::invalid_argument for mismatched sizes, non-increasing abscissas,
/// negative or non-finite values.
CorridorProfile ComputeCorridor(const std::vector<double>& abscissa_m,
                                const std::vector<double>& lumenRadius_m,
                                const CorridorParameters& parameters);

} // namespace mrnav
