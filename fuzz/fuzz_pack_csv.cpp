// libFuzzer harness: the pack CSV reader (dem::parse_pack_csv). Any input either parses into a
// valid pack or throws InputError; nothing else (no crash, hang, or other exception).
#include <cstddef>
#include <cstdint>
#include <string>

#include "sedrock/dem/errors.hpp"
#include "sedrock/dem/pack.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const sedrock::dem::Pack p = sedrock::dem::parse_pack_csv(text, "fuzz");
    sedrock::dem::validate_pack(p, "fuzz");
  } catch (const sedrock::dem::InputError&) {
  }
  return 0;
}
