// puma-blocks fk: forward kinematics of the flange or tool frame.

#include <cmath>
#include <cstdio>
#include <iostream>

#include <nlohmann/json.hpp>

#include "command.h"
#include "options.h"
#include "puma_blocks/model/forward_kinematics.h"
#include "robot_loading.h"

namespace puma_blocks::cli {

namespace {

// Forward kinematics is defined for any angles (Corke's nominal pose qn has joint 3 at 180 degrees, past the
// Puma's limit), so the pose is printed; the user learns on stderr which joints a controller would refuse.
void warnOutsideLimits(const RobotModel& model, const JointVector& q, bool degrees) {
  const double unit = degrees ? 180.0 / M_PI : 1.0;
  const char* name = degrees ? "deg" : "rad";
  for (std::size_t j = 0; j < kDof; ++j) {
    const Joint& joint = model.joints()[j];
    const double over = q[j] > joint.upper ? q[j] - joint.upper : q[j] < joint.lower ? joint.lower - q[j] : 0.0;
    if (over <= 0.0) continue;
    std::fprintf(stderr, "warning: joint %zu (%s) = %.6g %s is outside its limits [%.6g, %.6g] by %.6g %s\n", j + 1,
                 joint.name.c_str(), q[j] * unit, name, joint.lower * unit, joint.upper * unit, over * unit, name);
  }
}

}  // namespace

int runFk(const std::vector<std::string>& args) {
  po::options_description options("Options");
  options.add_options()
      ("help", "show this help")
      ("deg", "joint values are in degrees (default radians)")
      ("frame", po::value<std::string>()->default_value("flange"), "flange or tool")
      ("json", "print JSON: {\"frame\": ..., \"matrix\": [[...] x4]}")
      ("urdf", po::value<std::string>(), "robot URDF (default: the shipped puma560/puma560.urdf)")
      ("q", po::value<std::vector<double>>()->multitoken(), "joint values Q1..Q6");
  po::positional_options_description positional;
  positional.add("q", -1);
  const po::variables_map vm = parseArguments(args, options, positional);
  if (vm.count("help")) {
    printCommandHelp(std::cout, "fk", "Q1 Q2 Q3 Q4 Q5 Q6 [--deg] [--frame flange|tool] [--json]",
                     "Prints the 4x4 pose of the frame in the arm's base frame (DH frame 0, metres), for any joint\n"
                     "values; those outside the joint limits are named on stderr with how far out they are.", options);
    return kExitOk;
  }
  const RobotModel model = loadRobot(vm);
  const JointVector q = jointVectorFrom(vm, "q", vm.count("deg") > 0);
  warnOutsideLimits(model, q, vm.count("deg") > 0);
  const std::string frame = vm["frame"].as<std::string>();
  const Pose pose = framePose(model, q, frame);
  if (vm.count("json")) {
    std::cout << poseJson(frame, pose).dump() << "\n";
  } else {
    printPose(std::cout, pose);
  }
  return kExitOk;
}

}  // namespace puma_blocks::cli
