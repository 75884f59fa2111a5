// SHA-256 (io/sha256.hpp) against published digests: the examples of NIST FIPS 180-2, Appendix B
// (B.1 "abc", B.2 the 448-bit message, B.3 one million "a"), and the empty message of the SHA-256
// short-message test vectors of NIST's Cryptographic Algorithm Validation Program (length 0).
// The file form is checked on the same messages; one million bytes span several of the 64 KiB
// blocks it reads at a time.
#include "io/sha256.hpp"

#include "support/test_support.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <fstream>
#include <string>
#include <vector>

namespace {

using namespace brittle;

struct Vector {
  std::string message, digest;
};
const std::vector<Vector> kVectors = {
    {"", "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855"},
    {"abc", "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad"},
    {"abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq",
     "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1"},
    {std::string(1000000, 'a'), "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0"},
};

TEST(Sha256, PublishedDigestsOfTextAndBytes) {
  for (const auto& v : kVectors) {
    EXPECT_EQ(sha256_hex(v.message), v.digest) << v.message.size() << " bytes";
    EXPECT_EQ(sha256_hex(std::vector<std::uint8_t>(v.message.begin(), v.message.end())), v.digest);
    EXPECT_EQ(sha256_hex(v.message.data(), v.message.size()), v.digest);
  }
}

TEST(Sha256, PublishedDigestsOfFiles) {
  test::TempDir dir;
  for (const auto& v : kVectors) {
    const std::string path = dir.file("message");
    std::ofstream(path, std::ios::binary | std::ios::trunc) << v.message;
    EXPECT_EQ(sha256_file(path), v.digest) << v.message.size() << " bytes";
  }
}

TEST(Sha256, AFileThatCannotBeReadHasNoDigest) {
  test::TempDir dir;
  EXPECT_EQ(sha256_file(dir.file("absent")), "");  // the header: empty if it cannot be read
}

}  // namespace
