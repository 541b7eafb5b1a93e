// bench_render [triangles] [frames]: frame time of Renderer::draw + glFinish at
// 800x600 headless for a UV sphere of about `triangles` triangles, in four cases:
//   static     nothing changed since the last frame (the cache uploads nothing)
//   geometry   geometry_version bumped every frame (vertices re-uploaded)
//   naive      both versions bumped every frame: what a renderer without the cache
//              does (the peer)
//   phong      static, PHONG instead of FLAT
//   tri-planes static and geometry, FLAT from each triangle's plane (the mesh without its
//              facet list): what lighting whole facets costs
// and the ratios naive/static and naive/geometry.
#include <glad/gl.h>

#include <chrono>
#include <ctime>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

#include <glm/gtc/matrix_transform.hpp>

#include "context/headless_context.h"
#include "render/renderer.h"

using namespace slv;

namespace {

scene::MeshBuffers sphere(int stacks, int slices) {
  scene::MeshBuffers m;
  m.id = 1;
  m.topology_version = m.geometry_version = 1;
  for (int i = 0; i <= stacks; ++i)
    for (int j = 0; j <= slices; ++j) {
      float th = static_cast<float>(M_PI) * i / stacks, ph = 2.0f * static_cast<float>(M_PI) * j / slices;
      glm::vec3 n(std::sin(th) * std::cos(ph), std::cos(th), -std::sin(th) * std::sin(ph));
      m.positions.push_back(n);
      m.normals.push_back(n);
    }
  for (int i = 0; i < stacks; ++i)
    for (int j = 0; j < slices; ++j) {
      uint32_t a = i * (slices + 1) + j, b = a + slices + 1;
      m.triangles.insert(m.triangles.end(), {a, b, b + 1, a, b + 1, a + 1});
      m.facet_triangles.push_back(2);  // quads, as the tessellator says (FLAT lights facets)
      m.edges.insert(m.edges.end(), {a, b, a, a + 1});
    }
  m.bbox_min = glm::vec3(-1);
  m.bbox_max = glm::vec3(1);
  return m;
}

struct Timing {
  double wall_ms, cpu_ms;  // per frame; CPU includes llvmpipe's threads
};

// The machine is shared, so wall time includes waiting for a core; process CPU time
// is the steadier figure.
Timing run(render::Renderer& r, const scene::WindowFrame& wf, scene::MeshBuffers& m, int frames,
           bool bump_geometry, bool bump_topology, int msaa = 4) {
  render::RenderToggles t;
  t.msaa_samples = msaa;
  r.draw(wf, {}, 800, 600, t);  // warm-up (first upload, shader compile on first use)
  glFinish();
  auto t0 = std::chrono::steady_clock::now();
  std::clock_t c0 = std::clock();
  for (int i = 0; i < frames; ++i) {
    if (bump_geometry) ++m.geometry_version;
    if (bump_topology) ++m.topology_version;
    r.draw(wf, {}, 800, 600, t);
    glFinish();
  }
  std::clock_t c1 = std::clock();
  auto t1 = std::chrono::steady_clock::now();
  return {std::chrono::duration<double, std::milli>(t1 - t0).count() / frames,
          1000.0 * static_cast<double>(c1 - c0) / CLOCKS_PER_SEC / frames};
}

void print(const char* name, const Timing& t, const char* note = "") {
  std::printf("%-10s wall %8.2f ms/frame   cpu %8.2f ms/frame %s\n", name, t.wall_ms, t.cpu_ms, note);
}

}  // namespace

int main(int argc, char** argv) {
  long tris = argc > 1 ? std::atol(argv[1]) : 1000000;
  int frames = argc > 2 ? std::atoi(argv[2]) : 10;
  if (tris < 8 || tris > 20000000 || frames < 1) {
    std::fprintf(stderr, "usage: bench_render [triangles 8..2e7] [frames >= 1]\n");
    return 2;
  }
  std::string err;
  auto ctx = context::create_headless_context(context::HeadlessBackend::OSMesa, 800, 600, &err);
  if (!ctx) {
    std::fprintf(stderr, "bench_render: %s\n", err.c_str());
    return 1;
  }
  render::Renderer r;
  if (!r.init(&err)) {
    std::fprintf(stderr, "bench_render: %s\n", err.c_str());
    return 1;
  }
  int slices = static_cast<int>(std::sqrt(tris));
  int stacks = static_cast<int>(tris / (2 * slices)) + 1;
  scene::MeshBuffers m = sphere(stacks, slices);
  scene::View v;
  v.view = glm::lookAt(glm::vec3(0, 0, 3), glm::vec3(0), glm::vec3(0, 1, 0));
  v.eye = glm::vec3(0, 0, 3);
  v.left = v.bottom = -0.4f;
  v.right = v.top = 0.4f;
  scene::Light amb, dir;
  amb.color = glm::vec3(0.2f);
  dir.type = scene::LightType::Directional;
  dir.direction = glm::vec3(-0.3f, -0.5f, -1.0f);
  v.lights = {amb, dir};
  scene::DrawItem it;
  it.mesh = &m;
  v.items = {it};
  scene::WindowFrame wf;
  wf.views = {v};

  std::printf("renderer: %s\n", ctx->renderer_string().c_str());
  std::printf("mesh: %zu vertices, %zu triangles; 800x600, 4x MSAA; %d frames each\n",
              m.positions.size(), m.triangles.size() / 3, frames);
  Timing t_static = run(r, wf, m, frames, false, false);
  Timing t_geom = run(r, wf, m, frames, true, false);
  Timing t_naive = run(r, wf, m, frames, true, true);
  Timing t_nomsaa = run(r, wf, m, frames, false, false, 0);
  // FLAT without the facet list: each triangle by its own plane (no buffer texture).
  scene::MeshBuffers tri_planes = m;
  tri_planes.id = 2;
  tri_planes.facet_triangles.clear();
  wf.views[0].items[0].mesh = &tri_planes;
  Timing t_triplanes = run(r, wf, tri_planes, frames, false, false);
  Timing t_triplanes_geom = run(r, wf, tri_planes, frames, true, false);
  wf.views[0].items[0].mesh = &m;
  wf.views[0].items[0].shading = scene::Shading::Phong;
  Timing t_phong = run(r, wf, m, frames, false, false);
  print("static", t_static);
  print("geometry", t_geom, "(vertices re-uploaded)");
  print("naive", t_naive, "(peer: everything re-uploaded)");
  print("no-msaa", t_nomsaa, "(static, no MSAA FBO)");
  print("phong", t_phong, "(static)");
  print("tri-planes", t_triplanes, "(static, FLAT by each triangle's plane: no facet normals)");
  print("tri-geom", t_triplanes_geom, "(the same, vertices re-uploaded)");
  std::printf("ratio naive/static   cpu %.2fx  wall %.2fx\n", t_naive.cpu_ms / t_static.cpu_ms,
              t_naive.wall_ms / t_static.wall_ms);
  std::printf("ratio naive/geometry cpu %.2fx  wall %.2fx\n", t_naive.cpu_ms / t_geom.cpu_ms,
              t_naive.wall_ms / t_geom.wall_ms);
  std::printf("uploads: vertex %llu, index %llu\n",
              static_cast<unsigned long long>(r.cache().stats().vertex_uploads),
              static_cast<unsigned long long>(r.cache().stats().index_uploads));
  r.release();
  return 0;
}
