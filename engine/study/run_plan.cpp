#include "study/run_plan.hpp"

#include <algorithm>
#include <numeric>
#include <stdexcept>

namespace brittle {

std::vector<PlannedRun> plan_runs(const std::vector<double>& costs, const std::vector<int>& wanted, int ranks) {
  if (costs.size() != wanted.size() || ranks < 1) throw std::logic_error("plan_runs: a cost and a rank count per run");
  std::vector<double> free_at(std::size_t(ranks), 0.0);
  std::vector<PlannedRun> plan;
  for (std::size_t k = 0; k < costs.size(); ++k) {
    const int n = std::clamp(wanted[k], 1, ranks);
    std::vector<int> order(static_cast<std::size_t>(ranks));
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return free_at[std::size_t(a)] < free_at[std::size_t(b)]; });
    PlannedRun p;
    p.run = k;
    p.ranks.assign(order.begin(), order.begin() + n);
    std::sort(p.ranks.begin(), p.ranks.end());
    for (int r : p.ranks) p.start = std::max(p.start, free_at[std::size_t(r)]);
    for (int r : p.ranks) free_at[std::size_t(r)] = p.start + costs[k] / n;
    plan.push_back(p);
  }
  std::stable_sort(plan.begin(), plan.end(), [](const PlannedRun& a, const PlannedRun& b) { return a.start < b.start; });
  return plan;
}

}  // namespace brittle
