#pragma once
// When a loop over nodes is worth a thread team. Below this a team's start-up and barrier
// cost more than the work (and under an oversubscribed machine a spinning barrier can cost
// milliseconds per step). Results do not depend on it: every node's update is independent.
#include <cstdint>

namespace brittle {

constexpr std::int64_t kParallelMinNodes = 4096;

}  // namespace brittle
