#include "sinew/kinematics/forward_kinematics.hpp"

namespace sinew {

namespace {

// The axis's amount (rad or m) and, in *rate, its derivative by its coordinate.
double axis_amount(const Model& model, const JointAxis& a, const double* q, double* rate = nullptr) {
  if (a.coordinate < 0) {
    if (rate) *rate = 0.0;
    return a.constant;
  }
  if (a.function < 0) {
    if (rate) *rate = 1.0;
    return q[a.coordinate];
  }
  return evaluate(model.functions[a.function], q[a.coordinate], rate);
}

}  // namespace

bool is_distal(const Model& model, int joint, int body) {
  const int child = model.joints[joint].child;
  for (int b = body; b >= 0; b = model.bodies[b].parent)
    if (b == child) return true;
  return false;
}

Transform joint_transform(const Model& model, const Joint& joint, const double* q) {
  Transform m;
  for (const JointAxis& a : joint.axes) {
    const double amount = axis_amount(model, a, q);
    if (a.motion == JointAxis::Motion::rotation)
      m.rotation = m.rotation * axis_rotation(a.axis, amount);
    else
      m.translation += amount * a.axis;
  }
  return m;
}

namespace {

// Places the root (thorax) at the world frame and returns null, or places the reference frame of
// the body's joint (in data.world_T_reference) and returns it.
const Transform* place_reference(const Model& model, Data& data, int body) {
  const Body& b = model.bodies[body];
  if (b.parent < 0) {
    data.world_T_body[body] = Transform{};
    return nullptr;
  }
  Transform& w = data.world_T_reference[b.joint];
  w = data.world_T_body[b.parent] * model.joints[b.joint].parent_T_reference;
  return &w;
}

}  // namespace

void place_body(const Model& model, Data& data, int body) {
  const Transform* w = place_reference(model, data, body);
  if (w == nullptr) return;
  const Joint& j = model.joints[model.bodies[body].joint];
  data.world_T_body[body] = *w * joint_transform(model, j, data.q.data()) * j.child_T_local.inverse();
}

void place_body_and_motions(const Model& model, Data& data, int b) {
  const double* q = data.q.data();
  const Transform* reference = place_reference(model, data, b);
  if (reference == nullptr) return;
  const Transform& w = *reference;
  const Joint& j = model.joints[model.bodies[b].joint];
  for (int k = 0; k < j.coordinate_count; ++k) data.coordinate_motion[j.first_coordinate + k] = Twist{};
  // Each coordinate moves the bodies distal to its joint: a rotation axis turns them about its
  // world direction (the reference axes turned by the rotations before it) through the local
  // frame's origin; a translation axis moves them along its reference-frame direction.
  Transform m;
  for (const JointAxis& a : j.axes) {
    double rate = 0.0;
    const double amount = axis_amount(model, a, q, &rate);
    if (a.motion == JointAxis::Motion::rotation) {
      if (a.coordinate >= 0) data.coordinate_motion[a.coordinate].angular += rate * (w.rotation * (m.rotation * a.axis));
      m.rotation = m.rotation * axis_rotation(a.axis, amount);
    } else {
      if (a.coordinate >= 0) data.coordinate_motion[a.coordinate].linear += rate * (w.rotation * a.axis);
      m.translation += amount * a.axis;
    }
  }
  const Vec3 centre = w * m.translation;  // the local frame's origin, world
  for (int k = 0; k < j.coordinate_count; ++k) {
    Twist& t = data.coordinate_motion[j.first_coordinate + k];
    t.linear += centre.cross(t.angular);
  }
  data.world_T_body[b] = w * m * j.child_T_local.inverse();
}

void forward_kinematics(const Model& model, Data& data) {
  for (int b = 0; b < static_cast<int>(model.bodies.size()); ++b) place_body_and_motions(model, data, b);
}

}  // namespace sinew
