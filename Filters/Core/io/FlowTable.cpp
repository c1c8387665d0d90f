#include "FlowTable.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstddef>
#include <sstream>
#include <stdexcept>
#include <string>
#include <system_error>
#include <utility>
#include <vector>

// The lines are split here rather than by a general delimited-text reader:
// VTK 9.2's has no comment lines, treats the header row as all-or-nothing,
// and with merged blank delimiters turns the leading blanks of a
// right-aligned column (SimVascular's .flow files) into an empty first
// column. A waveform is a few thousand lines at most, so splitting each line
// and converting with std::from_chars is simpler and gives messages that
// name the line at fault.
namespace mrnav {
namespace {

const char* const kBlankCharacters = " \t\r\n\f\v";

std::string trim(const std::string& text)
{
  const auto first = text.find_first_not_of(kBlankCharacters);
  const auto last = text.find_last_not_of(kBlankCharacters);
  return first == std::string::npos ? std::string() : text.substr(first, last - first + 1);
}

// The field separator of a delimiter mode; '\0' means runs of blanks.
char delimiterFor(int mode, const std::string& sampleLine)
{
  switch (mode) {
    case kFlowDelimiterComma:
      return ',';
    case kFlowDelimiterSemicolon:
      return ';';
    case kFlowDelimiterWhitespace:
      return '\0';
    default:
      if (sampleLine.find(';') != std::string::npos) {
        return ';';
      }
      return sampleLine.find(',') != std::string::npos ? ',' : '\0';
  }
}

std::vector<std::string> splitFields(const std::string& line, char delimiter)
{
  std::vector<std::string> fields;
  if (delimiter == '\0') {
    // Runs of the blanks that std::isspace knows in the C locale.
    std::string::size_type start = line.find_first_not_of(kBlankCharacters);
    while (start != std::string::npos) {
      const auto end = line.find_first_of(kBlankCharacters, start);
      fields.push_back(line.substr(start, end == std::string::npos ? end : end - start));
      start = end == std::string::npos ? end : line.find_first_not_of(kBlankCharacters, end);
    }
    return fields;
  }
  std::string::size_type start = 0;
  while (true) {
    const auto end = line.find(delimiter, start);
    fields.push_back(trim(line.substr(start, end == std::string::npos ? end : end - start)));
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
bool parseNumber(const std::string& field, double& value)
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

bool looksLikeData(const std::string& content)
{
  const char c = content.empty() ? '\0' : content[0];
  return (c >= '0' && c <= '9') || c == '+' || c == '-' || c == '.';
}

// Trapezoid mean of y over t (t strictly increasing, at least two samples).
double trapezoidMean(const std::vector<double>& t, const std::vector<double>& y)
{
  double integral = 0.0;
  for (std::size_t i = 1; i < t.size(); ++i) {
    integral += 0.5 * (y[i] + y[i - 1]) * (t[i] - t[i - 1]);
  }
  return integral / (t.back() - t.front());
}

[[noreturn]] void fail(const std::ostringstream& message)
{
  throw std::invalid_argument(message.str());
}

} // namespace

const char* flowTableUnitName(int flowUnit)
{
  for (const NamedValue<int>& entry : kFlowTableUnitNames) {
    if (entry.value == flowUnit)
      return entry.name;
  }
  return nullptr;
}

void validateFlowTableOptions(const FlowTableOptions& options)
{
  std::ostringstream message;
  if (!flowTableUnitName(options.flowUnit)) {
    message << "unknown FlowUnit " << options.flowUnit
            << " (0 m3/s, 1 ml/s = cm3/s, 2 l/min, 3 normalised)";
    fail(message);
  }
  if (options.delimiterMode < kFlowDelimiterAuto ||
      options.delimiterMode > kFlowDelimiterSemicolon) {
    message << "unknown DelimiterMode " << options.delimiterMode
            << " (0 auto, 1 whitespace, 2 comma, 3 semicolon)";
    fail(message);
  }
  if (options.timeColumn < 0 || options.flowColumn < 0) {
    message << "column indices must be 0 or more (TimeColumn " << options.timeColumn
            << ", FlowColumn " << options.flowColumn << ")";
    fail(message);
  }
  if (options.timeColumn == options.flowColumn) {
    message << "TimeColumn and FlowColumn are both " << options.timeColumn
            << "; time and flow must come from different columns";
    fail(message);
  }
  if (!(options.timeScale > 0.0) || !std::isfinite(options.timeScale)) {
    message << "TimeScale must be a positive number (got " << options.timeScale << ")";
    fail(message);
  }
  if (options.flowUnit == kFlowUnitNormalised &&
      (!(options.meanFlow_ml_per_s > 0.0) || !std::isfinite(options.meanFlow_ml_per_s))) {
    message << "MeanFlow must be a positive flow in ml/s to scale a normalised waveform (got "
            << options.meanFlow_ml_per_s << ")";
    fail(message);
  }
}

std::string flowTableLineContent(const std::string& line, bool firstLine)
{
  std::string content = line;
  if (firstLine && content.compare(0, 3, "\xEF\xBB\xBF") == 0) {
    content.erase(0, 3);
  }
  const auto hash = content.find('#');
  if (hash != std::string::npos) {
    content.erase(hash);
  }
  return trim(content);
}

bool flowTableLineIsNumeric(const std::string& content)
{
  const auto fields = splitFields(content, delimiterFor(kFlowDelimiterAuto, content));
  double value = 0.0;
  return fields.size() >= 2 && std::all_of(fields.begin(), fields.end(), [&](const auto& field) {
           return parseNumber(field, value);
         });
}

FlowTable parseFlowTable(const std::string& text,
                         const FlowTableOptions& options,
                         const std::string& sourceName)
{
  validateFlowTableOptions(options);
  const std::string source = sourceName.empty() ? std::string() : "'" + sourceName + "' ";

  // The lines to read, with their line numbers for messages; split on '\n'
  // as std::getline does (a last line without one counts, no line after a
  // final one).
  std::vector<std::pair<int, std::string>> lines;
  {
    std::string::size_type start = 0;
    for (int lineNumber = 1; start < text.size(); ++lineNumber) {
      const auto end = text.find('\n', start);
      const std::string line =
        text.substr(start, end == std::string::npos ? std::string::npos : end - start);
      start = end == std::string::npos ? text.size() : end + 1;
      std::string content = flowTableLineContent(line, lineNumber == 1);
      if (!content.empty()) {
        lines.emplace_back(lineNumber, std::move(content));
      }
    }
  }

  // Auto mode takes the separator from the first line that starts like a
  // number, so that a header such as "time flow, ml/s" cannot decide it.
  std::string sample = lines.empty() ? std::string() : lines.front().second;
  for (const auto& entry : lines) {
    if (looksLikeData(entry.second)) {
      sample = entry.second;
      break;
    }
  }
  const char delimiter = delimiterFor(options.delimiterMode, sample);
  const std::size_t timeColumn = static_cast<std::size_t>(options.timeColumn);
  const std::size_t flowColumn = static_cast<std::size_t>(options.flowColumn);
  const std::size_t neededColumns = std::max(timeColumn, flowColumn) + 1;

  // The file's unit to ml/s (= cm³/s).
  double factor = 1.0;
  switch (options.flowUnit) {
    case kFlowUnitCubicMetresPerSecond:
      factor = 1e6;
      break;
    case kFlowUnitLitresPerMinute:
      factor = 1000.0 / 60.0;
      break;
    case kFlowUnitNormalised:
      factor = options.meanFlow_ml_per_s;
      break;
    default:
      break;
  }

  FlowTable table;
  std::vector<double> values;
  for (std::size_t n = 0; n < lines.size(); ++n) {
    const int lineNumber = lines[n].first;
    const auto fields = splitFields(lines[n].second, delimiter);
    double value = 0.0;
    const bool anyNonNumeric =
      std::any_of(fields.begin(), fields.end(), [&](const std::string& field) {
        return !parseNumber(field, value);
      });
    double t = 0.0, q = 0.0;
    const bool numeric = fields.size() >= neededColumns && parseNumber(fields[timeColumn], t) &&
                         parseNumber(fields[flowColumn], q);
    if (n == 0 && !numeric && anyNonNumeric) {
      table.header = lines[n].second; // a header row: column names, not numbers
      continue;
    }
    std::ostringstream message;
    if (fields.size() < neededColumns) {
      message << source << "line " << lineNumber << " has " << fields.size()
              << " column(s); TimeColumn " << options.timeColumn << " or FlowColumn "
              << options.flowColumn << " is out of range (columns are counted from 0)";
      fail(message);
    }
    if (!numeric) {
      const std::size_t column = parseNumber(fields[timeColumn], value) ? flowColumn : timeColumn;
      message << source << "line " << lineNumber << ": '" << fields[column] << "' in column "
              << column << " is not a number";
      fail(message);
    }
    if (!std::isfinite(t) || !std::isfinite(q)) {
      message << source << "line " << lineNumber << ": NaN or infinite value (time " << t
              << ", flow " << q << ")";
      fail(message);
    }
    t *= options.timeScale;
    // Huge numbers can leave the range of doubles once scaled (1e305 ms at
    // TimeScale 1000, 1e303 m3/s in ml/s); the samples must stay finite.
    if (!std::isfinite(t) || !std::isfinite(q * factor)) {
      message << source << "line " << lineNumber << ": time " << t << " s or flow " << q * factor
              << " ml/s overflows once converted (TimeScale " << options.timeScale << ", factor "
              << factor << " to ml/s)";
      fail(message);
    }
    if (!table.time_s.empty() && !(t > table.time_s.back())) {
      message << source << "line " << lineNumber << ": time " << t
              << " s does not increase (previous sample at " << table.time_s.back()
              << " s); samples must be in strictly increasing time";
      fail(message);
    }
    table.time_s.push_back(t);
    values.push_back(q);
  }
  if (table.time_s.size() < 2) {
    std::ostringstream message;
    message << (source.empty() ? std::string("the text ") : source) << "has " << table.time_s.size()
            << " numeric row(s); a waveform needs at least 2";
    fail(message);
  }

  table.sourceMean = trapezoidMean(table.time_s, values);
  if (options.flowUnit == kFlowUnitNormalised && std::abs(table.sourceMean - 1.0) > 0.05) {
    std::ostringstream message;
    message << (source.empty() ? std::string() : source.substr(0, source.size() - 1) + ": ")
            << "the normalised values average " << table.sourceMean
            << ", not 1; the mean flow will be " << table.sourceMean * factor
            << " ml/s rather than MeanFlow " << options.meanFlow_ml_per_s << " ml/s";
    table.warning = message.str();
  }
  table.flow_ml_per_s.resize(values.size());
  std::transform(values.begin(), values.end(), table.flow_ml_per_s.begin(), [&](double v) {
    return v * factor;
  });
  table.meanFlow_ml_per_s = trapezoidMean(table.time_s, table.flow_ml_per_s);
  table.minimumFlow_ml_per_s =
    *std::min_element(table.flow_ml_per_s.begin(), table.flow_ml_per_s.end());
  table.maximumFlow_ml_per_s =
    *std::max_element(table.flow_ml_per_s.begin(), table.flow_ml_per_s.end());
  table.period_s = table.time_s.back() - table.time_s.front();
  return table;
}

} // namespace mrnav
