// The OpenIGTLink link over loopback: round trips of every message kind the
// navigator uses, broken and hostile streams, closing from either side and
// from another thread, timeouts, back-off. 127.0.0.1 (and 127.0.0.2 for the
// bind check) only, ephemeral ports, every wait bounded.

#include "IgtlLink.h"

#include <igtlTransformMessage.h>
#include <igtl_header.h>
#include <igtl_util.h>

#include <gtest/gtest.h>

#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <iostream>
#include <random>
#include <thread>
#include <vector>

namespace {

using namespace mrnav::link;
using Bytes = std::vector<std::uint8_t>;

double steady_s()
{
  using namespace std::chrono;
  return duration<double>(steady_clock::now().time_since_epoch()).count();
}

struct Pair
{
  std::unique_ptr<Listener> listener;
  std::unique_ptr<Connection> client, server;
};

Pair makePair()
{
  Pair p;
  std::string error;
  p.listener = Listener::listen("127.0.0.1", 0, &error);
  EXPECT_TRUE(p.listener) << error;
  if (!p.listener)
    return p;
  p.client = Connection::connect("127.0.0.1", p.listener->port(), 2.0, &error);
  EXPECT_TRUE(p.client) << error;
  p.server = p.listener->accept(2.0);
  EXPECT_TRUE(p.server);
  return p;
}

// A plain TCP client, for bytes the link would never send.
struct RawClient
{
  int fd = -1;
  explicit RawClient(int port)
  {
    fd = ::socket(AF_INET, SOCK_STREAM, 0);
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_port = htons(std::uint16_t(port));
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    if (::connect(fd, reinterpret_cast<sockaddr*>(&a), sizeof a) != 0) {
      ::close(fd);
      fd = -1;
    }
  }
  ~RawClient() { closeNow(); }
  void closeNow()
  {
    if (fd >= 0)
      ::close(fd);
    fd = -1;
  }
  bool send(const Bytes& b) const
  {
    std::size_t sent = 0;
    while (sent < b.size()) {
      ssize_t n = ::send(fd, b.data() + sent, b.size() - sent, MSG_NOSIGNAL);
      if (n <= 0)
        return false;
      sent += std::size_t(n);
    }
    return true;
  }
  // Exactly n bytes within timeout_s, or what came.
  Bytes receive(std::size_t n, double timeout_s) const
  {
    Bytes out;
    const double end = steady_s() + timeout_s;
    while (out.size() < n && steady_s() < end) {
      pollfd p{ fd, POLLIN, 0 };
      if (::poll(&p, 1, 50) <= 0)
        continue;
      std::uint8_t buf[4096];
      ssize_t got = ::recv(fd, buf, std::min(sizeof buf, n - out.size()), 0);
      if (got <= 0)
        break;
      out.insert(out.end(), buf, buf + got);
    }
    return out;
  }
};

// A message with a correct header and CRC around any body.
Bytes rawMessage(const char* type,
                 const char* device,
                 const Bytes& body,
                 std::uint64_t timestamp = (std::uint64_t(1700000000) << 32),
                 unsigned version = 1)
{
  igtl_header h;
  std::memset(&h, 0, sizeof h);
  h.version = std::uint16_t(version);
  std::memcpy(h.name, type, std::min<std::size_t>(std::strlen(type), IGTL_HEADER_TYPE_SIZE));
  std::memcpy(
    h.device_name, device, std::min<std::size_t>(std::strlen(device), IGTL_HEADER_NAME_SIZE));
  h.timestamp = timestamp;
  h.body_size = body.size();
  h.crc = crc64(const_cast<unsigned char*>(body.data()), body.size(), crc64(nullptr, 0, 0ULL));
  igtl_header_convert_byte_order(&h);
  Bytes out(sizeof h + body.size());
  std::memcpy(out.data(), &h, sizeof h);
  std::copy(body.begin(), body.end(), out.begin() + sizeof h);
  return out;
}

// A TRANSFORM packed by OpenIGTLink itself.
Bytes igtlTransform(const char* device, float x, float y, float z)
{
  igtl::TransformMessage::Pointer m = igtl::TransformMessage::New();
  m->SetDeviceName(device);
  m->SetTimeStamp(1700000000, 0);
  igtl::Matrix4x4 matrix;
  igtl::IdentityMatrix(matrix);
  matrix[0][3] = x;
  matrix[1][3] = y;
  matrix[2][3] = z;
  m->SetMatrix(matrix);
  m->Pack();
  auto* p = static_cast<std::uint8_t*>(m->GetPackPointer());
  return Bytes(p, p + m->GetPackSize());
}

void putBigEndian(Bytes* b, std::uint64_t v, int bytes)
{
  for (int i = bytes - 1; i >= 0; --i)
    b->push_back(std::uint8_t(v >> (8 * i)));
}

Bytes ndarrayBody(std::uint8_t type, const std::vector<std::uint16_t>& size, std::size_t dataBytes)
{
  Bytes b{ type, std::uint8_t(size.size()) };
  for (auto s : size)
    putBigEndian(&b, s, 2);
  b.resize(b.size() + dataBytes, 0);
  return b;
}

std::uint64_t readBigEndian(const std::uint8_t* p, int bytes)
{
  std::uint64_t v = 0;
  for (int i = 0; i < bytes; ++i)
    v = (v << 8) | p[i];
  return v;
}

std::optional<Received> expectMessage(Connection& c, double timeout_s = 2.0)
{
  auto r = c.receive(timeout_s);
  EXPECT_TRUE(r.has_value()) << "nothing within " << timeout_s << " s";
  return r;
}

TEST(IgtlLink, TransformRoundTrip)
{
  Pair p = makePair();
  ASSERT_TRUE(p.server);
  const double t = 1712345678.123456;
  const double before = wallClock_s();
  ASSERT_TRUE(p.client->sendPosition("Sphere", t, Eigen::Vector3d(12.5, -40.25, 101.75)));
  auto r = expectMessage(*p.server);
  ASSERT_TRUE(r);
  EXPECT_EQ(r->kind, MessageKind::Position);
  EXPECT_EQ(r->typeName, "TRANSFORM");
  EXPECT_EQ(r->deviceName, "Sphere");
  EXPECT_NEAR(r->timestamp_s, t, 1e-6);
  EXPECT_NEAR(r->position_mm.x(), 12.5, 1e-4);
  EXPECT_NEAR(r->position_mm.y(), -40.25, 1e-4);
  EXPECT_NEAR(r->position_mm.z(), 101.75, 1e-4);
  EXPECT_GE(r->receivedAt_s, before);
  EXPECT_LE(r->receivedAt_s, wallClock_s());
  EXPECT_TRUE(r->error.empty());
}

TEST(IgtlLink, PositionRoundTrip)
{
  Pair p = makePair();
  ASSERT_TRUE(p.server);
  const double t = 1712345678.654321;
  // Server to client this time.
  ASSERT_TRUE(p.server->sendPosition("Tip", t, Eigen::Vector3d(-1.0, 2.0, 333.333), false));
  auto r = expectMessage(*p.client);
  ASSERT_TRUE(r);
  EXPECT_EQ(r->kind, MessageKind::Position);
  EXPECT_EQ(r->typeName, "POSITION");
  EXPECT_EQ(r->deviceName, "Tip");
  EXPECT_NEAR(r->timestamp_s, t, 1e-6);
  EXPECT_NEAR(r->position_mm.x(), -1.0, 1e-4);
  EXPECT_NEAR(r->position_mm.y(), 2.0, 1e-4);
  EXPECT_NEAR(r->position_mm.z(), 333.333, 1e-4);
}

TEST(IgtlLink, TimestampsKeepMicroseconds)
{
  Pair p = makePair();
  ASSERT_TRUE(p.server);
  const double now = wallClock_s();
  for (double t : { 0.0, 1.5, now, now + 0.999999, 1712345678.0000005, 4000000000.25 }) {
    ASSERT_TRUE(p.client->sendString("T", t, "x"));
    auto r = expectMessage(*p.server);
    ASSERT_TRUE(r);
    EXPECT_NEAR(r->timestamp_s, t, 1e-6) << std::fixed << t;
  }
}

TEST(IgtlLink, GradientRoundTrip)
{
  Pair p = makePair();
  ASSERT_TRUE(p.server);
  const Eigen::Vector3d g(12.345678901234567, -0.000123456789, 39.999999999999);
  const double t = 1712345678.5;
  ASSERT_TRUE(p.server->sendGradient("Gradient", t, g));
  auto r = expectMessage(*p.client);
  ASSERT_TRUE(r);
  EXPECT_EQ(r->kind, MessageKind::Gradient);
  EXPECT_EQ(r->typeName, "NDARRAY");
  EXPECT_EQ(r->deviceName, "Gradient");
  EXPECT_NEAR(r->timestamp_s, t, 1e-6);
  EXPECT_EQ(r->gradient_mT_per_m, g); // float64 on the wire: exact
}

TEST(IgtlLink, GradientWireFormatIsNDArrayOf3Float64)
{
  std::string error;
  auto listener = Listener::listen("127.0.0.1", 0, &error);
  ASSERT_TRUE(listener) << error;
  RawClient raw(listener->port());
  ASSERT_GE(raw.fd, 0);
  auto server = listener->accept(2.0);
  ASSERT_TRUE(server);
  ASSERT_TRUE(server->sendGradient("G", 1.0, Eigen::Vector3d(1.0, -2.5, 1e-3)));
  Bytes b = raw.receive(IGTL_HEADER_SIZE + 28, 2.0);
  ASSERT_EQ(b.size(), std::size_t(IGTL_HEADER_SIZE + 28));
  EXPECT_EQ(readBigEndian(b.data(), 2), 1u); // header version 1 = protocol v2
  EXPECT_EQ(std::string(reinterpret_cast<char*>(b.data()) + 2), "NDARRAY");
  EXPECT_EQ(readBigEndian(b.data() + 42, 8), 28u); // body size
  const std::uint8_t* body = b.data() + IGTL_HEADER_SIZE;
  EXPECT_EQ(body[0], 11); // float64
  EXPECT_EQ(body[1], 1);  // dim
  EXPECT_EQ(readBigEndian(body + 2, 2), 3u);
  const double expected[3] = { 1.0, -2.5, 1e-3 };
  for (int i = 0; i < 3; ++i) {
    std::uint64_t bits = readBigEndian(body + 4 + 8 * i, 8);
    double v;
    std::memcpy(&v, &bits, 8);
    EXPECT_EQ(v, expected[i]) << i;
  }
  EXPECT_EQ(readBigEndian(b.data() + 50, 8),
            crc64(const_cast<std::uint8_t*>(body), 28, crc64(nullptr, 0, 0ULL)));
}

TEST(IgtlLink, StatusRoundTrip)
{
  Pair p = makePair();
  ASSERT_TRUE(p.server);
  ASSERT_TRUE(p.client->sendStatus(
    "Scanner", 1712345678.25, 13, "NOT_READY", "gradient amplifier warming up"));
  auto r = expectMessage(*p.server);
  ASSERT_TRUE(r);
  EXPECT_EQ(r->kind, MessageKind::Status);
  EXPECT_EQ(r->typeName, "STATUS");
  EXPECT_EQ(r->deviceName, "Scanner");
  EXPECT_NEAR(r->timestamp_s, 1712345678.25, 1e-6);
  EXPECT_EQ(r->statusCode, 13);
  EXPECT_EQ(r->statusName, "NOT_READY");
  EXPECT_EQ(r->text, "gradient amplifier warming up");

  // Refused rather than silently altered.
  EXPECT_FALSE(p.client->sendStatus("Scanner", 0, 20, "X", "code out of range"));
  EXPECT_FALSE(p.client->sendStatus("Scanner", 0, -1, "X", "code out of range"));
  EXPECT_FALSE(p.client->sendStatus("Scanner", 0, 1, std::string(20, 'N'), "name too long"));
  ASSERT_TRUE(p.client->sendStatus("Scanner", 0, 1, std::string(19, 'N'), ""));
  r = expectMessage(*p.server);
  ASSERT_TRUE(r);
  EXPECT_EQ(r->statusName, std::string(19, 'N'));
  EXPECT_EQ(r->text, "");
  EXPECT_TRUE(p.client->open());
}

TEST(IgtlLink, StringRoundTrip)
{
  Pair p = makePair();
  ASSERT_TRUE(p.server);
  const std::string text = "Navigation ready \xc2\xb5m <not xml> & \"quotes\"\n";
  ASSERT_TRUE(p.client->sendString("Log", 5.0, text));
  ASSERT_TRUE(p.client->sendString("Log", 6.0, ""));
  auto r = expectMessage(*p.server);
  ASSERT_TRUE(r);
  EXPECT_EQ(r->kind, MessageKind::String);
  EXPECT_EQ(r->typeName, "STRING");
  EXPECT_EQ(r->text, text);
  r = expectMessage(*p.server);
  ASSERT_TRUE(r);
  EXPECT_EQ(r->kind, MessageKind::String);
  EXPECT_EQ(r->text, "");
  EXPECT_FALSE(p.client->sendString("Log", 0, std::string(65536, 'x')));
}

TEST(IgtlLink, CommandAndAckRoundTrip)
{
  Pair p = makePair();
  ASSERT_TRUE(p.server);
  const std::map<std::string, std::string> attributes = {
    { "Gain", "0.25" },
    { "Path", "a&b<c>\"d'e" },
    { "Note", "two\nlines\tand tab" },
    { "Empty", "" },
  };
  const double before = wallClock_s();
  ASSERT_TRUE(p.client->sendCommand("42", "StartNavigation", attributes));
  auto r = expectMessage(*p.server);
  ASSERT_TRUE(r);
  EXPECT_EQ(r->kind, MessageKind::Command) << r->error;
  EXPECT_EQ(r->typeName, "STRING");
  EXPECT_EQ(r->deviceName, "CMD_42");
  EXPECT_EQ(r->commandUid, "42");
  EXPECT_EQ(r->commandName, "StartNavigation");
  EXPECT_EQ(r->commandAttributes, attributes);
  EXPECT_GE(r->timestamp_s, before - 1e-6); // stamped on the wall clock
  EXPECT_LE(r->timestamp_s, wallClock_s() + 1e-6);

  ASSERT_TRUE(p.server->sendAck(r->commandUid, r->commandName, true, "started \"now\" & then"));
  auto ack = expectMessage(*p.client);
  ASSERT_TRUE(ack);
  EXPECT_EQ(ack->kind, MessageKind::Ack) << ack->error;
  EXPECT_EQ(ack->deviceName, "ACK_42");
  EXPECT_EQ(ack->commandUid, "42");
  EXPECT_EQ(ack->commandName, "StartNavigation");
  EXPECT_TRUE(ack->ackSuccess);
  EXPECT_EQ(ack->text, "started \"now\" & then");
  EXPECT_EQ(ack->commandAttributes.at("Status"), "SUCCESS");

  ASSERT_TRUE(p.server->sendAck("43", "Stop", false, "not running"));
  ack = expectMessage(*p.client);
  ASSERT_TRUE(ack);
  EXPECT_EQ(ack->kind, MessageKind::Ack);
  EXPECT_FALSE(ack->ackSuccess);
  EXPECT_EQ(ack->commandAttributes.at("Status"), "FAIL");
  EXPECT_EQ(ack->text, "not running");

  // Refused: a "Name" attribute, a bad attribute name, a value XML cannot
  // hold, a uid too long for the 20-character device name.
  EXPECT_FALSE(p.client->sendCommand("1", "X", { { "Name", "Y" } }));
  EXPECT_FALSE(p.client->sendCommand("1", "X", { { "bad name", "v" } }));
  EXPECT_FALSE(p.client->sendCommand("1", "X", { { "v", std::string("\x01", 1) } }));
  EXPECT_FALSE(p.client->sendCommand(std::string(17, 'u'), "X"));
  EXPECT_TRUE(p.client->sendCommand(std::string(16, 'u'), "X"));
  r = expectMessage(*p.server);
  ASSERT_TRUE(r);
  EXPECT_EQ(r->commandUid, std::string(16, 'u'));
}

TEST(IgtlLink, CommandWireFormatIsPlusStyleXml)
{
  std::string error;
  auto listener = Listener::listen("127.0.0.1", 0, &error);
  ASSERT_TRUE(listener) << error;
  RawClient raw(listener->port());
  ASSERT_GE(raw.fd, 0);
  auto server = listener->accept(2.0);
  ASSERT_TRUE(server);
  ASSERT_TRUE(server->sendCommand("7", "SetGain", { { "Value", "1 & 2" } }));
  Bytes head = raw.receive(IGTL_HEADER_SIZE, 2.0);
  ASSERT_EQ(head.size(), std::size_t(IGTL_HEADER_SIZE));
  EXPECT_EQ(std::string(reinterpret_cast<char*>(head.data()) + 2), "STRING");
  EXPECT_EQ(std::string(reinterpret_cast<char*>(head.data()) + 14, 5), std::string("CMD_7"));
  std::size_t bodySize = readBigEndian(head.data() + 42, 8);
  Bytes body = raw.receive(bodySize, 2.0);
  ASSERT_EQ(body.size(), bodySize);
  std::string xml(body.begin() + 4, body.end());
  EXPECT_EQ(readBigEndian(body.data() + 2, 2), xml.size());
  EXPECT_EQ(xml.rfind("<Command ", 0), 0u) << xml;
  EXPECT_NE(xml.find("Name=\"SetGain\""), std::string::npos) << xml;
  EXPECT_NE(xml.find("Value=\"1 &amp; 2\""), std::string::npos) << xml;
}

TEST(IgtlLink, BadCommandXmlIsGarbledAndTheNextMessageReads)
{
  Pair p = makePair();
  ASSERT_TRUE(p.server);
  ASSERT_TRUE(p.client->sendString("CMD_1", 1.0, "<Command Name=\"Start\""));
  ASSERT_TRUE(p.client->sendString("CMD_2", 1.0, "<Other Name=\"Start\"/>"));
  ASSERT_TRUE(p.client->sendString("CMD_3", 1.0, "<Command Gain=\"1\"/>"));
  ASSERT_TRUE(p.client->sendString("ACK_4", 1.0, "not xml at all"));
  ASSERT_TRUE(p.client->sendString("CMD_5", 1.0, "<Command Name=\"Stop\"/>"));
  for (const char* why : { "bad XML", "root element", "without a Name", "bad XML" }) {
    auto r = expectMessage(*p.server);
    ASSERT_TRUE(r);
    EXPECT_EQ(r->kind, MessageKind::Garbled);
    EXPECT_NE(r->error.find(why), std::string::npos) << r->error;
  }
  auto r = expectMessage(*p.server);
  ASSERT_TRUE(r);
  EXPECT_EQ(r->kind, MessageKind::Command);
  EXPECT_EQ(r->commandUid, "5");
  EXPECT_EQ(r->commandName, "Stop");
  EXPECT_TRUE(r->commandAttributes.empty());
  EXPECT_TRUE(p.server->open());
}

TEST(IgtlLink, CorruptedBodyIsGarbledAndTheNextMessageReads)
{
  std::string error;
  auto listener = Listener::listen("127.0.0.1", 0, &error);
  ASSERT_TRUE(listener) << error;
  RawClient raw(listener->port());
  ASSERT_GE(raw.fd, 0);
  auto server = listener->accept(2.0);
  ASSERT_TRUE(server);

  Bytes bad = igtlTransform("Sphere", 1, 2, 3);
  bad[IGTL_HEADER_SIZE + 45] ^= 0x10; // inside the translation: valid header, wrong CRC
  ASSERT_TRUE(raw.send(bad));
  ASSERT_TRUE(raw.send(igtlTransform("Sphere", 4, 5, 6)));

  auto r = expectMessage(*server);
  ASSERT_TRUE(r);
  EXPECT_EQ(r->kind, MessageKind::Garbled);
  EXPECT_EQ(r->error, "bad CRC");
  EXPECT_EQ(r->typeName, "TRANSFORM");
  EXPECT_EQ(r->deviceName, "Sphere");
  r = expectMessage(*server);
  ASSERT_TRUE(r);
  EXPECT_EQ(r->kind, MessageKind::Position);
  EXPECT_NEAR(r->position_mm.x(), 4.0, 1e-6);
  EXPECT_NEAR(r->position_mm.z(), 6.0, 1e-6);
  EXPECT_TRUE(server->open());
}

TEST(IgtlLink, BadBodyLayoutsAreGarbledAndTheStreamStaysInSync)
{
  std::string error;
  auto listener = Listener::listen("127.0.0.1", 0, &error);
  ASSERT_TRUE(listener) << error;
  RawClient raw(listener->port());
  ASSERT_GE(raw.fd, 0);
  auto server = listener->accept(2.0);
  ASSERT_TRUE(server);

  Bytes shortString{ 0, 3, 0, 10, 'a', 'b' }; // says 10 characters, has 2
  Bytes statusNoNul(40, 'x');
  struct Case
  {
    Bytes message;
    const char* why;
  };
  const std::vector<Case> cases = {
    { rawMessage("TRANSFORM", "T", Bytes(47, 0)), "bad TRANSFORM body size" },
    { rawMessage("POSITION", "P", Bytes(16, 0)), "bad POSITION body size" },
    { rawMessage("NDARRAY", "G", ndarrayBody(10, { 3 }, 12)), "NDARRAY not 3 doubles" },
    { rawMessage("NDARRAY", "G", ndarrayBody(11, { 4 }, 32)), "NDARRAY not 3 doubles" },
    { rawMessage("NDARRAY", "G", ndarrayBody(11, { 3 }, 23)), "bad NDARRAY body size" },
    { rawMessage("NDARRAY", "G", Bytes{ 11, 5, 0 }), "bad NDARRAY body size" },
    { rawMessage("STRING", "S", shortString), "bad STRING body size" },
    { rawMessage("STATUS", "S", statusNoNul), "not NUL-terminated" },
    { rawMessage("STATUS", "S", Bytes(12, 0)), "bad STATUS body size" },
  };
  for (const Case& c : cases)
    ASSERT_TRUE(raw.send(c.message));
  ASSERT_TRUE(raw.send(igtlTransform("Sphere", 7, 8, 9)));
  for (const Case& c : cases) {
    auto r = expectMessage(*server);
    ASSERT_TRUE(r);
    EXPECT_EQ(r->kind, MessageKind::Garbled) << c.why;
    EXPECT_NE(r->error.find(c.why), std::string::npos) << r->error;
  }
  auto r = expectMessage(*server);
  ASSERT_TRUE(r);
  EXPECT_EQ(r->kind, MessageKind::Position);
  EXPECT_NEAR(r->position_mm.y(), 8.0, 1e-6);
  EXPECT_TRUE(server->open());
}

TEST(IgtlLink, OtherTypesAreSkipped)
{
  std::string error;
  auto listener = Listener::listen("127.0.0.1", 0, &error);
  ASSERT_TRUE(listener) << error;
  RawClient raw(listener->port());
  ASSERT_GE(raw.fd, 0);
  auto server = listener->accept(2.0);
  ASSERT_TRUE(server);

  Bytes image(300000);
  for (std::size_t i = 0; i < image.size(); ++i)
    image[i] = std::uint8_t(i * 7);
  ASSERT_TRUE(raw.send(rawMessage("IMAGE", "Scout", image)));
  ASSERT_TRUE(raw.send(rawMessage("GET_STATUS", "", {})));
  ASSERT_TRUE(raw.send(rawMessage("TRANSFORM", "V3", Bytes(60, 0), 0, 2))); // a v3 header
  ASSERT_TRUE(raw.send(igtlTransform("Sphere", 1, 1, 1)));
  auto r = expectMessage(*server);
  ASSERT_TRUE(r);
  EXPECT_EQ(r->kind, MessageKind::Other);
  EXPECT_EQ(r->typeName, "IMAGE");
  EXPECT_EQ(r->deviceName, "Scout");
  r = expectMessage(*server);
  ASSERT_TRUE(r);
  EXPECT_EQ(r->kind, MessageKind::Other);
  EXPECT_EQ(r->typeName, "GET_STATUS");
  r = expectMessage(*server);
  ASSERT_TRUE(r);
  EXPECT_EQ(r->kind, MessageKind::Other);
  EXPECT_NE(r->error.find("header version 2"), std::string::npos) << r->error;
  r = expectMessage(*server);
  ASSERT_TRUE(r);
  EXPECT_EQ(r->kind, MessageKind::Position);
}

TEST(IgtlLink, GarbageStreamDoesNotCrash)
{
  std::string error;
  auto listener = Listener::listen("127.0.0.1", 0, &error);
  ASSERT_TRUE(listener) << error;
  std::mt19937 rng(12345);
  std::vector<Bytes> streams;
  const std::string http = "GET / HTTP/1.1\r\nHost: localhost\r\n\r\n";
  streams.emplace_back(http.begin(), http.end());
  for (int i = 0; i < 20; ++i) {
    Bytes b(1 + rng() % 20000);
    for (auto& x : b)
      x = std::uint8_t(rng());
    streams.push_back(b);
  }
  // A plausible header announcing a 1 TiB body.
  Bytes huge = rawMessage("IMAGE", "X", {});
  for (int i = 0; i < 8; ++i)
    huge[42 + i] = i == 2 ? 1 : 0;
  streams.push_back(huge);

  for (std::size_t s = 0; s < streams.size(); ++s) {
    SCOPED_TRACE("stream " + std::to_string(s));
    RawClient raw(listener->port());
    ASSERT_GE(raw.fd, 0);
    auto server = listener->accept(2.0);
    ASSERT_TRUE(server);
    ASSERT_TRUE(raw.send(streams[s]));
    raw.closeNow();
    int garbled = 0, messages = 0;
    const double start = steady_s();
    for (int i = 0; i < 1000; ++i) {
      auto r = server->receive(2.0);
      if (!r)
        break;
      ++messages;
      garbled += r->kind == MessageKind::Garbled;
    }
    EXPECT_LT(messages, 1000);
    EXPECT_GE(garbled, 1);
    EXPECT_FALSE(server->open());
    EXPECT_FALSE(server->receive(0.1).has_value());
    EXPECT_LT(steady_s() - start, 5.0);
  }
}

TEST(IgtlLink, PartialMessageSurvivesATimeout)
{
  std::string error;
  auto listener = Listener::listen("127.0.0.1", 0, &error);
  ASSERT_TRUE(listener) << error;
  RawClient raw(listener->port());
  ASSERT_GE(raw.fd, 0);
  auto server = listener->accept(2.0);
  ASSERT_TRUE(server);
  Bytes m = igtlTransform("Sphere", 3, 2, 1);
  ASSERT_TRUE(raw.send(Bytes(m.begin(), m.begin() + 30)));
  EXPECT_FALSE(server->receive(0.05).has_value());
  EXPECT_TRUE(server->open());
  ASSERT_TRUE(raw.send(Bytes(m.begin() + 30, m.begin() + 70)));
  EXPECT_FALSE(server->receive(0.05).has_value());
  EXPECT_TRUE(server->open());
  ASSERT_TRUE(raw.send(Bytes(m.begin() + 70, m.end())));
  auto r = expectMessage(*server);
  ASSERT_TRUE(r);
  EXPECT_EQ(r->kind, MessageKind::Position);
  EXPECT_NEAR(r->position_mm.x(), 3.0, 1e-6);

  // Then the peer leaves mid-message.
  ASSERT_TRUE(raw.send(Bytes(m.begin(), m.begin() + 80)));
  raw.closeNow();
  r = expectMessage(*server);
  ASSERT_TRUE(r);
  EXPECT_EQ(r->kind, MessageKind::Garbled);
  EXPECT_NE(r->error.find("middle of a message"), std::string::npos) << r->error;
  EXPECT_FALSE(server->receive(1.0).has_value());
  EXPECT_FALSE(server->open());
}

TEST(IgtlLink, PeerClosingIsDetected)
{
  Pair p = makePair();
  ASSERT_TRUE(p.server);
  ASSERT_TRUE(p.client->sendString("Last", 1.0, "bye"));
  p.client.reset(); // closes
  auto r = expectMessage(*p.server);
  ASSERT_TRUE(r); // what was sent before the close still arrives
  EXPECT_EQ(r->text, "bye");
  const double start = steady_s();
  EXPECT_FALSE(p.server->receive(5.0).has_value());
  EXPECT_LT(steady_s() - start, 0.5);
  EXPECT_FALSE(p.server->open());
  EXPECT_FALSE(p.server->sendString("X", 0, "to nobody"));
}

TEST(IgtlLink, SendingToAVanishedPeerFailsWithoutSigpipe)
{
  Pair p = makePair();
  ASSERT_TRUE(p.server);
  p.server.reset();
  // The client has not read the FIN: its sends go out until the RST comes
  // back, then fail with EPIPE, which must not raise SIGPIPE (that would kill
  // this test).
  bool failed = false;
  for (int i = 0; i < 200 && !failed; ++i) {
    failed = !p.client->sendGradient("G", 0, Eigen::Vector3d(1, 2, 3));
    if (!failed)
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  EXPECT_TRUE(failed);
  EXPECT_FALSE(p.client->open());
}

TEST(IgtlLink, CloseFromAnotherThreadWakesABlockedReceive)
{
  Pair p = makePair();
  ASSERT_TRUE(p.server);
  std::atomic<bool> returned{ false };
  std::optional<Received> result;
  double elapsed = -1;
  std::thread receiver([&] {
    const double start = steady_s();
    result = p.server->receive(10.0);
    elapsed = steady_s() - start;
    returned = true;
  });
  std::this_thread::sleep_for(std::chrono::milliseconds(100));
  EXPECT_FALSE(returned.load());
  p.server->close();
  receiver.join();
  EXPECT_FALSE(result.has_value());
  EXPECT_LT(elapsed, 2.0);
  EXPECT_GE(elapsed, 0.09);
  EXPECT_FALSE(p.server->open());
  EXPECT_FALSE(p.server->sendString("X", 0, "closed"));
  // The client sees the close.
  EXPECT_FALSE(p.client->receive(2.0).has_value());
  EXPECT_FALSE(p.client->open());
}

TEST(IgtlLink, CloseFromAnotherThreadWakesABlockedAccept)
{
  std::string error;
  auto listener = Listener::listen("127.0.0.1", 0, &error);
  ASSERT_TRUE(listener) << error;
  double elapsed = -1;
  std::unique_ptr<Connection> accepted;
  std::thread acceptor([&] {
    const double start = steady_s();
    accepted = listener->accept(10.0);
    elapsed = steady_s() - start;
  });
  std::this_thread::sleep_for(std::chrono::milliseconds(100));
  listener->close();
  acceptor.join();
  EXPECT_FALSE(accepted);
  EXPECT_LT(elapsed, 2.0);
}

TEST(IgtlLink, TimeoutsAreHonoured)
{
  Pair p = makePair();
  ASSERT_TRUE(p.server);
  double start = steady_s();
  EXPECT_FALSE(p.server->receive(0.1).has_value());
  double elapsed = steady_s() - start;
  EXPECT_GE(elapsed, 0.09);
  EXPECT_LT(elapsed, 1.0);
  EXPECT_TRUE(p.server->open());
  start = steady_s();
  EXPECT_FALSE(p.server->receive(0).has_value());
  EXPECT_LT(steady_s() - start, 0.05);
  start = steady_s();
  EXPECT_FALSE(p.listener->accept(0.1));
  elapsed = steady_s() - start;
  EXPECT_GE(elapsed, 0.09);
  EXPECT_LT(elapsed, 1.0);
  // Still working afterwards.
  ASSERT_TRUE(p.client->sendString("S", 0, "after timeouts"));
  auto r = expectMessage(*p.server);
  ASSERT_TRUE(r);
  EXPECT_EQ(r->text, "after timeouts");
}

TEST(IgtlLink, ConcurrentSendsAreSerialised)
{
  Pair p = makePair();
  ASSERT_TRUE(p.server);
  constexpr int kThreads = 4, kEach = 250;
  std::vector<std::vector<double>> seen(kThreads);
  int garbled = 0;
  std::thread receiver([&] {
    for (int n = 0; n < kThreads * kEach; ++n) {
      auto r = p.server->receive(5.0);
      if (!r)
        return;
      if (r->kind != MessageKind::Gradient && r->kind != MessageKind::Position) {
        ++garbled;
        continue;
      }
      int thread = r->deviceName.back() - '0';
      if (thread >= 0 && thread < kThreads)
        seen[thread].push_back(r->timestamp_s);
    }
  });
  std::vector<std::thread> senders;
  for (int t = 0; t < kThreads; ++t)
    senders.emplace_back([&, t] {
      const std::string device = "Dev" + std::to_string(t);
      for (int i = 0; i < kEach; ++i) {
        bool ok = i % 2 ? p.client->sendGradient(device, 1000.0 + i, Eigen::Vector3d(t, i, 0))
                        : p.client->sendPosition(device, 1000.0 + i, Eigen::Vector3d(t, i, 0));
        if (!ok)
          return;
      }
    });
  for (auto& s : senders)
    s.join();
  receiver.join();
  EXPECT_EQ(garbled, 0);
  for (int t = 0; t < kThreads; ++t) {
    ASSERT_EQ(seen[t].size(), std::size_t(kEach)) << t;
    for (int i = 0; i < kEach; ++i)
      EXPECT_NEAR(seen[t][i], 1000.0 + i, 1e-6); // in order, none lost
  }
}

TEST(IgtlLink, BackoffDoublesUpToTheCap)
{
  Backoff b;
  const double expected[] = { 0.1, 0.2, 0.4, 0.8, 1.6, 2.0, 2.0, 2.0 };
  for (double e : expected)
    EXPECT_DOUBLE_EQ(b.next_s(), e);
  b.reset();
  EXPECT_DOUBLE_EQ(b.next_s(), 0.1);
  EXPECT_DOUBLE_EQ(b.next_s(), 0.2);

  Backoff custom(0.5, 1.2);
  EXPECT_DOUBLE_EQ(custom.next_s(), 0.5);
  EXPECT_DOUBLE_EQ(custom.next_s(), 1.0);
  EXPECT_DOUBLE_EQ(custom.next_s(), 1.2);

  Backoff degenerate(0.0, -1.0); // never a busy loop
  EXPECT_GT(degenerate.next_s(), 0.0);
  EXPECT_GT(degenerate.next_s(), 0.0);
}

TEST(IgtlLink, ConnectToAPortNobodyListensOnFails)
{
  std::string error;
  int port = 0;
  {
    auto listener = Listener::listen("127.0.0.1", 0, &error);
    ASSERT_TRUE(listener) << error;
    port = listener->port();
  } // closed: nobody listens there now
  const double start = steady_s();
  auto c = Connection::connect("127.0.0.1", port, 1.0, &error);
  EXPECT_FALSE(c);
  EXPECT_LT(steady_s() - start, 1.5);
  EXPECT_FALSE(error.empty());
  EXPECT_NE(error.find(std::to_string(port)), std::string::npos) << error;
  std::cout << "[ connect  ] " << error << "\n";

  error.clear();
  EXPECT_FALSE(Connection::connect("127.0.0.1", 0, 1.0, &error));
  EXPECT_FALSE(error.empty());
  error.clear();
  EXPECT_FALSE(Connection::connect("no such host.invalid", 1234, 1.0, &error));
  EXPECT_FALSE(error.empty());
}

TEST(IgtlLink, ListenerBindsTheGivenHostOnly)
{
  std::string error;
  auto other = Listener::listen("127.0.0.2", 0, &error);
  if (!other)
    GTEST_SKIP() << "127.0.0.2 is not usable here: " << error;
  auto probe = Connection::connect("127.0.0.2", other->port(), 1.0, &error);
  if (!probe)
    GTEST_SKIP() << "127.0.0.2 is not reachable here: " << error;

  auto listener = Listener::listen("127.0.0.1", 0, &error);
  ASSERT_TRUE(listener) << error;
  EXPECT_FALSE(Connection::connect("127.0.0.2", listener->port(), 1.0, &error));
  auto ok = Connection::connect("127.0.0.1", listener->port(), 1.0, &error);
  ASSERT_TRUE(ok) << error;
  EXPECT_EQ(ok->peer(), "127.0.0.1:" + std::to_string(listener->port()));
}

TEST(IgtlLink, DeviceNamesAreAtMost20Characters)
{
  Pair p = makePair();
  ASSERT_TRUE(p.server);
  EXPECT_FALSE(p.client->sendPosition(std::string(21, 'd'), 0, Eigen::Vector3d::Zero()));
  EXPECT_FALSE(p.client->sendGradient(std::string(21, 'd'), 0, Eigen::Vector3d::Zero()));
  EXPECT_FALSE(p.client->sendPosition("NaN", 0, Eigen::Vector3d(NAN, 0, 0)));
  ASSERT_TRUE(p.client->sendPosition(std::string(20, 'd'), 0, Eigen::Vector3d::Zero()));
  auto r = expectMessage(*p.server);
  ASSERT_TRUE(r);
  EXPECT_EQ(r->deviceName, std::string(20, 'd'));
}

TEST(IgtlLink, ThousandLoopbackRoundTripsEchoInOrder)
{
  Pair p = makePair();
  ASSERT_TRUE(p.server);
  std::atomic<bool> echoOk{ true };
  constexpr int kRounds = 1000;
  // The server echoes each position back, as the navigator would answer a
  // tracked position with a gradient.
  std::thread echo([&] {
    for (int i = 0; i < kRounds; ++i) {
      auto r = p.server->receive(5.0);
      if (!r || !p.server->sendGradient("Gradient", r->timestamp_s, r->position_mm)) {
        echoOk = false;
        return;
      }
    }
  });
  // How long a round trip takes is bench_navigator's
  // BM_IgtlLoopbackRoundTrip (and `mrnav bench`'s igtl_loopback_round_trip_us),
  // not asserted here.
  int rounds = 0;
  for (int i = 0; i < kRounds; ++i) {
    if (!p.client->sendPosition("Sphere", wallClock_s(), Eigen::Vector3d(i, 0, 0)))
      break;
    auto r = p.client->receive(5.0);
    if (!r)
      break;
    ++rounds;
    EXPECT_EQ(r->kind, MessageKind::Gradient);
    EXPECT_EQ(r->gradient_mT_per_m.x(), double(i));
  }
  echo.join();
  ASSERT_TRUE(echoOk);
  EXPECT_EQ(rounds, kRounds);
}

} // namespace
