// world() under mpirun: MPI_COMM_WORLD, and the groups of its ranks that a study gives one run.
// Every message is bytes (MPI_BYTE): the ranks run the same binary, so a long double or
// binary128 means the same bytes on each.
#include "parallel/communicator.hpp"

#define OMPI_SKIP_MPICXX 1  // the C interface only (Open MPI would pull in its deprecated C++ bindings)
#include <mpi.h>

#include <algorithm>
#include <climits>
#include <stdexcept>

namespace brittle {
namespace {

class Ranks final : public Communicator {
 public:
  // `owned`: a group this object created, freed with it (MPI_COMM_WORLD is MPI's own).
  Ranks(MPI_Comm comm, bool owned) : comm_(comm), owned_(owned) {
    MPI_Comm_rank(comm_, &rank_);
    MPI_Comm_size(comm_, &size_);
  }
  ~Ranks() override {
    if (owned_) MPI_Comm_free(&comm_);
  }
  Ranks(const Ranks&) = delete;
  Ranks& operator=(const Ranks&) = delete;
  int rank() const override { return rank_; }
  int size() const override { return size_; }

  void exchange_halo(const std::vector<NodeArray>& arrays, int nx, const RowStarts& starts, int width) override {
    // Rank q sends rank r the rows of q's that lie in r's halo [first - width, first) and
    // [end, end + width); any rank may be a partner when ranks own fewer rows than the width.
    const int ny = starts.back();
    auto in_halo = [&](int r, int q, auto&& each) {  // rows of q's in r's halo
      const int below0 = std::max(0, starts[r] - width), above1 = std::min(ny, starts[r + 1] + width);
      each(std::max(below0, starts[q]), std::min(starts[r], starts[q + 1]));
      each(std::max(starts[r + 1], starts[q]), std::min(above1, starts[q + 1]));
    };
    copy_rows(arrays, nx, in_halo);
  }

  void move_rows(const std::vector<NodeArray>& arrays, int nx, const RowStarts& from, const RowStarts& to) override {
    auto moving = [&](int r, int q, auto&& each) {  // rows r owns in `to` that q owned in `from`
      if (r != q) each(std::max(to[r], from[q]), std::min(to[r + 1], from[q + 1]));
    };
    copy_rows(arrays, nx, moving);
  }

  void exchange_mirror_rows(const std::vector<NodeArray>& own, const std::vector<NodeArray>& images_of, int nx,
                            const RowStarts& starts, int below) override {
    const int ny = starts.back();
    auto images = [&](int r, int q, auto&& each) {  // rows of q's that are images of r's rows below `below`
      each(std::max(ny - std::min(starts[r + 1], below), starts[q]), std::min(ny - starts[r], starts[q + 1]));
    };
    copy_rows(own, images_of, nx, images);
  }

  std::string gather_bytes(const std::string& bytes) override {
    const int mine = checked_count(bytes.size());
    std::vector<int> counts(rank_ == 0 ? size_ : 0), offsets(counts.size());
    MPI_Gather(&mine, 1, MPI_INT, counts.data(), 1, MPI_INT, 0, comm_);
    std::string all;
    if (rank_ == 0) {
      std::size_t total = 0;
      for (int r = 0; r < size_; ++r) offsets[r] = checked_count(total), total += std::size_t(counts[r]);
      all.resize(total);
    }
    MPI_Gatherv(bytes.data(), mine, MPI_BYTE, all.data(), counts.data(), offsets.data(), MPI_BYTE, 0, comm_);
    return all;
  }

  std::int64_t sum(std::int64_t value) override {
    long long mine = value, all = 0;
    MPI_Allreduce(&mine, &all, 1, MPI_LONG_LONG, MPI_SUM, comm_);
    return all;
  }

  std::vector<double> gather_all(double value) override {
    std::vector<double> all(std::size_t(size_), 0.0);
    MPI_Allgather(&value, 1, MPI_DOUBLE, all.data(), 1, MPI_DOUBLE, comm_);
    return all;
  }

  void gather_rows(const std::vector<NodeArray>& arrays, int nx, const RowStarts& starts) override {
    std::vector<int> counts(size_), offsets(size_);
    for (const NodeArray& a : arrays) {
      for (int r = 0; r < size_; ++r) {
        counts[r] = checked_count(std::size_t(starts[r + 1] - starts[r]) * nx * a.bytes);
        offsets[r] = checked_count(std::size_t(starts[r]) * nx * a.bytes);
      }
      if (rank_ == 0) {
        if (a.first_row != 0) throw std::logic_error("gather_rows: rank 0's arrays must hold the plate");
        MPI_Gatherv(MPI_IN_PLACE, 0, MPI_BYTE, a.data, counts.data(), offsets.data(), MPI_BYTE, 0, comm_);
      } else {
        char* mine = static_cast<char*>(a.data) + std::size_t(starts[rank_] - a.first_row) * nx * a.bytes;
        MPI_Gatherv(mine, counts[rank_], MPI_BYTE, nullptr, nullptr, nullptr, MPI_BYTE, 0, comm_);
      }
    }
  }

  bool any(bool flag) override {
    int mine = flag ? 1 : 0, all = 0;
    MPI_Allreduce(&mine, &all, 1, MPI_INT, MPI_LOR, comm_);
    return all != 0;
  }

  int lowest(int value) override {
    int all = 0;
    MPI_Allreduce(&value, &all, 1, MPI_INT, MPI_MIN, comm_);
    return all;
  }

  void broadcast(std::string& text, int root) override {
    long long size = (long long)text.size();
    MPI_Bcast(&size, 1, MPI_LONG_LONG, root, comm_);
    text.resize(std::size_t(size));
    MPI_Bcast(text.data(), checked_count(text.size()), MPI_BYTE, root, comm_);
  }

  [[noreturn]] void abort(int status) override {
    MPI_Abort(MPI_COMM_WORLD, status);  // the whole job: a group's failure stops the study
    std::_Exit(status);
  }

  std::unique_ptr<Communicator> subgroup(const std::vector<int>& members, int tag) override {
    MPI_Group all = MPI_GROUP_NULL, some = MPI_GROUP_NULL;
    MPI_Comm_group(comm_, &all);
    MPI_Group_incl(all, int(members.size()), members.data(), &some);
    MPI_Comm group = MPI_COMM_NULL;
    MPI_Comm_create_group(comm_, some, tag, &group);  // collective over the members only
    MPI_Group_free(&some);
    MPI_Group_free(&all);
    return std::make_unique<Ranks>(group, true);
  }

 private:
  // Copies rows between ranks, all at once: `rows(r, q, each)` calls each(lo, hi) for the rows
  // [lo, hi) of rank q's that rank r receives (an empty range when hi <= lo), sent from
  // `from` and received into `to` (the same arrays but for the mirror images).
  template <class Rows> void copy_rows(const std::vector<NodeArray>& arrays, int nx, Rows&& rows) {
    copy_rows(arrays, arrays, nx, rows);
  }
  template <class Rows>
  void copy_rows(const std::vector<NodeArray>& from, const std::vector<NodeArray>& to, int nx, Rows&& rows) {
    std::vector<MPI_Request> requests;
    for (int q = 0; q < size_; ++q) {
      if (q == rank_) continue;
      for (std::size_t k = 0; k < from.size(); ++k) {
        auto post = [&, k](bool send, int peer) {
          return [&, k, send, peer](int lo, int hi) {
            if (lo >= hi) return;
            const NodeArray& a = send ? from[k] : to[k];
            char* at = static_cast<char*>(a.data) + std::size_t(lo - a.first_row) * nx * a.bytes;
            const int count = checked_count(std::size_t(hi - lo) * nx * a.bytes);
            requests.emplace_back();
            if (send) MPI_Isend(at, count, MPI_BYTE, peer, int(k), comm_, &requests.back());
            else MPI_Irecv(at, count, MPI_BYTE, peer, int(k), comm_, &requests.back());
          };
        };
        rows(q, rank_, post(true, q));   // my rows that q receives
        rows(rank_, q, post(false, q));  // q's rows that I receive
      }
    }
    MPI_Waitall(int(requests.size()), requests.data(), MPI_STATUSES_IGNORE);
  }

  // MPI counts are ints: an array of more than 2 GiB per message would need derived types.
  static int checked_count(std::size_t bytes) {
    if (bytes > std::size_t(INT_MAX)) throw std::runtime_error("MPI message over 2 GiB (not supported)");
    return int(bytes);
  }
  MPI_Comm comm_;
  bool owned_;
  int rank_ = 0, size_ = 1;
};

Ranks* world_ = nullptr;

}  // namespace

void start_processes(int* argc, char*** argv) {
  if (!launched_by_mpirun() || world_) return;
  int provided = 0;
  MPI_Init_thread(argc, argv, MPI_THREAD_FUNNELED, &provided);  // only the main thread calls MPI
  world_ = new Ranks(MPI_COMM_WORLD, false);
}

void finish_processes() {
  if (!world_) return;
  MPI_Finalize();
}

Communicator& world() { return world_ ? *world_ : solo(); }

}  // namespace brittle
