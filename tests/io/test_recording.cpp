// The JSON form of the recorded series (io/recording.hpp) as a checkpoint stores and reads it
// (io/checkpoint.cpp: write_checkpoint keeps series_to_json(...).dump() as text, read_checkpoint
// parses the text and calls series_from_json): every finite double comes back with its bits, a
// NaN as a NaN, and malformed text is refused with the exception the header names.
#include "io/recording.hpp"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <vector>

namespace {

using namespace brittle;
using Limits = std::numeric_limits<double>;

// What a checkpoint does with the series: to text and back.
RunSeries through_text(const RunSeries& series) {
  return series_from_json(nlohmann::json::parse(series_to_json(series).dump()));
}

std::uint64_t bits(double x) {
  std::uint64_t out;
  std::memcpy(&out, &x, sizeof out);
  return out;
}

// Doubles that a decimal form loses unless it is written with enough digits and read with
// correct rounding: 0.1 and 1/3 (no finite binary form), 1 + 2^-52 (17 significant digits), the
// smallest subnormal and normal, the largest finite, negative zero (its sign is in the bits
// only), and a sampling time (5e-7 s).
const std::vector<double> kAwkward = {0.1, 1.0 / 3.0, std::nextafter(1.0, 2.0), Limits::denorm_min(), Limits::min(),
                                      Limits::max(), -0.0, 5e-7, -Limits::max(), -1.0 / 3.0, 1e300, -2.5e-310};

// A value from kAwkward for each field in turn, so every field gets a different one.
struct Awkward {
  double next() { return kAwkward[k++ % kAwkward.size()]; }
  size_t k = 0;
};

RunSeries awkward_series() {
  Awkward v;
  RunSeries s;
  for (int i = 0; i < 3; ++i) {
    s.mirror.push_back({v.next(), v.next(), v.next(), v.next(), v.next(), i % 2 == 0});
    s.energies.push_back({v.next(), v.next(), v.next(), v.next(), v.next(), v.next()});
    CrackSample c;
    c.time = v.next();
    c.state.tips = {{v.next(), v.next(), v.next()}, {v.next(), v.next(), v.next()}};
    c.state.branch_points = {{v.next(), v.next(), 0.0}};
    c.state.attempts = {{v.next(), v.next(), v.next()}};
    c.state.attempt_points = {{v.next(), v.next(), 0.0}, {v.next(), v.next(), 0.0}};
    c.state.damaged_nodes = 1000 * i + 7;
    c.state.mirror_symmetry = v.next();
    s.crack.push_back(c);
  }
  s.crack[1].state = CrackState{};  // a sample before any crack: every list empty
  return s;
}

// Every field, as bits (doubles), values (integers, booleans) and sizes, in one list.
std::vector<std::uint64_t> every_field(const RunSeries& s) {
  std::vector<std::uint64_t> out;
  auto add = [&](double x) { out.push_back(bits(x)); };
  for (const auto& m : s.mirror) {
    for (double x : {m.time, m.uy_a, m.uy_b, m.divergence, m.whole_field}) add(x);
    out.push_back(m.damage_mirrored);
  }
  for (const auto& e : s.energies)
    for (double x : {e.time, e.kinetic, e.elastic, e.external_work, e.broken, e.balance}) add(x);
  for (const auto& c : s.crack) {
    add(c.time);
    for (const auto* tips : {&c.state.tips, &c.state.attempts}) {
      out.push_back(tips->size());
      for (const auto& t : *tips)
        for (double x : {t.x, t.y, t.path_length}) add(x);
    }
    for (const auto* points : {&c.state.branch_points, &c.state.attempt_points}) {
      out.push_back(points->size());
      for (const auto& p : *points)
        for (double x : {p.x, p.y, p.angle}) add(x);
    }
    out.push_back(std::uint64_t(c.state.damaged_nodes));
    add(c.state.mirror_symmetry);
  }
  return out;
}

TEST(Recording, TheSeriesRoundTripBitForBitThroughText) {
  const RunSeries series = awkward_series();
  const auto written = every_field(series);
  // 3 mirror samples of 6 fields, 3 energy samples of 6, and the crack samples' fields: a
  // comparison of nothing would pass, so the count is checked too.
  ASSERT_GT(written.size(), 3u * 6 + 3u * 6);
  EXPECT_EQ(every_field(through_text(series)), written);
  EXPECT_EQ(every_field(through_text(RunSeries{})), every_field(RunSeries{}));  // nothing recorded yet
}

TEST(Recording, ANanIsWrittenAsNullAndReadBackAsNan) {
  // The mirror probe's divergence is NaN while d_y(a) = 0 (observers/mirror_probe.hpp); JSON has
  // no NaN, so the writer puts null, which series_from_json reads as NaN. The energies' fields
  // are read the same way. (A NaN's sign and payload are not kept: the text holds only null.)
  RunSeries series;
  series.mirror.push_back({0.0, 0.0, 0.0, Limits::quiet_NaN(), 0.0, true});
  series.energies.push_back({1e-6, Limits::quiet_NaN(), 2.0, 3.0, 4.0, Limits::quiet_NaN()});
  const auto text = nlohmann::json::parse(series_to_json(series).dump());
  EXPECT_TRUE(text.at("mirror").at(0).at(3).is_null());
  const RunSeries back = series_from_json(text);
  EXPECT_TRUE(std::isnan(back.mirror.at(0).divergence));
  EXPECT_EQ(bits(back.mirror.at(0).whole_field), bits(0.0));
  EXPECT_TRUE(std::isnan(back.energies.at(0).kinetic));
  EXPECT_TRUE(std::isnan(back.energies.at(0).balance));
  EXPECT_EQ(back.energies.at(0).elastic, 2.0);
}

TEST(Recording, AnInfinityComesBackAsNan) {
  // The JSON writer writes every non-finite number as null, infinities too, and null reads as
  // NaN: the form is lossless for finite values and NaN, not for +-inf. (The mirror probe's
  // divergence is NaN, not an infinity, when d_y(a) = 0: observers/mirror_probe.hpp.)
  RunSeries series;
  series.mirror.push_back({0.0, 0.0, 0.0, Limits::infinity(), -Limits::infinity(), true});
  const RunSeries back = through_text(series);
  EXPECT_TRUE(std::isnan(back.mirror.at(0).divergence));
  EXPECT_TRUE(std::isnan(back.mirror.at(0).whole_field));
}

TEST(Recording, TheBranchAnglesAreNotInTheStoredForm) {
  // series_to_json keeps a branch point's x and y, not its angle (observers/crack_tracker.hpp):
  // after a resume the samples taken before the checkpoint have angle 0. The summary reads the
  // angles of the last sample only (run/run_series.cpp), which a resumed run records afresh once
  // it takes another crack sample.
  RunSeries series;
  CrackSample c;
  c.state.branch_points = {{0.01, 0.002, 37.5}};
  c.state.attempt_points = {{0.02, -0.001, 80.0}};
  series.crack.push_back(c);
  const RunSeries back = through_text(series);
  EXPECT_EQ(back.crack.at(0).state.branch_points.at(0).x, 0.01);
  EXPECT_EQ(back.crack.at(0).state.branch_points.at(0).angle, 0.0);
  EXPECT_EQ(back.crack.at(0).state.attempt_points.at(0).angle, 0.0);
}

TEST(Recording, MalformedSeriesThrowTheJsonLibrarysException) {
  // read_checkpoint turns nlohmann::json::exception into "the recorded series are malformed".
  const nlohmann::json good = series_to_json(awkward_series());
  EXPECT_NO_THROW(series_from_json(good));
  nlohmann::json missing = good;
  missing.erase("energies");
  EXPECT_THROW(series_from_json(missing), nlohmann::json::exception);
  nlohmann::json short_row = good;
  short_row["mirror"][0].erase(5);  // a mirror sample without its damage_mirrored flag
  EXPECT_THROW(series_from_json(short_row), nlohmann::json::exception);
  nlohmann::json wrong_type = good;
  wrong_type["energies"][0][1] = "12";  // a number as a string
  EXPECT_THROW(series_from_json(wrong_type), nlohmann::json::exception);
  nlohmann::json null_time = good;
  null_time["crack"][0]["time"] = nullptr;  // only the mirror and energy numbers may be null
  EXPECT_THROW(series_from_json(null_time), nlohmann::json::exception);
}

}  // namespace
