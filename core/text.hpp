// Small text helpers shared by the parsers (model files, CSV logs, option lists).
#pragma once
#include <sstream>
#include <string>

namespace whip {

// `s` without leading and trailing blanks (spaces, tabs, carriage returns).
inline std::string trim(const std::string& s) {
  const auto first = s.find_first_not_of(" \t\r");
  if (first == std::string::npos) return {};
  const auto last = s.find_last_not_of(" \t\r");
  return s.substr(first, last - first + 1);
}

// A message of at most `limit` characters: a longer one keeps its start and its
// end, with the number of characters cut in between, so that a 100,000-number
// list echoed in an error stays one readable line.
inline std::string shorten_message(const std::string& message, std::size_t limit = 280) {
  if (message.size() <= limit) return message;
  const std::size_t tail = limit / 3, head = limit - tail - 40;
  return message.substr(0, head) + " ... (" + std::to_string(message.size() - head - tail) + " characters cut) ... " +
         message.substr(message.size() - tail);
}

// The first line where two multi-line settings texts differ, for a refusal's
// message: "line N: 'A' there, 'B' here" (each cut to 100 characters), or "none".
inline std::string first_line_difference(const std::string& there, const std::string& here) {
  std::istringstream a(there), b(here);
  std::string la, lb;
  for (int line = 1;; ++line) {
    const bool ga = static_cast<bool>(std::getline(a, la)), gb = static_cast<bool>(std::getline(b, lb));
    if (!ga && !gb) return "none";
    if (!ga || !gb || la != lb)
      return "line " + std::to_string(line) + ": '" + (ga ? la.substr(0, 100) : "(end)") + "' there, '" +
             (gb ? lb.substr(0, 100) : "(end)") + "' here";
  }
}

}  // namespace whip
