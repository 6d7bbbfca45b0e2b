// Unit tier: what sedrock-biaxial reads from its config (stages/*/compression_options.*), called directly:
// the grain count a specimen gets when 'specimen.n_grains' = 0 (issue 21, class 4: the 2D count
// divided an area by a sphere volume and reported a solid fraction of 1987.9).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <unistd.h>
#include <string>
#include <vector>

#include "command_lines.hpp"
#include "sedrock/stages/compression_options.hpp"

namespace {

sedrock::app::RunSpec spec_of(const std::string& toml, const std::string& name) {
  const std::string dir = std::filesystem::temp_directory_path() / ("sedrock_biaxial_spec_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::string cfg = dir + "/" + name + ".toml";
  std::ofstream(cfg) << toml;
  std::vector<std::string> args = {"sedrock-biaxial", "--config", cfg, "--out", dir + "/out"};
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  sedrock::app::RunSpec spec;
  int rc = 0;
  EXPECT_TRUE(sedrock::app::read_run_spec(int(argv.size()), argv.data(), spec, rc));
  std::filesystem::remove_all(dir);
  return spec;
}

}  // namespace

// 2D: 0.84 of the box area over the mean disk area <pi r^2> of radii uniform in [r_min, r_max].
TEST(BiaxialSpec, TwoDimensionalGrainCountFromTheBoxUsesTheDiskArea) {
  const auto spec = spec_of("[specimen]\nn_grains = 0\nwidth_m = 0.010\nheight_m = 0.015\nr_min_m = 0.1e-3\nr_max_m = 0.2e-3\n", "2d");
  const double a = 0.1e-3, b = 0.2e-3;
  const double mean_r2 = (b * b * b - a * a * a) / (3 * (b - a));
  const double want = 0.84 * 0.010 * 0.015 / (M_PI * mean_r2);  // 5,731 disks
  EXPECT_EQ(spec.specimen.n_grains, std::lround(want));
  // The paper's specimen (40 x 60 mm, radii 0.20-0.26 mm) holds its 12,130 disks within 1%.
  const auto paper = spec_of("[specimen]\nn_grains = 0\n", "paper");
  EXPECT_NEAR(double(paper.specimen.n_grains), 12130.0, 0.01 * 12130);
}

// 3D: 0.62 of the box volume over the mean sphere volume <4/3 pi r^3>.
TEST(BiaxialSpec, ThreeDimensionalGrainCountFromTheBoxUsesTheSphereVolume) {
  const auto spec = spec_of("dimension = 3\n[specimen]\nn_grains = 0\n", "3d");
  const double a = 0.20e-3, b = 0.26e-3;
  const double mean_r3 = (std::pow(b, 4) - std::pow(a, 4)) / (4 * (b - a));
  EXPECT_EQ(spec.specimen.n_grains, std::lround(0.62 * 0.004 * 0.004 * 0.006 / (4.0 / 3.0 * M_PI * mean_r3)));
}
