// The link's OpenIGTLink stream parser (IgtlStreamParser.h): headers checked,
// bodies checked for their layout before OpenIGTLink 1.11's unpackers read
// them, then unpacked by its message classes (CRC included).

#include "IgtlStreamParser.h"

#include "IgtlLinkInternal.h"

#include <igtlMessageHeader.h>
#include <igtlPositionMessage.h>
#include <igtlStatusMessage.h>
#include <igtlStringMessage.h>
#include <igtlTransformMessage.h>
#include <igtl_header.h>
#include <igtl_ndarray.h>
#include <igtl_util.h>

#include <pugixml.hpp>

#include <algorithm>
#include <cstring>
#include <map>

namespace mrnav::link {

namespace {

using detail::Vector3NDArrayMessage;

static_assert(StreamParser::kHeaderSize == IGTL_HEADER_SIZE, "the OpenIGTLink header size");

// Bodies of the decoded types larger than this are skipped and reported
// Garbled (the largest legitimate one is a 64 KiB STRING).
constexpr std::uint64_t kMaxDecodedBody = 1u << 20;
// A header announcing more than this is taken for a stream that is not
// OpenIGTLink (a 1 GiB IMAGE would pass).
constexpr std::uint64_t kMaxAnyBody = std::uint64_t(1) << 30;

double joinTimestamp(std::uint64_t ts)
{
  return double(ts >> 32) + double(ts & 0xFFFFFFFFu) / 4294967296.0;
}

std::string boundedString(const char* p, std::size_t maxLen)
{
  return std::string(p, strnlen(p, maxLen));
}

std::uint16_t readBigEndian16(const std::uint8_t* p)
{
  return std::uint16_t((p[0] << 8) | p[1]);
}

using Header = StreamParser::Header;

// false: not an OpenIGTLink header.
bool parseHeader(const std::uint8_t* raw, Header* out, std::string* why)
{
  igtl_header h;
  std::memcpy(&h, raw, IGTL_HEADER_SIZE);
  igtl_header_convert_byte_order(&h);
  out->version = h.version;
  out->type = boundedString(h.name, IGTL_HEADER_TYPE_SIZE);
  out->device = boundedString(h.device_name, IGTL_HEADER_NAME_SIZE);
  out->timestamp = h.timestamp;
  out->bodySize = h.body_size;
  out->crc = h.crc;
  if (h.version != 1 && h.version != 2) {
    *why = "not an OpenIGTLink stream: header version " + std::to_string(h.version);
    return false;
  }
  bool printable = !out->type.empty();
  for (unsigned char c : out->type)
    printable = printable && c >= 0x20 && c < 0x7F;
  if (!printable) {
    *why = "not an OpenIGTLink stream: the type name is not printable text";
    return false;
  }
  if (h.body_size > kMaxAnyBody) {
    *why = "not an OpenIGTLink stream: body size " + std::to_string(h.body_size);
    return false;
  }
  return true;
}

enum class Decoded
{
  Transform,
  Position,
  NDArray,
  Status,
  String,
  TrackingData,
  None
};

// TDATA: per tool its name (20 bytes), type, a reserved byte and the upper
// 3x4 of its matrix (12 float32, column by column: the translation last).
constexpr std::size_t kTrackingDataElement = 70;

Decoded decodedType(const Header& h)
{
  if (h.version != 1)
    return Decoded::None;
  if (h.type == "TRANSFORM")
    return Decoded::Transform;
  if (h.type == "POSITION")
    return Decoded::Position;
  if (h.type == "NDARRAY")
    return Decoded::NDArray;
  if (h.type == "STATUS")
    return Decoded::Status;
  if (h.type == "STRING")
    return Decoded::String;
  if (h.type == "TDATA")
    return Decoded::TrackingData;
  return Decoded::None;
}

// Checks the body layout so that the 1.11 unpackers cannot read past it.
// Empty: fine.
std::string checkBody(Decoded type, const std::uint8_t* body, std::size_t size)
{
  auto bad = [&](const std::string& what) {
    return what + " (body size " + std::to_string(size) + ")";
  };
  switch (type) {
    case Decoded::Transform:
      return size == 48 ? std::string() : bad("bad TRANSFORM body size, expected 48");
    case Decoded::TrackingData:
      return size > 0 && size % kTrackingDataElement == 0
               ? std::string()
               : bad("bad TDATA body size, expected a positive multiple of 70");
    case Decoded::Position:
      return size == 12 || size == 24 || size == 28
               ? std::string()
               : bad("bad POSITION body size, expected 12, 24 or 28");
    case Decoded::NDArray: {
      if (size < 2)
        return bad("bad NDARRAY body size");
      unsigned dim = body[1];
      if (size < 2 + 2 * std::size_t(dim))
        return bad("bad NDARRAY body size for dim " + std::to_string(dim));
      std::uint64_t elements = dim ? 1 : 0;
      for (unsigned i = 0; i < dim; ++i)
        elements *= readBigEndian16(body + 2 + 2 * i);
      std::uint32_t scalar = igtl_get_scalar_size(body[0]);
      if (body[0] == IGTL_NDARRAY_STYPE_TYPE_COMPLEX)
        scalar = 16;
      if (body[0] != IGTL_NDARRAY_STYPE_TYPE_FLOAT64 || elements != 3)
        return "NDARRAY not 3 doubles (scalar type " + std::to_string(body[0]) + ", " +
               std::to_string(elements) + " elements)";
      if (size != 2 + 2 * std::size_t(dim) + elements * scalar)
        return bad("bad NDARRAY body size for 3 doubles");
      return {};
    }
    case Decoded::Status:
      if (size < 31)
        return bad("bad STATUS body size, expected at least 31");
      return body[size - 1] == 0 ? std::string() : "STATUS message not NUL-terminated";
    case Decoded::String: {
      if (size < 4)
        return bad("bad STRING body size, expected at least 4");
      std::size_t length = readBigEndian16(body + 2);
      return 4 + length <= size ? std::string()
                                : bad("bad STRING body size for length " + std::to_string(length));
    }
    case Decoded::None:
      break;
  }
  return {};
}

// Parses <element Name=".." .../>: the attributes, Name included. Empty
// error: fine.
std::string parseElement(const std::string& text,
                         const char* element,
                         std::map<std::string, std::string>* attributes)
{
  pugi::xml_document doc;
  pugi::xml_parse_result result =
    doc.load_buffer(text.data(), text.size(), pugi::parse_default, pugi::encoding_utf8);
  if (!result)
    return std::string("bad XML: ") + result.description() + " at offset " +
           std::to_string(result.offset);
  pugi::xml_node root = doc.document_element();
  if (!root)
    return "bad XML: no element";
  if (std::strcmp(root.name(), element) != 0)
    return std::string("bad XML: root element <") + root.name() + ">, expected <" + element + ">";
  for (pugi::xml_attribute a : root.attributes())
    (*attributes)[a.name()] = a.value();
  if (!attributes->count("Name") || (*attributes)["Name"].empty())
    return std::string("bad XML: <") + element + "> without a Name";
  return {};
}

void decodeCommandString(Received* r)
{
  const bool isCommand = r->deviceName.rfind("CMD_", 0) == 0;
  const bool isAck = r->deviceName.rfind("ACK_", 0) == 0;
  if (!isCommand && !isAck) {
    r->kind = MessageKind::String;
    return;
  }
  std::map<std::string, std::string> attributes;
  std::string why = parseElement(r->text, isCommand ? "Command" : "CommandReply", &attributes);
  r->commandUid = r->deviceName.substr(4);
  if (!why.empty()) {
    r->kind = MessageKind::Garbled;
    r->error = (isCommand ? "command: " : "command reply: ") + why;
    return;
  }
  r->commandName = attributes["Name"];
  attributes.erase("Name");
  if (isCommand) {
    r->kind = MessageKind::Command;
    r->commandAttributes = std::move(attributes);
    return;
  }
  r->kind = MessageKind::Ack;
  auto status = attributes.find("Status");
  r->ackSuccess = status != attributes.end() && status->second == "SUCCESS";
  auto message = attributes.find("Message");
  if (message != attributes.end())
    r->text = message->second;
  r->commandAttributes = std::move(attributes);
}

} // namespace

StreamParser::StreamParser()
{
  detail::initialiseIgtl();
}

void StreamParser::feed(const void* bytes, std::size_t size)
{
  if (broken_ || size == 0)
    return;
  const auto* p = static_cast<const std::uint8_t*>(bytes);
  rx_.insert(rx_.end(), p, p + size);
}

void StreamParser::consume(std::size_t n)
{
  rxPos_ += n;
  if (rxPos_ == rx_.size()) {
    rx_.clear();
    rxPos_ = 0;
  } else if (rxPos_ > (1u << 16) && rxPos_ * 2 > rx_.size()) {
    rx_.erase(rx_.begin(), rx_.begin() + std::ptrdiff_t(rxPos_));
    rxPos_ = 0;
  }
}

bool StreamParser::midMessage() const
{
  return state_ != State::Header || available() > 0;
}

Received StreamParser::fromHeader() const
{
  Received r;
  r.typeName = header_.type;
  r.deviceName = header_.device;
  r.timestamp_s = joinTimestamp(header_.timestamp);
  return r;
}

Received StreamParser::interrupted(const std::string& error)
{
  Received r = state_ == State::Header ? Received() : fromHeader();
  r.kind = MessageKind::Garbled;
  r.error = error;
  rx_.clear();
  rxPos_ = 0;
  state_ = State::Header;
  return r;
}

std::optional<Received> StreamParser::next()
{
  for (;;) {
    if (broken_)
      return std::nullopt;
    if (state_ == State::Header) {
      if (available() < IGTL_HEADER_SIZE)
        return std::nullopt;
      std::memcpy(headerRaw_, data(), IGTL_HEADER_SIZE);
      consume(IGTL_HEADER_SIZE);
      std::string why;
      if (!parseHeader(headerRaw_, &header_, &why)) {
        Received r = fromHeader();
        r.kind = MessageKind::Garbled;
        r.error = why;
        broken_ = true; // no way to find the next message
        rx_.clear();
        rxPos_ = 0;
        return r;
      }
      Decoded type = decodedType(header_);
      if (type == Decoded::None || header_.bodySize > kMaxDecodedBody) {
        skipResult_ = fromHeader();
        if (type != Decoded::None) {
          skipResult_.kind = MessageKind::Garbled;
          skipResult_.error = "body size " + std::to_string(header_.bodySize) + " of a " +
                              header_.type + " exceeds " + std::to_string(kMaxDecodedBody);
        } else {
          skipResult_.kind = MessageKind::Other;
          if (header_.version != 1)
            skipResult_.error = "header version " + std::to_string(header_.version) +
                                " (protocol v3) is not decoded: protocol v2 only";
        }
        skipLeft_ = header_.bodySize;
        state_ = State::Skip;
      } else {
        state_ = State::Body;
      }
    }
    if (state_ == State::Skip) {
      std::size_t n = std::size_t(std::min<std::uint64_t>(skipLeft_, available()));
      consume(n);
      skipLeft_ -= n;
      if (skipLeft_ > 0)
        return std::nullopt;
      state_ = State::Header;
      Received r = std::move(skipResult_);
      skipResult_ = Received();
      return r;
    }
    // State::Body
    std::size_t size = std::size_t(header_.bodySize);
    if (available() < size)
      return std::nullopt;
    Received r = decode(data(), size);
    consume(size);
    state_ = State::Header;
    return r;
  }
}

Received StreamParser::decode(const std::uint8_t* body, std::size_t size)
{
  Received r = fromHeader();
  Decoded type = decodedType(header_);
  // The CRC first: a corrupted body is reported as such, not as whatever
  // its corrupted layout looks like.
  igtl_uint64 crc = crc64(const_cast<unsigned char*>(body), size, crc64(nullptr, 0, 0ULL));
  if (crc != header_.crc) {
    r.kind = MessageKind::Garbled;
    r.error = "bad CRC";
    return r;
  }
  std::string why = checkBody(type, body, size);
  if (!why.empty()) {
    r.kind = MessageKind::Garbled;
    r.error = why;
    return r;
  }
  igtl::MessageHeader::Pointer h = igtl::MessageHeader::New();
  h->InitPack();
  std::memcpy(h->GetPackPointer(), headerRaw_, IGTL_HEADER_SIZE);
  h->Unpack();

  auto unpack = [&](igtl::MessageBase* m) {
    m->SetMessageHeader(h);
    m->AllocatePack();
    if (m->GetPackBodySize() != int(size))
      return false;
    if (size > 0)
      std::memcpy(m->GetPackBodyPointer(), body, size);
    int flags = m->Unpack(1);
    return (flags & igtl::MessageHeader::UNPACK_BODY) != 0 || size == 0;
  };
  auto garbled = [&](const char* what) {
    r.kind = MessageKind::Garbled;
    r.error = what;
    return r;
  };

  switch (type) {
    case Decoded::Transform: {
      igtl::TransformMessage::Pointer m = igtl::TransformMessage::New();
      if (!unpack(m))
        return garbled("bad CRC");
      igtl::Matrix4x4 matrix;
      m->GetMatrix(matrix);
      r.kind = MessageKind::Position;
      r.position_mm = Eigen::Vector3d(matrix[0][3], matrix[1][3], matrix[2][3]);
      return r;
    }
    case Decoded::Position: {
      igtl::PositionMessage::Pointer m = igtl::PositionMessage::New();
      if (!unpack(m))
        return garbled("bad CRC");
      float p[3];
      m->GetPosition(p);
      r.kind = MessageKind::Position;
      r.position_mm = Eigen::Vector3d(p[0], p[1], p[2]);
      return r;
    }
    case Decoded::NDArray: {
      Vector3NDArrayMessage::Pointer m = Vector3NDArrayMessage::New();
      if (!unpack(m))
        return garbled("bad CRC");
      r.kind = MessageKind::Gradient;
      r.gradient_mT_per_m = m->values();
      return r;
    }
    case Decoded::Status: {
      igtl::StatusMessage::Pointer m = igtl::StatusMessage::New();
      if (!unpack(m))
        return garbled("bad CRC");
      r.kind = MessageKind::Status;
      r.statusCode = m->GetCode();
      // 1.11's GetErrorName may lack a NUL: read the 20 bytes directly.
      r.statusName = boundedString(reinterpret_cast<const char*>(body) + 10, 20);
      r.text = m->GetStatusString();
      return r;
    }
    case Decoded::String: {
      igtl::StringMessage::Pointer m = igtl::StringMessage::New();
      if (!unpack(m))
        return garbled("bad CRC");
      std::size_t length = readBigEndian16(body + 2);
      r.text.assign(reinterpret_cast<const char*>(body) + 4, length);
      decodeCommandString(&r);
      return r;
    }
    case Decoded::TrackingData: {
      // Read as the specification lays it out (the CRC and the size are
      // checked above): big-endian float32, the translation at 58..69.
      const auto readFloat = [](const std::uint8_t* p) {
        const std::uint32_t bits = (std::uint32_t(p[0]) << 24) | (std::uint32_t(p[1]) << 16) |
                                   (std::uint32_t(p[2]) << 8) | std::uint32_t(p[3]);
        float f;
        std::memcpy(&f, &bits, 4);
        return double(f);
      };
      for (std::size_t at = 0; at < size; at += kTrackingDataElement) {
        const std::uint8_t* e = body + at;
        TrackedTool tool;
        tool.name = boundedString(reinterpret_cast<const char*>(e), 20);
        tool.position_mm = Eigen::Vector3d(readFloat(e + 58), readFloat(e + 62), readFloat(e + 66));
        r.tools.push_back(std::move(tool));
      }
      r.kind = MessageKind::Position;
      r.position_mm = r.tools.front().position_mm;
      return r;
    }
    case Decoded::None:
      break;
  }
  r.kind = MessageKind::Other;
  return r;
}

} // namespace mrnav::link
