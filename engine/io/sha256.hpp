#pragma once
// SHA-256 through OpenSSL's libcrypto (not written by hand).
#include <cstdint>
#include <string>
#include <vector>

namespace brittle {

std::string sha256_hex(const void* data, std::size_t size);
inline std::string sha256_hex(const std::string& text) { return sha256_hex(text.data(), text.size()); }
inline std::string sha256_hex(const std::vector<std::uint8_t>& bytes) { return sha256_hex(bytes.data(), bytes.size()); }
// SHA-256 of a file's bytes; empty string if it cannot be read.
std::string sha256_file(const std::string& path);

}  // namespace brittle
