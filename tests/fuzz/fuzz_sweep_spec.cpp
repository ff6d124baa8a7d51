// libFuzzer target for the sweep-spec parser (apps/studies/sweep_spec.hpp): any
// input must give a spec or throw whip::InputError; anything else (a crash,
// another exception, a sanitizer report) is a finding. Seeds: tests/fuzz/corpus_sweep.
#include <cstddef>
#include <cstdint>
#include <string>

#include "apps/studies/sweep_spec.hpp"
#include "core/error.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    const whip::studies::SweepSpec spec =
        whip::studies::parse_sweep_spec(std::string(reinterpret_cast<const char*>(data), size), "fuzz");
    (void)whip::studies::sweepable_parameters(spec);
  } catch (const whip::InputError&) {
  }
  return 0;
}
