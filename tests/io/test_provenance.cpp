// Provenance (io/provenance.hpp): the fields every output carries, in the forms that
// core/build_info.hpp and cmake/build_info.cmake give them, and the machine's figures checked
// against what Linux reports in /proc and /sys.
#include "io/provenance.hpp"

#include "core/build_info.hpp"
#include "kernel/simd.hpp"
#include "support/test_support.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <regex>
#include <set>
#include <sstream>
#include <string>

namespace {

using namespace brittle;

TEST(Provenance, HasTheBuildTheArithmeticAndTheMachine) {
  const nlohmann::json p = build_provenance();
  std::set<std::string> keys;
  for (const auto& [key, value] : p.items()) keys.insert(key);
  EXPECT_EQ(keys, (std::set<std::string>{"build_type", "commit", "compiler", "cores", "cpu", "dirty", "engine_id", "flags",
                                         "packs", "version"}));
  // cmake/build_info.cmake: `git rev-parse HEAD` (40 hex digits), or "unknown" without git, or
  // "none" if git cannot name a commit; the engine identity is a SHA-256 (64 hex digits).
  EXPECT_TRUE(std::regex_match(p.at("commit").get<std::string>(), std::regex("[0-9a-f]{40}|unknown|none")))
      << p.at("commit");
  EXPECT_TRUE(std::regex_match(p.at("engine_id").get<std::string>(), std::regex("[0-9a-f]{64}"))) << p.at("engine_id");
  EXPECT_TRUE(std::set<std::string>({"true", "false", "unknown"}).count(p.at("dirty").get<std::string>())) << p.at("dirty");
  EXPECT_EQ(p.at("engine_id"), build::engine_id);
  EXPECT_EQ(p.at("flags"), build::flags);
  EXPECT_EQ(p.at("packs"), pack_description());
  EXPECT_EQ(p.at("cpu"), cpu_model());
  EXPECT_EQ(p.at("cores"), online_cores());
}

TEST(Provenance, PacksNameTheIsaAndItsWidths) {
  // A float is half a double's 64 bits, so a SIMD register holds twice as many floats as doubles
  // (AVX-512: 512 / 64 = 8 doubles, 512 / 32 = 16 floats); a double-double pack is a pack of his
  // and a pack of los, as many lanes as doubles.
  const int doubles = simd::Pack<double>::width;
  if (doubles == 1) {
    EXPECT_EQ(pack_description(), "scalar: one node at a time");
  } else {
    EXPECT_EQ(pack_description(), std::string(simd::Pack<double>::isa) + ": " + std::to_string(doubles) + " doubles, " +
                                      std::to_string(2 * doubles) + " floats, " + std::to_string(doubles) +
                                      " double-doubles");
  }
}

TEST(Provenance, CoresAreTheOnlineCpusLinuxLists) {
  // /sys/devices/system/cpu/online lists the online CPUs as ranges and single numbers, "0-1,4".
  std::ifstream in("/sys/devices/system/cpu/online");
  std::string list;
  if (!std::getline(in, list)) GTEST_SKIP() << "no /sys/devices/system/cpu/online";
  int count = 0;
  std::istringstream items(list);
  for (std::string item; std::getline(items, item, ',');) {
    const auto dash = item.find('-');
    count += dash == std::string::npos ? 1 : std::stoi(item.substr(dash + 1)) - std::stoi(item.substr(0, dash)) + 1;
  }
  EXPECT_GE(count, 1);
  EXPECT_EQ(online_cores(), count);
}

TEST(Provenance, TheCpuIsTheModelNameOfProcCpuinfo) {
  // Lines of /proc/cpuinfo read "model name\t: NAME"; the model is NAME, without the label.
  const std::string cpu = cpu_model();
  const std::string ending = ": " + cpu;
  std::ifstream in("/proc/cpuinfo");
  bool listed = false;
  for (std::string line; std::getline(in, line);)
    if (line.rfind("model name", 0) == 0 && line.size() >= ending.size() &&
        line.compare(line.size() - ending.size(), ending.size(), ending) == 0)
      listed = true;
  EXPECT_TRUE(listed || cpu == "unknown") << cpu;
  EXPECT_EQ(cpu.find("model name"), std::string::npos) << cpu;
  EXPECT_FALSE(cpu.empty());
}

}  // namespace
