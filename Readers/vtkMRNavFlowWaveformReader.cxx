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

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <system_error>
#include <vector>

vtkStandardNewMacro(vtkMRNavFlowWaveformReader);

// The lines are split here rather than by vtkDelimitedTextReader: VTK 9.2's
// reader has no comment lines, treats the header row as all-or-nothing
// (HaveHeaders), and with merged blank delimiters turns the leading blanks of
// a right-aligned column (SimVascular's .flow files) into an empty first
// column. A waveform is a few thousand lines at most, so splitting each line
// and converting with std::from_chars (locale-independent, unlike strtod or
// streams under a GUI's locale) is simpler and gives messages that name the
// line at fault.
namespace {

const char* const BlankCharacters = " \t\r\n\f\v";

std::string Trim(const std::string& text)
{
  const auto first = text.find_first_not_of(BlankCharacters);
  const auto last = text.find_last_not_of(BlankCharacters);
  return first == std::string::npos ? std::string() : text.substr(first, last - first + 1);
}

// The line without a UTF-8 byte-order mark, its comment ('#' to the end) and
// its surrounding blanks; empty when nothing is left to read.
std::string Content(std::string line, bool firstLine)
{
  if (firstLine && line.compare(0, 3, "\xEF\xBB\xBF") == 0) {
    line.erase(0, 3);
  }
  const auto hash = line.find('#');
  if (hash != std::string::npos) {
    line.erase(hash);
  }
  return Trim(line);
}

// The field separator of a DelimiterMode; '\0' means runs of blanks.
char DelimiterFor(int mode, const std::string& sampleLine)
{
  switch (mode) {
    case vtkMRNavFlowWaveformReader::DELIMITER_COMMA:
      return ',';
    case vtkMRNavFlowWaveformReader::DELIMITER_SEMICOLON:
      return ';';
    case vtkMRNavFlowWaveformReader::DELIMITER_WHITESPACE:
      return '\0';
    default:
      if (sampleLine.find(';') != std::string::npos) {
        return ';';
      }
      return sampleLine.find(',') != std::string::npos ? ',' : '\0';
  }
}

std::vector<std::string> SplitFields(const std::string& line, char delimiter)
{
  std::vector<std::string> fields;
  if (delimiter == '\0') {
    std::istringstream stream(line);
    std::string field;
    while (stream >> field) {
      fields.push_back(field);
    }
    return fields;
  }
  std::string::size_type start = 0;
  while (true) {
    const auto end = line.find(delimiter, start);
    fields.push_back(Trim(line.substr(start, end == std::string::npos ? end : end - start)));
    if (end == std::string::npos) {
      break;
    }
    start = end + 1;
  }
  // "1.0, 2.0," (a trailing separator) has no empty last column.
  if (fields.size() > 1 && fields.back().empty()) {
    fields.pop_back();
  }
  return fields;
}

// A whole field as a number; "nan" and "inf" parse (and are rejected later
// with their own message).
bool ParseNumber(const std::string& field, double& value)
{
  const char* first = field.data();
  const char* last = field.data() + field.size();
  if (first != last && *first == '+') {
    ++first;
  }
  if (first == last) {
    return false;
  }
  const auto result = std::from_chars(first, last, value);
  return result.ec == std::errc() && result.ptr == last;
}

bool LooksLikeData(const std::string& content)
{
  const char c = content.empty() ? '\0' : content[0];
  return (c >= '0' && c <= '9') || c == '+' || c == '-' || c == '.';
}

// Trapezoid mean of y over t (t strictly increasing, at least two samples).
double TrapezoidMean(const std::vector<double>& t, const std::vector<double>& y)
{
  double integral = 0.0;
  for (std::size_t i = 1; i < t.size(); ++i) {
    integral += 0.5 * (y[i] + y[i - 1]) * (t[i] - t[i - 1]);
  }
  return integral / (t.back() - t.front());
}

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
}

vtkMRNavFlowWaveformReader::~vtkMRNavFlowWaveformReader() = default;

//------------------------------------------------------------------------------
const char* vtkMRNavFlowWaveformReader::GetFlowUnitName(int unit)
{
  switch (unit) {
    case FLOW_M3_PER_S:
      return "m3/s";
    case FLOW_ML_PER_S:
      return "ml/s";
    case FLOW_L_PER_MIN:
      return "l/min";
    case FLOW_NORMALISED:
      return "normalised";
    default:
      return nullptr;
  }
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
    const std::string content = Content(line, lineNumber == 1);
    if (content.empty()) {
      continue;
    }
    ++examined;
    const auto fields = SplitFields(content, DelimiterFor(DELIMITER_AUTO, content));
    double value = 0.0;
    if (fields.size() >= 2 && std::all_of(fields.begin(), fields.end(), [&](const std::string& f) {
          return ParseNumber(f, value);
        })) {
      return 1;
    }
  }
  return 0;
}

//------------------------------------------------------------------------------
int vtkMRNavFlowWaveformReader::RequestData(vtkInformation*,
                                            vtkInformationVector**,
                                            vtkInformationVector* outputVector)
{
  vtkTable* output = vtkTable::GetData(outputVector, 0);
  output->Initialize();

  // Properties first: they are wrong whatever the file holds.
  const char* unitName = GetFlowUnitName(this->FlowUnit);
  if (!unitName) {
    vtkErrorMacro(<< "unknown FlowUnit " << this->FlowUnit
                  << " (0 m3/s, 1 ml/s = cm3/s, 2 l/min, 3 normalised)");
    return 0;
  }
  if (this->DelimiterMode < DELIMITER_AUTO || this->DelimiterMode > DELIMITER_SEMICOLON) {
    vtkErrorMacro(<< "unknown DelimiterMode " << this->DelimiterMode
                  << " (0 auto, 1 whitespace, 2 comma, 3 semicolon)");
    return 0;
  }
  if (this->TimeColumn < 0 || this->FlowColumn < 0) {
    vtkErrorMacro(<< "column indices must be 0 or more (TimeColumn " << this->TimeColumn
                  << ", FlowColumn " << this->FlowColumn << ")");
    return 0;
  }
  if (this->TimeColumn == this->FlowColumn) {
    vtkErrorMacro(<< "TimeColumn and FlowColumn are both " << this->TimeColumn
                  << "; time and flow must come from different columns");
    return 0;
  }
  if (!(this->TimeScale > 0.0) || !std::isfinite(this->TimeScale)) {
    vtkErrorMacro(<< "TimeScale must be a positive number (got " << this->TimeScale << ")");
    return 0;
  }
  if (this->FlowUnit == FLOW_NORMALISED &&
      (!(this->MeanFlow > 0.0) || !std::isfinite(this->MeanFlow))) {
    vtkErrorMacro(<< "MeanFlow must be a positive flow in ml/s to scale a normalised waveform (got "
                  << this->MeanFlow << ")");
    return 0;
  }
  if (this->FileName.empty()) {
    vtkErrorMacro(<< "no file name set");
    return 0;
  }
  std::ifstream file(this->FileName);
  if (!file) {
    vtkErrorMacro(<< "cannot open '" << this->FileName << "': no such file or not readable");
    return 0;
  }

  // The lines to read, with their line numbers for messages.
  std::vector<std::pair<int, std::string>> lines;
  {
    std::string line;
    for (int lineNumber = 1; std::getline(file, line); ++lineNumber) {
      std::string content = Content(line, lineNumber == 1);
      if (!content.empty()) {
        lines.emplace_back(lineNumber, std::move(content));
      }
    }
  }
  if (file.bad()) {
    vtkErrorMacro(<< "'" << this->FileName << "': reading the file failed");
    return 0;
  }

  // Auto mode takes the separator from the first line that starts like a
  // number, so that a header such as "time flow, ml/s" cannot decide it.
  std::string sample = lines.empty() ? std::string() : lines.front().second;
  for (const auto& entry : lines) {
    if (LooksLikeData(entry.second)) {
      sample = entry.second;
      break;
    }
  }
  const char delimiter = DelimiterFor(this->DelimiterMode, sample);
  const std::size_t neededColumns =
    static_cast<std::size_t>(std::max(this->TimeColumn, this->FlowColumn)) + 1;

  std::vector<double> times, values;
  std::string header;
  for (std::size_t n = 0; n < lines.size(); ++n) {
    const int lineNumber = lines[n].first;
    const auto fields = SplitFields(lines[n].second, delimiter);
    double value = 0.0;
    const bool anyNonNumeric =
      std::any_of(fields.begin(), fields.end(), [&](const std::string& field) {
        return !ParseNumber(field, value);
      });
    double t = 0.0, q = 0.0;
    const bool numeric = fields.size() >= neededColumns &&
                         ParseNumber(fields[this->TimeColumn], t) &&
                         ParseNumber(fields[this->FlowColumn], q);
    if (n == 0 && !numeric && anyNonNumeric) {
      header = lines[n].second; // a header row: column names, not numbers
      continue;
    }
    if (fields.size() < neededColumns) {
      vtkErrorMacro(<< "'" << this->FileName << "' line " << lineNumber << " has " << fields.size()
                    << " column(s); TimeColumn " << this->TimeColumn << " or FlowColumn "
                    << this->FlowColumn << " is out of range (columns are counted from 0)");
      return 0;
    }
    if (!numeric) {
      const int column =
        ParseNumber(fields[this->TimeColumn], value) ? this->FlowColumn : this->TimeColumn;
      vtkErrorMacro(<< "'" << this->FileName << "' line " << lineNumber << ": '" << fields[column]
                    << "' in column " << column << " is not a number");
      return 0;
    }
    if (!std::isfinite(t) || !std::isfinite(q)) {
      vtkErrorMacro(<< "'" << this->FileName << "' line " << lineNumber
                    << ": NaN or infinite value (time " << t << ", flow " << q << ")");
      return 0;
    }
    t *= this->TimeScale;
    if (!times.empty() && !(t > times.back())) {
      vtkErrorMacro(<< "'" << this->FileName << "' line " << lineNumber << ": time " << t
                    << " s does not increase (previous sample at " << times.back()
                    << " s); samples must be in strictly increasing time");
      return 0;
    }
    times.push_back(t);
    values.push_back(q);
  }
  if (times.size() < 2) {
    vtkErrorMacro(<< "'" << this->FileName << "' has " << times.size()
                  << " numeric row(s); a waveform needs at least 2");
    return 0;
  }

  // The file's unit to ml/s (= cm³/s).
  double factor = 1.0;
  switch (this->FlowUnit) {
    case FLOW_M3_PER_S:
      factor = 1e6;
      break;
    case FLOW_L_PER_MIN:
      factor = 1000.0 / 60.0;
      break;
    case FLOW_NORMALISED:
      factor = this->MeanFlow;
      break;
    default:
      break;
  }
  const double sourceMean = TrapezoidMean(times, values);
  if (this->FlowUnit == FLOW_NORMALISED && std::abs(sourceMean - 1.0) > 0.05) {
    vtkWarningMacro(<< "'" << this->FileName << "': the normalised values average " << sourceMean
                    << ", not 1; the mean flow will be " << sourceMean * factor
                    << " ml/s rather than MeanFlow " << this->MeanFlow << " ml/s");
  }

  const vtkIdType count = static_cast<vtkIdType>(times.size());
  vtkNew<vtkDoubleArray> timeArray;
  timeArray->SetName("Time");
  timeArray->SetNumberOfTuples(count);
  vtkNew<vtkDoubleArray> flowArray;
  flowArray->SetName("Flow");
  flowArray->SetNumberOfTuples(count);
  std::vector<double> flows(times.size());
  for (vtkIdType i = 0; i < count; ++i) {
    flows[i] = values[i] * factor;
    timeArray->SetValue(i, times[i]);
    flowArray->SetValue(i, flows[i]);
  }
  output->AddColumn(timeArray);
  output->AddColumn(flowArray);

  vtkFieldData* fieldData = output->GetFieldData();
  AddFieldValue<vtkStringArray>(fieldData, "FileName", this->FileName);
  AddFieldValue<vtkStringArray>(fieldData, "SourceFlowUnit", std::string(unitName));
  AddFieldValue<vtkStringArray>(fieldData, "SourceHeader", header);
  AddFieldValue<vtkIntArray>(fieldData, "NumberOfSamples", static_cast<int>(count));
  AddFieldValue<vtkDoubleArray>(fieldData, "Period", times.back() - times.front());
  AddFieldValue<vtkDoubleArray>(fieldData, "MeanFlow", TrapezoidMean(times, flows));
  AddFieldValue<vtkDoubleArray>(
    fieldData, "MinimumFlow", *std::min_element(flows.begin(), flows.end()));
  AddFieldValue<vtkDoubleArray>(
    fieldData, "MaximumFlow", *std::max_element(flows.begin(), flows.end()));
  AddFieldValue<vtkDoubleArray>(fieldData, "SourceMeanValue", sourceMean);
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
