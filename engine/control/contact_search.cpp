#include "engine/control/contact_search.h"

#include <algorithm>

namespace handover::control {

void ContactSearch::start(const Eigen::Vector3d& p_world_tcp,
                          const Eigen::Vector3d& search_direction_world) {
  state_ = ContactSearchState::Descending;
  p_world_descend_goal_ =
      p_world_tcp + settings_.descend_m * settings_.descend_direction_world.normalized();
  search_direction_ = search_direction_world.normalized();
  over_threshold_ = false;
  travel_m_ = 0.0;
  resisting_n_ = 0.0;
  v_world_.setZero();
}

const Eigen::Vector3d& ContactSearch::update(double now_s, const Eigen::Vector3d& p_world_tcp,
                                             const Eigen::Vector3d& f_ext_world) {
  v_world_.setZero();
  switch (state_) {
    case ContactSearchState::Descending: {
      if (f_ext_world.norm() > settings_.descend_abort_force_n) {
        state_ = ContactSearchState::FailedDescentHit;
        break;
      }
      const Eigen::Vector3d to_goal = p_world_descend_goal_ - p_world_tcp;
      const double dist = to_goal.norm();
      if (dist <= settings_.descend_tolerance_m) {
        state_ = ContactSearchState::Searching;
        p_world_search_start_ = p_world_tcp;
        over_threshold_ = false;
        break;  // the search starts next cycle from a standstill
      }
      // Full speed far from the goal, proportional in the last 5 mm so it does not overshoot.
      const double speed = std::min(settings_.descend_speed_m_s, dist * 4.0);
      v_world_ = to_goal * (speed / dist);
      break;
    }
    case ContactSearchState::Searching: {
      travel_m_ = (p_world_tcp - p_world_search_start_).dot(search_direction_);
      resisting_n_ = -f_ext_world.dot(search_direction_);
      if (resisting_n_ > settings_.contact_force_n) {
        if (!over_threshold_) {
          over_threshold_ = true;
          over_since_s_ = now_s;
        }
        if (now_s - over_since_s_ >= settings_.contact_hold_s) {
          state_ = ContactSearchState::Contact;
          p_world_contact_ = p_world_tcp;
          break;
        }
      } else {
        over_threshold_ = false;
      }
      if (travel_m_ >= settings_.max_search_travel_m) {
        state_ = ContactSearchState::FailedNoContact;
        break;
      }
      v_world_ = settings_.search_speed_m_s * search_direction_;
      break;
    }
    case ContactSearchState::Idle:
    case ContactSearchState::Contact:
    case ContactSearchState::FailedNoContact:
    case ContactSearchState::FailedDescentHit:
      break;
  }
  return v_world_;
}

}  // namespace handover::control
