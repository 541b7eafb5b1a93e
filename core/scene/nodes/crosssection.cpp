#include "scene/nodes/crosssection.h"

#include "scene/fields.h"
#include "scene/scene.h"

namespace slv::scene {

bool polyline_point_ids(const Scene& s, const std::string& id, std::vector<std::string>* ids) {
  const Node* n = s.find("polyline", id);
  if (!n) return false;
  ids->clear();
  if (const slf::Statement* st = s.statement_of(n))
    if (const slf::Field* f = st->field("pointlist"); f && !f->args.empty()) *ids = list_words(f->args[0]);
  return true;
}

CrossSectionNode::CrossSectionNode(const slf::Statement& st, Diagnostics& d)
    : Node(NodeKind::CrossSection, st, d) {
  std::span<const Slot> t = fields_.slots("type");
  if (!t.empty()) {
    type_word_ = t[0].text.empty() ? t[0].source.text : t[0].text;
    if (t.size() > 1) profile_id_ = t[1].text.empty() ? t[1].source.text : t[1].text;
  }
  if (type_word_ == "circle") type_ = Type::Circle;
  else if (type_word_ == "star") type_ = Type::Star;
  else if (type_word_ == "polyline") type_ = Type::Polyline;
  else type_ = Type::Unknown;
  const SourceLoc where = t.empty() ? loc() : t[0].source.loc;
  if (type_ == Type::Unknown) {
    if (type_word_ == "bsplinecurve" || type_word_ == "beziercurve")
      d.warning(where, "crosssection " + id() + ": a " + type_word_ +
                           " profile is not supported yet (curves are not implemented); it is a circle");
    else
      d.error(where, "crosssection " + id() + ": unknown type '" + type_word_ +
                         "' (circle, star or polyline ID); it is a circle");
  } else if (type_ == Type::Polyline && profile_id_.empty()) {
    d.error(where, "crosssection " + id() + ": type polyline needs the polyline's id; it is a circle");
    type_ = Type::Unknown;
  }
}

void CrossSectionNode::resolve(Scene& s, Diagnostics& d) {
  profile_ = {};
  profile_found_ = false;
  if (type_ != Type::Polyline) return;
  profile_found_ = polyline_point_ids(s, profile_id_, &profile_.ids);
  if (!profile_found_) {
    d.error(loc(), "crosssection " + id() + ": unknown polyline '" + profile_id_ + "'");
    return;
  }
  profile_.resolve(s, "crosssection " + id() + ", polyline " + profile_id_, loc(), d);
}

algo::CrossSection CrossSectionNode::section() const {
  switch (type_) {
    case Type::Star:
      return algo::star_cross_section(fields_.scalar("innerradius").number, fields_.scalar("outerradius").number,
                                      fields_.scalar("slices").as_int());
    case Type::Polyline: {
      std::vector<glm::dvec3> p = profile_.positions();
      return algo::polyline_cross_section(std::span<const glm::dvec3>(p));
    }
    case Type::Circle:
    case Type::Unknown: break;
  }
  return algo::circle_cross_section(fields_.scalar("radius").number, fields_.scalar("slices").as_int());
}

uint64_t CrossSectionNode::topology_signature() const {
  uint64_t h = mix(fields_.signature(slf::Role::Topology), static_cast<uint64_t>(type_));
  return mix(h, profile_.identity_sig());
}

uint64_t CrossSectionNode::geometry_signature() const {
  return mix(fields_.signature(slf::Role::Geometry), profile_.position_sig());
}

}  // namespace slv::scene
