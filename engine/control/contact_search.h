#pragma once
// Grasping from the surface (000 §3B): "When the robot arrives at the tracking point of the
// object, it will move 20 mm in z direction toward the object before establishing any contact
// with the object. After that the robot will start searching for the first physical contact
// with the object in x direction." — then the gripper closes.
//
// A small state machine fed each cycle with the tcp position and the external force (world,
// e.g. WristForceEstimator); it returns the tcp velocity to command.

#include <Eigen/Core>

namespace handover::control {

struct ContactSearchSettings {
  /// 000 §3B: 20 mm in z before any contact.
  double descend_m = 0.020;
  /// Direction of that move in world (down onto the surface object).
  Eigen::Vector3d descend_direction_world{0.0, 0.0, -1.0};
  double descend_speed_m_s = 0.02;  ///< Ours: slow, the fingers pass close to the table.
  /// The descent ends within this of its goal; it slows down proportionally in the last part.
  double descend_tolerance_m = 0.001;
  double search_speed_m_s = 0.01;  ///< Ours: slow enough to stop within ~1 mm at 30 Hz.
  /// Contact: the force resisting the search motion exceeds this ... (ours; above the noise and
  /// the inertial reading of a slow move, below what tips a light object over).
  double contact_force_n = 3.0;
  /// ... for this long, so a single acceleration or noise spike does not count. Ours.
  double contact_hold_s = 0.020;
  /// No contact within this travel means the object is not where vision put it.
  double max_search_travel_m = 0.08;
  /// A force this large during the descent means the fingers hit something (000 §3B wants no
  /// contact before the search). Ours: SF_force-like guard.
  double descend_abort_force_n = 5.0;
};

enum class ContactSearchState {
  Idle,              ///< Not started; commands zero.
  Descending,        ///< The 20 mm move.
  Searching,         ///< Moving along the search direction, waiting for contact.
  Contact,           ///< Contact established: stop and close the gripper (done).
  FailedNoContact,   ///< Travelled max_search_travel_m without contact.
  FailedDescentHit,  ///< Hit something during the descent.
};

class ContactSearch {
 public:
  explicit ContactSearch(const ContactSearchSettings& settings = {}) : settings_(settings) {}

  /// Starts at the tracking point: p_world_tcp is where the tcp is now, search_direction_world
  /// the direction toward the object (000's x; normalised here).
  void start(const Eigen::Vector3d& p_world_tcp, const Eigen::Vector3d& search_direction_world);
  /// One cycle: returns the tcp velocity (world) to command. Zero once done or failed.
  const Eigen::Vector3d& update(double now_s, const Eigen::Vector3d& p_world_tcp,
                                const Eigen::Vector3d& f_ext_world);
  void reset() {
    state_ = ContactSearchState::Idle;
    v_world_.setZero();
  }

  ContactSearchState state() const { return state_; }
  bool done() const { return state_ == ContactSearchState::Contact; }
  bool failed() const {
    return state_ == ContactSearchState::FailedNoContact ||
           state_ == ContactSearchState::FailedDescentHit;
  }
  /// Travel along the search direction since the search began.
  double searchTravel_m() const { return travel_m_; }
  /// The force resisting the search motion (−f·direction), latest cycle.
  double resistingForce_n() const { return resisting_n_; }
  /// Where the tcp was when contact was declared.
  const Eigen::Vector3d& contactPoint() const { return p_world_contact_; }

 private:
  ContactSearchSettings settings_;
  ContactSearchState state_ = ContactSearchState::Idle;
  Eigen::Vector3d v_world_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d p_world_descend_goal_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d p_world_search_start_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d p_world_contact_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d search_direction_ = Eigen::Vector3d::UnitX();
  bool over_threshold_ = false;
  double over_since_s_ = 0.0;
  double travel_m_ = 0.0;
  double resisting_n_ = 0.0;
};

}  // namespace handover::control
