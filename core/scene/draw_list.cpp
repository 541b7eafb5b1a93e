#include "scene/draw_list.h"

#include <glm/gtc/matrix_transform.hpp>

namespace slv::scene {

FrustumWindow fitted_window(const View& v, float pixel_aspect) {
  float l = v.left, r = v.right, b = v.bottom, t = v.top;
  if (v.keep_ratio && pixel_aspect > 0.0f && r > l && t > b) {
    // Keep the frustum's centre and widen one axis so that the picture is not
    // stretched when the viewport's aspect differs from the frustum's.
    float fa = (r - l) / (t - b);
    if (pixel_aspect > fa) {
      float cx = 0.5f * (l + r), hw = 0.5f * (t - b) * pixel_aspect;
      l = cx - hw; r = cx + hw;
    } else {
      float cy = 0.5f * (b + t), hh = 0.5f * (r - l) / pixel_aspect;
      b = cy - hh; t = cy + hh;
    }
  }
  return {l, r, b, t};
}

glm::mat4 projection_matrix(const View& v, float pixel_aspect) {
  const FrustumWindow fw = fitted_window(v, pixel_aspect);
  const float l = fw.left, r = fw.right, b = fw.bottom, t = fw.top;
  if (!v.perspective) {
    // Parallel cameras may straddle the eye: znear can be negative.
    float f = v.zfar > v.znear ? v.zfar : v.znear + 1.0f;
    return glm::ortho(l, r, b, t, v.znear, f);
  }
  float n = v.znear > 0.0f ? v.znear : 1e-4f;
  float f = v.zfar > n ? v.zfar : n * 2.0f;
  return glm::frustum(l * n, r * n, b * n, t * n, n, f);
}

}  // namespace slv::scene
