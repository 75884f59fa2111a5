// `mpirun -np N brittle run`: the same bits as the one-process run for any N (state_sha256,
// every summary number, every dataset of NAME.h5), errors once with the same status, no
// output from a failed run, and checkpoints that move between rank counts. The runs are
// small (60x24, 1840 steps) and oversubscribed (N up to 8 on this 2-core machine).
#include "discretization/stencil.hpp"
#include "support/test_support.hpp"

#include <gtest/gtest.h>
#include <hdf5.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <thread>

namespace {

using namespace brittle;
namespace fs = std::filesystem;
using nlohmann::json;

// mpirun as root needs --allow-run-as-root; oversubscribed ranks must yield when they wait
// (otherwise a waiting rank spins on the core the rank it waits for needs).
// `options`: more mpirun options (an environment variable for the ranks, say).
std::string mpirun(int ranks, const std::string& options = "") {
  return "mpirun --allow-run-as-root --oversubscribe --mca mpi_yield_when_idle 1 -x OMP_WAIT_POLICY=PASSIVE " + options +
         " -np " + std::to_string(ranks) + " " + BRITTLE_BIN;
}

test::CommandResult shell(const std::string& command) { return test::run_shell(command); }

// The lines brittle printed (mpirun adds its own notes about a non-zero exit; they are not ours).
std::vector<std::string> brittle_lines(const std::string& output) {
  std::vector<std::string> lines;
  std::istringstream in(output);
  for (std::string line; std::getline(in, line);)
    if (line.rfind("brittle", 0) == 0) lines.push_back(line);
  return lines;
}

// Every dataset of an HDF5 file: path -> raw bytes in the file's own type.
std::map<std::string, std::string> datasets(const std::string& path) {
  std::map<std::string, std::string> out;
  const hid_t file = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  EXPECT_GE(file, 0) << path;
  if (file < 0) return out;
  struct Visit {
    hid_t file;
    std::map<std::string, std::string>* out;
  } visit{file, &out};
  H5Lvisit(file, H5_INDEX_NAME, H5_ITER_INC,
           [](hid_t, const char* name, const H5L_info_t*, void* data) -> herr_t {
             auto* v = static_cast<Visit*>(data);
             const hid_t object = H5Oopen(v->file, name, H5P_DEFAULT);
             if (H5Iget_type(object) == H5I_DATASET) {
               const hid_t type = H5Dget_type(object), space = H5Dget_space(object);
               std::string bytes(std::size_t(H5Sget_simple_extent_npoints(space)) * H5Tget_size(type), '\0');
               H5Dread(object, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, bytes.data());
               (*v->out)[name] = bytes;
               H5Sclose(space), H5Tclose(type);
             }
             H5Oclose(object);
             return 0;
           },
           &visit);
  H5Fclose(file);
  return out;
}

// The summary without what measures the machine (times) or names the split (ranks).
json comparable(json summary) {
  for (const char* key :
       {"loop_seconds", "wall_seconds", "ns_per_bond_update", "ranks", "communication_seconds", "rank_rows", "plate_gathers"})
    summary.erase(key);
  if (summary.contains("preload")) summary["preload"].erase("solve_seconds");  // the static solve's time
  return summary;
}

struct Outputs {
  json summary;
  std::map<std::string, std::string> h5;
};

Outputs run(const std::string& launcher, const std::string& scene, const std::string& sets, const std::string& out) {
  const auto r = shell(launcher + " run " + scene + " " + sets + " --out " + out + " --quiet --threads 1");
  EXPECT_EQ(r.status, 0) << r.output;
  if (r.status != 0) return {};
  const std::string name = fs::path(scene).stem().string();
  return {test::read_json(out + "/" + name + ".summary.json"), datasets(out + "/" + name + ".h5")};
}

std::string scene_file(const std::string& name) { return std::string(BRITTLE_SOURCE_DIR) + "/studies/scenes/" + name + ".json"; }
const std::string kSmall = "--set grid.nx=60 --set grid.ny=24";

// One scene variant, the serial run against several rank counts: 2 (two halves), 3, 5 and 8
// (3 rows each, fewer than the stencil's radius of 4: halos from ranks two away). Returns the
// split runs' summaries.
std::vector<json> expect_same_bits(const std::string& scene, const std::string& sets, const std::vector<int>& ranks,
                                   const std::string& mpirun_options = "") {
  test::TempDir dir;
  std::vector<json> summaries;
  const Outputs serial = run(BRITTLE_BIN, scene, sets, dir.file("serial"));
  EXPECT_FALSE(serial.h5.empty());
  if (serial.h5.empty()) return summaries;
  EXPECT_EQ(serial.summary["ranks"], 1);
  for (int n : ranks) {
    const Outputs split = run(mpirun(n, mpirun_options), scene, sets, dir.file("np" + std::to_string(n)));
    EXPECT_FALSE(split.h5.empty()) << n << " ranks";
    if (split.h5.empty()) return summaries;
    summaries.push_back(split.summary);
    EXPECT_EQ(split.summary["ranks"], n);
    EXPECT_EQ(split.summary["state_sha256"], serial.summary["state_sha256"]) << n << " ranks, " << sets;
    EXPECT_EQ(comparable(split.summary), comparable(serial.summary)) << n << " ranks, " << sets;
    EXPECT_EQ(split.h5.size(), serial.h5.size());
    for (const auto& [path, bytes] : serial.h5) EXPECT_TRUE(split.h5.count(path) && split.h5.at(path) == bytes) << path << ", " << n << " ranks";
  }
  return summaries;
}

TEST(MpiRun, Fig4aSameBitsForAnyRanks) { expect_same_bits(scene_file("fig4a"), kSmall, {2, 3, 8}); }

// The checks and samples of a split run are computed by rows, each rank its own
// (Engine::row_shares_to_root): rank 0 receives the plate only for a snapshot and for the outputs at the
// end. Fig. 4a on 60 x 24 checks every 20 steps of 25 ns, on which its samples fall too (the
// mirror pair and the crack every 0.5 us, the energies every 1 us): a gather at each check, 92 in
// 1840 steps, when rank 0 computed them all. Here 2 (a snapshot at 10 us, and the end, whose
// snapshot goes with the outputs), with the serial run's bits in every dataset.
TEST(MpiRun, SamplesAndChecksGiveRankZeroNoPlate) {
  for (const json& s : expect_same_bits(scene_file("fig4a"), kSmall + " --set 'outputs.snapshots=[1e-5,4.6e-5]'", {3, 8}))
    EXPECT_EQ(s["plate_gathers"], 2);
}

// The engine's per-node arrays (u, v, a, the body force; C too when preloaded) on a split run
// (Engine::hold_rows): rank 0 holds the plate, from which it writes the files; every other rank
// its own rows and the rows within the stencil's radius of them (what its evaluations read), so
// that what it holds follows its rows, not the plate. 8 ranks on 60 x 24 own about 3 rows each
// and hold at most 3 + 2 x 4 of the 24 while the rows follow the ranks' speeds; the summary's
// rank_rows says what each held at the end and at most. The preloaded pulse with rows moved at
// every step moves C too.
TEST(MpiRun, RanksButTheFirstHoldTheirRowsAndTheirHaloOnly) {
  const int nx = 60, ny = 24, radius = stencil_radius(4.01);  // kSmall; fig4a's horizon factor
  ASSERT_EQ(radius, 4);  // the rows a node's family reaches (discretization/stencil.hpp)
  auto expect_windows = [&](const json& s, bool rows_stay_near_a_third) {
    const auto starts = s["rank_rows"]["last_starts"].get<std::vector<int>>();
    const auto held = s["rank_rows"]["state_nodes"].get<std::vector<std::int64_t>>();
    const auto largest = s["rank_rows"]["largest_state_nodes"].get<std::vector<std::int64_t>>();
    ASSERT_EQ(held.size() + 1, starts.size());
    EXPECT_EQ(held[0], nx * ny);
    for (std::size_t r = 1; r < held.size(); ++r) {
      const int first = std::max(0, starts[r] - radius), end = std::min(ny, starts[r + 1] + radius);
      EXPECT_EQ(held[r], std::int64_t(end - first) * nx) << "rank " << r << " of " << held.size();
      EXPECT_GE(largest[r], held[r]);
      if (rows_stay_near_a_third) {
        EXPECT_LT(largest[r], nx * ny) << "rank " << r << " of " << held.size();
      }
    }
  };
  for (const json& s : expect_same_bits(scene_file("fig4a"), kSmall, {8})) expect_windows(s, true);
  // PreloadedRisingPulseSameBitsAndEnergies' run, its edges moved by up to 6 rows at every step.
  const std::string preloaded = kSmall + " --set loading.mode=preloaded --set loading.preload_fraction=0.8 "
                                         "--set loading.rise_time=1e-6 --set time.end=4e-6 --set outputs.snapshots=[4e-6]";
  for (const json& s : expect_same_bits(scene_file("fig9a"), preloaded, {3}, "-x BRITTLE_TEST_SHUFFLE_RANK_ROWS=1"))
    expect_windows(s, false);
}

// What writes per-node arrays outside the kernels and the Velocity-Verlet steps, on windows of
// their ranks' rows (Engine::hold_rows): the velocity perturbation (written only where a rank
// holds the node), the traction perturbation (the body force, narrowed to the window), the
// leapfrog integrator and u stored as float. 4 us (160 steps) on 3 ranks.
TEST(MpiRun, PerturbationsLeapfrogAndFloatDisplacementsSameBits) {
  const std::string sets = kSmall + " --set time.end=4e-6 --set outputs.snapshots=[4e-6] ";
  for (const char* variant : {"--set perturbation.kind=velocity --set perturbation.epsilon=1e-3",
                              "--set perturbation.kind=traction --set perturbation.epsilon=1e-3",
                              "--set numerics.integrator=position_verlet", "--set numerics.single_precision_part=displacements"})
    expect_same_bits(scene_file("fig4a"), sets + variant, {3});
}

// Rows that change ranks at every step (BRITTLE_TEST_SHUFFLE_RANK_ROWS moves each edge by -6..6
// rows, whatever the times, more than the stencil radius of 4; rebalance_ranks): each moved row's whole state (u, v, a, the bond
// bits of both ends, broken energies, s_crit) goes to its new owner, so the bits are the serial
// run's. The damage-dependent law with Kahan sums has the most per-node state to move.
TEST(MpiRun, RowsMovingBetweenRanksAtEveryStepKeepTheBits) {
  const std::string sets = kSmall + " --set fracture.model=damage_dependent --set numerics.accumulator=kahan "
                                    "--set 'outputs.fields=[\"damage\",\"displacement\",\"velocity\"]'";
  for (const json& s : expect_same_bits(scene_file("fig4c"), sets, {2, 3}, "-x BRITTLE_TEST_SHUFFLE_RANK_ROWS=1")) {
    // Of the run's steps (1840: 46 us / 25 ns), the shuffle leaves the edges in place at few.
    EXPECT_GT(s["rank_rows"]["moves"].get<int>(), 1000) << s["rank_rows"].dump();
  }
}

// The wide scalars travel as their bytes (MPI_BYTE): long double (x87: 10 of 16 bytes carry the
// value; the files hold zeros in the other 6), float128 and double-double (its hi and lo; on the
// fast kernel like the others) give the serial run's bits and datasets too; 4 us (160 steps) on
// 60x24 keeps float128's software arithmetic short.
TEST(MpiRun, WideScalarsSameBits) {
  for (const char* scalar : {"'long double'", "float128", "double-double"})
    expect_same_bits(scene_file("fig4a"),
                     kSmall + " --set numerics.scalar=" + scalar +
                         " --set time.end=4e-6 --set outputs.snapshots=[4e-6] --set numerics.accumulator=kahan",
                     {3});
}

// Stochastic rounding (core/stochastic_rounding.hpp) draws from the seed, the step and the nodes'
// global numbers, never from a rank's: float and double, damage-dependent s_crit, both sums; 4 us
// (160 steps) keeps the one-lane arithmetic short. Another seed is another state.
TEST(MpiRun, StochasticRoundingSameBits) {
  const std::string sets = kSmall + " --set numerics.rounding=stochastic --set numerics.rounding_seed=17 "
                                    "--set fracture.model=damage_dependent --set time.end=4e-6 --set outputs.snapshots=[4e-6]";
  const std::vector<json> split = expect_same_bits(scene_file("fig4a"), sets + " --set numerics.scalar=float", {3});
  const std::vector<json> kahan = expect_same_bits(scene_file("fig4a"), sets + " --set numerics.accumulator=kahan", {3});
  ASSERT_EQ(kahan.size(), 1u);
  test::TempDir dir;
  const Outputs other = run(BRITTLE_BIN, scene_file("fig4a"),
                            sets + " --set numerics.accumulator=kahan --set numerics.rounding_seed=18", dir.file("other"));
  EXPECT_NE(other.summary["state_sha256"], kahan[0]["state_sha256"]) << "another seed";
}

// Convention 7 (the pre-cut bonds count as damage, in eq. 11 and in the damage field): the crack
// tracker and the snapshots read the damage without the pre-cut bonds, which rank 0 computes
// from the gathered bond bits (damage_excluding_precrack).
TEST(MpiRun, PrecutBondsCountingAsDamageSameBits) {
  expect_same_bits(scene_file("fig4c"),
                   kSmall + " --set fracture.model=damage_dependent --set precrack.counts_as_damage=true", {3});
}

// The damage-dependent law reads the partners' s_crit(D), which the halo carries.
TEST(MpiRun, DamageDependentKahanFloatMirroredBiasedSameBits) {
  expect_same_bits(scene_file("fig4a"),
                   kSmall + " --set fracture.model=damage_dependent --set numerics.accumulator=kahan "
                            "--set numerics.scalar=float --set numerics.order=mirrored --set grid.frame=biased",
                   {3, 5});
}

// Every snapshot field, the energy density among them (each rank computes its rows', rank 0
// gathers them).
TEST(MpiRun, Fig4cDamageDependentDoubleSameBits) {
  expect_same_bits(scene_file("fig4c"),
                   kSmall + " --set fracture.model=damage_dependent "
                            "--set 'outputs.fields=[\"damage\",\"displacement\",\"velocity\",\"energy_density\"]'",
                   {4});
}

// A preloaded run whose pulse rises over 1 us (40 steps): the energy series (in the summary)
// carries the complementary work, which each rank adds for its own rows.
TEST(MpiRun, PreloadedRisingPulseSameBitsAndEnergies) {
  expect_same_bits(scene_file("fig9a"),
                   kSmall + " --set loading.mode=preloaded --set loading.preload_fraction=0.8 --set loading.rise_time=1e-6 "
                            "--set time.end=4e-6 --set outputs.snapshots=[4e-6] --set outputs.energies.every=2.5e-7",
                   {3});
}

// The reference kernel split into rows (kernel/reference_kernel.hpp, set_rows): each rank
// evaluates its own nodes' entries; the halo carries u and the damage-dependent s_crit, the
// gathers its per-node bond state (a byte per stencil slot), intact counts, broken energies and
// s_crit. The damage-dependent law, with rows moving between ranks at every step (every per-node
// array of the reference kernel travels with its row), then on 2, 3 and 5 ranks.
TEST(MpiRun, ReferenceKernelSameBitsForAnyRanks) {
  const std::string sets = kSmall + " --set numerics.kernel=reference --set fracture.model=damage_dependent "
                                    "--set 'outputs.fields=[\"damage\",\"displacement\",\"energy_density\"]'";
  for (const json& s : expect_same_bits(scene_file("fig4c"), sets, {3}, "-x BRITTLE_TEST_SHUFFLE_RANK_ROWS=1"))
    EXPECT_GT(s["rank_rows"]["moves"].get<int>(), 1000) << s["rank_rows"].dump();
  expect_same_bits(scene_file("fig4a"), sets + " --set numerics.accumulator=kahan --set numerics.scalar=float", {2, 5});
}

// What only the reference kernel runs, now on ranks too: the authors' code's conventions (with
// the lagged damage update: the in-loop one cannot be split, below) and perturbed coordinates.
// 4 us (160 steps) on 60x24.
TEST(MpiRun, AuthorsConventionsAndPerturbedCoordinatesSameBits) {
  const std::string short_run = kSmall + " --set time.end=4e-6 --set outputs.snapshots=[4e-6]";
  expect_same_bits(scene_file("fig4c"),
                   short_run + " --set conventions.preset=authors_code --set conventions.damage_update=lagged "
                               "--set fracture.model=damage_dependent",
                   {3});
  expect_same_bits(scene_file("fig4a"),
                   short_run + " --set numerics.kernel=reference --set perturbation.kind=coordinates "
                               "--set perturbation.epsilon=1e-6",
                   {3});
}

// The in-loop damage update reads, at node n, the s_crit that the nodes before n refreshed in the
// same evaluation: a chain through every node, which ranks would break. Bad input, one message
// naming the key, status 2, no file.
TEST(MpiRun, InLoopDamageUpdateOnRanksIsBadInput) {
  test::TempDir dir;
  const auto r = shell(mpirun(2) + " run " + scene_file("fig4c") + " " + kSmall +
                       " --set conventions.preset=authors_code --set conventions.damage_update=in_loop "
                       "--set fracture.model=damage_dependent --out " + dir.file("o"));
  EXPECT_EQ(r.status, 2) << r.output;
  ASSERT_EQ(brittle_lines(r.output).size(), 1u) << r.output;
  EXPECT_NE(r.output.find("conventions.damage_update"), std::string::npos) << r.output;
  EXPECT_TRUE(!fs::exists(dir.file("o")) || test::list_files(dir.file("o")).empty());
}

TEST(MpiRun, BadInputOneMessageStatus2NoFile) {
  test::TempDir dir;
  const auto serial = shell(std::string(BRITTLE_BIN) + " run " + scene_file("fig4a") + " --set grid.nx=-3 --out " + dir.file("a"));
  EXPECT_EQ(serial.status, 2) << serial.output;
  for (int n : {2, 5}) {
    const auto r = shell(mpirun(n) + " run " + scene_file("fig4a") + " --set grid.nx=-3 --out " + dir.file("b"));
    EXPECT_EQ(r.status, 2) << r.output;
    EXPECT_EQ(brittle_lines(r.output), brittle_lines(serial.output)) << r.output;
    EXPECT_EQ(brittle_lines(r.output).size(), 1u) << r.output;
  }
  EXPECT_FALSE(fs::exists(dir.file("b")) && !test::list_files(dir.file("b")).empty());
}

// The memory limit (run/memory_limit.hpp) per rank: the machine's memory shared by the ranks
// mpirun started on it. BRITTLE_TEST_MACHINE_MEMORY stands in for the machine's memory: 70 MiB
// over 2 ranks gives each 35 MiB, more than rank 1 needs and less than rank 0 (their fixed parts
// alone are 25 and 43 MiB, scene/rank_memory.cpp), so rank 0 is refused, once, on every rank.
TEST(MpiRun, ARankNeedingMoreThanItsShareOfTheMachineIsBadInput) {
  test::TempDir dir;
  const auto r = shell(mpirun(2, "-x BRITTLE_TEST_MACHINE_MEMORY=73400320") + " run " + scene_file("fig4a") + " " + kSmall +
                       " --out " + dir.file("out"));
  EXPECT_EQ(r.status, 2) << r.output;
  ASSERT_EQ(brittle_lines(r.output).size(), 1u) << r.output;
  EXPECT_NE(brittle_lines(r.output)[0].find("on rank 0 of 2 (brittle check --ranks 2), and this machine has 35.0 MiB for each of its ranks"),
            std::string::npos)
      << r.output;
  EXPECT_FALSE(fs::exists(dir.file("out")) && !test::list_files(dir.file("out")).empty());
}

TEST(MpiRun, CheckPrintsOnce) {
  const auto r = shell(mpirun(3) + " check " + scene_file("fig4a"));
  EXPECT_EQ(r.status, 0) << r.output;
  const auto first = r.output.find("scene fig4a: valid");
  EXPECT_NE(first, std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("scene fig4a: valid", first + 1), std::string::npos) << r.output;
}

TEST(MpiRun, MoreRanksThanRowsIsBadInput) {
  test::TempDir dir;
  // 10 rows: the smallest grid.ny the schema allows at m = 4.01.
  const auto r = shell(mpirun(11) + " run " + scene_file("fig4a") + " --set grid.nx=30 --set grid.ny=10 --out " + dir.file("o"));
  EXPECT_EQ(r.status, 2) << r.output;
  ASSERT_EQ(brittle_lines(r.output).size(), 1u) << r.output;
  EXPECT_NE(r.output.find("at most one rank per row: 10 for this grid; got 11"), std::string::npos) << r.output;
  EXPECT_TRUE(test::list_files(dir.file("o")).empty());
}

// An unstable run (2 us, 4.4 times the stability bound of 60x24, 0.45 us from `brittle check`)
// is found at the same step on every rank.
TEST(MpiRun, UnstableRunStopsEveryRankWithOneMessage) {
  test::TempDir dir;
  const std::string sets = kSmall + " --set numerics.time_step=2e-6 --set numerics.allow_unstable_time_step=true "
                                    "--set outputs.snapshots=[] --set time.end=2e-4";
  const auto serial = shell(std::string(BRITTLE_BIN) + " run " + scene_file("fig4a") + " " + sets + " --quiet --out " + dir.file("a"));
  EXPECT_EQ(serial.status, 3) << serial.output;
  const auto r = shell(mpirun(3) + " run " + scene_file("fig4a") + " " + sets + " --quiet --out " + dir.file("b"));
  EXPECT_EQ(r.status, 3) << r.output;
  EXPECT_EQ(brittle_lines(r.output), brittle_lines(serial.output)) << r.output;
  EXPECT_TRUE(test::list_files(dir.file("b")).empty());
}

// A write that fails on rank 0 mid-run (the checkpoint hits a file-size limit of 32 KiB, as a
// full disk would) stops the ranks waiting for it: one message, status 2, within seconds, no
// output. The limit is the ranks' (mpirun's own files need more), and the ranks talk over TCP,
// whose set-up writes no shared-memory file.
TEST(MpiRun, FailedCheckpointWriteStopsEveryRank) {
  test::TempDir dir;
  const auto start = std::chrono::steady_clock::now();
  std::string launcher = mpirun(3);
  launcher.replace(launcher.find(" -np"), 0, " --mca btl self,tcp");
  launcher.replace(launcher.rfind(' ') + 1, 0, "sh -c \"ulimit -f 64; exec ");
  const auto r = shell(launcher + " run " + scene_file("fig4a") + " " + kSmall + " --checkpoint-every 200 --quiet --out " +
                       dir.file("o") + "\"");
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_EQ(r.status, 2) << r.output;
  ASSERT_EQ(brittle_lines(r.output).size(), 1u) << r.output;
  EXPECT_NE(r.output.find("cannot write the outputs"), std::string::npos) << r.output;
  EXPECT_LT(seconds, 30) << r.output;
  for (const auto& f : test::list_files(dir.file("o"))) ADD_FAILURE() << "left behind: " << f;
}

// mpirun in its own process group, so that the whole job can be killed at once.
int spawn_group(const std::string& command, const std::string& log = "/dev/null") {
  const int pid = fork();
  if (pid == 0) {
    setpgid(0, 0);
    execl("/bin/sh", "sh", "-c", ("exec " + command + " >" + log + " 2>&1").c_str(), (char*)nullptr);
    _exit(127);
  }
  return pid;
}

// mpirun's children: the ranks (/proc lists them once they are started).
std::vector<int> job_ranks(int mpirun_pid) {
  std::ifstream children("/proc/" + std::to_string(mpirun_pid) + "/task/" + std::to_string(mpirun_pid) + "/children");
  std::vector<int> ranks;
  for (int child; children >> child;) ranks.push_back(child);
  return ranks;
}

// Whether a process has ended (no /proc entry, or a zombie left to its reaper).
bool ended(int pid) {
  std::ifstream stat("/proc/" + std::to_string(pid) + "/stat");
  std::string id, name, state;
  return !(stat >> id >> name >> state) || state == "Z";
}

// SIGKILL to a job spawned by spawn_group, its ranks included (they may have process groups of
// their own), and wait until every rank has ended: a rank that outlived mpirun for a moment on a
// loaded machine could write a checkpoint after a resumed run has removed its own.
void kill_job(int pid) {
  const std::vector<int> ranks = job_ranks(pid);
  kill(-pid, SIGKILL);
  for (int rank : ranks) kill(rank, SIGKILL);
  waitpid(pid, nullptr, 0);
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(30);
  for (int rank : ranks)
    while (!ended(rank) && std::chrono::steady_clock::now() < deadline) std::this_thread::sleep_for(std::chrono::milliseconds(5));
}

// A rank killed mid-run: mpirun ends the others within seconds, with a non-zero status and no
// output.
TEST(MpiRun, KilledRankEndsTheJob) {
  test::TempDir dir;
  const int pid = spawn_group(mpirun(3) + " run " + scene_file("fig4a") + " --quiet --threads 1 --out " + dir.file("o"));
  std::vector<int> ranks;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(30);
  while (ranks.size() < 3 && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
    ranks = job_ranks(pid);
  }
  ASSERT_EQ(ranks.size(), 3u);
  std::this_thread::sleep_for(std::chrono::milliseconds(1500));  // past MPI_Init, into the steps (404x162 runs for minutes)
  const auto start = std::chrono::steady_clock::now();
  kill(ranks.back(), SIGKILL);
  int status = 0;
  waitpid(pid, &status, 0);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_TRUE(!WIFEXITED(status) || WEXITSTATUS(status) != 0);
  EXPECT_LT(seconds, 20);
  kill(-pid, SIGKILL);  // anything left of the group
  for (const auto& f : test::list_files(dir.file("o"))) ADD_FAILURE() << "left behind: " << f;
}

// Checkpointed on N ranks, killed, resumed on M: the bits of the run never stopped.
TEST(MpiRun, CheckpointOnNRanksResumeOnM) {
  const std::string sets = kSmall + " --set time.end=1.5e-4 --set outputs.snapshots=[5e-5,1.5e-4]";
  test::TempDir dir;
  const Outputs expected = run(BRITTLE_BIN, scene_file("fig4a"), sets, dir.file("whole"));
  ASSERT_FALSE(expected.h5.empty());
  int resumed = 0;
  for (auto [n, m] : {std::pair{3, 2}, std::pair{2, 1}, std::pair{1, 4}}) {
    const std::string out = dir.file("cp" + std::to_string(n) + std::to_string(m));
    const std::string launch = n == 1 ? std::string(BRITTLE_BIN) : mpirun(n);
    const int pid = spawn_group(launch + " run " + scene_file("fig4a") + " " + sets + " --quiet --threads 1 --checkpoint-every 500 --out " + out);
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
    while (!fs::exists(out + "/fig4a.checkpoint.h5") && std::chrono::steady_clock::now() < deadline)
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    kill_job(pid);
    ASSERT_TRUE(fs::exists(out + "/fig4a.checkpoint.h5")) << n << " ranks wrote no checkpoint";
    if (fs::exists(out + "/fig4a.summary.json")) continue;  // it finished first
    EXPECT_FALSE(fs::exists(out + "/fig4a.h5"));
    const std::string resume = m == 1 ? std::string(BRITTLE_BIN) : mpirun(m);
    const auto r = shell(resume + " run --resume " + out + "/fig4a --quiet --threads 1");
    ASSERT_EQ(r.status, 0) << r.output;
    const json summary = test::read_json(out + "/fig4a.summary.json");
    EXPECT_EQ(summary["state_sha256"], expected.summary["state_sha256"]) << n << " -> " << m << " ranks";
    EXPECT_EQ(datasets(out + "/fig4a.h5"), expected.h5) << n << " -> " << m << " ranks";
    EXPECT_FALSE(fs::exists(out + "/fig4a.checkpoint.h5")) << n << " -> " << m << " ranks";
    ++resumed;
  }
  EXPECT_GE(resumed, 2) << "the runs finished before they could be killed";
}

// Ctrl-C on mpirun: mpirun sends every rank SIGTERM (and SIGKILL a second later,
// odls_base_sigkill_timeout), the ranks agree at the next check step, rank 0 writes the
// checkpoint and says so once; resumed on another number of ranks, the bits of the run never stopped.
TEST(MpiRun, InterruptedMpirunCheckpointsAndResumesOnOtherRanks) {
  // 60,000 steps, so that the signal comes mid-run even on a quiet machine (several seconds),
  // sampled every 0.1 ms (a checkpoint keeps the series in one HDF5 attribute, at most 64 KiB).
  const std::string sets = kSmall + " --set time.end=1.5e-3 --set outputs.snapshots=[5e-5,1.5e-3] "
                                    "--set outputs.mirror_pair.every=1e-4 --set outputs.crack.every=1e-4 "
                                    "--set outputs.energies.every=1e-4";
  test::TempDir dir;
  const Outputs expected = run(BRITTLE_BIN, scene_file("fig4a"), sets, dir.file("whole"));
  const std::string out = dir.file("int");
  const std::string log = dir.file("log.txt");
  const int pid = spawn_group(mpirun(2) + " run " + scene_file("fig4a") + " " + sets + " --quiet --threads 1 --out " + out, log);
  std::this_thread::sleep_for(std::chrono::milliseconds(2000));  // past MPI_Init, into the steps
  kill(pid, SIGINT);
  waitpid(pid, nullptr, 0);
  kill(-pid, SIGKILL);
  if (fs::exists(out + "/fig4a.summary.json")) GTEST_SKIP() << "the run finished before the signal";
  ASSERT_TRUE(fs::exists(out + "/fig4a.checkpoint.h5")) << test::read_file(log);
  EXPECT_FALSE(fs::exists(out + "/fig4a.h5"));
  const std::vector<std::string> lines = brittle_lines(test::read_file(log));
  ASSERT_EQ(lines.size(), 1u) << test::read_file(log);
  EXPECT_NE(lines[0].find("checkpoint written"), std::string::npos) << lines[0];
  const auto r = shell(mpirun(3) + " run --resume " + out + "/fig4a --quiet --threads 1");
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_EQ(test::read_json(out + "/fig4a.summary.json")["state_sha256"], expected.summary["state_sha256"]);
  EXPECT_EQ(datasets(out + "/fig4a.h5"), expected.h5);
}

// A study of tiny runs (test::small_scene, 41 x 16, 10 steps, one snapshot) in its own
// directory; `run` makes it with a launcher (the binary, or mpirun) into WHERE/runs and
// WHERE/reports, and `page` is WHERE's page up to its provenance (times, dates).
struct TinyStudy {
  test::TempDir dir;
  std::string name, file;
  TinyStudy(const std::string& study_name, const std::string& title, const json& runs) : name(study_name) {
    json scene = test::small_scene();
    scene["outputs"]["snapshots"] = {2.5e-7};
    test::write_json(dir, "scene.json", scene);
    const json study = {{"name", name},
                        {"title", title},
                        {"runs", runs},
                        {"tables", {{{"kind", "runs"}, {"quantities", {{{"quantity", "damaged_nodes"}, {"time", 2.5e-7}}}}}}}};
    file = test::write_json(dir, "study.json", study);
  }
  test::CommandResult run(const std::string& launcher, const std::string& where, const std::string& options) const {
    return shell(launcher + " study " + file + options + " --threads 1 --out " + dir.file(where + "/runs") + " --reports " +
                 dir.file(where + "/reports"));
  }
  std::string summary_file(const std::string& where, const std::string& run) const {
    return dir.file(where + "/runs/" + name + "/" + run + ".summary.json");
  }
  std::string page(const std::string& where) const {
    const std::string text = test::read_file(dir.file(where + "/reports/" + name + ".md"));
    return text.substr(0, text.find("## Provenance"));
  }
};

// A study spread over ranks (a run per rank) writes the serial command's page and results,
// and a second invocation skips every run.
TEST(MpiStudy, SameReportAndSkipsUpToDateRuns) {
  const TinyStudy study("tiny", "runs over ranks",
                        {{{"name", "d"}, {"scene", "scene.json"}},
                         {{"name", "f"}, {"scene", "scene.json"}, {"set", {"numerics.scalar=float"}}},
                         {{"name", "k"}, {"scene", "scene.json"}, {"set", {"numerics.accumulator=kahan"}}}});
  const auto serial = study.run(BRITTLE_BIN, "serial", " --quiet");
  ASSERT_EQ(serial.status, 0) << serial.output;
  const auto split = study.run(mpirun(2), "mpi", " --quiet");
  ASSERT_EQ(split.status, 0) << split.output;
  EXPECT_NE(split.output.find("3 ran, 0 skipped"), std::string::npos) << split.output;
  for (const char* run : {"d", "f", "k"})
    EXPECT_EQ(test::read_json(study.summary_file("mpi", run))["state_sha256"],
              test::read_json(study.summary_file("serial", run))["state_sha256"]);
  // The page up to its provenance (times, dates), and the results.
  EXPECT_EQ(study.page("mpi"), study.page("serial"));
  EXPECT_NE(study.page("mpi").find("| `k` | 0 |"), std::string::npos) << study.page("mpi");
  const auto again = study.run(mpirun(2), "mpi", " --quiet");
  ASSERT_EQ(again.status, 0) << again.output;
  EXPECT_NE(again.output.find("0 ran, 3 skipped"), std::string::npos) << again.output;
}

// A run given several ranks ("ranks" in the study file) runs on a group of them while the
// others make the small runs; the bits are the serial study's, the run's summary names its ranks,
// and a run asking for more ranks than there are takes them all.
TEST(MpiStudy, ARunOnAGroupOfRanksBesideRunsOnOneEach) {
  const TinyStudy study(
      "groups", "runs on groups of ranks",
      {{{"name", "big"}, {"scene", "scene.json"}, {"ranks", 2}, {"set", {"grid.nx=81", "grid.ny=32"}}},
       {{"name", "f"}, {"scene", "scene.json"}, {"set", {"numerics.scalar=float"}}},
       {{"name", "all"}, {"scene", "scene.json"}, {"ranks", 8}, {"set", {"numerics.accumulator=kahan"}}},
       {{"name", "d"}, {"scene", "scene.json"}}});
  const auto serial = study.run(BRITTLE_BIN, "serial", "");
  ASSERT_EQ(serial.status, 0) << serial.output;
  const auto split = study.run(mpirun(3), "mpi", "");
  ASSERT_EQ(split.status, 0) << split.output;
  EXPECT_NE(split.output.find("4 ran, 0 skipped"), std::string::npos) << split.output;
  // The plan (study/run_plan.hpp): "big" (the most work) on ranks 0 and 1, "f" on rank 2, "all"
  // on every rank once they are free, "d" then on rank 0.
  EXPECT_NE(split.output.find("(ranks 0, 1)"), std::string::npos) << split.output;
  EXPECT_NE(split.output.find("(ranks 0, 1, 2)"), std::string::npos) << split.output;
  const std::map<std::string, int> expected_ranks = {{"big", 2}, {"f", 1}, {"all", 3}, {"d", 1}};
  for (const auto& [run, ranks] : expected_ranks) {
    const json mpi = test::read_json(study.summary_file("mpi", run));
    const json one = test::read_json(study.summary_file("serial", run));
    EXPECT_EQ(mpi["ranks"], ranks) << run;
    EXPECT_EQ(mpi["state_sha256"], one["state_sha256"]) << run;
    EXPECT_EQ(comparable(mpi), comparable(one)) << run;
    EXPECT_EQ(datasets(study.dir.file("mpi/runs/groups/" + run + ".h5")), datasets(study.dir.file("serial/runs/groups/" + run + ".h5")))
        << run;
  }
  EXPECT_EQ(study.page("mpi"), study.page("serial"));
}

}  // namespace
