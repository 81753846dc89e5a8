// The robot description: what a user wrote in a robot YAML file, validated and with every number
// held as an exact rational (or a named symbol with an exact default). Nothing here is symbolic
// dynamics yet; generator/model turns a description into kinematics.
#pragma once

#include <ginac/ginac.h>

#include <array>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace recoverdyn {

// A scalar parameter: a constant, or a named design symbol with a default value.
// `value` is always exact (decimal text 0.333 is read as 333/1000).
struct Parameter {
  GiNaC::ex value;                  // exact default (a GiNaC rational, or an exact expression like pi/2)
  std::optional<std::string> symbol;  // design symbol name when the parameter stays symbolic
  // The expression the model uses: the symbol if there is one, else the value.
  GiNaC::ex expr;
};

using Vector3P = std::array<Parameter, 3>;

enum class Geometry { planar, spatial };
// attitude_controlled: paper 2's free-flying mode (eq. 27): the base attitude is a coordinate
// actuated by reaction wheels, the system CM stays fixed (linear momentum eliminated).
enum class BaseMode { fixed, floating, free_floating, attitude_controlled };
enum class JointType { revolute, prismatic };

const char* to_string(BaseMode mode);

// A rigid body's inertial data, in its own frame (the joint frame after the joint motion).
struct InertialData {
  Parameter mass;
  Vector3P com;  // CM position in the body frame
  // Inertia tensor about the CM in the body frame: [ixx, iyy, izz, ixy, ixz, iyz].
  // Planar robots only use izz.
  std::array<Parameter, 6> inertia;
};

// Where the joint sits in its parent body's frame: translation then fixed rotation
// R = Rz(yaw) Ry(pitch) Rx(roll) (URDF convention); the joint then moves along/about `axis`.
struct JointPlacement {
  Vector3P xyz;
  Vector3P rpy;
  std::array<GiNaC::ex, 3> axis;  // exact unit vector in the joint frame
  // The exact rotation when it is not Rz(yaw) Ry(pitch) Rx(roll) of three angles: a URDF joint
  // origin composed through fixed joints, or a DH row's Rx(alpha) Rz(theta). `rpy` then holds its
  // angles rounded to doubles' decimals (for printing and export only).
  std::optional<GiNaC::matrix> rotation;
};

// The placement's exact rotation: `rotation` when set, else rpy_rotation of the angles.
GiNaC::matrix placement_rotation(const JointPlacement& placement);

// A joint driven through a harmonic drive (paper 2, Fig. 2): motor i is mounted on link i-1 on
// the axis of joint i (assumption iii), its rotor CM on that axis (assumption ii); the gear
// output angle theta_m is a coordinate, and the rotor spins at omega_{i-1} + n theta_m_dot z (eq. 2).
struct MotorDescription {
  Parameter gear_ratio;           // n
  Parameter stiffness;            // k, torsion spring of the drive (eq. 16a)
  Parameter damping;              // b, drive damping (eq. 16b)
  Parameter rotor_mass;           // m_m
  Parameter rotor_inertia;        // I_m about the rotor axis
  Parameter rotor_inertia_transverse;  // about a transverse axis (spatial only; default 0)
};

enum class MotorModel {
  complete,  // rotor kinetic energy includes the carrying link's motion (De Luca 1998)
  reduced,   // rotor angular velocity n theta_m_dot z only (Spong 1987)
};

struct LinkDescription {
  std::string name;        // body name
  std::string joint_name;  // generalized coordinate name (q1, q2, ...)
  JointType joint_type = JointType::revolute;
  JointPlacement placement;
  InertialData inertial;
  bool actuated = true;
  std::optional<MotorDescription> motor;  // flexible joint (paper 2)
  int line = 0;  // source line of the link entry, for messages
  // Optional drive and load data (Khalil's SYMORO parameter set: IA_j, FV_j, FS_j, FX..CZ).
  // The reader only stores them; the rigid-body derivation does not use them. See
  // docs/description_format.md, "Drive and load data".
  std::optional<Parameter> rotor_inertia;     // IA_j: rotor inertia reflected to the joint
  std::optional<Parameter> viscous_friction;  // FV_j: tau_f = FV_j qd_j + FS_j sign(qd_j)
  std::optional<Parameter> coulomb_friction;  // FS_j
  // Wrench the environment exerts on the link, at the link frame origin, link-frame axes:
  // [fx, fy, fz, mx, my, mz].
  std::optional<std::array<Parameter, 6>> external_wrench;
  // Kinematic trees (Featherstone's parent array lambda(i)): the index in `links` of the body
  // this joint is mounted on, -1 for the base; unset, the previous link (a serial chain). Links
  // are listed parents first.
  std::optional<int> parent;
  // A branch on the base: the frame its first joint is placed in (base frame -> parent frame),
  // instead of the description's `mount` (planar: base.r0 along x).
  std::optional<JointPlacement> mount;
};

// A named point of a link (several end effectors of a tree: one per arm, per finger).
struct EndEffectorDescription {
  std::string name;
  int link = 0;  // index in `links`
  Vector3P xyz;  // in the link's frame
  int line = 0;
};

struct BaseDescription {
  BaseMode mode = BaseMode::fixed;
  InertialData inertial;  // meaningless for a fixed base
  // Floating mode: which base coordinates are actuated (thrusters / reaction wheels).
  std::map<std::string, bool> actuated;
  int line = 0;
};

struct RobotDescription {
  std::string name;
  std::string source_file;
  std::string description;
  Geometry geometry = Geometry::spatial;
  BaseDescription base;
  JointPlacement mount;  // base frame -> parent frame of joint 1
  Vector3P tip;          // end-effector point in the tip link's frame (planar: l_N + r_N along x)
  int tip_link = -1;     // link of `tip` (the end_effector kernel); -1: the last link
  // `end_effectors: {name: {link, xyz}}` in file order (the first is also `tip`); empty for a
  // description with the single `end_effector`.
  std::vector<EndEffectorDescription> end_effectors;
  std::vector<LinkDescription> links;
  std::optional<Vector3P> gravity;
  MotorModel motor_model = MotorModel::complete;
  bool flexible() const { return !links.empty() && links.front().motor.has_value(); }  // world-frame gravity acceleration (fixed bases only)
  // Design symbols: name -> (symbol, default value). Each declared once.
  std::map<std::string, GiNaC::symbol> symbols;
  std::map<std::string, GiNaC::ex> symbol_defaults;
  std::vector<std::string> symbol_order;  // declaration order, for deterministic output

  // The substitution that gives every symbol its default value (or an override).
  GiNaC::exmap default_substitution(const std::map<std::string, GiNaC::ex>& overrides = {}) const;
  std::size_t joint_count() const { return links.size(); }
  // Parent of link k (-1: the base), with the serial default resolved.
  int parent(std::size_t k) const { return links[k].parent.value_or(static_cast<int>(k) - 1); }
  // Does some link branch off another than the previous one (several children on one body)?
  bool is_tree() const;
  std::size_t tip_index() const { return tip_link < 0 ? links.size() - 1 : static_cast<std::size_t>(tip_link); }
};

}  // namespace recoverdyn
