#pragma once
// A 64-bit FNV-1a checksum over a sequence of byte strings and numbers, for integrity checks of files we
// wrote ourselves (the DEM checkpoints): any damage to what was checksummed is found with probability
// 1 - 2^-64. Not a cryptographic hash; files from someone else also get a state check on load.
// Numbers are hashed by their IEEE-754 bit pattern, byte by byte from the least significant, so the
// value does not depend on the machine's byte order.
#include <cstdint>
#include <cstring>
#include <string>
#include <string_view>

namespace wallforce {

class Checksum {
 public:
  void add(std::string_view bytes) {
    add_length(bytes.size());
    for (unsigned char c : bytes) mix(c);
  }
  void add(double x) {
    std::uint64_t bits = 0;
    std::memcpy(&bits, &x, sizeof bits);
    add_word(bits);
  }
  void add_length(std::uint64_t n) { add_word(n); }  // separates fields, so "ab"+"c" differs from "a"+"bc"

  /// Sixteen lower-case hexadecimal digits.
  std::string hex() const {
    static const char digits[] = "0123456789abcdef";
    std::string out(16, '0');
    for (int k = 0; k < 16; ++k) out[15 - k] = digits[(state_ >> (4 * k)) & 0xF];
    return out;
  }

 private:
  void add_word(std::uint64_t w) {
    for (int k = 0; k < 8; ++k) mix(static_cast<unsigned char>(w >> (8 * k)));
  }
  void mix(unsigned char c) {
    state_ ^= c;
    state_ *= 0x100000001b3ULL;  // the FNV 64-bit prime
  }
  std::uint64_t state_ = 0xcbf29ce484222325ULL;  // the FNV-1a 64-bit offset basis
};

}  // namespace wallforce
