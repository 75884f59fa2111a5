// The `brittle` command: run a scene, check a scene, list scene keys, run a study. Bad input exits 2 with one message.
#include "cli/commands.hpp"
#include "core/build_info.hpp"
#include "core/errors.hpp"

#include <CLI/CLI.hpp>

#include <malloc.h>

#include <csignal>
#include <cstdio>
#include <iostream>

int main(int argc, char** argv) {
  using namespace brittle;
  // A file-size limit (ulimit -f) should fail the write with EFBIG, which we report, rather
  // than kill the process.
  std::signal(SIGXFSZ, SIG_IGN);
  // The observers allocate field-sized vectors at every sample (damage as double, the crack
  // tracker's distances, ...). By default glibc hands blocks this large back to the kernel when
  // they are freed, so every sample faults its pages in again, which under this VM's
  // hypervisor made the serial sampling several times slower than its arithmetic (perf: page
  // faults and zero fills in find_crack). Keep freed memory for reuse instead.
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
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return kExitInputError;
  } catch (const InputError& e) {
    std::fprintf(stderr, "brittle: error: %s\n", e.what());
    return kExitInputError;
  } catch (const RunInterrupted& e) {
    std::fprintf(stderr, "\nbrittle: %s\n", e.what());
    return kExitInterrupted;
  } catch (const RunFailure& e) {
    std::fprintf(stderr, "brittle: run failed: %s\n", e.what());
    return kExitRunFailure;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "brittle: internal error: %s\n", e.what());
    return 1;
  }
  return 0;
}
