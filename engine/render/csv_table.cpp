#include "render/csv_table.hpp"

#include "io/atomic_file.hpp"

#include <cmath>
#include <cstdio>

namespace brittle {

std::string csv_text(const CsvTable& table) {
  std::string out;
  for (size_t c = 0; c < table.header.size(); ++c) out += (c ? "," : "") + table.header[c];
  out += "\n";
  for (const auto& row : table.rows) {
    for (size_t c = 0; c < row.size(); ++c) {
      if (c) out += ",";
      if (std::isfinite(row[c])) {
        char cell[32];
        std::snprintf(cell, sizeof cell, "%.9g", row[c]);
        out += cell;
      }
    }
    out += "\n";
  }
  return out;
}

void write_csv(const std::string& path, const CsvTable& table) { write_file_atomically(path, csv_text(table)); }

}  // namespace brittle
