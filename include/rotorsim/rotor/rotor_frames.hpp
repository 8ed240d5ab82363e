// Rotor-module conventions shared by its files (paper Appendix A, Figs 19-20; math/rotations.hpp).
//
// Frames: body (x fwd, y stbd, z down, origin CG); non-rotating O at the hub (x_O aft, y_O, z_O up the
// shaft, eq 56); blade-root frame A_i (eq 57, x_A outward along the undeformed blade, y_A towards the
// leading edge, z_A up); blade-element frame b (eq 74). The math layer's sequences are written for a
// rotor turning anticlockwise seen from above (psi from x_O towards y_O). A clockwise rotor is the
// mirror image in the x_O-z_O plane: its kinematics are computed in a mirrored O frame (y_O -> -y_O),
// and every vector going back to O or the body is mirrored again, so one set of formulas serves both.
#pragma once

#include <Eigen/Core>

namespace rotorsim::rotor {

enum class Rotation { CounterClockwiseFromAbove, ClockwiseFromAbove };

// The reflection y -> -y that maps the O frame of a clockwise rotor to the anticlockwise one's (its own
// inverse). Identity for an anticlockwise rotor.
inline Eigen::Matrix3d mirror_O(Rotation r) {
  Eigen::Matrix3d M = Eigen::Matrix3d::Identity();
  if (r == Rotation::ClockwiseFromAbove) M(1, 1) = -1.0;
  return M;
}

}  // namespace rotorsim::rotor
