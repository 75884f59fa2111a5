#include "io/checkpoint.hpp"

#include "core/build_info.hpp"
#include "io/atomic_file.hpp"
#include "io/hdf5_file.hpp"
#include "io/sha256.hpp"

#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>

namespace brittle {
namespace {

constexpr const char* kFormat = "brittle-checkpoint-1";
constexpr std::size_t kMaxTextBytes = 256u << 20;  // attributes larger than this are not ours

// The file's own SHA-256 lives in its HDF5 user block (the first kUserBlock bytes, which
// HDF5 skips): "brittle-checkpoint-sha256 <64 hex digits>\n", then zeros. It covers every byte
// after the block and is checked before HDF5 parses anything, so a truncated or corrupt file
// never reaches the HDF5 library (which is not hardened against malformed files).
constexpr hsize_t kUserBlock = 512;
constexpr const char* kHashTag = "brittle-checkpoint-sha256 ";

std::string hash_after_userblock(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw CheckpointError("cannot read " + path);
  in.seekg(std::streamoff(kUserBlock));
  std::string rest((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  return sha256_hex(rest);
}

void seal(const std::string& path) {
  const std::string digest = hash_after_userblock(path);
  std::string block = std::string(kHashTag) + digest + "\n";
  block.resize(kUserBlock, '\0');
  std::fstream f(path, std::ios::in | std::ios::out | std::ios::binary);
  f.seekp(0);
  f.write(block.data(), std::streamsize(block.size()));
  f.flush();
  if (!f) throw RunFailure("cannot seal checkpoint " + path + " (disk full?)");
}

void verify_seal(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw CheckpointError("cannot read " + path);
  std::string block(kUserBlock, '\0');
  in.read(block.data(), std::streamsize(kUserBlock));
  const std::string tag(kHashTag);
  if (in.gcount() != std::streamsize(kUserBlock) || block.compare(0, tag.size(), tag) != 0)
    throw CheckpointError("not a brittle checkpoint, or cut short");
  if (block.substr(tag.size(), 64) != hash_after_userblock(path))
    throw CheckpointError("checksum mismatch: the file is corrupt or truncated");
}

std::vector<hsize_t> expected_dims(const std::string& field, int nx, int ny) {
  if (field == "displacement" || field == "velocity") return {hsize_t(ny), hsize_t(nx), 2};
  if (field == "damage" || field == "energy_density" || field == kTrackedDamageField) return {hsize_t(ny), hsize_t(nx)};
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

// The recorded series' JSON: the dataset /meta/series, or the root attribute "series" in a
// checkpoint written before the dataset.
std::string read_series(const H5File& f) {
  if (!f.exists("/meta/series")) return read_text(f, "series");
  const std::vector<hsize_t> shape = f.shape("/meta/series");
  if (shape.size() != 1 || shape[0] > kMaxTextBytes) throw CheckpointError("dataset /meta/series has the wrong shape");
  const std::vector<std::uint8_t> bytes = f.read<std::uint8_t>("/meta/series");
  return std::string(bytes.begin(), bytes.end());
}

}  // namespace

CheckpointPaths checkpoint_paths(const std::string& dir_and_name) {
  return {dir_and_name + ".checkpoint.h5", dir_and_name + ".checkpoint.previous.h5"};
}

std::string current_build_identity() {
  // The engine identity (sources, compiler, flags, libraries): what decides a run's bits.
  return std::string("engine ") + build::engine_id;
}

void reseal_checkpoint_for_fuzzing(const std::string& path) { seal(path); }

nlohmann::json checkpoint_scene(const std::string& path) {
  try {
    verify_seal(path);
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
    H5File f(out.temp_path(), H5File::Mode::Create, kUserBlock);
    f.attribute("/", "format", std::string(kFormat));
    f.attribute("/", "scene", id.scene.dump());
    f.attribute("/", "scalar", id.scalar);
    f.attribute("/", "build", id.build);
    // A dataset, not an attribute: HDF5 keeps attributes in the object header, at most 64 KiB,
    // and a long run's series outgrow that (60,000 steps at 0.5 us sampling did).
    f.write("/meta/series", std::vector<std::uint8_t>(series_text.begin(), series_text.end()), {hsize_t(series_text.size())});
    f.write<std::int64_t>("/meta/step", {cp.step}, {1});
    f.write<double>("/meta/loop_seconds", {cp.loop_seconds}, {1});
    const hsize_t n = hsize_t(cp.state.nodes());
    f.write("/state/ux", cp.state.ux.values(), {n});
    f.write("/state/uy", cp.state.uy.values(), {n});
    f.write("/state/vx", cp.state.vx.values(), {n});
    f.write("/state/vy", cp.state.vy.values(), {n});
    f.write("/state/ax", cp.state.ax.values(), {n});
    f.write("/state/ay", cp.state.ay.values(), {n});
    f.write("/bonds/bits", cp.bond_bits, {hsize_t(cp.bond_bits.size())});
    f.write("/bonds/broken_energy", cp.broken_energy, {n});
    if (!cp.complementary_work.empty()) f.write("/state/complementary_work", cp.complementary_work.values(), {n});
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
    f.save(out.temp_path());
  }
  seal(out.temp_path());
  std::error_code ec;
  if (std::filesystem::exists(paths.latest)) std::filesystem::rename(paths.latest, paths.previous, ec);
  out.commit();
}

template <class S>
Checkpoint<S> read_checkpoint(const std::string& path, const CheckpointIdentity& expected, int nx, int ny,
                              std::int64_t bond_bytes, std::int64_t total_steps) {
  const std::int64_t nodes = std::int64_t(nx) * ny;
  try {
    verify_seal(path);
    H5File f(path, H5File::Mode::ReadOnly);
    if (read_text(f, "format") != kFormat) throw CheckpointError("not a brittle checkpoint");
    if (read_text(f, "scalar") != expected.scalar)
      throw CheckpointError("written by a " + read_text(f, "scalar") + " run, not " + expected.scalar);
    const auto scene = nlohmann::json::parse(read_text(f, "scene"), nullptr, false);
    if (scene != expected.scene) throw CheckpointError("written for a different scene");
    Checkpoint<S> cp;
    cp.build = read_text(f, "build");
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
    if (expected.scene.at("loading").at("mode") == "preloaded")
      cp.complementary_work = read_exact<Wide<S>>(f, "/state/complementary_work", n);
    const std::string series_text = read_series(f);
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
    return cp;
  } catch (const RunFailure& e) {  // HDF5 could not open or read it
    throw CheckpointError(e.what());
  }
}

#define BRITTLE_CHECKPOINT(S)                                                                          \
  template void write_checkpoint<S>(const CheckpointPaths&, const CheckpointIdentity&, const Checkpoint<S>&); \
  template Checkpoint<S> read_checkpoint<S>(const std::string&, const CheckpointIdentity&, int, int, std::int64_t, std::int64_t);
BRITTLE_FOR_EACH_SCALAR(BRITTLE_CHECKPOINT)
#undef BRITTLE_CHECKPOINT

}  // namespace brittle
