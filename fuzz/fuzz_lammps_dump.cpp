// libFuzzer harness: the LAMMPS dump reader (dem::parse_lammps_dump, issue 22). Any input either
// parses into a snapshot or throws InputError; nothing else (no crash, hang, or other exception).
#include <cstddef>
#include <cstdint>
#include <string>

#include "sedrock/dem/errors.hpp"
#include "sedrock/dem/lammps_dump.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    (void)sedrock::dem::parse_lammps_dump(text, "fuzz");
  } catch (const sedrock::dem::InputError&) {
  }
  return 0;
}
