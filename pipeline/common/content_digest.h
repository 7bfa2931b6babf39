#pragma once
// SHA-256 of bytes, as 64 lowercase hex digits (nettle, Debian nettle-dev): the one content
// digest of the pipeline (the result store's keys, the input files a report read).
#include <string>
#include <string_view>

#include <nettle/sha2.h>

namespace smc {

class Sha256 {
 public:
  Sha256();
  Sha256& Add(std::string_view bytes);
  // A length-prefixed field, so that ("ab", "c") and ("a", "bc") differ.
  Sha256& Field(std::string_view bytes);
  std::string Hex();  // ends the digest; the object is reset

 private:
  sha256_ctx ctx_;
};

std::string Sha256Hex(std::string_view bytes);

}  // namespace smc
