// Scenes shared by the render tests: the ideal HSP crystal (geometry/hsp_lattice.h), its
// container, and a way to keep the images for a look (PACKSIM_KEEP_RENDERS=folder).
#pragma once

#include <cstdlib>
#include <sstream>
#include <string>

#include "geometry/container_factory.h"
#include "geometry/hsp_lattice.h"
#include "io/lammps_dump.h"
#include "render/image.h"
#include "support/test_support.h"

namespace packsim::render::test {

// The ideal FCC packing of `layers` layers of spheres of diameter d_m in the HSP, every
// particle labelled `structure`.
inline DumpFrame hsp_crystal(double d_m, int layers, int structure = 1) {
  DumpFrame f;
  int id = 1;
  for (const LatticeNode& n : hsp_fcc_nodes(d_m, layers)) {
    ParticleRecord p;
    p.id = id++;
    p.position_m = n.position_m;
    p.radius_m = d_m / 2;
    f.snapshot.particles.push_back(p);
  }
  f.extra["structure"].assign(f.snapshot.particles.size(), structure);
  return f;
}

inline Container container_of(ContainerKind kind, double edge_m) {
  ContainerSpec spec;
  spec.kind = kind;
  spec.edge_m = edge_m;
  return build_container(spec, "");
}

inline Container box_container(double sx_m, double sy_m, double height_m) {
  ContainerSpec spec;
  spec.kind = ContainerKind::Box;
  spec.size_m = {sx_m, sy_m, height_m};
  return build_container(spec, "");
}

inline void keep_for_review(const Image& image, const std::string& name) {
  if (const char* folder = std::getenv("PACKSIM_KEEP_RENDERS")) {
    packsim::test::write_text(std::string(folder) + "/" + name + ".png", encode_png(image));
  }
}

inline std::string write_dump(const std::string& path, const DumpFrame& frame) {
  std::vector<ExtraColumn> extra;
  for (const auto& [name, values] : frame.extra) extra.push_back({name, values});
  std::ostringstream out;
  write_lammps_frame(out, frame.snapshot, extra);
  packsim::test::write_text(path, out.str());
  return path;
}

}  // namespace packsim::render::test
