// A program linked like `brittle` (the engine library: MPI, HDF5 and the rest) that leaks on
// purpose, for tests/sanitize/test_sanitizers.cpp: under mpirun it starts and finishes
// MPI as `brittle` does, so Open MPI leaves what it always leaves (and the suppressions of
// tests/sanitize/openmpi.supp hide), and it leaks two blocks of its own that LeakSanitizer
// must still report: one from `new` in this file, one allocated inside HDF5.
#include "parallel/communicator.hpp"

#include <hdf5.h>

#include <cstdio>

namespace {

// The sizes name the blocks in the report.
constexpr int kOwnBytes = 4242;
constexpr int kHdf5Bytes = 2424;

// Stored through a volatile pointer, so that the compiler keeps the allocations; overwritten
// at once, so that nothing points to them at exit.
void* volatile sink = nullptr;

[[gnu::noinline]] void leak_from_own_code() { sink = new char[kOwnBytes]; sink = nullptr; }
[[gnu::noinline]] void leak_through_hdf5() { sink = H5allocate_memory(kHdf5Bytes, false); sink = nullptr; }

}  // namespace

int main(int argc, char** argv) {
  brittle::start_processes(&argc, &argv);  // MPI_Init_thread under mpirun, as in `brittle`
  brittle::Communicator& ranks = brittle::world();
  const std::vector<double> all = ranks.gather_all(ranks.rank());  // some MPI traffic, as in a run
  leak_from_own_code();
  leak_through_hdf5();
  if (ranks.rank() == 0) std::printf("leak probe: %d ranks, leaked %d and %d bytes\n", int(all.size()), kOwnBytes, kHdf5Bytes);
  brittle::finish_processes();
  return 0;
}
