// Unit tier: inputs the fuzz harnesses found (fuzz/regressions/), each once a crash or undefined
// behaviour, now a clear InputError (or SimulationError at the first step). The checkpoint inputs are stored as fuzz_checkpoint sees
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
    // A clear error: InputError at load, or SimulationError at the first step (nan-skin: radii of
    // 1e279 load, and the first step's positions overflow; the list build now says so).
    bool clear_error = false;
    try {
      System s = System::parse_checkpoint(bytes, e.path().filename().string());
      s.step();
    } catch (const InputError&) {
      clear_error = true;
    } catch (const SimulationError&) {
      clear_error = true;
    }
    EXPECT_TRUE(clear_error) << e.path();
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

// A checkpoint of format 2 (before the thread split was stored) still loads and runs: the split
// is then redrawn from the stored cost model.
TEST(FuzzRegressions, FormatTwoCheckpointStillLoads) {
  const std::filesystem::path p = std::filesystem::path(SEDROCK_SOURCE_DIR) / "fuzz" / "corpus" / "checkpoint" / "sediment6.bin";
  std::ifstream f(p, std::ios::binary);
  std::ostringstream ss;
  ss << f.rdbuf();
  std::string bytes = ss.str();
  ASSERT_GT(bytes.size(), 16u);
  ASSERT_EQ(bytes[7], '2');
  const std::uint64_t sum = System::checkpoint_checksum(bytes.data(), bytes.size());
  bytes.append(reinterpret_cast<const char*>(&sum), sizeof sum);
  System s = System::parse_checkpoint(bytes, "sediment6.bin");
  const long step0 = s.step_count();
  s.step();
  EXPECT_EQ(s.step_count(), step0 + 1);
  // Format 9 is refused with a message naming the formats this build reads.
  bytes[7] = '9';
  try {
    (void)System::parse_checkpoint(bytes, "future.bin");
    ADD_FAILURE() << "format 9 accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("formats 2 to 6"), std::string::npos) << e.what();
  }
}

// Format 5, the last before the contact law became a choice: linear5.bin (three grains, a contact
// bond, gravity, a PFC servo on the top wall), written by the format-5 code (commit 57bf1f4), and
// linear5_plus50.bin, the same run 50 steps on. Loaded by this build, the first runs those 50 steps
// to the second's state bit for bit: the linear law read from an old file is the law it ran.
TEST(FuzzRegressions, FormatFiveCheckpointContinuesBitwiseAsItsOwnCodeDid) {
  const auto dir = std::filesystem::path(SEDROCK_SOURCE_DIR) / "fuzz" / "corpus" / "checkpoint";
  System a = System::load_checkpoint((dir / "linear5.bin").string(), "format5-seed");
  const System b = System::load_checkpoint((dir / "linear5_plus50.bin").string(), "format5-seed");
  EXPECT_EQ(a.config().contact.model, "linear");
  a.run(50);
  ASSERT_EQ(a.step_count(), b.step_count());
  ASSERT_EQ(a.size(), b.size());
  for (int i = 0; i < int(a.size()); ++i) {
    EXPECT_EQ(a.position_m(i), b.position_m(i)) << i;
    EXPECT_EQ(a.velocity_m_s(i), b.velocity_m_s(i)) << i;
    EXPECT_EQ(a.angular_velocity_rad_s(i), b.angular_velocity_rad_s(i)) << i;
  }
  for (int w = 0; w < a.wall_count(); ++w) EXPECT_EQ(a.wall_point_m(w), b.wall_point_m(w)) << w;
  EXPECT_EQ(a.wall_point_m(5).z(), b.wall_point_m(5).z());
  EXPECT_NE(a.wall_point_m(5).z(), 6e-4) << "the servo moved the top wall";
  EXPECT_EQ(a.intact_bond_count(), b.intact_bond_count());
}

// The format-4 seed of the checkpoint corpus: a cement bond broken in shear (its pair listed as a
// force-free contact, touch code 3) and a pending one load, keep their states, and step.
TEST(FuzzRegressions, FormatFourCementBondCheckpointLoadsAndSteps) {
  const std::filesystem::path p =
      std::filesystem::path(SEDROCK_SOURCE_DIR) / "fuzz" / "corpus" / "checkpoint" / "cement_bonds4.bin";
  System s = System::load_checkpoint(p.string());
  ASSERT_EQ(s.bond_count(), 2u);
  EXPECT_EQ(s.bonds().state[0], static_cast<unsigned char>(BondState::BrokenShear));
  EXPECT_EQ(s.bonds().state[1], static_cast<unsigned char>(BondState::Pending));
  EXPECT_GT(s.bonds().constants[0].contact_ref, 0.0);
  const long step0 = s.step_count();
  s.step();
  EXPECT_EQ(s.step_count(), step0 + 1);
  EXPECT_EQ(s.cement_pending_bonds(), 1);
  EXPECT_EQ(s.intact_bond_count(), 1);
}
