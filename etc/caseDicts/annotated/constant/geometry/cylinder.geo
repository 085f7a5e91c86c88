// A vertical cylinder, radius 0.03 m, 0.12 m high, on the tank floor: the obstacle of the
// annotated particleGenDict (as in tutorials/damBreakCylinder, meshed coarser).
// cylinder.stl is made from this file with
//     gmsh -2 -format stl -setnumber Mesh.MeshSizeMax 0.03 -setnumber Mesh.MeshSizeMin 0.02 \
//          -setnumber Mesh.MeshSizeFromCurvature 0 -setnumber Mesh.MeshSizeExtendFromBoundary 0 \
//          cylinder.geo -o cylinder.stl
SetFactory("OpenCASCADE");
Cylinder(1) = {0.35, 0.073, 0, 0, 0, 0.12, 0.03};
