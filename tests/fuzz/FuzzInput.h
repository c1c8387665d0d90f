// Turns libFuzzer's bytes into the values the targets need. Numbers come
// mostly from a palette of the values that break numerical code (NaN,
// infinities, signed zeros, denormals, the extremes, near-duplicates), so
// that short inputs reach them; otherwise from a small integer grid, which
// makes duplicates and collinear points likely, or from the raw bits.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <string>

namespace mrnav_fuzz {

class FuzzInput
{
public:
  FuzzInput(const std::uint8_t* data, std::size_t size) : data_(data), size_(size) {}

  bool empty() const { return position_ >= size_; }
  std::size_t remaining() const { return size_ - position_; }

  std::uint8_t byte() { return position_ < size_ ? data_[position_++] : 0; }

  // 0 .. count - 1.
  int choice(int count) { return count <= 1 ? 0 : byte() % count; }

  bool flag() { return (byte() & 1) != 0; }

  // A value near `typical` (grid steps of typical / 8 around it) or one of
  // the palette's.
  double number(double typical)
  {
    const std::uint8_t kind = byte();
    if (kind < 160) {
      return typical * (static_cast<int>(byte()) - 128) / 8.0;
    }
    if (kind < 240) {
      return palette(kind - 160, typical);
    }
    double raw = 0.0;
    std::uint8_t bits[sizeof raw];
    for (auto& b : bits) {
      b = byte();
    }
    std::memcpy(&raw, bits, sizeof raw);
    return raw;
  }

  // A positive quantity around `typical`, with the palette's exceptions.
  double positive(double typical)
  {
    const std::uint8_t kind = byte();
    if (kind < 200) {
      return typical * (1 + byte()) / 64.0;
    }
    return palette(kind - 200, typical);
  }

  std::string rest()
  {
    std::string text(reinterpret_cast<const char*>(data_ + position_), size_ - position_);
    position_ = size_;
    return text;
  }

private:
  static double palette(int index, double typical)
  {
    using limits = std::numeric_limits<double>;
    switch (index % 20) {
      case 0:
        return limits::quiet_NaN();
      case 1:
        return limits::infinity();
      case 2:
        return -limits::infinity();
      case 3:
        return 0.0;
      case 4:
        return -0.0;
      case 5:
        return limits::denorm_min();
      case 6:
        return limits::min();
      case 7:
        return limits::max();
      case 8:
        return -limits::max();
      case 9:
        return limits::epsilon();
      case 10:
        return typical * (1 + limits::epsilon());
      case 11:
        return -typical;
      case 12:
        return typical * 1e-12;
      case 13:
        return typical * 1e12;
      case 14:
        return 1e300;
      case 15:
        return -1e-300;
      case 16:
        return typical;
      case 17:
        return 2 * typical;
      case 18:
        return static_cast<double>(std::numeric_limits<long long>::max());
      default:
        return 9.007199254740993e15; // 2^53 + 1
    }
  }

  const std::uint8_t* data_;
  std::size_t size_;
  std::size_t position_ = 0;
};

// A finding that is not a crash (a broken promise of the function under
// test): abort, so that libFuzzer saves the input.
[[noreturn]] inline void fail(const char* what)
{
  std::fprintf(stderr, "fuzz invariant broken: %s\n", what);
  std::abort();
}

} // namespace mrnav_fuzz
