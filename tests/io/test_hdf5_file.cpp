// H5File (io/hdf5_file.hpp): datasets and attributes written, saved and read back from the saved
// file (values bit for bit, shapes, the HDF5 types stored), the user block, and the errors the
// header and io/hdf5_file.cpp document. The stored types are read with the HDF5 C API itself, so
// a file is checked as another reader would see it, not only through H5File.
#include "io/hdf5_file.hpp"

#include "core/errors.hpp"
#include "core/scalar.hpp"
#include "io/io_support.hpp"
#include "support/test_support.hpp"

#include <gtest/gtest.h>

#include <hdf5.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <limits>
#include <string>
#include <type_traits>
#include <vector>

namespace {

using namespace brittle;
namespace fs = std::filesystem;

// Equal bits: a scalar's significant bytes (core/scalar.hpp), an integer's value.
template <class T> bool same_bits(const T& a, const T& b) {
  if constexpr (std::is_integral_v<T>) return a == b;
  else return std::memcmp(&a, &b, ScalarTraits<T>::significant_bytes) == 0;
}

// Writes `values` with `dims` as /group/values, saves the file and reads it back from disk.
template <class T> std::vector<T> saved_and_read(const test::TempDir& dir, const std::vector<T>& values,
                                                 const std::vector<hsize_t>& dims) {
  const std::string path = dir.file("values.h5");
  {
    H5File out(path, H5File::Mode::Create);
    out.write("/group/values", values, dims);
    out.save(path);
  }
  const H5File in(path, H5File::Mode::ReadOnly);
  EXPECT_EQ(in.shape("/group/values"), dims);
  return in.read<T>("/group/values");
}

template <class T> void expect_same_bits(const std::vector<T>& read, const std::vector<T>& written) {
  ASSERT_EQ(read.size(), written.size());
  for (size_t i = 0; i < read.size(); ++i) EXPECT_TRUE(same_bits(read[i], written[i])) << "value " << i;
}

// A floating type's awkward values: zero and negative zero (equal as numbers, not as bits), 1/3
// (its binary expansion 0.0101... never ends, so the rounded value uses every mantissa bit and a
// narrower type on the way would show), the smallest subnormal, the largest finite, and a NaN.
template <class T> std::vector<T> awkward_values() {
  using L = std::numeric_limits<T>;
  return {T(0), -T(0), T(1) / T(3), -T(1) / T(3), L::denorm_min(), L::max(), L::quiet_NaN()};
}

// A dataset of a saved file opened with the HDF5 C API: its stored type, and its values read as
// another reader would.
struct StoredType {
  explicit StoredType(const std::string& file, const std::string& dataset) {
    file_ = H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    set_ = H5Dopen2(file_, dataset.c_str(), H5P_DEFAULT);
    type = H5Dget_type(set_);
  }
  ~StoredType() {
    H5Tclose(type);
    H5Dclose(set_);
    H5Fclose(file_);
  }
  // The dataset read with the memory type `memory` (HDF5 converts if it differs from the stored one).
  template <class M> std::vector<M> read_as(hid_t memory, size_t count) const {
    std::vector<M> out(count);
    EXPECT_GE(H5Dread(set_, memory, H5S_ALL, H5S_ALL, H5P_DEFAULT, out.data()), 0);
    return out;
  }
  hid_t type = -1;

 private:
  hid_t file_ = -1, set_ = -1;
};

TEST(Hdf5File, NativeScalarsRoundTripBitForBitWithTheirShapeAndType) {
  test::TempDir dir;
  const std::vector<hsize_t> dims = {7};
  expect_same_bits(saved_and_read(dir, awkward_values<float>(), dims), awkward_values<float>());
  EXPECT_GT(H5Tequal(StoredType(dir.file("values.h5"), "/group/values").type, H5T_NATIVE_FLOAT), 0);
  expect_same_bits(saved_and_read(dir, awkward_values<double>(), dims), awkward_values<double>());
  EXPECT_GT(H5Tequal(StoredType(dir.file("values.h5"), "/group/values").type, H5T_NATIVE_DOUBLE), 0);
  expect_same_bits(saved_and_read(dir, awkward_values<long double>(), dims), awkward_values<long double>());
  EXPECT_GT(H5Tequal(StoredType(dir.file("values.h5"), "/group/values").type, H5T_NATIVE_LDOUBLE), 0);
}

TEST(Hdf5File, IntegersRoundTripWithTheirShapeAndType) {
  test::TempDir dir;
  // The ends of each type's range and values on either side of zero, as a (2, 3) array.
  const std::vector<hsize_t> dims = {2, 3};
  const std::vector<std::int32_t> i32 = {INT32_MIN, -1, 0, 1, 7, INT32_MAX};
  EXPECT_EQ(saved_and_read(dir, i32, dims), i32);
  EXPECT_GT(H5Tequal(StoredType(dir.file("values.h5"), "/group/values").type, H5T_NATIVE_INT32), 0);
  const std::vector<std::int64_t> i64 = {INT64_MIN, -1, 0, 1, std::int64_t(1) << 40, INT64_MAX};
  EXPECT_EQ(saved_and_read(dir, i64, dims), i64);
  EXPECT_GT(H5Tequal(StoredType(dir.file("values.h5"), "/group/values").type, H5T_NATIVE_INT64), 0);
  const std::vector<std::uint8_t> u8 = {0, 1, 127, 128, 254, 255};
  EXPECT_EQ(saved_and_read(dir, u8, dims), u8);
  EXPECT_GT(H5Tequal(StoredType(dir.file("values.h5"), "/group/values").type, H5T_NATIVE_UINT8), 0);
}

TEST(Hdf5File, ThreeDimensionalShapesAreKept) {
  // A vector field as the snapshots store it, (ny, nx, 2) (io/recording.hpp): 2 x 3 x 2 values.
  test::TempDir dir;
  const std::vector<double> values = {0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11};
  EXPECT_EQ(saved_and_read(dir, values, {2, 3, 2}), values);
}

TEST(Hdf5File, LongDoublePaddingIsWrittenAsZeros) {
  // x87 long double: 10 significant bytes of 16 (core/scalar.hpp). The writer stores the other 6 as
  // zeros whatever memory held (io/hdf5_file.cpp), so a file's bytes depend on the values alone.
  static_assert(sizeof(long double) == 16 && ScalarTraits<long double>::significant_bytes == 10);
  test::TempDir dir;
  std::vector<long double> values(3);
  for (size_t i = 0; i < values.size(); ++i) {
    std::memset(&values[i], 0xff, sizeof(long double));  // padding full of ones
    const long double v = (long double)(i + 1) / 3;
    std::memcpy(&values[i], &v, 10);
  }
  saved_and_read(dir, values, {3});
  // Read with the stored type itself: no conversion, the stored bytes as they are.
  const StoredType stored(dir.file("values.h5"), "/group/values");
  const auto raw = stored.read_as<unsigned char>(H5T_NATIVE_LDOUBLE, values.size() * 16);
  for (size_t i = 0; i < values.size(); ++i) {
    EXPECT_EQ(std::memcmp(&raw[16 * i], &values[i], 10), 0) << "value " << i;
    for (size_t b = 10; b < 16; ++b) EXPECT_EQ(raw[16 * i + b], 0) << "value " << i << ", byte " << b;
  }
}

TEST(Hdf5File, Float128IsStoredAsIeeeBinary128) {
  test::TempDir dir;
  // 1 + 2^-100 needs 101 mantissa bits: more than long double's 64, fewer than binary128's 113.
  using L = std::numeric_limits<float128>;
  const std::vector<float128> values = {float128(1) + float128(std::ldexp(1.0, -100)), float128(1) / 3, -float128(2) / 7,
                                        -float128(0), L::min(), L::denorm_min(), L::max()};
  expect_same_bits(saved_and_read(dir, values, {hsize_t(values.size())}), values);
  // IEEE 754 binary128, as the header says: sign bit 127, 15 exponent bits at 112, 112 mantissa
  // bits at 0, bias 2^14 - 1 = 16383.
  const StoredType stored(dir.file("values.h5"), "/group/values");
  EXPECT_EQ(H5Tget_class(stored.type), H5T_FLOAT);
  EXPECT_EQ(H5Tget_size(stored.type), 16u);
  size_t sign = 0, exponent_at = 0, exponent_bits = 0, mantissa_at = 0, mantissa_bits = 0;
  H5Tget_fields(stored.type, &sign, &exponent_at, &exponent_bits, &mantissa_at, &mantissa_bits);
  EXPECT_EQ(sign, 127u);
  EXPECT_EQ(exponent_at, 112u);
  EXPECT_EQ(exponent_bits, 15u);
  EXPECT_EQ(mantissa_at, 0u);
  EXPECT_EQ(mantissa_bits, 112u);
  EXPECT_EQ(H5Tget_ebias(stored.type), 16383u);
}

TEST(Hdf5File, Float128IsReadByAnotherReaderAsTheSameNumbers) {
  // HDF5 converts the stored binary128 to a native double for a reader that asks for one (as
  // h5dump and the viewers do). Values
  // that are exact doubles (powers of two far apart, a negative, zero) must come back exactly: a
  // wrong bias would scale them by a power of two, a wrong sign or mantissa field would show too.
  test::TempDir dir;
  const std::vector<double> exact = {1.5, -0.25, std::ldexp(1.0, -1000), std::ldexp(3.0, 1000), 0.0};
  std::vector<float128> values;
  for (double v : exact) values.push_back(float128(v));
  saved_and_read(dir, values, {hsize_t(values.size())});
  EXPECT_EQ(StoredType(dir.file("values.h5"), "/group/values").read_as<double>(H5T_NATIVE_DOUBLE, exact.size()), exact);
  EXPECT_EQ(H5File(dir.file("values.h5"), H5File::Mode::ReadOnly).read<double>("/group/values"), exact);  // the same through H5File
}

TEST(Hdf5File, DoubleDoubleIsACompoundOfItsTwoDoubles) {
  // hi + lo with lo far below hi's last bit (2^-60 < 2^-52 = 1's ulp): both must be kept.
  test::TempDir dir;
  const std::vector<DoubleDouble> values = {DoubleDouble(1.0, std::ldexp(1.0, -60)), DoubleDouble(-3.0, -std::ldexp(1.0, -70))};
  expect_same_bits(saved_and_read(dir, values, {2}), values);
  // A reader that knows only doubles asks for the member "hi" alone (io/hdf5_file.cpp) and gets the leading doubles.
  const StoredType stored(dir.file("values.h5"), "/group/values");
  ASSERT_EQ(H5Tget_class(stored.type), H5T_COMPOUND);
  ASSERT_EQ(H5Tget_nmembers(stored.type), 2);
  const hid_t hi = H5Tcreate(H5T_COMPOUND, sizeof(double));
  H5Tinsert(hi, "hi", 0, H5T_NATIVE_DOUBLE);
  EXPECT_EQ(stored.read_as<double>(hi, 2), (std::vector<double>{1.0, -3.0}));
  H5Tclose(hi);
}

TEST(Hdf5File, AMissingDatasetIsARunFailureNamingIt) {
  test::TempDir dir;
  const std::string path = dir.file("one.h5");
  {
    H5File out(path, H5File::Mode::Create);
    out.write("/a/b", std::vector<double>{1, 2}, {2});
    out.save(path);
  }
  const H5File in(path, H5File::Mode::ReadOnly);
  EXPECT_EQ(test::message_of<RunFailure>([&] { in.read<double>("/a/c"); }), "HDF5: no dataset /a/c");
  EXPECT_EQ(test::message_of<RunFailure>([&] { in.shape("/x/y"); }), "HDF5: no dataset /x/y");
  // exists() walks the path a link at a time, so a missing parent is an answer, not an error.
  EXPECT_TRUE(in.exists("/a/b"));
  EXPECT_TRUE(in.exists("/a"));  // the intermediate group write() created
  EXPECT_FALSE(in.exists("/a/c"));
  EXPECT_FALSE(in.exists("/x/y/z"));
}

TEST(Hdf5File, AWrongNumberOfValuesIsRefused) {
  test::TempDir dir;
  H5File out(dir.file("x.h5"), H5File::Mode::Create);
  EXPECT_EQ(test::message_of<RunFailure>([&] { out.write("/x", std::vector<double>{1, 2, 3}, {2, 2}); }),
            "HDF5: dataset /x has the wrong number of values");
  EXPECT_FALSE(out.exists("/x"));
}

TEST(Hdf5File, AMissingFileIsARunFailureNamingIt) {
  test::TempDir dir;
  const std::string path = dir.file("absent.h5");
  EXPECT_EQ(test::message_of<RunFailure>([&] { H5File file(path, H5File::Mode::ReadOnly); }), "HDF5: cannot open " + path);
}

TEST(Hdf5File, ACreatedFileTouchesTheDiskOnlyWhenSaved) {
  // The core driver without a backing store (the header): nothing at the path until save().
  test::TempDir dir;
  const std::string path = dir.file("memory.h5");
  H5File out(path, H5File::Mode::Create);
  out.write("/x", std::vector<double>{1}, {1});
  out.flush();
  EXPECT_FALSE(fs::exists(path));
  out.save(path);
  EXPECT_TRUE(fs::exists(path));
  const std::string elsewhere = dir.file("missing-dir/memory.h5");
  EXPECT_EQ(test::message_of<RunFailure>([&] { out.save(elsewhere); }),
            "cannot create " + elsewhere + ": " + std::strerror(ENOENT));
}

TEST(Hdf5File, TheUserBlockIsReservedInFrontOfTheSuperblock) {
  // HDF5 File Format Specification, "Format Signature and Superblock": the signature
  // \211 H D F \r \n \032 \n is looked for at byte 0, 512, 1024, ...; a 512-byte user block puts
  // it at 512, and the writer leaves the block's bytes zero for the caller (the header).
  test::TempDir dir;
  const std::string path = dir.file("block.h5");
  {
    H5File out(path, H5File::Mode::Create, 512);
    out.write("/x", std::vector<std::int64_t>{42}, {1});
    out.save(path);
  }
  const std::string bytes = test::read_file(path);
  ASSERT_GT(bytes.size(), 520u);
  EXPECT_EQ(bytes.substr(0, 512), std::string(512, '\0'));
  EXPECT_EQ(bytes.substr(512, 8), std::string("\211HDF\r\n\032\n", 8));
  EXPECT_EQ(H5File(path, H5File::Mode::ReadOnly).read<std::int64_t>("/x"), std::vector<std::int64_t>{42});
}

TEST(Hdf5File, AttributesRoundTrip) {
  test::TempDir dir;
  const std::string path = dir.file("attributes.h5");
  const std::string text = "{\"scene\": [1, 2]} \xc2\xb5s, tab\there";  // JSON, UTF-8 (micro sign), a tab
  {
    H5File out(path, H5File::Mode::Create);
    out.write("/data/x", std::vector<double>{1}, {1});
    out.attribute("/", "text", text);
    out.attribute("/", "empty", std::string());
    out.attribute("/data/x", "third", 1.0 / 3.0);
    out.attribute("/data", "count", std::int64_t(-(std::int64_t(1) << 62)));
    out.save(path);
  }
  const H5File in(path, H5File::Mode::ReadOnly);
  EXPECT_EQ(in.string_attribute("/", "text"), text);
  EXPECT_EQ(in.string_attribute("/", "empty"), "");
  const double third = in.double_attribute("/data/x", "third"), expected = 1.0 / 3.0;
  EXPECT_EQ(std::memcmp(&third, &expected, sizeof third), 0);
  // H5File has no integer reader: the C API reads the int64 attribute, as another reader would.
  const hid_t file = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  const hid_t attr = H5Aopen_by_name(file, "/data", "count", H5P_DEFAULT, H5P_DEFAULT);
  const hid_t type = H5Aget_type(attr);
  EXPECT_GT(H5Tequal(type, H5T_NATIVE_INT64), 0);
  std::int64_t count = 0;
  EXPECT_GE(H5Aread(attr, H5T_NATIVE_INT64, &count), 0);
  EXPECT_EQ(count, -(std::int64_t(1) << 62));
  H5Tclose(type);
  H5Aclose(attr);
  H5Fclose(file);
}

TEST(Hdf5File, AttributeErrorsNameTheAttributeAndObject) {
  test::TempDir dir;
  const std::string path = dir.file("attributes.h5");
  {
    H5File out(path, H5File::Mode::Create);
    out.attribute("/", "ten", std::string("0123456789"));
    out.attribute("/", "number", 2.5);
    EXPECT_EQ(test::message_of<RunFailure>([&] { out.attribute("/missing", "a", 1.0); }), "HDF5: no object /missing");
    out.save(path);
  }
  const H5File in(path, H5File::Mode::ReadOnly);
  EXPECT_EQ(in.string_attribute("/", "ten", 10), "0123456789");  // the bound is inclusive
  EXPECT_EQ(test::message_of<RunFailure>([&] { in.string_attribute("/", "ten", 9); }),
            "HDF5: attribute ten on / is not a string of at most 9 bytes");
  EXPECT_EQ(test::message_of<RunFailure>([&] { in.string_attribute("/", "number"); }),
            "HDF5: attribute number on / is not a string of at most 1048576 bytes");  // 1 << 20, the default
  EXPECT_EQ(test::message_of<RunFailure>([&] { in.string_attribute("/", "absent"); }), "HDF5: no attribute absent on /");
  EXPECT_EQ(test::message_of<RunFailure>([&] { in.double_attribute("/", "absent"); }), "HDF5: attribute absent on /");
}

}  // namespace
