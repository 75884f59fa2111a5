#pragma once
// state_sha256: SHA-256 of the final displacement, velocity and bond state bytes. Values
// contribute only their significant bytes (no long double padding), bonds their canonical
// bits, so equal states give equal hashes whatever kernel or family order produced them.
#include "core/state.hpp"
#include "io/sha256.hpp"
#include "kernel/force_kernel.hpp"

namespace brittle {

template <class S> std::string state_sha256(const State<S>& st, const ForceKernel<S>& kernel) {
  std::vector<std::uint8_t> bytes;
  bytes.reserve(size_t(st.nodes()) * 4 * sizeof(S));
  for (const auto* field : {&st.ux, &st.uy, &st.vx, &st.vy})
    for (const S& v : *field) append_value_bytes(bytes, v);
  kernel.append_bond_state(bytes);
  return sha256_hex(bytes);
}

}  // namespace brittle
