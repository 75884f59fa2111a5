#include "study/study_listing.hpp"

#include <filesystem>
#include <sstream>

namespace brittle {

std::string study_listing(const Study& s) {
  namespace fs = std::filesystem;
  std::ostringstream out;
  out << "study " << s.name << ": " << s.runs.size() << " run" << (s.runs.size() == 1 ? "" : "s") << "\n";
  for (const auto& [key, value] : s.overrides) out << "--set " << key << "=" << value << " (every run)\n";
  const fs::path directory = s.directory.empty() ? fs::path(".") : fs::path(s.directory);
  for (const auto& r : s.runs) {
    out << "\nrun " << r.name << "\n";
    out << "  scene " << fs::path(r.scene_file).lexically_relative(directory).string() << "\n";
    out << "  label " << r.label << "\n";
    for (const auto& set : r.sets) out << "  set " << set << "\n";
    if (!r.reference.empty()) out << "  reference " << r.reference << "\n";
    if (!r.elastic_twin.empty()) out << "  elastic twin " << r.elastic_twin << "\n";
    if (r.ranks > 1) out << "  ranks up to " << r.ranks << " (under mpirun)\n";
    out << "  scene_sha256 " << r.scene_sha256 << "\n";
  }
  for (const auto& [name, runs] : s.groups) {
    out << "\ngroup " << name << ": " << runs.size() << " run" << (runs.size() == 1 ? "" : "s") << "\n";
    for (const auto& run : runs) out << "  " << run << "\n";
  }
  return out.str();
}

}  // namespace brittle
