#pragma once
// The numbers a study can measure on a finished run, by name: what tables show and what the
// paper's claims are checked against. Values are SI (m, s, m/s); `display` converts for pages.
#include "study/run_outputs.hpp"

#include <optional>
#include <string>
#include <vector>

namespace brittle {

enum class TimeUse {
  None,      // a property of the whole run
  Optional,  // at the end of the run, or at a given time
  Required,  // only at a given time
};

// What a quantity asks of the run besides its summary, checked when the study file is read.
enum class RunNeeds {
  Nothing,
  DamageSnapshots,          // every damage snapshot of the run
  ElasticTwinDisplacement,  // an elastic twin, both writing displacement snapshots
  ReferenceDisplacement,    // a reference run, both with a displacement snapshot at the time
  ReferenceDamage,          // a reference run, both with a damage snapshot at the time
};

// One row of the table quantities(): what a study can measure, with its measuring functions.
struct QuantityInfo {
  // On the whole run, or (with a time) from the run's series at that time; nullptr: only at a
  // snapshot. The time is given whenever `time` is Required.
  using Measure = std::optional<double> (*)(const RunOutputs& run, std::optional<double> time);
  // At a snapshot the run has (with a time: needs a damage snapshot at that time); nullptr: never.
  using AtSnapshot = std::optional<double> (*)(const RunOutputs& run, double time);

  std::string name;
  std::string label;         // table heading
  std::string unit;          // display unit ("" for counts and ratios)
  double display_scale = 1;  // SI value * scale = displayed value
  TimeUse time = TimeUse::None;
  Measure measure = nullptr;
  AtSnapshot at_snapshot = nullptr;
  std::string doc;
  std::string missing = "n/a";  // how a value the run does not have is shown
  RunNeeds needs = RunNeeds::Nothing;
};

const std::vector<QuantityInfo>& quantities();
const QuantityInfo* find_quantity(const std::string& name);
std::vector<std::string> quantity_names();

// Side branches leaving their parent at this angle or more count as secondary cracks: forks at a
// running tip leave at a few tens of degrees, the paper's secondary cracks at nearly 90.
constexpr double kSecondaryCrackAngle = 60.0;

// The crack paths count as asymmetric once the damaged set and its mirror image are this many
// horizons apart (mirror_distance): two horizons is a crack that has left its mirror image's
// neighbourhood, where one node of tracker noise is a quarter of a horizon (m = 4).
constexpr double kAsymmetricPathHorizons = 2.0;

// The crack's waves count as arrived at the right edge once they change its displacement by
// this fraction of the displacement there (crack_wave_change); the field of the elastic twin
// differs from the run's ahead of the physical wave front only by the exponentially small
// precursor a finite horizon lets through.
constexpr double kCrackWaveLevel = 0.01;

// The value on `run` (at `time` if given); nullopt if the run does not have it (no branch
// point, no sample at that time, ...).
std::optional<double> measure(const RunOutputs& run, const std::string& quantity, std::optional<double> time);

// Least-squares fit of ln w = a + rate t over the samples with w > 0 (fewer than 3: nullopt):
// the growth quantities' exponent and its coefficient of determination R^2.
struct GrowthFit {
  double rate = 0, r2 = 0;
  int samples = 0;
};
std::optional<GrowthFit> fit_growth(const std::vector<double>& times, const std::vector<double>& values);

// "18.2 mm", "2", "3.1e-15", or "n/a" (without the unit for table cells under a heading that has it).
std::string display(const QuantityInfo& q, std::optional<double> value, bool with_unit = true);
std::string display_number(double value);
// A time in microseconds, rounded to the picosecond: "12.5 µs".
std::string display_microseconds(double seconds);

}  // namespace brittle
