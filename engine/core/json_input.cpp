#include "core/json_input.hpp"

#include "core/errors.hpp"

#include <fstream>
#include <sstream>

namespace brittle {

nlohmann::json parse_json_input(const std::string& text, const std::string& origin, const std::string& key) {
  try {
    return nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    // Turn the byte offset into a line and column a person can find.
    size_t line = 1, column = 1;
    for (size_t i = 0; i + 1 < e.byte && i < text.size(); ++i) {
      if (text[i] == '\n') {
        ++line;
        column = 1;
      } else {
        ++column;
      }
    }
    throw InputError(key, "malformed JSON in '" + origin + "' at line " + std::to_string(line) + ", column " +
                              std::to_string(column) + ": " + e.what());
  } catch (const nlohmann::json::exception& e) {  // e.g. a number too large for a double (1e999)
    throw InputError(key, "invalid JSON in '" + origin + "': " + e.what());
  }
}

nlohmann::json read_json_input(const std::string& path, const std::string& key) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(key, "cannot read '" + path + "'");
  std::stringstream buffer;
  buffer << in.rdbuf();
  return parse_json_input(buffer.str(), path, key);
}

}  // namespace brittle
