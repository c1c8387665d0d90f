// vtkMRNavTrajectorySimulator through the VTK interface: units at the
// boundary (mm, mT/m), the physics of gravity compensation, reproducibility,
// and refusal of bad input without output.
#include "vtkMRNavCorridorTube.h"
#include "vtkMRNavTrajectorySimulator.h"
#include "vtkMRNavVesselPhantom.h"

#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkTable.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

namespace {

vtkSmartPointer<vtkPolyData> StraightVessel()
{
  // Along patient z, 3 mm lumen radius, 39 mm long.
  vtkNew<vtkMRNavVesselPhantom> phantom;
  phantom->SetShape(vtkMRNavVesselPhantom::STRAIGHT);
  phantom->Update();
  auto centerline = vtkSmartPointer<vtkPolyData>::New();
  centerline->DeepCopy(phantom->GetOutputDataObject(1));
  return centerline;
}

double Field(vtkPolyData* data, const char* name, int component = 0)
{
  vtkDataArray* array = data->GetFieldData()->GetArray(name);
  return array ? array->GetComponent(0, component) : std::nan("");
}

double ColumnMean(vtkTable* table, const char* name, double fromTime)
{
  vtkDataArray* time = vtkDataArray::SafeDownCast(table->GetColumnByName("time_s"));
  vtkDataArray* column = vtkDataArray::SafeDownCast(table->GetColumnByName(name));
  double sum = 0.0;
  int count = 0;
  for (vtkIdType n = 0; n < table->GetNumberOfRows(); ++n) {
    if (time->GetTuple1(n) >= fromTime) {
      sum += column->GetTuple1(n);
      ++count;
    }
  }
  return count ? sum / count : std::nan("");
}

TEST(TrajectorySimulator, PaperPresetReachesTheTargetWithPaperSizedGradients)
{
  vtkNew<vtkMRNavTrajectorySimulator> simulator;
  simulator->SetInputData(StraightVessel());
  simulator->SetPreset(vtkMRNavTrajectorySimulator::PAPER);
  simulator->Update();
  vtkPolyData* path = simulator->GetOutput();
  vtkTable* series = vtkTable::SafeDownCast(simulator->GetOutputDataObject(1));
  ASSERT_GT(path->GetNumberOfPoints(), 100) << simulator->GetLastErrorMessage();
  EXPECT_EQ(Field(path, "ReachedTarget"), 1.0);
  EXPECT_NEAR(Field(path, "PathLength"), 39.3, 0.5);
  // The steady gradient is the paper preset's drag on the slip between the
  // plug flow and the setpoint: 1 ml/s in a 3 mm lumen is 70.74 mm/s, the
  // additive setpoint 10 + (0.3 - 2.6)/1 = 7.7 mm/s along the path, so
  // G = ½ ρ C_d π r² (u − v)² / (M V) = 1.2274 mT/m, along z (within 1 %;
  // the paper reports 0.93-3.84 mT/m per axis).
  EXPECT_NEAR(Field(path, "MaxGradientNorm"), 1.2274, 0.0123);
  for (const char* column : { "time_s",
                              "abscissa_mm",
                              "x_mm",
                              "y_mm",
                              "z_mm",
                              "speed_m_per_s",
                              "setpoint_speed_m_per_s",
                              "blood_speed_m_per_s",
                              "deviation_mm",
                              "curvature_per_mm",
                              "flow_ml_per_s",
                              "gx_mT_per_m",
                              "gy_mT_per_m",
                              "gz_mT_per_m" }) {
    EXPECT_NE(series->GetColumnByName(column), nullptr) << column;
  }
  // Constant 1 ml/s throughout, in ml/s.
  EXPECT_NEAR(ColumnMean(series, "flow_ml_per_s", 0.0), 1.0, 1e-9);
  for (const char* array : { "Time",
                             "Velocity",
                             "Deviation",
                             "Gradient",
                             "MagneticForce",
                             "DragForce",
                             "Reynolds",
                             "InsideCorridor" }) {
    EXPECT_NE(path->GetPointData()->GetArray(array), nullptr) << array;
  }
}

TEST(TrajectorySimulator, PhysicalPresetHoldsTheSphereAgainstGravity)
{
  vtkNew<vtkMRNavTrajectorySimulator> simulator;
  simulator->SetInputData(StraightVessel());
  simulator->SetPreset(vtkMRNavTrajectorySimulator::PHYSICAL);
  simulator->SetGravityDirection(0.0, 1.0, 0.0);
  simulator->Update();
  vtkTable* series = vtkTable::SafeDownCast(simulator->GetOutputDataObject(1));
  ASSERT_GT(series->GetNumberOfRows(), 10) << simulator->GetLastErrorMessage();
  // (rho_s - rho_b) g / M = (8120 - 1060) 9.80665 / 1.9496e6 = 35.51 mT/m, upwards (-y).
  const double expected = (8120.0 - 1060.0) * 9.80665 / 1.9496e6 * 1e3;
  EXPECT_NEAR(ColumnMean(series, "gy_mT_per_m", 1.0), -expected, 0.2);
  EXPECT_NEAR(ColumnMean(series, "gx_mT_per_m", 1.0), 0.0, 0.2);
  EXPECT_EQ(Field(simulator->GetOutput(), "ReachedTarget"), 1.0);
}

TEST(TrajectorySimulator, SameSeedSameRunOtherSeedOtherNoise)
{
  auto run = [](int seed) {
    vtkNew<vtkMRNavTrajectorySimulator> simulator;
    simulator->SetInputData(StraightVessel());
    simulator->SetPreset(vtkMRNavTrajectorySimulator::PAPER);
    simulator->SetTrackingNoise(0.05);
    simulator->SetSeed(seed);
    simulator->Update();
    return Field(simulator->GetOutput(), "RmsDeviation");
  };
  EXPECT_EQ(run(7), run(7));
  EXPECT_NE(run(7), run(8));
}

TEST(TrajectorySimulator, RefusesBadInputWithoutOutput)
{
  int errors = 0;
  vtkNew<vtkCallbackCommand> count;
  count->SetClientData(&errors);
  count->SetCallback([](vtkObject*, unsigned long, void* n, void*) { ++*static_cast<int*>(n); });
  auto expectRefused = [&](vtkMRNavTrajectorySimulator* simulator, const std::string& words) {
    ASSERT_FALSE(words.empty()) << "a refusal must be recognised by its words";
    const int before = errors;
    simulator->Update();
    EXPECT_EQ(errors, before + 1);
    EXPECT_NE(std::string(simulator->GetLastErrorMessage()).find(words), std::string::npos)
      << simulator->GetLastErrorMessage();
    EXPECT_EQ(simulator->GetOutput()->GetNumberOfPoints(), 0);
  };

  vtkSmartPointer<vtkPolyData> noRadius = StraightVessel();
  noRadius->GetPointData()->RemoveArray("MaximumInscribedSphereRadius");
  vtkNew<vtkMRNavTrajectorySimulator> a;
  a->AddObserver(vtkCommand::ErrorEvent, count);
  a->SetInputData(noRadius);
  expectRefused(a, "MaximumInscribedSphereRadius");

  vtkNew<vtkMRNavTrajectorySimulator> b;
  b->AddObserver(vtkCommand::ErrorEvent, count);
  b->SetInputData(StraightVessel());
  b->SetSphereRadius(3.5);
  expectRefused(b, "corridor is closed at the injection site");

  vtkNew<vtkMRNavTrajectorySimulator> c;
  c->AddObserver(vtkCommand::ErrorEvent, count);
  c->SetInputData(StraightVessel());
  c->SetIntegrationStep(std::nan(""));
  expectRefused(c, "integrationStep_s");

  vtkNew<vtkMRNavTrajectorySimulator> d;
  d->AddObserver(vtkCommand::ErrorEvent, count);
  d->SetInputData(StraightVessel());
  d->SetFlowProfile(vtkMRNavTrajectorySimulator::TABLE);
  expectRefused(d, "input 1");

  // A corridor made for another sphere is not simulated with this one.
  vtkNew<vtkMRNavCorridorTube> tube;
  tube->SetInputData(StraightVessel());
  tube->SetSphereRadius(0.5);
  vtkNew<vtkMRNavTrajectorySimulator> e;
  e->AddObserver(vtkCommand::ErrorEvent, count);
  e->SetInputConnection(tube->GetOutputPort(1));
  e->SetSphereRadius(0.3);
  expectRefused(e, "the corridor was made for a sphere of radius 0.5 mm");
}

// The corridor drawn is the corridor simulated: fed by MRNav Corridor Tube,
// the simulator takes its CorridorRadius (here a margin of 1 mm set on the
// tube only) instead of computing R - r - margin from its own properties.
TEST(TrajectorySimulator, SimulatesTheTubesCorridor)
{
  vtkNew<vtkMRNavCorridorTube> tube;
  tube->SetInputData(StraightVessel());
  tube->SetSphereRadius(0.3);
  tube->SetSafetyMargin(1.0);
  vtkNew<vtkMRNavTrajectorySimulator> fromTube;
  fromTube->SetInputConnection(tube->GetOutputPort(1));
  fromTube->SetPreset(vtkMRNavTrajectorySimulator::PAPER);
  fromTube->Update();
  // 3 mm lumen − 0.3 mm sphere − the tube's 1 mm margin; the simulator's
  // own SafetyMargin (0.1 mm) is not used.
  EXPECT_NEAR(Field(fromTube->GetOutput(), "MinCorridorRadius"), 1.7, 1e-6);
  EXPECT_NEAR(Field(fromTube->GetOutput(), "Parameter.safety_margin_mm"), 1.0, 1e-12);

  vtkNew<vtkMRNavTrajectorySimulator> alone;
  alone->SetInputData(StraightVessel());
  alone->SetPreset(vtkMRNavTrajectorySimulator::PAPER);
  alone->Update();
  EXPECT_NEAR(Field(alone->GetOutput(), "MinCorridorRadius"), 2.6, 1e-6);
}

} // namespace

namespace {

// One period (1 s) of Q(t) = 1 + 0.5 sin(2πt) ml/s sampled every 50 ms,
// without repeating the first sample at t = 1 s (as SimVascular writes it).
vtkSmartPointer<vtkTable> OpenPeriodFlowTable()
{
  vtkNew<vtkDoubleArray> time, flow;
  time->SetName("Time");
  flow->SetName("Flow");
  for (int k = 0; k < 20; ++k) {
    time->InsertNextValue(0.05 * k);
    flow->InsertNextValue(1.0 + 0.5 * std::sin(2.0 * 3.14159265358979323846 * 0.05 * k));
  }
  auto table = vtkSmartPointer<vtkTable>::New();
  table->AddColumn(time);
  table->AddColumn(flow);
  return table;
}

TEST(TrajectorySimulator, TableFlowThatDoesNotCloseItsPeriodTakesTheGivenPeriod)
{
  vtkNew<vtkMRNavTrajectorySimulator> refused;
  refused->SetInputData(StraightVessel());
  refused->SetInputData(1, OpenPeriodFlowTable());
  refused->SetPreset(vtkMRNavTrajectorySimulator::PAPER);
  refused->SetFlowProfile(vtkMRNavTrajectorySimulator::TABLE);
  refused->Update();
  EXPECT_NE(std::string(refused->GetLastErrorMessage()).find("period"), std::string::npos)
    << refused->GetLastErrorMessage();

  vtkNew<vtkMRNavTrajectorySimulator> simulator;
  simulator->SetInputData(StraightVessel());
  simulator->SetInputData(1, OpenPeriodFlowTable());
  simulator->SetPreset(vtkMRNavTrajectorySimulator::PAPER);
  simulator->SetFlowProfile(vtkMRNavTrajectorySimulator::TABLE);
  simulator->SetFlowPeriod(1.0);
  simulator->Update();
  ASSERT_STREQ(simulator->GetLastErrorMessage(), "");
  vtkTable* series = vtkTable::SafeDownCast(simulator->GetOutputDataObject(1));
  vtkDataArray* time = vtkDataArray::SafeDownCast(series->GetColumnByName("time_s"));
  vtkDataArray* flow = vtkDataArray::SafeDownCast(series->GetColumnByName("flow_ml_per_s"));
  ASSERT_GT(series->GetNumberOfRows(), 20);
  // The flow the run saw repeats with the period and has the samples' mean.
  const vtkIdType perPeriod = 10; // Tp = 0.1 s
  double sum = 0.0;
  for (vtkIdType n = 0; n < 2 * perPeriod; ++n) {
    EXPECT_NEAR(flow->GetTuple1(n + perPeriod), flow->GetTuple1(n), 1e-9)
      << "t = " << time->GetTuple1(n);
    sum += flow->GetTuple1(n);
  }
  EXPECT_NEAR(sum / (2 * perPeriod), 1.0, 1e-9);
  EXPECT_NEAR(flow->GetTuple1(0), 1.0, 1e-9);
  EXPECT_NEAR(Field(simulator->GetOutput(), "Parameter.flow_period_s"), 1.0, 0.0);
}

} // namespace
