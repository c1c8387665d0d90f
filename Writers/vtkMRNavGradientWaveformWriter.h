/**
 * @class vtkMRNavGradientWaveformWriter
 * @brief Exports the coil waveform of MRNav Gradient Waveform as CSV or as a
 * Pulseq 1.4.1 sequence, behind a safety interlock.
 *
 * Input: a table with time_s and gx_mT_per_m, gy_mT_per_m, gz_mT_per_m, the
 * breakpoints of a piecewise-linear waveform on the gradient raster (output 0
 * of vtkMRNavGradientWaveform). Where it does not start or end at zero, it
 * is ramped from and to zero at the slew limit: that is what is exported.
 *
 * The format follows the file name: ".seq" is Pulseq (amplitudes in Hz/m,
 * one block per linear piece, extended-trapezoid gradient events, MD5
 * signature), anything else CSV (time_s and the three amplitudes in mT/m,
 * one row per breakpoint, linear in between).
 *
 * Interlock: before writing, the exported waveform is checked against this
 * writer's limits: G_max per axis, the slew limit per axis and PNS by the
 * IEC hyperbolic law in the chosen mode. If any is exceeded, nothing is
 * written, the error lists every violation, and Write returns 0 — unless
 * OverrideSafetyInterlock is on, in which case the file is written and, in
 * Pulseq, the override and the violations are recorded in [DEFINITIONS].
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

  /// G_max per axis [mT/m].
  vtkSetMacro(MaximumGradient, double);
  vtkGetMacro(MaximumGradient, double);
  /// Slew limit per axis [T/m/s]; also the rate of the ramps to and from zero.
  vtkSetMacro(MaximumSlewRate, double);
  vtkGetMacro(MaximumSlewRate, double);
  /// 0: normal mode (80 % of the PNS threshold), 1: first-level mode (100 %).
  vtkSetClampMacro(PnsMode, int, 0, 1);
  vtkGetMacro(PnsMode, int);
  /// Distance from isocentre at which dB/dt is evaluated [m].
  vtkSetMacro(EvaluationRadius, double);
  vtkGetMacro(EvaluationRadius, double);
  /// Hyperbolic-law rheobase [T/s] and chronaxie [s].
  vtkSetMacro(PnsRheobase, double);
  vtkGetMacro(PnsRheobase, double);
  vtkSetMacro(PnsChronaxie, double);
  vtkGetMacro(PnsChronaxie, double);
  /// Gradient and block-duration raster of the sequence [s].
  vtkSetMacro(RasterTime, double);
  vtkGetMacro(RasterTime, double);
  /// Writes a waveform that breaks the limits (recorded in the Pulseq file).
  vtkSetMacro(OverrideSafetyInterlock, bool);
  vtkGetMacro(OverrideSafetyInterlock, bool);
  vtkBooleanMacro(OverrideSafetyInterlock, bool);

  /// The violations the last Write found (empty when within the limits).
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
  double MaximumGradient = 40.0;
  double MaximumSlewRate = 200.0;
  int PnsMode = 0;
  double EvaluationRadius = 0.5;
  double PnsRheobase = 20.0;
  double PnsChronaxie = 0.36e-3;
  double RasterTime = 10e-6;
  bool OverrideSafetyInterlock = false;
  std::vector<std::string> Violations;
  std::string LastErrorMessage;
};

#endif
