#include "generator/dynamics/mass_matrix.hpp"

namespace recoverdyn {

using namespace GiNaC;

matrix block(const matrix& m, unsigned r0, unsigned c0, unsigned rows, unsigned cols) {
  matrix b(rows, cols);
  for (unsigned i = 0; i < rows; ++i)
    for (unsigned j = 0; j < cols; ++j) b(i, j) = m(r0 + i, c0 + j);
  return b;
}

MassMatrixBlocks mass_matrix_blocks(const KinematicModel& model, bool include_base) {
  const bool planar = model.geometry == Geometry::planar;
  const unsigned n = static_cast<unsigned>(model.joints.size() + model.motors.size());
  MassMatrixBlocks out;
  if (include_base) {
    out.linear_dim = planar ? 2 : 3;
    out.angular_dim = planar ? 1 : 3;
  }
  const unsigned nb = static_cast<unsigned>(out.linear_dim + out.angular_dim);
  const unsigned dim = nb + n;
  // Rows of the velocity Jacobians that carry kinetic energy: planar x, y (linear) and z (angular).
  std::vector<unsigned> linear_rows = planar ? std::vector<unsigned>{0, 1} : std::vector<unsigned>{0, 1, 2};
  std::vector<unsigned> angular_rows = planar ? std::vector<unsigned>{2} : std::vector<unsigned>{0, 1, 2};

  exvector h(dim * dim, ex(0));
  const std::size_t first_body = include_base ? 0 : 1;
  std::vector<const BodyKinematics*> bodies;
  for (std::size_t k = first_body; k < model.bodies.size(); ++k) bodies.push_back(&model.bodies[k]);
  for (const auto& rotor : model.rotors) bodies.push_back(&rotor);
  for (std::size_t index = 0; index < bodies.size(); ++index) {
    const BodyKinematics& b = *bodies[index];
    const bool is_base = include_base && index == 0;
    if (b.mass.is_zero() && b.inertia.is_zero_matrix()) continue;
    // Full Jacobians (3 x dim): v = v0 + w0 x com + Jv qdot, w = w0 + Jw qdot.
    matrix jv(3, dim), jw(3, dim);
    if (include_base) {
      for (unsigned r = 0; r < static_cast<unsigned>(out.linear_dim); ++r) jv(r, r) = 1;
      matrix minus_skew = skew(b.com).mul_scalar(-1);
      if (planar) {
        jv(0, 2) = minus_skew(0, 2);  // w0 x com, w0 along z
        jv(1, 2) = minus_skew(1, 2);
        if (!b.ignores_base_rotation) jw(2, 2) = 1;
      } else {
        for (unsigned r = 0; r < 3; ++r)
          for (unsigned c = 0; c < 3; ++c) jv(r, 3 + c) = minus_skew(r, c);
        if (!b.ignores_base_rotation)
          for (unsigned r = 0; r < 3; ++r) jw(r, 3 + r) = 1;
      }
    }
    if (!is_base) {
      for (unsigned r = 0; r < 3; ++r)
        for (unsigned j = 0; j < n; ++j) {
          jv(r, nb + j) = b.linear_jacobian(r, j);
          jw(r, nb + j) = b.angular_jacobian(r, j);
        }
    }
    for (unsigned i = 0; i < dim; ++i)
      for (unsigned j = i; j < dim; ++j) {
        ex lin = 0;
        for (unsigned r : linear_rows) lin += jv(r, i) * jv(r, j);
        ex ang = 0;
        for (unsigned r : angular_rows)
          for (unsigned s : angular_rows) ang += jw(r, i) * b.inertia(r, s) * jw(s, j);
        ex term = b.mass * lin + ang;
        if (!term.is_zero()) h[i * dim + j] += term;
      }
  }
  out.full = matrix(dim, dim);
  for (unsigned i = 0; i < dim; ++i)
    for (unsigned j = i; j < dim; ++j) {
      out.full(i, j) = h[i * dim + j];
      out.full(j, i) = h[i * dim + j];
    }
  return out;
}

}  // namespace recoverdyn
