#include "CenterlineTracts.h"

#include <cmath>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>

namespace mrnav {
namespace {

/// Past this a double no longer holds every whole number.
constexpr double kLargestExactWhole = 9007199254740992.0; // 2^53

/// `value`, the `array`'s value for `cell`, as a whole number; throws naming
/// both when it is not one.
long long WholeId(double value, const char* array, std::size_t cell)
{
  if (!std::isfinite(value) || value != std::floor(value) ||
      std::fabs(value) > kLargestExactWhole) {
    std::ostringstream message;
    message << "the '" << array << "' cell array gives polyline " << cell << " the id " << value
            << ": ids must be whole numbers";
    throw std::invalid_argument(message.str());
  }
  return static_cast<long long>(value);
}

void CheckLength(const std::vector<double>& ids, const char* array, std::size_t cells)
{
  if (ids.size() != cells) {
    throw std::invalid_argument("the '" + std::string(array) + "' cell array has " +
                                std::to_string(ids.size()) + " values for " +
                                std::to_string(cells) + " polylines: one per polyline is needed");
  }
}

} // namespace

std::vector<std::vector<std::size_t>> centerlinesFromTracts(
  const std::vector<Eigen::Vector3d>& points,
  const std::vector<std::vector<std::size_t>>& cells,
  const std::vector<double>& centerlineIds,
  const std::vector<double>& tractIds,
  double samePoint)
{
  CheckLength(centerlineIds, kCenterlineIdsArrayName, cells.size());
  CheckLength(tractIds, kTractIdsArrayName, cells.size());
  if (!(samePoint >= 0.0) || !std::isfinite(samePoint)) {
    throw std::invalid_argument("the tracts' joint tolerance must be finite and not negative");
  }
  // centerline id -> tract id -> cell.
  std::map<long long, std::map<long long, std::size_t>> tractsOf;
  for (std::size_t cell = 0; cell < cells.size(); ++cell) {
    const long long centerline = WholeId(centerlineIds[cell], kCenterlineIdsArrayName, cell);
    const long long tract = WholeId(tractIds[cell], kTractIdsArrayName, cell);
    const auto placed = tractsOf[centerline].emplace(tract, cell);
    if (!placed.second) {
      throw std::invalid_argument("centerline " + std::to_string(centerline) +
                                  " has two tracts numbered " + std::to_string(tract) +
                                  " (polylines " + std::to_string(placed.first->second) + " and " +
                                  std::to_string(cell) + "): the '" + kTractIdsArrayName +
                                  "' cell array must number each centerline's tracts once");
    }
    for (const std::size_t id : cells[cell]) {
      if (id >= points.size()) {
        throw std::invalid_argument("a polyline refers to point " + std::to_string(id) + " of " +
                                    std::to_string(points.size()));
      }
    }
  }

  std::vector<std::vector<std::size_t>> centerlines;
  for (const auto& centerline : tractsOf) {
    std::vector<std::size_t> path;
    for (const auto& tract : centerline.second) {
      const std::vector<std::size_t>& ids = cells[tract.second];
      for (std::size_t k = 0; k < ids.size(); ++k) {
        const bool joint =
          k == 0 && !path.empty() && (points[ids[k]] - points[path.back()]).norm() <= samePoint;
        if (!joint) {
          path.push_back(ids[k]);
        }
      }
    }
    if (!path.empty()) {
      centerlines.push_back(std::move(path));
    }
  }
  return centerlines;
}

} // namespace mrnav
