// The navigator's OpenIGTLink stream parser (Navigator/IgtlStreamParser.h) on
// arbitrary bytes, taken as what a peer sent: a stream of messages, whole
// ones, broken ones, or not OpenIGTLink at all. Invariants:
//   * the same bytes fed whole, byte by byte, and cut at pseudo-random places
//     (drawn from a hash of the input, so each input has its own cuts) give
//     the same messages, the same end state and the same interrupted message;
//   * the messages agree with an independent reading of the framing (the
//     58-byte header: version, type, device, timestamp, body size, CRC): one
//     message per framed one, in order, with its header's fields; a header
//     that is not OpenIGTLink ends the stream as Garbled, and nothing comes
//     after it; a bad CRC is Garbled; a decoded body carries the values at
//     the offsets the specification gives (TRANSFORM's translation, POSITION,
//     TDATA's tools, NDARRAY's 3 float64, STATUS's code, name and text,
//     STRING's text);
//   * each kind keeps its promises (IgtlLink.h): Command and Ack only from
//     CMD_/ACK_ STRINGs with their uid and a Name, Garbled always says why,
//     receivedAt_s left to the caller;
//   * after the input, the parser is still usable: a STRING packed by
//     OpenIGTLink's StringMessage comes out whole (after interrupted() when
//     the input ended mid-message), unless the stream was not OpenIGTLink;
// and no crash, sanitizer report or leak. Types the reference reading does
// not decode (IMAGE, POINT, ...) are checked for their framing only, so a
// newly decoded type stays covered.
#include "FuzzInput.h"
#include "IgtlStreamParser.h"

#include <igtlStringMessage.h>
#include <igtl_util.h>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <optional>
#include <string>
#include <vector>

using mrnav::link::MessageKind;
using mrnav::link::Received;
using mrnav::link::StreamParser;
using mrnav_fuzz::fail;

namespace {

struct Outcome
{
  std::vector<Received> messages;
  bool broken = false, midMessage = false;
  std::optional<Received> interrupted; // when midMessage
};

void drain(StreamParser& parser, Outcome* out)
{
  while (std::optional<Received> r = parser.next())
    out->messages.push_back(std::move(*r));
  if (parser.next())
    fail("next() gave a message right after saying none was complete");
}

// Feeds data in pieces ending at each of `cuts` (increasing), then the rest.
Outcome feedInPieces(const std::uint8_t* data,
                     std::size_t size,
                     const std::vector<std::size_t>& cuts,
                     StreamParser* keep = nullptr)
{
  StreamParser parser;
  Outcome out;
  std::size_t at = 0;
  for (std::size_t cut : cuts) {
    parser.feed(data + at, cut - at);
    drain(parser, &out);
    at = cut;
  }
  parser.feed(data + at, size - at);
  parser.feed(data, 0); // nothing
  drain(parser, &out);
  out.broken = parser.broken();
  out.midMessage = parser.midMessage();
  if (out.midMessage) {
    out.interrupted = parser.interrupted("the stream ended");
    if (parser.midMessage())
      fail("interrupted() left the parser in the middle of a message");
  }
  if (keep)
    *keep = std::move(parser);
  return out;
}

bool sameBits(double a, double b)
{
  return std::memcmp(&a, &b, sizeof a) == 0;
}

bool sameTools(const Received& a, const Received& b)
{
  if (a.tools.size() != b.tools.size())
    return false;
  for (std::size_t t = 0; t < a.tools.size(); ++t)
    for (int i = 0; i < 3; ++i)
      if (a.tools[t].name != b.tools[t].name ||
          !sameBits(a.tools[t].position_mm[i], b.tools[t].position_mm[i]))
        return false;
  return true;
}

bool same(const Received& a, const Received& b)
{
  for (int i = 0; i < 3; ++i)
    if (!sameBits(a.position_mm[i], b.position_mm[i]) ||
        !sameBits(a.gradient_mT_per_m[i], b.gradient_mT_per_m[i]))
      return false;
  return a.kind == b.kind && a.typeName == b.typeName && a.deviceName == b.deviceName &&
         sameBits(a.timestamp_s, b.timestamp_s) && sameBits(a.receivedAt_s, b.receivedAt_s) &&
         a.text == b.text && a.commandUid == b.commandUid && a.commandName == b.commandName &&
         a.commandAttributes == b.commandAttributes && a.ackSuccess == b.ackSuccess &&
         a.statusCode == b.statusCode && a.statusName == b.statusName && a.error == b.error &&
         sameTools(a, b);
}

void expectSame(const Outcome& a, const Outcome& b, const char* how)
{
  if (a.messages.size() != b.messages.size() || a.broken != b.broken ||
      a.midMessage != b.midMessage || a.interrupted.has_value() != b.interrupted.has_value())
    fail(how);
  for (std::size_t i = 0; i < a.messages.size(); ++i)
    if (!same(a.messages[i], b.messages[i]))
      fail(how);
  if (a.interrupted && !same(*a.interrupted, *b.interrupted))
    fail(how);
}

std::uint64_t bigEndian(const std::uint8_t* p, int bytes)
{
  std::uint64_t v = 0;
  for (int i = 0; i < bytes; ++i)
    v = (v << 8) | p[i];
  return v;
}

float bigEndianFloat(const std::uint8_t* p)
{
  const auto bits = std::uint32_t(bigEndian(p, 4));
  float f;
  std::memcpy(&f, &bits, sizeof f);
  return f;
}

double bigEndianDouble(const std::uint8_t* p)
{
  const std::uint64_t bits = bigEndian(p, 8);
  double d;
  std::memcpy(&d, &bits, sizeof d);
  return d;
}

// Equal, or both NaN (a float NaN's payload need not survive as a double).
bool sameValue(double a, double b)
{
  return (std::isnan(a) && std::isnan(b)) || sameBits(a, b);
}

std::string bounded(const std::uint8_t* p, std::size_t n)
{
  const char* c = reinterpret_cast<const char*>(p);
  return std::string(c, strnlen(c, n));
}

bool startsWith(const std::string& s, const char* prefix)
{
  return s.rfind(prefix, 0) == 0;
}

// What each kind promises, whatever the bytes.
void checkKind(const Received& r)
{
  if (r.receivedAt_s != 0)
    fail("the parser stamped receivedAt_s (the caller does)");
  if (r.deviceName.size() > 20 || r.deviceName.find('\0') != std::string::npos)
    fail("a device name over the header's 20 bytes or with a NUL");
  // 2^32 itself: 0xFFFFFFFF.FFFFFFFF rounds up in a double.
  if (!(r.timestamp_s >= 0 && r.timestamp_s <= 4294967296.0))
    fail("a timestamp outside the header's 32.32 bits");
  if (!r.tools.empty() && (r.kind != MessageKind::Position || r.typeName != "TDATA"))
    fail("tools from something else than a TDATA Position");
  for (const auto& tool : r.tools)
    if (tool.name.size() > 20 || tool.name.find('\0') != std::string::npos)
      fail("a TDATA tool name over its 20 bytes or with a NUL");
  if (r.kind == MessageKind::Garbled) {
    if (r.error.empty())
      fail("Garbled without a reason");
    return;
  }
  if (r.typeName.empty() || r.typeName.size() > 12)
    fail("a message with an empty or over-long type name");
  for (unsigned char c : r.typeName)
    if (c < 0x20 || c >= 0x7F)
      fail("a message with a type name that is not printable");
  const bool isString = r.typeName == "STRING";
  switch (r.kind) {
    case MessageKind::Position:
      if (r.typeName != "TRANSFORM" && r.typeName != "POSITION" && r.typeName != "TDATA")
        fail("a Position from a type that carries none");
      break;
    case MessageKind::Gradient:
      if (r.typeName != "NDARRAY")
        fail("a Gradient not from an NDARRAY");
      break;
    case MessageKind::Status:
      if (r.typeName != "STATUS" || r.statusName.size() > 20)
        fail("a Status not from a STATUS, or its name over 20 bytes");
      break;
    case MessageKind::String:
      if (!isString || r.text.size() > 0xFFFF || startsWith(r.deviceName, "CMD_") ||
          startsWith(r.deviceName, "ACK_"))
        fail("a String not from a STRING, over 65535 bytes, or from a CMD_/ACK_ device");
      break;
    case MessageKind::Command:
      if (!isString || !startsWith(r.deviceName, "CMD_") ||
          r.commandUid != r.deviceName.substr(4) || r.commandName.empty() ||
          r.commandAttributes.count("Name"))
        fail("a Command without its CMD_ device, uid or Name");
      break;
    case MessageKind::Ack: {
      auto status = r.commandAttributes.find("Status");
      const bool success = status != r.commandAttributes.end() && status->second == "SUCCESS";
      if (!isString || !startsWith(r.deviceName, "ACK_") ||
          r.commandUid != r.deviceName.substr(4) || r.commandName.empty() ||
          r.commandAttributes.count("Name") || r.ackSuccess != success)
        fail("an Ack without its ACK_ device, uid, Name, or with the wrong success");
      break;
    }
    case MessageKind::Other:
      if (!r.error.empty() && !startsWith(r.error, "header version"))
        fail("Other with a reason that is not the header version");
      break;
    case MessageKind::Garbled:
      break;
  }
  if (r.kind != MessageKind::Garbled && r.kind != MessageKind::Other && !r.error.empty())
    fail("a decoded message with an error");
}

// The framing read independently of the parser, and the values at the
// specification's offsets for what the reference decodes.
void checkAgainstFraming(const std::uint8_t* data, std::size_t size, const Outcome& out)
{
  std::size_t at = 0, index = 0;
  for (;;) {
    if (size - at < StreamParser::kHeaderSize) {
      if (index != out.messages.size() || out.broken || out.midMessage != (at < size))
        fail("messages or buffered bytes beyond the last whole header");
      return;
    }
    const std::uint8_t* h = data + at;
    const auto version = unsigned(bigEndian(h, 2));
    const std::string type = bounded(h + 2, 12), device = bounded(h + 14, 20);
    const std::uint64_t timestamp = bigEndian(h + 34, 8), bodySize = bigEndian(h + 42, 8),
                        crc = bigEndian(h + 50, 8);
    bool printable = !type.empty();
    for (unsigned char c : type)
      printable = printable && c >= 0x20 && c < 0x7F;
    const bool igtl = (version == 1 || version == 2) && printable && bodySize <= (1ull << 30);
    if (index >= out.messages.size()) {
      // The header was complete: a message must have come, unless the body
      // is incomplete.
      if (!igtl || size - at - StreamParser::kHeaderSize >= bodySize)
        fail("a whole framed message gave no message");
      if (!out.midMessage || out.broken)
        fail("an incomplete body not reported as mid-message");
      if (out.interrupted->typeName != type || out.interrupted->deviceName != device)
        fail("the interrupted message lost its header's type or device");
      return;
    }
    const Received& r = out.messages[index++];
    if (r.typeName != type || r.deviceName != device)
      fail("a message's type or device differs from its header");
    const double seconds = double(timestamp >> 32) + double(timestamp & 0xFFFFFFFFu) / 4294967296.0;
    if (!sameBits(r.timestamp_s, seconds))
      fail("a message's timestamp differs from its header");
    if (!igtl) {
      if (r.kind != MessageKind::Garbled || !startsWith(r.error, "not an OpenIGTLink stream") ||
          index != out.messages.size() || !out.broken || out.midMessage)
        fail("a header that is not OpenIGTLink did not end the stream as Garbled");
      return;
    }
    if (out.broken && index == out.messages.size())
      fail("broken after an OpenIGTLink header");
    const std::size_t body = at + StreamParser::kHeaderSize;
    if (size - body < bodySize) {
      fail("a message from an incomplete body");
    }
    at = body + std::size_t(bodySize);
    const std::uint8_t* b = data + body;
    const auto n = std::size_t(bodySize);
    const bool decodedType = type == "TRANSFORM" || type == "POSITION" || type == "NDARRAY" ||
                             type == "STATUS" || type == "STRING" || type == "TDATA";
    if (version != 1) {
      if (r.kind != MessageKind::Other || !startsWith(r.error, "header version"))
        fail("a version 2 header (protocol v3) not reported as Other with its version");
      continue;
    }
    if (!decodedType) {
      if (r.kind == MessageKind::Garbled && startsWith(r.error, "not an OpenIGTLink"))
        fail("a message of another type taken for a broken stream");
      continue;
    }
    if (n > (1u << 20)) {
      if (r.kind != MessageKind::Garbled)
        fail("a decoded type's body over 1 MiB not Garbled");
      continue;
    }
    const igtl_uint64 bodyCrc = crc64(const_cast<std::uint8_t*>(b), n, crc64(nullptr, 0, 0ULL));
    if (bodyCrc != crc) {
      if (r.kind != MessageKind::Garbled || r.error != "bad CRC")
        fail("a body with a bad CRC not reported as such");
      continue;
    }
    if (r.kind == MessageKind::Garbled || r.kind == MessageKind::Other) {
      if (r.kind == MessageKind::Other)
        fail("a decoded type with a good CRC reported as Other");
      continue; // layout checks: IgtlLink.h's list; the kinds below are the accepted ones
    }
    if (type == "TRANSFORM") {
      if (n != 48 || r.kind != MessageKind::Position)
        fail("a TRANSFORM decoded as something else than a 48-byte Position");
      for (int i = 0; i < 3; ++i)
        if (!sameValue(r.position_mm[i], bigEndianFloat(b + 36 + 4 * i)))
          fail("a TRANSFORM's translation differs from bytes 36..47");
    } else if (type == "TDATA") {
      // Per tool: name (20), type, reserved, 12 float32 (the translation last).
      if (r.kind != MessageKind::Position || n == 0 || n % 70 != 0 || r.tools.size() != n / 70)
        fail("a TDATA decoded as other than one tool per 70 bytes");
      for (std::size_t t = 0; t < r.tools.size(); ++t) {
        const std::uint8_t* e = b + 70 * t;
        if (r.tools[t].name != bounded(e, 20))
          fail("a TDATA tool's name differs from its element");
        for (int i = 0; i < 3; ++i)
          if (!sameValue(r.tools[t].position_mm[i], bigEndianFloat(e + 58 + 4 * i)) ||
              !sameBits(r.position_mm[i], r.tools[0].position_mm[i]))
            fail("a TDATA tool's position differs from bytes 58..69, or the first tool's");
      }
    } else if (type == "POSITION") {
      if ((n != 12 && n != 24 && n != 28) || r.kind != MessageKind::Position)
        fail("a POSITION decoded from a body that is not 12, 24 or 28 bytes");
      for (int i = 0; i < 3; ++i)
        if (!sameValue(r.position_mm[i], bigEndianFloat(b + 4 * i)))
          fail("a POSITION's position differs from bytes 0..11");
    } else if (type == "NDARRAY") {
      const std::size_t dim = n >= 2 ? b[1] : 0;
      if (r.kind != MessageKind::Gradient || n < 2 || b[0] != 11 || n != 2 + 2 * dim + 24)
        fail("a Gradient from an NDARRAY that is not 3 float64");
      for (int i = 0; i < 3; ++i)
        if (!sameValue(r.gradient_mT_per_m[i], bigEndianDouble(b + 2 + 2 * dim + 8 * i)))
          fail("an NDARRAY's values differ from its data");
    } else if (type == "STATUS") {
      if (r.kind != MessageKind::Status || n < 31 || b[n - 1] != 0)
        fail("a Status from a STATUS body that is short or not NUL-terminated");
      if (r.statusCode != int(bigEndian(b, 2)) || r.statusName != bounded(b + 10, 20) ||
          r.text != std::string(reinterpret_cast<const char*>(b + 30)))
        fail("a STATUS's code, name or text differs from its body");
    } else {
      const std::size_t length = n >= 4 ? std::size_t(bigEndian(b + 2, 2)) : 0;
      if (n < 4 || 4 + length > n)
        fail("a STRING decoded from a body shorter than its length");
      const std::string text(reinterpret_cast<const char*>(b + 4), length);
      if (r.kind == MessageKind::String || r.kind == MessageKind::Command) {
        if (r.text != text)
          fail("a STRING's text differs from its body");
      } else if (r.kind != MessageKind::Ack) {
        fail("a STRING decoded as neither String, Command nor Ack");
      }
    }
  }
}

// splitmix64, for the cuts.
std::uint64_t nextRandom(std::uint64_t* state)
{
  std::uint64_t z = (*state += 0x9E3779B97F4A7C15ull);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

std::vector<std::uint8_t> packedString(const char* device, const char* text)
{
  igtl::StringMessage::Pointer m = igtl::StringMessage::New();
  m->SetDeviceName(device);
  m->SetTimeStamp(1, 0);
  m->SetString(text);
  m->Pack();
  const auto* p = static_cast<const std::uint8_t*>(m->GetPackPointer());
  return std::vector<std::uint8_t>(p, p + m->GetPackSize());
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  StreamParser whole;
  const Outcome reference = feedInPieces(data, size, {}, &whole);
  for (const Received& r : reference.messages)
    checkKind(r);
  if (reference.interrupted)
    checkKind(*reference.interrupted);
  checkAgainstFraming(data, size, reference);

  // Byte by byte.
  if (size <= 8192) {
    std::vector<std::size_t> cuts;
    for (std::size_t i = 1; i < size; ++i)
      cuts.push_back(i);
    expectSame(reference, feedInPieces(data, size, cuts), "fed byte by byte, other messages");
  }
  // Cut at places drawn from the input's hash: mostly short pieces around the
  // header's size, now and then a long one.
  std::uint64_t state = 14695981039346656037ull; // FNV-1a
  for (std::size_t i = 0; i < size; ++i)
    state = (state ^ data[i]) * 1099511628211ull;
  for (int round = 0; round < 2; ++round) {
    std::vector<std::size_t> cuts;
    for (std::size_t at = 0;;) {
      const std::uint64_t r = nextRandom(&state);
      at += (r & 7) == 0 ? 1 + (r >> 8) % 512 : 1 + (r >> 8) % (2 * StreamParser::kHeaderSize);
      if (at >= size)
        break;
      cuts.push_back(at);
    }
    expectSame(reference, feedInPieces(data, size, cuts), "fed in random pieces, other messages");
  }

  // The parser goes on after the input: a real STRING comes out whole, unless
  // the stream was not OpenIGTLink (then it is dropped).
  static const std::vector<std::uint8_t> probe = packedString("FuzzProbe", "after the input");
  whole.feed(probe.data(), probe.size());
  std::optional<Received> after = whole.next();
  if (reference.broken) {
    if (after || whole.midMessage())
      fail("a broken parser gave or kept something");
    return 0;
  }
  if (!after || after->kind != MessageKind::String || after->deviceName != "FuzzProbe" ||
      after->text != "after the input" || after->timestamp_s != 1.0 || whole.next() ||
      whole.midMessage())
    fail("after the input (and interrupted()), a real STRING did not come out whole");
  return 0;
}
