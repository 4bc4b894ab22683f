#pragma once
// Distances to the walls of a mesh, and the point-triangle query they rest on.

#include <vector>

#include "cfd/mesh/mesh.hpp"

namespace freerun::cfd {

/// Closest point of triangle abc to p (Ericson 2005, Real-Time Collision Detection, 5.1.5).
Vec3 closest_on_triangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c);

/// Distance of every cell centre to the nearest wall face (patches of kind wall): the normal
/// distance to the plane of the face whose centre is nearest (at most the centre distance).
/// Beyond the edge of a wall (ahead of a plate's leading edge) this is the distance to the
/// wall's plane extended, not to the wall.
std::vector<double> wall_distance(const Mesh& m);
/// Distance of every cell centre to the nearest point of the wall surface (wall faces as fans
/// of triangles about their centres): wall_distance where the wall's normal through the centre
/// meets a wall face, the distance to the wall's edge beyond it.
std::vector<double> wall_surface_distance(const Mesh& m);

}  // namespace freerun::cfd
