// Otsu's threshold on a weighted histogram: the level that maximises the
// between-class variance of the two classes it separates.
#pragma once

#include "VoxelGrid.h"

namespace mrnav {

/// `weights` may be empty (all ones) or hold one non-negative weight per
/// value; weighting by vesselness makes the histogram describe the vessels
/// and their immediate surroundings rather than the whole field of view.
/// Throws std::invalid_argument when the values are empty or constant.
double OtsuThreshold(VoxelValues values, VoxelValues weights, int bins = 256);

} // namespace mrnav
