// libFuzzer target for the MJCF importer (core/io/mjcf_import.hpp): any input
// must either import or throw whip::InputError. See fuzz_model_json.cpp.
#include <cstddef>
#include <cstdint>
#include <string>

#include "core/error.hpp"
#include "core/io/mjcf_import.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    const whip::MjcfImport m = whip::import_mjcf(std::string(reinterpret_cast<const char*>(data), size), "fuzz");
    if (m.config.whip.nodes() <= 64) (void)m.config.build();
  } catch (const whip::InputError&) {
  }
  return 0;
}
