// Presets exactly as PHYSICS.md defines them, validation and name parsing.

#include "ModelParameters.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

using namespace mrnav;

TEST(ModelParameters, DefaultsAreThePhysicalPreset)
{
  const ModelParameters p;
  EXPECT_EQ(p.preset, Preset::Physical);
  EXPECT_EQ(p.sphere.radius_m, 0.3e-3);
  EXPECT_EQ(p.sphere.magnetisation_A_per_m, 1.9496e6);
  EXPECT_EQ(p.sphere.density_kg_per_m3, 8120.0);
  EXPECT_EQ(p.blood.viscosity_Pa_s, 3.5e-3);
  EXPECT_EQ(p.scanner.maxGradient_T_per_m, 40e-3);
  EXPECT_EQ(p.scanner.maxSlewRate_T_per_m_per_s, 200.0);
  EXPECT_EQ(p.scanner.pnsMode, PnsMode::Normal);
  EXPECT_EQ(p.scanner.dbdtEvaluationRadius_m, 0.5);
  EXPECT_EQ(p.scanner.pnsRheobase_T_per_s, 20.0);
  EXPECT_EQ(p.scanner.pnsChronaxie_s, 0.36e-3);
  EXPECT_EQ(p.gains.kp, 2.0);
  EXPECT_EQ(p.gains.ki, 1.0);
  EXPECT_EQ(p.gains.kd, 0.01);
  EXPECT_EQ(p.gains.positionWeight_per_s, 0.7);
  EXPECT_EQ(p.timing.samplePeriod_s, 0.1);
  EXPECT_EQ(p.timing.gradientUpdatePeriod_s, 0.1);
  EXPECT_EQ(p.timing.integrationStep_s, 1e-4);
  EXPECT_TRUE(p.gravity.acceleration_m_per_s2.isApprox(Eigen::Vector3d(0.0, 9.80665, 0.0)));
  EXPECT_NO_THROW(p.validate());
}

TEST(ModelParameters, PaperPreset)
{
  const ModelParameters p = makeModelParameters(Preset::Paper);
  EXPECT_EQ(p.preset, Preset::Paper);
  EXPECT_EQ(p.drag.law, DragLaw::Paper);
  EXPECT_EQ(p.drag.paperDragCoefficient, 0.47);
  EXPECT_EQ(p.blood.density_kg_per_m3, 1025.0);
  EXPECT_FALSE(p.gravity.enabled);
  EXPECT_FALSE(p.drag.wallEffect);
  EXPECT_EQ(p.setpoint.form, SetpointForm::PaperAdditive);
  EXPECT_NO_THROW(p.validate());
}

TEST(ModelParameters, PhysicalPreset)
{
  const ModelParameters p = makeModelParameters(Preset::Physical);
  EXPECT_EQ(p.preset, Preset::Physical);
  EXPECT_EQ(p.drag.law, DragLaw::SchillerNaumann);
  EXPECT_EQ(p.blood.density_kg_per_m3, 1060.0);
  EXPECT_TRUE(p.gravity.enabled);
  EXPECT_TRUE(p.drag.wallEffect);
  EXPECT_EQ(p.setpoint.form, SetpointForm::ProductCapped);
  EXPECT_NO_THROW(p.validate());
}

TEST(ModelParameters, PresetsShareSphereScannerGainsAndTiming)
{
  const ModelParameters a = makeModelParameters(Preset::Paper);
  const ModelParameters b = makeModelParameters(Preset::Physical);
  EXPECT_EQ(a.sphere.radius_m, b.sphere.radius_m);
  EXPECT_EQ(a.scanner.maxGradient_T_per_m, b.scanner.maxGradient_T_per_m);
  EXPECT_EQ(a.gains.kp, b.gains.kp);
  EXPECT_EQ(a.timing.integrationStep_s, b.timing.integrationStep_s);
}

TEST(ModelParameters, ValidateNamesTheBadParameter)
{
  const auto expectRejected = [](auto mutate, const char* name) {
    ModelParameters p;
    mutate(p);
    try {
      p.validate();
      ADD_FAILURE() << name << " was accepted";
    } catch (const std::invalid_argument& error) {
      EXPECT_NE(std::string(error.what()).find(name), std::string::npos) << error.what();
    }
  };
  expectRejected([](ModelParameters& p) { p.sphere.radius_m = -0.3e-3; }, "sphere.radius_m");
  expectRejected([](ModelParameters& p) { p.sphere.radius_m = std::nan(""); }, "sphere.radius_m");
  expectRejected([](ModelParameters& p) { p.blood.viscosity_Pa_s = 0.0; }, "blood.viscosity_Pa_s");
  expectRejected([](ModelParameters& p) { p.scanner.maxGradient_T_per_m = 0.0; },
                 "scanner.maxGradient_T_per_m");
  expectRejected([](ModelParameters& p) { p.scanner.pnsChronaxie_s = -1.0; },
                 "scanner.pnsChronaxie_s");
  expectRejected([](ModelParameters& p) { p.gains.kp = -2.0; }, "gains.kp");
  expectRejected([](ModelParameters& p) { p.setpoint.curvatureScale_per_m = 0.0; },
                 "setpoint.curvatureScale_per_m");
  expectRejected([](ModelParameters& p) { p.timing.samplePeriod_s = 0.0; },
                 "timing.samplePeriod_s");
  expectRejected([](ModelParameters& p) { p.timing.integrationStep_s = 1.0; },
                 "timing.integrationStep_s");
  expectRejected([](ModelParameters& p) { p.gravity.acceleration_m_per_s2.x() = INFINITY; },
                 "gravity.acceleration_m_per_s2");
}

TEST(ModelParameters, NamesRoundTrip)
{
  for (Preset preset : { Preset::Paper, Preset::Physical })
    EXPECT_EQ(parsePreset(presetName(preset)), preset);
  EXPECT_EQ(parsePreset("paper"), Preset::Paper);
  EXPECT_EQ(parsePreset("physical"), Preset::Physical);
  EXPECT_THROW(parsePreset("Paper "), std::invalid_argument);

  EXPECT_EQ(parseDragLaw("paper"), DragLaw::Paper);
  EXPECT_EQ(parseDragLaw("stokes"), DragLaw::Stokes);
  EXPECT_EQ(parseDragLaw("schiller-naumann"), DragLaw::SchillerNaumann);
  for (DragLaw law : { DragLaw::Paper, DragLaw::Stokes, DragLaw::SchillerNaumann })
    EXPECT_EQ(parseDragLaw(dragLawName(law)), law);
  EXPECT_THROW(parseDragLaw("newton"), std::invalid_argument);

  for (SetpointForm f : { SetpointForm::PaperAdditive, SetpointForm::ProductCapped })
    EXPECT_EQ(parseSetpointForm(setpointFormName(f)), f);
  for (PnsMode m : { PnsMode::Normal, PnsMode::FirstLevel })
    EXPECT_EQ(parsePnsMode(pnsModeName(m)), m);
  EXPECT_THROW(parsePnsMode("second-level"), std::invalid_argument);
}
