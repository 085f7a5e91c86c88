// SPDX-License-Identifier: GPL-3.0-or-later
//- The close-pair collision (collision.hpp): what an inelastic collision of equal masses must
//  do to a fluid pair (momentum kept, the normal approach reversed by the restitution, the
//  tangential part and receding pairs untouched), and the wall reach: a fluid particle
//  crossing a 3D wall layer at the centre of one of its squares, 1/sqrt(2) l0 from its four
//  corners, is stopped with `wallDistance` 0.8 l0 and passes with the fluid pairs' 0.5 l0.
#include "boundary/collision.hpp"
#include "neighbour/CellList.hpp"

#include <gtest/gtest.h>

#include <algorithm>

#include <cmath>

namespace
{
using mps::Vector;

constexpr double l0 = 0.01;
constexpr double dt = 1e-4;

struct Scene
{
    mps::Particles particles;
    mps::NeighbourList neighbours;
    std::vector<Vector> work;
    std::vector<char> moved;

    std::size_t add(const Vector& x, mps::ParticleType type, const Vector& u = Vector::Zero())
    {
        particles.add(x, type);
        particles.velocity.back() = u;
        return particles.size() - 1;
    }

    std::size_t collide(const mps::CollisionSettings& settings)
    {
        mps::CellList cells;
        const std::vector<char> hasRow(particles.size(), 1);
        cells.build(particles.position, 2.1 * l0, 3);
        neighbours.build(particles.position, cells, 2.1 * l0, hasRow);
        work.resize(particles.size());
        return mps::collide(particles, neighbours, settings, l0, dt, work, moved);
    }
};

mps::CollisionSettings settings(double distance, double wallDistance, double restitution)
{
    mps::CollisionSettings s;
    s.enabled = true;
    s.distance = distance;
    s.wallDistance = wallDistance;
    s.restitution = restitution;
    return s;
}

TEST(Collision, fluidPairKeepsMomentumAndReversesTheApproachByTheRestitution)
{
    Scene scene;
    // 0.4 l0 apart along x, approaching at 2 m/s, with a tangential (y) part on one.
    const std::size_t a = scene.add(Vector::Zero(), mps::ParticleType::fluid, Vector(1, 0.5, 0));
    const std::size_t b = scene.add(Vector(0.4 * l0, 0, 0), mps::ParticleType::fluid,
                                    Vector(-1, 0, 0));
    const Vector momentumBefore = scene.particles.velocity[a] + scene.particles.velocity[b];
    const Vector xa = scene.particles.position[a];
    EXPECT_EQ(scene.collide(settings(0.5, 0.5, 0.2)), 2u); // each particle sees the pair
    const auto& u = scene.particles.velocity;
    EXPECT_NEAR((u[a] + u[b] - momentumBefore).norm(), 0, 1e-14);
    // Normal relative velocity -2 m/s (approaching) becomes +0.2 x 2 (receding).
    EXPECT_NEAR(u[b].x() - u[a].x(), 0.4, 1e-14);
    EXPECT_NEAR(u[a].y(), 0.5, 1e-14);
    // The particle moves by dt times its velocity change: -0.6 x 2 m/s x 1e-4 s.
    EXPECT_NEAR(scene.particles.position[a].x() - xa.x(), dt * (u[a].x() - 1.0), 1e-15);
    EXPECT_TRUE(scene.moved[a] && scene.moved[b]);
}

TEST(Collision, recedingOrDistantPairsAreUntouched)
{
    Scene scene;
    const std::size_t a = scene.add(Vector::Zero(), mps::ParticleType::fluid, Vector(-1, 0, 0));
    scene.add(Vector(0.4 * l0, 0, 0), mps::ParticleType::fluid, Vector(1, 0, 0)); // receding
    const std::size_t c = scene.add(Vector(0, 0.6 * l0, 0), mps::ParticleType::fluid,
                                    Vector(0, -1, 0)); // approaching a, but 0.6 l0 away
    EXPECT_EQ(scene.collide(settings(0.5, 0.5, 0.2)), 0u);
    EXPECT_EQ(scene.particles.velocity[a], Vector(-1, 0, 0));
    EXPECT_EQ(scene.particles.velocity[c], Vector(0, -1, 0));
    EXPECT_EQ(std::count(scene.moved.begin(), scene.moved.end(), 1), 0); // nothing moved
}

//- A wall layer z = 0 (5 x 5 wall particles at spacing l0) with a fluid particle falling at
//  1 m/s towards the centre of its middle square, 0.3 l0 above the plane: 0.768 l0 from the
//  four corners. Returns its vertical velocity after the collision step.
double fallOntoSquareCentre(double wallDistance)
{
    Scene scene;
    for (int i = -2; i <= 2; ++i)
        for (int j = -2; j <= 2; ++j)
            scene.add(l0 * Vector(i, j, 0), mps::ParticleType::wall);
    const std::size_t drop = scene.add(l0 * Vector(0.5, 0.5, 0.3), mps::ParticleType::fluid,
                                       Vector(0, 0, -1));
    scene.collide(settings(0.5, wallDistance, 0.2));
    const Vector u = scene.particles.velocity[drop];
    EXPECT_NEAR(u.x(), 0, 1e-14); // the four corners' impulses cancel across the plane
    EXPECT_NEAR(u.y(), 0, 1e-14);
    return u.z();
}

TEST(Collision, wallDistanceStopsAParticleCrossingAWallSquare)
{
    // With 0.5 l0 the corners are out of reach: the particle falls on through the layer.
    EXPECT_EQ(fallOntoSquareCentre(0.5), -1.0);
    // With 0.8 l0 each corner takes 0.6 of the approach along its normal, whose vertical part
    // is 0.3 / sqrt(0.59) of it: u_z = -1 + 4 x 0.6 x 0.09 / 0.59.
    const double cosine2 = 0.09 / 0.59;
    EXPECT_NEAR(fallOntoSquareCentre(0.8), -1 + 4 * 0.6 * cosine2, 1e-12);
}
} // namespace
