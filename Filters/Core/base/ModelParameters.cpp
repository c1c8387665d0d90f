#include "ModelParameters.h"

#include "ParameterChecks.h"
#include "RunText.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace mrnav {

double SphereParameters::volume_m3() const
{
  return 4.0 / 3.0 * constants::pi * radius_m * radius_m * radius_m;
}

double SphereParameters::effectiveMagnetisation_A_per_m() const
{
  return std::min(magnetisation_A_per_m, 3.0 * b0_T / constants::vacuumPermeability_H_per_m);
}

double SphereParameters::moment_A_m2() const
{
  return effectiveMagnetisation_A_per_m() * volume_m3();
}

double ModelParameters::propulsionMoment_A_m2() const
{
  return operation.dutyCycle * sphere.moment_A_m2();
}

double SphereParameters::mass_kg() const
{
  return density_kg_per_m3 * volume_m3();
}

void ModelParameters::validate() const
{
  requirePositive(sphere.radius_m, "sphere.radius_m");
  requirePositive(sphere.magnetisation_A_per_m, "sphere.magnetisation_A_per_m");
  requirePositive(sphere.density_kg_per_m3, "sphere.density_kg_per_m3");
  requirePositive(sphere.b0_T, "sphere.b0_T");

  requirePositive(blood.density_kg_per_m3, "blood.density_kg_per_m3");
  requirePositive(blood.viscosity_Pa_s, "blood.viscosity_Pa_s");

  requirePositive(drag.paperDragCoefficient, "drag.paperDragCoefficient");
  if (drag.wallFriction && !(*drag.wallFriction >= 0.0 && *drag.wallFriction <= 2.0)) {
    throw std::invalid_argument("drag.wallFriction must be in [0, 2], got " +
                                text::general(*drag.wallFriction));
  }

  requirePositive(scanner.maxGradient_T_per_m, "scanner.maxGradient_T_per_m");
  requirePositive(scanner.maxSlewRate_T_per_m_per_s, "scanner.maxSlewRate_T_per_m_per_s");
  requirePositive(scanner.dbdtEvaluationRadius_m, "scanner.dbdtEvaluationRadius_m");
  requirePositive(scanner.pnsRheobase_T_per_s, "scanner.pnsRheobase_T_per_s");
  requirePositive(scanner.pnsChronaxie_s, "scanner.pnsChronaxie_s");
  requirePositive(scanner.maxRmsFraction, "scanner.maxRmsFraction");
  requirePositive(scanner.rmsWindow_s, "scanner.rmsWindow_s");
  requirePositive(operation.dutyCycle, "operation.dutyCycle");
  if (operation.dutyCycle > 1.0) {
    throw std::invalid_argument("operation.dutyCycle must be in (0, 1], got " +
                                std::to_string(operation.dutyCycle));
  }
  requirePositive(operation.interleavePeriod_s, "operation.interleavePeriod_s");
  if (!std::isfinite(operation.gradientNonlinearity) || operation.gradientNonlinearity <= -1.0 ||
      operation.gradientNonlinearity > 1.0) {
    throw std::invalid_argument("operation.gradientNonlinearity must be in (-1, 1], got " +
                                text::general(operation.gradientNonlinearity));
  }
  if (!operation.isocentre_m.allFinite()) {
    throw std::invalid_argument("operation.isocentre_m must be finite");
  }
  requireNonNegative(operation.minImagingFraction, "operation.minImagingFraction");
  if (operation.minImagingFraction >= 1.0) {
    throw std::invalid_argument("operation.minImagingFraction must be below 1, got " +
                                text::general(operation.minImagingFraction));
  }
  if (operation.interleaved()) {
    if (operation.dutyCycle > 1.0 - operation.minImagingFraction + 1e-12) {
      throw std::invalid_argument("operation.dutyCycle " + text::general(operation.dutyCycle) +
                                  " leaves less than the minimum imaging fraction " +
                                  text::general(operation.minImagingFraction) +
                                  " of each interleave period to image in (at most " +
                                  text::general(1.0 - operation.minImagingFraction) +
                                  "; 1 = continuous propulsion with external tracking)");
    }
    const double periods = timing.gradientUpdatePeriod_s / operation.interleavePeriod_s;
    if (std::abs(periods - std::round(periods)) > 1e-6 * periods || std::round(periods) < 1.0) {
      throw std::invalid_argument("timing.gradientUpdatePeriod_s " +
                                  text::general(timing.gradientUpdatePeriod_s) +
                                  " s is not a whole number of interleave periods (" +
                                  text::general(operation.interleavePeriod_s) +
                                  " s): the gradients change at the start of a propulsion window");
    }
  }

  requireNonNegative(gains.kp, "gains.kp");
  requireNonNegative(gains.ki, "gains.ki");
  requireNonNegative(gains.kd, "gains.kd");
  requireNonNegative(gains.positionWeight_per_s, "gains.positionWeight_per_s");

  requireNonNegative(setpoint.baseSpeed_m_per_s, "setpoint.baseSpeed_m_per_s");
  requirePositive(setpoint.curvatureScale_per_m, "setpoint.curvatureScale_per_m");
  requirePositive(setpoint.clearanceScale_m, "setpoint.clearanceScale_m");
  requireNonNegative(setpoint.additiveRadiusSpeed_m_per_s, "setpoint.additiveRadiusSpeed_m_per_s");

  requirePositive(timing.samplePeriod_s, "timing.samplePeriod_s");
  requirePositive(timing.gradientUpdatePeriod_s, "timing.gradientUpdatePeriod_s");
  requirePositive(timing.integrationStep_s, "timing.integrationStep_s");
  if (timing.integrationStep_s > timing.gradientUpdatePeriod_s ||
      timing.integrationStep_s > timing.samplePeriod_s) {
    throw std::invalid_argument("timing.integrationStep_s must not exceed timing.samplePeriod_s or "
                                "timing.gradientUpdatePeriod_s");
  }

  if (!gravity.acceleration_m_per_s2.allFinite()) {
    throw std::invalid_argument("gravity.acceleration_m_per_s2 must be finite");
  }
}

ModelParameters makeModelParameters(Preset preset)
{
  ModelParameters parameters; // the defaults are the physical preset
  parameters.preset = preset;
  if (preset == Preset::Paper) {
    // The paper prints 1.025 kg/m³, a slip for 1.025 g/cm³.
    parameters.blood.density_kg_per_m3 = 1025.0;
    parameters.drag.law = DragLaw::Paper;
    parameters.drag.paperDragCoefficient = 0.47;
    parameters.drag.wallEffect = false;
    parameters.gravity.enabled = false;
    parameters.convectiveAcceleration = false;
    parameters.setpoint.form = SetpointForm::PaperAdditive;
    parameters.gains.design = GainDesign::Printed;
  }
  return parameters;
}

Preset parsePreset(const std::string& name)
{
  return parseNamed(kPresetNames, name, "preset");
}

std::string presetName(Preset preset)
{
  return namedEntry(kPresetNames, preset, "preset").name;
}

DragLaw parseDragLaw(const std::string& name)
{
  return parseNamed(kDragLawNames, name, "drag law");
}

std::string dragLawName(DragLaw law)
{
  return namedEntry(kDragLawNames, law, "drag law").name;
}

SetpointForm parseSetpointForm(const std::string& name)
{
  return parseNamed(kSetpointFormNames, name, "setpoint form");
}

std::string setpointFormName(SetpointForm form)
{
  return namedEntry(kSetpointFormNames, form, "setpoint form").name;
}

PnsMode parsePnsMode(const std::string& name)
{
  return parseNamed(kPnsModeNames, name, "PNS mode");
}

std::string pnsModeName(PnsMode mode)
{
  return namedEntry(kPnsModeNames, mode, "PNS mode").name;
}

GainDesign parseGainDesign(const std::string& name)
{
  return parseNamed(kGainDesignNames, name, "gain design");
}

std::string gainDesignName(GainDesign design)
{
  return namedEntry(kGainDesignNames, design, "gain design").name;
}

} // namespace mrnav
