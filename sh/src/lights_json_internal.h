// Shared by lights_json.cpp and sh_json.cpp (sh.json embeds lights): one JSON parser with
// line-numbered errors, and one reader and one writer of the light object format.
#pragma once

#include <nlohmann/json.hpp>

#include <map>
#include <string>

#include "envlight/sh/lights.h"

namespace envlight::sh::detail {

// Parses JSON text; a syntax error is Error(Input) naming `source` and the line.
nlohmann::json parseJsonText(const std::string& text, const std::string& source);

// The line each value of a (syntactically valid) JSON text starts on, so that a field
// error names the line too; nlohmann::json keeps no positions.
class JsonLines {
 public:
  explicit JsonLines(const std::string& text);
  // `field` as messages write it ("lights[2].color[1]"); a missing field gives the line
  // of its nearest enclosing value, 0 when nothing is known.
  int lineOf(const std::string& field) const;

 private:
  std::map<std::string, int> lines_;  // JSON pointer ("/lights/2/color/1") -> line
};

// "line N: field 'F': what", or without the line when `lines` is null.
std::string fieldMessage(const JsonLines* lines, const std::string& field, const std::string& what);

// `at` names the object in messages, e.g. "lights[2]"; `source` is the file.
Light lightFromJson(const nlohmann::json& j, const std::string& at, const std::string& source,
                    const JsonLines* lines = nullptr);
nlohmann::json lightToJson(const Light& light);

}  // namespace envlight::sh::detail
