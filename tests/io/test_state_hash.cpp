// state_sha256 (io/state_hash.hpp): what goes into the hash and what does not, on a small run's
// state in long double, whose values carry 10 significant bytes in 16 (core/scalar.hpp): the
// padding must not count, every significant bit and every bond must, the accelerations must not.
#include "io/state_hash.hpp"

#include "run/engine.hpp"
#include "support/test_support.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <vector>

namespace {

using namespace brittle;
using S = long double;

// The small scene of the paper's material and loading (tests/support), 20 steps in.
struct SteppedRun {
  SteppedRun() : engine(test::load(test::small_scene(41, 16)).scene, 1) {
    for (int k = 0; k < 20; ++k) engine.step();
  }
  std::string hash(const State<S>& st) const { return state_sha256(st, engine.kernel()); }
  Engine<S, PlainSum<S>> engine;
};

TEST(StateHash, PaddingBytesDoNotCount) {
  static_assert(sizeof(S) == 16 && ScalarTraits<S>::significant_bytes == 10);
  SteppedRun run;
  State<S> padded = run.engine.state();
  for (auto* field : {&padded.ux, &padded.uy, &padded.vx, &padded.vy, &padded.ax, &padded.ay})
    for (S& v : *field) std::memset(reinterpret_cast<unsigned char*>(&v) + 10, 0xa5, 6);
  EXPECT_EQ(run.hash(padded), run.hash(run.engine.state()));
}

TEST(StateHash, EverySignificantBitCounts) {
  SteppedRun run;
  const std::string before = run.hash(run.engine.state());
  // The top significant byte (sign and exponent) of the last node's vy, and the lowest mantissa
  // bit of the first node's ux: the two ends of the hashed bytes of a value, at the two ends of
  // the hashed fields.
  State<S> changed = run.engine.state();
  reinterpret_cast<unsigned char*>(&changed.vy[changed.nodes() - 1])[9] ^= 0x01;
  EXPECT_NE(run.hash(changed), before);
  changed = run.engine.state();
  reinterpret_cast<unsigned char*>(&changed.ux[0])[0] ^= 0x01;
  EXPECT_NE(run.hash(changed), before);
}

TEST(StateHash, AccelerationsDoNotCount) {
  // The header: displacement, velocity and bond state; the accelerations follow from them.
  SteppedRun run;
  State<S> changed = run.engine.state();
  for (S& a : changed.ax) a += 1;
  for (S& a : changed.ay) a -= 1;
  EXPECT_EQ(run.hash(changed), run.hash(run.engine.state()));
}

TEST(StateHash, TheBondsCount) {
  // At t = 0 every displacement and velocity is zero with or without the pre-crack, which cuts the
  // bonds crossing y = 0 at x <= 0 (scene/schema.cpp): the two states differ in their bonds only.
  const Engine<S, PlainSum<S>> cut(test::load(test::small_scene(41, 16)).scene, 1);
  const Engine<S, PlainSum<S>> whole(test::load(test::small_scene(41, 16), {{"precrack.enabled", "false"}}).scene, 1);
  for (const auto* st : {&cut.state(), &whole.state()})
    for (const auto* field : {&st->ux, &st->uy, &st->vx, &st->vy})
      for (const S& v : *field) ASSERT_EQ(v, S(0));
  std::vector<std::uint8_t> cut_bits, whole_bits;
  cut.kernel().append_bond_state(cut_bits);
  whole.kernel().append_bond_state(whole_bits);
  ASSERT_NE(cut_bits, whole_bits);
  EXPECT_NE(state_sha256(cut.state(), cut.kernel()), state_sha256(whole.state(), whole.kernel()));
}

}  // namespace
