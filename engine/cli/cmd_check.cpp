#include "cli/commands.hpp"
#include "parallel/communicator.hpp"
#include "run/memory_limit.hpp"
#include "scene/derived.hpp"
#include "scene/rank_memory.hpp"
#include "scene/scene.hpp"
#include "scene/schema.hpp"

#include <algorithm>
#include <cstdio>
#include <memory>

namespace brittle {

namespace {

// Every conventions.* key (docs/authors-code-conventions.md) as key = value, and precrack.counts_as_damage, which the
// authors_code preset also sets.
std::string conventions_line(const nlohmann::json& resolved) {
  std::string out;
  for (const auto& [key, value] : resolved.at("conventions").items())
    out += (out.empty() ? "" : ", ") + key + " = " + value.get<std::string>();
  return out + ", precrack.counts_as_damage = " + (resolved.at("precrack").at("counts_as_damage").get<bool>() ? "true" : "false");
}

double mib(std::int64_t bytes) { return double(bytes) / (1024.0 * 1024.0); }

}  // namespace

void register_check(CLI::App& app) {
  struct Args {
    std::string scene;
    std::vector<std::string> sets;
    bool json = false;
    int ranks = 0;  // 0: the processes this check runs on (mpirun -np N, or 1)
  };
  auto args = std::make_shared<Args>();
  auto* cmd = app.add_subcommand("check", "Validate a scene and print what follows from it");
  cmd->add_option("scene", args->scene, "scene file (JSON)")->required();
  cmd->add_option("--set", args->sets, "override a scene key: KEY=VALUE (repeatable)");
  cmd->add_flag("--json", args->json, "print the resolved scene and derived quantities as JSON");
  cmd->add_option("--ranks", args->ranks, "print the memory per rank for a run on this many MPI ranks (default: the ranks "
                                          "this check runs on)")
      ->check(CLI::Range(1, 1 << 20));
  cmd->callback([args]() {
    Overrides overrides;
    for (const auto& s : args->sets) overrides.push_back(parse_override(s));
    const LoadedScene loaded = load_scene_file(args->scene, overrides);
    const Scene& s = loaded.scene;
    const Derived d = derive(s);
    if (world().rank() != 0) return;  // under mpirun: rank 0 prints (every rank validated)
    const int ranks = args->ranks > 0 ? args->ranks : world().size();
    const RankMemory m = rank_memory(s, d, ranks);
    if (args->json) {
      const nlohmann::json memory = {{"ranks", ranks},
                                     {"rank0_bytes", m.root},
                                     {"other_rank_bytes", m.other},
                                     {"output_file_bytes", m.output_file},
                                     {"snapshot_bytes", m.snapshots}};
      std::printf("%s\n", nlohmann::json({{"scene", loaded.resolved}, {"derived", derived_json(d)}, {"memory_per_rank", memory}})
                               .dump(2)
                               .c_str());
      return;
    }
    std::printf("scene %s: valid\n", s.name.c_str());
    std::printf("  grid            %d x %d, %s frame, %s, dx = %.6g m, dy = %.6g m, plate %.4g x %.4g m\n", s.grid.nx,
                s.grid.ny, frame_name(s.grid.frame), s.grid.vertex ? "nodes on the vertices" : "cell-centred", d.dx, d.dy,
                s.grid.length, d.plate_width);
    std::printf("  horizon         delta = %.6g m (m = %g), %d offsets per complete family\n", d.delta,
                s.grid.horizon_factor, d.stencil_size);
    const bool authors_c = s.conventions.micromodulus == MicromodulusForm::Authors;
    std::printf("  micromodulus    c = %.6e N/m^6 (%s)\n", d.micromodulus,
                authors_c ? "13.5E / (pi delta^3), the authors' code" : "9E / (pi delta^3)");
    std::printf("  critical str.   s0 = %.6e (%s)\n", d.critical_stretch,
                authors_c ? "sqrt(8 pi G0 / (27 E delta)), the authors' code" : "sqrt(4 pi G0 / (9 E delta))");
    std::printf("  conventions     %s\n", conventions_line(loaded.resolved).c_str());
    std::printf("  loading         sigma = %.4g Pa as body force %.6e N/m^3 on the top/bottom rows\n",
                s.loading.traction, d.body_force);
    std::printf("  time step       dt = %.4g s; stable bound (Silling-Askari) %.6g s (dt = %.3f of it)\n",
                s.numerics.time_step, d.stable_time_step, s.numerics.time_step / d.stable_time_step);
    std::printf("  time            end %.6g s = %lld steps\n", s.time.end, (long long)d.steps);
    std::printf("  nodes / bonds   %lld nodes, %lld family entries (each bond at both ends), %lld pre-crack bonds removed\n",
                (long long)d.nodes, (long long)d.bonds, (long long)d.precrack_bonds);
    std::printf("  arithmetic      %s, %s order, %s accumulator, %s stretch, %s kernel, fracture %s\n",
                scalar_name(s.numerics.scalar), order_name(s.numerics.order), accumulator_name(s.numerics.accumulator),
                stretch_form_name(s.numerics.stretch), kernel_name(s.numerics.kernel), fracture_model_name(s.fracture.model));
    std::printf("  kernel          %s: %s\n", kernel_name(s.numerics.kernel),
                kernel_reason(s).empty() ? "numerics.kernel (the fast kernel serves every convention in force)"
                                         : kernel_reason(s).c_str());
    // The controlled runs of the double-precision puzzle: printed only when one is in force.
    const nlohmann::json& numerics = loaded.resolved.at("numerics");
    const std::string integrator = numerics.at("integrator"), part = numerics.at("single_precision_part");
    if (integrator != "velocity_verlet" || part != "none" || !numerics.at("single_precision_constants").empty() ||
        s.grid.coordinate_decimals > 0 || s.precrack.test == PrecrackTest::Segment)
      std::printf("  controlled      integrator %s, single-precision part %s, single-precision constants %s, "
                  "coordinate decimals %d (0: exact), pre-crack test %s\n",
                  integrator.c_str(), part.c_str(), numerics.at("single_precision_constants").dump().c_str(),
                  s.grid.coordinate_decimals, loaded.resolved.at("precrack").at("test").get<std::string>().c_str());
    if (s.perturbation.kind != PerturbationKind::None)
      std::printf("  perturbation    %s, epsilon = %g, %s\n", perturbation_kind_name(s.perturbation.kind),
                  s.perturbation.epsilon,
                  s.perturbation.kind == PerturbationKind::RandomGrid ? "every node, each independently (a random grid)"
                                                                        : "upper half only (mirror-asymmetric)");
    std::printf("  memory          about %.1f MiB of state\n", mib(d.memory_bytes));
    std::printf("  memory per rank %s about %.1f MiB (the state, %zu snapshot(s) kept to the end and NAME.h5 (%.1f MiB) "
                "built in memory)",
                ranks == 1 ? "1 process:" : (std::to_string(ranks) + " ranks: rank 0").c_str(), mib(m.root),
                s.outputs.snapshots.size(), mib(m.output_file));
    if (ranks > 1)
      std::printf(", each other rank about %.1f MiB; every rank holds the whole plate, so more ranks do not lower it", mib(m.other));
    std::printf("\n");
    // Under mpirun the ranks mpirun put here; asked for N ranks from a plain shell, all N here.
    const int sharing = launched_by_mpirun() ? ranks_here() : ranks;
    const double here = mib(machine_memory() / sharing), need = mib(std::max(m.root, m.other));
    std::printf("  this machine    %.1f MiB for each of %d rank(s) on it: %s\n", here, sharing,
                need <= here ? "the run fits" : "brittle run refuses it here (grid.nx)");
  });
}

void register_keys(CLI::App& app) {
  auto* cmd = app.add_subcommand("keys", "Print every scene key (type, default, allowed values) as a Markdown table");
  cmd->callback([]() {
    if (world().rank() == 0) std::printf("%s", schema_markdown().c_str());
  });
}

}  // namespace brittle
