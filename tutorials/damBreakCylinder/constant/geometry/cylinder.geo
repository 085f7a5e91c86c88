// A vertical circular cylinder, radius 0.03 m and 0.12 m high, on the floor of the damBreak
// tank at x = 0.35 m, centred across it. Allrun meshes it into cylinder.stl:
//     gmsh -2 -format stl constant/geometry/cylinder.geo -o constant/geometry/cylinder.stl
// so that the case reads a CAD part as a user's STL would come.
SetFactory("OpenCASCADE");
Cylinder(1) = {0.35, 0.073, 0, 0, 0, 0.12, 0.03};
Mesh.MeshSizeMax = 0.004;          // m: the chord stays within 0.0001 m of the circle
Mesh.MeshSizeFromCurvature = 48;   // elements per 2 pi of curvature
