// The loop every JSON-lines reader shares: blank lines skipped, each other line parsed and
// handed over, the first failure reported as "NAME:LINE: reason".
#pragma once

#include <functional>
#include <istream>
#include <string>

#include <nlohmann/json.hpp>

namespace dockring {

// Calls `each` on every non-blank line of `in`; `each` returns "" to go on or the reason the
// line is refused. A line that is not JSON, or whose fields have the wrong types (nlohmann
// throws), is refused too. False with `error` set at the first refusal.
inline bool forEachJsonLine(std::istream& in, const std::string& name,
                            const std::function<std::string(const nlohmann::json&)>& each,
                            std::string* error) {
  std::string line;
  int lineNo = 0;
  while (std::getline(in, line)) {
    ++lineNo;
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    std::string reason;
    try {
      reason = each(nlohmann::json::parse(line));
    } catch (const nlohmann::json::exception& ex) {
      reason = ex.what();
    }
    if (!reason.empty()) {
      *error = name + ":" + std::to_string(lineNo) + ": " + reason;
      return false;
    }
  }
  return true;
}

}  // namespace dockring
