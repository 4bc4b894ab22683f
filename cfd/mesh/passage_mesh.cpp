#include "cfd/mesh/passage_mesh.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>
#include <vector>

namespace freerun::cfd {

namespace {
constexpr double pi = 3.14159265358979323846;
}

int passage_level_from_string(const std::string& s) {
  return s == "coarse" ? 0 : s == "medium" ? 1 : s == "fine" ? 2 : -1;
}

double passage_blade_size(const PropellerDefinition& p, const PassageMeshSpec& s) {
  const double c07 = BladeDistribution(p).at(0.7).chord_over_D * p.diameter;
  return s.size_scale * c07 / (8 * std::pow(std::sqrt(2.0), s.level));
}

std::string passage_geo(const PropellerDefinition& p, const PassageMeshSpec& s) {
  const double D = p.diameter, rh = p.hub_radius(), ro = s.outer_radius_over_D * D;
  const double xa = -s.upstream_over_D * D, xb = s.downstream_over_D * D;
  const double a = 2 * pi / p.blades, refine = std::pow(std::sqrt(2.0), s.level);
  const double hb = passage_blade_size(p, s), hf = s.size_scale * 0.25 * D / refine;
  const double eps = 1e-6 * D;
  std::ostringstream g;
  g << std::setprecision(12);
  g << "// freerun: one-blade passage of " << p.name << " (cfd/mesh/passage_mesh.hpp)\n"
    << "SetFactory(\"OpenCASCADE\");\n"
    << "General.AbortOnError = 1;\n"
    << "Mesh.MshFileVersion = 4.1;\n";
  // the blade: a loft through the generator's section rings, each ring a wire of two
  // splines, the back (leading to trailing edge) and the face (trailing edge, across a
  // blunt trailing edge's thickness, back to the leading edge), so that the loft's two faces
  // meet along the edges. One closed spline per ring carries the trailing edge inside the
  // curve and gmsh does not finish the loft's surface mesh; the blunt trailing edge as a
  // face of its own (a line per ring) meshes, but its tetrahedra at the tip reach 88 deg of
  // non-orthogonality (at most 77 deg as part of the face). The tip and root rings lie on
  // cylinders, so their caps are filling surfaces, and the blade solid is sewn from the
  // loft's faces and the caps (ThruSections' own caps are planar: it leaves them out, and
  // the solid open at the tip).
  const auto rings = blade_rings(p, s.rings, 0);
  std::string wires;
  std::vector<std::vector<int>> ring_curves;
  int pt = 1, cu = 1;
  for (std::size_t j = 0; j < rings.size(); ++j) {
    // ring (ring_points): LE at 0, the back, the TE at n (and n + 1 when blunt: 2n + 1 points), the face
    const int first = pt, m = static_cast<int>(rings[j].size()), n = m / 2;
    for (const auto& v : rings[j]) g << "Point(" << pt++ << ") = {" << v.x() << ", " << v.y() << ", " << v.z() << "};\n";
    std::vector<int> curves;
    g << "Spline(" << cu << ") = {";
    for (int q = 0; q <= n; ++q) g << (q ? ", " : "") << first + q;
    g << "};\n";
    curves.push_back(cu++);
    g << "Spline(" << cu << ") = {";
    for (int q = n; q < m; ++q) g << first + q << ", ";
    g << first << "};\n";
    curves.push_back(cu++);
    g << "Wire(" << j + 1 << ") = {";
    for (std::size_t q = 0; q < curves.size(); ++q) g << (q ? ", " : "") << curves[q];
    g << "};\n";
    wires += (j ? ", " : "") + std::to_string(j + 1);
    ring_curves.push_back(curves);
  }
  auto loop = [](const std::vector<int>& c) {
    std::string l;
    for (std::size_t q = 0; q < c.size(); ++q) l += (q ? ", " : "") + std::to_string(c[q]);
    return l;
  };
  g << "ThruSections(1) = {" << wires << "};\n"
    << "loft[] = Boundary{ Volume{1}; };\n"
    << "ctip = newll;\nCurve Loop(ctip) = {" << loop(ring_curves.back()) << "};\nstip = news;\nSurface(stip) = {ctip};\n"
    << "croot = newll;\nCurve Loop(croot) = {" << loop(ring_curves.front()) << "};\nsroot = news;\nSurface(sroot) = {croot};\n"
    << "Delete { Volume{1}; }\n"
    << "sblade = newsl;\nSurface Loop(sblade) = {loft[], stip, sroot} Using Sewing;\nVolume(1) = {sblade};\n"
    << "Delete { Surface{loft[], stip, sroot}; }\n";
  // the sector: the meridian rectangle at theta = +a/2 (y > 0), turned by a about +x (which
  // decreases theta, measured from +z toward +y) to theta = -a/2
  const double ca = std::cos(a / 2), sa = std::sin(a / 2);
  // new tags after the loft's own (newp, newc, newcl, news)
  g << "p0 = newp;\n";
  const double cx[4] = {xa, xb, xb, xa}, cr[4] = {rh, rh, ro, ro};
  for (int k = 0; k < 4; ++k) g << "Point(p0 + " << k << ") = {" << cx[k] << ", " << cr[k] * sa << ", " << cr[k] * ca << "};\n";
  g << "l0 = newc;\n";
  for (int k = 0; k < 4; ++k) g << "Line(l0 + " << k << ") = {p0 + " << k << ", p0 + " << (k + 1) % 4 << "};\n";
  g << "cl = newll;\nCurve Loop(cl) = {l0, l0 + 1, l0 + 2, l0 + 3};\n"
    << "ps = news;\nPlane Surface(ps) = {cl};\n"
    << "sector[] = Extrude {{1, 0, 0}, {0, 0, 0}, " << a << "} { Surface{ps}; };\n"
    << "fluid = BooleanDifference{ Volume{sector[1]}; Delete; }{ Volume{1}; Delete; };\n";
  // the boundaries by bounding boxes: each side lies on one side of the blade's plane
  // theta = 0 (the blade and every other surface cross it)
  auto box = [&](double x0, double y0, double z0, double x1, double y1, double z1) {
    std::ostringstream b;
    b << std::setprecision(12) << "Surface In BoundingBox{" << x0 - eps << ", " << y0 - eps << ", " << z0 - eps << ", " << x1 + eps
      << ", " << y1 + eps << ", " << z1 + eps << "}";
    return b.str();
  };
  const double zlo = std::min(rh * ca, ro * ca), big = ro + 1;
  g << "side_a[] = " << box(xa, rh * sa, zlo, xb, ro * sa, ro) << ";\n"
    << "side_b[] = " << box(xa, -ro * sa, zlo, xb, -rh * sa, ro) << ";\n"
    << "inlet[] = " << box(xa, -big, -big, xa, big, big) << ";\n"
    << "outlet[] = " << box(xb, -big, -big, xb, big, big) << ";\n"
    << "hub[] = " << box(xa, -rh, -rh, xb, rh, rh) << ";\n"
    << "blade[] = " << box(xa + eps * 10, -p.radius(), -p.radius(), xb - eps * 10, p.radius(), p.radius()) << ";\n"
    << "outer[] = Abs(Boundary{ Volume{fluid}; });\n"
    << "outer[] -= {side_a[], side_b[], inlet[], outlet[], hub[], blade[]};\n"
    << "If (#side_a[] != 1 || #side_b[] != 1 || #outer[] != 1 || #blade[] < 1)\n"
    << "  Error(\"passage: sides %g %g, outer %g, blade %g surfaces (expected 1, 1, 1, >= 1)\", #side_a[], #side_b[], #outer[], "
       "#blade[]);\n"
    << "  Abort;\n"
    << "EndIf\n"
    << "Periodic Surface{side_b[0]} = {side_a[0]} Rotate {{1, 0, 0}, {0, 0, 0}, " << a << "};\n"
    << "Physical Surface(\"inlet\") = {inlet[]};\n"
    << "Physical Surface(\"outlet\") = {outlet[]};\n"
    << "Physical Surface(\"outer\") = {outer[]};\n"
    << "Physical Surface(\"hub\") = {hub[]};\n"
    << "Physical Surface(\"blade\") = {blade[]};\n"
    << "Physical Surface(\"side_a\") = {side_a[]};\n"
    << "Physical Surface(\"side_b\") = {side_b[]};\n"
    << "Physical Volume(\"fluid\") = {fluid};\n";
  // sizes: h_b on the blade, growing with the distance to h_f
  // (a box about the blade row: Debian's gmsh lacks the ANN library that its Distance field needs)
  g << "Field[2] = Box;\nField[2].VIn = " << hb << ";\nField[2].VOut = " << hf << ";\nField[2].XMin = " << -0.2 * D
    << ";\nField[2].XMax = " << 0.2 * D << ";\nField[2].YMin = " << -1.05 * p.radius() << ";\nField[2].YMax = " << 1.05 * p.radius()
    << ";\nField[2].ZMin = " << 0 << ";\nField[2].ZMax = " << 1.05 * p.radius() << ";\nField[2].Thickness = " << 0.6 * D << ";\n"
    << "Background Field = 2;\n"
    << "Mesh.MeshSizeExtendFromBoundary = 0;\nMesh.MeshSizeFromPoints = 0;\n"
    << "Mesh.MeshSizeFromCurvature = 12;\nMesh.MeshSizeMin = " << 0.05 * hb << ";\nMesh.MeshSizeMax = " << hf << ";\n"
    << "Mesh.Algorithm3D = 1;\nMesh.Optimize = 1;\n";
  return g.str();
}

}  // namespace freerun::cfd
