#include "apps/cli/standard_output.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <iostream>

#include <fmt/format.h>

#include "apps/cli/exit_codes.hpp"

namespace whip::cli {

int finish_standard_output(int code) {
  errno = 0;
  std::cout.flush();
  const bool cout_failed = !std::cout;
  int err = errno;
  const bool stdio_failed = std::fflush(stdout) != 0 || std::ferror(stdout) != 0;
  if (!(cout_failed || stdio_failed)) return code;
  if (err == 0) err = errno;  // 0 when an earlier write failed and left only the stream's error flag
  std::clearerr(stdout);
  if (code != exit_ok) return code;  // the run's own failure is already reported
  fmt::print(stderr, "whip: error: cannot write standard output: {}\n",
             err != 0 ? std::strerror(err) : "a write failed (a full disk or device)");
  return exit_io;
}

}  // namespace whip::cli
