#include "sim/finite_model.h"

#include <cmath>
#include <cstring>
#include <type_traits>

#include <mujoco/mjxmacro.h>

#include "core/errors.h"

namespace robosim::sim {
namespace {

struct Kind {
  const char* prefix;  // of the mjModel field
  mjtObj type;
  const char* word;    // as the message says it
};

// The element a field's row belongs to, by the field's prefix (mjModel's naming: body_pos is per body).
constexpr Kind kKinds[] = {
    {"body_", mjOBJ_BODY, "body"},         {"jnt_", mjOBJ_JOINT, "joint"},        {"geom_", mjOBJ_GEOM, "geom"},
    {"site_", mjOBJ_SITE, "site"},         {"cam_", mjOBJ_CAMERA, "camera"},      {"light_", mjOBJ_LIGHT, "light"},
    {"mat_", mjOBJ_MATERIAL, "material"},  {"pair_", mjOBJ_PAIR, "contact pair"}, {"eq_", mjOBJ_EQUALITY, "equality"},
    {"tendon_", mjOBJ_TENDON, "tendon"},   {"actuator_", mjOBJ_ACTUATOR, "actuator"}, {"sensor_", mjOBJ_SENSOR, "sensor"},
    {"key_", mjOBJ_KEY, "keyframe"},       {"tex_", mjOBJ_TEXTURE, "texture"},    {"hfield_", mjOBJ_HFIELD, "height field"},
};

std::string elementOf(const mjModel* m, const char* field, int row) {
  for (const Kind& k : kKinds) {
    if (std::strncmp(field, k.prefix, std::strlen(k.prefix)) != 0) continue;
    const char* name = mj_id2name(m, k.type, row);
    return std::string(k.word) + (name && *name ? " '" + std::string(name) + "'" : " #" + std::to_string(row));
  }
  if (std::strncmp(field, "dof_", 4) == 0 && row < m->nv) {  // a dof is its joint's
    const char* name = mj_id2name(m, mjOBJ_JOINT, m->dof_jntid[row]);
    return std::string("joint") + (name && *name ? " '" + std::string(name) + "'" : " #" + std::to_string(m->dof_jntid[row]));
  }
  return std::strncmp(field, "mesh_", 5) == 0 ? "a mesh" : "the model";
}

[[noreturn]] void refuse(const mjModel* m, const std::string& path, const char* field, int row, int col, double value) {
  throw core::ModelError("model '" + path + "': " + elementOf(m, field, row) + " has a non-finite " + field + "[" +
                         std::to_string(col) + "] (" + (std::isnan(value) ? "nan" : value > 0 ? "inf" : "-inf") +
                         "): every number of a model must be finite (check its attributes for nan, inf or 1e999)");
}

template <typename T>
void requireFinite(const mjModel* m, const std::string& path, const char* field, const T* data, long rows, long cols) {
  if (!data) return;
  for (long r = 0; r < rows; ++r) {
    for (long c = 0; c < cols; ++c) {
      const double v = static_cast<double>(data[r * cols + c]);
      if (!std::isfinite(v)) refuse(m, path, field, static_cast<int>(r), static_cast<int>(c), v);
    }
  }
}

}  // namespace

void requireFiniteModel(const mjModel* m, const std::string& path) {
  MJMODEL_POINTERS_PREAMBLE(m)
#define X(type, name, rows, cols)                                                                         \
  if constexpr (std::is_floating_point_v<type>) requireFinite<type>(m, path, #name, m->name, m->rows, cols);
  MJMODEL_POINTERS
#undef X
  const mjOption& o = m->opt;
  const struct {
    const char* name;
    const mjtNum* values;
    int n;
  } options[] = {{"option timestep", &o.timestep, 1}, {"option gravity", o.gravity, 3},  {"option wind", o.wind, 3},
                 {"option magnetic", o.magnetic, 3}, {"option density", &o.density, 1}, {"option viscosity", &o.viscosity, 1},
                 {"option impratio", &o.impratio, 1}, {"option tolerance", &o.tolerance, 1}};
  for (const auto& opt : options) requireFinite<mjtNum>(m, path, opt.name, opt.values, 1, opt.n);
}

}  // namespace robosim::sim
