#pragma once
// SHA-256 (FIPS 180-4) of a byte string, as 64 lowercase hexadecimal digits: binds a design
// file to the proof log it names (a changed or replaced log no longer matches).
#include <string>

namespace pbound {

std::string sha256_hex(const std::string& bytes);

}  // namespace pbound
