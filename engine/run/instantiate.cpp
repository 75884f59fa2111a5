// The one place where the engine is instantiated: every scalar type times every accumulator.
#include "discretization/element_spacing.hpp"
#include "kernel/fast_kernel.hpp"
#include "run/engine_impl.hpp"

namespace brittle {

template <class S, class Acc>
std::unique_ptr<ForceKernel<S>> make_kernel(const Scene& scene, const Grid<S>& grid, const LawConstants<S>& law,
                                            int threads) {
  // The scene resolves to the reference kernel whatever the fast one cannot run (scene.cpp); the
  // fast one would silently compute something else.
  if (scene.numerics.kernel == KernelKind::Fast && !kernel_reason(scene).empty())
    throw std::logic_error("the fast kernel cannot run this scene: " + kernel_reason(scene));
  if (scene.numerics.kernel == KernelKind::Fast)
    return std::make_unique<FastKernel<S, Acc>>(kernel_setup(scene, threads), grid, law);
  Family<S> family =
      make_family<S>(grid, scene.grid.horizon_factor, scene.numerics.order, scene.precrack.enabled, scene.precrack.test);
  // conventions.horizon = per_node: each node's own spacing h_i from its element edges.
  const std::vector<double> spacing =
      scene.conventions.horizon == HorizonRule::PerNode ? element_spacing(grid) : std::vector<double>();
  if (!spacing.empty()) {
    std::vector<double> delta(spacing.size());
    for (size_t n = 0; n < delta.size(); ++n) delta[n] = scene.grid.horizon_factor * spacing[n];
    restrict_to_node_horizons(family, delta);
  }
  BondConventions<S> conventions = make_bond_conventions(scene.conventions, grid, family, scene.grid.horizon_factor, spacing);
  conventions.single_part = scene.numerics.single_precision_part;
  return std::make_unique<ReferenceKernel<S, Acc>>(std::move(family), law, threads, std::move(conventions), grid.shape.nx);
}

#define BRITTLE_INSTANTIATE(S)                   \
  template class Engine<S, PlainSum<S>>;         \
  template class Engine<S, KahanSum<S>>;         \
  template LawConstants<S> law_constants<S>(const Scene&, const Grid<S>&);
BRITTLE_FOR_EACH_SCALAR(BRITTLE_INSTANTIATE)
#undef BRITTLE_INSTANTIATE

}  // namespace brittle

// ---- run-time choice -> compiled combination ----
#include "run/runner_impl.hpp"

namespace brittle {

RunPaths run_paths(const std::string& out_dir, const std::string& name) {
  const std::filesystem::path dir(out_dir);
  return {(dir / (name + ".h5")).string(), (dir / (name + ".xmf")).string(), (dir / (name + ".summary.json")).string()};
}

template <class S> nlohmann::json run_with_accumulator(const LoadedScene& scene, const RunOptions& options) {
  return scene.scene.numerics.accumulator == AccumulatorKind::Kahan ? run_typed<S, KahanSum<S>>(scene, options)
                                                                    : run_typed<S, PlainSum<S>>(scene, options);
}

LoadedScene scene_of_checkpoint(const std::string& dir_and_name) {
  return read_first_usable_checkpoint(dir_and_name, [](const std::string& path) {
    try {
      return load_scene_json(checkpoint_scene(path), {});
    } catch (const InputError& e) {
      throw CheckpointError(std::string("its scene is not valid: ") + e.what());
    }
  });
}

nlohmann::json run_scene(const LoadedScene& scene, const RunOptions& options) {
  return visit_arithmetic(scene.scene.numerics.scalar, scene.scene.numerics.rounding, [&](auto type) {
    return run_with_accumulator<typename decltype(type)::type>(scene, options);
  });
}

}  // namespace brittle
