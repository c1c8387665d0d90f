#include "vtkMRNavFlowWaveformReader.h"

#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkStringArray.h"
#include "vtkTable.h"

#include "FlowTable.h"

#include <fstream>
#include <stdexcept>
#include <string>

vtkStandardNewMacro(vtkMRNavFlowWaveformReader);

// The parsing itself is mrnav::parseFlowTable (Filters/Core/io/FlowTable.h),
// VTK-free so that it is unit-tested and fuzzed on its own; this reader
// opens the file, reports what the core refuses and fills the table.
namespace {

template<class ArrayType, class ValueType>
void AddFieldValue(vtkFieldData* fieldData, const char* name, ValueType value)
{
  vtkNew<ArrayType> array;
  array->SetName(name);
  array->SetNumberOfTuples(1);
  array->SetValue(0, value);
  fieldData->AddArray(array);
}

} // namespace

//------------------------------------------------------------------------------
vtkMRNavFlowWaveformReader::vtkMRNavFlowWaveformReader()
{
  this->SetNumberOfInputPorts(0);
  this->SetNumberOfOutputPorts(1);
  const mrnav::FlowTableOptions options;
  this->DelimiterMode = options.delimiterMode;
  this->TimeColumn = options.timeColumn;
  this->FlowColumn = options.flowColumn;
  this->FlowUnit = options.flowUnit;
  this->MeanFlow = options.meanFlow_ml_per_s;
  this->TimeScale = options.timeScale;
  mrnav::appendEnumeration(
    this->EnumerationTable, "DelimiterMode", mrnav::kFlowTableDelimiterNames);
  mrnav::appendEnumeration(this->EnumerationTable, "FlowUnit", mrnav::kFlowTableUnitNames);
}

vtkMRNavFlowWaveformReader::~vtkMRNavFlowWaveformReader() = default;

//------------------------------------------------------------------------------
const char* vtkMRNavFlowWaveformReader::GetFlowUnitName(int unit)
{
  return mrnav::flowTableUnitName(unit);
}

//------------------------------------------------------------------------------
int vtkMRNavFlowWaveformReader::CanReadFile(const char* fileName)
{
  if (!fileName || !*fileName) {
    return 0;
  }
  std::ifstream file(fileName);
  if (!file) {
    return 0;
  }
  std::string line;
  int examined = 0;
  for (int lineNumber = 1; examined < 20 && std::getline(file, line); ++lineNumber) {
    const std::string content = mrnav::flowTableLineContent(line, lineNumber == 1);
    if (content.empty()) {
      continue;
    }
    ++examined;
    if (mrnav::flowTableLineIsNumeric(content)) {
      return 1;
    }
  }
  return 0;
}

//------------------------------------------------------------------------------
int vtkMRNavFlowWaveformReader::Fail(const std::string& message)
{
  this->LastErrorMessage = message;
  vtkErrorMacro(<< message);
  return 0;
}

//------------------------------------------------------------------------------
int vtkMRNavFlowWaveformReader::RequestData(vtkInformation*,
                                            vtkInformationVector**,
                                            vtkInformationVector* outputVector)
{
  vtkTable* output = vtkTable::GetData(outputVector, 0);
  output->Initialize();
  this->LastErrorMessage.clear();

  mrnav::FlowTableOptions options;
  options.delimiterMode = this->DelimiterMode;
  options.timeColumn = this->TimeColumn;
  options.flowColumn = this->FlowColumn;
  options.flowUnit = this->FlowUnit;
  options.meanFlow_ml_per_s = this->MeanFlow;
  options.timeScale = this->TimeScale;

  // Properties first: they are wrong whatever the file holds.
  try {
    mrnav::validateFlowTableOptions(options);
  } catch (const std::invalid_argument& error) {
    return this->Fail(error.what());
  }
  if (this->FileName.empty()) {
    return this->Fail("no file name set");
  }
  std::ifstream file(this->FileName);
  if (!file) {
    return this->Fail("cannot open '" + this->FileName + "': no such file or not readable");
  }
  // Line by line, so that a read error shows in the stream's state.
  std::string text;
  {
    std::string line;
    while (std::getline(file, line)) {
      text += line;
      text += '\n';
    }
  }
  if (file.bad()) {
    return this->Fail("'" + this->FileName + "': reading the file failed");
  }

  mrnav::FlowTable table;
  try {
    table = mrnav::parseFlowTable(text, options, this->FileName);
  } catch (const std::invalid_argument& error) {
    return this->Fail(error.what());
  }
  if (!table.warning.empty()) {
    vtkWarningMacro(<< table.warning);
  }

  const vtkIdType count = static_cast<vtkIdType>(table.time_s.size());
  vtkNew<vtkDoubleArray> timeArray;
  timeArray->SetName("Time");
  timeArray->SetNumberOfTuples(count);
  vtkNew<vtkDoubleArray> flowArray;
  flowArray->SetName("Flow");
  flowArray->SetNumberOfTuples(count);
  for (vtkIdType i = 0; i < count; ++i) {
    timeArray->SetValue(i, table.time_s[i]);
    flowArray->SetValue(i, table.flow_ml_per_s[i]);
  }
  output->AddColumn(timeArray);
  output->AddColumn(flowArray);

  vtkFieldData* fieldData = output->GetFieldData();
  AddFieldValue<vtkStringArray>(fieldData, "FileName", this->FileName);
  AddFieldValue<vtkStringArray>(
    fieldData, "SourceFlowUnit", std::string(mrnav::flowTableUnitName(this->FlowUnit)));
  AddFieldValue<vtkStringArray>(fieldData, "SourceHeader", table.header);
  AddFieldValue<vtkIntArray>(fieldData, "NumberOfSamples", static_cast<int>(count));
  AddFieldValue<vtkDoubleArray>(fieldData, "Period", table.period_s);
  AddFieldValue<vtkDoubleArray>(fieldData, "MeanFlow", table.meanFlow_ml_per_s);
  AddFieldValue<vtkDoubleArray>(fieldData, "MinimumFlow", table.minimumFlow_ml_per_s);
  AddFieldValue<vtkDoubleArray>(fieldData, "MaximumFlow", table.maximumFlow_ml_per_s);
  AddFieldValue<vtkDoubleArray>(fieldData, "SourceMeanValue", table.sourceMean);
  return 1;
}

//------------------------------------------------------------------------------
void vtkMRNavFlowWaveformReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  const char* unitName = GetFlowUnitName(this->FlowUnit);
  os << indent << "FileName: " << this->FileName << "\n";
  os << indent << "DelimiterMode: " << this->DelimiterMode << "\n";
  os << indent << "TimeColumn: " << this->TimeColumn << "\n";
  os << indent << "FlowColumn: " << this->FlowColumn << "\n";
  os << indent << "FlowUnit: " << this->FlowUnit << " (" << (unitName ? unitName : "unknown")
     << ")\n";
  os << indent << "MeanFlow: " << this->MeanFlow << " ml/s\n";
  os << indent << "TimeScale: " << this->TimeScale << "\n";
}
