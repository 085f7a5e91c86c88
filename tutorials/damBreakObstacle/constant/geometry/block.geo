// Zhang & Wan 2011 model 2: the block h x h x 2h (h = 0.024 m) on the floor, L = 0.146 m in
// front of the water column's face (x = L' = 0.144 m) and centred across the tank.
SetFactory("OpenCASCADE");
Box(1) = {0.29, 0.06, 0, 0.024, 0.024, 0.048};
