#include "scenario/scenario_spec.h"

namespace packsim {

double particle_size_m(const ParticlesSpec& p) {
  return p.shape == ParticleShape::Sphere ? p.diameter_m : p.edge_m;
}

const char* to_string(ContainerKind k) {
  switch (k) {
    case ContainerKind::Tetra1: return "tetra1";
    case ContainerKind::Tetra2: return "tetra2";
    case ContainerKind::Tetra3: return "tetra3";
    case ContainerKind::Tetra4: return "tetra4";
    case ContainerKind::Tetra5: return "tetra5";
    case ContainerKind::Corner: return "corner";
    case ContainerKind::Box: return "box";
    case ContainerKind::Cylinder: return "cylinder";
    case ContainerKind::Hull: return "hull";
    case ContainerKind::Mesh: return "mesh";
  }
  return "?";
}

const char* to_string(ParticleShape s) { return s == ParticleShape::Sphere ? "sphere" : "cube"; }
const char* to_string(Precision p) { return p == Precision::Float ? "float" : "double"; }
const char* to_string(StopWhen w) { return w == StopWhen::Settled ? "settled" : "time"; }

}  // namespace packsim
