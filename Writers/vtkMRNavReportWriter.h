/**
 * @class vtkMRNavReportWriter
 * @brief Writes the plan's report.json (the schema of CLI.md) from output 0
 * of MRNav Gradient Waveform.
 *
 * That table's field data carries all the report needs: the run's summary,
 * path figures and "Parameter.<key>" values from MRNav Trajectory
 * Simulator, and the waveform's assessment, "Limit.<key>" values and cues
 * ("Cue.severity", "Cue.kind", "Cue.from_mm", "Cue.to_mm", "Cue.message").
 * A run that did not reach its target adds an error cue and makes the plan
 * infeasible.
 *
 * "gradients" holds the scanner frame's figures ("frame": "scanner",
 * "patient_position"), the moving-window RMS ("max_rms_mT_per_m" per axis,
 * "max_rms_norm_mT_per_m", "rms_window_s" as used, "rms_over_whole_run").
 * "suggestions" lists the changes that the simulator tried, from the field
 * arrays SuggestionParameter, SuggestionValue, SuggestionUnit,
 * SuggestionFeasible and SuggestionNote (one tuple per suggestion), each as
 * { "parameter", "value", "unit", "verdict_then": "safe" | "unsafe",
 * "note" }; an empty list when there are none.
 *
 * Scripts may add what the pipeline cannot know (the image file, the seeds,
 * the stage timings) as JSON objects: InputsJson is merged into "inputs"
 * (its keys win), TimingJson becomes "timing_ms". The file is written under a
 * temporary name and renamed when complete.
 */
#ifndef vtkMRNavReportWriter_h
#define vtkMRNavReportWriter_h

#include "MRNavWritersModule.h"
#include "vtkWriter.h"

#include <string>

class MRNAVWRITERS_EXPORT vtkMRNavReportWriter : public vtkWriter
{
public:
  static vtkMRNavReportWriter* New();
  vtkTypeMacro(vtkMRNavReportWriter, vtkWriter);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  vtkSetStdStringFromCharMacro(FileName);
  vtkGetCharFromStdStringMacro(FileName);
  /// A JSON object merged into "inputs"; empty for none.
  vtkSetStdStringFromCharMacro(InputsJson);
  vtkGetCharFromStdStringMacro(InputsJson);
  /// A JSON object of stage timings in ms, written as "timing_ms".
  vtkSetStdStringFromCharMacro(TimingJson);
  vtkGetCharFromStdStringMacro(TimingJson);

  const char* GetLastErrorMessage() const { return this->LastErrorMessage.c_str(); }

protected:
  vtkMRNavReportWriter();
  ~vtkMRNavReportWriter() override = default;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  void WriteData() override;

private:
  vtkMRNavReportWriter(const vtkMRNavReportWriter&) = delete;
  void operator=(const vtkMRNavReportWriter&) = delete;

  void Fail(const std::string& message);

  std::string FileName;
  std::string InputsJson;
  std::string TimingJson;
  std::string LastErrorMessage;
};

#endif
