// libFuzzer harness: TOML configs (app::Config::parse) through the readers the DEM apps share
// ([material], [solver], [sizes], gravity) and the unknown-key check. InputError or a config.
#include <cstddef>
#include <cstdint>
#include <string>

#include "sedrock/stages/config.hpp"
#include "sedrock/stages/dem_config.hpp"
#include "sedrock/dem/errors.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    sedrock::app::Config c = sedrock::app::Config::parse(text, "fuzz");
    (void)sedrock::app::read_system_config(c, 0, false);
    (void)sedrock::app::read_sizes(c, sedrock::dem::SizeDistribution{});
    (void)c.string("pack.placement", "random");
    (void)c.numbers("pack.box_m", {0, 1, 0, 1, 0, 1});
    c.reject_unknown();
  } catch (const sedrock::dem::InputError&) {
  }
  return 0;
}
