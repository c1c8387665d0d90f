// vtkMRNavCorridorTube on the phantom's exact centerline: the tube's wall is
// at lumen radius − sphere − margin from the centerline, closed ranges are
// where the lumen is too narrow, and bad input is refused.
#include "vtkMRNavCorridorTube.h"
#include "vtkMRNavVesselPhantom.h"

#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkTable.h"

#include <gtest/gtest.h>

#include <cmath>

namespace {

vtkSmartPointer<vtkPolyData> PhantomCenterline()
{
  vtkNew<vtkMRNavVesselPhantom> phantom;
  phantom->SetShape(vtkMRNavVesselPhantom::S_CURVE); // radius tapers 3.0 -> 1.8 mm
  phantom->Update();
  auto centerline = vtkSmartPointer<vtkPolyData>::New();
  centerline->DeepCopy(phantom->GetOutputDataObject(1));
  return centerline;
}

TEST(CorridorTube, WallIsAtTheCorridorRadiusFromTheCenterline)
{
  vtkSmartPointer<vtkPolyData> centerline = PhantomCenterline();
  vtkNew<vtkMRNavCorridorTube> corridor;
  corridor->SetInputData(centerline);
  corridor->SetSphereRadius(0.3);
  corridor->SetSafetyMargin(0.1);
  corridor->Update();
  vtkPolyData* tube = corridor->GetOutput(0);
  vtkPolyData* annotated = corridor->GetOutput(1);
  ASSERT_GT(tube->GetNumberOfPoints(), 100);
  vtkDataArray* lumen = annotated->GetPointData()->GetArray("MaximumInscribedSphereRadius");
  vtkDataArray* radius = annotated->GetPointData()->GetArray("CorridorRadius");
  vtkDataArray* clearance = annotated->GetPointData()->GetArray("Clearance");
  vtkDataArray* navigable = annotated->GetPointData()->GetArray("Navigable");
  ASSERT_TRUE(radius && clearance && navigable);
  for (vtkIdType n = 0; n < annotated->GetNumberOfPoints(); n += 11) {
    EXPECT_NEAR(radius->GetTuple1(n), lumen->GetTuple1(n) - 0.4, 1e-12);
    EXPECT_NEAR(clearance->GetTuple1(n), lumen->GetTuple1(n) - 0.3, 1e-12);
    EXPECT_EQ(navigable->GetTuple1(n), 1.0);
  }
  // Every tube vertex lies at the corridor radius of its centerline point:
  // the nearest centerline point's radius, to the tube's own faceting.
  vtkDataArray* tubeRadius = tube->GetPointData()->GetArray("CorridorRadius");
  ASSERT_NE(tubeRadius, nullptr);
  for (vtkIdType n = 0; n < tube->GetNumberOfPoints(); n += 97) {
    double best = 1e300;
    for (vtkIdType m = 0; m < annotated->GetNumberOfPoints(); ++m) {
      best = std::min(
        best,
        std::sqrt(vtkMath::Distance2BetweenPoints(tube->GetPoint(n), annotated->GetPoint(m))));
    }
    EXPECT_NEAR(best, tubeRadius->GetTuple1(n), 0.05) << "tube point " << n;
  }
  vtkTable* closed = vtkTable::SafeDownCast(corridor->GetOutputDataObject(2));
  ASSERT_NE(closed, nullptr);
  EXPECT_EQ(closed->GetNumberOfRows(), 0) << "the phantom's corridor is open everywhere";
}

TEST(CorridorTube, ReportsWhereTheSphereDoesNotFit)
{
  vtkSmartPointer<vtkPolyData> centerline = PhantomCenterline();
  vtkNew<vtkMRNavCorridorTube> corridor;
  corridor->SetInputData(centerline);
  corridor->SetSphereRadius(2.0);
  corridor->SetSafetyMargin(0.1);
  corridor->Update();
  vtkTable* closed = vtkTable::SafeDownCast(corridor->GetOutputDataObject(2));
  ASSERT_EQ(closed->GetNumberOfRows(), 1);
  // The S-curve tapers monotonically: closed from the first point narrower
  // than 2.1 mm to the end.
  vtkDataArray* lumen = centerline->GetPointData()->GetArray("MaximumInscribedSphereRadius");
  vtkDataArray* abscissa = centerline->GetPointData()->GetArray("Abscissas");
  vtkIdType first = 0;
  while (lumen->GetTuple1(first) > 2.1) {
    ++first;
  }
  EXPECT_NEAR(
    closed->GetValueByName(0, "FromAbscissa").ToDouble(), abscissa->GetTuple1(first), 1e-9);
  EXPECT_NEAR(closed->GetValueByName(0, "ToAbscissa").ToDouble(),
              abscissa->GetTuple1(centerline->GetNumberOfPoints() - 1),
              1e-9);
  EXPECT_NEAR(closed->GetValueByName(0, "WorstShortfall").ToDouble(), 1.8 - 2.1, 1e-6);
}

TEST(CorridorTube, RefusesACenterlineWithoutRadiusAndBadParameters)
{
  int errors = 0;
  vtkNew<vtkCallbackCommand> count;
  count->SetClientData(&errors);
  count->SetCallback([](vtkObject*, unsigned long, void* n, void*) { ++*static_cast<int*>(n); });

  vtkSmartPointer<vtkPolyData> centerline = PhantomCenterline();
  centerline->GetPointData()->RemoveArray("MaximumInscribedSphereRadius");
  vtkNew<vtkMRNavCorridorTube> corridor;
  corridor->AddObserver(vtkCommand::ErrorEvent, count);
  corridor->SetInputData(centerline);
  corridor->Update();
  EXPECT_EQ(errors, 1);
  EXPECT_NE(std::string(corridor->GetLastErrorMessage()).find("MaximumInscribedSphereRadius"),
            std::string::npos);
  EXPECT_EQ(corridor->GetOutput(0)->GetNumberOfPoints(), 0);

  corridor->SetInputData(PhantomCenterline());
  corridor->SetSafetyMargin(-1.0);
  corridor->Update();
  EXPECT_EQ(errors, 2);
  corridor->SetSafetyMargin(std::nan(""));
  corridor->Update();
  EXPECT_EQ(errors, 3);
}

} // namespace
