#pragma once

// Tiny SE(2) helpers (no Eigen), for composing odometry in the robot frame.
// compose(a, b) applies b in a's frame: the pose a * b.

#include "psoloc/client/types.h"

namespace psoloc::client {

// Wraps an angle into (-pi, pi].
double normalize_angle(double angle_rad);

// a * b.
Pose2 compose(const Pose2& a, const Pose2& b);
// a^-1.
Pose2 inverse(const Pose2& a);
// The motion from `from` to `to` in `from`'s frame: from^-1 * to. For odometry
// poses of two scans this is the OdometryDelta to send with the second.
Pose2 between(const Pose2& from, const Pose2& to);

inline Pose2 to_pose(const OdometryDelta& d) { return {d.dx_m, d.dy_m, d.dtheta_rad}; }
inline OdometryDelta to_delta(const Pose2& p) { return {p.x, p.y, p.theta}; }

// The single delta equal to moving by `first` and then by `second` (each in the
// robot frame at its start): first * second.
OdometryDelta compose(const OdometryDelta& first, const OdometryDelta& second);

}  // namespace psoloc::client
