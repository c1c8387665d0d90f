// vtkMRNavVesselCenterline against phantoms of known geometry (every shape,
// noise, thick slices, oblique orientation), against itself through both
// file formats, on real MR angiograms and a real lumen surface, and on the
// errors a user can make.
#include "vtkMRNavImageReader.h"
#include "vtkMRNavImageWriter.h"
#include "vtkMRNavVesselCenterline.h"
#include "vtkMRNavVesselPhantom.h"

#include "vtkCallbackCommand.h"
#include "vtkCellData.h"
#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkIdList.h"
#include "vtkImageData.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkPolyDataNormals.h"
#include "vtkXMLPolyDataReader.h"

#include "vtkCellArray.h"
#include "vtkCleanPolyData.h"
#include "vtkCylinderSource.h"
#include "vtkFlyingEdges3D.h"
#include "vtkImplicitPolyDataDistance.h"
#include "vtkTriangleFilter.h"
#include "vtkTrivialProducer.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace {

using Point = std::array<double, 3>;

std::string SharedData(const std::string& relative)
{
  return std::string(MRNAV_SHARED_DATA_DIR) + "/" + relative;
}

bool Exists(const std::string& path)
{
  return static_cast<bool>(std::ifstream(path));
}

std::string TempPath(const std::string& name)
{
  return std::string(MRNAV_TEST_TMP_DIR) + "/" + name;
}

Point GetPoint(vtkPolyData* data, vtkIdType id)
{
  Point p;
  data->GetPoint(id, p.data());
  return p;
}

double Distance(const Point& a, const Point& b)
{
  return std::sqrt(vtkMath::Distance2BetweenPoints(a.data(), b.data()));
}

// Distance from p to the polyline cell `cell` of `line`, and the radius
// interpolated there.
std::pair<double, double> DistanceToPolyline(vtkPolyData* line,
                                             vtkIdType cell,
                                             const Point& p,
                                             const char* radiusName)
{
  vtkNew<vtkIdList> ids;
  line->GetCellPoints(cell, ids);
  vtkDataArray* radius = line->GetPointData()->GetArray(radiusName);
  double best = 1e300, bestRadius = 0.0;
  for (vtkIdType n = 0; n + 1 < ids->GetNumberOfIds(); ++n) {
    const Point a = GetPoint(line, ids->GetId(n)), b = GetPoint(line, ids->GetId(n + 1));
    double ab[3], ap[3];
    vtkMath::Subtract(b.data(), a.data(), ab);
    vtkMath::Subtract(p.data(), a.data(), ap);
    const double t =
      std::clamp(vtkMath::Dot(ap, ab) / std::max(1e-300, vtkMath::Dot(ab, ab)), 0.0, 1.0);
    const Point q = { a[0] + t * ab[0], a[1] + t * ab[1], a[2] + t * ab[2] };
    const double d = Distance(p, q);
    if (d < best) {
      best = d;
      bestRadius =
        (1 - t) * radius->GetTuple1(ids->GetId(n)) + t * radius->GetTuple1(ids->GetId(n + 1));
    }
  }
  return { best, bestRadius };
}

double SampleImage(vtkImageData* image, const Point& p)
{
  double index[3];
  image->TransformPhysicalPointToContinuousIndex(p.data(), index);
  const int* extent = image->GetExtent();
  int base[3];
  double w[3];
  for (int axis = 0; axis < 3; ++axis) {
    const double x =
      std::clamp(index[axis], double(extent[2 * axis]), double(extent[2 * axis + 1]));
    base[axis] = std::min(static_cast<int>(std::floor(x)), extent[2 * axis + 1] - 1);
    w[axis] = x - base[axis];
  }
  double value = 0.0;
  for (int corner = 0; corner < 8; ++corner) {
    double weight = 1.0;
    int ijk[3];
    for (int axis = 0; axis < 3; ++axis) {
      const int bit = (corner >> axis) & 1;
      ijk[axis] = base[axis] + bit;
      weight *= bit ? w[axis] : 1.0 - w[axis];
    }
    value += weight * image->GetScalarComponentAsDouble(ijk[0], ijk[1], ijk[2], 0);
  }
  return value;
}

double FieldValue(vtkPolyData* data, const char* name, int tuple = 0)
{
  vtkDataArray* array = data->GetFieldData()->GetArray(name);
  return array ? array->GetTuple1(tuple) : std::nan("");
}

struct ErrorCounter
{
  int count = 0;
  vtkNew<vtkCallbackCommand> command;
  explicit ErrorCounter(vtkObject* observed)
  {
    command->SetClientData(&count);
    command->SetCallback(
      [](vtkObject*, unsigned long, void* n, void*) { ++*static_cast<int*>(n); });
    observed->AddObserver(vtkCommand::ErrorEvent, command);
  }
};

// ---------------------------------------------------------------- phantoms

struct PhantomCase
{
  int shape;
  double noise;
  bool oblique;
  double sliceThickness;
};

void ObliqueDirection(double d[9])
{
  // Rotation by 35 degrees about (1, 1, 2)/sqrt(6).
  const double angle = vtkMath::RadiansFromDegrees(35.0);
  double axis[3] = { 1, 1, 2 };
  vtkMath::Normalize(axis);
  const double c = std::cos(angle), s = std::sin(angle), t = 1 - c;
  const double x = axis[0], y = axis[1], z = axis[2];
  const double r[9] = { t * x * x + c,     t * x * y - s * z, t * x * z + s * y,
                        t * x * y + s * z, t * y * y + c,     t * y * z - s * x,
                        t * x * z - s * y, t * y * z + s * x, t * z * z + c };
  std::copy(r, r + 9, d);
}

vtkSmartPointer<vtkMRNavVesselPhantom> MakePhantom(const PhantomCase& c)
{
  auto phantom = vtkSmartPointer<vtkMRNavVesselPhantom>::New();
  phantom->SetShape(c.shape);
  phantom->SetNoiseSigma(c.noise);
  phantom->SetSpacing(0.5, 0.5, c.sliceThickness);
  phantom->SetDimensions(64, 64, static_cast<int>(std::lround(48.0 / c.sliceThickness)));
  phantom->SetOrigin(12.0, -30.0, 55.5);
  if (c.oblique) {
    double d[9];
    ObliqueDirection(d);
    phantom->SetDirection(d);
  }
  phantom->Update();
  return phantom;
}

vtkSmartPointer<vtkPolyData> RunCenterline(vtkAlgorithmOutput* input,
                                           const Point& source,
                                           const std::vector<Point>& targets,
                                           vtkMRNavVesselCenterline* filter = nullptr)
{
  vtkSmartPointer<vtkMRNavVesselCenterline> owned;
  if (!filter) {
    owned = vtkSmartPointer<vtkMRNavVesselCenterline>::New();
    filter = owned;
  }
  filter->SetInputConnection(input);
  filter->SetSourcePoint(source[0], source[1], source[2]);
  filter->RemoveAllTargetPoints();
  for (const Point& t : targets) {
    filter->AddTargetPoint(t[0], t[1], t[2]);
  }
  filter->Update();
  auto result = vtkSmartPointer<vtkPolyData>::New();
  result->DeepCopy(filter->GetOutput());
  return result;
}

class PhantomCenterline : public ::testing::TestWithParam<PhantomCase>
{};

TEST_P(PhantomCenterline, MatchesTheTrueCenterlineAndRadius)
{
  vtkSmartPointer<vtkMRNavVesselPhantom> phantom = MakePhantom(GetParam());
  vtkPolyData* truth = vtkPolyData::SafeDownCast(phantom->GetOutputDataObject(1));
  const double smallestVoxel = 0.5;

  // Seeds at the true ends of each path; a bifurcation gives two paths.
  std::vector<Point> targets;
  Point source{};
  for (vtkIdType cell = 0; cell < truth->GetNumberOfCells(); ++cell) {
    vtkNew<vtkIdList> ids;
    truth->GetCellPoints(cell, ids);
    source = GetPoint(truth, ids->GetId(0));
    targets.push_back(GetPoint(truth, ids->GetId(ids->GetNumberOfIds() - 1)));
  }
  vtkSmartPointer<vtkPolyData> found = RunCenterline(phantom->GetOutputPort(0), source, targets);
  ASSERT_EQ(found->GetNumberOfCells(), truth->GetNumberOfCells());
  // Where the daughters of a bifurcation still overlap, the lumen is not a
  // tube and neither centerline nor radius is defined: the region around the
  // branch point (where the true paths part) is left out.
  std::optional<Point> branchPoint;
  const double carina = 2.5 * phantom->GetRadius();
  if (truth->GetNumberOfCells() == 2) {
    vtkNew<vtkIdList> a, b;
    truth->GetCellPoints(0, a);
    truth->GetCellPoints(1, b);
    vtkIdType n = 0;
    while (Distance(GetPoint(truth, a->GetId(n)), GetPoint(truth, b->GetId(n))) < 1e-6) {
      ++n;
    }
    branchPoint = GetPoint(truth, a->GetId(n));
  }

  for (vtkIdType cell = 0; cell < found->GetNumberOfCells(); ++cell) {
    vtkNew<vtkIdList> ids;
    found->GetCellPoints(cell, ids);
    double sum = 0.0, worst = 0.0, worstRadiusError = 0.0;
    int interior = 0;
    const double cap = 3.0; // mm from either end: the round caps of the tube
    for (vtkIdType n = 0; n < ids->GetNumberOfIds(); ++n) {
      const Point p = GetPoint(found, ids->GetId(n));
      const auto [distance, trueRadius] =
        DistanceToPolyline(truth, cell, p, "MaximumInscribedSphereRadius");
      const double radius =
        found->GetPointData()->GetArray("MaximumInscribedSphereRadius")->GetTuple1(ids->GetId(n));
      if (Distance(p, source) < cap || Distance(p, targets[cell]) < cap ||
          (branchPoint && Distance(p, *branchPoint) < carina)) {
        continue;
      }
      sum += distance;
      worst = std::max(worst, distance);
      // The radius is the clearance at the point found: in a tube, the true
      // radius less the point's distance from the true axis.
      // It is the minimum over a wall that thick noisy slices only give to
      // about a tenth of a slice: that much is allowed on top of 10 %.
      const double trueClearance = trueRadius - distance;
      const double slack = 0.1 * GetParam().sliceThickness;
      worstRadiusError = std::max(
        worstRadiusError, std::max(0.0, std::abs(radius - trueClearance) - slack) / trueRadius);
      ++interior;
    }
    ASSERT_GT(interior, 20);
    EXPECT_LE(sum / interior, 0.25 * smallestVoxel) << "mean distance to the true centerline";
    EXPECT_LE(worst, smallestVoxel) << "largest distance to the true centerline";
    EXPECT_LE(worstRadiusError, 0.10) << "largest relative radius error";
  }
  // The arrays a VMTK user expects, with their meaning.
  for (const char* name :
       { "Abscissas", "Curvature", "Torsion", "FrenetTangent", "FrenetNormal", "FrenetBinormal" }) {
    EXPECT_NE(found->GetPointData()->GetArray(name), nullptr) << name;
  }
  vtkDataArray* abscissa = found->GetPointData()->GetArray("Abscissas");
  EXPECT_NEAR(abscissa->GetTuple1(0), 0.0, 1e-9);
  EXPECT_GT(FieldValue(found, "Length"), 20.0);
  EXPECT_GE(FieldValue(found, "Tortuosity"), 0.0);
}

INSTANTIATE_TEST_SUITE_P(Shapes,
                         PhantomCenterline,
                         ::testing::Values(PhantomCase{ 0, 20.0, false, 1.2 },
                                           PhantomCase{ 0, 40.0, true, 1.5 },
                                           PhantomCase{ 1, 20.0, false, 1.0 },
                                           PhantomCase{ 1, 20.0, true, 1.2 },
                                           PhantomCase{ 2, 0.0, false, 1.2 },
                                           PhantomCase{ 2, 30.0, true, 2.0 },
                                           PhantomCase{ 3, 20.0, false, 1.2 },
                                           PhantomCase{ 3, 20.0, true, 1.2 }));

TEST(VesselCenterline, SameAnswerWhicheverFileFormatCarriedTheImage)
{
  vtkSmartPointer<vtkMRNavVesselPhantom> phantom = MakePhantom({ 2, 20.0, true, 1.2 });
  vtkPolyData* truth = vtkPolyData::SafeDownCast(phantom->GetOutputDataObject(1));
  const Point source = GetPoint(truth, 0);
  const Point target = GetPoint(truth, truth->GetNumberOfPoints() - 1);
  std::vector<vtkSmartPointer<vtkPolyData>> results;
  for (const char* name : { "centerline-format.mha", "centerline-format.nii.gz" }) {
    vtkNew<vtkMRNavImageWriter> writer;
    writer->SetInputConnection(phantom->GetOutputPort(0));
    writer->SetFileName(TempPath(name).c_str());
    ASSERT_EQ(writer->Write(), 1);
    vtkNew<vtkMRNavImageReader> reader;
    reader->SetFileName(TempPath(name).c_str());
    results.push_back(RunCenterline(reader->GetOutputPort(), source, { target }));
  }
  ASSERT_GT(results[0]->GetNumberOfPoints(), 10);
  // Same answer within the accuracy asked of either (NIfTI keeps the
  // geometry in float32, which moves the seeds' voxels slightly).
  double worst = 0.0, sum = 0.0;
  int count = 0;
  for (vtkIdType n = 0; n < results[1]->GetNumberOfPoints(); ++n) {
    const Point p = GetPoint(results[1], n);
    if (Distance(p, source) < 3.0 || Distance(p, target) < 3.0) {
      continue;
    }
    const double d = DistanceToPolyline(results[0], 0, p, "MaximumInscribedSphereRadius").first;
    worst = std::max(worst, d);
    sum += d;
    ++count;
  }
  EXPECT_LT(sum / count, 0.25 * 0.5)
    << "mean difference of the MetaImage and NIfTI centerlines (mm)";
  EXPECT_LT(worst, 0.5) << "largest difference of the MetaImage and NIfTI centerlines (mm)";
}

TEST(VesselCenterline, RASOutputIsTheLPSOutputWithXAndYNegated)
{
  vtkSmartPointer<vtkMRNavVesselPhantom> phantom = MakePhantom({ 0, 20.0, true, 1.2 });
  vtkPolyData* truth = vtkPolyData::SafeDownCast(phantom->GetOutputDataObject(1));
  const Point source = GetPoint(truth, 0);
  const Point target = GetPoint(truth, truth->GetNumberOfPoints() - 1);
  vtkSmartPointer<vtkPolyData> lps = RunCenterline(phantom->GetOutputPort(0), source, { target });
  vtkNew<vtkMRNavVesselCenterline> filter;
  filter->SetUseRAS(true);
  // The seeds stay in LPS (the view's frame); only the output is RAS.
  vtkSmartPointer<vtkPolyData> ras =
    RunCenterline(phantom->GetOutputPort(0), source, { target }, filter);
  ASSERT_EQ(lps->GetNumberOfPoints(), ras->GetNumberOfPoints());
  for (vtkIdType n = 0; n < lps->GetNumberOfPoints(); n += 5) {
    const Point a = GetPoint(lps, n), b = GetPoint(ras, n);
    EXPECT_NEAR(a[0], -b[0], 1e-9);
    EXPECT_NEAR(a[1], -b[1], 1e-9);
    EXPECT_NEAR(a[2], b[2], 1e-9);
  }
}

// ------------------------------------------------------------------ errors

class CenterlineErrors : public ::testing::Test
{
protected:
  void SetUp() override
  {
    this->Phantom = MakePhantom({ 0, 10.0, false, 1.2 });
    vtkPolyData* truth = vtkPolyData::SafeDownCast(this->Phantom->GetOutputDataObject(1));
    this->Source = GetPoint(truth, 0);
    this->Target = GetPoint(truth, truth->GetNumberOfPoints() - 1);
  }
  std::string Run(vtkAlgorithmOutput* input, const Point& source, const Point& target)
  {
    vtkNew<vtkMRNavVesselCenterline> filter;
    ErrorCounter errors(filter);
    RunCenterline(input, source, { target }, filter);
    EXPECT_EQ(errors.count, 1) << filter->GetLastErrorMessage();
    EXPECT_EQ(filter->GetOutput()->GetNumberOfPoints(), 0) << "an error must leave no output";
    return filter->GetLastErrorMessage();
  }
  vtkSmartPointer<vtkMRNavVesselPhantom> Phantom;
  Point Source{}, Target{};
};

TEST_F(CenterlineErrors, SeedOutsideTheImage)
{
  const std::string message =
    this->Run(this->Phantom->GetOutputPort(0), { -500.0, 0.0, 0.0 }, this->Target);
  EXPECT_NE(message.find("outside the image"), std::string::npos) << message;
}

TEST_F(CenterlineErrors, SeedNotInAVesselSaysHowFarTheLumenIs)
{
  // 6 mm beside the vessel's wall, inside the image.
  const Point beside = { this->Target[0] + 9.0, this->Target[1], this->Target[2] - 5.0 };
  const std::string message = this->Run(this->Phantom->GetOutputPort(0), this->Source, beside);
  EXPECT_NE(message.find("not in a vessel"), std::string::npos) << message;
  EXPECT_NE(message.find("mm away"), std::string::npos) << message;
}

TEST_F(CenterlineErrors, SeedsInRASSayWhatTheyWouldMeanInLPS)
{
  // The phantom's origin at (12, -30, 55.5): the mirror of a seed (x and y
  // negated, RAS numbers given as LPS) lies outside the image.
  const Point mirrored = { -this->Source[0], -this->Source[1], this->Source[2] };
  const std::string outside = this->Run(this->Phantom->GetOutputPort(0), mirrored, this->Target);
  EXPECT_NE(outside.find("outside the image"), std::string::npos) << outside;
  EXPECT_NE(outside.find("the same coordinates read as RAS (x and y negated)"), std::string::npos)
    << outside;
  EXPECT_NE(outside.find("lies inside it"), std::string::npos) << outside;

  // An S-curve centred on the patient origin: the mirror of its widest
  // swing is inside the image but beside the vessel.
  vtkNew<vtkMRNavVesselPhantom> centred;
  centred->SetShape(vtkMRNavVesselPhantom::S_CURVE);
  centred->SetOrigin(-16.0, -16.0, 0.0);
  centred->Update();
  vtkPolyData* truth = vtkPolyData::SafeDownCast(centred->GetOutputDataObject(1));
  vtkIdType widest = 0;
  for (vtkIdType n = 0; n < truth->GetNumberOfPoints(); ++n) {
    widest = GetPoint(truth, n)[0] > GetPoint(truth, widest)[0] ? n : widest;
  }
  const Point swing = GetPoint(truth, widest);
  const std::string beside = this->Run(centred->GetOutputPort(0),
                                       { -swing[0], -swing[1], swing[2] },
                                       GetPoint(truth, truth->GetNumberOfPoints() - 1));
  EXPECT_NE(beside.find("is not in a vessel"), std::string::npos) << beside;
  EXPECT_NE(beside.find("mm away, at ("), std::string::npos) << beside;
  EXPECT_NE(beside.find("read as RAS (x and y negated), ("), std::string::npos) << beside;
  EXPECT_NE(beside.find("lies in a vessel"), std::string::npos) << beside;
}

TEST_F(CenterlineErrors, SurfaceInAnotherUnitSaysWhichUnitFits)
{
  // A capped tube of radius 3 mm, 40 mm long, 50 mm off the origin, in mm;
  // scaled by 10 as if it were in cm, the mm seeds miss it.
  vtkNew<vtkCylinderSource> tube;
  tube->SetRadius(3.0);
  tube->SetHeight(40.0);
  tube->SetCenter(50.0, 0.0, 0.0);
  tube->SetResolution(48);
  tube->CappingOn();
  vtkNew<vtkTriangleFilter> triangles;
  triangles->SetInputConnection(tube->GetOutputPort());
  vtkNew<vtkMRNavVesselCenterline> filter;
  filter->SetUnitScale(10.0);
  filter->SetVoxelSize(2.0);
  ErrorCounter errors(filter);
  RunCenterline(triangles->GetOutputPort(), { 50.0, -15.0, 0.0 }, { { 50.0, 15.0, 0.0 } }, filter);
  const std::string message = filter->GetLastErrorMessage();
  EXPECT_EQ(errors.count, 1) << message;
  EXPECT_NE(message.find("outside the surface's box"), std::string::npos) << message;
  EXPECT_NE(message.find("after unit scale 10"), std::string::npos) << message;
  EXPECT_NE(message.find("the point times the unit scale 10 (a surface already in mm: unit scale "
                         "1), (500, -150, 0) mm, lies inside it"),
            std::string::npos)
    << message;
  EXPECT_EQ(message.find("threshold"), std::string::npos) << message;
}

TEST_F(CenterlineErrors, SeedsInDisconnectedVessels)
{
  // Cut the tube with a dark slab across its middle.
  vtkNew<vtkImageData> cut;
  cut->DeepCopy(this->Phantom->GetOutput());
  int dims[3];
  cut->GetDimensions(dims);
  for (int k = dims[2] / 2 - 2; k <= dims[2] / 2 + 2; ++k) {
    for (int j = 0; j < dims[1]; ++j) {
      for (int i = 0; i < dims[0]; ++i) {
        cut->SetScalarComponentFromDouble(i, j, k, 0, 200.0);
      }
    }
  }
  vtkNew<vtkMRNavVesselCenterline> filter;
  ErrorCounter errors(filter);
  filter->SetInputData(cut);
  filter->SetSourcePoint(this->Source.data());
  filter->AddTargetPoint(this->Target[0], this->Target[1], this->Target[2]);
  filter->Update();
  EXPECT_EQ(errors.count, 1);
  const std::string message = filter->GetLastErrorMessage();
  EXPECT_NE(message.find("not connected"), std::string::npos) << message;
}

TEST_F(CenterlineErrors, ImageNotThreeDimensionalOrConstant)
{
  for (bool flat : { true, false }) {
    vtkNew<vtkImageData> image;
    image->SetDimensions(32, 32, flat ? 1 : 16);
    image->AllocateScalars(VTK_FLOAT, 1);
    image->GetPointData()->GetScalars()->Fill(100.0);
    vtkNew<vtkMRNavVesselCenterline> filter;
    ErrorCounter errors(filter);
    filter->SetInputData(image);
    filter->SetSourcePoint(1, 1, 0);
    filter->AddTargetPoint(5, 5, 0);
    filter->Update();
    EXPECT_EQ(errors.count, 1);
    const std::string message = filter->GetLastErrorMessage();
    EXPECT_NE(message.find(flat ? "not 3D" : "constant"), std::string::npos) << message;
  }
}

TEST_F(CenterlineErrors, NoTarget)
{
  vtkNew<vtkMRNavVesselCenterline> filter;
  ErrorCounter errors(filter);
  filter->SetInputConnection(this->Phantom->GetOutputPort(0));
  filter->SetSourcePoint(this->Source.data());
  filter->Update();
  EXPECT_EQ(errors.count, 1);
  EXPECT_NE(std::string(filter->GetLastErrorMessage()).find("target"), std::string::npos);
}

// --------------------------------------------------------------- real data

// Index (i, j, k) of aorta.mha to patient LPS (its header flips x and y).
Point AortaPoint(vtkImageData* image, double i, double j, double k)
{
  Point p;
  image->TransformContinuousIndexToPhysicalPoint(i, j, k, p.data());
  return p;
}

// Every point in bright lumen and no step across background.
void ExpectPathStaysInLumen(vtkImageData* image, vtkPolyData* path, double threshold)
{
  for (vtkIdType cell = 0; cell < path->GetNumberOfCells(); ++cell) {
    vtkNew<vtkIdList> ids;
    path->GetCellPoints(cell, ids);
    int darkPoints = 0, darkSteps = 0;
    for (vtkIdType n = 0; n < ids->GetNumberOfIds(); ++n) {
      const Point p = GetPoint(path, ids->GetId(n));
      darkPoints += SampleImage(image, p) < threshold ? 1 : 0;
      if (n > 0) {
        const Point q = GetPoint(path, ids->GetId(n - 1));
        for (double t : { 0.25, 0.5, 0.75 }) {
          const Point m = { q[0] + t * (p[0] - q[0]),
                            q[1] + t * (p[1] - q[1]),
                            q[2] + t * (p[2] - q[2]) };
          darkSteps += SampleImage(image, m) < threshold ? 1 : 0;
        }
      }
    }
    EXPECT_EQ(darkPoints, 0) << "path " << cell << ": points outside the bright lumen";
    EXPECT_EQ(darkSteps, 0) << "path " << cell << ": steps crossing background";
  }
}

TEST(VesselCenterlineRealData, AortaFromAboveTheRenalsIntoEachIliac)
{
  const std::string path = SharedData("vmtk/aorta.mha");
  if (!Exists(path)) {
    GTEST_SKIP() << "real data not available: " << path;
  }
  vtkNew<vtkMRNavImageReader> reader;
  reader->SetFileName(path.c_str());
  reader->Update();
  vtkImageData* image = reader->GetOutput();
  // Seeds chosen by inspecting the volume: the aorta runs along the j axis
  // from j ~ 320 down to its bifurcation near j ~ 120; the iliacs reach the
  // bottom of the field of view near i ~ 37 and i ~ 127.
  const Point source = AortaPoint(image, 70, 290, 16);
  const std::vector<Point> targets = { AortaPoint(image, 37, 25, 28),
                                       AortaPoint(image, 127, 25, 28) };
  vtkNew<vtkMRNavVesselCenterline> filter;
  vtkSmartPointer<vtkPolyData> found =
    RunCenterline(reader->GetOutputPort(), source, targets, filter);
  ASSERT_EQ(found->GetNumberOfCells(), 2);
  const double threshold = FieldValue(found, "Threshold");
  EXPECT_GT(threshold, 600.0);
  EXPECT_LT(threshold, 1900.0);
  ExpectPathStaysInLumen(image, found, threshold);

  // The two paths share the aorta; where they part is the bifurcation.
  vtkNew<vtkIdList> left, right;
  found->GetCellPoints(0, left);
  found->GetCellPoints(1, right);
  vtkDataArray* radius = found->GetPointData()->GetArray("MaximumInscribedSphereRadius");
  vtkDataArray* abscissa = found->GetPointData()->GetArray("Abscissas");
  vtkIdType parting = 0;
  while (parting < std::min(left->GetNumberOfIds(), right->GetNumberOfIds()) &&
         Distance(GetPoint(found, left->GetId(parting)), GetPoint(found, right->GetId(parting))) <
           3.0) {
    ++parting;
  }
  const double bifurcation = abscissa->GetTuple1(left->GetId(parting));
  EXPECT_GT(bifurcation, 100.0);
  EXPECT_LT(bifurcation, 200.0);
  vtkDataArray* curvature = found->GetPointData()->GetArray("Curvature");
  for (vtkIdList* ids : { left.Get(), right.Get() }) {
    std::vector<double> aorta, iliac;
    // A tube of radius r cannot bend tighter than 1/r without folding on
    // itself, so K r < 1 along a centerline except where the lumen is not a
    // tube (the bifurcation). Centre points jittering by a fraction of a
    // voxel break that at one point in five; the smoothing on the scale of
    // the radius must not.
    std::vector<double> pathCurvature;
    int folded = 0;
    const double length = abscissa->GetTuple1(ids->GetId(ids->GetNumberOfIds() - 1));
    for (vtkIdType n = 0; n < ids->GetNumberOfIds(); ++n) {
      const double s = abscissa->GetTuple1(ids->GetId(n));
      const double r = radius->GetTuple1(ids->GetId(n));
      if (s > 10.0 && s < length - 10.0) {
        pathCurvature.push_back(curvature->GetTuple1(ids->GetId(n)));
        folded += pathCurvature.back() * r > 1.0 ? 1 : 0;
      }
      if (s > 10.0 && s < bifurcation - 30.0) {
        aorta.push_back(r);
      } else if (s > bifurcation + 15.0 && s < bifurcation + 55.0) {
        iliac.push_back(r);
      }
    }
    ASSERT_FALSE(aorta.empty());
    ASSERT_FALSE(iliac.empty());
    std::sort(aorta.begin(), aorta.end());
    std::sort(iliac.begin(), iliac.end());
    const double aortaMedian = aorta[aorta.size() / 2], iliacMedian = iliac[iliac.size() / 2];
    EXPECT_GE(aortaMedian, 5.0);
    EXPECT_LE(aortaMedian, 12.0);
    EXPECT_GE(iliacMedian, 3.0);
    EXPECT_LE(iliacMedian, 6.0);
    std::cout << "aorta radius median " << aortaMedian << " mm, iliac " << iliacMedian << " mm\n";
    std::sort(pathCurvature.begin(), pathCurvature.end());
    const double medianCurvature = pathCurvature[pathCurvature.size() / 2];
    const double foldedShare = static_cast<double>(folded) / pathCurvature.size();
    EXPECT_LT(medianCurvature, 0.02) << "1/mm: a radius of curvature under 50 mm is noise";
    EXPECT_LT(foldedShare, 0.03);
    std::cout << "curvature median " << medianCurvature << " /mm, K r > 1 at "
              << 100.0 * foldedShare << " % of the path\n";
  }
  std::cout << "aorta: threshold " << threshold << ", lengths " << FieldValue(found, "Length", 0)
            << " and " << FieldValue(found, "Length", 1) << " mm, total "
            << FieldValue(found, "TimeTotalMs") << " ms\n";
}

TEST(VesselCenterlineRealData, DicomSeriesAndMetaImageGiveTheSameAortaCenterline)
{
  const std::string mha = SharedData("vmtk/aorta.mha");
  const std::string dicom = SharedData("dicom/aorta-mra");
  if (!Exists(mha) || !Exists(dicom + "/IM0000.dcm")) {
    GTEST_SKIP() << "real data not available: " << mha << " and " << dicom;
  }
  std::vector<vtkSmartPointer<vtkPolyData>> results;
  for (const std::string& path : { mha, dicom }) {
    vtkNew<vtkMRNavImageReader> reader;
    reader->SetFileName(path.c_str());
    reader->Update();
    vtkImageData* image = reader->GetOutput();
    results.push_back(RunCenterline(
      reader->GetOutputPort(), AortaPoint(image, 70, 290, 16), { AortaPoint(image, 127, 25, 28) }));
  }
  ASSERT_GT(results[0]->GetNumberOfPoints(), 100);
  ASSERT_GT(results[1]->GetNumberOfPoints(), 100);
  double worst = 0.0, sum = 0.0, worstAt = 0.0;
  vtkDataArray* abscissa = results[1]->GetPointData()->GetArray("Abscissas");
  const double length = FieldValue(results[1], "Length");
  int count = 0;
  for (vtkIdType n = 0; n < results[1]->GetNumberOfPoints(); ++n) {
    const double s = abscissa->GetTuple1(n);
    if (s < 5.0 || s > length - 5.0) {
      continue; // the seeds snap to the nearest lumen voxel, which rounding can change
    }
    const double d =
      DistanceToPolyline(results[0], 0, GetPoint(results[1], n), "MaximumInscribedSphereRadius")
        .first;
    if (d > worst) {
      worst = d;
      worstAt = s;
    }
    sum += d;
    ++count;
  }
  std::cout << "DICOM vs MetaImage: mean " << sum / count << " mm, largest " << worst << " mm at "
            << worstAt << " of " << length << " mm\n";
  // The DICOM pixels are the MetaImage's rounded to integers.
  EXPECT_LT(sum / count, 0.1) << "mean distance (mm)";
  EXPECT_LT(worst, 0.879) << "largest distance (mm), one voxel";
}

TEST(VesselCenterlineRealData, CarotidSiphonIntoTheMiddleCerebralArtery)
{
  const std::string path = SharedData("niivue/chris_MRA.nii.gz");
  if (!Exists(path)) {
    GTEST_SKIP() << "real data not available: " << path;
  }
  vtkNew<vtkMRNavImageReader> reader;
  reader->SetFileName(path.c_str());
  reader->Update();
  vtkImageData* image = reader->GetOutput();
  // Seeds from inspecting the time-of-flight volume: an internal carotid
  // artery low in the field of view (slice 8), and the middle cerebral
  // artery on the same side, lateral of the carotid terminus (slice 56).
  Point source, target;
  image->TransformContinuousIndexToPhysicalPoint(36, 118, 8, source.data());
  image->TransformContinuousIndexToPhysicalPoint(40, 171, 56, target.data());
  vtkNew<vtkMRNavVesselCenterline> filter;
  filter->SetMinimumScale(0.5);
  filter->SetMaximumScale(1.5);
  vtkSmartPointer<vtkPolyData> found =
    RunCenterline(reader->GetOutputPort(), source, { target }, filter);
  ASSERT_EQ(found->GetNumberOfCells(), 1) << filter->GetLastErrorMessage();
  const double threshold = FieldValue(found, "Threshold");
  ExpectPathStaysInLumen(image, found, threshold);
  const double length = FieldValue(found, "Length");
  const double chord = Distance(source, target);
  // The siphon: the path is much longer than the chord, and it reaches the
  // carotid terminus, medial of both seeds, before turning out into the MCA.
  EXPECT_GT(length, 1.5 * chord);
  EXPECT_LT(length, 4.0 * chord);
  double medial = 0.0;
  for (vtkIdType n = 0; n < found->GetNumberOfPoints(); ++n) {
    double index[3];
    image->TransformPhysicalPointToContinuousIndex(found->GetPoint(n), index);
    medial = std::max(medial, index[0]);
  }
  EXPECT_GT(medial, 65.0) << "the path should pass the carotid terminus near i ~ 75";
  vtkDataArray* radius = found->GetPointData()->GetArray("MaximumInscribedSphereRadius");
  std::vector<double> r;
  for (vtkIdType n = 0; n < radius->GetNumberOfTuples(); ++n) {
    r.push_back(radius->GetTuple1(n));
  }
  std::sort(r.begin(), r.end());
  EXPECT_GT(r[r.size() / 2], 1.0) << "median radius (mm): ICA and MCA are 1-3 mm";
  EXPECT_LT(r[r.size() / 2], 3.5);
  // The clearance (the inscribed sphere's radius) away from the seeds: the
  // siphon's tight bends (K up to 0.12 /mm) are where a smoothed centre cuts
  // the inside of the bend (0.35 mm from the wall); moved up the wall
  // distance it keeps 0.8 mm. The seeds themselves stay where they were put.
  vtkDataArray* abscissa = found->GetPointData()->GetArray("Abscissas");
  double narrowest = 1e9, narrowestAt = 0.0;
  for (vtkIdType n = 0; n < radius->GetNumberOfTuples(); ++n) {
    const double s = abscissa->GetTuple1(n), clearance = radius->GetTuple1(n);
    if (s > 5.0 && s < length - 5.0 && clearance < narrowest) {
      narrowest = clearance;
      narrowestAt = s;
    }
  }
  EXPECT_GT(narrowest, 0.6) << "mm, " << narrowestAt << " mm along";
  std::cout << "carotid: smallest clearance " << narrowest << " mm, " << narrowestAt
            << " mm along (at the seeds " << radius->GetTuple1(0) << " and "
            << radius->GetTuple1(radius->GetNumberOfTuples() - 1) << " mm)\n";
  std::cout << "carotid: chord " << chord << " mm, path " << length << " mm, median radius "
            << r[r.size() / 2] << " mm, threshold " << threshold << ", "
            << FieldValue(found, "TimeTotalMs") << " ms\n";
}

// A cap of a SimVascular surface: its face, centroid (mm) and cell count.
struct SurfaceCap
{
  int face = 0;
  Point centroid{};
  int cells = 0;
};

// The faces by ModelFaceID: the caps are the planar faces (their cell
// normals agree), the wall faces are tubes. Largest first: the inlet.
std::vector<SurfaceCap> SimVascularCaps(vtkPolyData* surface)
{
  vtkDataArray* face = surface->GetCellData()->GetArray("ModelFaceID");
  if (!face) {
    return {};
  }
  vtkNew<vtkPolyDataNormals> normals;
  normals->SetInputData(surface);
  normals->ComputeCellNormalsOn();
  normals->ComputePointNormalsOff();
  normals->AutoOrientNormalsOn();
  normals->Update();
  vtkDataArray* cellNormals = normals->GetOutput()->GetCellData()->GetNormals();
  struct Face
  {
    double centroid[3] = { 0, 0, 0 };
    double normal[3] = { 0, 0, 0 };
    int cells = 0;
  };
  std::map<int, Face> faces;
  for (vtkIdType c = 0; c < surface->GetNumberOfCells(); ++c) {
    Face& f = faces[static_cast<int>(face->GetTuple1(c))];
    vtkNew<vtkIdList> ids;
    surface->GetCellPoints(c, ids);
    for (vtkIdType n = 0; n < ids->GetNumberOfIds(); ++n) {
      double p[3];
      surface->GetPoint(ids->GetId(n), p);
      for (int a = 0; a < 3; ++a) {
        f.centroid[a] += p[a] / ids->GetNumberOfIds();
      }
    }
    vtkMath::Add(f.normal,
                 cellNormals->GetTuple3(
                   normals->GetOutput()->GetNumberOfCells() == surface->GetNumberOfCells() ? c : 0),
                 f.normal);
    ++f.cells;
  }
  std::vector<SurfaceCap> caps; // the file is in cm
  for (auto& [id, f] : faces) {
    if (vtkMath::Norm(f.normal) > 0.98 * f.cells) {
      caps.push_back({ id,
                       { 10 * f.centroid[0] / f.cells,
                         10 * f.centroid[1] / f.cells,
                         10 * f.centroid[2] / f.cells },
                       f.cells });
    }
  }
  std::sort(caps.begin(), caps.end(), [](auto& a, auto& b) { return a.cells > b.cells; });
  return caps;
}

const SurfaceCap& FarthestCap(const std::vector<SurfaceCap>& caps, const Point& from)
{
  return *std::max_element(caps.begin(), caps.end(), [&](auto& a, auto& b) {
    return Distance(a.centroid, from) < Distance(b.centroid, from);
  });
}

TEST(VesselCenterlineRealData, SurfaceFromTheAorticInletIntoAnIliac)
{
  const std::string path = SharedData("simvascular/model_surface.vtp");
  if (!Exists(path)) {
    GTEST_SKIP() << "real data not available: " << path;
  }
  vtkNew<vtkXMLPolyDataReader> reader;
  reader->SetFileName(path.c_str());
  reader->Update();
  vtkPolyData* surface = reader->GetOutput();
  ASSERT_GT(surface->GetNumberOfCells(), 0) << "the .vtp did not load (raw appended data?)";
  const std::vector<SurfaceCap> caps = SimVascularCaps(surface);
  ASSERT_GE(caps.size(), 3u);
  const Point inlet = caps[0].centroid;
  const Point outlet = FarthestCap(caps, inlet).centroid;

  vtkNew<vtkMRNavVesselCenterline> filter;
  filter->SetUnitScale(10.0);
  filter->SetVoxelSize(1.5);
  filter->SetGenerateSurface(false);
  vtkSmartPointer<vtkPolyData> found =
    RunCenterline(reader->GetOutputPort(), inlet, { outlet }, filter);
  ASSERT_EQ(found->GetNumberOfCells(), 1) << filter->GetLastErrorMessage();
  const double chord = Distance(inlet, outlet);
  EXPECT_GT(FieldValue(found, "Length"), 0.9 * chord);
  EXPECT_LT(FieldValue(found, "Length"), 1.6 * chord);
  vtkDataArray* radius = found->GetPointData()->GetArray("MaximumInscribedSphereRadius");
  double range[2];
  radius->GetRange(range);
  vtkIdType narrowest = 0;
  for (vtkIdType n = 0; n < radius->GetNumberOfTuples(); ++n) {
    narrowest = radius->GetTuple1(n) < radius->GetTuple1(narrowest) ? n : narrowest;
  }
  EXPECT_GT(range[0], 1.0) << "at "
                           << found->GetPointData()->GetArray("Abscissas")->GetTuple1(narrowest)
                           << " mm of " << FieldValue(found, "Length");
  EXPECT_LT(range[1], 20.0);
  std::cout << "surface: inlet-outlet chord " << chord << " mm, path "
            << FieldValue(found, "Length") << " mm, radius " << range[0] << ".." << range[1]
            << " mm, " << FieldValue(found, "TimeTotalMs") << " ms\n";
}

// ------------------------------------------------------ the inscribed radius
//
// MaximumInscribedSphereRadius is the clearance the corridor is built from:
// at every point more than two radii from the path's ends it may exceed the
// distance to the lumen's wall by at most 5 %, measured here on the input's
// own surface or, for an image, on the isosurface of the whole image at the
// filter's threshold (other vessels included: their walls are farther than
// the lumen's own). It must not be much smaller either (a radius of 0 would
// pass the first check and make every corridor empty).

struct RadiusRatios
{
  std::vector<double> inscribed;  // radius over the distance to the wall
  std::vector<double> equivalent; // the fitted circle's radius over it
  double worstRatio = 0.0, worstRadius = 0.0, worstDistance = 0.0, worstAbscissa = 0.0;
};

double Percentile(std::vector<double> values, double fraction)
{
  std::sort(values.begin(), values.end());
  return values[static_cast<std::size_t>(fraction * (values.size() - 1))];
}

RadiusRatios RadiusAgainstWall(vtkPolyData* found, vtkPolyData* wallSurface)
{
  vtkNew<vtkImplicitPolyDataDistance> wall;
  wall->SetInput(wallSurface);
  vtkDataArray* radius = found->GetPointData()->GetArray("MaximumInscribedSphereRadius");
  vtkDataArray* equivalent = found->GetPointData()->GetArray("EquivalentRadius");
  vtkDataArray* abscissa = found->GetPointData()->GetArray("Abscissas");
  RadiusRatios ratios;
  if (!radius || !equivalent || !abscissa) {
    ADD_FAILURE() << "the centerline lacks MaximumInscribedSphereRadius, EquivalentRadius or "
                     "Abscissas";
    return ratios;
  }
  for (vtkIdType cell = 0; cell < found->GetNumberOfCells(); ++cell) {
    vtkNew<vtkIdList> ids;
    found->GetCellPoints(cell, ids);
    const double length = abscissa->GetTuple1(ids->GetId(ids->GetNumberOfIds() - 1));
    for (vtkIdType n = 0; n < ids->GetNumberOfIds(); ++n) {
      const vtkIdType id = ids->GetId(n);
      const double r = radius->GetTuple1(id), s = abscissa->GetTuple1(id);
      const double reach = 2.0 * std::max(r, equivalent->GetTuple1(id));
      if (s <= reach || length - s <= reach) {
        continue;
      }
      Point p = GetPoint(found, id);
      const double d = std::abs(wall->EvaluateFunction(p.data()));
      ratios.inscribed.push_back(r / d);
      ratios.equivalent.push_back(equivalent->GetTuple1(id) / d);
      if (r / d > ratios.worstRatio) {
        ratios.worstRatio = r / d;
        ratios.worstRadius = r;
        ratios.worstDistance = d;
        ratios.worstAbscissa = s;
      }
    }
  }
  return ratios;
}

void ExpectInscribed(vtkPolyData* found, vtkPolyData* wallSurface, const std::string& name)
{
  const RadiusRatios ratios = RadiusAgainstWall(found, wallSurface);
  ASSERT_GT(ratios.inscribed.size(), 20u) << name << ": too few points away from the ends";
  const double largest = *std::max_element(ratios.inscribed.begin(), ratios.inscribed.end());
  EXPECT_LE(largest, 1.05) << name << ": radius " << ratios.worstRadius << " mm where the wall is "
                           << ratios.worstDistance << " mm away, " << ratios.worstAbscissa
                           << " mm along";
  EXPECT_GE(Percentile(ratios.inscribed, 0.01), 0.9)
    << name << ": the radius is far below the wall's distance at over 1 % of the points";
  std::cout << name << ": radius / wall distance p99 " << Percentile(ratios.inscribed, 0.99)
            << ", max " << largest << "; the fitted circle's p99 "
            << Percentile(ratios.equivalent, 0.99) << ", max "
            << *std::max_element(ratios.equivalent.begin(), ratios.equivalent.end()) << " ("
            << ratios.inscribed.size() << " points)\n";
}

// The isosurface of the whole image at the centerline's threshold.
vtkSmartPointer<vtkPolyData> Isosurface(vtkAlgorithmOutput* image, double threshold)
{
  vtkNew<vtkFlyingEdges3D> contour;
  contour->SetInputConnection(image);
  contour->SetValue(0, threshold);
  contour->Update();
  auto surface = vtkSmartPointer<vtkPolyData>::New();
  surface->DeepCopy(contour->GetOutput());
  return surface;
}

// Seeds at the exact ends of a phantom's paths: the first path's start, each
// path's end.
std::pair<Point, std::vector<Point>> PhantomSeeds(vtkMRNavVesselPhantom* phantom)
{
  vtkPolyData* truth = vtkPolyData::SafeDownCast(phantom->GetOutputDataObject(1));
  std::pair<Point, std::vector<Point>> seeds;
  for (vtkIdType cell = 0; cell < truth->GetNumberOfCells(); ++cell) {
    vtkNew<vtkIdList> ids;
    truth->GetCellPoints(cell, ids);
    seeds.first = GetPoint(truth, ids->GetId(0));
    seeds.second.push_back(GetPoint(truth, ids->GetId(ids->GetNumberOfIds() - 1)));
  }
  return seeds;
}

TEST(InscribedRadius, PhantomBifurcationAndAneurysm)
{
  for (int shape : { vtkMRNavVesselPhantom::BIFURCATION, vtkMRNavVesselPhantom::ANEURYSM }) {
    vtkSmartPointer<vtkMRNavVesselPhantom> phantom =
      MakePhantom({ shape, 20.0, shape == vtkMRNavVesselPhantom::ANEURYSM, 1.2 });
    const auto [source, targets] = PhantomSeeds(phantom);
    vtkSmartPointer<vtkPolyData> found = RunCenterline(phantom->GetOutputPort(0), source, targets);
    ASSERT_EQ(found->GetNumberOfCells(), static_cast<vtkIdType>(targets.size()));
    ExpectInscribed(found,
                    Isosurface(phantom->GetOutputPort(0), FieldValue(found, "Threshold")),
                    shape == vtkMRNavVesselPhantom::BIFURCATION ? "bifurcation phantom"
                                                                : "aneurysm phantom (oblique)");
    if (shape == vtkMRNavVesselPhantom::ANEURYSM) {
      // Beside the sac the lumen is a tube of radius 3 mm with a bulge: the
      // clearance stays near the tube's radius while the fitted circle grows.
      vtkDataArray* radius = found->GetPointData()->GetArray("MaximumInscribedSphereRadius");
      vtkDataArray* equivalent = found->GetPointData()->GetArray("EquivalentRadius");
      double largest = 0.0, largestEquivalent = 0.0;
      for (vtkIdType n = 0; n < found->GetNumberOfPoints(); ++n) {
        largest = std::max(largest, radius->GetTuple1(n));
        largestEquivalent = std::max(largestEquivalent, equivalent->GetTuple1(n));
      }
      EXPECT_LT(largest, 1.25 * phantom->GetRadius()) << "the aneurysm's clearance (mm)";
      std::cout << "aneurysm phantom: largest radius " << largest << " mm, fitted circle "
                << largestEquivalent << " mm, tube " << phantom->GetRadius() << " mm\n";
    }
  }
}

TEST(InscribedRadius, RealAngiograms)
{
  struct Case
  {
    std::string name, path;
    Point sourceIndex, targetIndex;
    double minimumScale, maximumScale;
  };
  const std::vector<Case> cases = {
    { "aorta (MetaImage)", "vmtk/aorta.mha", { 70, 290, 16 }, { 37, 25, 28 }, 1.0, 3.0 },
    { "aorta (DICOM)", "dicom/aorta-mra", { 70, 290, 16 }, { 127, 25, 28 }, 1.0, 3.0 },
    { "carotid siphon (TOF)",
      "niivue/chris_MRA.nii.gz",
      { 36, 118, 8 },
      { 40, 171, 56 },
      0.5,
      1.5 },
  };
  int ran = 0;
  for (const Case& c : cases) {
    const std::string path = SharedData(c.path);
    if (!Exists(path) && !Exists(path + "/IM0000.dcm")) {
      std::cout << "skipping " << c.name << ": real data not available: " << path << "\n";
      continue;
    }
    vtkNew<vtkMRNavImageReader> reader;
    reader->SetFileName(path.c_str());
    reader->Update();
    vtkImageData* image = reader->GetOutput();
    Point source, target;
    image->TransformContinuousIndexToPhysicalPoint(c.sourceIndex.data(), source.data());
    image->TransformContinuousIndexToPhysicalPoint(c.targetIndex.data(), target.data());
    vtkNew<vtkMRNavVesselCenterline> filter;
    filter->SetMinimumScale(c.minimumScale);
    filter->SetMaximumScale(c.maximumScale);
    vtkSmartPointer<vtkPolyData> found =
      RunCenterline(reader->GetOutputPort(), source, { target }, filter);
    ASSERT_EQ(found->GetNumberOfCells(), 1) << c.name << ": " << filter->GetLastErrorMessage();
    EXPECT_EQ(FieldValue(found, "PointsOutsideLumen"), 0.0) << c.name;
    ExpectInscribed(
      found, Isosurface(reader->GetOutputPort(), FieldValue(found, "Threshold")), c.name);
    ++ran;
  }
  if (ran == 0) {
    GTEST_SKIP() << "real data not available under " << MRNAV_SHARED_DATA_DIR;
  }
}

TEST(InscribedRadius, RealSurfaceClosedAndClippedOpen)
{
  const std::string path = SharedData("simvascular/model_surface.vtp");
  if (!Exists(path)) {
    GTEST_SKIP() << "real data not available: " << path;
  }
  vtkNew<vtkXMLPolyDataReader> reader;
  reader->SetFileName(path.c_str());
  reader->Update();
  vtkPolyData* closed = reader->GetOutput();
  const std::vector<SurfaceCap> caps = SimVascularCaps(closed);
  ASSERT_GE(caps.size(), 3u);
  const Point inlet = caps[0].centroid;
  const Point outlet = FarthestCap(caps, inlet).centroid;
  // The same lumen with every cap cut away: open ends, as VMTK keeps them.
  vtkDataArray* faceIds = closed->GetCellData()->GetArray("ModelFaceID");
  vtkNew<vtkCellArray> wallCells;
  vtkNew<vtkIdList> ids;
  for (vtkIdType c = 0; c < closed->GetNumberOfCells(); ++c) {
    const int face = static_cast<int>(faceIds->GetTuple1(c));
    if (std::none_of(
          caps.begin(), caps.end(), [&](const SurfaceCap& cap) { return cap.face == face; })) {
      closed->GetCellPoints(c, ids);
      wallCells->InsertNextCell(ids);
    }
  }
  vtkNew<vtkPolyData> walls;
  walls->SetPoints(closed->GetPoints());
  walls->SetPolys(wallCells);
  vtkNew<vtkCleanPolyData> merged; // drops the caps' own points
  merged->SetInputData(walls);
  merged->Update();
  vtkNew<vtkPolyData> open;
  open->DeepCopy(merged->GetOutput());
  ASSERT_GT(open->GetNumberOfPolys(), 0);
  ASSERT_LT(open->GetNumberOfPolys(), closed->GetNumberOfPolys());
  for (vtkPolyData* surface : { closed, open.Get() }) {
    const bool isOpen = surface == open.Get();
    vtkNew<vtkMRNavVesselCenterline> filter;
    filter->SetUnitScale(10.0);
    filter->SetGenerateSurface(false);
    // The wall in mm, as the filter sees it after Unit Scale.
    vtkNew<vtkPolyData> scaled;
    scaled->DeepCopy(surface);
    vtkNew<vtkPoints> millimetres;
    millimetres->SetDataTypeToDouble();
    for (vtkIdType n = 0; n < surface->GetNumberOfPoints(); ++n) {
      Point p = GetPoint(surface, n);
      millimetres->InsertNextPoint(10 * p[0], 10 * p[1], 10 * p[2]);
    }
    scaled->SetPoints(millimetres);
    vtkNew<vtkTrivialProducer> input;
    input->SetOutput(surface);
    vtkSmartPointer<vtkPolyData> found =
      RunCenterline(input->GetOutputPort(), inlet, { outlet }, filter);
    ASSERT_EQ(found->GetNumberOfCells(), 1) << filter->GetLastErrorMessage();
    ExpectInscribed(
      found, scaled, isOpen ? "SimVascular aorta, caps cut open" : "SimVascular aorta, closed");
  }
}

} // namespace
