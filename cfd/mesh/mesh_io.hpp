#pragma once
// Mesh files: OpenFOAM polyMesh (ASCII; points, faces, owner, neighbour, boundary) read
// and write, gmsh .msh 4.1 ASCII read (tetrahedra, hexahedra, prisms, pyramids; boundary
// patches from the physical groups of the surface elements), and VTK legacy output of
// the mesh with cell fields (hexahedra as VTK_HEXAHEDRON, other cells as VTK_POLYHEDRON)
// for ParaView. Readers validate the mesh (mesh.hpp check_mesh) and throw InputError
// naming the file.
#include <map>
#include <string>
#include <vector>

#include "cfd/mesh/mesh.hpp"

namespace freerun::cfd {

/// Write `dir`/points, faces, owner, neighbour, boundary (creates the directory).
void write_polymesh(const Mesh& mesh, const std::string& dir);
/// Read a polyMesh directory (the one holding `points`, e.g. case/constant/polyMesh).
Mesh read_polymesh(const std::string& dir);
/// Read a gmsh .msh version 4 ASCII file.
Mesh read_gmsh(const std::string& file);

struct VtkCellField {
  std::string name;
  int components = 1;          ///< 1 or 3
  std::vector<double> values;  ///< n_cells * components
};
/// Legacy-VTK unstructured grid of the mesh with cell data.
void write_vtk(const Mesh& mesh, const std::string& file, const std::vector<VtkCellField>& fields);
/// Boundary patch surfaces as polygons with face data (one value per face of the patches).
void write_vtk_patches(const Mesh& mesh, const std::string& file, const std::vector<int>& patches,
                       const std::vector<VtkCellField>& face_fields);

}  // namespace freerun::cfd
