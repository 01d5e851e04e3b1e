// Speed of the simulated Pioneer 3-DX: simulated seconds per wall-clock second (the
// "sim_s_per_s" counter), for the robot alone, with a room of static triangle meshes, and with
// walking people (kinematic capsules).
#include <benchmark/benchmark.h>

#include <array>
#include <cmath>
#include <random>
#include <vector>

#include "engine/physics/physics_world.hpp"

namespace {

using minav::engine::KinematicBodyId;
using minav::engine::PhysicsWorld;
using minav::engine::PioneerParams;

constexpr double kSimSeconds = 10.0;

// A 10 m x 10 m room: four walls, 2.5 m high, each tessellated into cells of `cell_m`, plus
// `boxes` tessellated furniture blocks (five faces each): 3 920 triangles at cell_m = 0.25 with
// 8 boxes.
void add_room(PhysicsWorld& world, double cell_m, int boxes) {
  std::vector<Eigen::Vector3d> vertices;
  std::vector<std::array<std::uint32_t, 3>> triangles;
  // A rectangle from `origin` spanned by u and w, tessellated.
  const auto quad = [&](const Eigen::Vector3d& origin, const Eigen::Vector3d& u,
                        const Eigen::Vector3d& w) {
    const int nu = std::max(1, static_cast<int>(std::lround(u.norm() / cell_m)));
    const int nw = std::max(1, static_cast<int>(std::lround(w.norm() / cell_m)));
    const auto base = static_cast<std::uint32_t>(vertices.size());
    for (int j = 0; j <= nw; ++j) {
      for (int i = 0; i <= nu; ++i)
        vertices.push_back(origin + u * i / nu + w * j / nw);
    }
    const auto at = [&](int i, int j) {
      return base + static_cast<std::uint32_t>(j * (nu + 1) + i);
    };
    for (int j = 0; j < nw; ++j) {
      for (int i = 0; i < nu; ++i) {
        triangles.push_back({at(i, j), at(i + 1, j), at(i + 1, j + 1)});
        triangles.push_back({at(i, j), at(i + 1, j + 1), at(i, j + 1)});
      }
    }
  };
  const Eigen::Vector3d up(0, 0, 2.5);
  quad({-5, -5, 0}, {10, 0, 0}, up);
  quad({5, -5, 0}, {0, 10, 0}, up);
  quad({5, 5, 0}, {-10, 0, 0}, up);
  quad({-5, 5, 0}, {0, -10, 0}, up);
  for (int b = 0; b < boxes; ++b) {
    const Eigen::Vector3d o(-4.0 + 1.0 * b, -4.6, 0.0);
    const Eigen::Vector3d x(0.8, 0, 0), y(0, 0.8, 0), z(0, 0, 0.8);
    quad(o, x, z);
    quad(o + y, x, z);
    quad(o, y, z);
    quad(o + x, y, z);
    quad(o + z, x, y);
  }
  world.add_static_mesh(vertices, triangles, "bench room");
}

// Drives a slow circle inside the room for kSimSeconds per iteration.
void run(benchmark::State& state, bool room, int people) {
  const PioneerParams params;
  const auto steps = std::lround(kSimSeconds / params.time_step_s);
  for (auto _ : state) {
    std::mt19937_64 rng(1);
    PhysicsWorld world(params, rng);
    if (room)
      add_room(world, 0.25, 8);
    std::vector<KinematicBodyId> walkers;
    for (int p = 0; p < people; ++p) {
      walkers.push_back(world.add_kinematic_capsule(
          0.25, 1.7, Eigen::Isometry3d(Eigen::Translation3d(-3.0 + p, -3.0, 0.85))));
    }
    world.spawn_robot(0.0, 0.0, 0.0);
    world.set_command(0.5, 0.25);
    for (long i = 0; i < steps; ++i) {
      for (int p = 0; p < people; ++p) {
        const double t = world.time_s();
        world.set_kinematic_pose(walkers[static_cast<std::size_t>(p)],
                                 Eigen::Isometry3d(Eigen::Translation3d(
                                     -3.0 + p, -3.0 + 0.5 * std::sin(0.5 * t), 0.85)));
      }
      world.step();
    }
    benchmark::DoNotOptimize(world.ground_truth());
  }
  state.counters["sim_s_per_s"] = benchmark::Counter(
      kSimSeconds * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

void BM_RobotAlone(benchmark::State& state) {
  run(state, false, 0);
}
void BM_RobotInMeshRoom(benchmark::State& state) {
  run(state, true, 0);
}
void BM_RobotInMeshRoomWithPeople(benchmark::State& state) {
  run(state, true, 4);
}

BENCHMARK(BM_RobotAlone)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_RobotInMeshRoom)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_RobotInMeshRoomWithPeople)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
