#pragma once
// Spatial value types shared by the engine and every robot behind the RobotLink seam.
// Conventions (DESIGN.md): SI units; T_a_b maps b-coordinates into frame a; wrenches and
// twists are force/linear first.

#include <Eigen/Geometry>

namespace handover {

using Vector6d = Eigen::Matrix<double, 6, 1>;
/// [Fx Fy Fz Mx My Mz] in N and N·m.
using Wrench = Vector6d;
/// [vx vy vz wx wy wz] in m/s and rad/s.
using Twist = Vector6d;

}  // namespace handover
