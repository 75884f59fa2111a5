#include "study/reference_error.hpp"

#include "core/errors.hpp"
#include "io/hdf5_file.hpp"
#include "study/same_sample_time.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

namespace brittle {
namespace {

template <class S> std::vector<float128> widen(const H5File& file, const std::string& path) {
  const std::vector<S> stored = file.read<S>(path);
  std::vector<float128> out(stored.size());
  for (size_t i = 0; i < stored.size(); ++i) out[i] = to_float128(stored[i]);
  return out;
}

}  // namespace

std::vector<float128> wide_field(const RunOutputs& run, const std::string& field, double time) {
  const auto k = run.snapshot_index(time);
  if (!k) throw RunFailure("run " + run.name() + " has no snapshot at t = " + std::to_string(time * 1e6) + " us");
  const H5File file(run.h5_path(), H5File::Mode::ReadOnly);
  const std::string group = "/snapshots/" + std::to_string(*k);
  const double stored = file.read<double>(group + "/time").at(0);
  if (!same_sample_time(stored, time, run.time_step()))
    throw RunFailure(run.h5_path() + ": snapshot " + std::to_string(*k) + " is at another time than its scene says");
  // The native dataset, never the `_f64` viewer copy of a wider run.
  const std::string path = group + "/" + field;
  if (!file.exists(path)) throw RunFailure(run.h5_path() + " has no field " + field + " at t = " + std::to_string(time * 1e6) + " us");
  const std::string scalar = run.summary().at("scalar").get<std::string>();
  ScalarKind kind;
  if (!parse_scalar(scalar, kind)) throw RunFailure(run.summary_path() + ": unknown scalar '" + scalar + "'");
  return visit_scalar(kind, [&](auto type) { return widen<typename decltype(type)::type>(file, path); });
}

double relative_l2_difference(const std::vector<float128>& u, const std::vector<float128>& ref) {
  if (u.size() != ref.size()) throw std::invalid_argument("relative_l2_difference: fields of different sizes");
  // Summed in index order, in float128: the result does not depend on threads.
  float128 diff(0), norm(0);
  for (size_t i = 0; i < u.size(); ++i) {
    const float128 d = u[i] - ref[i];
    diff += d * d;
    norm += ref[i] * ref[i];
  }
  if (norm == 0) return diff == 0 ? 0.0 : std::numeric_limits<double>::infinity();
  return static_cast<double>(sqrt(diff / norm));
}

double reference_error(const RunOutputs& run, const RunOutputs& reference, double time) {
  const GridShape a = run.grid(), b = reference.grid();
  if (a.nx != b.nx || a.ny != b.ny)
    throw RunFailure("run " + run.name() + " (" + std::to_string(a.nx) + " x " + std::to_string(a.ny) + ") and its reference " +
                     reference.name() + " (" + std::to_string(b.nx) + " x " + std::to_string(b.ny) + ") are on different grids");
  return relative_l2_difference(wide_field(run, "displacement", time), wide_field(reference, "displacement", time));
}

}  // namespace brittle
