// libFuzzer target for the JSON model-file parser (core/presets.hpp): any
// input must either give a valid model description or throw whip::InputError;
// anything else (a crash, another exception, a sanitizer report) is a finding.
// Built with clang -fsanitize=fuzzer,address by scripts/fuzz.sh; the seed
// corpus in tests/fuzz/corpus is replayed by ctest in every build
// (fuzz_replay.cpp supplies main() there).
#include <cstddef>
#include <cstdint>
#include <string>

#include "core/error.hpp"
#include "core/presets.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    const whip::ModelConfig c = whip::parse_model_json(std::string(reinterpret_cast<const char*>(data), size), "fuzz");
    if (c.whip.nodes() <= 64) (void)c.build();  // small models are built too; big ones only parsed
  } catch (const whip::InputError&) {
  }
  return 0;
}
