#include "scene/nodes/primitives.h"

#include "scene/mesh_output.h"

namespace slv::scene {

void PrimitiveNode::build(RefreshContext& ctx, const algo::Revolution& r) {
  algo::PrimitiveResult res = algo::build_revolution(r, mesh_);
  built_ = res.topology;
  report_messages(ctx.diags(), *this, res.warnings, {});
}

void PrimitiveNode::evaluate_topology(RefreshContext& ctx) {
  algo::Revolution r = revolution();
  r.texture = texture_domain(ctx.diags());
  build(ctx, r);
}

bool PrimitiveNode::evaluate_geometry(RefreshContext& ctx) {
  algo::Revolution r = revolution();
  r.texture = texture_domain(ctx.diags());
  report_messages(ctx.diags(), *this, r.warnings, {});
  if (algo::update_revolution(r, built_, mesh_)) return false;
  build(ctx, r);  // a range became a full turn or reached a pole
  return true;
}

algo::Revolution SphereNode::revolution() const {
  auto s = turn<algo::SphereSpec>();
  s.radius = number("radius");
  s.phimin = number("phimin");
  s.phimax = number("phimax");
  return algo::sphere_revolution(s);
}

algo::Revolution CylinderNode::revolution() const {
  auto s = turn<algo::CylinderSpec>();
  s.radius = number("radius");
  s.zmin = number("zmin");
  s.zmax = number("zmax");
  s.begincap = on("begincap");
  s.endcap = on("endcap");
  return algo::cylinder_revolution(s);
}

algo::Revolution ConeNode::revolution() const {
  auto s = turn<algo::ConeSpec>();
  s.radius = number("radius");
  s.height = number("height");
  s.zmin = number("zmin");
  s.zmax = number("zmax");
  s.begincap = on("begincap");
  s.endcap = on("endcap");
  return algo::cone_revolution(s);
}

algo::Revolution DiskNode::revolution() const {
  auto s = turn<algo::DiskSpec>();
  s.radius = number("radius");
  s.height = number("height");
  return algo::disk_revolution(s);
}

algo::Revolution RingNode::revolution() const {
  auto s = turn<algo::RingSpec>();
  s.innerradius = number("innerradius");
  s.outerradius = number("outerradius");
  s.height = number("height");
  return algo::ring_revolution(s);
}

algo::Revolution TorusNode::revolution() const {
  auto s = turn<algo::TorusSpec>();
  s.majorradius = number("majorradius");
  s.minorradius = number("minorradius");
  s.phimin = number("phimin");
  s.phimax = number("phimax");
  return algo::torus_revolution(s);
}

}  // namespace slv::scene
