#pragma once
// The seed's five-block, two-stack scene (docs/seed-report.md, scenarios/seed-5-two-stacks.yaml) built in
// code, for the tests and benchmarks that must not depend on the scenario loader: table, wall, shelf; a column
// at (0.25, 0.6) green, blue, white from z = 0.03 up; a column at (0.15, 0.6) yellow, red; the tower green,
// yellow, white, red, blue at (-0.25, 0.62).

#include <Eigen/Geometry>

#include "puma_blocks/model/robot_model.h"
#include "puma_blocks/scenario/scenario.h"

namespace puma_blocks::test {

inline Scenario seedFiveBlockScene() {
  Scenario s;
  s.name = "seed-5-two-stacks";
  s.urdf = defaultUrdfPath();
  s.base = Eigen::Vector3d(0.0, 0.0, 0.371);
  s.table = {Eigen::Vector3d(0.0, 0.7, -0.01), Eigen::Vector3d(1.0, 0.4, 0.02)};
  Obstacle wall;
  wall.name = "wall";
  wall.center = Eigen::Vector3d(0.0, 0.7, 0.6);
  wall.size = Eigen::Vector3d(0.02, 0.4, 1.2);
  Obstacle shelf;
  shelf.name = "shelf";
  shelf.center = Eigen::Vector3d(0.0, 0.7, 0.8);
  shelf.size = Eigen::Vector3d(1.0, 0.4, 0.02);
  s.obstacles = {wall, shelf};
  s.blocks = {{"green", {0.25, 0.6, 0.03}}, {"blue", {0.25, 0.6, 0.09}}, {"white", {0.25, 0.6, 0.15}},
              {"yellow", {0.15, 0.6, 0.03}}, {"red", {0.15, 0.6, 0.09}}};
  s.goal = Goal{{"green", "yellow", "white", "red", "blue"}, Eigen::Vector2d(-0.25, 0.62)};
  return s;
}

}  // namespace puma_blocks::test
