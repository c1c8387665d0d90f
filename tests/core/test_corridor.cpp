// The corridor is the lumen less the sphere and the margin; where that is
// empty the path is reported closed, range by range.
#include "Corridor.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace {

using mrnav::ComputeCorridor;
using mrnav::CorridorParameters;

TEST(Corridor, RadiusIsLumenLessSphereLessMargin)
{
  const CorridorParameters p{ 0.3e-3, 0.1e-3 };
  const auto profile = ComputeCorridor({ 0.0, 1e-3, 2e-3 }, { 3e-3, 2e-3, 1e-3 }, p);
  EXPECT_NEAR(profile.clearance_m[0], 2.7e-3, 1e-15);
  EXPECT_NEAR(profile.corridorRadius_m[0], 2.6e-3, 1e-15);
  EXPECT_NEAR(profile.corridorRadius_m[2], 0.6e-3, 1e-15);
  EXPECT_TRUE(profile.navigable[2]);
  EXPECT_TRUE(profile.closedSegments.empty());
}

TEST(Corridor, ClosedRangesAreMergedAndCarryTheWorstShortfall)
{
  const CorridorParameters p{ 0.5e-3, 0.1e-3 };
  // Radii (mm): open, closed, closed, open, closed at the end.
  const std::vector<double> s{ 0.0, 1e-3, 2e-3, 3e-3, 4e-3 };
  const std::vector<double> r{ 2e-3, 0.55e-3, 0.4e-3, 2e-3, 0.6e-3 };
  const auto profile = ComputeCorridor(s, r, p);
  ASSERT_EQ(profile.closedSegments.size(), 2u);
  EXPECT_DOUBLE_EQ(profile.closedSegments[0].from_m, 1e-3);
  EXPECT_DOUBLE_EQ(profile.closedSegments[0].to_m, 2e-3);
  EXPECT_NEAR(profile.closedSegments[0].worstShortfall_m, -0.2e-3, 1e-15);
  EXPECT_DOUBLE_EQ(profile.closedSegments[1].from_m, 4e-3);
  EXPECT_EQ(profile.corridorRadius_m[2], 0.0);
  EXPECT_FALSE(profile.navigable[4]);
  // Exactly sphere plus margin is closed: the sphere would touch the margin.
  EXPECT_FALSE(ComputeCorridor({ 0.0 }, { 0.6e-3 }, p).navigable[0]);
}

TEST(Corridor, RejectsBadInput)
{
  const CorridorParameters p;
  EXPECT_THROW(ComputeCorridor({ 0.0, 0.0 }, { 1e-3, 1e-3 }, p), std::invalid_argument);
  EXPECT_THROW(ComputeCorridor({ 0.0 }, { -1e-3 }, p), std::invalid_argument);
  EXPECT_THROW(ComputeCorridor({ 0.0, 1e-3 }, { 1e-3 }, p), std::invalid_argument);
  EXPECT_THROW(ComputeCorridor({ 0.0 }, { 1e-3 }, { -1e-3, 0.0 }), std::invalid_argument);
  EXPECT_THROW(ComputeCorridor({ 0.0 }, { 1e-3 }, { 0.3e-3, std::nan("") }), std::invalid_argument);
}

} // namespace
