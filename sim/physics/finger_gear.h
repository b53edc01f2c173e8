#pragma once
// The rack-and-pinion coupling of the two fingers: a btMultiBodyGearConstraint whose constraint
// force is booked where it really acts, so the wrist sensor (Bullet's joint feedback) stays
// right while the gear carries load.
//
// Why not the stock gear: for joint-feedback bookkeeping Bullet records its impulse as a force
// along finger A's axis on finger A and the opposite force on finger B. With mirrored finger
// axes the true generalised forces push both fingers the same way, and the reaction belongs to
// the gripper body, which the stock row never touches; the sensor then read up to the gear
// force as a sideways force (12 N while holding a box). Here row A carries the whole Jacobian
// (both finger dofs, so the effective mass also includes the coupling term), and the reaction
// is booked on the gripper body, with its moment about the body's centre of mass.

#include <BulletDynamics/Featherstone/btMultiBodyGearConstraint.h>

namespace handover::sim {

class FingerGear : public btMultiBodyGearConstraint {
 public:
  /// Keeps q_a + ratio·q_b = 0 (ratio -1 on mirrored axes: equal opening of both fingers).
  FingerGear(btMultiBody* body, int finger_a, int finger_b, int palm_link, double ratio);

  int getIslandIdA() const override;
  int getIslandIdB() const override;
  void createConstraintRows(btMultiBodyConstraintArray& constraint_rows,
                            btMultiBodyJacobianData& data,
                            const btContactSolverInfo& info) override;

 private:
  int finger_b_;
};

}  // namespace handover::sim
