// vtkMRNavGradientWaveform on simulated runs: a paper-preset run is
// feasible, a scanner too weak to hold the sphere against gravity is not,
// and the cues say where. On hand-made time series: the commands turned
// from patient LPS into the scanner's axes for each patient position, and
// the RMS limit.
#include "MRNavSafetyFields.h"
#include "PatientFrame.h"
#include "vtkMRNavGradientWaveform.h"
#include "vtkMRNavTrajectorySimulator.h"
#include "vtkMRNavVesselPhantom.h"

#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkStringArray.h"
#include "vtkTable.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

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

// A hand-made time series in patient LPS: commands every 0.1 s, 1 mm apart,
// recorded for `position` (none when empty).
vtkSmartPointer<vtkTable> CommandTable(const std::vector<Eigen::Vector3d>& lps_mT,
                                       const std::string& position)
{
  auto table = vtkSmartPointer<vtkTable>::New();
  const char* names[] = { "time_s", "abscissa_mm", "gx_mT_per_m", "gy_mT_per_m", "gz_mT_per_m" };
  for (const char* name : names) {
    vtkNew<vtkDoubleArray> column;
    column->SetName(name);
    column->SetNumberOfTuples(static_cast<vtkIdType>(lps_mT.size()));
    table->AddColumn(column);
  }
  for (std::size_t n = 0; n < lps_mT.size(); ++n) {
    const double row[] = { 0.1 * n, 1.0 * n, lps_mT[n].x(), lps_mT[n].y(), lps_mT[n].z() };
    for (int c = 0; c < 5; ++c) {
      vtkDoubleArray::SafeDownCast(table->GetColumn(c))
        ->SetValue(static_cast<vtkIdType>(n), row[c]);
    }
  }
  if (!position.empty()) {
    vtkNew<vtkStringArray> recorded;
    recorded->SetName("PatientPosition");
    recorded->InsertNextValue(position);
    table->GetFieldData()->AddArray(recorded);
  }
  return table;
}

struct Played
{
  vtkNew<vtkMRNavGradientWaveform> filter;
  Played(vtkTable* input)
  {
    filter->SetInputData(input);
    filter->Update();
  }
  vtkTable* Table() { return vtkTable::SafeDownCast(filter->GetOutputDataObject(0)); }
  vtkDataArray* Column(const char* name)
  {
    return vtkDataArray::SafeDownCast(Table()->GetColumnByName(name));
  }
  Eigen::Vector3d Gradient(vtkIdType row)
  {
    return Eigen::Vector3d(Column("gx_mT_per_m")->GetTuple1(row),
                           Column("gy_mT_per_m")->GetTuple1(row),
                           Column("gz_mT_per_m")->GetTuple1(row));
  }
  double Field(const char* name, int component = 0)
  {
    return Table()->GetFieldData()->GetArray(name)->GetComponent(0, component);
  }
  std::string Text(const char* name)
  {
    auto* array = vtkStringArray::SafeDownCast(Table()->GetFieldData()->GetAbstractArray(name));
    return array && array->GetNumberOfValues() > 0 ? array->GetValue(0) : std::string();
  }
};

std::vector<Eigen::Vector3d> MixedCommands()
{
  std::vector<Eigen::Vector3d> commands;
  for (int n = 0; n < 12; ++n) {
    commands.emplace_back(2.0 * n - 7.0, 15.0 - 2.5 * n, 0.5 * n * n - 9.0);
  }
  return commands;
}

// The commands are LPS; the waveform is in the scanner's axes. Feet first
// turns the patient about the vertical axis: scanner x = −L, z = −S, y = P,
// exactly, and every breakpoint stays where it was.
TEST(GradientWaveform, FeetFirstMirrorsTheScannerXAndZ)
{
  Played hfs(CommandTable(MixedCommands(), "HFS"));
  Played ffs(CommandTable(MixedCommands(), "FFS"));
  ASSERT_GT(hfs.Table()->GetNumberOfRows(), 12) << hfs.filter->GetLastErrorMessage();
  ASSERT_EQ(ffs.Table()->GetNumberOfRows(), hfs.Table()->GetNumberOfRows())
    << ffs.filter->GetLastErrorMessage();
  for (vtkIdType n = 0; n < hfs.Table()->GetNumberOfRows(); ++n) {
    EXPECT_EQ(ffs.Column("time_s")->GetTuple1(n), hfs.Column("time_s")->GetTuple1(n));
    const Eigen::Vector3d h = hfs.Gradient(n), f = ffs.Gradient(n);
    EXPECT_EQ(f.x(), -h.x()) << n;
    EXPECT_EQ(f.y(), h.y()) << n;
    EXPECT_EQ(f.z(), -h.z()) << n;
  }
  EXPECT_EQ(hfs.Text("PatientPosition"), "HFS");
  EXPECT_EQ(hfs.Text("GradientFrame"), "scanner x, y, z (HFS: L, P, S)");
  EXPECT_EQ(ffs.Text("PatientPosition"), "FFS");
  EXPECT_EQ(ffs.Text("GradientFrame"), "scanner x, y, z (FFS: R, P, I)");
  EXPECT_EQ(ffs.Field("PnsPercentTotal"), hfs.Field("PnsPercentTotal"));

  // A table that names no position is head first supine.
  Played bare(CommandTable(MixedCommands(), ""));
  ASSERT_EQ(bare.Table()->GetNumberOfRows(), hfs.Table()->GetNumberOfRows());
  for (vtkIdType n = 0; n < hfs.Table()->GetNumberOfRows(); ++n) {
    EXPECT_EQ(bare.Gradient(n), hfs.Gradient(n)) << n;
  }
  EXPECT_EQ(bare.Text("PatientPosition"), "HFS");
}

// On the left side, scanner x, y, z = A, L, S (rows of scannerFromPatient):
// the patient's P command plays on −x, its L command on y.
TEST(GradientWaveform, DecubitusSwapsXAndYAsTheMatrixSays)
{
  Played hfs(CommandTable(MixedCommands(), "HFS"));
  Played hfdl(CommandTable(MixedCommands(), "HFDL"));
  const Eigen::Matrix3d m = mrnav::scannerFromPatient(mrnav::PatientPosition::HFDL);
  EXPECT_EQ(m, (Eigen::Matrix3d() << 0, -1, 0, 1, 0, 0, 0, 0, 1).finished());
  ASSERT_EQ(hfdl.Table()->GetNumberOfRows(), hfs.Table()->GetNumberOfRows())
    << hfdl.filter->GetLastErrorMessage();
  for (vtkIdType n = 0; n < hfs.Table()->GetNumberOfRows(); ++n) {
    EXPECT_EQ(hfdl.Gradient(n), m * hfs.Gradient(n)) << n;
  }
  EXPECT_EQ(hfdl.Text("GradientFrame"), "scanner x, y, z (HFDL: A, L, S)");
  EXPECT_EQ(hfdl.Field("MaxAbsGradient", 0), hfs.Field("MaxAbsGradient", 1));
  EXPECT_EQ(hfdl.Field("MaxAbsGradient", 1), hfs.Field("MaxAbsGradient", 0));
}

// The nerve-response model weighs the scanner's axes (y 1.0, x 0.8): a
// patient-P step stimulates on y head first supine, on x on the left side.
// One axis at a time, the response scales with its weight: 0.8 and 1/0.8.
TEST(GradientWaveform, NerveResponseWeightsFollowTheScannerAxes)
{
  auto step = [](const Eigen::Vector3d& lps) {
    std::vector<Eigen::Vector3d> commands(6, Eigen::Vector3d::Zero());
    for (std::size_t n = 1; n < commands.size(); ++n) {
      commands[n] = lps;
    }
    return commands;
  };
  const Eigen::Vector3d posterior(0.0, 30.0, 0.0), left(30.0, 0.0, 0.0);
  Played pHfs(CommandTable(step(posterior), "HFS"));
  Played pHfdl(CommandTable(step(posterior), "HFDL"));
  Played lHfs(CommandTable(step(left), "HFS"));
  Played lHfdl(CommandTable(step(left), "HFDL"));
  const double yOnly = pHfs.Field("NerveResponsePnsPercent");
  ASSERT_GT(yOnly, 10.0);
  EXPECT_NEAR(pHfdl.Field("NerveResponsePnsPercent"), 0.8 * yOnly, 1e-9 * yOnly);
  EXPECT_NEAR(lHfs.Field("NerveResponsePnsPercent"), 0.8 * yOnly, 1e-9 * yOnly);
  EXPECT_NEAR(lHfdl.Field("NerveResponsePnsPercent"), yOnly, 1e-9 * yOnly);
  // The IEC law has no axis weights: the same total, on the other axis.
  EXPECT_EQ(pHfdl.Field("PnsPercentTotal"), pHfs.Field("PnsPercentTotal"));
  EXPECT_EQ(pHfdl.Field("PnsPercent", 0), pHfs.Field("PnsPercent", 1));
}

TEST(GradientWaveform, AnUnknownPatientPositionIsAnErrorThatNamesIt)
{
  Played played(CommandTable(MixedCommands(), "HFX"));
  const std::string message = played.filter->GetLastErrorMessage();
  EXPECT_NE(message.find("'HFX'"), std::string::npos) << message;
  EXPECT_NE(message.find("PatientPosition"), std::string::npos) << message;
  EXPECT_EQ(played.Table()->GetNumberOfRows(), 0);
}

// Coil heating, through the filter's properties: 30 mT/m on y for 2.5 s
// against 50 % of G_max over 1 s windows is not safe, with an "rms" cue;
// the limits are recorded for the writer's interlock.
TEST(GradientWaveform, RmsLimitIsJudgedCuedAndRecorded)
{
  std::vector<Eigen::Vector3d> commands(26, Eigen::Vector3d(0.0, 30.0, 0.0));
  commands.front().setZero();
  vtkSmartPointer<vtkTable> input = CommandTable(commands, "HFS");
  vtkNew<vtkMRNavGradientWaveform> filter;
  filter->SetInputData(input);
  filter->SetMaximumRmsFraction(0.5);
  filter->SetRmsWindow(1.0);
  filter->Update();
  vtkTable* out = vtkTable::SafeDownCast(filter->GetOutputDataObject(0));
  vtkFieldData* field = out->GetFieldData();
  EXPECT_EQ(field->GetArray("Feasible")->GetTuple1(0), 0.0);
  EXPECT_NEAR(field->GetArray("MaxRmsGradient")->GetComponent(0, 1), 30.0, 1e-9);
  EXPECT_NEAR(field->GetArray("MaxRmsGradientNorm")->GetTuple1(0), 30.0, 1e-9);
  EXPECT_EQ(field->GetArray("RmsWindow")->GetTuple1(0), 1.0);
  EXPECT_EQ(field->GetArray("RmsWholeRun")->GetTuple1(0), 0.0);
  EXPECT_EQ(field->GetArray("Limit.rms_fraction")->GetTuple1(0), 0.5);
  EXPECT_EQ(field->GetArray("Limit.rms_window_s")->GetTuple1(0), 1.0);
  const mrnav::WaveformLimits read = mrnav::WaveformLimitsOf(field);
  EXPECT_EQ(read.limits.maxRmsFraction, 0.5);
  EXPECT_EQ(read.limits.rmsWindow_s, 1.0);
  auto* reasons = vtkStringArray::SafeDownCast(field->GetAbstractArray("VerdictReasons"));
  bool named = false;
  for (vtkIdType n = 0; n < reasons->GetNumberOfValues(); ++n) {
    named |= reasons->GetValue(n).find("the RMS of y over 1 s reaches 30.0 mT/m") == 0;
  }
  EXPECT_TRUE(named);
  vtkTable* cues = vtkTable::SafeDownCast(filter->GetOutputDataObject(1));
  auto* kind = vtkStringArray::SafeDownCast(cues->GetColumnByName("kind"));
  auto* severity = vtkStringArray::SafeDownCast(cues->GetColumnByName("severity"));
  int rmsCues = 0;
  for (vtkIdType n = 0; n < cues->GetNumberOfRows(); ++n) {
    rmsCues += kind->GetValue(n) == "rms" && severity->GetValue(n) == "error" ? 1 : 0;
  }
  EXPECT_EQ(rmsCues, 1);

  // A table recorded before the RMS limit existed reads as the defaults.
  field->RemoveArray("Limit.rms_fraction");
  field->RemoveArray("Limit.rms_window_s");
  const mrnav::WaveformLimits old = mrnav::WaveformLimitsOf(field);
  EXPECT_EQ(old.limits.maxRmsFraction, 1.0);
  EXPECT_EQ(old.limits.rmsWindow_s, 10.0);
}

} // namespace
