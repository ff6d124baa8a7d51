#include "apps/cli/list_parse.hpp"

#include <charconv>
#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "core/error.hpp"
#include "core/text.hpp"

namespace whip::cli {
namespace {

// Parses a whole item (no leading '+' in from_chars, which is locale-independent).
template <typename T>
bool parse_item(const std::string& item, T& value) {
  const char* first = item.data();
  const char* last = item.data() + item.size();
  if (first != last && *first == '+') ++first;
  const auto [end, ec] = std::from_chars(first, last, value);
  return !item.empty() && ec == std::errc() && end == last;
}

}  // namespace

double parse_number(const std::string& text, const std::string& what) {
  double value = 0.0;
  if (!parse_item(trim(text), value) || !std::isfinite(value))
    throw InputError(fmt::format("{} '{}' is not a number: expected a finite number", what, text));
  if (std::fpclassify(value) == FP_SUBNORMAL)
    throw InputError(fmt::format("{} {} is subnormal: expected 0 or a number of magnitude at least {:g}", what,
                                 text, std::numeric_limits<double>::min()));
  return value;
}

int parse_integer(const std::string& text, const std::string& what) {
  int value = 0;
  if (!parse_item(trim(text), value))
    throw InputError(fmt::format("{} '{}' is not an integer: expected an integer", what, text));
  return value;
}

std::vector<double> parse_list(const std::string& text, const std::string& what) {
  if (trim(text).empty())
    throw InputError(fmt::format("{} is empty: expected a comma-separated list of numbers", what));
  std::vector<double> out;
  std::size_t start = 0;
  int index = 1;
  while (true) {
    const std::size_t comma = text.find(',', start);
    const std::string item = trim(text.substr(start, comma == std::string::npos ? std::string::npos : comma - start));
    double value = 0.0;
    if (!parse_item(item, value))
      throw InputError(fmt::format("{} item {} '{}' is not a number: expected a comma-separated list of numbers", what,
                                   index, item));
    if (!std::isfinite(value))
      throw InputError(fmt::format("{} item {} '{}' is not finite: expected finite numbers", what, index, item));
    if (std::fpclassify(value) == FP_SUBNORMAL)
      throw InputError(fmt::format("{} item {} '{}' is subnormal: expected 0 or a number of magnitude at least {:g}",
                                   what, index, item, std::numeric_limits<double>::min()));
    out.push_back(value);
    if (comma == std::string::npos) break;
    start = comma + 1;
    ++index;
  }
  return out;
}

std::vector<int> parse_node_counts(const std::string& text, const std::string& what, int max) {
  if (trim(text).empty()) throw InputError(fmt::format("{} is empty: expected a comma-separated list of node counts", what));
  std::vector<int> out;
  std::size_t start = 0;
  for (int index = 1;; ++index) {
    const std::size_t comma = text.find(',', start);
    const std::string item = trim(text.substr(start, comma == std::string::npos ? std::string::npos : comma - start));
    const std::size_t colon = item.find(':');
    int a = 0, b = 0;
    const bool ok = colon == std::string::npos
                        ? parse_item(item, a) && (b = a, true)
                        : parse_item(item.substr(0, colon), a) && parse_item(item.substr(colon + 1), b);
    if (!ok || a < 1 || b < a || b > max)
      throw InputError(fmt::format("{} item {} '{}': expected an integer N or a range A:B with 1 <= A <= B <= {}", what,
                                   index, item, max));
    for (int n = a; n <= b; ++n) out.push_back(n);
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return out;
}

Eigen::VectorXd parse_vector(const std::string& text, const std::string& what, int expected,
                             const std::string& expected_meaning) {
  const std::vector<double> values = parse_list(text, what);
  if (static_cast<int>(values.size()) != expected)
    throw InputError(fmt::format("{} has {} value{}: expected {} ({})", what, values.size(),
                                 values.size() == 1 ? "" : "s", expected, expected_meaning));
  return Eigen::Map<const Eigen::VectorXd>(values.data(), static_cast<Eigen::Index>(values.size()));
}

}  // namespace whip::cli
