#include "pqMRNavPlanLocator.h"

#include "pqOutputPort.h"
#include "pqPipelineFilter.h"
#include "vtkSMProxy.h"

#include <QList>
#include <QSet>

#include <cstring>

namespace {
constexpr const char* kSimulator = "MRNavTrajectorySimulator";
constexpr const char* kWaveform = "MRNavGradientWaveform";

bool isProxy(pqPipelineSource* source, const char* xmlName)
{
  const char* name = source->getProxy()->GetXMLName();
  return name && std::strcmp(name, xmlName) == 0;
}

QList<pqPipelineSource*> inputsOf(pqPipelineSource* source)
{
  QList<pqPipelineSource*> inputs;
  if (auto* filter = qobject_cast<pqPipelineFilter*>(source)) {
    for (pqOutputPort* port : filter->getAllInputs()) {
      inputs.append(port->getSource());
    }
  }
  return inputs;
}

// Breadth first, so the nearest match wins: a branch's own simulator rather
// than one further up that feeds several branches.
template<typename Neighbours>
pqPipelineSource* nearest(pqPipelineSource* start,
                          const char* xmlName,
                          Neighbours neighbours,
                          pqPipelineSource* preferred = nullptr)
{
  pqPipelineSource* found = nullptr;
  QList<pqPipelineSource*> queue{ start };
  QSet<pqPipelineSource*> seen{ start };
  while (!queue.isEmpty()) {
    pqPipelineSource* source = queue.takeFirst();
    if (isProxy(source, xmlName)) {
      if (source == preferred || !preferred) {
        return source;
      }
      found = found ? found : source;
    }
    for (pqPipelineSource* next : neighbours(source)) {
      if (!seen.contains(next)) {
        seen.insert(next);
        queue.append(next);
      }
    }
  }
  return found;
}

pqPipelineSource* nearestUpstream(pqPipelineSource* start, const char* xmlName)
{
  return nearest(start, xmlName, inputsOf);
}

pqPipelineSource* nearestDownstream(pqPipelineSource* start,
                                    const char* xmlName,
                                    pqPipelineSource* preferred = nullptr)
{
  return nearest(
    start, xmlName, [](pqPipelineSource* s) { return s->getAllConsumers(); }, preferred);
}
} // namespace

pqMRNavPlan pqMRNavFindPlan(pqPipelineSource* source, pqPipelineSource* preferredWaveform)
{
  pqMRNavPlan plan;
  if (!source) {
    return plan;
  }
  plan.Simulator = nearestUpstream(source, kSimulator);
  if (!plan.Simulator) {
    plan.Simulator = nearestDownstream(source, kSimulator);
  }
  plan.Waveform = nearestUpstream(source, kWaveform);
  if (!plan.Waveform) {
    plan.Waveform = nearestDownstream(
      plan.Simulator ? plan.Simulator.data() : source, kWaveform, preferredWaveform);
  }
  return plan;
}
