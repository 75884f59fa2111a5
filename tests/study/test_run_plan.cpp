// Which ranks make which run of a study under mpirun (study/run_plan.hpp): every run once, on
// min(ranks, N) distinct ranks, none of them busy with another run in the planned interval, and
// in an order that lets groups never wait on each other in a cycle.
#include "study/run_plan.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>

namespace {

using namespace brittle;

// A plan's properties, checked from its own numbers.
void expect_valid(const std::vector<PlannedRun>& plan, const std::vector<double>& costs, const std::vector<int>& wanted, int ranks) {
  ASSERT_EQ(plan.size(), costs.size());
  std::vector<int> seen(costs.size(), 0);
  for (size_t i = 0; i < plan.size(); ++i) {
    const PlannedRun& p = plan[i];
    ++seen.at(p.run);
    EXPECT_EQ(int(p.ranks.size()), std::min(wanted[p.run], ranks)) << "run " << p.run;
    EXPECT_TRUE(std::is_sorted(p.ranks.begin(), p.ranks.end()));
    EXPECT_EQ(std::adjacent_find(p.ranks.begin(), p.ranks.end()), p.ranks.end()) << "a rank twice in run " << p.run;
    for (int r : p.ranks) EXPECT_TRUE(r >= 0 && r < ranks);
    if (i > 0) {
      EXPECT_LE(plan[i - 1].start, p.start) << "not in order of start";
    }
    // No rank in two runs whose planned intervals overlap.
    for (size_t j = 0; j < i; ++j) {
      const PlannedRun& q = plan[j];
      const double q_end = q.start + costs[q.run] / double(q.ranks.size());
      for (int r : p.ranks)
        if (std::binary_search(q.ranks.begin(), q.ranks.end(), r)) {
          EXPECT_LE(q_end, p.start) << "rank " << r;
        }
    }
  }
  for (size_t k = 0; k < seen.size(); ++k) EXPECT_EQ(seen[k], 1) << "run " << k;
}

TEST(RunPlan, OneRankMakesEveryRunInStudyOrder) {
  const std::vector<double> costs = {3, 1, 2};
  const std::vector<int> wanted = {1, 4, 1};  // a run asking for 4 ranks gets the 1 there is
  const auto plan = plan_runs(costs, wanted, 1);
  expect_valid(plan, costs, wanted, 1);
  for (size_t i = 0; i < plan.size(); ++i) EXPECT_EQ(plan[i].run, i);
}

TEST(RunPlan, EqualRunsDealtRoundTheRanks) {
  // Four runs of equal cost on two ranks: 0, 1, 0, 1 (the lower rank on a tie), as the study
  // runner dealt them before runs could ask for ranks.
  const auto plan = plan_runs({1, 1, 1, 1}, {1, 1, 1, 1}, 2);
  ASSERT_EQ(plan.size(), 4u);
  for (size_t i = 0; i < plan.size(); ++i) {
    EXPECT_EQ(plan[i].run, i);
    EXPECT_EQ(plan[i].ranks, std::vector<int>{int(i % 2)});
  }
}

TEST(RunPlan, ALargeRunTakesTheRanksFreeEarliest) {
  // Three ranks: runs 0 and 1 alone (costs 4 and 1), then run 2 asks for two: ranks 1 and 2
  // are free at 1 and 0, so it takes them and starts at 1 (rank 1's end), lasting 6 / 2 = 3;
  // run 3 alone then goes to rank 0 (free at 4, before ranks 1 and 2 at 4 too: the lower rank).
  const std::vector<double> costs = {4, 1, 6, 1};
  const std::vector<int> wanted = {1, 1, 2, 1};
  const auto plan = plan_runs(costs, wanted, 3);
  expect_valid(plan, costs, wanted, 3);
  ASSERT_EQ(plan.size(), 4u);
  EXPECT_EQ(plan[2].run, 2u);
  EXPECT_EQ(plan[2].ranks, (std::vector<int>{1, 2}));
  EXPECT_DOUBLE_EQ(plan[2].start, 1.0);
  EXPECT_EQ(plan[3].run, 3u);
  EXPECT_EQ(plan[3].ranks, std::vector<int>{0});
  EXPECT_DOUBLE_EQ(plan[3].start, 4.0);
}

TEST(RunPlan, RandomStudiesGiveValidPlans) {
  std::mt19937 draw(20261225);  // any seed: the properties hold for every plan
  for (int trial = 0; trial < 200; ++trial) {
    const int ranks = 1 + int(draw() % 8);
    const size_t runs = 1 + draw() % 12;
    std::vector<double> costs;
    std::vector<int> wanted;
    for (size_t k = 0; k < runs; ++k) {
      costs.push_back(double(draw() % 100));  // zero costs too: ties everywhere
      wanted.push_back(1 + int(draw() % 10));
    }
    expect_valid(plan_runs(costs, wanted, ranks), costs, wanted, ranks);
  }
}

}  // namespace
