// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
//- Description
//  The particle lattice of mpsParticleGen: the points p = origin + l0*(i, j, k), square in 2D
//  (k = 0, z = 0) and cubic in 3D. Every geometry decision is taken on the integer index, never
//  on a floating-point position, so that two regions that meet on a lattice plane agree exactly
//  on which points they share; the packed index is the identity used to put at most one
//  particle on each point.
//
//  Example (the keys of system/particleGenDict it reads)
//      dimension: 3
//      spacing: 0.0073
//      origin: [0, 0, 0]
#include "core/Types.hpp"

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>

namespace mps
{
class Dictionary;

//- Integer lattice coordinates (i, j, k) of a point; k = 0 in 2D.
using LatticeIndex = std::array<int, 3>;

//- The lattice points lo..hi, both ends included, on every axis.
struct IndexBox
{
    LatticeIndex lo{0, 0, 0};
    LatticeIndex hi{0, 0, 0};

    bool contains(const LatticeIndex& index) const;
    std::size_t count() const;
};

class Lattice
{
public:
    //- Largest |index| on any axis: the packed index holds 21 bits per axis.
    static constexpr int maxIndex = (1 << 20) - 1;

    Lattice(int dimension, Scalar spacing, const Vector& origin);

    //- Reads dimension, spacing and origin (optional, default 0) from a particleGenDict.
    static Lattice read(const Dictionary& dict);

    int dimension() const { return dimension_; }
    Scalar spacing() const { return spacing_; }
    const Vector& origin() const { return origin_; }

    Vector point(const LatticeIndex& index) const;

    //- Reads a point of `dimension` components ([x, y] in 2D, [x, y, z] in 3D); z = 0 in 2D.
    Vector readPoint(const Dictionary& dict, const std::string& key) const;

    //- Reads a point that must lie on lattice planes and returns its index. A component more
    //  than 0.01 l0 off its nearest plane is an error naming the key and that plane's value:
    //  a silently rounded face would move a wall and change the particle counts.
    LatticeIndex readIndex(const Dictionary& dict, const std::string& key) const;

    //- One 64-bit key per index (21 bits per axis), for hash sets of occupied points.
    static std::uint64_t pack(const LatticeIndex& index);

    //- Calls visit(index) for every point of box in lattice order: i fastest, then j, then k.
    template<class Visit>
    static void forEach(const IndexBox& box, Visit&& visit)
    {
        LatticeIndex index;
        for (index[2] = box.lo[2]; index[2] <= box.hi[2]; ++index[2])
        {
            for (index[1] = box.lo[1]; index[1] <= box.hi[1]; ++index[1])
            {
                for (index[0] = box.lo[0]; index[0] <= box.hi[0]; ++index[0])
                {
                    visit(static_cast<const LatticeIndex&>(index));
                }
            }
        }
    }

private:
    int dimension_;
    Scalar spacing_;
    Vector origin_;
};

//- "x", "y" or "z".
const char* axisName(int axis);
} // namespace mps
