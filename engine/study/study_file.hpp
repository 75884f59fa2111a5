#pragma once
// A study: the runs behind one table or figure of the paper, what to measure on them and what
// to draw (studies/*.json). Loading expands the sweeps (study/sweep.hpp) and then validates
// everything before anything runs: unknown keys (with the nearest key suggested), duplicate run
// names, missing scenes, bad overrides, figures or claims naming runs, snapshots or quantities
// that do not exist. All are InputErrors.
//
//   {"name": "fig4", "title": "...", "description": "...", "order": 2, "discussion": ["...", "..."],
//    "paper": {"file": "../reference/paper.json", "section": "fig4"},
//    "claims_from": [{"section": "fig4", "configuration": "authors_code",
//                     "runs": {"fig4a": "fig4a-authors", "fig4b": "fig4b-authors"}}],
//    "set": ["grid.nx=203"], "names": {...},
//    "runs": [{"name": "fig4a", "scene": "scenes/fig4a.json", "set": ["grid.frame=biased"],
//              "label": "symmetric frame, 12 MPa"}, {"name": "...", "matrix": {...}, ...}],
//    "groups": {"biased": [{"grid.frame": "biased"}, "fig4a"]},
//    "tables": [{"kind": "runs", "quantities": ["lasting_branches", {"quantity": "divergence", "time": 5e-6}]},
//               {"kind": "at_times", "times": [...], "columns": [{"label": "...", "run": "...",
//                "quantity": "divergence"} | {"label": "...", "paper": "data.divergence.symmetric"}]},
//               {"kind": "pivot", "columns": ["Fig. 4a", "Fig. 9c"], "quantities": ["mirror_symmetry"],
//                "rows": [{"label": "paper", "runs": ["c4a-paper", "c9c-paper"]}, {"label": "...", "runs": ["", "c9c-x"]}]}],
//    "figures": [{"name": "damage", "kind": "maps", "columns": 3,
//                 "panels": [{"run": "fig4a", "time": 4.6e-5, "field": "damage", "label": "(a)"}]},
//                {"name": "speed", "kind": "curves", "series": "tip_speed", "runs": [...]},
//                {"name": "energies", "kind": "energies", "runs": [...]},
//                {"name": "s-crit", "kind": "function", "function": "critical_stretch_ratio",
//                 "parameters": {"alpha": 0.2, "beta": 0.2, "gamma": 1.4}}]}
//
// Paths (scenes, the paper file) are relative to the study file's directory. "claims_from"
// evaluates another section's claims on this study's runs: every claim of that section whose
// runs are all mapped, with the runs replaced, as that configuration of the same statement.
#include "scene/scene.hpp"
#include "study/claims.hpp"
#include "core/name_table.hpp"

#include <nlohmann/json.hpp>

#include <optional>
#include <string>
#include <vector>

namespace brittle {

struct StudyRun {
  std::string name, label;
  std::string scene_file;         // path as opened (study directory / scene)
  std::vector<std::string> sets;  // its KEY=VALUE overrides from the study file, one per key, in the order they apply
  LoadedScene scene;              // with name = run name, the run's sets, then the study-level sets
  std::string scene_sha256;       // of the resolved scene, as `brittle run` records it
  std::string reference;          // a float128 run of this study on the same grid, order and frame (or "")
  std::string elastic_twin;       // a run of this study with the same scene but fracture.model = none (or "")
  int ranks = 1;                  // up to this many ranks under mpirun (study/run_plan.hpp)
};

struct QuantityColumn {
  std::string quantity;
  std::optional<double> time;
  std::string label;  // heading; default: the quantity's label (and the time)
};

enum class TableKind { Runs, AtTimes, VersusPaper, Pivot, Spread, Digits };
// "runs", "at_times", "versus_paper", "pivot", "spread", "digits": the names a study file uses.
const NameTable<TableKind>& table_kinds();

struct StudyTable {
  TableKind kind = TableKind::Runs;
  std::string title;
  std::vector<std::string> runs;         // runs, versus_paper: rows (default every run)
  std::vector<QuantityColumn> quantities;  // runs: columns
  std::string baseline;                  // runs: optional run; each column gets a "/ baseline" ratio beside it
  // versus_paper: one quantity at `times` on every run beside the paper's numbers for the run's
  // frame (paths into the paper section by frame name), with ours / paper at each time, and the
  // runs within `factor` of the paper at every time named from the data.
  std::string quantity;
  std::vector<std::pair<std::string, std::string>> paper_by_frame;
  double factor = 10;
  std::vector<double> times;             // at_times: rows
  struct Column {
    std::string label, run, quantity, paper;  // a quantity on a run, or paper numbers (a path in the section)
  };
  std::vector<Column> columns;           // at_times: columns
  // pivot: one row per label, one column per heading, each cell the `quantities` of one run
  // ("" in `runs`: no run for that cell).
  std::vector<std::string> headings;
  struct PivotRow {
    std::string label;
    std::vector<std::string> runs;
  };
  std::vector<PivotRow> pivot_rows;  // spread too: one row per label, its runs (groups expanded)
  // spread: per row, the smallest and largest of each of `quantities` over the row's runs (the
  // draws of one configuration, say), and how many runs measured it. digits: per row and
  // quantity, the significant digits of the row's runs as draws (study/draw_statistics.hpp).
};

struct MapPanelSpec {
  std::string run, field, label;
  double time = 0;
  // Instead of a fixed run: the run among `among` with the smallest ("min") or largest ("max")
  // value of `by` (at `by_time`), chosen from the data when the figure is drawn; ties: the first listed.
  std::string pick;
  std::vector<std::string> among;
  std::string by;
  std::optional<double> by_time;
};

enum class FigureKind { Maps, Curves, Energies, Function, Scatter };
// "maps", "curves", "energies", "function", "scatter": the names a study file uses.
const NameTable<FigureKind>& figure_kinds();

// What a curves figure draws against time.
enum class SeriesKind { TipSpeed, Divergence, WholeField, CrackLength };
// "tip_speed", "divergence", "whole_field", "crack_length".
const NameTable<SeriesKind>& series_kinds();

struct StudyFigure {
  std::string name, title, caption;
  FigureKind kind = FigureKind::Maps;
  int columns = 0;                       // maps, energies: panels per row (0: all in one row)
  std::vector<MapPanelSpec> panels;      // maps
  SeriesKind series = SeriesKind::TipSpeed;  // curves
  std::vector<std::string> runs;         // curves, energies
  bool log_y = false;                    // curves
  struct PaperSeries {
    std::string label, times, values;    // paths into the paper section
  };
  std::vector<PaperSeries> paper;        // curves: the paper's numbers as points
  QuantityColumn x, y;                   // scatter: one point per run at (x, y)
  bool log_x = false;                    // scatter
  std::string function;                  // function: critical_stretch_ratio
  double alpha = 0, beta = 0, gamma = 1; // its parameters (eq. 11)
};

struct Study {
  std::string file, directory;
  std::string name, title, description;
  std::vector<std::string> discussion;    // paragraphs: what the verdicts mean (mechanisms, not numbers)
  int order = 0;                          // position in reports/README.md
  std::string paper_file, paper_section;  // empty: no claims (a section may be empty with claims_from)
  nlohmann::json paper;                   // that section of the paper file
  std::vector<Claim> claims;              // the section's, then those of claims_from
  std::vector<StudyRun> runs;
  RunGroups groups;                       // name -> runs, in the order of the runs or as listed
  std::vector<StudyTable> tables;
  std::vector<StudyFigure> figures;
  Overrides overrides;                    // study-level --set, applied to every run

  const StudyRun* run(const std::string& name) const;
  const StudyFigure* figure(const std::string& name) const;
  // The runs that names of runs or groups stand for, each once, in the study's order; an
  // InputError under `key` for a name that is neither.
  std::vector<std::string> runs_named(const std::vector<std::string>& names, const std::string& key) const;
};

Study load_study(const std::string& path, const Overrides& overrides);

// Eq. 11 divided by s0: the function the `critical_stretch_ratio` figure draws.
double critical_stretch_ratio(double damage, double alpha, double beta, double gamma);

}  // namespace brittle
