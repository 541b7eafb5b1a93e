// Triangulated draw buffers from a FacetSet (objects, and any node whose output is a
// plain facet list): fan triangulation, float positions, smooth vertex normals
// (angle-weighted facet normals), polygon edges, surface batches.
#pragma once

#include "draw/draw_buffers.h"
#include "quadedge/builder.h"

namespace slv::draw {

using FacetSet = qe::PolygonSoup;

// Rebuilds everything (indices and vertices); bumps both versions.
void build_buffers(const FacetSet& f, MeshBuffers& out);
// Positions and normals only (same topology); bumps geometry_version.
void update_buffer_positions(const FacetSet& f, MeshBuffers& out);
// A fresh id for a MeshBuffers (the renderer's cache key).
uint64_t new_buffer_id();

}  // namespace slv::draw
