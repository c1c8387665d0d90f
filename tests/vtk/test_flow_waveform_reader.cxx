// The flow waveform reader on the three real waveform files (SimVascular
// cm3/s, openBF m3/s, VaMPy normalised), on a CSV with a header, comments
// and commas, and on broken files: one error each and an empty table.
#include "vtkMRNavFlowWaveformReader.h"

#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkNew.h"
#include "vtkStringArray.h"
#include "vtkTable.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <iostream>
#include <string>
#include <utility>
#include <vector>

namespace {

std::string DataPath(const std::string& name)
{
  return std::string(MRNAV_SHARED_DATA_DIR) + "/" + name;
}

std::string TempPath(const std::string& name)
{
  return std::string(MRNAV_TEST_TMP_DIR) + "/" + name;
}

bool Exists(const std::string& path)
{
  return static_cast<bool>(std::ifstream(path));
}

#define SKIP_IF_ABSENT(path)                                                                       \
  if (!Exists(path)) {                                                                             \
    GTEST_SKIP() << "real data file " << (path) << " is absent (see ../shared/data/README.md)";    \
  }

// The numeric rows of a two-column whitespace file, as the file has them.
std::vector<std::pair<double, double>> ReadPairs(const std::string& path)
{
  std::vector<std::pair<double, double>> rows;
  std::ifstream file(path);
  double t = 0.0, q = 0.0;
  while (file >> t >> q) {
    rows.emplace_back(t, q);
  }
  return rows;
}

double FieldValue(vtkTable* table, const char* name)
{
  vtkDataArray* array = vtkDataArray::SafeDownCast(table->GetFieldData()->GetAbstractArray(name));
  EXPECT_NE(array, nullptr) << "no field data array " << name;
  return array ? array->GetTuple1(0) : 0.0;
}

std::string FieldString(vtkTable* table, const char* name)
{
  vtkStringArray* array =
    vtkStringArray::SafeDownCast(table->GetFieldData()->GetAbstractArray(name));
  EXPECT_NE(array, nullptr) << "no field data string " << name;
  return array ? array->GetValue(0) : std::string();
}

vtkDataArray* Column(vtkTable* table, const char* name)
{
  vtkDataArray* array = vtkDataArray::SafeDownCast(table->GetColumnByName(name));
  EXPECT_NE(array, nullptr) << "no column " << name;
  return array;
}

double TrapezoidMean(vtkDataArray* t, vtkDataArray* q)
{
  double integral = 0.0;
  const vtkIdType n = t->GetNumberOfTuples();
  for (vtkIdType i = 1; i < n; ++i) {
    integral +=
      0.5 * (q->GetTuple1(i) + q->GetTuple1(i - 1)) * (t->GetTuple1(i) - t->GetTuple1(i - 1));
  }
  return integral / (t->GetTuple1(n - 1) - t->GetTuple1(0));
}

// Reads with the given settings; records the reader's ErrorEvent messages.
struct Read
{
  vtkNew<vtkMRNavFlowWaveformReader> Reader;
  vtkNew<vtkCallbackCommand> CountErrors;
  int Errors = 0;
  std::string LastError;

  Read()
  {
    this->CountErrors->SetClientData(this);
    this->CountErrors->SetCallback([](vtkObject*, unsigned long, void* self, void* message) {
      auto* read = static_cast<Read*>(self);
      ++read->Errors;
      read->LastError = message ? static_cast<const char*>(message) : "";
    });
    this->Reader->AddObserver(vtkCommand::ErrorEvent, this->CountErrors);
  }

  vtkTable* Run(const std::string& path)
  {
    this->Reader->SetFileName(path.c_str());
    this->Reader->Update();
    return this->Reader->GetOutput();
  }
};

void WriteFile(const std::string& path, const std::string& text)
{
  std::ofstream file(path);
  file << text;
}

} // namespace

TEST(FlowWaveformReader, SimVascularInflowInCubicCentimetresPerSecond)
{
  const std::string path = DataPath("simvascular/inflow.flow");
  SKIP_IF_ABSENT(path);
  const auto rows = ReadPairs(path);
  ASSERT_EQ(rows.size(), 20u);

  Read read;
  read.Reader->SetFlowUnit(vtkMRNavFlowWaveformReader::FLOW_ML_PER_S);
  vtkTable* table = read.Run(path);
  EXPECT_EQ(read.Errors, 0);
  ASSERT_EQ(table->GetNumberOfRows(), 20);
  vtkDataArray* time = Column(table, "Time");
  vtkDataArray* flow = Column(table, "Flow");
  ASSERT_TRUE(time && flow);
  EXPECT_DOUBLE_EQ(time->GetTuple1(0), 0.0);
  EXPECT_DOUBLE_EQ(time->GetTuple1(19), 0.588);
  for (vtkIdType i = 0; i < 20; ++i) {
    EXPECT_DOUBLE_EQ(time->GetTuple1(i), rows[i].first) << "row " << i;
    EXPECT_DOUBLE_EQ(flow->GetTuple1(i), rows[i].second) << "row " << i;
  }
  EXPECT_EQ(FieldValue(table, "NumberOfSamples"), 20);
  EXPECT_DOUBLE_EQ(FieldValue(table, "Period"), 0.588);
  EXPECT_EQ(FieldString(table, "SourceFlowUnit"), "ml/s");
  const double mean = FieldValue(table, "MeanFlow");
  EXPECT_NEAR(mean, TrapezoidMean(time, flow), 1e-12);
  EXPECT_DOUBLE_EQ(FieldValue(table, "MinimumFlow"), 0.0914);
  EXPECT_DOUBLE_EQ(FieldValue(table, "MaximumFlow"), 25.9664);
  std::cout.precision(8);
  std::cout << "simvascular/inflow.flow: mean flow " << mean << " ml/s, min "
            << FieldValue(table, "MinimumFlow") << ", max " << FieldValue(table, "MaximumFlow")
            << " ml/s over " << FieldValue(table, "Period") << " s\n";
}

TEST(FlowWaveformReader, OpenBFCarotidInCubicMetresPerSecond)
{
  const std::string path = DataPath("openbf/cca_inlet.dat");
  SKIP_IF_ABSENT(path);
  const auto rows = ReadPairs(path);
  ASSERT_EQ(rows.size(), 100u);

  Read read;
  read.Reader->SetFlowUnit(vtkMRNavFlowWaveformReader::FLOW_M3_PER_S);
  vtkTable* table = read.Run(path);
  EXPECT_EQ(read.Errors, 0);
  ASSERT_EQ(table->GetNumberOfRows(), 100);
  vtkDataArray* time = Column(table, "Time");
  vtkDataArray* flow = Column(table, "Flow");
  ASSERT_TRUE(time && flow);
  EXPECT_NEAR(time->GetTuple1(99), 1.1, 1e-12);
  for (vtkIdType i : { 0, 1, 37, 99 }) {
    EXPECT_NEAR(flow->GetTuple1(i), rows[i].second * 1e6, 1e-9) << "row " << i;
  }
  EXPECT_NEAR(flow->GetTuple1(0), 4.522272753764271518, 1e-9); // 4.52e-6 m3/s
  const double mean = FieldValue(table, "MeanFlow");
  EXPECT_NEAR(mean, TrapezoidMean(time, flow), 1e-12);
  EXPECT_NEAR(FieldValue(table, "SourceMeanValue") * 1e6, mean, 1e-9);
  EXPECT_EQ(FieldString(table, "SourceFlowUnit"), "m3/s");
  // A common carotid carries 6-7 ml/s (415 +/- 87 ml/min); this benchmark
  // waveform must be in that physiological range once converted.
  EXPECT_GT(mean, 3.0);
  EXPECT_LT(mean, 10.0);
  std::cout << "openbf/cca_inlet.dat: mean flow " << mean << " ml/s (" << mean * 60.0
            << " ml/min), min " << FieldValue(table, "MinimumFlow") << ", max "
            << FieldValue(table, "MaximumFlow") << " ml/s\n";
}

TEST(FlowWaveformReader, VaMPyNormalisedTimesMeanFlow)
{
  const std::string path = DataPath("vampy/ICA_values");
  SKIP_IF_ABSENT(path);
  const auto rows = ReadPairs(path);
  ASSERT_EQ(rows.size(), 1000u);

  Read read;
  read.Reader->SetFlowUnit(vtkMRNavFlowWaveformReader::FLOW_NORMALISED);
  const double meanFlow = 4.0; // ml/s, about an internal carotid
  read.Reader->SetMeanFlow(meanFlow);
  vtkTable* table = read.Run(path);
  EXPECT_EQ(read.Errors, 0);
  ASSERT_EQ(table->GetNumberOfRows(), 1000);
  vtkDataArray* time = Column(table, "Time");
  vtkDataArray* flow = Column(table, "Flow");
  ASSERT_TRUE(time && flow);
  EXPECT_NEAR(time->GetTuple1(999), 0.951, 1e-12);
  for (vtkIdType i : { 0, 500, 999 }) {
    EXPECT_NEAR(flow->GetTuple1(i), rows[i].second * meanFlow, 1e-12) << "row " << i;
  }
  const double mean = FieldValue(table, "MeanFlow");
  EXPECT_NEAR(mean, TrapezoidMean(time, flow), 1e-12);
  EXPECT_NEAR(mean, meanFlow, 0.01 * meanFlow);
  EXPECT_EQ(FieldString(table, "SourceFlowUnit"), "normalised");
  std::cout << "vampy/ICA_values x " << meanFlow << " ml/s: mean flow " << mean
            << " ml/s (file mean " << FieldValue(table, "SourceMeanValue") << "), min "
            << FieldValue(table, "MinimumFlow") << ", max " << FieldValue(table, "MaximumFlow")
            << " ml/s\n";

  // The default MeanFlow is a common carotid's 6.5 ml/s.
  Read byDefault;
  byDefault.Reader->SetFlowUnit(vtkMRNavFlowWaveformReader::FLOW_NORMALISED);
  EXPECT_NEAR(FieldValue(byDefault.Run(path), "MeanFlow"), 6.5, 0.065);
}

TEST(FlowWaveformReader, CsvWithHeaderCommentsAndCommas)
{
  const std::string path = TempPath("flow-header.csv");
  WriteFile(path,
            "# exported waveform\n"
            "\n"
            "index, time_ms, flow_l_per_min\n"
            "# systole\n"
            "0, 0, 0.3\n"
            "1, 250, 0.6   # peak\n"
            "2, 500, 0.3\r\n"
            "3, 1000,0.3\n");
  Read read;
  read.Reader->SetTimeColumn(1);
  read.Reader->SetFlowColumn(2);
  read.Reader->SetTimeScale(0.001);
  read.Reader->SetFlowUnit(vtkMRNavFlowWaveformReader::FLOW_L_PER_MIN);
  vtkTable* table = read.Run(path);
  EXPECT_EQ(read.Errors, 0);
  ASSERT_EQ(table->GetNumberOfRows(), 4);
  vtkDataArray* time = Column(table, "Time");
  vtkDataArray* flow = Column(table, "Flow");
  ASSERT_TRUE(time && flow);
  const double t[4] = { 0.0, 0.25, 0.5, 1.0 };
  const double q[4] = { 5.0, 10.0, 5.0, 5.0 }; // 0.3 l/min = 5 ml/s
  for (vtkIdType i = 0; i < 4; ++i) {
    EXPECT_NEAR(time->GetTuple1(i), t[i], 1e-12) << "row " << i;
    EXPECT_NEAR(flow->GetTuple1(i), q[i], 1e-12) << "row " << i;
  }
  // Trapezoid: (7.5 * 0.25 + 7.5 * 0.25 + 5 * 0.5) / 1 = 6.25 ml/s.
  EXPECT_NEAR(FieldValue(table, "MeanFlow"), 6.25, 1e-12);
  EXPECT_EQ(FieldString(table, "SourceHeader"), "index, time_ms, flow_l_per_min");
  EXPECT_EQ(vtkMRNavFlowWaveformReader::CanReadFile(path.c_str()), 1);

  // Semicolons are found by Auto as well; whitespace mode refuses a CSV line.
  const std::string semicolons = TempPath("flow-semicolon.csv");
  WriteFile(semicolons, "time;flow\n0;1.5\n0.5;2.5\n");
  Read semicolon;
  table = semicolon.Run(semicolons);
  EXPECT_EQ(semicolon.Errors, 0);
  ASSERT_EQ(table->GetNumberOfRows(), 2);
  EXPECT_DOUBLE_EQ(Column(table, "Flow")->GetTuple1(1), 2.5);
  Read whitespace;
  whitespace.Reader->SetDelimiterMode(vtkMRNavFlowWaveformReader::DELIMITER_WHITESPACE);
  EXPECT_EQ(whitespace.Run(semicolons)->GetNumberOfColumns(), 0);
  EXPECT_EQ(whitespace.Errors, 1);
  std::remove(path.c_str());
  std::remove(semicolons.c_str());
}

TEST(FlowWaveformReader, ErrorsGiveOneMessageAndNoOutput)
{
  struct Case
  {
    const char* Name;
    const char* Text;    // nullptr: the file does not exist
    const char* Message; // the message names the problem
    int FlowUnit;
    double MeanFlow;
    int FlowColumn;
  };
  const int mlPerS = vtkMRNavFlowWaveformReader::FLOW_ML_PER_S;
  const int normalised = vtkMRNavFlowWaveformReader::FLOW_NORMALISED;
  const Case cases[] = {
    { "missing file", nullptr, "cannot open", mlPerS, 6.5, 1 },
    { "one row", "time flow\n0 1.0\n", "at least 2", mlPerS, 6.5, 1 },
    { "decreasing time",
      "0 1\n0.2 2\n0.1 3\n",
      "line 3: time 0.1 s does not increase",
      mlPerS,
      6.5,
      1 },
    { "repeated time", "0 1\n0.2 2\n0.2 3\n", "does not increase", mlPerS, 6.5, 1 },
    { "NaN", "0 1\n0.1 nan\n0.2 3\n", "line 2: NaN", mlPerS, 6.5, 1 },
    { "text after the header",
      "t q\n0 1\n0.1 x\n",
      "'x' in column 1 is not a number",
      mlPerS,
      6.5,
      1 },
    { "column out of range", "0 1\n0.1 2\n", "FlowColumn 2 is out of range", mlPerS, 6.5, 2 },
    { "non-positive MeanFlow", "0 1\n0.1 2\n", "MeanFlow must be a positive", normalised, 0.0, 1 },
    { "empty file", "", "0 numeric row(s)", mlPerS, 6.5, 1 },
  };
  for (const Case& c : cases) {
    const std::string path = TempPath("flow-error.csv");
    std::remove(path.c_str());
    if (c.Text) {
      WriteFile(path, c.Text);
    }
    Read read;
    read.Reader->SetFlowUnit(c.FlowUnit);
    read.Reader->SetMeanFlow(c.MeanFlow);
    read.Reader->SetFlowColumn(c.FlowColumn);
    vtkTable* table = read.Run(path);
    EXPECT_EQ(read.Errors, 1) << c.Name;
    EXPECT_NE(read.LastError.find(c.Message), std::string::npos)
      << c.Name << ": '" << read.LastError << "'";
    EXPECT_EQ(table->GetNumberOfRows(), 0) << c.Name;
    EXPECT_EQ(table->GetNumberOfColumns(), 0) << c.Name;
    EXPECT_EQ(table->GetFieldData()->GetNumberOfArrays(), 0) << c.Name;
    std::remove(path.c_str());
  }
  EXPECT_EQ(vtkMRNavFlowWaveformReader::CanReadFile(TempPath("none.csv").c_str()), 0);

  // A reader that read a waveform and then fails leaves nothing of it behind.
  const std::string good = TempPath("flow-good.csv");
  const std::string bad = TempPath("flow-bad.csv");
  WriteFile(good, "0 1\n0.5 2\n");
  WriteFile(bad, "0 1\n");
  Read read;
  ASSERT_EQ(read.Run(good)->GetNumberOfRows(), 2);
  vtkTable* table = read.Run(bad);
  EXPECT_EQ(read.Errors, 1);
  EXPECT_EQ(table->GetNumberOfColumns(), 0);
  EXPECT_EQ(table->GetFieldData()->GetNumberOfArrays(), 0);
  std::remove(good.c_str());
  std::remove(bad.c_str());
}
