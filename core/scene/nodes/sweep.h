// `sweep id path CURVE [closed f] [minimizetorsion f] [symmetry n] [azimuth deg]
// [twist deg] endpath crosssection C [surface s] [orientation f] [begincap f]
// [endcap f] [transform translate|scale|rotate ... endtransform] endcrosssection
// [drawpath f] [drawsweep f] [drawcontrols f] [meshtype f] [slices n] [common fields]
// endsweep` (spec 3.18, docs/nodes-sweep.md): cross-section C swept along the path into
// a tube (closed section) or a ribbon (open section), as a quad-edge mesh
// (algorithms/sweep), so containers take it like any mesh.
//
// The path is a curve node (polyline, bsplinecurve, beziercurve): its samples, once
// each (a closed curve, or a polyline whose last point repeats its first, is a closed
// path). `slices n` (n >= 2) splits every sample segment into n. Controlpoints in the
// curve's list scale (sx, sy), rotate (rx, ry, rz) and replace (their crosssection)
// the section, interpolated between them (sweep_controls.h). The section's transform
// acts in the section's plane before it is swept (z dropped), on the controlpoints'
// sections too.
//
// Roles: azimuth, twist, minimizetorsion, the radii, the transform and moving points
// are geometry (Sweeper::update: positions only); slices, meshtype, caps, closed,
// symmetry, orientation, the section's type and which points make the path or the
// profile are topology. drawpath, drawsweep and drawcontrols are view.
#pragma once

#include <string>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "algorithms/sweep/sweep.h"
#include "quadedge/mesh.h"
#include "scene/node.h"
#include "scene/nodes/sweep_controls.h"
#include "scene/transform.h"

namespace slv::scene {

class CrossSectionNode;
class CurveNode;

class SweepNode : public GeometryNode {
 public:
  SweepNode(const slf::Statement& st, Diagnostics& d);
  void collect_slots(SlotTable& t) override;
  void resolve(Scene& s, Diagnostics& d) override;
  const qe::Mesh* mesh() const override { return &sweeper_.mesh(); }
  const algo::Sweeper& sweeper() const { return sweeper_; }

 protected:
  void add_inputs(RefreshContext& ctx, InputSignatures& in) override;
  void evaluate_topology(RefreshContext& ctx) override;
  bool evaluate_geometry(RefreshContext& ctx) override;
  void evaluate_view(RefreshContext& ctx) override;

 private:
  // Reads the path, the section and the options into the members below.
  bool read_input(RefreshContext& ctx);
  // The sampled path, its scales and rotations, and the section, as the sweeper takes them.
  algo::SweepInput input(RefreshContext& ctx);
  algo::SweepOptions options() const;
  void take_result(RefreshContext& ctx, const algo::SweepResult& r, bool topology);

  std::string path_id_, section_id_;
  FieldValues path_fields_, section_fields_;  // the path and crosssection blocks
  bool has_section_block_ = false;
  std::vector<TransformOp> section_ops_;      // the block's transform, in written order
  CurveNode* path_curve_ = nullptr;
  bool path_closed_ = false;
  const CrossSectionNode* section_ = nullptr;

  std::vector<glm::dvec3> controls_, path_;
  SweepControls ctl_;  // per sample of path_
  algo::CrossSection cs_;
  algo::Sweeper sweeper_;
  geom::TextureDomain texture_;  // the `texture` field, read at each rebuild
  int32_t face_surface_ = -1;
};

}  // namespace slv::scene
