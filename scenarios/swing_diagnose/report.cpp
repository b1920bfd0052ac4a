// diagnose-swing's JSON (keys in docs/swing_diagnose.md, those of the
// ball-flight diagnose where they apply) and its readable report.
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/units.h"
#include "core/version.h"
#include "scenarios/swing_diagnose/swing_diagnose.h"

namespace golfdrive::scenarios {
namespace {

nlohmann::json number(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

nlohmann::json summaryJson(const ResidualSummary& s) {
  return {{"rms", number(s.rms)}, {"bias", number(s.bias)}, {"max_abs", number(s.max_abs)},
          {"rms_sd_units", number(s.rms_sd)}, {"points", s.count}};
}

nlohmann::json structureJson(const ResidualStructure& st) {
  nlohmann::json channels = nlohmann::json::object();
  for (const auto& c : st.channels) {
    nlohmann::json phases = nlohmann::json::object();
    for (const auto& p : c.phases) phases[p.phase] = summaryJson(p);
    channels[c.name] = {{"unit", c.unit}, {"swing", summaryJson(c.swing)}, {"phases", phases}, {"reading", c.reading}};
  }
  return {{"channels", channels}, {"worst_channel", st.worst_channel}, {"worst_phase", st.worst_phase},
          {"worst_rms_sd_units", st.worst_rms_sd}, {"total_rms_sd_units", st.total_rms_sd}};
}

nlohmann::json driveJson(const SwingModelScore& s) {
  return {{"struck", s.drive_struck}, {"clubhead_speed_mph", number(s.clubhead_speed_mph)},
          {"carry_yd", s.drive_struck ? number(s.carry_yd) : nlohmann::json(nullptr)}};
}

nlohmann::json scoreJson(const SwingModelScore& s) {
  nlohmann::json j;
  j["name"] = s.name;
  j["parameters"] = s.parameters;
  j["uncertainty"] = s.uncertainty;
  j["score"] = s.holdout_loss;
  j["holdout_block_loss"] = s.block_loss;
  j["z"] = s.z_vs_baseline;
  j["significant"] = s.significant;
  j["aic"] = s.aic;
  j["bic"] = s.bic;
  j["holdout_rms"] = nlohmann::json::object();
  for (const auto& c : s.structure.channels) j["holdout_rms"][c.name + "_" + c.unit] = number(c.swing.rms);
  j["structure"] = structureJson(s.structure);
  j["drive"] = driveJson(s);
  j["simulations"] = s.evaluations;
  return j;
}

void printStructure(std::ostream& out, const ResidualStructure& st) {
  char b[320];
  std::snprintf(b, sizeof b, "  %-26s %9s %9s | %-24s %-24s %-24s\n", "channel (measured - model)", "rms", "SD units",
                "backswing rms/SD/bias", "early downswing", "late downswing");
  out << b;
  for (const auto& c : st.channels) {
    std::string phases;
    for (const auto& p : c.phases) {
      char q[64];
      std::snprintf(q, sizeof q, "%6.2f %5.1f %+7.2f     ", p.rms, p.rms_sd, p.bias);
      phases += q;
    }
    std::snprintf(b, sizeof b, "  %-26s %6.2f %-3s %8.2f | %s\n", c.name.c_str(), c.swing.rms, c.unit.c_str(),
                  c.swing.rms_sd, phases.c_str());
    out << b;
  }
  if (!st.worst_channel.empty())
    out << "  worst: " << st.worst_channel << " in the " << st.worst_phase << " ("
        << std::to_string(st.worst_rms_sd).substr(0, 5) << " SD units); over all: "
        << std::to_string(st.total_rms_sd).substr(0, 5) << " SD units\n";
  // In words: the channels furthest off at their worst phase, at most five.
  std::vector<const ChannelResiduals*> ranked;
  for (const auto& c : st.channels)
    if (!c.reading.empty()) ranked.push_back(&c);
  const auto worst = [](const ChannelResiduals* c) {
    double w = 0;
    for (const auto& p : c->phases) w = std::max(w, p.rms_sd);
    return w;
  };
  std::stable_sort(ranked.begin(), ranked.end(), [&](auto* a, auto* b) { return worst(a) > worst(b); });
  for (std::size_t i = 0; i < ranked.size() && i < 5; ++i) out << "  " << ranked[i]->reading << "\n";
}

}  // namespace

nlohmann::json swingDiagnoseJson(const SwingDiagnoseReport& r) {
  nlohmann::json j;
  j["golfdrive_version"] = versionString();
  j["input"] = {{"file", r.source}, {"format", r.format}, {"sha256", r.sha256}};
  j["scenario"] = r.scenario;
  j["seed"] = r.options.seed;
  j["blocks"] = r.options.blocks;
  j["folds"] = r.options.folds;
  j["alpha"] = r.options.family_alpha;
  j["events"] = {{"address_s", r.measured.events.address_s}, {"top_s", r.measured.events.top_s},
                 {"impact_s", r.measured.events.impact_s}, {"how", r.measured.events.how},
                 {"top_percent", kTopPercent}};
  j["channels"] = r.channels;
  j["ignored_columns"] = r.ignored_columns;
  nlohmann::json noise = nlohmann::json::object();
  for (const auto& [name, sd] : r.noise_sd)
    noise[name] = name == "pelvis_x" ? sd * 1e3 : units::radToDeg(sd);
  j["noise_sd"] = noise;   // deg, mm for pelvis_x
  j["measured"] = {{"impact_clubhead_speed_mph", number(units::mpsToMph(r.measured.impact_clubhead_speed_mps))}};
  j["as_optimised"] = scoreJson(r.as_optimised);
  j["best_timings"] = r.has_best_timings ? scoreJson(r.best_timings) : nlohmann::json(nullptr);
  j["baseline"] = scoreJson(r.baseline());
  j["candidates"] = nlohmann::json::array();
  for (const auto& c : r.candidates) j["candidates"].push_back(scoreJson(c));
  j["critical_z"] = r.critical_z;
  j["cause"] = r.cause;
  j["parameters"] = r.cause == "none" ? nlohmann::json::object() : nlohmann::json(r.extended.parameters);
  j["uncertainty"] = r.cause == "none" ? nlohmann::json::object() : nlohmann::json(r.extended.uncertainty);
  j["runner_up"] = r.runner_up;
  j["z_vs_runner_up"] = r.z_vs_runner_up;
  j["distinct_from_runner_up"] = r.distinct_from_runner_up;
  j["extended"] = scoreJson(r.extended);
  const SwingModelScore& b = r.baseline();
  j["gain"] = {{"total_rms_sd_units_before", b.structure.total_rms_sd},
               {"total_rms_sd_units_after", r.extended.structure.total_rms_sd},
               {"clubhead_speed_mph_change", number(r.extended.clubhead_speed_mph - b.clubhead_speed_mph)},
               {"carry_yd_change", b.drive_struck && r.extended.drive_struck ? number(r.extended.carry_yd - b.carry_yd)
                                                                          : nlohmann::json(nullptr)}};
  j["unexplained"] = r.unexplained;
  j["fully_explained"] = r.fully_explained;
  j["seconds"] = r.seconds;
  j["simulations"] = r.simulations;
  return j;
}

void printSwingDiagnoseReport(std::ostream& out, const SwingDiagnoseReport& r) {
  char b[400];
  out << "golfdrive diagnose-swing: " << r.source << " (" << r.format << ") against " << r.scenario << "\n";
  std::snprintf(b, sizeof b,
                "events (%s): address %.3f s, top %.3f s, impact %.3f s; normalised: address 0 %%, top %.0f %%, "
                "impact 100 %%\n",
                r.measured.events.how.c_str(), r.measured.events.address_s, r.measured.events.top_s,
                r.measured.events.impact_s, kTopPercent);
  out << b;
  if (!r.ignored_columns.empty()) out << "columns not read: " << r.ignored_columns.size() << "\n";
  out << "\n1. What is wrong: the model as optimised (the scenario's timings)\n";
  printStructure(out, r.as_optimised.structure);
  if (r.has_best_timings) {
    out << "\n   ... and with its 25 timings re-fitted to the data (best timings)\n";
    printStructure(out, r.best_timings.structure);
  }
  out << "\n2. Candidates (fitted on training time blocks, scored on held-out ones)\n";
  std::snprintf(b, sizeof b, "  %-16s %10s %8s %5s  %s\n", "name", "score", "z", "sig", "parameters (sd)");
  out << b;
  std::snprintf(b, sizeof b, "  %-16s %10.3f\n", r.baseline().name.c_str(), r.baseline().holdout_loss);
  out << b;
  for (const auto& c : r.candidates) {
    std::string params;
    for (const auto& [k, v] : c.parameters) {
      char q[96];
      std::snprintf(q, sizeof q, "%s %.4g (%.2g) ", k.c_str(), v, c.uncertainty.at(k));
      params += q;
    }
    std::snprintf(b, sizeof b, "  %-16s %10.3f %8.2f %5s  %s\n", c.name.c_str(), c.holdout_loss, c.z_vs_baseline,
                  c.significant ? "yes" : "no", params.c_str());
    out << b;
  }
  std::snprintf(b, sizeof b, "  critical z %.2f (alpha %.3g, Bonferroni over %zu)\n", r.critical_z,
                r.options.family_alpha, r.candidates.size());
  out << b;
  out << "\n3. Verdict: cause " << r.cause;
  if (r.cause != "none" && !r.runner_up.empty()) {
    std::snprintf(b, sizeof b, " (runner-up %s, z %.2f: %s)", r.runner_up.c_str(), r.z_vs_runner_up,
                  r.distinct_from_runner_up ? "distinct" : "not distinguishable");
    out << b;
  }
  out << "\n";
  if (!r.fully_explained) out << "  caution: the extended model leaves systematic error (section 4)\n";
  out << "\n4. Extended model (" << r.extended.name << ")\n";
  printStructure(out, r.extended.structure);
  const SwingModelScore& base = r.baseline();
  std::snprintf(b, sizeof b, "  drive: clubhead %.1f -> %.1f mph, carry %.1f -> %.1f yd",
                base.clubhead_speed_mph, r.extended.clubhead_speed_mph, base.carry_yd, r.extended.carry_yd);
  out << b;
  if (std::isfinite(r.measured.impact_clubhead_speed_mps))
    out << " (measured clubhead " << std::to_string(units::mpsToMph(r.measured.impact_clubhead_speed_mps)).substr(0, 5)
        << " mph)";
  out << "\n";
  for (const auto& u : r.unexplained) out << "  unexplained: " << u << "\n";
  std::snprintf(b, sizeof b, "\n%.1f s, %d model drives\n", r.seconds, r.simulations);
  out << b;
}

}  // namespace golfdrive::scenarios
