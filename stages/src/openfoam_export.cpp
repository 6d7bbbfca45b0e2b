// The OpenFOAM case writer (openfoam_export.hpp).
#include "sedrock/stages/openfoam_export.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "sedrock/dem/atomic_file.hpp"
#include "sedrock/voxel/errors.hpp"

namespace sedrock::app {

namespace fs = std::filesystem;

namespace {

const char* const kAxis[3] = {"x", "y", "z"};

std::string header(const std::string& cls, const std::string& object, const std::string& location = "") {
  std::ostringstream s;
  s << "FoamFile\n{\n    version     2.0;\n    format      ascii;\n    class       " << cls << ";\n";
  if (!location.empty()) s << "    location    \"" << location << "\";\n";
  s << "    object      " << object << ";\n}\n// written by sedrock-flow --export-openfoam\n\n";
  return s.str();
}

void write(const fs::path& p, const std::string& text) {
  fs::create_directories(p.parent_path());
  dem::write_file_atomic(p.string(), text);
}

/// The case's corners in µm (the sample plus its reservoirs) and its cells per axis.
struct CaseBox {
  std::array<double, 3> lo, hi;
  std::array<std::int64_t, 3> d;
  double h_um;
};

/// system/blockMeshDict: one hex block at voxel resolution; inlet, outlet and walls patches.
void write_block_mesh(const fs::path& dir, const CaseBox& b, int axis) {
  const auto& lo = b.lo;
  const auto& hi = b.hi;
  const auto& d = b.d;
  std::ostringstream bm;
  bm.precision(12);
  bm << header("dictionary", "blockMeshDict") << "convertToMeters 1e-6;  // vertices in micrometres\n\nvertices\n(\n";
  for (int k = 0; k < 2; ++k)
    for (int j = 0; j < 2; ++j)
      for (int i = 0; i < 2; ++i) {
        const int ii = (j == 0) ? i : 1 - i;  // OpenFOAM's hex vertex order: 0 1 2 3 round the bottom
        bm << "    (" << (ii ? hi[0] : lo[0]) << " " << (j ? hi[1] : lo[1]) << " " << (k ? hi[2] : lo[2]) << ")\n";
      }
  bm << ");\n\nblocks\n(\n    hex (0 1 2 3 4 5 6 7) (" << d[0] << " " << d[1] << " " << d[2]
     << ") simpleGrading (1 1 1)\n);\n\nedges ();\n\n";
  // Faces of the hex by axis side: x-: (0 4 7 3), x+: (1 2 6 5), y-: (0 1 5 4), y+: (3 7 6 2),
  // z-: (0 3 2 1), z+: (4 5 6 7).
  const char* faces[3][2] = {{"(0 4 7 3)", "(1 2 6 5)"}, {"(0 1 5 4)", "(3 7 6 2)"}, {"(0 3 2 1)", "(4 5 6 7)"}};
  bm << "boundary\n(\n    inlet\n    {\n        type patch;\n        faces (" << faces[axis][0]
     << ");\n    }\n    outlet\n    {\n        type patch;\n        faces (" << faces[axis][1]
     << ");\n    }\n    walls\n    {\n        type wall;\n        faces (";
  for (int a = 0; a < 3; ++a)
    if (a != axis) bm << faces[a][0] << " " << faces[a][1] << " ";
  bm << ");\n    }\n);\n\nmergePatchPairs ();\n";
  write(dir / "system/blockMeshDict", bm.str());
}

/// system/topoSetDict: the reservoir layers next to the sample's faces, for the mean pressures.
void write_topo_set(const fs::path& dir, const CaseBox& b, int axis, int layers) {
  const auto& lo = b.lo;
  const auto& hi = b.hi;
  const double h_um = b.h_um;
  std::array<double, 3> in_lo = lo, in_hi = hi, out_lo = lo, out_hi = hi;
  in_lo[axis] = lo[axis] + (layers - 1) * h_um;
  in_hi[axis] = lo[axis] + layers * h_um;
  out_lo[axis] = hi[axis] - layers * h_um;
  out_hi[axis] = hi[axis] - (layers - 1) * h_um;
  auto box = [](const std::array<double, 3>& a, const std::array<double, 3>& b) {
    std::ostringstream s;
    s.precision(12);
    // The box spans one layer of cell centres (half a voxel inside its faces); in metres.
    s << "(" << a[0] * 1e-6 << " " << a[1] * 1e-6 << " " << a[2] * 1e-6 << ") (" << b[0] * 1e-6 << " " << b[1] * 1e-6
      << " " << b[2] * 1e-6 << ")";
    return s.str();
  };
  std::ostringstream ts;
  ts << header("dictionary", "topoSetDict") << "actions\n(\n";
  for (const auto& [name, a, b] : {std::tuple{"inlet_layer", in_lo, in_hi}, std::tuple{"outlet_layer", out_lo, out_hi}}) {
    ts << "    { name " << name << "; type cellSet; action new; source boxToCell; box " << box(a, b) << "; }\n"
       << "    { name " << name << "; type cellZoneSet; action new; source setToCellZone; set " << name << "; }\n";
  }
  ts << ");\n";
  write(dir / "system/topoSetDict", ts.str());
}

/// system/controlDict, with the outlet and inlet fluxes and the layers' mean pressures logged.
void write_control_dict(const fs::path& dir) {
  std::ostringstream cd;
  cd << header("dictionary", "controlDict")
     << "application     simpleFoam;\nstartFrom       latestTime;\nstartTime       0;\nstopAt          endTime;\n"
        "endTime         20000;\ndeltaT          1;\nwriteControl    timeStep;\nwriteInterval   5000;\n"
        "purgeWrite      1;\nwriteFormat     binary;\nwritePrecision  12;\nwriteCompression off;\ntimeFormat      general;\n"
        "timePrecision   8;\nrunTimeModifiable false;\n\nfunctions\n{\n";
  for (const char* patch : {"inlet", "outlet"})
    cd << "    flux_" << patch << "\n    {\n        type surfaceFieldValue;\n        libs (\"libfieldFunctionObjects.so\");\n"
       << "        regionType patch;\n        name " << patch << ";\n        operation sum;\n        fields (phi);\n"
       << "        writeFields false;\n        writeControl timeStep;\n        writeInterval 1;\n        log false;\n    }\n";
  for (const char* zone : {"inlet_layer", "outlet_layer"})
    cd << "    p_" << zone << "\n    {\n        type volFieldValue;\n        libs (\"libfieldFunctionObjects.so\");\n"
       << "        regionType cellZone;\n        name " << zone << ";\n        operation volAverage;\n        fields (p);\n"
       << "        writeFields false;\n        writeControl timeStep;\n        writeInterval 1;\n        log false;\n    }\n";
  cd << "}\n";
  write(dir / "system/controlDict", cd.str());
}

/// system/fvSchemes, fvSolution and decomposeParDict.
void write_solver_dicts(const fs::path& dir, int axis) {
  write(dir / "system/fvSchemes",
        header("dictionary", "fvSchemes") +
            "ddtSchemes { default steadyState; }\ngradSchemes { default Gauss linear; }\n"
            "divSchemes\n{\n    default none;\n    div(phi,U) bounded Gauss linear;\n"
            "    div((nuEff*dev2(T(grad(U))))) Gauss linear;\n}\n"
            "laplacianSchemes { default Gauss linear corrected; }\ninterpolationSchemes { default linear; }\n"
            "snGradSchemes { default corrected; }\n");
  write(dir / "system/fvSolution",
        header("dictionary", "fvSolution") +
            "solvers\n{\n    p\n    {\n        solver GAMG;\n        smoother GaussSeidel;\n        tolerance 1e-10;\n"
            "        relTol 0.05;\n    }\n    U\n    {\n        solver smoothSolver;\n        smoother symGaussSeidel;\n"
            "        tolerance 1e-12;\n        relTol 0.1;\n    }\n}\n\n"
            "SIMPLE\n{\n    nNonOrthogonalCorrectors 0;\n    consistent yes;\n    residualControl\n    {\n"
            "        p 1e-6;\n        U 1e-7;\n    }\n}\n\n"
            "relaxationFactors\n{\n    equations\n    {\n        U 0.9;\n    }\n}\n");
  // Debian's OpenFOAM is built without scotch (its scotch method is a stub): slabs along the
  // flow axis by the `simple` method; Allrun sets the count.
  std::string slabs = axis == 0 ? "(2 1 1)" : axis == 1 ? "(1 2 1)" : "(1 1 2)";
  write(dir / "system/decomposeParDict",
        header("dictionary", "decomposeParDict") + "numberOfSubdomains 2;\nmethod simple;\nsimpleCoeffs\n{\n    n " +
            slabs + ";\n    delta 0.001;\n}\n");
}

/// constant/ (Newtonian, laminar) and the initial fields p and U.
void write_fields(const fs::path& dir, double nu_m2_s, double dp_kinematic) {
  std::ostringstream tp;
  tp.precision(12);
  tp << header("dictionary", "transportProperties") << "transportModel Newtonian;\nnu " << nu_m2_s << ";\n";
  write(dir / "constant/transportProperties", tp.str());
  write(dir / "constant/turbulenceProperties", header("dictionary", "turbulenceProperties") + "simulationType laminar;\n");
  std::ostringstream p0;
  p0.precision(12);
  p0 << header("volScalarField", "p", "0") << "dimensions [0 2 -2 0 0 0 0];\ninternalField uniform 0;\n\n"
     << "boundaryField\n{\n    inlet { type fixedValue; value uniform " << dp_kinematic << "; }\n"
     << "    outlet { type fixedValue; value uniform 0; }\n    walls { type zeroGradient; }\n}\n";
  write(dir / "sedrock/0.orig/p", p0.str());
  write(dir / "sedrock/0.orig/U",
        header("volVectorField", "U", "0") +
            "dimensions [0 1 -1 0 0 0 0];\ninternalField uniform (0 0 0);\n\nboundaryField\n{\n"
            "    inlet { type zeroGradient; }\n    outlet { type zeroGradient; }\n    walls { type noSlip; }\n}\n");
}

/// permeability.py: k from simpleFoam's last iteration.
void write_permeability_script(const fs::path& dir, const voxel::PoreGraph& g, const voxel::LabelVolume& v, double nu_m2_s,
                               double dp_kinematic) {
  // The sample's length and cross-section, for k.
  const double length_m = g.sample_length * v.lattice.voxel_m;
  const double area_m2 = double(v.lattice.count()) / double(g.sample_length) * v.lattice.voxel_m * v.lattice.voxel_m;
  std::ostringstream py;
  py.precision(12);
  py << "#!/usr/bin/env python3\n"
        "# k of this case from simpleFoam's last iteration: the flux through the outlet and the mean\n"
        "# pressures of the reservoir layers next to the sample (as sedrock-flow measures them), and\n"
        "# from the patch pressures over the sample's length. Written by sedrock-flow --export-openfoam.\n"
        "import glob, json, os, sys\n"
        "here = os.path.dirname(os.path.abspath(__file__))\n"
        "def last(name):\n"
        "    files = sorted(glob.glob(os.path.join(here, 'postProcessing', name, '*', '*.dat')))\n"
        "    if not files: sys.exit('no postProcessing/' + name + ': run simpleFoam first')\n"
        "    rows = [l.split() for l in open(files[-1]) if l.strip() and not l.startswith('#')]\n"
        "    return int(float(rows[-1][0])), float(rows[-1][1])\n"
     << "nu, L, A, dp_patch = " << nu_m2_s << ", " << length_m << ", " << area_m2 << ", " << dp_kinematic << "\n"
     << "it, q_out = last('flux_outlet')\n"
        "_, q_in = last('flux_inlet')\n"
        "_, p_in = last('p_inlet_layer')\n"
        "_, p_out = last('p_outlet_layer')\n"
        "Q = 0.5 * (abs(q_in) + abs(q_out))\n"
        "k_layers = nu * Q * L / (A * (p_in - p_out))\n"
        "k_patches = nu * Q * L / (A * dp_patch)\n"
        "log = open(os.path.join(here, 'log.simpleFoam')).read() if os.path.exists(os.path.join(here, 'log.simpleFoam')) else ''\n"
        "result = {'iterations': it, 'permeability_m2': k_layers, 'permeability_m2_patch_pressures': k_patches,\n"
        "          'flux_m3_per_s': Q, 'flux_imbalance': abs(abs(q_in) - abs(q_out)) / Q,\n"
        "          'converged': 'SIMPLE solution converged' in log,\n"
        "          'reynolds_number': Q / A * k_layers ** 0.5 / nu}\n"
        "json.dump(result, open(os.path.join(here, 'permeability.json'), 'w'), indent=2)\n"
        "print(json.dumps(result, indent=2))\n";
  write(dir / "permeability.py", py.str());
}

/// Allrun [NP]: mesh, subset to the fluid cells, decompose, solve, measure.
void write_allrun(const fs::path& dir, int axis) {
  const std::string allrun =
      "#!/bin/sh\n"
      "# Mesh and solve this case with Debian's OpenFOAM: ./Allrun [NP] (NP ranks: decomposePar + mpirun).\n"
      "# Needs OpenFOAM's environment: . /usr/share/openfoam/etc/bashrc (or openfoam's own).\n"
      "set -e\ncd \"$(dirname \"$0\")\"\nNP=${1:-1}\n"
      "blockMesh > log.blockMesh 2>&1\n"
      "mkdir -p constant/polyMesh/sets && cp sedrock/fluid constant/polyMesh/sets/fluid\n"
      "subsetMesh fluid -patch walls -overwrite > log.subsetMesh 2>&1\n"
      "rm -rf 0 && cp -r sedrock/0.orig 0\n"
      "topoSet > log.topoSet 2>&1\n"
      "if [ \"$NP\" -gt 1 ]; then\n"
      "  foamDictionary -entry numberOfSubdomains -set \"$NP\" system/decomposeParDict > /dev/null\n"
      "  foamDictionary -entry simpleCoeffs/n -set \"" + std::string(axis == 0 ? "($NP 1 1)" : axis == 1 ? "(1 $NP 1)" : "(1 1 $NP)") +
      "\" system/decomposeParDict > /dev/null\n"
      "  decomposePar -force > log.decomposePar 2>&1\n"
      "  mpirun --allow-run-as-root -np \"$NP\" simpleFoam -parallel > log.simpleFoam 2>&1\n"
      "else\n"
      "  simpleFoam > log.simpleFoam 2>&1\n"
      "fi\n"
      "python3 permeability.py\n";
  write(dir / "Allrun", allrun);
  fs::permissions(dir / "Allrun", fs::perms::owner_exec | fs::perms::group_exec | fs::perms::others_exec,
                  fs::perm_options::add);
}

/// One case: the sample along `axis` between reservoirs of `layers` voxel layers.
Json write_case(const voxel::LabelVolume& v, int axis, int layers, const fs::path& dir, double nu_m2_s,
                double dp_kinematic) {
  voxel::TransportBoundaries sealed;  // lateral faces as walls: what the case can express
  sealed.reservoir_layers = layers;
  const voxel::PoreGraph g = voxel::build_pore_graph(v, axis, sealed, layers);
  if (!g.percolates)
    throw voxel::InputError(std::string("export-openfoam: no connected pore path along ") + kAxis[axis] +
                            ": simpleFoam would have no flow to solve");
  const double h_um = v.lattice.voxel_m * 1e6;
  const auto& d = g.dims;  // the sample plus the reservoirs
  // Lower corner of the domain in µm: the sample's origin, moved back by the inlet reservoir.
  std::array<double, 3> lo{v.lattice.origin_m[0] * 1e6, v.lattice.origin_m[1] * 1e6, v.lattice.origin_m[2] * 1e6};
  lo[axis] -= layers * h_um;
  std::array<double, 3> hi{lo[0] + d[0] * h_um, lo[1] + d[1] * h_um, lo[2] + d[2] * h_um};
  const CaseBox box_um{lo, hi, {d[0], d[1], d[2]}, h_um};
  write_block_mesh(dir, box_um, axis);
  // The fluid cells: blockMesh numbers the cells of one block x fastest.
  std::ostringstream set;
  set << header("cellSet", "fluid", "constant/polyMesh/sets") << g.node_count() << "\n(\n";
  for (std::int64_t n = 0; n < g.node_count(); ++n) {
    const auto& c = g.coords[n];
    set << (std::int64_t(c[2]) * d[1] + c[1]) * d[0] + c[0] << "\n";
  }
  set << ")\n";
  write(dir / "sedrock/fluid", set.str());
  write_topo_set(dir, box_um, axis, layers);
  write_control_dict(dir);
  write_solver_dicts(dir, axis);
  write_fields(dir, nu_m2_s, dp_kinematic);
  write_permeability_script(dir, g, v, nu_m2_s, dp_kinematic);
  write_allrun(dir, axis);
  std::int64_t sample_cells = 0;
  for (std::int64_t n = 0; n < g.node_count(); ++n) sample_cells += (g.sample_coordinate(n) >= 0 && g.sample_coordinate(n) < g.sample_length);
  return Json{{"folder", dir.string()},
              {"axis", kAxis[axis]},
              {"cells", g.node_count()},
              {"sample_cells", sample_cells},
              {"block_cells", {d[0], d[1], d[2]}},
              {"reservoir_layers", layers},
              {"kinematic_viscosity_m2_s", nu_m2_s},
              {"pressure_drop_kinematic_m2_s2", dp_kinematic}};
}

}  // namespace

Json export_openfoam_case(const voxel::LabelVolume& v, const FlowOptions& o, const voxel::TransportBoundaries& b,
                          const Json& k_estimate_m2) {
  Json cases = Json::array();
  const double nu = o.viscosity_pa_s / o.density_kg_m3;  // kinematic
  for (int axis : o.axes) {
    const fs::path dir = o.axes.size() == 1 ? fs::path(o.export_openfoam) : fs::path(o.export_openfoam) / kAxis[axis];
    // Re = q √k / ν ≈ 1e-3 with q = k Δp / (ν L): Δp = 1e-3 ν² L / k^1.5 (kinematic pressure).
    double k = k_estimate_m2.contains(kAxis[axis]) ? k_estimate_m2[kAxis[axis]].get<double>() : 0.0;
    if (!(k > 0)) k = 1e-3 * v.lattice.voxel_m * v.lattice.voxel_m;
    const double L = v.lattice.dims[axis] * v.lattice.voxel_m;
    const double dp = 1e-3 * nu * nu * L / std::pow(k, 1.5);
    Json c = write_case(v, axis, b.reservoir_layers, dir, nu, dp);
    bool lateral_periodic = false;
    for (int a = 0; a < 3; ++a) lateral_periodic = lateral_periodic || (a != axis && (b.lateral_periodic[a] || b.periodic));
    c["lateral_faces"] = lateral_periodic ? "walls (the sample's periodic faces are exported as walls)" : "walls";
    cases.push_back(c);
  }
  return cases;
}

}  // namespace sedrock::app
