#include "sim/physics/finger_gear.h"

#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>

namespace handover::sim {

FingerGear::FingerGear(btMultiBody* body, int finger_a, int finger_b, int palm_link, double ratio)
    // Body B's link is the palm: that is where writeBack books the reaction (m_contactNormal2).
    : btMultiBodyGearConstraint(body, finger_a, body, palm_link, btVector3(0, 0, 0),
                                btVector3(0, 0, 0), btMatrix3x3::getIdentity(),
                                btMatrix3x3::getIdentity()),
      finger_b_(finger_b) {
  setGearRatio(ratio);
}

int FingerGear::getIslandIdA() const {
  const btMultiBodyLinkCollider* col = m_bodyA->getLink(m_linkA).m_collider;
  return col ? col->getIslandTag() : -1;
}

int FingerGear::getIslandIdB() const {
  return getIslandIdA();
}

void FingerGear::createConstraintRows(btMultiBodyConstraintArray& constraint_rows,
                                      btMultiBodyJacobianData& data,
                                      const btContactSolverInfo& info) {
  if (m_numDofsFinalized != m_jacSizeBoth) {
    finalizeMultiDof();
  }
  if (m_numDofsFinalized != m_jacSizeBoth || m_maxAppliedImpulse == 0.0) {
    return;
  }
  const btMultibodyLink& a = m_bodyA->getLink(m_linkA);
  const btMultibodyLink& b = m_bodyA->getLink(finger_b_);
  const btMultibodyLink& palm = m_bodyA->getLink(m_linkB);
  btScalar* jac_a = jacobianA(0);
  jac_a[6 + a.m_dofOffset] = 1.0;
  jac_a[6 + b.m_dofOffset] = m_gearRatio;  // jacobianB stays zero

  const btScalar q_a = m_bodyA->getJointPos(m_linkA);
  const btScalar q_b = m_bodyA->getJointPos(finger_b_);
  const btScalar pos_error = m_erp * (q_a + m_gearRatio * q_b - m_relativePositionTarget);

  btMultiBodySolverConstraint& row = constraint_rows.expandNonInitializing();
  const btVector3 zero(0, 0, 0);
  fillMultiBodyConstraint(row, data, jac_a, jacobianB(0), zero, zero, zero, zero, pos_error, info,
                          -m_maxAppliedImpulse, m_maxAppliedImpulse, false, 1.0, false, 0.0);
  row.m_orgConstraint = this;
  row.m_orgDofIndex = 0;

  // Bookkeeping for joint feedback: a unit impulse pushes A along its axis and B along
  // ratio × its axis; the gripper body takes the reaction along each finger's line of action.
  const btVector3 axis_a =
      quatRotate(a.m_cachedWorldTransform.getRotation(), a.m_axes[0].m_bottomVec);
  const btVector3 axis_b =
      quatRotate(b.m_cachedWorldTransform.getRotation(), b.m_axes[0].m_bottomVec);
  const btVector3& palm_com = palm.m_cachedWorldTransform.getOrigin();
  const btVector3 on_a = axis_a;
  const btVector3 on_b = m_gearRatio * axis_b;
  row.m_contactNormal1 = on_a;  // finger B's share lies along its free axis: moves only B
  row.m_relpos1CrossNormal.setZero();
  row.m_contactNormal2 = -(on_a + on_b);
  row.m_relpos2CrossNormal = (a.m_cachedWorldTransform.getOrigin() - palm_com).cross(-on_a) +
                             (b.m_cachedWorldTransform.getOrigin() - palm_com).cross(-on_b);
}

}  // namespace handover::sim
