#include "reaction_report.hpp"

#include <cstdio>
#include "sinew/math/angles.hpp"
#include "text_format.hpp"

namespace sinew::cli {

namespace {
std::string rows(const Model& model, const JointReactions& r, bool proximal) {
  std::string out = format("  %-6s %9s %9s %9s %9s %9s %9s %9s %9s\n", "joint", "Fx", "Fy", "Fz", "|F|", "Mx", "My",
                           "Mz", "|M|");
  for (size_t j = 0; j < model.joints.size(); ++j) {
    const JointReaction& x = r.joints[j];
    const Vec3& f = proximal ? x.force_proximal : x.force;
    const Vec3& m = proximal ? x.moment_proximal : x.moment;
    out += format("  %-6s %9.2f %9.2f %9.2f %9.2f %9.3f %9.3f %9.3f %9.3f\n", model.joints[j].name.c_str(), f.x(),
                  f.y(), f.z(), f.norm(), m.x(), m.y(), m.z(), m.norm());
  }
  return out;
}

// The guide points in Model::scapulothoracic order.
constexpr const char* kGuidePoints[2] = {"TS", "AI"};

const char* verdict(const GlenoidLoad& g) {
  return g.inside ? "inside the glenoid" : g.compressive ? "compressive, outside the cone" : "not compressive: pulls the head out";
}
}  // namespace

std::string reactions_table(const Model& model, const JointReactions& r, const ThoraxContact* contact) {
  std::string out =
      "\nJoint reactions: force (N) and moment (N·m) of the parent body on the child at the joint centre\n"
      "  thorax frame (x right, y up, z back)\n";
  out += rows(model, r, false);
  out += "  each joint's reference frame (on the parent bone)\n";
  out += rows(model, r, true);
  if (r.glenoid.evaluated) {
    const GlenoidLoad& g = r.glenoid;
    const Glenoid& gl = model.glenoid;
    if (!g.loaded)
      out += format("  %s in the glenoid: no force (%.1g N), so no direction to judge\n", model.joints[gl.joint].name.c_str(),
                    g.force.norm());
    else
      out += format("  %s in the glenoid: %.1f N at %.1f deg to the normal (superior %.1f, anterior %.1f deg; "
                  "cone %.2f x %.2f deg): %s\n",
                  model.joints[gl.joint].name.c_str(), g.force.norm(), g.angle * kDegPerRad, g.superior_angle * kDegPerRad,
                  g.anterior_angle * kDegPerRad, gl.half_angle_y * kDegPerRad, gl.half_angle_z * kDegPerRad, verdict(g));
  }
  if (contact) {
    out += "\nThorax contact: the thorax's push on the scapula at the guide points (N, along the thorax normal)\n";
    for (int k = 0; k < 2; ++k) {
      const Vec3& p = contact->points[k];
      out += format("  %-3s %9.2f N at (%.4f, %.4f, %.4f) m\n", kGuidePoints[k], contact->forces[k].norm(), p.x(),
                    p.y(), p.z());
    }
    if (contact->conoid.origin_body >= 0) {
      const LigamentPull& l = contact->conoid;
      out += format("Conoid ligament: its tension (N), pulling the scapula towards the clavicle\n"
                    "  %9.2f N from (%.4f, %.4f, %.4f) m on the scapula to (%.4f, %.4f, %.4f) m on the clavicle\n",
                    l.tension, l.insertion.x(), l.insertion.y(), l.insertion.z(), l.origin.x(), l.origin.y(),
                    l.origin.z());
    }
  }
  return out;
}

void reactions_json(JsonWriter& json, const Model& model, const JointReactions& r, const ThoraxContact* contact) {
  json.key("joint_reactions").begin_array();
  for (size_t j = 0; j < model.joints.size(); ++j) {
    const JointReaction& x = r.joints[j];
    json.begin_object()
        .key("joint").value(model.joints[j].name)
        .key("force").vector(x.force)
        .key("moment").vector(x.moment)
        .key("force_proximal").vector(x.force_proximal)
        .key("moment_proximal").vector(x.moment_proximal)
        .key("magnitude").value(x.force.norm());
    if (r.glenoid.evaluated && static_cast<int>(j) == model.glenoid.joint) {
      const GlenoidLoad& g = r.glenoid;
      json.key("angle_deg").value(g.angle * kDegPerRad)
          .key("superior_deg").value(g.superior_angle * kDegPerRad)
          .key("anterior_deg").value(g.anterior_angle * kDegPerRad)
          .key("loaded").value(g.loaded)
          .key("compressive").value(g.compressive)
          .key("inside_glenoid").value(g.inside);
    }
    json.end_object();
  }
  json.end_array();
  if (!contact) return;
  json.key("thorax_contact").begin_array();
  for (int k = 0; k < 2; ++k)
    json.begin_object()
        .key("point").value(kGuidePoints[k])
        .key("position").vector(contact->points[k])
        .key("normal").vector(contact->normals[k])
        .key("force").vector(contact->forces[k])
        .key("magnitude").value(contact->forces[k].norm())
        .end_object();
  json.end_array();
  if (contact->conoid.origin_body < 0) return;
  const LigamentPull& l = contact->conoid;
  json.key("conoid")
      .begin_object()
      .key("origin").vector(l.origin)
      .key("insertion").vector(l.insertion)
      .key("direction").vector(l.direction)
      .key("tension").value(l.tension)
      .end_object();
}

}  // namespace sinew::cli
