# slv_curves: curve evaluation for the curve nodes and the sweep's path: de Casteljau,
# de Boor, derivatives, knot vectors, sampling. No scene includes.
add_library(slv_curves STATIC curves.cpp)
target_include_directories(slv_curves PUBLIC ${PROJECT_SOURCE_DIR}/core)
target_link_libraries(slv_curves PUBLIC glm::glm)
