#pragma once
// Reading a JSON input (a scene, a study, a paper's numbers): the one place that turns text into
// a document, so every input reports bad JSON the same way: an InputError under `key` naming the
// origin (a file name), the line and the column.
#include <nlohmann/json.hpp>

#include <string>

namespace brittle {

// `origin` names the text in messages.
nlohmann::json parse_json_input(const std::string& text, const std::string& origin, const std::string& key);
// The file's text, parsed; "cannot read 'PATH'" if it cannot be read.
nlohmann::json read_json_input(const std::string& path, const std::string& key);

}  // namespace brittle
