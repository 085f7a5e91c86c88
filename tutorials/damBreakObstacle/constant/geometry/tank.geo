// Zhang & Wan 2011 model 2: the tank 4L' x L' x 3L' (L' = 18 l0 = 0.144 m at l0 = h/3), drawn
// closed; system/particleGenDict opens its top face (open: [zMax]).
SetFactory("OpenCASCADE");
Box(1) = {0, 0, 0, 0.576, 0.144, 0.432};
