// sedrock-biaxial's files: stress_strain.csv, cracks.csv, specimen.csv, bonds.csv, VTK snapshots
// with bonds, and the pictures of Figs. 15-17 (stress-strain, crack maps, the shear band).
#pragma once
#include <optional>
#include <string>
#include <vector>

#include "sedrock/analysis/crack_clusters.hpp"
#include "sedrock/dem/compression_test.hpp"
#include "sedrock/dem/pack.hpp"
#include "sedrock/dem/system.hpp"

namespace sedrock::app {

/// The specimen's box from the wall positions (m).
dem::Box box_from_walls(const dem::System& sys);

void write_stress_strain_csv(const std::string& path, const std::vector<dem::StressStrainSample>& samples);
/// bonds.csv: bond,grain_a,grain_b,normal_strength_pa,shear_strength_pa,area_m2,state,break_step.
void write_bonds_csv(const std::string& path, const dem::System& sys);
/// cracks.csv through dem::write_cracks_csv; the box is `box0` (the specimen at the start of
/// loading) widened to hold every crack if the specimen dilated past it.
void write_cracks(const std::string& path, const dem::CompressionTest& test, const dem::Box& box0, int dimension);
/// VTK snapshot of grains and bonds (state per bond).
void write_snapshot(const std::string& path, const dem::System& sys, const dem::Box& box);

/// stress_strain.png: σ1, σ3, q (MPa) and the broken-bond percentage against ε1 (%).
void plot_stress_strain(const std::string& path, const dem::CompressionTest& test, double strain_at_peak);
/// A crack map (Fig. 17): the cracks with ε1 <= `strain` as segments, tension red, shear blue.
void plot_crack_map(const std::string& path, const dem::CompressionTest& test, const dem::Box& box, double strain,
                    const std::string& title);
/// The coalescence of the cracks (Fig. 17 text): the largest cluster of cracks sharing a grain
/// against the broken fraction, beside the median and largest of the random-bond draws, the onset marked.
void plot_crack_clusters(const std::string& path, const std::vector<analysis::ClusterPoint>& curve,
                         std::optional<std::size_t> onset);
/// The specimen (Fig. 13) at the start of loading: disks grey, each intact bond a black line
/// between the two centres; title with the counts, legend and scale bar (2D).
void plot_specimen(const std::string& path, const dem::System& sys, const dem::Box& box);
/// The shear band (Fig. 16): each grain coloured by its non-affine displacement over the loading
/// (`start` at the start of loading, `end` now), post-peak cracks on top.
void plot_shear_band(const std::string& path, const dem::Pack& start, const dem::Pack& end, const dem::Box& box0,
                     const dem::Box& box1, const dem::CompressionTest& test, double strain_at_peak);

}  // namespace sedrock::app
