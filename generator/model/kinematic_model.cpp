#include "generator/model/kinematic_model.hpp"

#include <cmath>
#include <stdexcept>

namespace recoverdyn {

using namespace GiNaC;

namespace {

matrix column(const ex& x, const ex& y, const ex& z) { return matrix{{x}, {y}, {z}}; }

matrix mat(const ex& e) { return ex_to<matrix>(e.evalm()); }

matrix vec(const Vector3P& v) { return column(v[0].expr, v[1].expr, v[2].expr); }

matrix inertia_matrix(const std::array<Parameter, 6>& i) {
  return matrix{{i[0].expr, i[3].expr, i[4].expr}, {i[3].expr, i[1].expr, i[5].expr}, {i[4].expr, i[5].expr, i[2].expr}};
}

}  // namespace

std::vector<Coordinate> KinematicModel::coordinates() const {
  std::vector<Coordinate> all = joints;
  all.insert(all.end(), motors.begin(), motors.end());
  return all;
}

bool KinematicModel::supports(std::size_t j, std::size_t k) const {
  for (int a = static_cast<int>(k); a >= 0; a = parents[static_cast<std::size_t>(a)])
    if (a == static_cast<int>(j)) return true;
  return false;
}

bool KinematicModel::is_tree() const {
  for (std::size_t k = 0; k < parents.size(); ++k)
    if (parents[k] != static_cast<int>(k) - 1) return true;
  return false;
}

std::size_t KinematicModel::branch_root(std::size_t k) const {
  while (parents[k] >= 0) k = static_cast<std::size_t>(parents[k]);
  return k;
}

KinematicModel build_kinematics(const RobotDescription& robot) {
  KinematicModel m;
  m.geometry = robot.geometry;
  m.base_mode = robot.base.mode;
  const std::size_t n_joints = robot.links.size();
  for (const auto& link : robot.links) {
    CoordinateKind kind = link.joint_type == JointType::revolute ? CoordinateKind::revolute : CoordinateKind::prismatic;
    // A flexible joint's link coordinate is driven through the spring only; its motor is actuated.
    m.joints.push_back(make_coordinate(link.joint_name, kind, false, link.actuated && !link.motor));
  }
  if (robot.flexible())
    for (std::size_t k = 0; k < n_joints; ++k)
      m.motors.push_back(make_coordinate("theta_m" + std::to_string(k + 1), CoordinateKind::motor, false,
                                         robot.links[k].actuated));
  const std::size_t n = n_joints + m.motors.size();  // Jacobian columns

  BodyKinematics base;
  base.name = "base";
  base.mass = robot.base.inertial.mass.expr;
  base.rotation = ex_to<matrix>(unit_matrix(3));
  base.origin = column(0, 0, 0);
  base.com = column(0, 0, 0);
  base.inertia = inertia_matrix(robot.base.inertial.inertia);
  base.linear_jacobian = matrix(3, n);
  base.angular_jacobian = matrix(3, n);
  m.bodies.push_back(base);
  m.total_mass = base.mass;

  for (std::size_t k = 0; k < n_joints; ++k) m.parents.push_back(robot.parent(k));
  for (std::size_t k = 0; k < n_joints; ++k) {
    const LinkDescription& link = robot.links[k];
    // Parent frame of a joint on the base: its branch's mount frame.
    const int p = m.parents[k];
    const JointPlacement& mount = link.mount ? *link.mount : robot.mount;
    const matrix parent_rotation = p < 0 ? placement_rotation(mount) : m.bodies[static_cast<std::size_t>(p) + 1].rotation;
    const matrix parent_origin = p < 0 ? vec(mount.xyz) : m.bodies[static_cast<std::size_t>(p) + 1].origin;
    const Coordinate& q = m.joints[k];
    const JointPlacement& pl = link.placement;
    matrix joint_rotation = parent_rotation.mul(placement_rotation(pl));
    matrix joint_origin = parent_origin.add(parent_rotation.mul(vec(pl.xyz)));
    matrix local_axis = column(pl.axis[0], pl.axis[1], pl.axis[2]);
    matrix axis = joint_rotation.mul(local_axis);
    if (link.motor) {
      // Rotor k: on the parent body, on joint k's axis at the joint (paper 2 assumptions ii, iii).
      const MotorDescription& motor = *link.motor;
      BodyKinematics rotor;
      rotor.name = "rotor" + std::to_string(k + 1);
      rotor.mass = motor.rotor_mass.expr;
      rotor.rotation = joint_rotation;
      rotor.origin = joint_origin;
      rotor.com = joint_origin;
      // Axisymmetric rotor: I = It 1 + (Im - It) a a^T with a the joint axis (base frame).
      const ex& im = motor.rotor_inertia.expr;
      const ex& it = motor.rotor_inertia_transverse.expr;
      if (robot.geometry == Geometry::planar) {
        rotor.inertia = matrix{{0, 0, 0}, {0, 0, 0}, {0, 0, im}};
      } else {
        rotor.inertia = mat(ex_to<matrix>(unit_matrix(3)).mul_scalar(it).add(axis.mul(axis.transpose()).mul_scalar(im - it)));
      }
      rotor.ignores_base_rotation = robot.motor_model == MotorModel::reduced;
      rotor.linear_jacobian = matrix(3, n);
      rotor.angular_jacobian = matrix(3, n);
      for (std::size_t j = 0; j < k; ++j) {
        if (p < 0 || !m.supports(j, static_cast<std::size_t>(p))) continue;  // the rotor rides on link p
        matrix v = m.joints[j].kind == CoordinateKind::revolute
                       ? cross(m.joint_axes[j], mat(rotor.com.sub(m.joint_origins[j])))
                       : m.joint_axes[j];
        for (int r = 0; r < 3; ++r) {
          rotor.linear_jacobian(r, j) = v(r, 0);
          if (robot.motor_model == MotorModel::complete && m.joints[j].kind == CoordinateKind::revolute)
            rotor.angular_jacobian(r, j) = m.joint_axes[j](r, 0);
        }
      }
      // spin: n_k theta_m_k_dot about the joint axis (eq. 2)
      for (int r = 0; r < 3; ++r) rotor.angular_jacobian(r, n_joints + k) = motor.gear_ratio.expr * axis(r, 0);
      m.total_mass += rotor.mass;
      m.rotors.push_back(rotor);
    }
    BodyKinematics body;
    body.name = link.name;
    body.mass = link.inertial.mass.expr;
    if (q.kind == CoordinateKind::revolute) {
      body.rotation = joint_rotation.mul(axis_rotation(pl.axis, q.c, q.s));
      body.origin = joint_origin;
    } else {
      body.rotation = joint_rotation;
      body.origin = joint_origin.add(axis.mul_scalar(q.q));
    }
    body.com = body.origin.add(body.rotation.mul(vec(link.inertial.com)));
    matrix local_inertia = inertia_matrix(link.inertial.inertia);
    if (robot.geometry == Geometry::planar) {
      // only izz matters; rotations are about z, so it is frame-invariant
      body.inertia = local_inertia;
    } else {
      body.inertia = body.rotation.mul(local_inertia).mul(body.rotation.transpose());
    }
    m.joint_axes.push_back(axis);
    m.joint_origins.push_back(joint_origin);
    m.total_mass += body.mass;
    m.bodies.push_back(body);
  }
  // Tip of the tip link (the last one): planar l_N + r_N along its x axis; spatial: its frame origin.
  const std::size_t tip = robot.tip_index();
  m.end_effector = m.bodies[tip + 1].origin.add(m.bodies[tip + 1].rotation.mul(vec(robot.tip)));

  // Jacobians: column j of body k (j an ancestor of k or k itself).
  auto jacobians = [&](const matrix& point, matrix& jv, matrix& jw, std::size_t last) {
    jv = matrix(3, n);
    jw = matrix(3, n);
    for (std::size_t j = 0; j <= last && j < n_joints; ++j) {
      if (!m.supports(j, last)) continue;
      matrix v = m.joints[j].kind == CoordinateKind::revolute
                     ? cross(m.joint_axes[j], mat(point.sub(m.joint_origins[j])))
                     : m.joint_axes[j];
      for (int r = 0; r < 3; ++r) {
        jv(r, j) = v(r, 0);
        jw(r, j) = m.joints[j].kind == CoordinateKind::revolute ? m.joint_axes[j](r, 0) : ex(0);
      }
    }
  };
  for (std::size_t k = 1; k <= n_joints; ++k)
    jacobians(m.bodies[k].com, m.bodies[k].linear_jacobian, m.bodies[k].angular_jacobian, k - 1);
  matrix unused;
  jacobians(m.end_effector, m.end_effector_jacobian, unused, tip);
  for (const auto& e : robot.end_effectors) {
    KinematicModel::Point point;
    point.name = e.name;
    point.link = e.link;
    const BodyKinematics& b = m.bodies[static_cast<std::size_t>(e.link) + 1];
    point.position = b.origin.add(b.rotation.mul(vec(e.xyz)));
    jacobians(point.position, point.jacobian, unused, static_cast<std::size_t>(e.link));
    m.end_effectors.push_back(point);
  }
  return m;
}

}  // namespace recoverdyn
