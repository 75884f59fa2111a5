#include "study/report_page.hpp"

#include "core/build_info.hpp"
#include "io/provenance.hpp"
#include "study/draw_statistics.hpp"
#include "study/quantities.hpp"

#include <sys/stat.h>

#include <algorithm>
#include <cmath>
#include <ctime>
#include <filesystem>
#include <map>
#include <set>
#include <sstream>

namespace brittle {
namespace {

using json = nlohmann::json;
namespace fs = std::filesystem;

// Markdown table cell: pipes escaped, newlines flattened.
std::string cell(std::string text) {
  std::string out;
  for (char c : text) {
    if (c == '|') out += "\\|";
    else if (c == '\n') out += ' ';
    else out += c;
  }
  return out;
}

std::string heading(const QuantityInfo& q, std::optional<double> time, const std::string& label) {
  std::string h = label.empty() ? q.label : label;
  if (!q.unit.empty()) h += " (" + q.unit + ")";
  if (time && label.empty()) h += " at " + display_microseconds(*time);
  return h;
}

const RunOutputs* find_run(const RunSet& runs, const std::string& name) {
  const auto it = runs.find(name);
  return it == runs.end() ? nullptr : &it->second;
}

std::optional<double> operand_value(const Study& study, const RunSet& runs, const Operand& op) {
  if (!op.figure.empty()) return function_value(*study.figure(op.figure), op.at);
  const RunOutputs* run = find_run(runs, op.run);
  if (!run) return std::nullopt;
  return measure(*run, op.quantity, op.time);
}

OperandText operand_text(const Operand& op, std::optional<double> v) {
  if (!op.figure.empty()) return {op.figure + "(D)", display_number(op.at), v ? display_number(*v) : "n/a"};
  const QuantityInfo& q = *find_quantity(op.quantity);
  return {"`" + op.run + "` " + q.label, op.time ? display_microseconds(*op.time) : "", display(q, v)};
}

// UTC date and time a run finished: when its summary (written last) was written.
std::string finished_at(const RunOutputs& run) {
  struct stat st {};
  if (::stat(run.summary_path().c_str(), &st) != 0) return "unknown";
  const std::time_t t = st.st_mtime;
  std::tm tm{};
  gmtime_r(&t, &tm);
  char text[32];
  std::strftime(text, sizeof text, "%Y-%m-%d %H:%M UTC", &tm);
  return text;
}

void runs_section(std::ostringstream& md, const Study& s) {
  if (s.runs.empty()) {
    md << "No simulation: this figure is drawn from the engine's own formula.";
    if (!s.overrides.empty()) {
      md << " Study-level overrides";
      for (const auto& [k, v] : s.overrides) md << " `" << k << "=" << v << "`";
      md << " were given; with no runs they change nothing.";
    }
    md << "\n\n";
    return;
  }
  md << "| run | case | scene | overrides | grid | fracture | sigma | end |\n|---|---|---|---|---|---|---|---|\n";
  for (const auto& r : s.runs) {
    const Scene& sc = r.scene.scene;
    std::string sets;
    for (const auto& k : r.sets) sets += (sets.empty() ? "" : " ") + ("`" + k + "`");
    md << "| `" << r.name << "` | " << cell(r.label) << " | `" << fs::path(r.scene_file).filename().string() << "` | "
       << (sets.empty() ? "none" : sets) << " | " << sc.grid.nx << " x " << sc.grid.ny << ", " << frame_name(sc.grid.frame)
       << " | " << fracture_model_name(sc.fracture.model) << " | " << display_number(sc.loading.traction * 1e-6) << " MPa | "
       << display_microseconds(sc.time.end) << " |\n";
  }
  md << "\nStudy-level overrides (applied to every run): ";
  if (s.overrides.empty()) md << "none.\n\n";
  else {
    for (size_t k = 0; k < s.overrides.size(); ++k)
      md << (k ? " " : "") << "`" << s.overrides[k].first << "=" << s.overrides[k].second << "`";
    md << ": every number and figure below is for this modified set-up, not the paper's.\n\n";
  }
}

// One quantity at the paper's times on every listed run, beside the paper's number for the
// run's frame, with ours / paper; then which runs are within the table's factor of the paper at
// every time, and at the early times only, named from the values (nothing chosen by hand).
void versus_paper_table(std::ostringstream& md, const Study& s, const StudyTable& t, const RunSet& runs) {
  const QuantityInfo& q = *find_quantity(t.quantity);
  std::map<std::string, std::vector<double>> paper;
  for (const auto& [frame, path] : t.paper_by_frame) paper[frame] = paper_numbers(s.paper, path, "paper." + frame);
  md << "| run | frame |";
  for (double time : t.times) md << " " << display_microseconds(time) << " | ours / paper |";
  md << " within " << display_number(t.factor) << "x at every time |\n|---|---|";
  for (size_t k = 0; k < t.times.size(); ++k) md << "---|---|";
  md << "---|\n";
  for (const auto& [frame, values] : paper) {
    md << "| **paper** | " << frame << " |";
    for (double v : values) md << " " << display_number(v) << " | 1 |";
    md << " |\n";
  }
  std::vector<std::string> all, early, none;
  std::map<std::string, std::pair<double, double>> spans;  // run: smallest and largest ratio
  for (const auto& name : t.runs) {
    const std::string frame = frame_name(s.run(name)->scene.scene.grid.frame);
    const auto& ref = paper.at(frame);
    const RunOutputs* run = find_run(runs, name);
    md << "| `" << name << "` | " << frame << " |";
    int within = 0, within_early = 0, measured = 0;
    double lo = INFINITY, hi = 0;
    for (size_t k = 0; k < t.times.size(); ++k) {
      const auto v = run ? measure(*run, t.quantity, t.times[k]) : std::nullopt;
      const bool ok = v && std::isfinite(*v) && ref[k] != 0;
      const double ratio = ok ? *v / ref[k] : NAN;
      md << " " << cell(display(q, v, false)) << " | " << (ok ? display_number(ratio) : std::string("n/a")) << " |";
      if (!ok) continue;
      ++measured;
      const bool in = ratio >= 1 / t.factor && ratio <= t.factor;
      within += in;
      if (k < 2) within_early += in;
      lo = std::min(lo, ratio);
      hi = std::max(hi, ratio);
    }
    const bool every = measured == int(t.times.size()) && within == measured;
    md << " " << (every ? "**yes**" : "no (" + std::to_string(within) + " of " + std::to_string(t.times.size()) + ")") << " |\n";
    const std::string tag = "`" + name + "`";
    if (every) all.push_back(tag);
    else if (within_early == 2) early.push_back(tag);
    else none.push_back(tag);
    spans[name] = {lo, hi};
  }
  auto list = [](const std::vector<std::string>& v) {
    std::string out;
    for (size_t k = 0; k < v.size(); ++k) out += (k ? ", " : "") + v[k];
    return out.empty() ? std::string("none") : out;
  };
  const std::string f = display_number(t.factor);
  md << "\n*Criterion: ours / paper within [1/" << f << ", " << f << "] at a time.* "
     << "Within " << f << "x of the paper at all " << t.times.size() << " times: " << list(all) << ". "
     << "At the first two times (" << display_microseconds(t.times.at(0)) << ", " << display_microseconds(t.times.at(std::min<size_t>(1, t.times.size() - 1)))
     << ") but not at all: " << list(early) << ". Not even there: " << list(none) << ".\n";
}

// One row per label, one column per heading; a cell holds the table's quantities on one run,
// in the order the line above the table names them.
void pivot_table(std::ostringstream& md, const StudyTable& t, const RunSet& runs) {
  std::string order;
  for (size_t k = 0; k < t.quantities.size(); ++k)
    order += (k ? " / " : "") + heading(*find_quantity(t.quantities[k].quantity), t.quantities[k].time, t.quantities[k].label);
  md << "*Each cell: " << order << ".*\n\n| |";
  for (const auto& h : t.headings) md << " " << cell(h) << " |";
  md << "\n|---|";
  for (size_t k = 0; k < t.headings.size(); ++k) md << "---|";
  md << "\n";
  for (const auto& row : t.pivot_rows) {
    md << "| " << cell(row.label) << " |";
    for (const auto& name : row.runs) {
      const RunOutputs* run = name.empty() ? nullptr : find_run(runs, name);
      std::string text = name.empty() ? "not run" : "";
      for (size_t k = 0; run && k < t.quantities.size(); ++k) {
        const QuantityInfo& q = *find_quantity(t.quantities[k].quantity);
        text += (k ? " / " : "") + display(q, measure(*run, q.name, t.quantities[k].time), false);
      }
      if (!name.empty() && !run) text = "n/a";
      md << " " << cell(text) << " |";
    }
    md << "\n";
  }
}

// A quantity's finite values over a row's runs (the runs that did not measure it left out).
std::vector<double> row_values(const StudyTable::PivotRow& row, const QuantityInfo& q, std::optional<double> time,
                               const RunSet& runs) {
  std::vector<double> out;
  for (const auto& name : row.runs) {
    const RunOutputs* run = find_run(runs, name);
    const auto v = run ? measure(*run, q.name, time) : std::nullopt;
    if (v && std::isfinite(*v)) out.push_back(*v);
  }
  return out;
}

// One row per label: each quantity's smallest and largest value over the row's runs ("lo .. hi",
// one value when they agree), and how many runs measured each (n, when not all did).
void spread_table(std::ostringstream& md, const StudyTable& t, const RunSet& runs) {
  md << "| | runs |";
  for (const auto& c : t.quantities) md << " " << cell(heading(*find_quantity(c.quantity), c.time, c.label)) << " |";
  md << "\n|---|---|";
  for (size_t k = 0; k < t.quantities.size(); ++k) md << "---|";
  md << "\n";
  for (const auto& row : t.pivot_rows) {
    md << "| " << cell(row.label) << " | " << row.runs.size() << " |";
    for (const auto& c : t.quantities) {
      const QuantityInfo& q = *find_quantity(c.quantity);
      const std::vector<double> v = row_values(row, q, c.time, runs);
      const size_t measured = v.size();
      const double lo = measured ? *std::min_element(v.begin(), v.end()) : 0;
      const double hi = measured ? *std::max_element(v.begin(), v.end()) : 0;
      std::string text = measured == 0 ? "n/a"
                         : lo == hi    ? display(q, lo, false)
                                       : display(q, lo, false) + " .. " + display(q, hi, false);
      if (measured > 0 && measured < row.runs.size()) text += " (n = " + std::to_string(measured) + ")";
      md << " " << cell(text) << " |";
    }
    md << "\n";
  }
}

// One row per label and quantity: the row's runs as independent draws (stochastic rounding's
// seeds), their range and significant digits by Sohier et al.'s estimators at 95 % confidence
// (study/draw_statistics.hpp).
void digits_table(std::ostringstream& md, const StudyTable& t, const RunSet& runs) {
  constexpr double kConfidence = 0.95;
  md << "| | quantity | draws | mean | smallest .. largest | digits (normal: estimate, at least) | digits of every draw |\n"
     << "|---|---|---|---|---|---|---|\n";
  // Tenths of a digit, rounded down; none when the draws' spread is as large as their mean.
  auto digits = [](double d) {
    return !std::isfinite(d) ? std::string("n/a") : d <= 0 ? std::string("0") : display_number(std::floor(d * 10) / 10);
  };
  for (const auto& row : t.pivot_rows)
    for (const auto& c : t.quantities) {
      const QuantityInfo& q = *find_quantity(c.quantity);
      const std::vector<double> draws = row_values(row, q, c.time, runs);
      md << "| " << cell(row.label) << " | " << cell(heading(q, c.time, c.label)) << " | " << draws.size() << " |";
      if (draws.size() < 2) {
        md << " n/a | n/a | n/a | n/a |\n";
        continue;
      }
      const SignificantDigits d = significant_digits(draws, kConfidence);
      md << " " << display(q, d.mean, false) << " | " << display(q, d.min, false) << " .. " << display(q, d.max, false) << " |";
      if (d.exact) md << " all (every draw the same) | all |\n";
      else if (d.mean == 0) md << " n/a (mean 0) | n/a |\n";
      else md << " " << digits(d.cnh) << ", " << digits(d.cnh_lower) << " | " << digits(d.bernoulli) << " (p >= "
              << display_number(std::floor(d.probability * 100) / 100) << ") |\n";
    }
  md << "\n*Digits are decimal, against the draws' mean. Normal: -log10(sd / |mean|), and its lower bound at 95 % "
        "confidence (chi-square bound of sd). Every draw: the digits all draws share with the mean; at 95 % confidence "
        "a draw has them with probability at least p (Sohier et al., ACM TOMS 2021).*\n";
}

// The study's tables [first, last).
void tables_section(std::ostringstream& md, const Study& s, const RunSet& runs, size_t first, size_t last) {
  for (size_t index = first; index < last && index < s.tables.size(); ++index) {
    const StudyTable& t = s.tables[index];
    if (!t.title.empty()) md << "**" << cell(t.title) << "**\n\n";
    if (t.kind == TableKind::VersusPaper) {
      versus_paper_table(md, s, t, runs);
    } else if (t.kind == TableKind::Pivot) {
      pivot_table(md, t, runs);
    } else if (t.kind == TableKind::Spread) {
      spread_table(md, t, runs);
    } else if (t.kind == TableKind::Digits) {
      digits_table(md, t, runs);
    } else if (t.kind == TableKind::Runs) {
      const bool ratios = !t.baseline.empty();
      md << "| run |";
      for (const auto& c : t.quantities) {
        md << " " << cell(heading(*find_quantity(c.quantity), c.time, c.label)) << " |";
        if (ratios) md << " / " << cell(t.baseline) << " |";
      }
      md << "\n|---|";
      for (size_t k = 0; k < t.quantities.size() * (ratios ? 2 : 1); ++k) md << "---|";
      md << "\n";
      const RunOutputs* base = ratios ? find_run(runs, t.baseline) : nullptr;
      for (const auto& name : t.runs) {
        md << "| `" << name << "` |";
        const RunOutputs* run = find_run(runs, name);
        for (const auto& c : t.quantities) {
          const QuantityInfo& q = *find_quantity(c.quantity);
          const auto v = run ? measure(*run, c.quantity, c.time) : std::nullopt;
          md << " " << cell(display(q, v, false)) << " |";
          if (!ratios) continue;
          const auto b = base ? measure(*base, c.quantity, c.time) : std::nullopt;
          const double ratio = v && b && *b != 0 ? *v / *b : std::nan("");  // one read of each optional
          md << " " << (std::isfinite(ratio) ? display_number(ratio) : std::string("n/a")) << " |";
        }
        md << "\n";
      }
    } else {
      md << "| time |";
      for (const auto& c : t.columns) {
        // The unit goes in the heading (once), unless the label already gives one.
        const QuantityInfo* q = c.quantity.empty() ? nullptr : find_quantity(c.quantity);
        const bool add_unit = q && !q->unit.empty() && c.label.find('(') == std::string::npos;
        md << " " << cell(c.label + (add_unit ? " (" + q->unit + ")" : "")) << " |";
      }
      md << "\n|---|";
      for (size_t k = 0; k < t.columns.size(); ++k) md << "---|";
      md << "\n";
      for (size_t row = 0; row < t.times.size(); ++row) {
        md << "| " << display_microseconds(t.times[row]) << " |";
        for (const auto& c : t.columns) {
          std::string text = "n/a";
          if (!c.paper.empty()) {
            const auto values = paper_numbers(s.paper, c.paper, c.label);
            if (row < values.size()) text = display_number(values[row]);
          } else if (const RunOutputs* run = find_run(runs, c.run)) {
            text = display(*find_quantity(c.quantity), measure(*run, c.quantity, t.times[row]), false);
          }
          md << " " << cell(text) << " |";
        }
        md << "\n";
      }
    }
    md << "\n";
  }
}

void provenance_section(std::ostringstream& md, const Study& s, const RunSet& runs) {
  md << "## Provenance\n\n";
  if (runs.empty()) {
    md << "Drawn by brittle " << build::version << ", commit `" << std::string(build::commit).substr(0, 12) << "`"
       << (std::string(build::dirty) == "true" ? " (dirty)" : "") << ", engine `" << std::string(build::engine_id).substr(0, 12)
       << "`, " << build::compiler << ", flags `" << build::flags << "`; machine " << cpu_model() << ", " << online_cores()
       << " cores.\n";
    return;
  }
  md << "| run | commit | engine id | scalar | summation | kernel | threads | wall time | ns per bond update | finished |\n"
     << "|---|---|---|---|---|---|---|---|---|---|\n";
  std::set<std::string> builds, machines;
  for (const auto& r : s.runs) {
    const RunOutputs* run = find_run(runs, r.name);
    if (!run) continue;
    const RunSummary& sum = run->typed_summary();
    const json& p = sum.provenance.value();
    md << "| `" << r.name << "` | `" << p.value("commit", "?").substr(0, 12) << "`"
       << (p.value("dirty", "") == "true" ? " (dirty)" : "") << " | `" << p.value("engine_id", "none").substr(0, 12) << "` | "
       << sum.scalar.value_or("?") << " | " << sum.order.value_or("?") << " order, " << sum.accumulator.value_or("?") << " | "
       << sum.kernel.value_or("?") << " | " << sum.threads.value_or(0) << " | "
       << display_number(std::round(sum.wall_seconds.value_or(0.0) * 10) / 10) << " s | "
       << display_number(sum.ns_per_bond_update.value_or(0.0)) << " | " << finished_at(*run) << " |\n";
    builds.insert(p.value("compiler", "?") + ", " + p.value("build_type", "?") + ", flags `" + p.value("flags", "?") + "`");
    machines.insert(p.value("cpu", "?") + ", " + std::to_string(p.value("cores", 0)) + " cores");
  }
  md << "\n";
  for (const auto& b : builds) md << "Build: " << b << ".  \n";
  for (const auto& m : machines) md << "Machine: " << m << ".\n";
}

}  // namespace

std::vector<ClaimResult> judge_claims(const Study& study, const RunSet& runs) {
  std::vector<ClaimResult> out;
  for (const auto& c : study.claims) {
    // Thresholds in the unit of the claim's first quantity (a function figure's values are plain numbers).
    ThresholdText show = display_number;
    if (!c.values.empty() && !c.values.front().quantity.empty()) {
      const QuantityInfo* q = find_quantity(c.values.front().quantity);
      show = [q](double v) { return display(*q, v); };
    }
    out.push_back({&c, evaluate(c, [&](const Operand& op) { return operand_value(study, runs, op); }, operand_text, show)});
  }
  return out;
}

std::string claim_grid(const Study& study, const Claim& claim) {
  std::vector<std::string> grids;
  for (const auto& name : claim_runs(claim)) {
    const StudyRun* run = study.run(name);
    if (!run) continue;
    const std::string g = std::to_string(run->scene.scene.grid.nx) + " x " + std::to_string(run->scene.scene.grid.ny);
    if (std::find(grids.begin(), grids.end(), g) == grids.end()) grids.push_back(g);
  }
  std::sort(grids.begin(), grids.end(), [](const std::string& a, const std::string& b) {
    return std::make_pair(a.size(), a) < std::make_pair(b.size(), b);
  });
  std::string out;
  for (const auto& g : grids) out += (out.empty() ? "" : ", ") + g;
  return out;
}

std::string claim_csv_path(const Study& study, const Claim& claim) {
  std::string file = claim.key();
  std::replace(file.begin(), file.end(), '@', '.');
  return study.name + "/claims/" + file + ".csv";
}

namespace {

std::string verdict_cell(Outcome o) {
  if (o == Outcome::Agrees || o == Outcome::Differs) return std::string("**") + outcome_name(o) + "**";
  if (o == Outcome::Exploratory) return "*exploratory*";
  return outcome_name(o);
}

std::string claim_label(const Claim& c) { return c.borrowed ? c.id + " (" + c.configuration + ")" : c.id; }

// Each differing claim of the page with its cause, linked to the claims (and their pages) that
// measure it.
void causes_section(std::ostringstream& md, const StudyReport& r) {
  std::vector<std::string> items;
  for (const auto& c : r.claims) {
    if (c.verdict.outcome != Outcome::Differs) continue;
    const Claim& claim = *c.claim;
    const CauseEntry* e = r.causes ? r.causes->find(claim.statement_id, claim.configuration, claim_grid(*r.study, claim)) : nullptr;
    std::string item = "- **" + claim_label(claim) + "**: ";
    if (!e) {
      item += "no cause recorded in `reference/causes.json`.";
    } else {
      std::vector<std::string> refs;
      for (const auto& ref : e->claims) refs.push_back(claim_reference(ref, r.evaluations));
      std::string list;
      for (size_t k = 0; k < refs.size(); ++k) list += (k ? "; " : "") + refs[k];
      item += (e->unexplained ? "unexplained. " : "") + e->text + (e->unexplained ? " Ruled out: " : " Measured by ") +
              (list.empty() ? std::string("none yet") : list) + ".";
    }
    items.push_back(item);
  }
  if (items.empty()) return;
  md << "## Why it differs\n\n";
  for (const auto& item : items) md << item << "\n";
  md << "\n";
}

// More claims than this and the page opens with verdicts_by_statement() instead of a row per
// claim: the verdicts and the key figure must fit the first screen (30 lines).
constexpr size_t kVerdictRowsOnFirstScreen = 20;
constexpr size_t kStatementRowsOnFirstScreen = 15;

// A row per statement of the page (in the order of its first claim): its claims by verdict; a
// row per section of the paper file instead when even the statements would not fit.
void verdicts_by_statement(std::ostringstream& md, const StudyReport& r) {
  std::set<std::string> distinct;
  for (const auto& c : r.claims) distinct.insert(c.claim->statement);
  const bool by_section = distinct.size() > kStatementRowsOnFirstScreen;
  std::vector<std::string> statements;
  std::map<std::string, std::map<Outcome, std::vector<std::string>>> by;
  for (const auto& c : r.claims) {
    const std::string st = by_section ? "the claims of section `" + c.claim->section + "`" : c.claim->statement;
    if (!by.count(st)) statements.push_back(st);
    by[st][c.verdict.outcome].push_back("`" + claim_label(*c.claim) + "`");
  }
  const auto list = [](const std::vector<std::string>& v) {
    std::string out;
    for (size_t k = 0; k < v.size(); ++k) out += (k ? ", " : "") + v[k];
    return out.empty() ? std::string("none") : out;
  };
  md << "| " << (by_section ? "claims" : "the paper says") << " | **agrees** | **differs** | not measured or exploratory |\n|---|---|---|---|\n";
  for (const auto& st : statements) {
    auto& o = by[st];
    std::vector<std::string> other = o[Outcome::NotMeasured];
    other.insert(other.end(), o[Outcome::Exploratory].begin(), o[Outcome::Exploratory].end());
    md << "| " << cell(st) << " | " << list(o[Outcome::Agrees]) << " | " << list(o[Outcome::Differs]) << " | " << list(other) << " |\n";
  }
  md << "\n*" << r.claims.size() << " claims; each one's numbers and test in [Every claim](#every-claim).*\n\n";
}

// What the paper reports: its source and every claim with how it is tested and when the test
// was written.
void paper_section(std::ostringstream& md, const StudyReport& r) {
  const Study& s = *r.study;
  md << "## What the paper reports\n\n";
  if (s.paper.contains("source")) md << "Source: " << s.paper.at("source").get<std::string>() << ".\n\n";
  if (r.claims.empty()) md << "No checkable claims.\n\n";
  for (const auto& c : r.claims) {
    const Claim& claim = *c.claim;
    md << "- **" << claim_label(claim) << "**: " << claim.statement;
    if (!claim.source.empty()) md << " (" << claim.source << ")";
    if (!claim.interpretation.empty()) md << ". Tested as: " << claim.interpretation;
    md << (claim.exploratory() ? ". Exploratory: the test was written on " + claim.fixed_on + ", after the runs had been seen"
                               : ". Test written on " + claim.fixed_on + ", before the runs");
    md << "\n";
  }
}

}  // namespace

std::string report_markdown(const StudyReport& r) {
  const Study& s = *r.study;
  std::ostringstream md;
  md << "# " << s.title << "\n\n";
  if (!s.description.empty()) md << s.description << "\n\n";
  md << "[Index and ledger](README.md) · study file `studies/" << fs::path(s.file).filename().string() << "` · regenerate with `make "
     << s.name << "`\n\n";
  // Answer first: the verdicts and the key figure (the study's first), one short paragraph, the
  // headline table (the study's first) and the causes; then the rest, the runs and their
  // provenance last.
  const auto claims_table = [&] {
    md << "| claim | the paper says | verdict | measured | test |\n|---|---|---|---|---|\n";
    for (const auto& c : r.claims) {
      std::string measured = c.verdict.numbers;
      if (!c.verdict.complete) measured += " ([all values](" + claim_csv_path(s, *c.claim) + "))";
      md << "| " << claim_label(*c.claim) << " | " << cell(c.claim->statement) << " | " << verdict_cell(c.verdict.outcome) << " | "
         << cell(measured) << " | " << cell(c.verdict.test) << " |\n";
    }
    md << "\n";
  };
  // A study of many claims (one statement in many configurations) keeps its first screen short:
  // a row per statement with its claims by verdict, and the table of every claim further down.
  const bool grouped = r.claims.size() > kVerdictRowsOnFirstScreen;
  if (r.claims.empty()) {
    md << "No claim of the paper is judged on this page.\n\n";
  } else if (grouped) {
    verdicts_by_statement(md, r);
  } else {
    claims_table();
  }
  const std::string dir = s.name + "/";
  auto image = [&](const RenderedFigure& f) {
    md << "![" << f.name << "](" << dir << f.image << ")\n\n";
    if (!f.caption.empty()) md << "*" << f.caption << "*\n\n";
  };
  if (!r.figures.empty()) image(r.figures.front());
  if (!s.discussion.empty()) md << s.discussion.front() << "\n\n";
  if (grouped) {
    md << "## Every claim\n\n";
    claims_table();
  }
  causes_section(md, r);
  if (!s.tables.empty()) {
    md << "## Findings\n\n";
    tables_section(md, s, *r.runs, 0, 1);
  }
  if (s.discussion.size() > 1) {
    md << "## What the runs show\n\n";
    for (size_t k = 1; k < s.discussion.size(); ++k) md << s.discussion[k] << "\n\n";
  }

  paper_section(md, r);
  md << "\n## Our figures\n\n";
  for (size_t k = 0; k < r.figures.size(); ++k) {
    const auto& f = r.figures[k];
    if (k == 0) md << "**" << f.name << "** (shown with the verdicts above).\n\n";
    else image(f);
    md << "Data:";
    for (size_t d = 0; d < f.data.size(); ++d)
      md << (d ? "," : "") << " [" << fs::path(f.data[d]).filename().string() << "](" << dir << f.data[d] << ")";
    md << (f.data.empty() ? " none" : "") << "; gnuplot script [" << f.name << ".gp](" << dir << f.name << ".gp).\n\n";
  }
  if (s.tables.size() > 1) {
    md << "## Our numbers\n\n";
    tables_section(md, s, *r.runs, 1, s.tables.size());
  }

  md << "## Runs\n\n";
  runs_section(md, s);
  provenance_section(md, s, *r.runs);
  return md.str();
}

json report_results(const StudyReport& r) {
  const Study& s = *r.study;
  json out;
  out["format"] = kResultsFormat;
  out["name"] = s.name;
  out["title"] = s.title;
  out["order"] = s.order;
  out["page"] = s.name + ".md";
  if (!r.paper_file.empty()) out["paper_file"] = r.paper_file;
  json overrides = json::array();
  for (const auto& [k, v] : s.overrides) overrides.push_back(k + "=" + v);
  out["overrides"] = overrides;
  json verdicts = json::array();
  int agree = 0, differ = 0, unmeasured = 0, exploratory = 0;
  for (const auto& c : r.claims) {
    const Claim& claim = *c.claim;
    json v = {{"id", claim.key()},
              {"claim", claim.id},
              {"statement_id", claim.statement_id},
              {"configuration", claim.configuration},
              {"section", claim.section},
              {"source", claim.source},
              {"statement", claim.statement},
              {"fixed", name_of(fixed_names(), claim.fixed)},
              {"fixed_on", claim.fixed_on},
              {"verdict", outcome_name(c.verdict.outcome)},
              {"numbers", c.verdict.numbers},
              {"test", c.verdict.test},
              {"runs", claim_runs(claim)},
              {"grid", claim_grid(s, claim)}};
    if (!c.verdict.complete) v["csv"] = claim_csv_path(s, claim);
    verdicts.push_back(v);
    agree += c.verdict.outcome == Outcome::Agrees;
    differ += c.verdict.outcome == Outcome::Differs;
    unmeasured += c.verdict.outcome == Outcome::NotMeasured;
    exploratory += c.verdict.outcome == Outcome::Exploratory;
  }
  out["verdicts"] = verdicts;
  out["counts"] = {{"agrees", agree}, {"differs", differ}, {"not_measured", unmeasured}, {"exploratory", exploratory}};
  json figures = json::array();
  for (const auto& f : r.figures) figures.push_back(s.name + "/" + f.image);
  out["figures"] = figures;
  return out;
}

std::string report_index_markdown(const std::vector<json>& results, const std::string& ledger) {
  std::vector<json> sorted = results;
  std::sort(sorted.begin(), sorted.end(), [](const json& a, const json& b) {
    return std::make_pair(a.value("order", 0), a.value("name", "")) < std::make_pair(b.value("order", 0), b.value("name", ""));
  });
  std::ostringstream md;
  md << "# brittle: reproducing Ha & Bobaru (2011)\n\n"
     << "Which results of Ha & Bobaru, \"Characteristics of dynamic brittle fracture captured with peridynamics\" (Eng. "
        "Fract. Mech. 2011) hold when the paper is rerun, which do not, and why.\n\n"
     << ledger << "## The studies\n\n"
     << "Each page regenerates one table or figure of the paper, or measures a cause: the paper's claims (from "
        "`reference/paper.json`), our figures and numbers, one verdict per claim, and the provenance of every run. "
        "`make reproduce` runs the paper's studies (runs that are up to date are skipped) and rewrites these pages; "
        "`make quick` does the same on the coarse grid into `reports-quick/`; `make report-html` turns the pages into a "
        "small HTML site.\n\n"
     << "| study | verdicts | figures |\n|---|---|---|\n";
  std::set<std::string> overrides;
  for (const auto& r : sorted) {
    const auto& c = r.at("counts");
    md << "| [" << cell(r.value("title", r.value("name", "?"))) << "](" << r.value("page", "") << ") | "
       << c.value("agrees", 0) << " agree, " << c.value("differs", 0) << " differ"
       << (c.value("exploratory", 0) ? ", " + std::to_string(c.value("exploratory", 0)) + " exploratory" : "")
       << (c.value("not_measured", 0) ? ", " + std::to_string(c.value("not_measured", 0)) + " not measured" : "") << " | "
       << r.at("figures").size() << " |\n";
    std::string o;
    for (const auto& v : r.at("overrides")) o += (o.empty() ? "" : " ") + ("`" + v.get<std::string>() + "`");
    overrides.insert(o);
  }
  md << "\n";
  for (const auto& o : overrides)
    if (!o.empty()) md << "Runs overridden for every study: " << o << " (not the paper's grids).\n";
  return md.str();
}

}  // namespace brittle
