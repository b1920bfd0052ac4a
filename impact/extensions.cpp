// The impact extensions (extensions.h): properties of the clubhead that
// shape every launch (data.md: COR 0.83 at the centre, CG ≈ 35–45 mm behind
// the face, bulge ≈ 300 mm). Adding one is adding an entry here; every
// baseline must leave the impact unchanged (tests/impact/extensions_test.cpp).
#include "impact/extensions.h"

#include "core/units.h"

namespace golfdrive::impact {

const std::vector<HeadExtension>& headExtensions() {
  static const Clubhead head;
  static const std::vector<HeadExtension> extensions = {
      {"cor", "the face's centre COR differs from the head model's",
       {{"cor_at_centre", head.cor_at_centre, 0.6, 0.95, 1e-5}},
       [](const double* v, Clubhead& h) { h.cor_at_centre = v[0]; }},
      // CG position in frame H (x toward the target, so the CG is at x < 0;
      // y up; z toward the toe), mm.
      {"cg_offset", "the head's CG is elsewhere: depth (x), height (y), toe-ward (z), frame H",
       {{"cg_x_mm", units::mToMm(head.p_HCg_InH.x), -60.0, -20.0, 1e-3},
        {"cg_y_mm", units::mToMm(head.p_HCg_InH.y), -10.0, 12.0, 1e-3},
        {"cg_z_mm", units::mToMm(head.p_HCg_InH.z), -12.0, 12.0, 1e-3}},
       [](const double* v, Clubhead& h) {
         h.p_HCg_InH = {units::mmToM(v[0]), units::mmToM(v[1]), units::mmToM(v[2])};
       }},
      // 200 mm keeps the 100 mm wide face outline on the torus; beyond 800 mm
      // a face is practically flat heel to toe.
      {"bulge_radius", "the face's heel-toe curvature differs",
       {{"bulge_radius_mm", units::mToMm(head.bulge_radius_m), 200.0, 800.0, 1e-2}},
       [](const double* v, Clubhead& h) { h.bulge_radius_m = units::mmToM(v[0]); }},
  };
  return extensions;
}

}  // namespace golfdrive::impact
