// Zhang & Wan 2011 model 3: the tank 4.2L long (x) by 3L deep (y) by 4.2L high (z),
// L = 0.146 m, drawn closed; system/particleGenDict opens its top face (open: [zMax]).
SetFactory("OpenCASCADE");
Box(1) = {0, 0, 0, 0.6132, 0.438, 0.6132};
