// SPDX-License-Identifier: GPL-3.0-or-later
//- The close-pair collision (collision.hpp): what an inelastic collision of equal masses must
//  do to a fluid pair (momentum kept, the normal approach reversed by the restitution, the
//  tangential part and receding pairs untouched), and the wall reach: a fluid particle
//  crossing a 3D wall layer at the centre of one of its squares, 1/sqrt(2) l0 from its four
//  corners, is slowed with `wallDistance` 0.8 l0 and passes with the fluid pairs' 0.5 l0.
//  `wallResponse: reflect` reverses the approach to a wall by the restitution where equalMass
//  leaves (1 - e)/2 of it, keeps a droplet at rest on a wall's top row that equalMass lets
//  sink through the wall, and never raises a particle's speed.
#include "boundary/collision.hpp"
#include "neighbour/CellList.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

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

mps::CollisionSettings settings(double distance, double wallDistance, double restitution,
                                mps::WallResponse response = mps::WallResponse::equalMass)
{
    mps::CollisionSettings s;
    s.enabled = true;
    s.distance = distance;
    s.wallDistance = wallDistance;
    s.restitution = restitution;
    s.wallResponse = response;
    return s;
}

const mps::CollisionSettings reflecting = settings(0.5, 0.8, 0.2, mps::WallResponse::reflect);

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
double fallOntoSquareCentre(const mps::CollisionSettings& collision)
{
    Scene scene;
    for (int i = -2; i <= 2; ++i)
        for (int j = -2; j <= 2; ++j)
            scene.add(l0 * Vector(i, j, 0), mps::ParticleType::wall);
    const std::size_t drop = scene.add(l0 * Vector(0.5, 0.5, 0.3), mps::ParticleType::fluid,
                                       Vector(0, 0, -1));
    scene.collide(collision);
    const Vector u = scene.particles.velocity[drop];
    EXPECT_NEAR(u.x(), 0, 1e-14); // the four corners' impulses cancel across the plane
    EXPECT_NEAR(u.y(), 0, 1e-14);
    return u.z();
}

TEST(Collision, wallDistanceSlowsAParticleCrossingAWallSquare)
{
    // With 0.5 l0 the corners are out of reach: the particle falls on through the layer.
    EXPECT_EQ(fallOntoSquareCentre(settings(0.5, 0.5, 0.2)), -1.0);
    // With 0.8 l0 each corner takes 0.6 of the approach along its normal, whose vertical part
    // is 0.3 / sqrt(0.59) of it: u_z = -1 + 4 x 0.6 x 0.09 / 0.59, still falling.
    const double cosine2 = 0.09 / 0.59;
    EXPECT_NEAR(fallOntoSquareCentre(settings(0.5, 0.8, 0.2)), -1 + 4 * 0.6 * cosine2, 1e-12);
    // reflect: the corners' mean normal is the plane's, and the fall is reversed by e.
    EXPECT_NEAR(fallOntoSquareCentre(reflecting), 0.2, 1e-12);
}

TEST(Collision, reflectReversesTheApproachToAWallByTheRestitution)
{
    const auto hit = [](const mps::CollisionSettings& collision)
    {
        Scene scene;
        const std::size_t a = scene.add(Vector::Zero(), mps::ParticleType::fluid,
                                        Vector(1, 0.5, 0));
        scene.add(Vector(0.5 * l0, 0, 0), mps::ParticleType::wall);
        EXPECT_EQ(scene.collide(collision), 1u);
        return scene.particles.velocity[a];
    };
    // equalMass: the particle takes 0.6 of its 1 m/s approach and goes on at 0.4 m/s.
    EXPECT_NEAR((hit(settings(0.5, 0.8, 0.2)) - Vector(0.4, 0.5, 0)).norm(), 0, 1e-14);
    // reflect: the wall does not move, the approach turns into 0.2 m/s away from it; the
    // tangential 0.5 m/s is untouched by both.
    EXPECT_NEAR((hit(reflecting) - Vector(-0.2, 0.5, 0)).norm(), 0, 1e-14);
}

//- A droplet let go at rest 0.45 l0 above the hollow between four particles of a wall's top
//  row, with nothing but gravity and the collisions acting (a spray particle has P = 0), for
//  2 s of steps of dt. The wall is as a tank's side wall: a wall layer and two dummy layers
//  (y = 0, l0, 2 l0), 4 rows deep below its top row at z = 0. Returns the lowest and the
//  highest height over the top row after its first contact, in l0.
std::pair<double, double> dropOntoAWallTop(const mps::CollisionSettings& collision)
{
    Scene scene;
    for (int i = -3; i <= 3; ++i)
        for (int j = 0; j <= 2; ++j)
            for (int k = -3; k <= 0; ++k)
                scene.add(l0 * Vector(i, j, k),
                          j == 0 ? mps::ParticleType::wall : mps::ParticleType::dummy);
    const std::size_t drop = scene.add(l0 * Vector(0.5, 0.5, 0.45), mps::ParticleType::fluid);
    const Vector g(0, 0, -9.8);
    double lowest = 0.45, highest = -10;
    bool touched = false;
    for (int step = 0; step < 20000 && lowest > -0.5; ++step)
    {
        Vector& u = scene.particles.velocity[drop];
        u += dt * g;
        scene.particles.position[drop] += dt * u;
        touched = scene.collide(collision) > 0 || touched;
        const double z = scene.particles.position[drop].z() / l0;
        lowest = std::min(lowest, z);
        highest = touched ? std::max(highest, z) : highest;
    }
    return {lowest, highest};
}

TEST(Collision, reflectKeepsADropletAtRestOnAWallTop)
{
    // equalMass: the contacts' vertical parts vanish as the droplet sinks level with the top
    // row, and it falls on through the wall (level with the row after 1.2 s, 0.74 l0 under
    // it at 2 s, out of the wall's 4 rows at 4.6 s).
    EXPECT_LT(dropOntoAWallTop(settings(0.5, 0.8, 0.2)).first, 0.0);
    // reflect: it stays on the shell where the contacts begin, sqrt(0.8^2 - 0.5) = 0.374 l0
    // over the row, to within a step's travel at its 0.12 m/s of impact (0.0012 l0): 0.01 l0
    // allowed. It never comes back higher than it was let go from (no energy gained).
    const auto [lowest, highest] = dropOntoAWallTop(reflecting);
    EXPECT_GT(lowest, std::sqrt(0.64 - 0.5) - 0.01);
    EXPECT_LT(highest, 0.45);
}

TEST(Collision, reflectNeverRaisesASpeed)
{
    // Random clusters of wall and dummy particles around a fluid particle moving anywhere: the
    // single reflection along the contacts' mean normal, |u'|^2 = |u_t|^2 + e^2 (u.n)^2, or
    // equalMass where that normal is undefined, never gives it speed.
    std::mt19937 random(7);
    std::uniform_real_distribution<double> unit(-1, 1);
    for (int trial = 0; trial < 200; ++trial)
    {
        Scene scene;
        const Vector u0(unit(random), unit(random), unit(random));
        const std::size_t a = scene.add(Vector::Zero(), mps::ParticleType::fluid, u0);
        for (int k = 0; k < 6; ++k)
        {
            const Vector x = 0.8 * l0 * Vector(unit(random), unit(random), unit(random));
            scene.add(x, k % 2 ? mps::ParticleType::wall : mps::ParticleType::dummy);
        }
        scene.collide(reflecting);
        EXPECT_LE(scene.particles.velocity[a].norm(), u0.norm() * (1 + 1e-14)) << trial;
    }
}
} // namespace
