// Writes a synthetic compacted-like pack (synthetic_pack.hpp) as pack.csv: the spheres of the
// periodic cube plus their images within the margin, `# box` = the margin box.
// usage: voxel_make_synthetic_pack OUT.csv [count=250] [solid_nominal=0.714] [seed=7] [margin_m=0.8e-3]
#include <cstdio>
#include <cstdlib>
#include <fstream>

#include "synthetic_pack.hpp"

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: %s OUT.csv [count] [solid_nominal] [seed] [margin_m]\n", argv[0]);
    return 2;
  }
  const int count = argc > 2 ? std::atoi(argv[2]) : 250;
  const double eta = argc > 3 ? std::atof(argv[3]) : 0.714;
  const unsigned long seed = argc > 4 ? std::strtoul(argv[4], nullptr, 10) : 7;
  const double margin = argc > 5 ? std::atof(argv[5]) : 0.8e-3;
  const auto pack = sedrock::voxel::testing::make_compressed_pack(count, 0.07e-3, 0.13e-3, eta, seed, margin);
  std::ofstream out(argv[1]);
  out.precision(17);
  out << "# synthetic over-compressed random pack: " << count << " grains R~U[0.07,0.13] mm, nominal solid "
      << eta << ", seed " << seed << "; periodic cube [0," << pack.side_m << "] m with images\n";
  out << "# box " << pack.domain.lo_m[0] << " " << pack.domain.hi_m[0] << " " << pack.domain.lo_m[1] << " "
      << pack.domain.hi_m[1] << " " << pack.domain.lo_m[2] << " " << pack.domain.hi_m[2] << "\n";
  out << "# side_m " << pack.side_m << "\n";
  out << "id,x,y,z,r\n";
  for (std::size_t i = 0; i < pack.spheres.size(); ++i) {
    const auto& s = pack.spheres[i];
    out << i << "," << s.centre_m[0] << "," << s.centre_m[1] << "," << s.centre_m[2] << "," << s.radius_m << "\n";
  }
  std::printf("%.17g\n", pack.side_m);
  return out ? 0 : 1;
}
