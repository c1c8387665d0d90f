#ifndef pqMRNavPlanLocator_h
#define pqMRNavPlanLocator_h

#include "pqPipelineSource.h"

#include <QPointer>

/**
 * The two filters whose outputs make up a plan: the simulated run and the
 * waveform the scanner would play for it. Either may be missing.
 */
struct pqMRNavPlan
{
  QPointer<pqPipelineSource> Simulator;
  QPointer<pqPipelineSource> Waveform;

  bool isEmpty() const { return !this->Simulator && !this->Waveform; }
  bool operator==(const pqMRNavPlan& other) const
  {
    return this->Simulator == other.Simulator && this->Waveform == other.Waveform;
  }
  bool operator!=(const pqMRNavPlan& other) const { return !(*this == other); }
};

/**
 * The plan `source` belongs to: the nearest MRNavTrajectorySimulator and
 * MRNavGradientWaveform upstream of it (itself included), else downstream.
 * Of several waveforms fed by one simulator, `preferredWaveform` wins if it is
 * one of them, so that making the simulator active keeps the waveform shown.
 */
pqMRNavPlan pqMRNavFindPlan(pqPipelineSource* source,
                            pqPipelineSource* preferredWaveform = nullptr);

#endif
