// IgtlScannerLink, the navigator's side of the link, as a scanner (or PLUS,
// or 3D Slicer) sees it: the navigator listening (--listen) or connecting,
// positions in (TRANSFORM, POSITION, RAS, device filter), gradients and
// statuses out, operator commands answered, bad commands refused with a FAIL.

#include "IgtlScannerLink.h"

#include <gtest/gtest.h>

#include <future>
#include <thread>

namespace {

using namespace mrnav;

// The next event of a kind, skipping nothing else within timeout_s.
std::optional<LinkEvent> nextEvent(ScannerLink& link, double timeout_s = 2.0)
{
  const double until = link.now_s() + timeout_s;
  while (link.now_s() < until) {
    if (std::optional<LinkEvent> e = link.receive(0.1))
      return e;
  }
  return std::nullopt;
}

std::optional<link::Received> nextMessage(link::Connection& c, double timeout_s = 2.0)
{
  const double until = link::wallClock_s() + timeout_s;
  while (link::wallClock_s() < until) {
    if (std::optional<link::Received> m = c.receive(0.1))
      return m;
  }
  return std::nullopt;
}

TEST(ScannerLink, ListeningNavigatorTakesAScannerThatConnects)
{
  // Find a free port, then listen on it as the navigator does with --listen.
  std::string error;
  int port = 0;
  {
    auto probe = link::Listener::listen("127.0.0.1", 0, &error);
    ASSERT_TRUE(probe) << error;
    port = probe->port();
  }
  IgtlLinkOptions options;
  options.port = port;
  options.listen = true;
  options.connectTimeout_s = 5.0;
  options.positionDevice = "Sphere";
  auto opened = std::async(std::launch::async, [&] {
    std::string why;
    auto l = IgtlScannerLink::open(options, &why);
    return std::make_pair(std::move(l), why);
  });
  std::unique_ptr<link::Connection> scanner;
  for (int attempt = 0; attempt < 50 && !scanner; ++attempt) {
    scanner = link::Connection::connect("127.0.0.1", port, 0.2, &error);
    if (!scanner)
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  ASSERT_TRUE(scanner) << error;
  auto [navigator, why] = opened.get();
  ASSERT_TRUE(navigator) << why;

  // Another device's position is not the sphere's; the sphere's arrives in m.
  ASSERT_TRUE(scanner->sendPosition("Needle", 10.0, Eigen::Vector3d(9, 9, 9)));
  ASSERT_TRUE(scanner->sendPosition("Sphere", 12.5, Eigen::Vector3d(1, -2, 30), false));
  std::optional<LinkEvent> e = nextEvent(*navigator);
  ASSERT_TRUE(e);
  ASSERT_EQ(e->kind, LinkEvent::Kind::Position);
  EXPECT_NEAR(e->position.measuredAt_s, 12.5, 1e-6);
  EXPECT_NEAR((e->position.position_m - Eigen::Vector3d(1e-3, -2e-3, 30e-3)).norm(), 0.0, 1e-9);
  EXPECT_GE(e->position.receivedAt_s, e->position.measuredAt_s);

  // Gradients out in mT/m, a status.
  ASSERT_TRUE(navigator->sendGradient(13.0, Eigen::Vector3d(0.001, -0.0355, 0.002)));
  std::optional<link::Received> g = nextMessage(*scanner);
  ASSERT_TRUE(g);
  EXPECT_EQ(g->kind, link::MessageKind::Gradient);
  EXPECT_EQ(g->deviceName, "Gradient");
  EXPECT_NEAR((g->gradient_mT_per_m - Eigen::Vector3d(1.0, -35.5, 2.0)).norm(), 0.0, 1e-12);
  ASSERT_TRUE(navigator->sendStatus(13.1, true, "stopped: abort", "the operator aborted"));
  std::optional<link::Received> st = nextMessage(*scanner);
  ASSERT_TRUE(st);
  EXPECT_EQ(st->kind, link::MessageKind::Status);
  EXPECT_EQ(st->statusCode, 2);
  EXPECT_NE(st->text.find("the operator aborted"), std::string::npos);

  // Commands: a good one comes through; a bad one is refused at once.
  ASSERT_TRUE(scanner->sendCommand("7", "SetTarget", { { "Position", "1.5,2,-3" } }));
  e = nextEvent(*navigator);
  ASSERT_TRUE(e);
  ASSERT_EQ(e->kind, LinkEvent::Kind::Command);
  EXPECT_EQ(e->command.action, OperatorAction::SetTarget);
  ASSERT_TRUE(e->command.target_m);
  EXPECT_NEAR((*e->command.target_m - Eigen::Vector3d(1.5e-3, 2e-3, -3e-3)).norm(), 0.0, 1e-12);
  ASSERT_TRUE(navigator->sendAck(e->command, true, "target at s = 3 mm"));
  std::optional<link::Received> ack = nextMessage(*scanner);
  ASSERT_TRUE(ack);
  EXPECT_EQ(ack->kind, link::MessageKind::Ack);
  EXPECT_EQ(ack->commandUid, "7");
  EXPECT_TRUE(ack->ackSuccess);

  ASSERT_TRUE(scanner->sendCommand("8", "Teleport"));
  e = nextEvent(*navigator);
  ASSERT_TRUE(e);
  EXPECT_EQ(e->kind, LinkEvent::Kind::Garbled);
  EXPECT_NE(e->detail.find("unknown command 'Teleport'"), std::string::npos);
  ack = nextMessage(*scanner);
  ASSERT_TRUE(ack);
  EXPECT_EQ(ack->commandUid, "8");
  EXPECT_FALSE(ack->ackSuccess);

  ASSERT_TRUE(scanner->sendCommand("9", "SetTarget"));
  e = nextEvent(*navigator);
  ASSERT_TRUE(e);
  EXPECT_EQ(e->kind, LinkEvent::Kind::Garbled);

  // The scanner leaves: one Disconnected event.
  scanner->close();
  e = nextEvent(*navigator);
  ASSERT_TRUE(e);
  EXPECT_EQ(e->kind, LinkEvent::Kind::Disconnected);
}

TEST(ScannerLink, RasPositionsAreTurnedIntoLps)
{
  std::string error;
  auto listener = link::Listener::listen("127.0.0.1", 0, &error);
  ASSERT_TRUE(listener) << error;
  IgtlLinkOptions options;
  options.port = listener->port();
  options.ras = true;
  auto opened = std::async(std::launch::async, [&] {
    std::string why;
    return IgtlScannerLink::open(options, &why);
  });
  std::unique_ptr<link::Connection> scanner = listener->accept(5.0);
  ASSERT_TRUE(scanner);
  std::unique_ptr<IgtlScannerLink> navigator = opened.get();
  ASSERT_TRUE(navigator);
  ASSERT_TRUE(scanner->sendPosition("Tracker", 1.0, Eigen::Vector3d(10, 20, 30)));
  std::optional<LinkEvent> e = nextEvent(*navigator);
  ASSERT_TRUE(e);
  ASSERT_EQ(e->kind, LinkEvent::Kind::Position);
  EXPECT_NEAR((e->position.position_m - Eigen::Vector3d(-10e-3, -20e-3, 30e-3)).norm(), 0.0, 1e-9);
}

TEST(ScannerLink, NoScannerIsAClearError)
{
  std::string error;
  int port = 0;
  {
    auto probe = link::Listener::listen("127.0.0.1", 0, &error);
    ASSERT_TRUE(probe) << error;
    port = probe->port();
  }
  IgtlLinkOptions options;
  options.port = port;
  options.connectTimeout_s = 0.5;
  EXPECT_FALSE(IgtlScannerLink::open(options, &error));
  EXPECT_NE(error.find("127.0.0.1"), std::string::npos) << error;
}

} // namespace
