// libFuzzer harness: the command-line list arguments (regions "x0,x1,y0,y1,z0,z1", numbers).
// InputError or a value.
#include <cstddef>
#include <cstdint>
#include <string>

#include "sedrock/stages/config.hpp"
#include "sedrock/dem/errors.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    (void)sedrock::app::parse_region(text, "--region");
  } catch (const sedrock::dem::InputError&) {
  }
  try {
    (void)sedrock::app::parse_number(text, "--voxel");
  } catch (const sedrock::dem::InputError&) {
  }
  return 0;
}
