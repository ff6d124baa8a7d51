#include "core/size_budget.hpp"

#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "core/error.hpp"
#include "core/text.hpp"

namespace whip {

std::int64_t checked_count(const std::string& text, const std::string& what, std::int64_t limit) {
  const std::string t = trim(text);
  const char* first = t.data();
  const char* last = t.data() + t.size();
  if (first != last && *first == '+') ++first;
  std::int64_t value = 0;
  const auto [end, ec] = std::from_chars(first, last, value);
  const bool integer = !t.empty() && end == last && (ec == std::errc() || ec == std::errc::result_out_of_range);
  if (!integer) throw InputError(fmt::format("{} '{}' is not an integer: expected an integer 1 <= N <= {}", what, text, limit));
  if (ec == std::errc::result_out_of_range || value < 1 || value > limit)
    throw InputError(fmt::format("{} {}: expected an integer 1 <= N <= {}", what, t, limit));
  return value;
}

int checked_node_count(const std::string& text, const std::string& what) {
  return static_cast<int>(checked_count(text, what, max_whip_nodes));
}

std::int64_t checked_intervals(double span, double step, const std::string& quantity, std::int64_t limit) {
  const double count = std::floor(span / step + 1e-9);
  if (!(count >= 0.0) || !(count <= static_cast<double>(limit)))
    throw InputError(fmt::format("{} = {:g} / {:g} = {:g}: expected at most {} (the size budget)", quantity, span, step,
                                 span / step, limit));
  return static_cast<std::int64_t>(count);
}

std::int64_t checked_samples(double duration, double rate, const std::string& quantity, std::int64_t limit) {
  const double count = std::floor(duration * rate + 1e-9);
  if (!(count >= 0.0) || !(count <= static_cast<double>(limit)))
    throw InputError(fmt::format("{} = {:g} s x {:g} Hz = {:g}: expected at most {} (the size budget)", quantity,
                                 duration, rate, duration * rate, limit));
  return static_cast<std::int64_t>(count);
}

std::int64_t checked_product(std::int64_t a, std::int64_t b, const std::string& quantity) {
  std::int64_t out = 0;
  if (a < 0 || b < 0 || __builtin_mul_overflow(a, b, &out))
    throw InputError(fmt::format("{} = {} x {}: overflows a 64-bit integer", quantity, a, b));
  return out;
}

void check_total_work(double dof_steps, const std::string& quantity) {
  if (!(dof_steps >= 0.0) || !(dof_steps <= max_dof_steps))
    throw InputError(fmt::format("{} = {:.3g} DOF x steps: expected at most {:.0e} (the size budget, about 30 min)",
                                 quantity, dof_steps, max_dof_steps));
}

std::int64_t memory_budget_bytes() {
  const long pages = sysconf(_SC_PHYS_PAGES);
  const long page = sysconf(_SC_PAGE_SIZE);
  std::int64_t budget = pages <= 0 || page <= 0 ? std::int64_t{4} << 30  // unknown: 4 GiB
                                                : static_cast<std::int64_t>(pages) / 2 * page;
  struct rlimit limit = {};
  if (getrlimit(RLIMIT_AS, &limit) == 0 && limit.rlim_cur != RLIM_INFINITY)
    budget = std::min(budget, static_cast<std::int64_t>(limit.rlim_cur / 2));
  return budget;
}

void check_memory(std::int64_t rows, std::int64_t cols, std::int64_t bytes_each, const std::string& quantity) {
  const double bytes = static_cast<double>(rows) * static_cast<double>(cols) * static_cast<double>(bytes_each);
  const double budget = static_cast<double>(memory_budget_bytes());
  if (rows < 0 || cols < 0 || !(bytes <= budget))
    throw InputError(fmt::format("{} needs {:.3g} GB ({} x {} x {} bytes): exceeds the memory budget of {:.3g} GB "
                                 "(half this machine's memory, or of its address-space limit)",
                                 quantity, bytes / 1e9, rows, cols, bytes_each, budget / 1e9));
}

}  // namespace whip
