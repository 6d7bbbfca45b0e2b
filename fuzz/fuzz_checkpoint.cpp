// libFuzzer harness: the checkpoint reader (dem::System::parse_checkpoint), past its checksum.
// The input is taken as a checkpoint without its last 8 bytes and the right checksum is appended,
// so that the field-by-field reader and the checks after loading are exercised, not only the
// checksum. A checkpoint that loads is then stepped twice: every index it carries must be safe
// to use. Expected outcomes: InputError (bad file) or SimulationError (a state that cannot run).
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string>

#include "sedrock/dem/errors.hpp"
#include "sedrock/dem/system.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using sedrock::dem::System;
  std::string bytes(reinterpret_cast<const char*>(data), size);
  const std::uint64_t sum = System::checkpoint_checksum(bytes.data(), bytes.size());
  bytes.append(reinterpret_cast<const char*>(&sum), sizeof sum);
  try {
    System s = System::parse_checkpoint(bytes, "fuzz");
    if (s.size() <= 2000) {
      s.step();
      s.step();
    }
  } catch (const sedrock::dem::InputError&) {
  } catch (const sedrock::dem::SimulationError&) {
  }
  return 0;
}
