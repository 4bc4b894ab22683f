// A 120 deg sector of an annulus about x (r 0.5 to 1, x 0 to 1), sides periodic under the
// turn by 2 pi / 3 about +x: the periodic constraint of cfd/mesh/passage_mesh.hpp without
// the blade. gmsh -3 -format msh41 sector.geo -o sector.msh
SetFactory("OpenCASCADE");
a = 2 * Pi / 3;
Point(1) = {0, 0.5 * Sin(a / 2), 0.5 * Cos(a / 2)};
Point(2) = {1, 0.5 * Sin(a / 2), 0.5 * Cos(a / 2)};
Point(3) = {1, Sin(a / 2), Cos(a / 2)};
Point(4) = {0, Sin(a / 2), Cos(a / 2)};
Line(1) = {1, 2}; Line(2) = {2, 3}; Line(3) = {3, 4}; Line(4) = {4, 1};
Curve Loop(1) = {1, 2, 3, 4};
Plane Surface(1) = {1};
v[] = Extrude {{1, 0, 0}, {0, 0, 0}, a} { Surface{1}; };
side_b[] = Surface In BoundingBox{-0.01, -1.01, 0.24, 1.01, -0.42, 1.01};
Periodic Surface{side_b[0]} = {1} Rotate {{1, 0, 0}, {0, 0, 0}, a};
all[] = Abs(Boundary{ Volume{v[1]}; });
inlet[] = Surface In BoundingBox{-0.01, -1.1, -1.1, 0.01, 1.1, 1.1};
outlet[] = Surface In BoundingBox{0.99, -1.1, -1.1, 1.01, 1.1, 1.1};
inner[] = Surface In BoundingBox{-0.01, -0.51, -0.51, 1.01, 0.51, 0.51};
outer[] = all[];
outer[] -= {1, side_b[], inlet[], outlet[], inner[]};
Physical Surface("side_a") = {1};
Physical Surface("side_b") = {side_b[]};
Physical Surface("inlet") = {inlet[]};
Physical Surface("outlet") = {outlet[]};
Physical Surface("inner") = {inner[]};
Physical Surface("outer") = {outer[]};
Physical Volume("fluid") = {v[1]};
Mesh.MeshSizeMax = 0.25;
