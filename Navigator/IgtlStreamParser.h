#pragma once

// The link's OpenIGTLink stream parser, without sockets, threads or clocks:
// bytes in (in whatever pieces the transport delivers them), decoded messages
// out, as IgtlLink.h describes them (what is decoded, what is Other, what is
// Garbled). Connection uses one per connection; the fuzz target
// tests/fuzz/fuzz_igtl_stream.cpp drives it directly.
//
// The messages do not depend on how the stream was cut into pieces: feeding
// the same bytes whole or in chunks (calling next() until nullopt after each)
// gives the same messages in the same order. receivedAt_s is left 0: the
// caller stamps it.
//
// A header that is not OpenIGTLink (IgtlLink.h) comes out once as Garbled,
// and the parser is broken() from then on: nothing else comes out and fed
// bytes are dropped (there is no way to find the next message); the
// connection closes. Not thread-safe: one parser, one thread at a time.
#include "IgtlLink.h"

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace mrnav::link {

class StreamParser
{
public:
  StreamParser();

  // Appends received bytes (ignored once broken()).
  void feed(const void* bytes, std::size_t size);

  // The next complete message from the bytes fed so far; nullopt when it is
  // not complete yet (or the parser is broken()).
  std::optional<Received> next();

  // A header that is not OpenIGTLink was reported.
  bool broken() const { return broken_; }

  // Part of a message has been fed (a header not yet complete, or a body).
  bool midMessage() const;

  // The stream ended with midMessage(): Garbled, with the header's fields when
  // the header was complete, and `error` as the reason. The parser then
  // expects a header again, with nothing buffered.
  Received interrupted(const std::string& error);

  // The fixed OpenIGTLink header (IGTL_HEADER_SIZE).
  static constexpr std::size_t kHeaderSize = 58;

  // A header's fields, byte order converted.
  struct Header
  {
    unsigned version = 0;
    std::string type, device;
    std::uint64_t timestamp = 0, bodySize = 0, crc = 0;
  };

private:
  enum class State
  {
    Header,
    Body,
    Skip
  };

  std::size_t available() const { return rx_.size() - rxPos_; }
  const std::uint8_t* data() const { return rx_.data() + rxPos_; }
  void consume(std::size_t n);
  Received fromHeader() const;
  Received decode(const std::uint8_t* body, std::size_t size);

  std::vector<std::uint8_t> rx_; // bytes from rxPos_ on are unconsumed
  std::size_t rxPos_ = 0;
  State state_ = State::Header;
  std::uint8_t headerRaw_[kHeaderSize] = {};
  Header header_;
  std::uint64_t skipLeft_ = 0;
  Received skipResult_;
  bool broken_ = false;
};

} // namespace mrnav::link
