#include "apps/studies/trajectory_csv.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>

#include <fmt/format.h>

#include "core/error.hpp"
#include "core/size_budget.hpp"

namespace whip::studies {
namespace {

constexpr std::uintmax_t kMaxBytes = std::uintmax_t{4} << 30;

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = line.find(',', start);
    out.push_back(line.substr(start, comma == std::string::npos ? std::string::npos : comma - start));
    if (comma == std::string::npos) return out;
    start = comma + 1;
  }
}

std::vector<std::string> read_header(std::istream& in, const std::string& source, long& line_number) {
  std::string line;
  while (std::getline(in, line)) {
    ++line_number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (!line.empty() && line[0] == '#') continue;
    std::vector<std::string> names = split(line);
    std::set<std::string> seen;
    for (const std::string& name : names)
      if (name.empty() || !seen.insert(name).second)
        throw InputError(fmt::format("{} line {}: column name '{}' is empty or repeated: expected the header of a "
                                     "trajectory CSV (the whip task's trajectory file)",
                                     source, line_number, name.substr(0, 40)));
    if (names.front() != "t" || !seen.count("tip_x") || !seen.count("tip_y") || !seen.count("tip_z"))
      throw InputError(fmt::format("{} line {}: the header '{}' lacks t first and tip_x, tip_y, tip_z: expected a "
                                   "trajectory CSV of the whip task",
                                   source, line_number, line.substr(0, 60)));
    return names;
  }
  throw InputError(fmt::format("{} holds no header line: expected a trajectory CSV of the whip task",
                               source));
}

double parse_field(const std::string& field, const std::string& source, long line, const std::string& column) {
  double value = 0.0;
  const char* end = field.data() + field.size();
  const auto [ptr, ec] = std::from_chars(field.data(), end, value);
  if (ec != std::errc() || ptr != end || !std::isfinite(value))
    throw InputError(fmt::format("{} line {}, column {}: '{}' is not a finite number: expected one", source, line,
                                 column, field.substr(0, 40)));
  return value;
}

}  // namespace

int TrajectoryTable::column(const std::string& name) const {
  const auto it = std::find(names.begin(), names.end(), name);
  return it == names.end() ? -1 : static_cast<int>(it - names.begin());
}

TrajectoryTable parse_trajectory_csv(std::istream& in, const std::string& source) {
  long line_number = 0;
  TrajectoryTable table;
  table.names = read_header(in, source, line_number);
  const std::size_t n = table.names.size();
  std::vector<double> values;
  std::string line;
  long rows = 0;
  while (std::getline(in, line)) {
    ++line_number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    const std::vector<std::string> fields = split(line);
    if (fields.size() != n)
      throw InputError(fmt::format("{} line {} has {} fields: expected {} (the header's columns)", source, line_number,
                                   fields.size(), n));
    if (++rows > max_samples)
      throw InputError(fmt::format("{} has more than {} rows: expected at most that many (the size budget)", source,
                                   max_samples));
    if (rows % 4096 == 1) check_memory(rows + 4096, static_cast<std::int64_t>(n), sizeof(double), "the trajectory table");
    for (std::size_t c = 0; c < n; ++c) values.push_back(parse_field(fields[c], source, line_number, table.names[c]));
    const double t = values[values.size() - n];
    if (rows > 1 && t < values[values.size() - 2 * n])
      throw InputError(fmt::format("{} line {}: t = {} is before the row above: expected t never to decrease", source,
                                   line_number, t));
  }
  if (rows == 0) throw InputError(fmt::format("{} has a header but no rows: expected at least one sample", source));
  table.values = Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(
      values.data(), rows, static_cast<Eigen::Index>(n));
  return table;
}

TrajectoryTable read_trajectory_csv(const std::string& path) {
  std::error_code ec;
  const std::filesystem::file_status status = std::filesystem::status(path, ec);
  if (!std::filesystem::is_regular_file(status))
    throw InputError(fmt::format("trajectory '{}' is {}: expected a trajectory CSV file", path,
                                 std::filesystem::exists(status) ? "not a regular file" : "missing"));
  if (std::filesystem::file_size(path, ec) > kMaxBytes)
    throw InputError(fmt::format("trajectory '{}' is larger than 4 GiB: expected a smaller CSV", path));
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(fmt::format("trajectory '{}' cannot be read: expected a readable file", path));
  return parse_trajectory_csv(in, path);
}

}  // namespace whip::studies
