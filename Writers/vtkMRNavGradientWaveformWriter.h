/**
 * @class vtkMRNavGradientWaveformWriter
 * @brief Exports the coil waveform of MRNav Gradient Waveform as CSV or as a
 * Pulseq 1.4.1 sequence, behind a safety interlock.
 *
 * Input: a table with time_s and gx_mT_per_m, gy_mT_per_m, gz_mT_per_m, the
 * breakpoints of a piecewise-linear waveform on the gradient raster (output 0
 * of vtkMRNavGradientWaveform), whose field data carries the scanner's
 * limits (Limit.*) and the simulated run's outcome (ReachedTarget,
 * CorridorViolations, SaturatedCommands, Termination), as that filter
 * records them. Where the waveform does not start or end at zero, it is
 * ramped from and to zero as the coils would: that is what is exported.
 *
 * The format follows the file name: ".seq" is Pulseq (amplitudes in Hz/m,
 * one block per linear piece, extended-trapezoid gradient events, MD5
 * signature), anything else CSV (time_s and the three amplitudes in mT/m,
 * one row per breakpoint, linear in between, then the constant columns
 * frame ("scanner") and patient_position).
 *
 * The amplitudes are the scanner's gradient axes (Pulseq's x, y, z), as MRNav
 * Gradient Waveform makes them from the patient position it records: the
 * Pulseq file's [DEFINITIONS] say so (PatientPosition, e.g. HFS, and
 * MRNavGradientFrame, e.g. "scanner x, y, z (HFS: L, P, S)"), as do the
 * CSV's last two columns. A table without PatientPosition is taken as HFS.
 *
 * Interlock: before writing, the exported waveform and the run are judged
 * by the core's one safety verdict (mrnav::judgeSafety) with the limits the
 * waveform filter used: G_max, slew and the moving-window RMS per axis,
 * both nerve-stimulation models, corridor exits, clamped commands and
 * reaching the target. If the
 * plan is not safe, nothing is written, the error lists every reason, and
 * Write returns 0 — unless OverrideSafetyInterlock is on, in which case the
 * file is written and, in Pulseq, the override and the reasons are
 * recorded in [DEFINITIONS]. A table without the limits is refused.
 * Files are written under a temporary name and renamed when complete.
 */
#ifndef vtkMRNavGradientWaveformWriter_h
#define vtkMRNavGradientWaveformWriter_h

#include "MRNavWritersModule.h"
#include "vtkWriter.h"

#include <string>
#include <vector>

class MRNAVWRITERS_EXPORT vtkMRNavGradientWaveformWriter : public vtkWriter
{
public:
  static vtkMRNavGradientWaveformWriter* New();
  vtkTypeMacro(vtkMRNavGradientWaveformWriter, vtkWriter);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  vtkSetStdStringFromCharMacro(FileName);
  vtkGetCharFromStdStringMacro(FileName);

  /// Writes a plan that is not safe (the reasons are recorded in the Pulseq file).
  vtkSetMacro(OverrideSafetyInterlock, bool);
  vtkGetMacro(OverrideSafetyInterlock, bool);
  vtkBooleanMacro(OverrideSafetyInterlock, bool);

  /// Why the last Write found the plan unsafe (empty when it is safe).
  const std::vector<std::string>& GetViolations() const { return this->Violations; }
  /// Whether the last Write was refused by the interlock (and wrote nothing).
  int GetRefusedBySafetyInterlock() const
  {
    return !this->Violations.empty() && !this->OverrideSafetyInterlock;
  }
  const char* GetLastErrorMessage() const { return this->LastErrorMessage.c_str(); }

protected:
  vtkMRNavGradientWaveformWriter();
  ~vtkMRNavGradientWaveformWriter() override = default;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  void WriteData() override;

private:
  vtkMRNavGradientWaveformWriter(const vtkMRNavGradientWaveformWriter&) = delete;
  void operator=(const vtkMRNavGradientWaveformWriter&) = delete;

  void Fail(const std::string& message);

  std::string FileName;
  bool OverrideSafetyInterlock = false;
  std::vector<std::string> Violations;
  std::string LastErrorMessage;
};

#endif
