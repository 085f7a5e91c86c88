// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
//- The three roles a particle plays (SPEC section 3). The integer values are the `type` array of
//  particles.vtu: 0 fluid, 1 wall (first wall layer, takes part in the pressure Poisson
//  equation), 2 dummy (outer wall layers, complete the number density only).
#include <string>

namespace mps
{
enum class ParticleType : int
{
    fluid = 0,
    wall = 1,
    dummy = 2
};

inline const char* name(ParticleType type)
{
    switch (type)
    {
        case ParticleType::fluid: return "fluid";
        case ParticleType::wall: return "wall";
        case ParticleType::dummy: return "dummy";
    }
    return "unknown";
}
} // namespace mps
