/**
 * @class vtkMRNavFlowWaveformReader
 * @brief Reads a flow-rate waveform (a time column and a flow column) from a
 * delimited text file into a vtkTable with columns "Time" (s) and "Flow"
 * (ml/s = cm³/s, the MRNav flow unit).
 *
 * Waveform files come in many layouts and units: SimVascular's .flow (time s,
 * flow cm³/s, whitespace), openBF's .dat (time s, flow m³/s), VaMPy's
 * normalised Q/Q̄ files, spreadsheet CSVs with a header row. The reader takes
 * the layout and the unit as properties and converts once:
 *
 * - Lines whose first non-blank character is '#' and blank lines are skipped;
 *   so is the first non-comment line when it is not numeric (a header row).
 * - DelimiterMode: Auto picks, from the first data line, ';' if present, else
 *   ',' if present, else runs of blanks and tabs; or one of them explicitly.
 *   Blanks around comma or semicolon separated fields are ignored.
 * - TimeColumn and FlowColumn (0-based, default 0 and 1) select the columns;
 *   other columns are ignored. Time is multiplied by TimeScale (e.g. 0.001
 *   when the file is in ms).
 * - FlowUnit: m³/s (×1e6), ml/s = cm³/s (×1), l/min (×1000/60), or
 *   normalised: the file holds Q/Q̄ and Flow = value × MeanFlow (ml/s).
 *
 * Field data records what was read: FileName, SourceFlowUnit (a string),
 * NumberOfSamples, Period (last − first time, s), MeanFlow (trapezoid mean over
 * the samples, ml/s), MinimumFlow, MaximumFlow (ml/s) and SourceMeanValue (the
 * trapezoid mean of the flow column as it is in the file, in its own unit).
 *
 * Errors (vtkErrorMacro, RequestData fails, the output table is empty): no
 * file name or a file that cannot be opened, fewer than two numeric rows, a
 * non-numeric field after the header, NaN or infinite values, time that does
 * not strictly increase, a column index negative or beyond a row's columns,
 * TimeColumn equal to FlowColumn, a non-positive TimeScale, an unknown
 * FlowUnit or DelimiterMode, and a non-positive MeanFlow with the normalised
 * unit. Each message names the file, and the line where one is at fault.
 */
#ifndef vtkMRNavFlowWaveformReader_h
#define vtkMRNavFlowWaveformReader_h

#include "MRNavReadersModule.h"
#include "vtkTableAlgorithm.h"

#include <string>

class MRNAVREADERS_EXPORT vtkMRNavFlowWaveformReader : public vtkTableAlgorithm
{
public:
  static vtkMRNavFlowWaveformReader* New();
  vtkTypeMacro(vtkMRNavFlowWaveformReader, vtkTableAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// The enumerations' values, names and labels, a line
  /// "Property<TAB>value<TAB>name<TAB>label" per entry (NamedValues.h).
  const char* GetEnumerationTable() const { return this->EnumerationTable.c_str(); }

  enum DelimiterModes
  {
    DELIMITER_AUTO = 0,
    DELIMITER_WHITESPACE = 1,
    DELIMITER_COMMA = 2,
    DELIMITER_SEMICOLON = 3
  };

  enum FlowUnits
  {
    FLOW_M3_PER_S = 0,
    FLOW_ML_PER_S = 1, ///< = cm³/s, the MRNav output unit
    FLOW_L_PER_MIN = 2,
    FLOW_NORMALISED = 3 ///< Q/Q̄, scaled by MeanFlow
  };

  vtkSetStdStringFromCharMacro(FileName);
  vtkGetCharFromStdStringMacro(FileName);

  /// How fields are separated (DelimiterModes); default DELIMITER_AUTO.
  vtkSetMacro(DelimiterMode, int);
  vtkGetMacro(DelimiterMode, int);

  /// 0-based index of the time column; default 0.
  vtkSetMacro(TimeColumn, int);
  vtkGetMacro(TimeColumn, int);

  /// 0-based index of the flow column; default 1.
  vtkSetMacro(FlowColumn, int);
  vtkGetMacro(FlowColumn, int);

  /// Unit of the flow column (FlowUnits); default FLOW_ML_PER_S.
  vtkSetMacro(FlowUnit, int);
  vtkGetMacro(FlowUnit, int);

  /// Mean flow (ml/s) that a normalised waveform is scaled to; used only with
  /// FLOW_NORMALISED. Default 6.5 ml/s (a common carotid artery).
  vtkSetMacro(MeanFlow, double);
  vtkGetMacro(MeanFlow, double);

  /// Factor from the file's time unit to seconds; default 1 (0.001 for ms).
  vtkSetMacro(TimeScale, double);
  vtkGetMacro(TimeScale, double);

  /// 1 when the file opens and one of its first lines holds at least two
  /// numbers (comments and a header row aside).
  static int CanReadFile(const char* fileName);

  /// A short name of a FlowUnits value ("m3/s", "ml/s", "l/min",
  /// "normalised"), or nullptr for an unknown value.
  static const char* GetFlowUnitName(int unit);

  /// Why the last read failed, naming the line at fault where there is one;
  /// empty after a successful read.
  const char* GetLastErrorMessage() const { return this->LastErrorMessage.c_str(); }

protected:
  vtkMRNavFlowWaveformReader();
  ~vtkMRNavFlowWaveformReader() override;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

private:
  vtkMRNavFlowWaveformReader(const vtkMRNavFlowWaveformReader&) = delete;
  void operator=(const vtkMRNavFlowWaveformReader&) = delete;

  int Fail(const std::string& message);

  std::string FileName;
  std::string LastErrorMessage;
  // Set by the constructor from the core's FlowTableOptions.
  int DelimiterMode;
  int TimeColumn;
  int FlowColumn;
  int FlowUnit;
  double MeanFlow;
  double TimeScale;
  std::string EnumerationTable;
};

#endif
