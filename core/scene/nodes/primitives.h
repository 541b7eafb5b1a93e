// The parametric primitives (spec 3.6): `sphere`, `cylinder`, `cone`, `disk`, `ring`,
// `torus` ... end<keyword>, each a quad-edge mesh made by algorithms/primitives (the
// placement, slices, sweeps and caps are documented there and in
// docs/nodes-primitives.md). They draw, export, report stats and feed subdivision,
// offset, dual and mirror like every mesh node.
//
// One base does the work: a kind only reads its fields into its algo::*Spec and
// returns the revolution. A change of a slice count or a cap rebuilds the mesh
// (Role::Topology); a change of a radius, a height or a range moves the vertices
// (Role::Geometry, counted as a geometry update), unless it changes the topology
// anyway (a range becomes a full turn, a sphere's range reaches a pole, a cone's zmax
// reaches the apex): then the mesh is rebuilt and counted as a topology build.
#pragma once

#include "algorithms/primitives/primitives.h"
#include "quadedge/mesh.h"
#include "scene/node.h"

namespace slv::scene {

class PrimitiveNode : public GeometryNode {
 public:
  PrimitiveNode(const slf::Statement& st, Diagnostics& d) : GeometryNode(NodeKind::Primitive, st, d) {}
  const qe::Mesh* mesh() const override { return &mesh_; }

 protected:
  // The shape for the fields' current values.
  virtual algo::Revolution revolution() const = 0;
  void evaluate_topology(RefreshContext& ctx) override;
  bool evaluate_geometry(RefreshContext& ctx) override;

  double number(std::string_view field) const { return fields_.scalar(field).number; }
  int count(std::string_view field) const { return fields_.scalar(field).as_int(); }
  bool on(std::string_view field) const { return fields_.scalar(field).as_bool(); }
  // The fields every shape has: the theta range and both slice counts.
  template <class Spec>
  Spec turn() const {
    Spec s;
    s.thetamin = number("thetamin");
    s.thetamax = number("thetamax");
    s.thetaslices = count("thetaslices");
    s.phislices = count("phislices");
    return s;
  }

 private:
  void build(RefreshContext& ctx, const algo::Revolution& r);

  qe::Mesh mesh_;
  algo::RevolutionTopology built_;
};

class SphereNode : public PrimitiveNode {
 public:
  using PrimitiveNode::PrimitiveNode;

 protected:
  algo::Revolution revolution() const override;
};

class CylinderNode : public PrimitiveNode {
 public:
  using PrimitiveNode::PrimitiveNode;

 protected:
  algo::Revolution revolution() const override;
};

class ConeNode : public PrimitiveNode {
 public:
  using PrimitiveNode::PrimitiveNode;

 protected:
  algo::Revolution revolution() const override;
};

class DiskNode : public PrimitiveNode {
 public:
  using PrimitiveNode::PrimitiveNode;

 protected:
  algo::Revolution revolution() const override;
};

class RingNode : public PrimitiveNode {
 public:
  using PrimitiveNode::PrimitiveNode;

 protected:
  algo::Revolution revolution() const override;
};

class TorusNode : public PrimitiveNode {
 public:
  using PrimitiveNode::PrimitiveNode;

 protected:
  algo::Revolution revolution() const override;
};

}  // namespace slv::scene
