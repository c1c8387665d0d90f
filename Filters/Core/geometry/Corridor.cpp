#include "Corridor.h"

#include "ParameterChecks.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace mrnav {

CorridorProfile ComputeCorridor(const std::vector<double>& abscissa_m,
                                const std::vector<double>& lumenRadius_m,
                                const CorridorParameters& parameters)
{
  requirePositive(parameters.sphereRadius_m, "sphere radius");
  requireNonNegative(parameters.safetyMargin_m, "safety margin");
  if (abscissa_m.size() != lumenRadius_m.size() || abscissa_m.empty()) {
    throw std::invalid_argument("corridor: one lumen radius per abscissa is needed");
  }
  CorridorProfile profile;
  const std::size_t n = abscissa_m.size();
  profile.clearance_m.resize(n);
  profile.corridorRadius_m.resize(n);
  profile.navigable.resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    requireNonNegative(lumenRadius_m[k], "lumen radius");
    if (!std::isfinite(abscissa_m[k]) || (k > 0 && !(abscissa_m[k] > abscissa_m[k - 1]))) {
      throw std::invalid_argument("corridor: abscissas must be finite and increasing");
    }
    profile.clearance_m[k] = lumenRadius_m[k] - parameters.sphereRadius_m;
    const double room = profile.clearance_m[k] - parameters.safetyMargin_m;
    profile.corridorRadius_m[k] = std::max(0.0, room);
    profile.navigable[k] = room > 0.0;
    if (!profile.navigable[k]) {
      const bool continues = k > 0 && !profile.navigable[k - 1] && !profile.closedSegments.empty();
      if (continues) {
        ClosedSegment& segment = profile.closedSegments.back();
        segment.to_m = abscissa_m[k];
        segment.worstShortfall_m = std::min(segment.worstShortfall_m, room);
      } else {
        profile.closedSegments.push_back({ abscissa_m[k], abscissa_m[k], room });
      }
    }
  }
  return profile;
}

} // namespace mrnav
