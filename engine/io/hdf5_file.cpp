#include "io/hdf5_file.hpp"

#include "core/errors.hpp"
#include "core/scalar.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <type_traits>

namespace brittle {
namespace {

hid_t make_float128_type() {
  hid_t t = H5Tcopy(H5T_IEEE_F64LE);
  H5Tset_size(t, 16);
  H5Tset_precision(t, 128);
  H5Tset_fields(t, 127, 112, 15, 0, 112);  // sign bit, exponent position and size, mantissa
  H5Tset_ebias(t, 16383);
  H5Tset_norm(t, H5T_NORM_IMPLIED);
  H5Tlock(t);
  return t;
}

// A double-double as its two doubles, a compound {hi, lo} (readers take hi, or
// hi + lo in a wider type; runs also write a `_f64` copy for viewers).
hid_t make_double_double_type() {
  hid_t t = H5Tcreate(H5T_COMPOUND, sizeof(DoubleDouble));
  H5Tinsert(t, "hi", 0, H5T_NATIVE_DOUBLE);
  H5Tinsert(t, "lo", sizeof(double), H5T_NATIVE_DOUBLE);
  H5Tlock(t);
  return t;
}

void check(herr_t status, const std::string& what) {
  if (status < 0) throw RunFailure("HDF5: " + what);
}

hid_t open_object(hid_t file, const std::string& path) {
  hid_t obj = H5Oopen(file, path.c_str(), H5P_DEFAULT);
  if (obj < 0) throw RunFailure("HDF5: no object " + path);
  return obj;
}

}  // namespace

template <> hid_t hdf5_type<float>() { return H5T_NATIVE_FLOAT; }
template <> hid_t hdf5_type<double>() { return H5T_NATIVE_DOUBLE; }
template <> hid_t hdf5_type<long double>() { return H5T_NATIVE_LDOUBLE; }
template <> hid_t hdf5_type<float128>() {
  static const hid_t t = make_float128_type();
  return t;
}
template <> hid_t hdf5_type<DoubleDouble>() {
  static const hid_t t = make_double_double_type();
  return t;
}
template <> hid_t hdf5_type<Stochastic<float>>() { return H5T_NATIVE_FLOAT; }  // the same bits as T
template <> hid_t hdf5_type<Stochastic<double>>() { return H5T_NATIVE_DOUBLE; }
template <> hid_t hdf5_type<std::int32_t>() { return H5T_NATIVE_INT32; }
template <> hid_t hdf5_type<std::int64_t>() { return H5T_NATIVE_INT64; }
template <> hid_t hdf5_type<std::uint8_t>() { return H5T_NATIVE_UINT8; }

H5File::H5File(const std::string& path, Mode mode, hsize_t userblock) : path_(path), userblock_(userblock) {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);  // errors come back as exceptions, not stderr noise
  if (mode == Mode::Create) {
    hid_t fcpl = H5Pcreate(H5P_FILE_CREATE);
    if (userblock) H5Pset_userblock(fcpl, userblock);
    hid_t fapl = H5Pcreate(H5P_FILE_ACCESS);
    H5Pset_fapl_core(fapl, 1 << 20, 0);  // grow by 1 MiB; never touch the disk
    file_ = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, fcpl, fapl);
    H5Pclose(fapl);
    H5Pclose(fcpl);
  } else {
    file_ = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  }
  if (file_ < 0) throw RunFailure("HDF5: cannot " + std::string(mode == Mode::Create ? "create " : "open ") + path);
}

H5File::~H5File() {
  if (file_ >= 0) H5Fclose(file_);
}

void H5File::flush() { check(H5Fflush(file_, H5F_SCOPE_LOCAL), "flush " + path_); }

void H5File::save(const std::string& path) {
  flush();
  const ssize_t size = H5Fget_file_image(file_, nullptr, 0);
  if (size < 0) throw RunFailure("HDF5: cannot take the image of " + path_);
  // The image starts at the superblock; the user block in front of it is ours to write (zeros).
  std::vector<unsigned char> image(userblock_ + static_cast<size_t>(size), 0);
  if (H5Fget_file_image(file_, image.data() + userblock_, size_t(size)) != size)
    throw RunFailure("HDF5: cannot copy " + path_);
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) throw RunFailure("cannot create " + path + ": " + std::strerror(errno));
  size_t done = 0;
  while (done < image.size()) {
    const ssize_t n = ::write(fd, image.data() + done, image.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      const std::string reason = n < 0 ? std::strerror(errno) : "short write";
      ::close(fd);
      ::unlink(path.c_str());
      throw RunFailure("cannot write " + path + ": " + reason);
    }
    done += size_t(n);
  }
  if (::fsync(fd) != 0 || ::close(fd) != 0) {
    const std::string reason = std::strerror(errno);
    ::unlink(path.c_str());
    throw RunFailure("cannot write " + path + ": " + reason);
  }
}

template <class T>
void H5File::write(const std::string& path, const std::vector<T>& data, const std::vector<hsize_t>& dims) {
  hsize_t count = 1;
  for (auto d : dims) count *= d;
  if (count != data.size()) throw RunFailure("HDF5: dataset " + path + " has the wrong number of values");
  hid_t lcpl = H5Pcreate(H5P_LINK_CREATE);
  H5Pset_create_intermediate_group(lcpl, 1);
  hid_t space = H5Screate_simple(int(dims.size()), dims.data(), nullptr);
  hid_t set = H5Dcreate2(file_, path.c_str(), hdf5_type<T>(), space, lcpl, H5P_DEFAULT, H5P_DEFAULT);
  H5Pclose(lcpl);
  if (set < 0) {
    H5Sclose(space);
    throw RunFailure("HDF5: cannot create " + path);
  }
  herr_t status;
  if constexpr (std::is_same_v<T, long double>) {
    // x87 long double uses 10 of its 16 bytes; the other 6 are whatever memory held (they differed
    // between a serial and a 3-rank run's damage field): written as zeros, so the file's bytes
    // depend on the values alone.
    std::vector<unsigned char> bytes(data.size() * sizeof(T), 0);
    for (std::size_t i = 0; i < data.size(); ++i)
      std::memcpy(bytes.data() + i * sizeof(T), &data[i], ScalarTraits<T>::significant_bytes);
    status = H5Dwrite(set, hdf5_type<T>(), H5S_ALL, H5S_ALL, H5P_DEFAULT, bytes.data());
  } else {
    status = H5Dwrite(set, hdf5_type<T>(), H5S_ALL, H5S_ALL, H5P_DEFAULT, data.data());
  }
  H5Dclose(set);
  H5Sclose(space);
  check(status, "write " + path + " (disk full?)");
}

template <class T> std::vector<T> H5File::read(const std::string& path) const {
  hid_t set = H5Dopen2(file_, path.c_str(), H5P_DEFAULT);
  if (set < 0) throw RunFailure("HDF5: no dataset " + path);
  hid_t space = H5Dget_space(set);
  const hssize_t count = H5Sget_simple_extent_npoints(space);
  std::vector<T> out(count > 0 ? size_t(count) : 0);
  const herr_t status = H5Dread(set, hdf5_type<T>(), H5S_ALL, H5S_ALL, H5P_DEFAULT, out.data());
  H5Sclose(space);
  H5Dclose(set);
  check(status, "read " + path);
  return out;
}

std::vector<hsize_t> H5File::shape(const std::string& path) const {
  hid_t set = H5Dopen2(file_, path.c_str(), H5P_DEFAULT);
  if (set < 0) throw RunFailure("HDF5: no dataset " + path);
  hid_t space = H5Dget_space(set);
  const int rank = H5Sget_simple_extent_ndims(space);
  std::vector<hsize_t> dims(rank > 0 ? rank : 0);
  if (rank > 0) H5Sget_simple_extent_dims(space, dims.data(), nullptr);
  H5Sclose(space);
  H5Dclose(set);
  return dims;
}

bool H5File::exists(const std::string& path) const {
  // Walk the path one link at a time: H5Lexists needs every parent to exist.
  std::string partial;
  size_t start = 1;
  while (start <= path.size()) {
    const size_t slash = path.find('/', start);
    partial = path.substr(0, slash);
    if (H5Lexists(file_, partial.c_str(), H5P_DEFAULT) <= 0) return false;
    if (slash == std::string::npos) break;
    start = slash + 1;
  }
  return true;
}

void H5File::attribute(const std::string& object, const std::string& name, const std::string& value) {
  hid_t obj = open_object(file_, object);
  hid_t type = H5Tcopy(H5T_C_S1);
  H5Tset_size(type, value.size() ? value.size() : 1);
  hid_t space = H5Screate(H5S_SCALAR);
  hid_t attr = H5Acreate2(obj, name.c_str(), type, space, H5P_DEFAULT, H5P_DEFAULT);
  const herr_t status = H5Awrite(attr, type, value.size() ? value.c_str() : "");
  H5Aclose(attr);
  H5Sclose(space);
  H5Tclose(type);
  H5Oclose(obj);
  check(status, "attribute " + name);
}

void H5File::attribute(const std::string& object, const std::string& name, double value) {
  hid_t obj = open_object(file_, object);
  hid_t space = H5Screate(H5S_SCALAR);
  hid_t attr = H5Acreate2(obj, name.c_str(), H5T_NATIVE_DOUBLE, space, H5P_DEFAULT, H5P_DEFAULT);
  const herr_t status = H5Awrite(attr, H5T_NATIVE_DOUBLE, &value);
  H5Aclose(attr);
  H5Sclose(space);
  H5Oclose(obj);
  check(status, "attribute " + name);
}

void H5File::attribute(const std::string& object, const std::string& name, std::int64_t value) {
  hid_t obj = open_object(file_, object);
  hid_t space = H5Screate(H5S_SCALAR);
  hid_t attr = H5Acreate2(obj, name.c_str(), H5T_NATIVE_INT64, space, H5P_DEFAULT, H5P_DEFAULT);
  const herr_t status = H5Awrite(attr, H5T_NATIVE_INT64, &value);
  H5Aclose(attr);
  H5Sclose(space);
  H5Oclose(obj);
  check(status, "attribute " + name);
}

std::string H5File::string_attribute(const std::string& object, const std::string& name, std::size_t max_bytes) const {
  hid_t obj = open_object(file_, object);
  hid_t attr = H5Aopen(obj, name.c_str(), H5P_DEFAULT);
  if (attr < 0) {
    H5Oclose(obj);
    throw RunFailure("HDF5: no attribute " + name + " on " + object);
  }
  hid_t type = H5Aget_type(attr);
  const size_t size = H5Tget_size(type);
  hid_t space = H5Aget_space(attr);
  const hssize_t points = H5Sget_simple_extent_npoints(space);  // one string, not an array of them
  H5Sclose(space);
  if (H5Tget_class(type) != H5T_STRING || H5Tis_variable_str(type) > 0 || size == 0 || size > max_bytes || points != 1) {
    H5Tclose(type);
    H5Aclose(attr);
    H5Oclose(obj);
    throw RunFailure("HDF5: attribute " + name + " on " + object + " is not a string of at most " +
                     std::to_string(max_bytes) + " bytes");
  }
  std::string out(size, '\0');
  hid_t mem = H5Tcopy(H5T_C_S1);
  H5Tset_size(mem, size);
  H5Aread(attr, mem, out.data());
  H5Tclose(mem);
  H5Tclose(type);
  H5Aclose(attr);
  H5Oclose(obj);
  while (!out.empty() && out.back() == '\0') out.pop_back();
  return out;
}

double H5File::double_attribute(const std::string& object, const std::string& name) const {
  hid_t obj = open_object(file_, object);
  hid_t attr = H5Aopen(obj, name.c_str(), H5P_DEFAULT);
  double value = 0;
  hssize_t points = 0;
  if (attr >= 0) {
    hid_t space = H5Aget_space(attr);
    points = H5Sget_simple_extent_npoints(space);
    H5Sclose(space);
  }
  const herr_t status = attr < 0 || points != 1 ? -1 : H5Aread(attr, H5T_NATIVE_DOUBLE, &value);
  if (attr >= 0) H5Aclose(attr);
  H5Oclose(obj);
  check(status, "attribute " + name + " on " + object);
  return value;
}

#define BRITTLE_H5_INSTANTIATE(T)                                                                       \
  template void H5File::write<T>(const std::string&, const std::vector<T>&, const std::vector<hsize_t>&); \
  template std::vector<T> H5File::read<T>(const std::string&) const;
BRITTLE_FOR_EACH_SCALAR(BRITTLE_H5_INSTANTIATE)
BRITTLE_H5_INSTANTIATE(std::int32_t)
BRITTLE_H5_INSTANTIATE(std::int64_t)
BRITTLE_H5_INSTANTIATE(std::uint8_t)
#undef BRITTLE_H5_INSTANTIATE

}  // namespace brittle
