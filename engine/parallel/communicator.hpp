#pragma once
// The processes of a run (MPI ranks under mpirun, one process otherwise) and the few things
// they do together: copy rows of per-node arrays between them, agree on a flag, and share the
// outcome of work that only rank 0 does. The engine never sees MPI: it hands this interface
// the arrays and the rows, and the interface knows nothing of what the bytes mean.
#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace brittle {

// A per-node array, nodes in row-major order (rows of nx nodes), `bytes` bytes per node, that
// holds the rows from `first_row` on (a rank's window of the plate: core/node_field.hpp): row
// j starts at byte (j - first_row) nx bytes. Every row a call reads or writes lies in it.
struct NodeArray {
  void* data;
  std::size_t bytes;
  int first_row = 0;
};

// Rows [starts[r], starts[r + 1]) belong to rank r.
using RowStarts = std::vector<int>;
// `rows` rows split into `ranks` contiguous ranges of equal cost as whole rows allow, at least
// one row each: every rank but the lowest also evaluates the bonds crossing its lower edge,
// `crossing` rows' worth of them (kernel/schedule.hpp's band_start does the same for threads).
RowStarts balanced_row_starts(int rows, int ranks, double crossing);

class Communicator {
 public:
  virtual ~Communicator() = default;
  virtual int rank() const = 0;
  virtual int size() const = 0;
  // Every rank receives, from their owners, the rows within `width` rows of its own
  // (clipped to the grid), for every array.
  virtual void exchange_halo(const std::vector<NodeArray>& arrays, int nx, const RowStarts& starts, int width) = 0;
  // Rank 0 receives every other rank's rows of every array (the whole plate on rank 0, which
  // alone writes the files; the others keep their own rows and halos). Rank 0's arrays hold
  // the plate (first_row 0).
  virtual void gather_rows(const std::vector<NodeArray>& arrays, int nx, const RowStarts& starts) = 0;
  // Rows change owners, from the split `from` to the split `to`: every rank receives, from its
  // old owner, each row it owns in `to` and did not own in `from`, for every array.
  virtual void move_rows(const std::vector<NodeArray>& arrays, int nx, const RowStarts& from, const RowStarts& to) = 0;
  // Every rank receives, from their owners, the mirror images of its own rows below row `below`
  // (row j's image is row `rows` - 1 - j, rows = starts.back()), for every array: what the mirror
  // measures compare (the pairs of the rows below the crack line), a quarter of a plate moved in
  // all, never a plate to one rank. The owners send from `own`; the images arrive in `images`
  // (arrays of the same kinds, in the same order), but for those the rank owns itself.
  virtual void exchange_mirror_rows(const std::vector<NodeArray>& own, const std::vector<NodeArray>& images, int nx,
                                    const RowStarts& starts, int below) = 0;
  // Every rank's `value`, by rank, on every rank.
  virtual std::vector<double> gather_all(double value) = 0;
  // Rank 0 receives every rank's `bytes`, concatenated in rank order (the others receive
  // nothing): results that are small or sparse, such as the damaged nodes of a crack sample.
  virtual std::string gather_bytes(const std::string& bytes) = 0;
  // The sum of every rank's `value`, on every rank: an integer sum, exact in any order.
  virtual std::int64_t sum(std::int64_t value) = 0;
  // True on every rank if `flag` is true on any; the smallest `value` of any rank.
  virtual bool any(bool flag) = 0;
  virtual int lowest(int value) = 0;
  // `text` of rank `root` on every rank.
  virtual void broadcast(std::string& text, int root) = 0;
  // Stops every process of the run now, with `status` (for failures on one rank only).
  [[noreturn]] virtual void abort(int status) = 0;
  // The ranks `members` (ascending ranks of this communicator, this one among them) as a
  // communicator of their own, in which members[k] is rank k. Only the members call it, each with
  // the same members and `tag` (0 to 32767, MPI's smallest guaranteed tag bound), which tells
  // apart groups created at the same time; the other ranks go on with their own work.
  virtual std::unique_ptr<Communicator> subgroup(const std::vector<int>& members, int tag) = 0;
};

// One process: nothing to exchange.
Communicator& solo();
// The run's processes: MPI_COMM_WORLD when launched by mpirun (start_processes saw
// OMPI_COMM_WORLD_SIZE or PMI_SIZE), solo() otherwise, so that a plain run never touches MPI.
Communicator& world();
void start_processes(int* argc, char*** argv);
void finish_processes();
bool launched_by_mpirun();

// Runs `work` on rank 0 only (file system checks, writing outputs) and makes its outcome every
// rank's: an InputError, RunFailure or RunInterrupted it throws is thrown on every rank, with
// the same key and message, so that every rank stops with the same status and rank 0 prints once.
void on_root(Communicator& comm, const std::function<void()>& work);
// Runs `work` on every rank (each its own share of a study's runs); the first failure, by rank,
// is thrown on every rank once all are done.
void together(Communicator& comm, const std::function<void()>& work);

}  // namespace brittle
