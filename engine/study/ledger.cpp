#include "study/ledger.hpp"

#include <algorithm>
#include <map>
#include <sstream>

namespace brittle {
namespace {

using json = nlohmann::json;

const char* kConfigurationsShown[] = {"paper", "float", "authors_code"};

std::string cell(std::string text) {
  std::string out;
  for (char c : text) out += c == '|' ? std::string("\\|") : c == '\n' ? std::string(" ") : std::string(1, c);
  return out;
}

std::string join(const std::vector<std::string>& parts, const std::string& sep) {
  std::string out;
  for (size_t k = 0; k < parts.size(); ++k) out += (k ? sep : "") + parts[k];
  return out;
}

// The column an evaluation goes to in the table and the figure: one of the three shown
// configurations on the statement's own grid, or "CONFIGURATION GRID" in the others.
std::string column_of(const LedgerEvaluation& e, const LedgerRow& row) {
  const std::string& grid = row.first().grid;
  // The statement's own grid, or some of its grids (a float run of one of three horizons).
  auto grids = [](const std::string& list) {
    std::vector<std::string> out;
    for (size_t at = 0; at <= list.size();) {
      const size_t end = std::min(list.find(", ", at), list.size());
      out.push_back(list.substr(at, end - at));
      at = end + 2;
    }
    return out;
  };
  bool among = true;
  const auto row_grids = grids(grid);
  for (const auto& g : grids(e.grid)) among = among && std::find(row_grids.begin(), row_grids.end(), g) != row_grids.end();
  const bool same = among || e.grid.empty() || e.grid == kGridNotRecorded || grid == kGridNotRecorded;
  return same ? e.configuration : e.configuration + " " + e.grid;
}

bool is_shown(const std::string& column) {
  for (const char* c : kConfigurationsShown)
    if (column == c) return true;
  return false;
}

const LedgerEvaluation* find_key(const std::vector<LedgerEvaluation>& all, const std::string& key) {
  for (const auto& e : all)
    if (e.key == key) return &e;
  return nullptr;
}

}  // namespace

std::vector<LedgerEvaluation> ledger_evaluations(const std::vector<json>& results, const std::vector<Claim>& paper_claims) {
  std::vector<json> sorted = results;
  std::sort(sorted.begin(), sorted.end(), [](const json& a, const json& b) {
    return std::make_pair(a.value("order", 0), a.value("name", "")) < std::make_pair(b.value("order", 0), b.value("name", ""));
  });
  std::map<std::string, const Claim*> paper;
  for (const auto& c : paper_claims) paper[c.id] = &c;
  std::vector<LedgerEvaluation> out;
  for (const auto& r : sorted) {
    if (!r.contains("verdicts")) continue;
    for (const auto& v : r.at("verdicts")) {
      LedgerEvaluation e;
      e.key = v.value("id", "");
      e.claim = v.value("claim", e.key.substr(0, e.key.find('@')));
      const auto it = paper.find(e.claim);
      const Claim* c = it == paper.end() ? nullptr : it->second;
      e.statement_id = v.value("statement_id", c ? c->statement_id : e.claim);
      e.statement = v.value("statement", c ? c->statement : "");
      e.source = v.value("source", c ? c->source : "");
      e.configuration = v.value("configuration", c ? c->configuration : "paper");
      e.grid = v.contains("grid") ? v.value("grid", "") : kGridNotRecorded;
      e.verdict = v.value("verdict", "not measured");
      if (c && c->exploratory()) e.verdict = "exploratory";
      e.page = r.value("page", "");
      e.stale = r.value("format", 1) < kResultsFormat;
      if (v.contains("runs"))
        for (const auto& run : v.at("runs")) e.runs.push_back(run.get<std::string>());
      out.push_back(std::move(e));
    }
  }
  return out;
}

Ledger build_ledger(const std::vector<LedgerEvaluation>& evaluations, const Causes& causes) {
  Ledger ledger;
  ledger.evaluations = evaluations;
  std::map<std::string, size_t> row_of;
  std::vector<bool> heads(evaluations.size(), false);  // an evaluation that opens its statement's row
  for (size_t k = 0; k < evaluations.size(); ++k) {
    const LedgerEvaluation& e = evaluations[k];
    if (e.key != e.claim || e.claim != e.statement_id || row_of.count(e.statement_id)) continue;
    row_of[e.statement_id] = ledger.rows.size();
    ledger.rows.push_back({e.statement_id, {e}, true});
    heads[k] = true;
  }
  for (size_t k = 0; k < evaluations.size(); ++k) {
    if (heads[k]) continue;
    const LedgerEvaluation& e = evaluations[k];
    const auto it = row_of.find(e.statement_id);
    if (it != row_of.end()) {
      ledger.rows[it->second].evaluations.push_back(e);
      continue;
    }
    row_of[e.statement_id] = ledger.rows.size();
    ledger.rows.push_back({e.statement_id, {e}, false});
  }
  for (const auto& row : ledger.rows)
    for (const auto& e : row.evaluations)
      if (e.verdict == "differs" && !causes.find(row.statement_id, e.configuration, e.grid))
        ledger.missing_causes.push_back("statement '" + row.statement_id + "' differs in configuration '" + e.configuration + "'" +
                                        (e.grid.empty() ? "" : " on " + e.grid) + " (claim " + e.key + ", " + e.page + ")");
  return ledger;
}

std::string claim_reference(const std::string& reference, const std::vector<LedgerEvaluation>& evaluations,
                            const std::string& page_prefix) {
  const LedgerEvaluation* e = find_key(evaluations, reference);
  if (!e) return "`" + reference + "` (not in these reports)";
  std::string runs;
  for (size_t k = 0; k < e->runs.size() && k < 2; ++k) runs += (k ? ", " : "") + ("`" + e->runs[k] + "`");
  if (e->runs.size() > 2) runs += " and " + std::to_string(e->runs.size() - 2) + " more";
  return "[" + reference + "](" + page_prefix + e->page + ")" + (runs.empty() ? "" : " on " + runs) + ": " + e->verdict;
}

namespace {

// The headline's counts: each statement by the verdict of its own claim in the paper's configuration.
struct StatementCounts {
  int reproduced = 0, measured = 0, unexplained = 0, uncaused = 0, exploratory = 0, unmeasured = 0, elsewhere = 0;
};

StatementCounts count_statements(const Ledger& ledger, const Causes& causes) {
  StatementCounts n;
  for (const auto& row : ledger.rows) {
    if (!row.has_own_claim) {
      ++n.elsewhere;
      continue;
    }
    const LedgerEvaluation& e = row.first();
    if (e.verdict == "agrees") ++n.reproduced;
    else if (e.verdict == "exploratory") ++n.exploratory;
    else if (e.verdict != "differs") ++n.unmeasured;
    else if (const CauseEntry* c = causes.find(row.statement_id, e.configuration, e.grid)) (c->unexplained ? n.unexplained : n.measured) += 1;
    else ++n.uncaused;
  }
  return n;
}

void write_headline(std::ostringstream& md, size_t statements, const StatementCounts& n) {
  md << "**" << statements << " statements of the paper: " << n.reproduced << " reproduced, " << n.measured
     << " differ with a measured cause, " << n.unexplained << " differ unexplained";
  if (n.uncaused) md << ", " << n.uncaused << " differ with no cause recorded";
  md << ", " << n.exploratory << " exploratory (numbers, no verdict)";
  if (n.unmeasured) md << ", " << n.unmeasured << " not measured";
  if (n.elsewhere) md << ", " << n.elsewhere << " tested only in other configurations";
  md << ".**\n\n";
}

// Pages of an older results format may give verdicts of tests their claims no longer record.
void write_stale_pages(std::ostringstream& md, const std::vector<LedgerEvaluation>& evaluations) {
  std::vector<std::string> stale_pages;
  for (const auto& e : evaluations)
    if (e.stale && std::find(stale_pages.begin(), stale_pages.end(), e.page) == stale_pages.end()) stale_pages.push_back(e.page);
  if (!stale_pages.empty())
    md << "Out of date: " << join(stale_pages, ", ")
       << " were written before their claims recorded their present tests; their verdicts here are as those pages give "
          "them (exploratory claims excepted) until the studies are run again.\n\n";
}

void write_legend(std::ostringstream& md, const std::string& figure) {
  md << "Each verdict is a claim of `reference/paper.json` judged on a study's runs; each cause is an entry of "
        "`reference/causes.json` naming the claims that measure it. *paper*: the paper as written, in double precision, "
        "with the conventions as brittle reads them; *float*: the same in single precision; *authors_code*: with the "
        "conventions of the authors' code (`docs/authors-code-conventions.md`). "
        "A claim whose test was written after its runs were seen is *exploratory*: its page shows its numbers, it has "
        "no verdict. The counts are of the paper's configuration.\n\n"
     << "![The ledger: statements down, configurations across](" << figure << ")\n\n"
     << "*Colour: the verdict of every claim of the cell (purple where one agrees and another differs). Filled circle: "
        "the difference has a measured cause; open circle: unexplained (causes ruled out); cross: no cause recorded; "
        "pale: not tested in that configuration.*\n\n";
}

// One statement's row: the first evaluation of each shown configuration in its column (the
// paper's column only for the statement's own claim), every other one under "other configurations".
void write_statement_row(std::ostringstream& md, const LedgerRow& row) {
  const LedgerEvaluation& head = row.first();
  std::map<std::string, std::vector<std::string>> shown;
  std::vector<std::string> others;
  for (const auto& e : row.evaluations) {
    const std::string column = column_of(e, row);
    const std::string link = "[" + e.verdict + "](" + e.page + ")" + (e.stale ? " (page out of date)" : "");
    const bool own = row.has_own_claim && &e == &row.first();
    if (is_shown(column) && (own || column != "paper") && shown[column].empty())
      shown[column].push_back(e.verdict == "agrees" || e.verdict == "differs" ? "**" + link + "**" : link);
    else
      others.push_back(column + " (`" + e.key + "`): " + link);
  }
  md << "| " << cell(row.statement_id + ": " + head.statement) << (row.has_own_claim ? "" : " (its own claim is in no study here)")
     << " | " << cell(head.source) << " | " << (head.grid.empty() ? "none" : head.grid) << " |";
  for (const char* c : kConfigurationsShown) md << " " << join(shown[c], ", ") << " |";
  md << " " << cell(join(others, "; ")) << " |\n";
}

void write_statement_table(std::ostringstream& md, const Ledger& ledger) {
  md << "| statement | source | grid | paper (double) | float | authors_code | other configurations |\n"
     << "|---|---|---|---|---|---|---|\n";
  for (const auto& row : ledger.rows) write_statement_row(md, row);
}

// The causes of the differing evaluations, each once in the order first met, and the
// differences no cause names.
struct Differences {
  std::vector<const CauseEntry*> causes;
  std::vector<std::string> uncaused;
};

Differences collect_differences(const Ledger& ledger, const Causes& causes) {
  Differences out;
  for (const auto& row : ledger.rows)
    for (const auto& e : row.evaluations) {
      if (e.verdict != "differs") continue;
      const CauseEntry* c = causes.find(row.statement_id, e.configuration, e.grid);
      if (!c) out.uncaused.push_back(row.statement_id + " (" + e.configuration + ", `" + e.key + "`)");
      else if (std::find(out.causes.begin(), out.causes.end(), c) == out.causes.end()) out.causes.push_back(c);
    }
  return out;
}

void write_cause_row(std::ostringstream& md, const CauseEntry& c, const std::vector<LedgerEvaluation>& evaluations) {
  std::vector<std::string> refs;
  for (const auto& r : c.claims) refs.push_back(claim_reference(r, evaluations));
  md << "| " << c.statement << " | " << join(c.configurations, ", ") << (c.grid.empty() ? "" : " (" + c.grid + ")") << " | "
     << (c.unexplained ? "unexplained: " : "") << cell(c.text) << " | " << (c.unexplained ? "ruled out: " : "")
     << cell(refs.empty() ? std::string("none yet") : join(refs, "; ")) << " |\n";
}

void write_differences(std::ostringstream& md, const Ledger& ledger, const Causes& causes) {
  md << "\n## The differences and their causes\n\n";
  const Differences d = collect_differences(ledger, causes);
  if (d.causes.empty() && d.uncaused.empty()) md << "No claim differs.\n\n";
  if (!d.causes.empty()) {
    md << "| statement | configurations | cause | measured by (or ruled out) |\n|---|---|---|---|\n";
    for (const CauseEntry* c : d.causes) write_cause_row(md, *c, ledger.evaluations);
    md << "\n";
  }
  if (!d.uncaused.empty()) md << "No cause recorded for: " << join(d.uncaused, ", ") << ".\n\n";
}

}  // namespace

std::string ledger_markdown(const Ledger& ledger, const Causes& causes, const std::string& figure) {
  std::ostringstream md;
  md << "## The ledger: which of the paper's statements hold here\n\n";
  if (ledger.rows.empty()) {
    md << "No claim of the paper is judged in these reports yet.\n\n";
    return md.str();
  }
  write_headline(md, ledger.rows.size(), count_statements(ledger, causes));
  write_stale_pages(md, ledger.evaluations);
  write_legend(md, figure);
  write_statement_table(md, ledger);
  write_differences(md, ledger, causes);
  return md.str();
}

GridPanel ledger_figure(const Ledger& ledger, const Causes& causes, const std::string& data_file, std::string& data_csv) {
  GridPanel p;
  p.title = "The paper's statements: verdicts by configuration";
  p.data = data_file;
  p.categories = {{"agrees", "#009E73"},
                  {"differs", "#D55E00"},
                  {"agrees and differs (its claims disagree)", "#CC79A7"},
                  {"exploratory (no verdict)", "#9ECAE9"},
                  {"not measured", "#BBBBBB"},
                  {"not tested", "#F0F0F0"}};
  p.marks = {"measured cause", "unexplained", "no cause recorded"};
  for (const char* c : kConfigurationsShown) p.columns.push_back(c);
  data_csv = "row,column,category,mark\n";
  std::vector<std::vector<bool>> tested(ledger.rows.size());
  for (size_t r = 0; r < ledger.rows.size(); ++r) {
    const LedgerRow& row = ledger.rows[r];
    p.rows.push_back(row.statement_id);
    // A cell stands for every claim of its column: a statement tested twice in one
    // configuration shows both verdicts, not the first one's.
    std::vector<std::string> order;
    std::map<std::string, std::vector<const LedgerEvaluation*>> cells;
    for (const auto& e : row.evaluations) {
      const std::string column = column_of(e, row);
      if (!cells.count(column)) order.push_back(column);
      cells[column].push_back(&e);
    }
    for (const auto& column : order) {
      bool agrees = false, differs = false, exploratory = false;
      int mark = -1;  // over the differing claims: the weakest cause shown
      for (const LedgerEvaluation* e : cells[column]) {
        agrees = agrees || e->verdict == "agrees";
        exploratory = exploratory || e->verdict == "exploratory";
        if (e->verdict != "differs") continue;
        differs = true;
        const CauseEntry* c = causes.find(row.statement_id, e->configuration, e->grid);
        mark = std::max(mark, !c ? 2 : c->unexplained ? 1 : 0);
      }
      const int category = agrees && differs ? 2 : differs ? 1 : agrees ? 0 : exploratory ? 3 : 4;
      auto at = std::find(p.columns.begin(), p.columns.end(), column);
      if (at == p.columns.end()) at = p.columns.insert(p.columns.end(), column);
      const size_t column_index = size_t(at - p.columns.begin());
      if (tested[r].size() <= column_index) tested[r].resize(column_index + 1, false);
      tested[r][column_index] = true;
      data_csv += std::to_string(r) + "," + std::to_string(column_index) + "," + std::to_string(category) + "," +
                  std::to_string(mark) + "\n";
    }
  }
  // The cells no claim tests, drawn pale so the grid reads as a table.
  for (size_t r = 0; r < ledger.rows.size(); ++r)
    for (size_t c = 0; c < p.columns.size(); ++c)
      if (c >= tested[r].size() || !tested[r][c]) data_csv += std::to_string(r) + "," + std::to_string(c) + ",5,-1\n";
  return p;
}

}  // namespace brittle
