#include "io/recording.hpp"

#include <cmath>

namespace brittle {
namespace {

nlohmann::json tips_json(const std::vector<CrackTip>& tips) {
  nlohmann::json out = nlohmann::json::array();
  for (const auto& t : tips) out.push_back({t.x, t.y, t.path_length});
  return out;
}
std::vector<CrackTip> tips_from(const nlohmann::json& j) {
  std::vector<CrackTip> out;
  for (const auto& t : j) out.push_back({t.at(0).get<double>(), t.at(1).get<double>(), t.at(2).get<double>()});
  return out;
}
nlohmann::json points_json(const std::vector<CrackBranchPoint>& points) {
  nlohmann::json out = nlohmann::json::array();
  for (const auto& p : points) out.push_back({p.x, p.y});
  return out;
}
std::vector<CrackBranchPoint> points_from(const nlohmann::json& j) {
  std::vector<CrackBranchPoint> out;
  for (const auto& p : j) out.push_back({p.at(0).get<double>(), p.at(1).get<double>()});
  return out;
}

}  // namespace

nlohmann::json series_to_json(const RunSeries& series) {
  nlohmann::json mirror = nlohmann::json::array(), energies = nlohmann::json::array(), crack = nlohmann::json::array();
  for (const auto& m : series.mirror) mirror.push_back({m.time, m.uy_a, m.uy_b, m.divergence, m.whole_field, m.damage_mirrored});
  for (const auto& e : series.energies)
    energies.push_back({e.time, e.kinetic, e.elastic, e.external_work, e.broken, e.balance});
  for (const auto& c : series.crack)
    crack.push_back({{"time", c.time},
                     {"tips", tips_json(c.state.tips)},
                     {"branch_points", points_json(c.state.branch_points)},
                     {"attempts", tips_json(c.state.attempts)},
                     {"attempt_points", points_json(c.state.attempt_points)},
                     {"damaged_nodes", c.state.damaged_nodes},
                     {"mirror_symmetry", c.state.mirror_symmetry}});
  return {{"mirror", mirror}, {"energies", energies}, {"crack", crack}};
}

RunSeries series_from_json(const nlohmann::json& j) {
  RunSeries s;
  // NaN divergences are stored as null by the JSON writer.
  auto number = [](const nlohmann::json& v) { return v.is_null() ? std::nan("") : v.get<double>(); };
  for (const auto& m : j.at("mirror"))
    s.mirror.push_back({number(m.at(0)), number(m.at(1)), number(m.at(2)), number(m.at(3)), number(m.at(4)), m.at(5).get<bool>()});
  for (const auto& e : j.at("energies"))
    s.energies.push_back({number(e.at(0)), number(e.at(1)), number(e.at(2)), number(e.at(3)), number(e.at(4)), number(e.at(5))});
  for (const auto& c : j.at("crack")) {
    CrackSample sample;
    sample.time = c.at("time").get<double>();
    sample.state.tips = tips_from(c.at("tips"));
    sample.state.branch_points = points_from(c.at("branch_points"));
    sample.state.attempts = tips_from(c.at("attempts"));
    sample.state.attempt_points = points_from(c.at("attempt_points"));
    sample.state.damaged_nodes = c.at("damaged_nodes").get<int>();
    sample.state.mirror_symmetry = c.at("mirror_symmetry").get<double>();
    s.crack.push_back(sample);
  }
  return s;
}

}  // namespace brittle
