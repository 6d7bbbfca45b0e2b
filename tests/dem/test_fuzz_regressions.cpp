// Unit tier: inputs the fuzz harnesses found (fuzz/regressions/), each once a crash or undefined
// behaviour, now a clear InputError. The checkpoint inputs are stored as fuzz_checkpoint sees
// them: the checksum is appended here, as the harness does, so that the reader gets past it.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "sedrock/dem/errors.hpp"
#include "sedrock/dem/pack.hpp"
#include "sedrock/dem/system.hpp"

using namespace sedrock::dem;

TEST(FuzzRegressions, CheckpointInputsAreRefusedCleanly) {
  const std::filesystem::path dir = std::filesystem::path(SEDROCK_SOURCE_DIR) / "fuzz" / "regressions" / "checkpoint";
  int n = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir)) {
    std::ifstream f(e.path(), std::ios::binary);
    std::ostringstream ss;
    ss << f.rdbuf();
    std::string bytes = ss.str();
    const std::uint64_t sum = System::checkpoint_checksum(bytes.data(), bytes.size());
    bytes.append(reinterpret_cast<const char*>(&sum), sizeof sum);
    EXPECT_THROW(
        {
          System s = System::parse_checkpoint(bytes, e.path().filename().string());
          s.step();
        },
        InputError)
        << e.path();
    ++n;
  }
  EXPECT_GE(n, 2);
}

TEST(FuzzRegressions, PackInputsAreRefusedCleanly) {
  const std::filesystem::path dir = std::filesystem::path(SEDROCK_SOURCE_DIR) / "fuzz" / "regressions" / "pack_csv";
  int n = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir)) {
    std::ifstream f(e.path(), std::ios::binary);
    std::ostringstream ss;
    ss << f.rdbuf();
    EXPECT_THROW((void)parse_pack_csv(ss.str(), e.path().filename().string()), InputError) << e.path();
    ++n;
  }
  EXPECT_GE(n, 1);
}
