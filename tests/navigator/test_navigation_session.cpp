// NavigationSession: the one place that sets up and tears down a flight on
// the wall clock (scanner, link, monitor, interrupts, run, drain, report),
// as mrnav-navigator --demo and navigate --plan use it.

#include "NavigationSession.h"
#include "StraightScenario.h"

#include "NavigationSimulator.h"

#include <gtest/gtest.h>
#include <json/json.h>

#include <atomic>
#include <chrono>
#include <csignal>
#include <memory>
#include <sstream>
#include <thread>

namespace {

using namespace mrnav;

Json::Value parsed(const std::string& text)
{
  Json::Value root;
  std::istringstream stream(text);
  std::string errors;
  EXPECT_TRUE(Json::parseFromStream(Json::CharReaderBuilder(), stream, &root, &errors)) << errors;
  return root;
}

std::atomic<int> hostSignals{ 0 };
extern "C" void hostHandler(int)
{
  hostSignals.fetch_add(1);
}

TEST(NavigationSession, ReportsTheKalmanFiltersOutliersAndConsistency)
{
  const PathInterpolant path = mrnav_test::straightScenarioVessel();
  NavigationOptions o = mrnav_test::straightScenarioOptions();
  o.tracking.filter = TrackingFilter::Kalman;
  o.tracking.noise_m = 0.1e-3;
  const NavigationModel model(path, makeModelParameters(Preset::Physical), o);
  NavigationSessionOptions session;
  session.builtInScanner = true;
  session.say = [](const std::string&) {};
  const NavigationSessionResult flown = NavigationSession(model, session).run();
  ASSERT_TRUE(flown.error.empty()) << flown.error;
  EXPECT_EQ(flown.report.stoppedReason, TerminationReason::ReachedTarget) << flown.report.message;
  const Json::Value json = parsed(flown.json);
  EXPECT_EQ(json["tracking_filter"].asString(), "kalman");
  ASSERT_TRUE(json.isMember("rejected_positions")) << flown.json;
  EXPECT_EQ(json["rejected_positions"].asInt64(), flown.report.rejectedPositions);
  // Gaussian noise of the size the filter assumes: no outliers, and innovations
  // of the size it expects (the mean of chi-square 3; cautious along the flow).
  EXPECT_EQ(flown.report.rejectedPositions, 0);
  ASSERT_TRUE(json["mean_innovation_squared"].isDouble()) << flown.json;
  EXPECT_GT(json["mean_innovation_squared"].asDouble(), 0.5);
  EXPECT_LT(json["mean_innovation_squared"].asDouble(), 6.0);

  // Without the filter: none counted, and no statistic.
  const NavigationModel plain(
    path, makeModelParameters(Preset::Physical), mrnav_test::straightScenarioOptions());
  const NavigationSessionResult none = NavigationSession(plain, session).run();
  ASSERT_TRUE(none.error.empty()) << none.error;
  const Json::Value noneJson = parsed(none.json);
  ASSERT_TRUE(noneJson.isMember("rejected_positions")) << none.json;
  EXPECT_EQ(noneJson["rejected_positions"].asInt64(), 0);
  ASSERT_TRUE(noneJson.isMember("mean_innovation_squared")) << none.json;
  EXPECT_TRUE(noneJson["mean_innovation_squared"].isNull());
}

TEST(NavigationSession, FliesTheBuiltInScannerToTheTargetAndReportsIt)
{
  const PathInterpolant path = mrnav_test::straightScenarioVessel();
  const NavigationModel model(
    path, makeModelParameters(Preset::Physical), mrnav_test::straightScenarioOptions());
  NavigationSessionOptions session;
  session.builtInScanner = true;
  std::vector<std::string> said;
  session.laps = 2;
  session.say = [&](const std::string& line) { said.push_back(line); };
  const NavigationSessionResult flown = NavigationSession(model, session).run();
  ASSERT_TRUE(flown.error.empty()) << flown.error;
  EXPECT_EQ(flown.report.stoppedReason, TerminationReason::ReachedTarget) << flown.report.message;
  EXPECT_EQ(flown.exitStatus, 0);
  EXPECT_FALSE(flown.coilsLeftOn);
  ASSERT_TRUE(flown.scanner.has_value());
  // Known (a straight vessel without noise: the offline run stays on the line).
  EXPECT_GE(flown.offlineMaxDeviation_m, 0.0);
  EXPECT_LT(flown.offlineMaxDeviation_m, 0.1e-3);
  EXPECT_EQ(said.size(), 2u); // one line per lap
  const Json::Value json = parsed(flown.json);
  EXPECT_EQ(json["stopped_reason"].asString(), "reached-target");
  EXPECT_EQ(json["exit_status"].asInt(), 0);
  EXPECT_NEAR(json["offline_max_deviation_mm"].asDouble(), flown.offlineMaxDeviation_m * 1e3, 1e-6);
  // Two laps are reported as one: every update of both.
  EXPECT_GT(json["updates"].asInt(), 2 * 10);
}

TEST(NavigationSession, ANavigationWithNoScannerSaysWhyAndFliesNothing)
{
  const PathInterpolant path = mrnav_test::straightScenarioVessel();
  const NavigationModel model(
    path, makeModelParameters(Preset::Physical), mrnav_test::straightScenarioOptions());
  NavigationSessionOptions session;
  session.link.port = 1; // nobody listens there
  session.link.connectTimeout_s = 0.3;
  const NavigationSessionResult flown = NavigationSession(model, session).run();
  EXPECT_NE(flown.error.find("the scanner link"), std::string::npos) << flown.error;
  EXPECT_EQ(flown.exitStatus, 2);
  EXPECT_TRUE(flown.json.empty());
}

TEST(NavigationSession, CtrlCAbortsTheFlightAndTheHostsHandlerIsBackAfterwards)
{
  struct sigaction host = {}, before = {};
  host.sa_handler = hostHandler;
  sigaction(SIGINT, &host, &before);

  const PathInterpolant path = mrnav_test::straightScenarioVessel();
  NavigationOptions slow = mrnav_test::straightScenarioOptions();
  slow.flow.waveform = FlowWaveform::constant(0.0);
  const NavigationModel model(path, makeModelParameters(Preset::Physical), slow);
  NavigationSessionOptions session;
  session.builtInScanner = true;
  std::thread operatorAbort([] {
    std::this_thread::sleep_for(std::chrono::milliseconds(600));
    std::raise(SIGINT);
  });
  const NavigationSessionResult flown = NavigationSession(model, session).run();
  operatorAbort.join();
  ASSERT_TRUE(flown.error.empty()) << flown.error;
  EXPECT_EQ(flown.report.stoppedReason, TerminationReason::Abort) << flown.report.message;
  EXPECT_EQ(flown.exitStatus, 1);
  EXPECT_FALSE(flown.coilsLeftOn);  // the gradients ramped to zero
  EXPECT_EQ(hostSignals.load(), 0); // the session's handler took it

  struct sigaction now = {};
  sigaction(SIGINT, nullptr, &now);
  EXPECT_EQ(now.sa_handler, &hostHandler);
  std::raise(SIGINT);
  EXPECT_EQ(hostSignals.load(), 1);
  sigaction(SIGINT, &before, nullptr);
}

} // namespace
