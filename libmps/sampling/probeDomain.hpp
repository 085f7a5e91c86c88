// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
//- Description
//  Where probes may be: the bounding box of the wall and dummy particles (on the axes of the
//  case's dimension). A probe point outside it measures nothing but air, almost always a typo
//  or a point in the wrong units, so it is an input error naming the key, its file, line and
//  column, and the box. Points on the box's faces count as inside.
#include "dictionary/Dictionary.hpp"
#include "particles/Particles.hpp"

#include <string>

namespace mps
{
struct ProbeDomain
{
    Vector low = Vector::Constant(-1e300);
    Vector high = Vector::Constant(1e300);
    int dimension = 3;

    bool contains(const Vector& x) const;
    std::string describe() const;
};

//- The wall and dummy particles' bounding box; unbounded without them.
ProbeDomain probeDomainOf(const Particles& particles);

//- The point at key of dict (a vector); an error at key when it lies outside domain.
Vector readProbePoint(const Dictionary& dict, const std::string& key, const ProbeDomain& domain);
} // namespace mps
