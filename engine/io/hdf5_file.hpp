#pragma once
// A thin RAII layer over the HDF5 C API: create a file, write typed datasets (in the run's own
// scalar type, float128 included) and string or number attributes, read them back.
#include "core/scalar.hpp"

#include <hdf5.h>

#include <cstdint>
#include <string>
#include <vector>

namespace brittle {

// HDF5 type for each scalar: the native ones, and for float128 an IEEE binary128 type
// (1 sign, 15 exponent, 112 mantissa bits, bias 16383) built field by field.
template <class S> hid_t hdf5_type();
template <> hid_t hdf5_type<float>();
template <> hid_t hdf5_type<double>();
template <> hid_t hdf5_type<long double>();
template <> hid_t hdf5_type<float128>();
template <> hid_t hdf5_type<DoubleDouble>();  // compound {hi, lo} of two doubles
template <> hid_t hdf5_type<Stochastic<float>>();
template <> hid_t hdf5_type<Stochastic<double>>();
template <> hid_t hdf5_type<std::int32_t>();
template <> hid_t hdf5_type<std::int64_t>();
template <> hid_t hdf5_type<std::uint8_t>();

// Created files live in memory (HDF5's core driver, no backing store) until save() writes
// their bytes with checked POSIX writes: a full disk is then an error we report, never a
// half-written file that the HDF5 library trips over when it shuts down.
class H5File {
 public:
  enum class Mode { Create, ReadOnly };
  // `userblock`: bytes reserved at the start of a created file (a power of two >= 512, or 0),
  // which HDF5 skips; the caller may fill them after saving.
  H5File(const std::string& path, Mode mode, hsize_t userblock = 0);
  ~H5File();
  H5File(const H5File&) = delete;
  H5File& operator=(const H5File&) = delete;

  // Datasets: `path` like "/snapshots/000/damage"; intermediate groups are created.
  template <class T> void write(const std::string& path, const std::vector<T>& data, const std::vector<hsize_t>& dims);
  template <class T> std::vector<T> read(const std::string& path) const;
  std::vector<hsize_t> shape(const std::string& path) const;
  bool exists(const std::string& path) const;

  // Attributes on an object (file root "/", group or dataset).
  void attribute(const std::string& object, const std::string& name, const std::string& value);
  void attribute(const std::string& object, const std::string& name, double value);
  void attribute(const std::string& object, const std::string& name, std::int64_t value);
  // Refuses (RunFailure) attributes longer than max_bytes, so a crafted file cannot make it allocate.
  std::string string_attribute(const std::string& object, const std::string& name, std::size_t max_bytes = 1u << 20) const;
  double double_attribute(const std::string& object, const std::string& name) const;

  void flush();
  // Created files: writes the file's bytes to `path` (fsync'd); throws RunFailure on any error.
  void save(const std::string& path);

 private:
  hid_t file_ = -1;
  std::string path_;
  hsize_t userblock_ = 0;
};

}  // namespace brittle
