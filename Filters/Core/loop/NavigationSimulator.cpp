#include "NavigationSimulator.h"

#include "SimulatedLoop.h"

#include <utility>

namespace mrnav {

NavigationSimulator::NavigationSimulator(const PathInterpolant& path,
                                         const ModelParameters& parameters,
                                         NavigationOptions options)
  : model_(path, parameters, std::move(options))
{
}

NavigationSimulator::NavigationSimulator(NavigationModel model) : model_(std::move(model)) {}

NavigationResult NavigationSimulator::run() const
{
  return run(model_.options().tracking.seed);
}

NavigationResult NavigationSimulator::run(std::uint64_t seed) const
{
  SimulatedLoop loop(model_, seed);
  return loop.run();
}

NavigationResult NavigationSimulator::run(std::uint64_t seed, const PlantMismatch& mismatch) const
{
  SimulatedLoop loop(model_, seed, mismatch);
  return loop.run();
}

NavigationResult simulateNavigation(const PathInterpolant& path,
                                    const ModelParameters& parameters,
                                    const NavigationOptions& options)
{
  return NavigationSimulator(path, parameters, options).run();
}

} // namespace mrnav
