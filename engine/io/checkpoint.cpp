#include "io/checkpoint.hpp"

#include "core/build_info.hpp"
#include "io/atomic_file.hpp"
#include "io/hdf5_file.hpp"
#include "io/sha256.hpp"

#include <cstdio>
#include <cstring>
#include <filesystem>

namespace brittle {
namespace {

constexpr const char* kFormat = "brittle-checkpoint-1";
constexpr std::size_t kMaxTextBytes = 256u << 20;  // attributes larger than this are not ours

template <class T> void append_raw(std::vector<std::uint8_t>& out, const T& value) {
  unsigned char raw[sizeof(T)];
  std::memcpy(raw, &value, sizeof(T));
  out.insert(out.end(), raw, raw + sizeof(T));
}

template <class S> void append_values(std::vector<std::uint8_t>& out, const std::vector<S>& values) {
  append_raw(out, std::uint64_t(values.size()));
  for (const S& v : values) append_value_bytes(out, v);
}

// SHA-256 of everything a resumed run depends on, in a fixed order.
template <class S> std::string payload_sha256(const Checkpoint<S>& cp, const std::string& series_text) {
  std::vector<std::uint8_t> b;
  append_raw(b, cp.step);
  append_raw(b, cp.loop_seconds);
  for (const auto* field : {&cp.state.ux, &cp.state.uy, &cp.state.vx, &cp.state.vy, &cp.state.ax, &cp.state.ay})
    append_values(b, *field);
  append_raw(b, std::uint64_t(cp.bond_bits.size()));
  b.insert(b.end(), cp.bond_bits.begin(), cp.bond_bits.end());
  append_values(b, cp.broken_energy);
  b.insert(b.end(), series_text.begin(), series_text.end());
  for (const auto& snap : cp.recording.snapshots) {
    append_raw(b, snap.time);
    append_raw(b, snap.step);
    for (const auto& f : snap.fields) {
      b.insert(b.end(), f.name.begin(), f.name.end());
      for (auto d : f.dims) append_raw(b, std::uint64_t(d));
      append_values(b, f.data);
    }
  }
  return sha256_hex(b);
}

std::vector<hsize_t> expected_dims(const std::string& field, int nx, int ny) {
  if (field == "displacement" || field == "velocity") return {hsize_t(ny), hsize_t(nx), 2};
  if (field == "damage" || field == "energy_density") return {hsize_t(ny), hsize_t(nx)};
  throw CheckpointError("unknown snapshot field '" + field.substr(0, 64) + "'");
}

// Reads a dataset only after checking that it has exactly `dims`.
template <class T> std::vector<T> read_exact(const H5File& f, const std::string& path, const std::vector<hsize_t>& dims) {
  if (!f.exists(path)) throw CheckpointError("missing dataset " + path);
  if (f.shape(path) != dims) throw CheckpointError("dataset " + path + " has the wrong shape for this scene");
  return f.read<T>(path);
}

std::string read_text(const H5File& f, const std::string& name) {
  return f.string_attribute("/", name, kMaxTextBytes);
}

}  // namespace

CheckpointPaths checkpoint_paths(const std::string& dir_and_name) {
  return {dir_and_name + ".checkpoint.h5", dir_and_name + ".checkpoint.previous.h5"};
}

std::string current_build_identity() {
  return std::string(build::commit) + " dirty=" + build::dirty + " " + build::compiler + " " + build::flags;
}

nlohmann::json checkpoint_scene(const std::string& path) {
  try {
    H5File f(path, H5File::Mode::ReadOnly);
    if (read_text(f, "format") != kFormat) throw CheckpointError(path + " is not a brittle checkpoint");
    const auto scene = nlohmann::json::parse(read_text(f, "scene"), nullptr, false);
    if (scene.is_discarded() || !scene.is_object()) throw CheckpointError(path + ": the stored scene is not valid JSON");
    return scene;
  } catch (const RunFailure& e) {
    throw CheckpointError(path + ": " + e.what());
  }
}

template <class S>
void write_checkpoint(const CheckpointPaths& paths, const CheckpointIdentity& id, const Checkpoint<S>& cp) {
  const std::string series_text = series_to_json(cp.recording.series).dump();
  PendingFile out(paths.latest);
  {
    H5File f(out.temp_path(), H5File::Mode::Create);
    f.attribute("/", "format", std::string(kFormat));
    f.attribute("/", "scene", id.scene.dump());
    f.attribute("/", "scalar", id.scalar);
    f.attribute("/", "build", id.build);
    f.attribute("/", "series", series_text);
    f.attribute("/", "payload_sha256", payload_sha256(cp, series_text));
    f.write<std::int64_t>("/meta/step", {cp.step}, {1});
    f.write<double>("/meta/loop_seconds", {cp.loop_seconds}, {1});
    const hsize_t n = hsize_t(cp.state.nodes());
    f.write("/state/ux", cp.state.ux, {n});
    f.write("/state/uy", cp.state.uy, {n});
    f.write("/state/vx", cp.state.vx, {n});
    f.write("/state/vy", cp.state.vy, {n});
    f.write("/state/ax", cp.state.ax, {n});
    f.write("/state/ay", cp.state.ay, {n});
    f.write("/bonds/bits", cp.bond_bits, {hsize_t(cp.bond_bits.size())});
    f.write("/bonds/broken_energy", cp.broken_energy, {n});
    f.write<std::int64_t>("/snapshots/count", {std::int64_t(cp.recording.snapshots.size())}, {1});
    for (size_t k = 0; k < cp.recording.snapshots.size(); ++k) {
      const auto& snap = cp.recording.snapshots[k];
      const std::string group = "/snapshots/" + std::to_string(k);
      f.write<double>(group + "/time", {snap.time}, {1});
      f.write<std::int64_t>(group + "/step", {snap.step}, {1});
      std::string names;
      for (const auto& field : snap.fields) {
        f.write(group + "/" + field.name, field.data, field.dims);
        names += (names.empty() ? "" : ",") + field.name;
      }
      f.attribute(group, "fields", names.empty() ? std::string(",") : names);
    }
    f.flush();
  }
  std::error_code ec;
  if (std::filesystem::exists(paths.latest)) std::filesystem::rename(paths.latest, paths.previous, ec);
  out.commit();
}

template <class S>
Checkpoint<S> read_checkpoint(const std::string& path, const CheckpointIdentity& expected, int nx, int ny,
                              std::int64_t bond_bytes, std::int64_t total_steps) {
  const std::int64_t nodes = std::int64_t(nx) * ny;
  try {
    H5File f(path, H5File::Mode::ReadOnly);
    if (read_text(f, "format") != kFormat) throw CheckpointError("not a brittle checkpoint");
    if (read_text(f, "scalar") != expected.scalar)
      throw CheckpointError("written by a " + read_text(f, "scalar") + " run, not " + expected.scalar);
    const auto scene = nlohmann::json::parse(read_text(f, "scene"), nullptr, false);
    if (scene != expected.scene) throw CheckpointError("written for a different scene");
    if (read_text(f, "build") != expected.build)
      throw CheckpointError("written by a different build (" + read_text(f, "build") +
                            "); resume with that build, or rerun from the start");
    Checkpoint<S> cp;
    cp.step = read_exact<std::int64_t>(f, "/meta/step", {1})[0];
    cp.loop_seconds = read_exact<double>(f, "/meta/loop_seconds", {1})[0];
    if (cp.step < 0 || cp.step > total_steps) throw CheckpointError("step " + std::to_string(cp.step) + " is outside the run");
    const std::vector<hsize_t> n{hsize_t(nodes)};
    cp.state.ux = read_exact<S>(f, "/state/ux", n);
    cp.state.uy = read_exact<S>(f, "/state/uy", n);
    cp.state.vx = read_exact<S>(f, "/state/vx", n);
    cp.state.vy = read_exact<S>(f, "/state/vy", n);
    cp.state.ax = read_exact<S>(f, "/state/ax", n);
    cp.state.ay = read_exact<S>(f, "/state/ay", n);
    cp.bond_bits = read_exact<std::uint8_t>(f, "/bonds/bits", {hsize_t(bond_bytes)});
    cp.broken_energy = read_exact<S>(f, "/bonds/broken_energy", n);
    const std::string series_text = read_text(f, "series");
    const auto series = nlohmann::json::parse(series_text, nullptr, false);
    if (series.is_discarded()) throw CheckpointError("the recorded series are not valid JSON");
    try {
      cp.recording.series = series_from_json(series);
    } catch (const nlohmann::json::exception& e) {
      throw CheckpointError(std::string("the recorded series are malformed: ") + e.what());
    }
    const std::int64_t count = read_exact<std::int64_t>(f, "/snapshots/count", {1})[0];
    if (count < 0 || count > total_steps + 1) throw CheckpointError("implausible snapshot count");
    for (std::int64_t k = 0; k < count; ++k) {
      const std::string group = "/snapshots/" + std::to_string(k);
      SnapshotRecord<S> snap;
      snap.time = read_exact<double>(f, group + "/time", {1})[0];
      snap.step = read_exact<std::int64_t>(f, group + "/step", {1})[0];
      const std::string names = f.string_attribute(group, "fields", 4096);
      size_t at = 0;
      while (at < names.size()) {
        const size_t comma = names.find(',', at);
        const std::string name = names.substr(at, comma == std::string::npos ? std::string::npos : comma - at);
        at = comma == std::string::npos ? names.size() : comma + 1;
        if (name.empty()) continue;
        const auto dims = expected_dims(name, nx, ny);
        snap.fields.push_back({name, read_exact<S>(f, group + "/" + name, dims), dims});
      }
      cp.recording.snapshots.push_back(std::move(snap));
    }
    if (read_text(f, "payload_sha256") != payload_sha256(cp, series_text))
      throw CheckpointError("checksum mismatch: the file is corrupt or truncated");
    return cp;
  } catch (const RunFailure& e) {  // HDF5 could not open or read it
    throw CheckpointError(e.what());
  }
}

#define BRITTLE_CHECKPOINT(S)                                                                          \
  template void write_checkpoint<S>(const CheckpointPaths&, const CheckpointIdentity&, const Checkpoint<S>&); \
  template Checkpoint<S> read_checkpoint<S>(const std::string&, const CheckpointIdentity&, int, int, std::int64_t, std::int64_t);
BRITTLE_CHECKPOINT(float)
BRITTLE_CHECKPOINT(double)
BRITTLE_CHECKPOINT(long double)
BRITTLE_CHECKPOINT(float128)
#undef BRITTLE_CHECKPOINT

}  // namespace brittle
