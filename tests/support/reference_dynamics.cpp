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

class ParameterValues {
 public:
  ParameterValues(const RobotDescription& robot, const std::map<std::string, double>& overrides) {
    for (const auto& [name, sym] : robot.symbols) {
      auto it = overrides.find(name);
      substitution_[sym] = it != overrides.end() ? GiNaC::ex(GiNaC::numeric(it->second)) : robot.symbol_defaults.at(name);
    }
    for (const auto& [name, value] : overrides)
      if (!robot.symbols.count(name)) throw std::invalid_argument("unknown symbol " + name);
  }
  double operator()(const GiNaC::ex& e) const {
    GiNaC::ex v = GiNaC::evalf(e.subs(substitution_));
    if (!GiNaC::is_a<GiNaC::numeric>(v)) throw std::invalid_argument("parameter does not evaluate to a number");
    return GiNaC::ex_to<GiNaC::numeric>(v).to_double();
  }
  double operator()(const Parameter& p) const { return (*this)(p.expr); }
  Vector3d operator()(const Vector3P& v) const { return Vector3d((*this)(v[0]), (*this)(v[1]), (*this)(v[2])); }

 private:
  GiNaC::exmap substitution_;
};

// URDF convention R = Rz(yaw) Ry(pitch) Rx(roll), in doubles (no exact snapping).
Matrix3d rpy(const Vector3d& a) {
  return (Eigen::AngleAxisd(a.z(), Vector3d::UnitZ()) * Eigen::AngleAxisd(a.y(), Vector3d::UnitY()) *
          Eigen::AngleAxisd(a.x(), Vector3d::UnitX()))
      .toRotationMatrix();
}

NumericBody body(const InertialData& in, const ParameterValues& value, bool planar) {
  NumericBody b;
  b.mass = value(in.mass);
  b.com = value(in.com);
  if (planar) {
    b.inertia(2, 2) = value(in.inertia[2]);  // planar bodies only have izz
  } else {
    // [ixx, iyy, izz, ixy, ixz, iyz]
    double ixx = value(in.inertia[0]), iyy = value(in.inertia[1]), izz = value(in.inertia[2]);
    double ixy = value(in.inertia[3]), ixz = value(in.inertia[4]), iyz = value(in.inertia[5]);
    b.inertia << ixx, ixy, ixz, ixy, iyy, iyz, ixz, iyz, izz;
  }
  return b;
}

Matrix3d rotation_z(double angle) { return Eigen::AngleAxisd(angle, Vector3d::UnitZ()).toRotationMatrix(); }

}  // namespace

NumericRobot numeric_robot(const RobotDescription& robot, const std::map<std::string, double>& overrides) {
  ParameterValues value(robot, overrides);
  NumericRobot r;
  r.planar = robot.geometry == Geometry::planar;
  r.mode = robot.base.mode;
  if (r.mode != BaseMode::fixed) {
    r.base = body(robot.base.inertial, value, r.planar);
    r.base.com.setZero();  // the base frame origin is the base CM by convention
  }
  r.mount_xyz = value(robot.mount.xyz);
  r.mount_rotation = rpy(value(robot.mount.rpy));
  for (const auto& link : robot.links) {
    NumericJoint j;
    j.xyz = value(link.placement.xyz);
    j.rotation = rpy(value(link.placement.rpy));
    j.axis = Vector3d(value(link.placement.axis[0]), value(link.placement.axis[1]), value(link.placement.axis[2]));
    j.revolute = link.joint_type == JointType::revolute;
    r.joints.push_back(j);
    r.links.push_back(body(link.inertial, value, r.planar));
  }
  if (robot.gravity) r.gravity = value(*robot.gravity);
  r.tip = value(robot.tip);
  return r;
}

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

  // Forward pass. The parent "frame" of joint 1 is the mount frame, rigidly on the base.
  Matrix3d parent_rotation = base.rotation * robot.mount_rotation;
  Vector3d parent_origin = base.position + base.rotation * robot.mount_xyz;
  Vector3d parent_w = base.angular_velocity, parent_alpha = base.angular_acceleration;
  Vector3d parent_v = base.velocity + parent_w.cross(parent_origin - base.position);
  Vector3d parent_a = base.acceleration + parent_alpha.cross(parent_origin - base.position) +
                      parent_w.cross(parent_w.cross(parent_origin - base.position));

  std::vector<Vector3d> joint_point(n), joint_axis(n), link_force(n), link_moment(n), cm(n);
  for (std::size_t k = 0; k < n; ++k) {
    const NumericJoint& joint = robot.joints[k];
    const NumericBody& link = robot.links[k];
    const Eigen::Index i = static_cast<Eigen::Index>(k);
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
    parent_rotation = rotation;
    parent_origin = origin;
    parent_w = w;
    parent_alpha = alpha;
    parent_v = v;
    parent_a = a;
  }
  out.end_effector = parent_origin + parent_rotation * robot.tip;

  // Backward pass: f, n = force and moment (about the joint point) that joint k transmits to
  // the subtree of links k..N.
  Vector3d f_next = Vector3d::Zero(), n_next = Vector3d::Zero(), p_next = Vector3d::Zero();
  for (std::size_t kk = n; kk-- > 0;) {
    Vector3d f = link_force[kk] + f_next;
    Vector3d m = link_moment[kk] + (cm[kk] - joint_point[kk]).cross(link_force[kk]) + n_next +
                 (p_next - joint_point[kk]).cross(f_next);
    out.joint_forces[static_cast<Eigen::Index>(kk)] = robot.joints[kk].revolute ? joint_axis[kk].dot(m) : joint_axis[kk].dot(f);
    f_next = f;
    n_next = m;
    p_next = joint_point[kk];
  }
  // The base: its own Newton-Euler plus what joint 1 transmits, about the base CM.
  out.base_force = robot.base.mass * (base.acceleration - g) + f_next;
  out.base_torque = b0.inertia * base.angular_acceleration + base.angular_velocity.cross(b0.inertia * base.angular_velocity) +
                    n_next + (p_next - base.position).cross(f_next);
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
      } else {
        out.H = full_inertia(q);
        out.bias = full_bias(q, qd);
        out.end_effector = newton_euler(robot_, BaseMotion{}, q, VectorXd::Zero(n), VectorXd::Zero(n), false).end_effector;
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
      out.end_effector = newton_euler(robot_, BaseMotion{}, jq, VectorXd::Zero(n), VectorXd::Zero(n), false).end_effector;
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
