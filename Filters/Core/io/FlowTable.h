// The text of a flow-rate waveform file (a time column and a flow column)
// turned into samples in s and ml/s (= cm³/s, the MRNav flow unit). This is
// the parsing half of vtkMRNavFlowWaveformReader, kept free of VTK and of
// file I/O so that it can be unit-tested and fuzzed on its own.
//
// Waveform files come in many layouts and units: SimVascular's .flow (time s,
// flow cm³/s, whitespace), openBF's .dat (time s, flow m³/s), VaMPy's
// normalised Q/Q̄ files, spreadsheet CSVs with a header row:
//
// - Lines whose first non-blank character is '#' and blank lines are skipped,
//   as is everything from a '#' to the end of a line, and a UTF-8
//   byte-order mark at the start of the first line; so is the first
//   non-comment line when it is not numeric (a header row).
// - delimiterMode: Auto picks, from the first line that starts like a number,
//   ';' if present, else ',' if present, else runs of blanks and tabs; or one
//   of them explicitly. Blanks around comma or semicolon separated fields are
//   ignored; a trailing separator adds no empty column.
// - timeColumn and flowColumn (0-based) select the columns; other columns are
//   ignored. Time is multiplied by timeScale (e.g. 0.001 when the file is in
//   ms).
// - flowUnit: m³/s (×1e6), ml/s (×1), l/min (×1000/60), or normalised: the
//   file holds Q/Q̄ and flow = value × meanFlow_ml_per_s.
//
// Numbers are read with std::from_chars: locale-independent, unlike strtod or
// streams under a GUI's locale.
#pragma once

#include "NamedValues.h"

#include <string>
#include <vector>

namespace mrnav {

enum FlowTableDelimiter
{
  kFlowDelimiterAuto = 0,
  kFlowDelimiterWhitespace = 1,
  kFlowDelimiterComma = 2,
  kFlowDelimiterSemicolon = 3
};

enum FlowTableUnit
{
  kFlowUnitCubicMetresPerSecond = 0,
  kFlowUnitMillilitresPerSecond = 1, ///< = cm³/s, the output unit
  kFlowUnitLitresPerMinute = 2,
  kFlowUnitNormalised = 3 ///< Q/Q̄, scaled by meanFlow_ml_per_s
};

inline constexpr NamedValue<int> kFlowTableDelimiterNames[] = {
  { kFlowDelimiterAuto, "auto", "Auto" },
  { kFlowDelimiterWhitespace, "whitespace", "Whitespace" },
  { kFlowDelimiterComma, "comma", "Comma" },
  { kFlowDelimiterSemicolon, "semicolon", "Semicolon" },
};
inline constexpr NamedValue<int> kFlowTableUnitNames[] = {
  { kFlowUnitCubicMetresPerSecond, "m3/s", "m3/s" },
  { kFlowUnitMillilitresPerSecond, "ml/s", "ml/s" },
  { kFlowUnitLitresPerMinute, "l/min", "l/min" },
  { kFlowUnitNormalised, "normalised", "normalised" },
};

// Plain ints, as the reader's properties are: values outside the enums are
// reported, not undefined.
struct FlowTableOptions
{
  int delimiterMode = kFlowDelimiterAuto;
  int timeColumn = 0;
  int flowColumn = 1;
  int flowUnit = kFlowUnitMillilitresPerSecond;
  /// Mean flow a normalised waveform is scaled to (ml/s); used only then.
  double meanFlow_ml_per_s = 6.5;
  /// From the file's time unit to seconds.
  double timeScale = 1.0;
};

struct FlowTable
{
  std::vector<double> time_s;        ///< strictly increasing, at least 2
  std::vector<double> flow_ml_per_s; ///< one per time, finite
  /// The header row as the file has it (comment and blanks removed), or empty.
  std::string header;
  /// Trapezoid mean of the flow column in the file's own unit.
  double sourceMean = 0.0;
  /// Trapezoid mean of flow_ml_per_s over the samples.
  double meanFlow_ml_per_s = 0.0;
  double minimumFlow_ml_per_s = 0.0;
  double maximumFlow_ml_per_s = 0.0;
  /// Last time minus first time: the span of the samples (s).
  double period_s = 0.0;
  /// Set when the normalised values do not average 1 (within 5 %): the mean
  /// flow will differ from the one asked for. Empty otherwise.
  std::string warning;
};

/// "m3/s", "ml/s", "l/min", "normalised", or nullptr for an unknown unit.
const char* flowTableUnitName(int flowUnit);

/// Throws std::invalid_argument for an unknown unit or delimiter mode,
/// negative or equal columns, a non-positive or non-finite timeScale, and a
/// non-positive or non-finite meanFlow with the normalised unit.
void validateFlowTableOptions(const FlowTableOptions& options);

/// Parses the whole text of a waveform file. Throws std::invalid_argument
/// (after validateFlowTableOptions) for fewer than two numeric rows, a row
/// without the columns asked for, a non-numeric field after the header, NaN
/// or infinite values, and time that does not strictly increase. Messages name
/// the line at fault (counted from 1), prefixed by "'sourceName' " when
/// sourceName is not empty: "'inflow.flow' line 3: time 0.1 s does not
/// increase ...".
FlowTable parseFlowTable(const std::string& text,
                         const FlowTableOptions& options,
                         const std::string& sourceName = std::string());

/// A line as parseFlowTable reads it: without a byte-order mark (firstLine),
/// its comment and its surrounding blanks; empty when nothing is left.
std::string flowTableLineContent(const std::string& line, bool firstLine);

/// Whether a line's content holds at least two fields that are all numbers
/// (Auto delimiter): what a waveform file's data rows look like.
bool flowTableLineIsNumeric(const std::string& content);

} // namespace mrnav
