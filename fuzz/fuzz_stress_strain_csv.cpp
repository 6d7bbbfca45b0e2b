// libFuzzer harness: the stress-strain reader (dem::parse_stress_strain_csv). InputError or a table.
#include <cstddef>
#include <cstdint>
#include <string>

#include "sedrock/dem/crack_io.hpp"
#include "sedrock/dem/errors.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    (void)sedrock::dem::parse_stress_strain_csv(text, "fuzz");
  } catch (const sedrock::dem::InputError&) {
  }
  return 0;
}
