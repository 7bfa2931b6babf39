#include "pipeline/common/content_digest.h"

#include <array>
#include <cstdint>

namespace smc {

Sha256::Sha256() { sha256_init(&ctx_); }

Sha256& Sha256::Add(std::string_view bytes) {
  sha256_update(&ctx_, bytes.size(), reinterpret_cast<const std::uint8_t*>(bytes.data()));
  return *this;
}

Sha256& Sha256::Field(std::string_view bytes) {
  return Add(std::to_string(bytes.size())).Add(":").Add(bytes);
}

std::string Sha256::Hex() {
  std::array<std::uint8_t, SHA256_DIGEST_SIZE> digest{};
  sha256_digest(&ctx_, digest.size(), digest.data());
  static constexpr char kHex[] = "0123456789abcdef";
  std::string hex;
  hex.reserve(2 * digest.size());
  for (const std::uint8_t b : digest) {
    hex += kHex[b >> 4];
    hex += kHex[b & 15];
  }
  return hex;
}

std::string Sha256Hex(std::string_view bytes) { return Sha256().Add(bytes).Hex(); }

}  // namespace smc
