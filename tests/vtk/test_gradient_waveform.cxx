// vtkMRNavGradientWaveform on simulated runs: a paper-preset run is
// feasible, a scanner too weak to hold the sphere against gravity is not,
// and the cues say where.
#include "vtkMRNavGradientWaveform.h"
#include "vtkMRNavTrajectorySimulator.h"
#include "vtkMRNavVesselPhantom.h"

#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkStringArray.h"
#include "vtkTable.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

namespace {

struct PlannedRun
{
  vtkNew<vtkMRNavVesselPhantom> phantom;
  vtkNew<vtkMRNavTrajectorySimulator> simulator;
  vtkNew<vtkMRNavGradientWaveform> waveform;
  PlannedRun(int preset, double gmax)
  {
    phantom->SetShape(vtkMRNavVesselPhantom::STRAIGHT);
    simulator->SetInputConnection(phantom->GetOutputPort(1));
    simulator->SetPreset(preset);
    simulator->SetMaximumGradient(gmax);
    simulator->SetTimeLimit(20.0);
    waveform->SetInputConnection(simulator->GetOutputPort(1));
    waveform->SetMaximumGradient(gmax);
    waveform->Update();
  }
  vtkTable* Waveform() { return vtkTable::SafeDownCast(waveform->GetOutputDataObject(0)); }
  vtkTable* Cues() { return vtkTable::SafeDownCast(waveform->GetOutputDataObject(1)); }
  double Field(const char* name, int component = 0)
  {
    return Waveform()->GetFieldData()->GetArray(name)->GetComponent(0, component);
  }
  int CountCues(const std::string& severity, const std::string& kind)
  {
    auto* s = vtkStringArray::SafeDownCast(Cues()->GetColumnByName("severity"));
    auto* k = vtkStringArray::SafeDownCast(Cues()->GetColumnByName("kind"));
    int count = 0;
    for (vtkIdType n = 0; n < Cues()->GetNumberOfRows(); ++n) {
      count += s->GetValue(n) == severity && k->GetValue(n) == kind ? 1 : 0;
    }
    return count;
  }
};

// The same 30 mT/m scanner: the paper's model (no gravity) finds the path
// feasible, the physical one does not, and says why.
TEST(GradientWaveform, PaperRunIsFeasibleAndOnTheRaster)
{
  PlannedRun run(vtkMRNavTrajectorySimulator::PAPER, 30.0);
  vtkTable* w = run.Waveform();
  ASSERT_GT(w->GetNumberOfRows(), 10) << run.waveform->GetLastErrorMessage();
  EXPECT_EQ(run.Field("Feasible"), 1.0);
  EXPECT_LT(run.Field("MaxAbsGradient", 2), 4.0);
  EXPECT_LE(run.Field("MaxSlewRate", 2), 200.0 + 1e-6);
  EXPECT_EQ(run.CountCues("warning", "amplitude"), 0);
  vtkDataArray* time = vtkDataArray::SafeDownCast(w->GetColumnByName("time_s"));
  for (vtkIdType n = 0; n < w->GetNumberOfRows(); ++n) {
    const double ticks = time->GetTuple1(n) / 1e-5;
    EXPECT_NEAR(ticks, std::round(ticks), 1e-6) << "breakpoint " << n << " is off the raster";
  }
  // dB/dt = |slew| x 0.5 m on every segment.
  vtkDataArray* slew = vtkDataArray::SafeDownCast(w->GetColumnByName("slew_z_T_per_m_per_s"));
  vtkDataArray* dbdt = vtkDataArray::SafeDownCast(w->GetColumnByName("dbdt_z_T_per_s"));
  for (vtkIdType n = 0; n < w->GetNumberOfRows(); n += 7) {
    EXPECT_NEAR(dbdt->GetTuple1(n), 0.5 * std::abs(slew->GetTuple1(n)), 1e-9);
  }
  EXPECT_EQ(run.CountCues("error", "amplitude"), 0);
  EXPECT_GE(run.CountCues("info", "pns") + run.CountCues("warning", "pns") +
              run.CountCues("error", "pns"),
            1);
}

TEST(GradientWaveform, ScannerTooWeakForGravityIsInfeasibleWithACue)
{
  // Holding this sphere against gravity needs 35.5 mT/m.
  PlannedRun run(vtkMRNavTrajectorySimulator::PHYSICAL, 30.0);
  ASSERT_GT(run.Waveform()->GetNumberOfRows(), 2) << run.waveform->GetLastErrorMessage();
  EXPECT_EQ(run.Field("Feasible"), 0.0);
  EXPECT_GE(run.CountCues("error", "amplitude"), 1);
  auto* message = vtkStringArray::SafeDownCast(run.Cues()->GetColumnByName("message"));
  bool mentionsLimit = false;
  for (vtkIdType n = 0; n < run.Cues()->GetNumberOfRows(); ++n) {
    mentionsLimit =
      mentionsLimit || message->GetValue(n).find("G_max 30 mT/m") != std::string::npos;
  }
  EXPECT_TRUE(mentionsLimit);
}

TEST(GradientWaveform, RefusesATableThatIsNotATimeSeries)
{
  int errors = 0;
  vtkNew<vtkCallbackCommand> count;
  count->SetClientData(&errors);
  count->SetCallback([](vtkObject*, unsigned long, void* n, void*) { ++*static_cast<int*>(n); });
  vtkNew<vtkTable> empty;
  vtkNew<vtkMRNavGradientWaveform> waveform;
  waveform->AddObserver(vtkCommand::ErrorEvent, count);
  waveform->SetInputData(empty);
  waveform->Update();
  EXPECT_EQ(errors, 1);
  EXPECT_NE(std::string(waveform->GetLastErrorMessage()).find("no rows"), std::string::npos);
  EXPECT_EQ(vtkTable::SafeDownCast(waveform->GetOutputDataObject(0))->GetNumberOfRows(), 0);
}

} // namespace
