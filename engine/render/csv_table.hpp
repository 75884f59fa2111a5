#pragma once
// The data beside every curve: a CSV file with a header row, numbers in %.9g (enough to read
// back what was plotted, short enough to diff), missing values as empty cells.
#include <string>
#include <vector>

namespace brittle {

struct CsvTable {
  std::vector<std::string> header;
  std::vector<std::vector<double>> rows;  // NaN -> empty cell
};

std::string csv_text(const CsvTable& table);
// Writes atomically.
void write_csv(const std::string& path, const CsvTable& table);

}  // namespace brittle
