#include "run/run_series.hpp"

#include <algorithm>
#include <cmath>

namespace brittle {

std::vector<double> tip_speed(const std::vector<double>& times, const std::vector<double>& path_length, double smoothing) {
  const size_t n = times.size();
  std::vector<double> raw(n, 0.0), out(n, 0.0);
  for (size_t k = 1; k < n; ++k) raw[k] = (path_length[k] - path_length[k - 1]) / (times[k] - times[k - 1]);
  if (n) raw[0] = n > 1 ? raw[1] : 0.0;
  for (size_t k = 0; k < n; ++k) {
    double sum = 0;
    int count = 0;
    for (size_t j = 0; j < n; ++j)
      if (std::abs(times[j] - times[k]) <= 0.5 * smoothing * (1 + 1e-9)) {
        sum += raw[j];
        ++count;
      }
    out[k] = count ? sum / count : raw[k];
  }
  return out;
}

nlohmann::json mirror_json(const RunSeries& series, const GridShape& g, int a, int b) {
  nlohmann::json j;
  j["node_a"] = {{"index", a}, {"x", g.sym_x(g.column(a))}, {"y", g.sym_y(g.row(a))}};
  j["node_b"] = {{"index", b}, {"x", g.sym_x(g.column(b))}, {"y", g.sym_y(g.row(b))}};
  j["definition"] = "|d_y(a) + d_y(b)| / |d_y(a)|, computed in the run's scalar type or wider";
  std::vector<double> times, divergence, whole, uy_a, uy_b;
  std::vector<bool> damage_mirrored;
  for (const auto& s : series.mirror) {
    damage_mirrored.push_back(s.damage_mirrored);
    times.push_back(s.time);
    divergence.push_back(s.divergence);
    whole.push_back(s.whole_field);
    uy_a.push_back(s.uy_a);
    uy_b.push_back(s.uy_b);
  }
  j["times"] = times;
  j["divergence"] = divergence;  // NaN (d_y(a) = 0) is written as null
  j["whole_field"] = whole;
  j["uy_a"] = uy_a;
  j["uy_b"] = uy_b;
  j["damage_mirrored"] = damage_mirrored;
  return j;
}

std::optional<double> mirror_damage_first_difference(const RunSeries& series) {
  for (const auto& s : series.mirror)
    if (!s.damage_mirrored) return s.time;
  return std::nullopt;
}

nlohmann::json crack_json(const RunSeries& series, const Scene::Outputs::Crack& options, double radius) {
  nlohmann::json j;
  j["damage_threshold"] = options.damage_threshold;
  j["min_branch_length"] = options.min_branch_length;
  std::vector<double> times, main_length;
  std::vector<int> lasting;
  nlohmann::json tips_over_time = nlohmann::json::array();
  for (const auto& s : series.crack) {
    times.push_back(s.time);
    main_length.push_back(s.state.tips.empty() ? 0.0 : s.state.tips.front().path_length);
    lasting.push_back(int(s.state.tips.size()));
    nlohmann::json tips = nlohmann::json::array();
    for (const auto& t : s.state.tips) tips.push_back({t.x, t.y});
    tips_over_time.push_back(tips);
  }
  nlohmann::json final_tips = nlohmann::json::array(), lengths = nlohmann::json::array();
  nlohmann::json branch_points = nlohmann::json::array(), attempts = nlohmann::json::array();
  if (!series.crack.empty()) {
    const CrackState& last = series.crack.back().state;
    for (const auto& t : last.tips) {
      final_tips.push_back({t.x, t.y});
      lengths.push_back(t.path_length);
    }
    for (const auto& a : last.attempts) attempts.push_back({a.x, a.y});
    for (const auto& bp : last.branch_points) {
      // The branch point's time: the earliest sample from which a branch point (of a lasting
      // branch or of one still too short to count) stays within `radius` of it.
      double since = series.crack.back().time;
      for (size_t k = series.crack.size(); k-- > 0;) {
        const CrackState& st = series.crack[k].state;
        auto close = [&](const CrackBranchPoint& p) { return std::hypot(p.x - bp.x, p.y - bp.y) <= radius; };
        const bool near = std::any_of(st.branch_points.begin(), st.branch_points.end(), close) ||
                          std::any_of(st.attempt_points.begin(), st.attempt_points.end(), close);
        if (!near) break;
        since = series.crack[k].time;
      }
      branch_points.push_back({{"x", bp.x}, {"y", bp.y}, {"time", since}, {"angle", bp.angle}});
    }
    j["mirror_symmetry"] = last.mirror_symmetry;
    j["damaged_nodes"] = last.damaged_nodes;
  }
  j["tips"] = final_tips;
  j["tip_path_lengths"] = lengths;
  j["lasting_branches"] = int(final_tips.size());
  j["branch_points"] = branch_points;
  j["attempts"] = attempts;
  j["series"] = {{"times", times},
                 {"main_path_length", main_length},
                 {"tip_speed", tip_speed(times, main_length, options.smoothing)},
                 {"lasting_branches", lasting},
                 {"tips", tips_over_time}};
  return j;
}

nlohmann::json energies_json(const RunSeries& series) {
  std::vector<double> t, k, e, w, b, bal;
  double worst = 0, scale = 0;
  for (const auto& s : series.energies) {
    t.push_back(s.time);
    k.push_back(s.kinetic);
    e.push_back(s.elastic);
    w.push_back(s.external_work);
    b.push_back(s.broken);
    bal.push_back(s.balance);
    worst = std::max(worst, std::abs(s.balance));
    scale = std::max(scale, std::abs(s.external_work));
  }
  return {{"times", t},
          {"kinetic", k},
          {"elastic", e},
          {"external_work", w},
          {"broken", b},
          {"balance", bal},
          {"relative_balance_error", scale > 0 ? worst / scale : 0.0}};
}

void write_series(H5File& file, const RunSeries& series) {
  auto column = [](const auto& samples, auto member) {
    std::vector<double> out;
    for (const auto& s : samples) out.push_back(s.*member);
    return out;
  };
  auto put = [&](const std::string& path, const std::vector<double>& v) {
    if (!v.empty()) file.write(path, v, {hsize_t(v.size())});
  };
  put("/series/mirror_pair/time", column(series.mirror, &MirrorSample::time));
  put("/series/mirror_pair/uy_a", column(series.mirror, &MirrorSample::uy_a));
  put("/series/mirror_pair/uy_b", column(series.mirror, &MirrorSample::uy_b));
  put("/series/mirror_pair/divergence", column(series.mirror, &MirrorSample::divergence));
  put("/series/mirror_pair/whole_field", column(series.mirror, &MirrorSample::whole_field));
  std::vector<double> mirrored;
  for (const auto& m : series.mirror) mirrored.push_back(m.damage_mirrored ? 1.0 : 0.0);
  put("/series/mirror_pair/damage_mirrored", mirrored);
  put("/series/energies/time", column(series.energies, &EnergySample::time));
  put("/series/energies/kinetic", column(series.energies, &EnergySample::kinetic));
  put("/series/energies/elastic", column(series.energies, &EnergySample::elastic));
  put("/series/energies/external_work", column(series.energies, &EnergySample::external_work));
  put("/series/energies/broken", column(series.energies, &EnergySample::broken));
  put("/series/energies/balance", column(series.energies, &EnergySample::balance));
  std::vector<double> crack_t, crack_len;
  for (const auto& s : series.crack) {
    crack_t.push_back(s.time);
    crack_len.push_back(s.state.tips.empty() ? 0.0 : s.state.tips.front().path_length);
  }
  put("/series/crack/time", crack_t);
  put("/series/crack/main_path_length", crack_len);
}

}  // namespace brittle
