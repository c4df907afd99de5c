#include "sim/joint_speed_limit.h"

#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>

namespace vsgrasp::sim {
namespace {

int island_of(const btMultiBody* body, int link) {
  const btMultiBodyLinkCollider* c = link < 0 ? body->getBaseCollider() : body->getLink(link).m_collider;
  return c ? c->getIslandTag() : -1;
}

}  // namespace

JointSpeedLimit::JointSpeedLimit(btMultiBody* body, int link, double max_speed)
    : btMultiBodyConstraint(body, body, link, body->getLink(link).m_parent, 2, true,
                            MULTIBODY_CONSTRAINT_LIMIT),
      max_speed_(max_speed) {}

// the jacobians never change: +1 (row 0) and -1 (row 1) on the joint's coordinate
void JointSpeedLimit::finalizeMultiDof() {
  allocateJacobiansMultiDof();
  const int dof = 6 + m_bodyA->getLink(m_linkA).m_dofOffset;
  jacobianA(0)[dof] = 1;
  jacobianB(1)[dof] = -1;
  m_numDofsFinalized = m_jacSizeBoth;
}

int JointSpeedLimit::getIslandIdA() const { return island_of(m_bodyA, m_linkA); }
int JointSpeedLimit::getIslandIdB() const { return island_of(m_bodyB, m_linkB); }

// Each row asks for its speed J q̇ to be -max_speed with an impulse in [0, bound]: within the speed the
// impulse stays 0 and the row changes nothing; beyond it the row brakes the joint back to max_speed.
// The solver measures J q̇ after the other rows' impulses, so the bound holds after the solve.
void JointSpeedLimit::createConstraintRows(btMultiBodyConstraintArray& rows, btMultiBodyJacobianData& data,
                                           const btContactSolverInfo& info) {
  if (m_numDofsFinalized != m_jacSizeBoth) finalizeMultiDof();
  const btVector3 none(0, 0, 0);
  for (int row = 0; row < getNumRows(); ++row) {
    btMultiBodySolverConstraint& c = rows.expandNonInitializing();
    c.m_orgConstraint = this;
    c.m_orgDofIndex = row;
    fillMultiBodyConstraint(c, data, jacobianA(row), jacobianB(row), none, none, none, none, 0, info, 0,
                            m_maxAppliedImpulse, false, 1, false, -max_speed_);
  }
}

}  // namespace vsgrasp::sim
