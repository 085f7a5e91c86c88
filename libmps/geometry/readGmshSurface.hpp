// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
//- Description
//  Reads the triangles of a geometry file through the gmsh API: `.stl` and `.msh` as they
//  are; `.geo`, `.step`/`.stp`, `.brep` (OpenCASCADE) meshed in 2D first with elements no larger
//  than meshSize (and finer where curvature asks for it, so a cylinder of radius 10 l0 stays
//  within about 0.02 l0 of its triangles). Quadrangles of a `.msh` are split into two
//  triangles. This is the only translation unit that includes gmsh.h: gmsh is a global state
//  machine, initialised and finalised around each read.
#include "geometry/TriangleSurface.hpp"

#include <filesystem>

namespace mps
{
//- Throws mps::Error with gmsh's last message when gmsh cannot read or mesh file; the caller
//  adds the dictionary place.
TriangleSurface readGmshSurface(const std::filesystem::path& file, Scalar meshSize);

//- The extensions readGmshSurface accepts, as "a b c" for messages.
const char* gmshSurfaceExtensions();
bool isGmshSurfaceFile(const std::filesystem::path& file);
} // namespace mps
