// The physics step's fast path (DragKernel, SphereDynamics' RK4, the plant's
// carry) against what it replaced (issue 15, item 6):
//  - the drag kernel against dragPerUnitSlip_N_s_per_m: bit for bit for the
//    Paper and Stokes laws, within 4e-15 for Schiller–Naumann and the
//    finite-Re wall factor, expansions included;
//  - SphereDynamics::step against the RK4 as it was written before the
//    kernel (the public drag functions at every stage): bit for bit for the
//    Paper and Stokes laws, within 1e-12 over 20 000 steps otherwise;
//  - whole NavigationSimulator runs (constant, pulsatile Poiseuille,
//    Womersley, paper preset, wall contact, Stokes) against the numbers the
//    code before the kernel gave, within 1e-9 relative.
//
// The reference numbers of the runs were printed by this file compiled with
// -DMRNAV_CAPTURE_REFERENCE (then only the scenarios and a main that prints
// them) and linked with the core library of commit 5e09c50, before the
// kernel (8bc345a gives the same); a change elsewhere that moves these runs
// on purpose (the controller and its feed-forward, the tracker, the path's
// curvature at its ends) re-captures them with the current libraries the
// same way:
//   g++ -O2 -std=c++17 -DMRNAV_CAPTURE_REFERENCE $(for d in Filters/Core/*/;
//     do printf -- "-I%s " $d; done) -I/usr/include/eigen3
//     tests/core/test_physics_step_equivalence.cpp build/lib/libmrnav_core_{loop,
//     control,safety,physics,io,imaging,geometry,base}.a -lpthread
// (one command line), and its output replaces kReference's entries.

#include "ModelParameters.h"
#include "NavigationSimulator.h"
#include "PhysicalConstants.h"

#include <Eigen/Core>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

namespace {

using namespace mrnav;

// ---------------------------------------------------------------------------
// Scenarios (also compiled for the capture).

PathInterpolant curvedTaperedPath()
{
  // 80 mm in 3D, radius 2.5 ± 0.6 mm: the drag radius changes at every step.
  std::vector<Eigen::Vector3d> points;
  std::vector<double> radii;
  for (int i = 0; i <= 80; ++i) {
    const double s = i * 1e-3;
    points.emplace_back(s, 4e-3 * std::sin(s / 8e-3), 2e-3 * std::cos(s / 13e-3));
    radii.push_back(2.5e-3 + 0.6e-3 * std::sin(s / 11e-3));
  }
  return PathInterpolant(points, radii);
}

PathInterpolant arc(double length_m, double radius_m)
{
  // A 20 mm bend radius in the x–z plane, constant lumen radius.
  const double bend = 20e-3;
  const int nodes = std::max(2, static_cast<int>(std::ceil(length_m / 0.5e-3)) + 1);
  std::vector<Eigen::Vector3d> points;
  std::vector<double> radii;
  for (int i = 0; i < nodes; ++i) {
    const double angle = length_m / bend * i / (nodes - 1);
    points.emplace_back(bend * std::sin(angle), 0.0, bend * (1.0 - std::cos(angle)));
    radii.push_back(radius_m);
  }
  return PathInterpolant(points, radii);
}

struct Scenario
{
  std::string name;
  PathInterpolant path;
  ModelParameters parameters;
  NavigationOptions options;
};

std::vector<Scenario> scenarios()
{
  std::vector<Scenario> list;
  const PathInterpolant tapered = curvedTaperedPath();
  const auto add = [&](const std::string& name,
                       const PathInterpolant& path,
                       Preset preset,
                       const auto& configure) {
    Scenario s{ name, path, makeModelParameters(preset), NavigationOptions{} };
    // The code before had no convective term (test_convective_acceleration.cpp).
    s.parameters.convectiveAcceleration = false;
    s.options.safetyMargin_m = 0.1e-3;
    s.options.timeLimit_s = 4.0;
    configure(s.parameters, s.options);
    list.push_back(std::move(s));
  };
  // Constant Poiseuille flow, Schiller–Naumann with the wall factor.
  add("physical-constant", tapered, Preset::Physical, [](ModelParameters&, NavigationOptions&) {});
  // The paper preset (Cd 0.47, no wall effect, no gravity) on a constant
  // radius arc: the bench's scenario.
  add("paper-constant",
      arc(30e-3, 3.1e-3),
      Preset::Paper,
      [](ModelParameters&, NavigationOptions&) {});
  // Pulsatile Poiseuille flow.
  add("physical-pulsatile", tapered, Preset::Physical, [](ModelParameters&, NavigationOptions& o) {
    o.flow.waveform = FlowWaveform::normal();
  });
  add("paper-pulsatile", tapered, Preset::Paper, [](ModelParameters&, NavigationOptions& o) {
    o.flow.waveform = FlowWaveform::normal();
  });
  // Womersley's profile (Bessel tables), against the travel on a constant
  // radius (the plant's carried expansion) and along it on the taper.
  add("physical-womersley",
      arc(30e-3, 3.1e-3),
      Preset::Physical,
      [](ModelParameters&, NavigationOptions& o) {
        o.flow.waveform = FlowWaveform::normal(1e-6);
        o.flow.profile = RadialProfileKind::Womersley;
        o.flow.direction = FlowDirection::AgainstTravel;
      });
  add("paper-womersley", tapered, Preset::Paper, [](ModelParameters&, NavigationOptions& o) {
    o.flow.waveform = FlowWaveform::high();
    o.flow.profile = RadialProfileKind::Womersley;
  });
  // Wall contact: a narrow corridor, tracking noise, a high waveform.
  add(
    "physical-wall-contact", tapered, Preset::Physical, [](ModelParameters&, NavigationOptions& o) {
      o.corridorRadius_m = [](double s) { return 1.2e-3 + 0.3e-3 * std::cos(s / 9e-3); };
      o.flow.waveform = FlowWaveform::high();
      o.tracking.noise_m = 0.2e-3;
      o.tracking.seed = 3;
    });
  // Stokes drag with the Haberman–Sayre factor, an offset start, latency.
  add("stokes-offset", tapered, Preset::Physical, [](ModelParameters& p, NavigationOptions& o) {
    p.drag.law = DragLaw::Stokes;
    o.flow.waveform = FlowWaveform::normal();
    o.initialOffset_m = Eigen::Vector3d(0.0, 0.8e-3, 0.0);
    o.tracking.latency_s = 0.0234;
  });
  return list;
}

// What is compared of a run.
struct RunRecord
{
  long physicsSteps, controllerUpdates, wallContacts, corridorViolations, reachedTarget;
  double maxDeviation, rmsDeviation, finalAbscissa;
  double midPosition[3], midVelocity[3], finalPosition[3], finalVelocity[3];
};

RunRecord record(const Scenario& scenario)
{
  const NavigationResult result =
    NavigationSimulator(scenario.path, scenario.parameters, scenario.options).run();
  const NavigationSummary& m = result.summary;
  RunRecord r{};
  r.physicsSteps = static_cast<long>(m.physicsSteps);
  r.controllerUpdates = static_cast<long>(m.controllerUpdates);
  r.wallContacts = m.wallContacts;
  r.corridorViolations = m.corridorViolations;
  r.reachedTarget = m.reachedTarget;
  r.maxDeviation = m.maxDeviation_m;
  r.rmsDeviation = m.rmsDeviation_m;
  r.finalAbscissa = m.finalAbscissa_m;
  const NavigationSample& mid = result.samples[result.samples.size() / 2];
  const TrajectoryPoint& last = result.trajectory.back(); // the final state
  for (int i = 0; i < 3; ++i) {
    r.midPosition[i] = mid.position_m[i];
    r.midVelocity[i] = mid.velocity_m_per_s[i];
    r.finalPosition[i] = last.position_m[i];
    r.finalVelocity[i] = last.velocity_m_per_s[i];
  }
  return r;
}

} // namespace

#ifdef MRNAV_CAPTURE_REFERENCE

int main()
{
  const auto vector = [](const double* v) { std::printf("{ %a, %a, %a }", v[0], v[1], v[2]); };
  for (const Scenario& s : scenarios()) {
    const RunRecord r = record(s);
    std::printf("  { \"%s\",\n    { %ld, %ld, %ld, %ld, %ld, %a, %a, %a,\n      ",
                s.name.c_str(),
                r.physicsSteps,
                r.controllerUpdates,
                r.wallContacts,
                r.corridorViolations,
                r.reachedTarget,
                r.maxDeviation,
                r.rmsDeviation,
                r.finalAbscissa);
    vector(r.midPosition);
    std::printf(",\n      ");
    vector(r.midVelocity);
    std::printf(",\n      ");
    vector(r.finalPosition);
    std::printf(",\n      ");
    vector(r.finalVelocity);
    std::printf(" } },\n");
  }
}

#else

#include "Drag.h"
#include "Forces.h"
#include "SphereDynamics.h"

#include <gtest/gtest.h>

#include <functional>
#include <stdexcept>

namespace {

// ---------------------------------------------------------------------------
// The drag kernel.

DragModel dragModel(DragLaw law, bool wallEffect)
{
  DragModel model = DragModel::fromParameters(makeModelParameters(Preset::Physical));
  model.law = law;
  model.wallEffect = wallEffect;
  return model;
}

// Slips from 1e-9 to 5 m/s (Re up to about 900 and, for the Newton branch,
// beyond 1000 at 5.5 m/s and more) and vessel radii from λ = 0.89 to no wall.
std::vector<double> slips()
{
  std::vector<double> s{ 0.0 };
  for (double v = 1e-9; v < 8.0; v *= 1.37)
    s.push_back(v);
  return s;
}
const std::vector<double> kVessels{ kNoWall, 50e-3, 6e-3, 3.1e-3, 1e-3, 0.6e-3, 0.4e-3, 0.337e-3 };

double relative(double a, double b)
{
  return a == b ? 0.0 : std::abs(a - b) / std::max(std::abs(a), std::abs(b));
}

TEST(PhysicsStepEquivalence, DragKernelIsTheDragLaw)
{
  for (DragLaw law : { DragLaw::Paper, DragLaw::Stokes, DragLaw::SchillerNaumann }) {
    for (bool wall : { false, true }) {
      const DragModel model = dragModel(law, wall);
      const DragKernel kernel(model);
      // Bit for bit where no power or exponential is involved.
      const bool exact = law == DragLaw::Stokes || (law == DragLaw::Paper && !wall);
      for (double vessel : kVessels) {
        const DragKernel::WallTerms terms = kernel.wallTerms(vessel);
        EXPECT_EQ(terms.lag, flowLagFactor(model, vessel));
        for (double slip : slips()) {
          const double expected = dragPerUnitSlip_N_s_per_m(model, slip, vessel);
          const double k = kernel.perUnitSlip(slip * slip, terms);
          if (exact) {
            ASSERT_EQ(k, expected) << int(law) << " " << wall << " " << vessel << " " << slip;
          } else {
            ASSERT_LT(relative(k, expected), 4e-15)
              << int(law) << " " << wall << " " << vessel << " " << slip;
          }
        }
      }
    }
  }
}

TEST(PhysicsStepEquivalence, DragExpansionsHoldWithinTheirRange)
{
  for (DragLaw law : { DragLaw::Paper, DragLaw::SchillerNaumann }) {
    const DragModel model = dragModel(law, true);
    const DragKernel kernel(model);
    for (double vessel : kVessels) {
      const DragKernel::WallTerms terms = kernel.wallTerms(vessel);
      for (double slip : slips()) {
        DragKernel::Expansion expansion;
        const double y1 = slip * slip;
        EXPECT_EQ(kernel.perUnitSlip(y1, terms, expansion), kernel.perUnitSlip(y1, terms));
        // Usable wherever k needs a power or an exponential, but at w = 0
        // and near Schiller–Naumann's end at Re = 1000.
        const bool transcendental = law == DragLaw::SchillerNaumann || terms.wallFactor;
        const double reynolds = reynoldsNumber(model, slip);
        EXPECT_EQ(expansion.usable,
                  transcendental && slip > 0.0 && (law == DragLaw::Paper || reynolds < 990.0))
          << slip << " " << vessel;
        for (double d : { -1e-2, -3e-3, -1e-4, -1e-7, 0.0, 2e-6, 5e-4, 4e-3, 1e-2, 2e-2, -0.5 }) {
          const double y = y1 * (1.0 + d);
          const double k = kernel.perUnitSlipNear(y, terms, expansion);
          const double exact = dragPerUnitSlip_N_s_per_m(model, std::sqrt(y), vessel);
          ASSERT_LT(relative(k, exact), 4e-15)
            << int(law) << " " << vessel << " " << slip << " " << d;
          if (std::abs(d) > DragKernel::kMaxExpansionStep) {
            EXPECT_EQ(k, kernel.perUnitSlip(y, terms)); // computed there
          }
        }
      }
    }
  }
}

TEST(PhysicsStepEquivalence, DragKernelRejectsWhatTheDragLawRejects)
{
  const DragModel model = dragModel(DragLaw::SchillerNaumann, true);
  const DragKernel kernel(model);
  for (double vessel : { 0.0, -1e-3, 0.2e-3, std::nan("") }) {
    EXPECT_THROW(kernel.wallTerms(vessel), std::invalid_argument) << vessel;
    EXPECT_THROW(dragPerUnitSlip_N_s_per_m(model, 0.01, vessel), std::invalid_argument);
  }
  const DragKernel::WallTerms terms = kernel.wallTerms(3e-3);
  try {
    kernel.perUnitSlip(std::nan(""), terms);
    FAIL() << "a NaN slip is accepted";
  } catch (const std::invalid_argument& error) {
    EXPECT_EQ(std::string(error.what()).rfind("slipSpeed_m_per_s must be non-negative", 0), 0u);
  }
  DragKernel::Expansion expansion;
  EXPECT_THROW(kernel.perUnitSlip(std::nan(""), terms, expansion), std::invalid_argument);
  kernel.perUnitSlip(1e-4, terms, expansion);
  EXPECT_THROW(kernel.perUnitSlipNear(std::nan(""), terms, expansion), std::invalid_argument);
}

// ---------------------------------------------------------------------------
// The step, against the RK4 as it was written before the kernel.

class ReferenceDynamics
{
public:
  explicit ReferenceDynamics(const ModelParameters& p)
    : drag_(DragModel::fromParameters(p)), gravity_(netGravityForce_N(p))
  {
    moment_ = p.sphere.moment_A_m2();
    const double displaced = p.blood.density_kg_per_m3 * p.sphere.volume_m3();
    const double addedMassCoefficient = p.addedMass ? 0.5 : 0.0;
    const double inertial = p.sphere.mass_kg() + addedMassCoefficient * displaced;
    fluid_ = (1.0 + addedMassCoefficient) * displaced;
    inverse_ = 1.0 / inertial;
  }

  Eigen::Vector3d acceleration(const Eigen::Vector3d& v,
                               const Eigen::Vector3d& g,
                               const LocalFlow& flow) const
  {
    const Eigen::Vector3d force =
      moment_ * g +
      dragForce_N(drag_,
                  v - flowLagFactor(drag_, flow.vesselRadius_m) * flow.bloodVelocity_m_per_s,
                  flow.vesselRadius_m) +
      gravity_ + fluid_ * flow.bloodAcceleration_m_per_s2;
    return inverse_ * force;
  }

  template<class FlowAt>
  SphereState step(const SphereState& state,
                   const Eigen::Vector3d& g,
                   const FlowAt& flowAt,
                   double dt) const
  {
    const double half = 0.5 * dt;
    const Eigen::Vector3d& x0 = state.position_m;
    const Eigen::Vector3d& v0 = state.velocity_m_per_s;
    const double t0 = state.time_s;
    const Eigen::Vector3d a1 = acceleration(v0, g, flowAt(x0, t0));
    const Eigen::Vector3d x2 = x0 + half * v0;
    const Eigen::Vector3d v2 = v0 + half * a1;
    const Eigen::Vector3d a2 = acceleration(v2, g, flowAt(x2, t0 + half));
    const Eigen::Vector3d x3 = x0 + half * v2;
    const Eigen::Vector3d v3 = v0 + half * a2;
    const Eigen::Vector3d a3 = acceleration(v3, g, flowAt(x3, t0 + half));
    const Eigen::Vector3d x4 = x0 + dt * v3;
    const Eigen::Vector3d v4 = v0 + dt * a3;
    const Eigen::Vector3d a4 = acceleration(v4, g, flowAt(x4, t0 + dt));
    SphereState next;
    next.position_m = x0 + dt / 6.0 * (v0 + 2.0 * v2 + 2.0 * v3 + v4);
    next.velocity_m_per_s = v0 + dt / 6.0 * (a1 + 2.0 * a2 + 2.0 * a3 + a4);
    next.time_s = t0 + dt;
    return next;
  }

private:
  DragModel drag_;
  Eigen::Vector3d gravity_;
  double moment_ = 0.0, fluid_ = 0.0, inverse_ = 0.0;
};

// The gradient a controller would hold, switching every few hundred steps.
Eigen::Vector3d gradientAt(int i)
{
  return Eigen::Vector3d(
    -1e-3 + 2e-3 * ((i / 1000) % 3), -35.5e-3 + 1e-3 * ((i / 1700) % 2), 1e-3 * ((i / 2300) % 2));
}

// Pulsating blood in a tube along x, narrowing with x (the stages of one
// step see different radii and so different wall terms).
LocalFlow pulsatingFlowAt(const Eigen::Vector3d& x, double t)
{
  LocalFlow flow;
  flow.vesselRadius_m = 0.5e-3 + 2e-3 / (1.0 + 40.0 * std::abs(x.x()));
  const double rho2 =
    std::min(1.0, (x.y() * x.y() + x.z() * x.z()) / (flow.vesselRadius_m * flow.vesselRadius_m));
  const double profile = 0.066 * (1.0 - rho2);
  flow.bloodVelocity_m_per_s = Eigen::Vector3d(profile * (1.0 + 0.5 * std::sin(7.0 * t)), 0.0, 0.0);
  flow.bloodAcceleration_m_per_s2 = Eigen::Vector3d(profile * 3.5 * std::cos(7.0 * t), 0.0, 0.0);
  return flow;
}

LocalFlow uniformFlowAt(double t)
{
  LocalFlow flow;
  flow.bloodVelocity_m_per_s = Eigen::Vector3d(0.066 * (1.0 + 0.5 * std::sin(7.0 * t)), 0.01, 0.0);
  flow.bloodAcceleration_m_per_s2 = Eigen::Vector3d(0.066 * 3.5 * std::cos(7.0 * t), 0.0, 0.0);
  flow.vesselRadius_m = 3.1e-3;
  return flow;
}

std::vector<std::pair<std::string, ModelParameters>> models()
{
  std::vector<std::pair<std::string, ModelParameters>> list;
  list.emplace_back("paper", makeModelParameters(Preset::Paper));
  list.emplace_back("physical", makeModelParameters(Preset::Physical));
  ModelParameters p = makeModelParameters(Preset::Physical);
  p.drag.law = DragLaw::Stokes;
  list.emplace_back("stokes", p);
  p.drag.wallEffect = false;
  list.emplace_back("stokes without wall", p);
  p = makeModelParameters(Preset::Physical);
  p.drag.wallEffect = false;
  list.emplace_back("schiller-naumann without wall", p);
  p = makeModelParameters(Preset::Paper);
  p.drag.wallEffect = true;
  list.emplace_back("paper law with wall", p);
  for (auto& [name, parameters] : list)
    parameters.convectiveAcceleration = false; // as in scenarios()
  return list;
}

bool bitForBit(const ModelParameters& p)
{
  return p.drag.law == DragLaw::Stokes || (p.drag.law == DragLaw::Paper && !p.drag.wallEffect);
}

double vectorRelative(const Eigen::Vector3d& a, const Eigen::Vector3d& b)
{
  return a == b ? 0.0 : (a - b).norm() / std::max(a.norm(), b.norm());
}

TEST(PhysicsStepEquivalence, StepIsTheTextbookRungeKutta)
{
  constexpr int kSteps = 20000;
  constexpr double dt = 1e-4;
  for (const auto& [name, p] : models()) {
    const SphereDynamics dynamics(p);
    const ReferenceDynamics reference(p);
    const FlowField field = pulsatingFlowAt;
    SphereState a, b, c, d, e, r, q;
    a.velocity_m_per_s = Eigen::Vector3d(0.01, 0.0, 0.0);
    b = c = d = e = r = q = a;
    SphereDynamics::Carry carryUniform, carryInstants;
    double worst = 0.0;
    for (int i = 0; i < kSteps; ++i) {
      const Eigen::Vector3d g = gradientAt(i);
      // A flow field (the stages' positions matter, radius and all).
      r = reference.step(r, g, field, dt);
      a = dynamics.step(a, g, field, dt);
      // A uniform flow, by value, with and without a carry.
      const LocalFlow uniform = uniformFlowAt(q.time_s);
      q = reference.step(
        q, g, [&](const Eigen::Vector3d&, double) { return uniform; }, dt);
      b = dynamics.step(b, g, uniform, dt);
      c = dynamics.step(c, g, uniform, dt, carryUniform);
      // Flow at three instants (the plant's pulsatile steps).
      const auto instants = [](const Eigen::Vector3d&, double t) { return uniformFlowAt(t); };
      const double t0 = d.time_s;
      d = dynamics.step(d,
                        g,
                        uniformFlowAt(t0),
                        uniformFlowAt(t0 + 0.5 * dt),
                        uniformFlowAt(t0 + dt),
                        dt,
                        carryInstants);
      e = dynamics.step(e, g, instants, dt);
      if (bitForBit(p)) {
        ASSERT_EQ(a.position_m, r.position_m) << name << " step " << i;
        ASSERT_EQ(a.velocity_m_per_s, r.velocity_m_per_s) << name << " step " << i;
        ASSERT_EQ(b.position_m, q.position_m) << name << " step " << i;
        ASSERT_EQ(b.velocity_m_per_s, q.velocity_m_per_s) << name << " step " << i;
        ASSERT_EQ(c.velocity_m_per_s, q.velocity_m_per_s) << name << " step " << i;
        ASSERT_EQ(d.velocity_m_per_s, e.velocity_m_per_s) << name << " step " << i;
      }
      for (const auto& [x, y] : { std::pair(&a, &r), std::pair(&b, &q), std::pair(&c, &q) }) {
        worst = std::max({ worst,
                           vectorRelative(x->position_m, y->position_m),
                           vectorRelative(x->velocity_m_per_s, y->velocity_m_per_s) });
      }
      worst = std::max(worst, vectorRelative(d.velocity_m_per_s, e.velocity_m_per_s));
    }
    EXPECT_LT(worst, 1e-12) << name;
    EXPECT_GT(a.position_m.x(), 0.0) << name; // it moved
  }
}

// ---------------------------------------------------------------------------
// Whole runs, against the numbers of the code before the kernel.

struct Reference
{
  const char* name;
  RunRecord run;
};

// Printed by the capture (see the file comment) at commit 5e09c50.
const Reference kReference[] = {
  { "physical-constant",
    { 40000,
      40,
      0,
      0,
      0,
      0x1.eabb461be19d8p-10,
      0x1.3829ae12de1f9p-11,
      0x1.ef4260c6638abp-6,
      { 0x1.c4dd238e3e434p-7, 0x1.fdc28f37b55ecp-9, 0x1.01ceeaee158bbp-10 },
      { 0x1.7965f7b8c7ef3p-8, -0x1.0073290981f1dp-10, -0x1.b3826fd42f27p-11 },
      { 0x1.cd57eeeb2873dp-6, -0x1.9925dae87d032p-10, -0x1.24fd9227693aap-10 },
      { 0x1.1c7b9eee09c3bp-7, -0x1.e29f6ecfce1f3p-9, -0x1.08ae1fff4cef5p-10 } } },
  { "paper-constant",
    { 40000,
      40,
      0,
      0,
      0,
      0x1.94e82a2ed0c03p-13,
      0x1.4471a431e1eb9p-13,
      0x1.158a42b14590cp-6,
      { 0x1.0abd047975ep-7, 0x0p+0, 0x1.964b0cfc631aep-10 },
      { 0x1.0411d400f9a6ep-8, 0x0p+0, 0x1.cfe7fdb30c0d9p-10 },
      { 0x1.efc7e4c519af4p-7, 0x0p+0, 0x1.b258309b543b7p-8 },
      { 0x1.758ccc733ce42p-9, 0x0p+0, 0x1.b09b6376ba731p-9 } } },
  { "physical-pulsatile",
    { 40000,
      40,
      24,
      2,
      0,
      0x1.4915749ce1dcap-9,
      0x1.b0a3a8a659d7dp-11,
      0x1.f0db2dddbfdd8p-6,
      { 0x1.c0dbdfac4e099p-7, 0x1.c44bc94f296c1p-9, 0x1.f9f1fd872223p-11 },
      { -0x1.e11f1f22de6fcp-9, 0x1.70fd1d047a25ap-11, 0x1.51500980a2684p-11 },
      { 0x1.ce7c9cef09dc7p-6, -0x1.af669cd58737cp-10, -0x1.23487d3b47433p-10 },
      { 0x1.49b5388f66b5ep-8, -0x1.0a74a2492ee97p-9, -0x1.37aea1b3c482cp-11 } } },
  { "paper-pulsatile",
    { 40000,
      40,
      0,
      0,
      0,
      0x1.0358fad8f74fap-11,
      0x1.afeb7d51687b8p-13,
      0x1.2af7c94f3997bp-6,
      { 0x1.3e5b5b16ebee1p-7, 0x1.b6c3c36082eep-9, 0x1.68a0ac5c74971p-10 },
      { -0x1.5a40375102d0fp-8, -0x1.8f110e55d3037p-9, 0x1.2722d9557f768p-12 },
      { 0x1.1b53a3e57542dp-6, 0x1.98eab2ddc6318p-9, 0x1.e3f210e03375bp-12 },
      { 0x1.8db8d17201ce4p-9, -0x1.01759b3fe29bap-11, -0x1.a619557f8ff16p-12 } } },
  { "physical-womersley",
    { 40000,
      40,
      0,
      0,
      0,
      0x1.26ad275d700eep-12,
      0x1.73977c4c96365p-14,
      0x1.b56a3fee7ad11p-6,
      { 0x1.90c3e98f4b078p-7, 0x0p+0, 0x1.1e31284c06ffbp-8 },
      { 0x1.830c962b093f6p-7, 0x0p+0, 0x1.def158295de82p-8 },
      { 0x1.3e1b9532bccbap-6, 0x0p+0, 0x1.f66c00ef0688bp-7 },
      { 0x1.91def0e2c8bdcp-9, 0x0p+0, 0x1.358e48ed8bf2ep-7 } } },
  { "paper-womersley",
    { 40000,
      40,
      0,
      0,
      0,
      0x1.613d8ee1b455ap-12,
      0x1.7454021d74306p-13,
      0x1.44c8f50f30ffbp-6,
      { 0x1.5aac19f34aeafp-7, 0x1.ee16546c08c1dp-9, 0x1.66c54c0184df2p-10 },
      { 0x1.6c681ccdfcb93p-10, 0x1.375c669a4427bp-13, -0x1.5ce59c68d9d97p-13 },
      { 0x1.32ae684ff7887p-6, 0x1.4a05de9ebf2ecp-9, 0x1.d7b4c6dd228acp-13 },
      { 0x1.92b76010d07d5p-10, -0x1.265fe09295764p-11, -0x1.0768ed817c687p-12 } } },
  { "physical-wall-contact",
    { 40000,
      40,
      33,
      2,
      0,
      0x1.3063112e9aee3p-9,
      0x1.9f3be3cd6d103p-11,
      0x1.f6aea6e91d8f2p-6,
      { 0x1.d548e71377eb6p-7, 0x1.0258986c7816ap-8, 0x1.0b3ca0a9d9059p-10 },
      { 0x1.482f318f148bcp-9, 0x1.fa3b9252c51b7p-14, -0x1.444335da53ef7p-10 },
      { 0x1.d52da5cbf8b38p-6, -0x1.a5d9ec434d5dbp-10, -0x1.279d6c33124c3p-10 },
      { 0x1.4bcc2062a33f4p-8, -0x1.30f34acffd2d2p-8, 0x1.2d3fc3e6bd26dp-10 } } },
  { "stokes-offset",
    { 40000,
      40,
      15,
      1,
      0,
      0x1.2af5b3a063abdp-9,
      0x1.521323d8b581p-11,
      0x1.eaf86f3aee355p-6,
      { 0x1.bdbfa01509096p-7, 0x1.ac356a388c31bp-9, 0x1.f627898a0e479p-11 },
      { -0x1.78350c6fef174p-8, 0x1.17577d16e97b4p-11, 0x1.b6203c5cd8a8dp-11 },
      { 0x1.c98722bc0671fp-6, -0x1.7c2aae7c88502p-10, -0x1.1777c918e5f1cp-10 },
      { 0x1.8155c044d2dd5p-8, -0x1.4576af2420c7ap-9, -0x1.824f64eb377a2p-11 } } },
};

void expectNear(double value, double reference, const char* what, const std::string& name)
{
  EXPECT_LE(relative(value, reference), 1e-9)
    << name << ": " << what << " " << value << " vs " << reference;
}

void expectNear(const double* value,
                const double* reference,
                const char* what,
                const std::string& name)
{
  const Eigen::Vector3d a(value[0], value[1], value[2]),
    b(reference[0], reference[1], reference[2]);
  EXPECT_LE(vectorRelative(a, b), 1e-9)
    << name << ": " << what << " " << a.transpose() << " vs " << b.transpose();
}

TEST(PhysicsStepEquivalence, RunsAreThoseOfTheCodeBefore)
{
  const std::vector<Scenario> list = scenarios();
  ASSERT_EQ(list.size(), std::size(kReference));
  for (std::size_t i = 0; i < list.size(); ++i) {
    const Scenario& s = list[i];
    const RunRecord& ref = kReference[i].run;
    ASSERT_EQ(s.name, kReference[i].name);
    const RunRecord r = record(s);
    EXPECT_EQ(r.physicsSteps, ref.physicsSteps) << s.name;
    EXPECT_EQ(r.controllerUpdates, ref.controllerUpdates) << s.name;
    EXPECT_EQ(r.wallContacts, ref.wallContacts) << s.name;
    EXPECT_EQ(r.corridorViolations, ref.corridorViolations) << s.name;
    EXPECT_EQ(r.reachedTarget, ref.reachedTarget) << s.name;
    expectNear(r.maxDeviation, ref.maxDeviation, "max deviation", s.name);
    expectNear(r.rmsDeviation, ref.rmsDeviation, "RMS deviation", s.name);
    expectNear(r.finalAbscissa, ref.finalAbscissa, "final abscissa", s.name);
    expectNear(r.midPosition, ref.midPosition, "position at the middle sample", s.name);
    expectNear(r.midVelocity, ref.midVelocity, "velocity at the middle sample", s.name);
    expectNear(r.finalPosition, ref.finalPosition, "final position", s.name);
    expectNear(r.finalVelocity, ref.finalVelocity, "final velocity", s.name);
  }
}

} // namespace

#endif
