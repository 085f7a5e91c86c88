// Zhang & Wan 2011 model 3: a square pillar d x d x 10d (d = 0.0292 m = L/5) standing on the
// floor, its near face L in front of the water column and centred on the column (y = L/2).
SetFactory("OpenCASCADE");
Box(1) = {0.292, 0.0584, 0, 0.0292, 0.0292, 0.292};
