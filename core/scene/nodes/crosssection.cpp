#include "scene/nodes/crosssection.h"

#include "scene/fields.h"
#include "scene/nodes/curve.h"
#include "scene/scene.h"

namespace slv::scene {

CrossSectionNode::CrossSectionNode(const slf::Statement& st, Diagnostics& d)
    : Node(NodeKind::CrossSection, st, d) {
  std::span<const Slot> t = fields_.slots("type");
  if (!t.empty()) {
    type_word_ = t[0].text.empty() ? t[0].source.text : t[0].text;
    if (t.size() > 1) profile_id_ = t[1].text.empty() ? t[1].source.text : t[1].text;
  }
  if (type_word_ == "circle") type_ = Type::Circle;
  else if (type_word_ == "star") type_ = Type::Star;
  else if (type_word_ == "polyline" || type_word_ == "bsplinecurve" || type_word_ == "beziercurve") type_ = Type::Curve;
  else type_ = Type::Unknown;
  const SourceLoc where = t.empty() ? loc() : t[0].source.loc;
  if (type_ == Type::Unknown) {
    d.error(where, "crosssection " + id() + ": unknown type '" + type_word_ +
                       "' (circle, star, or polyline/bsplinecurve/beziercurve ID); it is a circle");
  } else if (type_ == Type::Curve && profile_id_.empty()) {
    d.error(where, "crosssection " + id() + ": type " + type_word_ + " needs the curve's id; it is a circle");
    type_ = Type::Unknown;
  }
}

void CrossSectionNode::resolve(Scene& s, Diagnostics& d) {
  profile_ = nullptr;
  if (type_ != Type::Curve) return;
  profile_ = dynamic_cast<CurveNode*>(s.find(type_word_, profile_id_));
  if (!profile_) d.error(loc(), "crosssection " + id() + ": unknown " + type_word_ + " '" + profile_id_ + "'");
}

algo::CrossSection CrossSectionNode::section() const {
  switch (type_) {
    case Type::Star:
      return algo::star_cross_section(fields_.scalar("innerradius").number, fields_.scalar("outerradius").number,
                                      fields_.scalar("slices").as_int());
    case Type::Curve:
      if (profile_) return algo::polyline_cross_section(std::span<const glm::dvec3>(profile_->samples()));
      break;
    case Type::Circle:
    case Type::Unknown: break;
  }
  return algo::circle_cross_section(fields_.scalar("radius").number, fields_.scalar("slices").as_int());
}

uint64_t CrossSectionNode::topology_signature() const {
  uint64_t h = mix(fields_.signature(slf::Role::Topology), static_cast<uint64_t>(type_));
  h = mix(h, reinterpret_cast<uintptr_t>(profile_));
  return profile_ ? mix(h, profile_->output().topology_version) : h;
}

uint64_t CrossSectionNode::geometry_signature() const {
  const uint64_t h = fields_.signature(slf::Role::Geometry);
  return profile_ ? mix(h, profile_->output().geometry_version) : h;
}

}  // namespace slv::scene
