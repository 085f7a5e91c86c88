// Zhang & Wan 2011 model 2: the tank 4L long (x) and 3L high (z) with the paper's L = 0.146 m,
// and L' = 18 l0 = 0.144 m across (y) at l0 = h/3, so that 17 fluid points fit between the
// side walls as in the paper; drawn closed, system/particleGenDict opens its top face.
SetFactory("OpenCASCADE");
Box(1) = {0, 0, 0, 0.584, 0.144, 0.438};
