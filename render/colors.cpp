#include "render/colors.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace packsim::render {

ColorChoice parse_color_by(const std::string& text) {
  ColorChoice c;
  if (text == "auto") c.by = ColorBy::Auto;
  else if (text == "structure") c.by = ColorBy::Structure;
  else if (text == "type") c.by = ColorBy::Type;
  else if (text == "height") c.by = ColorBy::Height;
  else if (text == "none") c.by = ColorBy::None;
  else {
    c.by = ColorBy::Column;
    c.column = text;
  }
  return c;
}

Rgb structure_color(int structure) {
  static constexpr std::array<Rgb, 5> kColors{{{0.95f, 0.95f, 0.95f},
                                               {0.40f, 1.00f, 0.40f},
                                               {1.00f, 0.40f, 0.40f},
                                               {0.40f, 0.40f, 1.00f},
                                               {0.95f, 0.80f, 0.20f}}};
  return structure >= 0 && structure < 5 ? kColors[structure] : kColors[0];
}

Rgb type_color(int type) {
  // Okabe & Ito (2008), "Color Universal Design", without black (pips and edges are dark).
  static constexpr std::array<Rgb, 7> kColors{{{0.902f, 0.624f, 0.000f},
                                               {0.337f, 0.706f, 0.914f},
                                               {0.000f, 0.620f, 0.451f},
                                               {0.941f, 0.894f, 0.259f},
                                               {0.000f, 0.447f, 0.698f},
                                               {0.835f, 0.369f, 0.000f},
                                               {0.800f, 0.475f, 0.655f}}};
  const int i = ((type - 1) % 7 + 7) % 7;
  return kColors[i];
}

Rgb viridis(double t) {
  // matplotlib's viridis sampled at 9 evenly spaced points, linearly interpolated.
  static constexpr std::array<Rgb, 9> kKnots{{{0.267f, 0.005f, 0.329f},
                                              {0.283f, 0.141f, 0.458f},
                                              {0.254f, 0.265f, 0.530f},
                                              {0.207f, 0.372f, 0.553f},
                                              {0.164f, 0.471f, 0.558f},
                                              {0.128f, 0.567f, 0.551f},
                                              {0.135f, 0.659f, 0.518f},
                                              {0.478f, 0.821f, 0.318f},
                                              {0.993f, 0.906f, 0.144f}}};
  if (!(t > 0)) t = 0;  // NaN too
  if (t > 1) t = 1;
  const double x = t * (kKnots.size() - 1);
  const int i = std::min(static_cast<int>(x), static_cast<int>(kKnots.size()) - 2);
  const float f = static_cast<float>(x - i);
  const Rgb& a = kKnots[i];
  const Rgb& b = kKnots[i + 1];
  return {a.r + f * (b.r - a.r), a.g + f * (b.g - a.g), a.b + f * (b.b - a.b)};
}

namespace {

std::string column_list(const DumpFrame& frame) {
  std::string s = "id type x y z quatw quati quatj quatk radius shapex shapey shapez";
  for (const auto& [name, values] : frame.extra) s += " " + name;
  return s;
}

std::string range_text(const char* what, double lo, double hi) {
  char buf[160];
  std::snprintf(buf, sizeof buf, "%s, viridis from %.6g (purple) to %.6g (yellow)", what, lo, hi);
  return buf;
}

// Maps values linearly onto viridis; a constant column maps to the middle.
std::vector<Rgb> ramp(const std::vector<double>& values, double& lo, double& hi) {
  lo = values.empty() ? 0 : *std::min_element(values.begin(), values.end());
  hi = values.empty() ? 0 : *std::max_element(values.begin(), values.end());
  std::vector<Rgb> out;
  out.reserve(values.size());
  for (double v : values) out.push_back(viridis(hi > lo ? (v - lo) / (hi - lo) : 0.5));
  return out;
}

}  // namespace

ParticleColors particle_colors(const DumpFrame& frame, const ColorChoice& choice, const std::vector<bool>& drawn) {
  const auto& particles = frame.snapshot.particles;
  ParticleColors out;
  ColorBy by = choice.by;
  if (by == ColorBy::Auto) {
    bool several_types = false;
    for (const auto& p : particles) several_types = several_types || p.type != particles.front().type;
    by = frame.extra.count("structure") ? ColorBy::Structure : several_types ? ColorBy::Type : ColorBy::None;
  }

  switch (by) {
    case ColorBy::Structure: {
      const auto it = frame.extra.find("structure");
      if (it == frame.extra.end()) {
        throw std::invalid_argument(
            "--color-by structure needs the dump column 'structure' (written by packsim run and packsim analyze "
            "--dump), or a scenario to compute it (--scenario, or scenario.resolved.toml beside the dump); the dump "
            "has: " + column_list(frame));
      }
      std::array<int, 5> counts{};
      for (std::size_t i = 0; i < it->second.size(); ++i) {
        const int k = static_cast<int>(std::lround(it->second[i]));
        out.rgb.push_back(structure_color(k));
        if (drawn.empty() || drawn[i]) ++counts[k >= 0 && k < 5 ? k : 0];
      }
      char buf[200];
      std::snprintf(buf, sizeof buf, "structure: other %d white, fcc %d green, hcp %d red, bcc %d blue, ico %d gold",
                    counts[0], counts[1], counts[2], counts[3], counts[4]);
      out.legend = buf;
      break;
    }
    case ColorBy::Type:
      for (const auto& p : particles) out.rgb.push_back(type_color(p.type));
      out.legend = "type: Okabe-Ito palette from type 1 (orange, sky blue, green, yellow, blue, vermilion, purple)";
      break;
    case ColorBy::Height: {
      std::vector<double> z;
      for (const auto& p : particles) z.push_back(p.position_m.z());
      double lo, hi;
      out.rgb = ramp(z, lo, hi);
      out.legend = range_text("height z (m)", lo, hi);
      break;
    }
    case ColorBy::None:
      for (const auto& p : particles) out.rgb.push_back(p.radius_m > 0 ? kNeutralColor : kIvoryColor);
      out.legend = "none (light grey spheres, ivory dice)";
      break;
    case ColorBy::Column: {
      const auto it = frame.extra.find(choice.column);
      if (it == frame.extra.end()) {
        throw std::invalid_argument("--color-by: expected auto, structure, type, height, none or a dump column (got '" +
                                    choice.column + "'; the dump has: " + column_list(frame) + ")");
      }
      double lo, hi;
      out.rgb = ramp(it->second, lo, hi);
      out.legend = range_text(choice.column.c_str(), lo, hi);
      break;
    }
    case ColorBy::Auto:
      break;
  }
  return out;
}

}  // namespace packsim::render
