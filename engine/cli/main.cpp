// The `brittle` command: run a scene, check a scene, list scene keys, run a study. Bad input exits 2 with one message.
#include "cli/commands.hpp"
#include "core/build_info.hpp"
#include "core/errors.hpp"
#include "parallel/communicator.hpp"

#include <CLI/CLI.hpp>

#include <malloc.h>

#include <csignal>
#include <cstdio>
#include <iostream>

namespace {

// Under mpirun every rank meets the same error at the same point (the ranks parse the same input
// and share the outcome of rank 0's file work, parallel/communicator.hpp), so rank 0 alone
// reports it and every rank exits with its status. An error of another kind may be one rank's
// alone, with the others waiting for it: it stops them all (MPI_Abort).
int finish(int status, const char* prefix = nullptr, const char* message = nullptr, bool collective = true) {
  using namespace brittle;
  Communicator& ranks = world();
  if (message && (ranks.rank() == 0 || !collective)) {
    if (ranks.size() > 1 && !collective) std::fprintf(stderr, "%s(rank %d) %s\n", prefix, ranks.rank(), message);
    else std::fprintf(stderr, "%s%s\n", prefix, message);
  }
  if (!collective && ranks.size() > 1) ranks.abort(status);
  finish_processes();
  return status;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace brittle;
  start_processes(&argc, &argv);  // MPI only when launched by mpirun
  // A file-size limit (ulimit -f) should fail the write with EFBIG, which we report, rather
  // than kill the process.
  std::signal(SIGXFSZ, SIG_IGN);
  // The observers allocate field-sized vectors at every sample (damage as double, the crack
  // tracker's distances, ...). By default glibc hands blocks this large back to the kernel when
  // they are freed, so every sample would fault its pages in again: keep freed memory for reuse
  // instead (what the page faults cost: bench/notes.md, "Where the time goes").
  mallopt(M_MMAP_THRESHOLD, 1 << 30);
  mallopt(M_TRIM_THRESHOLD, 1 << 30);
  CLI::App app{"brittle: deterministic bond-based peridynamics for the Ha & Bobaru crack-branching benchmark"};
  app.require_subcommand(1);
  app.set_version_flag("--version", std::string("brittle ") + build::version + " (commit " + build::commit +
                                        ", dirty " + build::dirty + ", " + build::compiler + ", " + build::build_type + ")");
  register_run(app);
  register_check(app);
  register_keys(app);
  register_study(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return finish(app.exit(e));
  } catch (const CLI::CallForAllHelp& e) {
    return finish(app.exit(e));
  } catch (const CLI::CallForVersion& e) {
    return finish(app.exit(e));
  } catch (const CLI::ParseError& e) {
    if (world().rank() == 0) app.exit(e);
    return finish(kExitInputError);
  } catch (const InputError& e) {
    return finish(kExitInputError, "brittle: error: ", e.what());
  } catch (const RunInterrupted& e) {
    return finish(kExitInterrupted, "\nbrittle: ", e.what());
  } catch (const RunFailure& e) {
    return finish(kExitRunFailure, "brittle: run failed: ", e.what());
  } catch (const std::exception& e) {
    return finish(1, "brittle: internal error: ", e.what(), false);
  }
  return finish(0);
}
