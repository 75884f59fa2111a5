#include "parallel/communicator.hpp"

#include "core/errors.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <stdexcept>

namespace brittle {

RowStarts balanced_row_starts(int rows, int ranks, double crossing) {
  RowStarts starts(ranks + 1);
  const double cost = (rows + crossing * (ranks - 1)) / ranks;
  starts[0] = 0, starts[ranks] = rows;
  for (int r = 1; r < ranks; ++r)
    starts[r] = std::clamp(int(std::lround(r * cost - (r - 1) * crossing)), starts[r - 1] + 1, rows - (ranks - r));
  return starts;
}

namespace {

class Solo final : public Communicator {
 public:
  int rank() const override { return 0; }
  int size() const override { return 1; }
  void exchange_halo(const std::vector<NodeArray>&, int, const RowStarts&, int) override {}
  void gather_rows(const std::vector<NodeArray>&, int, const RowStarts&) override {}
  void move_rows(const std::vector<NodeArray>&, int, const RowStarts&, const RowStarts&) override {}
  void exchange_mirror_rows(const std::vector<NodeArray>&, const std::vector<NodeArray>&, int, const RowStarts&, int) override {}
  std::vector<double> gather_all(double value) override { return {value}; }
  std::string gather_bytes(const std::string& bytes) override { return bytes; }
  std::int64_t sum(std::int64_t value) override { return value; }
  bool any(bool flag) override { return flag; }
  int lowest(int value) override { return value; }
  void broadcast(std::string&, int) override {}
  [[noreturn]] void abort(int status) override { std::_Exit(status); }
  std::unique_ptr<Communicator> subgroup(const std::vector<int>& members, int) override {
    if (members != std::vector<int>{0}) throw std::logic_error("one process has no group but itself");
    return std::make_unique<Solo>();
  }
};

}  // namespace

Communicator& solo() {
  static Solo s;
  return s;
}

bool launched_by_mpirun() { return std::getenv("OMPI_COMM_WORLD_SIZE") || std::getenv("PMI_SIZE"); }

namespace {

// An outcome as text, to send between ranks: "ok", or a kind letter, the key, a NUL, the message.
std::string outcome_of(const std::function<void()>& work) {
  try {
    work();
    return "ok";
  } catch (const InputError& e) {
    return "I" + e.key() + '\0' + std::string(e.what()).substr(e.key().empty() ? 0 : e.key().size() + 2);
  } catch (const RunFailure& e) {
    return std::string("F") + '\0' + e.what();
  } catch (const RunInterrupted& e) {
    return std::string("S") + '\0' + e.what();
  } catch (const std::exception& e) {
    return std::string("E") + '\0' + e.what();
  }
}

void rethrow(const std::string& outcome) {
  if (outcome == "ok") return;
  const std::size_t nul = outcome.find('\0');
  const std::string key = outcome.substr(1, nul - 1), message = outcome.substr(nul + 1);
  switch (outcome[0]) {
    case 'I': throw InputError(key, message);
    case 'F': throw RunFailure(message);
    case 'S': throw RunInterrupted(message);
    default: throw std::runtime_error(message);
  }
}

}  // namespace

void on_root(Communicator& comm, const std::function<void()>& work) {
  if (comm.size() == 1) return work();
  std::string outcome = comm.rank() == 0 ? outcome_of(work) : "ok";
  comm.broadcast(outcome, 0);
  rethrow(outcome);
}

void together(Communicator& comm, const std::function<void()>& work) {
  if (comm.size() == 1) return work();
  std::string outcome = outcome_of(work);
  const int first = comm.lowest(outcome == "ok" ? comm.size() : comm.rank());
  if (first == comm.size()) return;
  comm.broadcast(outcome, first);
  rethrow(outcome);
}

}  // namespace brittle
