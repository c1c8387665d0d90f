#include "LumenComponent.h"

#include <stdexcept>

namespace mrnav {

std::vector<unsigned char> ConnectedComponent(const VoxelGrid& grid,
                                              const std::vector<unsigned char>& mask,
                                              std::int64_t seed)
{
  const std::int64_t count = grid.VoxelCount();
  if (static_cast<std::int64_t>(mask.size()) != count) {
    throw std::invalid_argument("connected component: the mask does not match the grid");
  }
  std::vector<unsigned char> component(count, 0);
  if (seed < 0 || seed >= count || !mask[seed]) {
    return component;
  }
  std::vector<std::int64_t> stack{ seed };
  component[seed] = 1;
  while (!stack.empty()) {
    const std::int64_t v = stack.back();
    stack.pop_back();
    const auto ijk = grid.Ijk(v);
    for (int axis = 0; axis < 3; ++axis) {
      for (int step : { -1, 1 }) {
        int n[3] = { ijk[0], ijk[1], ijk[2] };
        n[axis] += step;
        if (!grid.Contains(n[0], n[1], n[2])) {
          continue;
        }
        const std::int64_t w = grid.Index(n[0], n[1], n[2]);
        if (mask[w] && !component[w]) {
          component[w] = 1;
          stack.push_back(w);
        }
      }
    }
  }
  return component;
}

} // namespace mrnav
