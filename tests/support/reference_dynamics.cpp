#include "tests/support/reference_dynamics.hpp"

#include <Eigen/Geometry>

#include <cmath>
#include <stdexcept>

namespace recoverdyn::reference {

using Eigen::Matrix3d;
using Eigen::MatrixXd;
using Eigen::Vector3d;
using Eigen::VectorXd;

namespace {

Matrix3d rotation_z(double angle) { return Eigen::AngleAxisd(angle, Vector3d::UnitZ()).toRotationMatrix(); }

}  // namespace

NewtonEulerResult newton_euler(const NumericRobot& robot, const BaseMotion& base, const VectorXd& q,
                               const VectorXd& qd, const VectorXd& qdd, bool with_gravity) {
  const std::size_t n = robot.joint_count();
  if (static_cast<std::size_t>(q.size()) != n || static_cast<std::size_t>(qd.size()) != n ||
      static_cast<std::size_t>(qdd.size()) != n)
    throw std::invalid_argument("newton_euler: wrong joint vector sizes");
  const Vector3d g = with_gravity ? robot.gravity : Vector3d::Zero();
  NewtonEulerResult out;
  out.joint_forces = VectorXd::Zero(static_cast<Eigen::Index>(n));

  BodyState b0;
  b0.rotation = base.rotation;
  b0.origin = base.position;
  b0.com = base.position;
  b0.com_velocity = base.velocity;
  b0.angular_velocity = base.angular_velocity;
  b0.inertia = base.rotation * robot.base.inertia * base.rotation.transpose();
  b0.mass = robot.base.mass;
  out.bodies.push_back(b0);

  // Forward pass, parents first. The parent "frame" of a joint on the base is its branch's
  // mount frame, rigidly on the base.
  std::vector<Matrix3d> rotations(n);
  std::vector<Vector3d> origins(n), ws(n), alphas(n), vs(n), as(n);
  std::vector<Vector3d> joint_point(n), joint_axis(n), link_force(n), link_moment(n), cm(n);
  for (std::size_t k = 0; k < n; ++k) {
    const NumericJoint& joint = robot.joints[k];
    const NumericBody& link = robot.links[k];
    const Eigen::Index i = static_cast<Eigen::Index>(k);
    const int p = robot.parent(k);
    if (p >= static_cast<int>(k) || p < -1) throw std::invalid_argument("newton_euler: a joint's parent must be listed before it");
    Matrix3d parent_rotation;
    Vector3d parent_origin, parent_w, parent_alpha, parent_v, parent_a;
    if (p < 0) {
      const NumericMount mount = joint.mount.value_or(NumericMount{robot.mount_xyz, robot.mount_rotation});
      parent_rotation = base.rotation * mount.rotation;
      parent_origin = base.position + base.rotation * mount.xyz;
      parent_w = base.angular_velocity;
      parent_alpha = base.angular_acceleration;
      parent_v = base.velocity + parent_w.cross(parent_origin - base.position);
      parent_a = base.acceleration + parent_alpha.cross(parent_origin - base.position) +
                 parent_w.cross(parent_w.cross(parent_origin - base.position));
    } else {
      const std::size_t pp = static_cast<std::size_t>(p);
      parent_rotation = rotations[pp];
      parent_origin = origins[pp];
      parent_w = ws[pp];
      parent_alpha = alphas[pp];
      parent_v = vs[pp];
      parent_a = as[pp];
    }
    Vector3d r = parent_rotation * joint.xyz;
    Vector3d o_joint = parent_origin + r;
    Matrix3d joint_rotation = parent_rotation * joint.rotation;
    Vector3d z = joint_rotation * joint.axis;  // fixed on the parent: dz/dt = w_parent x z
    Vector3d v_joint = parent_v + parent_w.cross(r);
    Vector3d a_joint = parent_a + parent_alpha.cross(r) + parent_w.cross(parent_w.cross(r));
    Matrix3d rotation;
    Vector3d origin, w, alpha, v, a;
    if (joint.revolute) {
      rotation = joint_rotation * Eigen::AngleAxisd(q[i], joint.axis.normalized()).toRotationMatrix();
      origin = o_joint;
      w = parent_w + z * qd[i];
      alpha = parent_alpha + z * qdd[i] + parent_w.cross(z) * qd[i];
      v = v_joint;
      a = a_joint;
    } else {
      Vector3d d = z * q[i];
      rotation = joint_rotation;
      origin = o_joint + d;
      w = parent_w;
      alpha = parent_alpha;
      v = v_joint + parent_w.cross(d) + z * qd[i];
      a = a_joint + parent_alpha.cross(d) + parent_w.cross(parent_w.cross(d)) + 2 * parent_w.cross(z) * qd[i] +
          z * qdd[i];
    }
    Vector3d rc = rotation * link.com;
    Vector3d c = origin + rc;
    Vector3d vc = v + w.cross(rc);
    Vector3d ac = a + alpha.cross(rc) + w.cross(w.cross(rc));
    Matrix3d inertia = rotation * link.inertia * rotation.transpose();
    // Newton and Euler for the link about its CM.
    link_force[k] = link.mass * (ac - g);
    link_moment[k] = inertia * alpha + w.cross(inertia * w);
    joint_point[k] = o_joint;
    joint_axis[k] = z;
    cm[k] = c;
    BodyState s;
    s.rotation = rotation;
    s.origin = origin;
    s.com = c;
    s.com_velocity = vc;
    s.angular_velocity = w;
    s.inertia = inertia;
    s.mass = link.mass;
    out.bodies.push_back(s);
    rotations[k] = rotation;
    origins[k] = origin;
    ws[k] = w;
    alphas[k] = alpha;
    vs[k] = v;
    as[k] = a;
  }
  const std::size_t tip = robot.tip_index();
  out.end_effector = origins[tip] + rotations[tip] * robot.tip;
  for (const auto& e : robot.end_effectors) out.end_effectors.push_back(origins[e.link] + rotations[e.link] * e.xyz);

  // Backward pass, children first: f, m = force and moment (about the joint point) that joint k
  // transmits to its subtree. Each body collects from the joints mounted on it the sum of
  // their forces, of their moments, and of the moments of their forces about its own reference
  // point (its joint point; the base CM for the base, slot n).
  std::vector<Vector3d> child_force(n + 1, Vector3d::Zero()), child_moment(n + 1, Vector3d::Zero()),
      child_lever(n + 1, Vector3d::Zero());
  for (std::size_t kk = n; kk-- > 0;) {
    Vector3d f = link_force[kk] + child_force[kk];
    Vector3d m = link_moment[kk] + (cm[kk] - joint_point[kk]).cross(link_force[kk]) + child_moment[kk] + child_lever[kk];
    out.joint_forces[static_cast<Eigen::Index>(kk)] = robot.joints[kk].revolute ? joint_axis[kk].dot(m) : joint_axis[kk].dot(f);
    const int p = robot.parent(kk);
    const std::size_t slot = p < 0 ? n : static_cast<std::size_t>(p);
    const Vector3d about = p < 0 ? base.position : joint_point[slot];
    child_force[slot] += f;
    child_moment[slot] += m;
    child_lever[slot] += (joint_point[kk] - about).cross(f);
  }
  // The base: its own Newton-Euler plus what the joints on it transmit, about the base CM.
  out.base_force = robot.base.mass * (base.acceleration - g) + child_force[n];
  out.base_torque = b0.inertia * base.angular_acceleration + base.angular_velocity.cross(b0.inertia * base.angular_velocity) +
                    child_moment[n] + child_lever[n];
  return out;
}

std::size_t ReferenceModel::eliminated_dim() const {
  switch (robot_.mode) {
    case BaseMode::fixed:
    case BaseMode::floating: return 0;
    case BaseMode::free_floating: return robot_.base_dim();
    default: return robot_.planar ? 2 : 3;  // attitude-controlled: the base translation only
  }
}

std::size_t ReferenceModel::position_dim() const {
  const std::size_t n = robot_.joint_count();
  if (robot_.mode == BaseMode::fixed) return n;
  // planar base rotations are coordinates (theta0); spatial base rows are quasi-velocities
  if (robot_.planar) return robot_.base_dim() - eliminated_dim() + n;
  return n;
}

std::size_t ReferenceModel::velocity_dim() const {
  return robot_.base_dim() - eliminated_dim() + robot_.joint_count();
}

// Base motion at the identity pose for a body twist nu_b = (v, w) in base-frame components and
// its time derivative: a = dv/dt + w x v (the frame turns), alpha = dw/dt.
BaseMotion ReferenceModel::body_twist_motion(const VectorXd& nu, const VectorXd& nu_dot) const {
  BaseMotion m;
  if (robot_.planar) {
    m.velocity = Vector3d(nu[0], nu[1], 0);
    m.angular_velocity = Vector3d(0, 0, nu[2]);
    m.acceleration = Vector3d(nu_dot[0], nu_dot[1], 0);
    m.angular_acceleration = Vector3d(0, 0, nu_dot[2]);
  } else {
    m.velocity = nu.segment<3>(0);
    m.angular_velocity = nu.segment<3>(3);
    m.acceleration = nu_dot.segment<3>(0);
    m.angular_acceleration = nu_dot.segment<3>(3);
  }
  m.acceleration += m.angular_velocity.cross(m.velocity);
  return m;
}

VectorXd ReferenceModel::generalized_body_twist(const NewtonEulerResult& r) const {
  const Eigen::Index nb = static_cast<Eigen::Index>(robot_.base_dim());
  VectorXd out(nb + r.joint_forces.size());
  if (robot_.planar) out.head<3>() << r.base_force.x(), r.base_force.y(), r.base_torque.z();
  else out.head<6>() << r.base_force, r.base_torque;
  out.tail(r.joint_forces.size()) = r.joint_forces;
  return out;
}

MatrixXd ReferenceModel::full_inertia(const VectorXd& joint_q) const {
  const Eigen::Index n = static_cast<Eigen::Index>(robot_.joint_count());
  const Eigen::Index nb = static_cast<Eigen::Index>(robot_.base_dim());
  MatrixXd H(nb + n, nb + n);
  VectorXd zero_nu = VectorXd::Zero(nb + n);
  for (Eigen::Index j = 0; j < nb + n; ++j) {
    VectorXd e = VectorXd::Unit(nb + n, j);
    NewtonEulerResult r = newton_euler(robot_, body_twist_motion(zero_nu, e), joint_q, VectorXd::Zero(n),
                                       e.tail(n), false);
    H.col(j) = generalized_body_twist(r);
  }
  return H;
}

VectorXd ReferenceModel::full_bias(const VectorXd& joint_q, const VectorXd& nu) const {
  const Eigen::Index n = static_cast<Eigen::Index>(robot_.joint_count());
  VectorXd zero = VectorXd::Zero(nu.size());
  NewtonEulerResult r = newton_euler(robot_, body_twist_motion(nu, zero), joint_q, nu.tail(n), VectorXd::Zero(n), false);
  return generalized_body_twist(r);
}

MatrixXd ReferenceModel::reduced_inertia(const VectorXd& joint_q) const {
  const Eigen::Index n = static_cast<Eigen::Index>(robot_.joint_count());
  const Eigen::Index nb = static_cast<Eigen::Index>(robot_.base_dim());
  MatrixXd H = full_inertia(joint_q);
  MatrixXd Hbb = H.topLeftCorner(nb, nb), Hbq = H.topRightCorner(nb, n), Hqq = H.bottomRightCorner(n, n);
  return Hqq - Hbq.transpose() * Hbb.ldlt().solve(Hbq);
}

ReferenceDynamics ReferenceModel::evaluate(const VectorXd& q, const VectorXd& qd) const {
  const Eigen::Index n = static_cast<Eigen::Index>(robot_.joint_count());
  if (static_cast<std::size_t>(q.size()) != position_dim() || static_cast<std::size_t>(qd.size()) != velocity_dim())
    throw std::invalid_argument("ReferenceModel::evaluate: wrong state size");
  ReferenceDynamics out;
  switch (robot_.mode) {
    case BaseMode::fixed: {
      BaseMotion rest;
      out.H.resize(n, n);
      for (Eigen::Index j = 0; j < n; ++j)
        out.H.col(j) = newton_euler(robot_, rest, q, VectorXd::Zero(n), VectorXd::Unit(n, j), false).joint_forces;
      NewtonEulerResult moving = newton_euler(robot_, rest, q, qd, VectorXd::Zero(n), false);
      out.bias = moving.joint_forces;
      out.end_effector = moving.end_effector;
      out.end_effectors = moving.end_effectors;
      if (!robot_.gravity.isZero())
        out.gravity = newton_euler(robot_, rest, q, VectorXd::Zero(n), VectorXd::Zero(n), true).joint_forces;
      break;
    }
    case BaseMode::floating: {
      if (robot_.planar) {
        // World-frame coordinates (x0, y0, theta0): Newton-Euler directly in the world.
        VectorXd jq = q.tail(n), jqd = qd.tail(n);
        auto motion = [&](const Eigen::Vector3d& rates, const Eigen::Vector3d& accelerations) {
          BaseMotion m;
          m.rotation = rotation_z(q[2]);
          m.position = Vector3d(q[0], q[1], 0);
          m.velocity = Vector3d(rates[0], rates[1], 0);
          m.angular_velocity = Vector3d(0, 0, rates[2]);
          m.acceleration = Vector3d(accelerations[0], accelerations[1], 0);
          m.angular_acceleration = Vector3d(0, 0, accelerations[2]);
          return m;
        };
        auto forces = [&](const NewtonEulerResult& r) {
          VectorXd f(3 + n);
          f.head<3>() << r.base_force.x(), r.base_force.y(), r.base_torque.z();
          f.tail(n) = r.joint_forces;
          return f;
        };
        out.H.resize(3 + n, 3 + n);
        for (Eigen::Index j = 0; j < 3 + n; ++j) {
          VectorXd e = VectorXd::Unit(3 + n, j);
          out.H.col(j) = forces(newton_euler(robot_, motion(Vector3d::Zero(), e.head<3>()), jq, VectorXd::Zero(n),
                                             e.tail(n), false));
        }
        NewtonEulerResult moving =
            newton_euler(robot_, motion(qd.head<3>(), Vector3d::Zero()), jq, jqd, VectorXd::Zero(n), false);
        out.bias = forces(moving);
        // the generator reports the tip in the base frame
        out.end_effector = rotation_z(q[2]).transpose() * (moving.end_effector - Vector3d(q[0], q[1], 0));
        for (const Vector3d& e : moving.end_effectors)
          out.end_effectors.push_back(rotation_z(q[2]).transpose() * (e - Vector3d(q[0], q[1], 0)));
      } else {
        out.H = full_inertia(q);
        out.bias = full_bias(q, qd);
        const NewtonEulerResult at_rest = newton_euler(robot_, BaseMotion{}, q, VectorXd::Zero(n), VectorXd::Zero(n), false);
        out.end_effector = at_rest.end_effector;
        out.end_effectors = at_rest.end_effectors;
      }
      break;
    }
    default: {
      // The base (free-floating: all of it; attitude-controlled: its translation) is eliminated
      // by zero momentum. Body-twist order: eliminated components first, then the kept base
      // components and the joints (the model's coordinates).
      const Eigen::Index ne = static_cast<Eigen::Index>(eliminated_dim());
      const Eigen::Index nr = static_cast<Eigen::Index>(velocity_dim());
      const VectorXd jq = q.tail(n);
      out.full_H = full_inertia(jq);
      MatrixXd E = out.full_H.topLeftCorner(ne, ne), R = out.full_H.topRightCorner(ne, nr);
      Eigen::LDLT<MatrixXd> eliminated(E);
      out.H = out.full_H.bottomRightCorner(nr, nr) - R.transpose() * eliminated.solve(R);
      VectorXd nu(ne + nr);
      nu << -eliminated.solve(R * qd), qd;
      out.base_twist = nu.head(static_cast<Eigen::Index>(robot_.base_dim()));
      VectorXd c = full_bias(jq, nu);
      out.bias = c.tail(nr) - R.transpose() * eliminated.solve(c.head(ne));
      const NewtonEulerResult at_rest = newton_euler(robot_, BaseMotion{}, jq, VectorXd::Zero(n), VectorXd::Zero(n), false);
      out.end_effector = at_rest.end_effector;
      out.end_effectors = at_rest.end_effectors;
      break;
    }
  }
  return out;
}

std::pair<Vector3d, Vector3d> ReferenceModel::momentum(const VectorXd& joint_q, const VectorXd& base_twist,
                                                       const VectorXd& qd) const {
  const Eigen::Index n = static_cast<Eigen::Index>(robot_.joint_count());
  NewtonEulerResult r = newton_euler(robot_, body_twist_motion(base_twist, VectorXd::Zero(base_twist.size())), joint_q,
                                     qd, VectorXd::Zero(n), false);
  Vector3d linear = Vector3d::Zero(), angular = Vector3d::Zero();
  const Vector3d about = r.bodies[0].com;
  for (const BodyState& b : r.bodies) {
    linear += b.mass * b.com_velocity;
    angular += (b.com - about).cross(b.mass * b.com_velocity) + b.inertia * b.angular_velocity;
  }
  return {linear, angular};
}

VectorXd christoffel_bias_by_differences(const std::function<MatrixXd(const VectorXd&)>& inertia, const VectorXd& q,
                                         const VectorXd& qd, double step) {
  const Eigen::Index n = q.size();
  std::vector<MatrixXd> dH(static_cast<std::size_t>(n));
  for (Eigen::Index k = 0; k < n; ++k) {
    auto at = [&](double offset) {
      VectorXd p = q;
      p[k] += offset;
      return inertia(p);
    };
    // 4th-order central difference: error O(h^4), round-off O(eps / h).
    dH[static_cast<std::size_t>(k)] = (-at(2 * step) + 8 * at(step) - 8 * at(-step) + at(-2 * step)) / (12 * step);
  }
  VectorXd bias = VectorXd::Zero(n);
  for (Eigen::Index i = 0; i < n; ++i)
    for (Eigen::Index j = 0; j < n; ++j)
      for (Eigen::Index k = 0; k < n; ++k) {
        double c = 0.5 * (dH[static_cast<std::size_t>(k)](i, j) + dH[static_cast<std::size_t>(j)](i, k) -
                          dH[static_cast<std::size_t>(i)](j, k));
        bias[i] += c * qd[j] * qd[k];
      }
  return bias;
}

}  // namespace recoverdyn::reference
