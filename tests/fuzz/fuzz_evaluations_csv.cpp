// libFuzzer target for the evaluations.csv replay (apps/studies/evaluation_log.hpp):
// the reader that `optimize --resume` and `landscape --from` use. Any input must
// give a log or throw whip::InputError. Seeds: tests/fuzz/corpus_evaluations.
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>

#include "apps/studies/evaluation_log.hpp"
#include "core/error.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    (void)whip::studies::parse_log_for_resume(text, "fuzz");
  } catch (const whip::InputError&) {
  }
  try {
    std::istringstream in(text);
    (void)whip::studies::parse_evaluations_csv(in, "fuzz");
  } catch (const whip::InputError&) {
  }
  return 0;
}
