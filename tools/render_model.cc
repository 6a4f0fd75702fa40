// render_model: a picture of a model in its home pose (qpos0), for models/README.md.
// Usage: build/tools/render_model MODEL.xml|MODEL.urdf OUT.png [--width W] [--height H] [--top]
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "render/png_writer.h"
#include "render/scene_renderer.h"
#include "sim/model_loader.h"

int main(int argc, char** argv) {
  if (argc < 3 || std::strcmp(argv[1], "--help") == 0) {
    std::fprintf(stderr,
                 "usage: render_model MODEL OUT.png [--width W] [--height H] [--top]\n"
                 "Renders MODEL (MJCF or URDF) in its home pose qpos0, framing every body.\n");
    return argc < 3 ? 2 : 0;
  }
  int width = 800, height = 600;
  bool top = false;
  for (int i = 3; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--width") && i + 1 < argc) width = std::atoi(argv[++i]);
    else if (!std::strcmp(argv[i], "--height") && i + 1 < argc) height = std::atoi(argv[++i]);
    else if (!std::strcmp(argv[i], "--top")) top = true;
    else {
      std::fprintf(stderr, "render_model: unknown option '%s'\n", argv[i]);
      return 2;
    }
  }
  try {
    auto m = robosim::sim::loadModel(argv[1]);
    robosim::sim::DataPtr d(mj_makeData(m.get()));
    mj_forward(m.get(), d.get());
    // Frame the bodies' origins and centres of mass, every site and geom.
    std::vector<Eigen::Vector3d> points;
    for (int b = 0; b < m->nbody; ++b) {
      points.emplace_back(d->xpos[3 * b], d->xpos[3 * b + 1], d->xpos[3 * b + 2]);
      points.emplace_back(d->xipos[3 * b], d->xipos[3 * b + 1], d->xipos[3 * b + 2]);
    }
    for (int s = 0; s < m->nsite; ++s) points.emplace_back(d->site_xpos[3 * s], d->site_xpos[3 * s + 1], d->site_xpos[3 * s + 2]);
    // Every geom's bounding sphere but planes (floors are unbounded).
    for (int g = 0; g < m->ngeom; ++g) {
      if (m->geom_type[g] == mjGEOM_PLANE) continue;
      const Eigen::Vector3d c(d->geom_xpos[3 * g], d->geom_xpos[3 * g + 1], d->geom_xpos[3 * g + 2]);
      for (int a = 0; a < 3; ++a) {
        Eigen::Vector3d r = Eigen::Vector3d::Zero();
        r[a] = m->geom_rbound[g];
        points.push_back(c + r);
        points.push_back(c - r);
      }
    }
    robosim::render::SceneRenderer r(m.get(), width, height);
    r.frame(points, top);
    std::vector<unsigned char> rgb;
    r.render(d->qpos, std::vector<robosim::render::Polyline>{}, "", "", std::string(argv[1]) + "  (q = qpos0)", rgb);
    robosim::render::writePng(argv[2], rgb, width, height);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "render_model: %s\n", e.what());
    return 2;
  }
  return 0;
}
