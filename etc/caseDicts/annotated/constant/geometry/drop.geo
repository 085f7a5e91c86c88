// A sphere of water, radius 0.03 m, falling into the tank of the annotated particleGenDict.
SetFactory("OpenCASCADE");
// drop.stl is made from this file with
//     gmsh -2 -format stl -setnumber Mesh.MeshSizeMax 0.03 -setnumber Mesh.MeshSizeMin 0.02 \
//          -setnumber Mesh.MeshSizeFromCurvature 0 -setnumber Mesh.MeshSizeExtendFromBoundary 0 \
//          drop.geo -o drop.stl
Sphere(1) = {0.45, 0.073, 0.4, 0.03};
