#pragma once
// Why a statement of the paper differs here (reference/causes.json, beside the paper file): per
// statement and configuration, a measured cause with the claims whose numbers measure it, or
// "unexplained" with the claims that rule causes out. The verdicts themselves always come from
// the claims; this file only says which claims explain which difference.
//
//   {"conventions": "what the file is",
//    "causes": [{"statement": "4c-asymmetric", "configurations": ["paper"], "grid": "404 x 162",
//                "cause": "double keeps the damage mirrored: nothing amplifies the round-off",
//                "measured_by": ["audit-order-breaks", "sens-grows"]},
//               {"statement": "10-branching-21us", "configurations": ["paper", "float"],
//                "unexplained": "what is known", "ruled_out": ["t1-biased-values-float"]}]}
//
// "grid" is optional (the entry then covers every grid). A claim is named by its id, or by
// "ID@CONFIGURATION" for another section's claim evaluated on a study's runs (claims_from).
#include "study/claims.hpp"

#include <string>
#include <vector>

namespace brittle {

struct CauseEntry {
  std::string statement;
  std::vector<std::string> configurations;
  std::string grid;                     // empty: any
  std::string text;                     // the cause, or what is known when unexplained
  bool unexplained = false;
  std::vector<std::string> claims;      // measured_by, or ruled_out when unexplained
  std::string path;                     // "causes[3]", for messages
};

// The grid of an evaluation whose results file does not record it.
inline constexpr const char* kGridNotRecorded = "not recorded";

struct Causes {
  std::string file;
  std::vector<CauseEntry> entries;
  // The entry for a statement in a configuration on a grid, or null.
  const CauseEntry* find(const std::string& statement, const std::string& configuration, const std::string& grid) const;
};

// Reads and checks a causes file against the paper's claims: every statement is a claim that
// states its own statement, every claim named exists, no statement and configuration twice.
// A missing file gives no entries. Throws InputError naming the key.
Causes load_causes(const std::string& file, const std::vector<Claim>& paper_claims);

// The claim id of a reference "ID" or "ID@CONFIGURATION".
std::string claim_id_of(const std::string& reference);

}  // namespace brittle
