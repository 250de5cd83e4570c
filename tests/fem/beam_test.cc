// The notched beam in three-point bending (Mesh/Type = notched beam): its elastic stiffness
// against Timoshenko's beam, and its crack band under crack-mouth-opening control with Mazars'
// tension-driven damage: the same dissipation on two meshes, half of it on the finer mesh
// without the band.
#include "fem/solid.h"
#include "helpers.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace fe2dem::fem;
using fe2dem::fem::testing::columns;

namespace
{
  // Span = Length (the end faces held in y: simply supported, the reactions spread over the
  // depth), the load patch (9) pushed down and held in x (it stays on the symmetry plane).
  std::string beam(double length, double depth, double cell, double notch_depth, double notch_width,
                   const std::string &material)
  {
    return "set Dimension = 2\nsubsection Mesh\n set Type = notched beam\n set Length = " +
           std::to_string(length) + "\n set Width = " + std::to_string(depth) +
           "\n set Coarse cell size = " + std::to_string(cell) +
           "\n set Notch depth = " + std::to_string(notch_depth) +
           "\n set Notch width = " + std::to_string(notch_width) +
           "\n set Load width = " + std::to_string(notch_width) +
           "\nend\nsubsection Boundary conditions\n"
           " set Displacement = 0: y: 0; 1: y: 0; 9: x: 0; 9: y: 0 0, 1 -1e-3\nend\n" +
           material + "subsection Linear solver\n set Type = direct\nend\n";
  }

  double load(const std::map<std::string, std::vector<double>> &curve)
  {
    return -curve.at("F9_y").back();
  }
} // namespace

TEST(NotchedBeam, ElasticStiffnessWithoutTheNotchIsTimoshenkos)
{
  // A slender beam (span 8 depths) pushed down by 1e-4 at the centre, E = 1e9, nu = 0.25, plane
  // strain. The notch's own compliance grows as its depth squared (LEFM, shallow notches: the
  // stress intensity is ~ sqrt(a)), so two depths give the beam's without it: C0 = C1 - (C2 -
  // C1) / 3 for a2 = 2 a1.
  const double S = 1.6, W = 0.2, E = 1e9, nu = 0.25, u = 1e-4;
  const std::string elastic = "subsection Material\n set Model = elastic\n set Young's modulus "
                              "= 1e9\n set Poisson's ratio = 0.25\nend\nsubsection Mesh\n set "
                              "Global refinements = 1\nend\nsubsection Load stepping\n set End "
                              "time = 0.1\n set Initial step = 0.1\nend\n";
  double compliance[2];
  for (const unsigned int k : {0u, 1u})
  {
    const auto parameters = fe2dem::fem::testing::job(
        beam(S, W, 0.0125, 0.0125 * (k + 1), 0.025, elastic), std::to_string(k));
    Solid<2> solid(parameters, MPI_COMM_WORLD, fe2dem::fem::testing::quiet());
    ASSERT_TRUE(solid.run().completed);
    const auto curve = columns(parameters.output.directory + "/curve.csv");
    const double P = load(curve);
    // equilibrium, and the supports share the load equally (the beam is symmetric)
    EXPECT_NEAR(curve.at("F0_y").back() + curve.at("F1_y").back(), P, 1e-9 * P);
    EXPECT_NEAR(curve.at("F0_y").back(), curve.at("F1_y").back(), 1e-9 * P);
    compliance[k] = u / P;
  }
  const double without_notch = compliance[0] - (compliance[1] - compliance[0]) / 3;
  // Timoshenko: bending P S^3 / (48 E' I) and shear P S / (4 kappa G A), E' = E / (1 - nu^2)
  const double E_plane = E / (1 - nu * nu), G = E / (2 * (1 + nu)), I = W * W * W / 12;
  const double timoshenko = S * S * S / (48 * E_plane * I) + S / (4 * 5.0 / 6.0 * G * W);
  // within 1 %: measured 0.5 % stiffer (0.3 % at one more refinement: the Q1 discretisation),
  // where the shallower notch alone leaves the beam 1.2 % softer
  EXPECT_NEAR(without_notch / timoshenko, 1.0, 0.01);
}

TEST(NotchedBeam, TheCrackBandDissipatesTheSameOnTwoMeshesUnderCrackMouthOpeningControl)
{
  // Span 0.825 (h = 0.025) or 0.8125 (h = 0.0125: the notch one cell wide on both), depth 0.2,
  // notch 0.05: the crack runs from the notch tip up the one column of cells above it (a load
  // patch one cell wide: a wider rigid patch turns it into a Y towards the patch's corners).
  // Mazars' equivalent strain: with the energy norm the compressed cells under the patch would
  // crush instead (and Newton stall between the two). The mouth's opening rises to 3e-3; the
  // force is then 6 % and 12 % of the peak (the compressed hinge above the crack does not break).
  auto dissipated = [](double cell, double band, double softening)
  {
    const std::string law =
        "subsection Material\n set Model = damage\n set Young's modulus = 1e9\n"
        " set Poisson's ratio = 0.2\n subsection Damage\n  set Equivalent strain = Mazars\n"
        "  set Threshold strain = 2.5e-4\n  set Peak strain = 3e-4\n  set Softening strain = " +
        std::to_string(softening) + "\n  set Crack band length = " + std::to_string(band) +
        "\n  set Maximum damage = 0.9999\n end\nend\n"
        "subsection Path following\n set Control = opening\n set Opening points = 0.4, 0; " +
        std::to_string(0.4 + cell) +
        ", 0\n set Opening = 0 0, 1 3e-3\nend\n"
        "subsection Load stepping\n set Initial step = 0.01\n set Maximum step = 0.01\n"
        " set Minimum step = 1e-5\nend\n";
    const auto parameters =
        fe2dem::fem::testing::job(beam(0.8 + cell, 0.2, cell, 0.05, cell, law),
                                  std::to_string(cell) + "_" + std::to_string(band));
    Solid<2> solid(parameters, MPI_COMM_WORLD, fe2dem::fem::testing::quiet());
    EXPECT_TRUE(solid.run().completed);
    // the work of the load less the elastic energy left (secant unloading), as for the bar
    const auto curve = columns(parameters.output.directory + "/curve.csv");
    const auto &v = curve.at("u9_y"), &f = curve.at("F9_y");
    double work = 0;
    for (std::size_t i = 1; i < v.size(); ++i)
      work += 0.5 * (f[i] + f[i - 1]) * (v[i] - v[i - 1]);
    return work - 0.5 * f.back() * v.back();
  };
  // crack band l = 0.0125 (ks = 5e-3 l / h): 2.73 and 2.62 J/m measured
  const double coarse = dissipated(0.025, 0.0125, 5e-3), fine = dissipated(0.0125, 0.0125, 5e-3);
  EXPECT_NEAR(fine / coarse, 1.0, 0.05);
  // without it (ks = 2.5e-3, the coarse mesh's share): the finer mesh dissipates half
  const double unregularised = dissipated(0.0125, 0.0, 2.5e-3);
  EXPECT_NEAR(unregularised / coarse, 0.5, 0.05);
}
