#include "synth/season.h"

#include <algorithm>
#include <map>
#include <cmath>
#include <cstdio>
#include <numeric>
#include <random>

#include "core/data_path.h"
#include "core/error.h"
#include "core/output_files.h"

namespace skjump {
namespace {

constexpr double kEquipmentMass = 10.5;  // kg, thesis Table 6 (72.1 kg in all, 61.6 kg body)

struct GroupStats {
  double eps_mean, eps_sd, height_mean, height_sd, mass_mean, mass_sd;
};

GroupStats GroupFromReference(const Json& groups, const std::string& name) {
  auto value = [&](const char* field) { return groups.at(field).at(name).at("value").get<double>(); };
  auto sd = [&](const char* field) { return groups.at(field).at(name).at("sd").get<double>(); };
  return {value("eps_0m_deg"), sd("eps_0m_deg"), value("height_cm") / 100, sd("height_cm") / 100,
          value("total_mass_kg"), sd("total_mass_kg")};
}

double Lerp(double a, double b, double w) { return a + (b - a) * w; }

std::optional<double> LerpOptional(const std::optional<double>& a, const std::optional<double>& b, double w) {
  if (a && b) return Lerp(*a, *b, w);
  return a ? a : b;
}

// The 5 m knot's leg and trunk angles (tau = theta + gamma, kappa = epsilon - 180 + tau).
double Tau5(const PostureKnot& k) { return k.tau ? *k.tau : *k.theta + *k.gamma; }
double Kappa5(const PostureKnot& k) { return k.kappa ? *k.kappa : *k.epsilon - 180 + Tau5(k); }

// The groups' changes over 0-5 m at a take-off hip angle (the presets interpolated).
struct Changes {
  double tau, kappa;
};
Changes PresetChanges(double epsilon_0m) {
  const PosturePreset p = IndividualPosture(epsilon_0m, 0, NAN, NAN);
  return {Tau5(p.knots.back()) - *p.knots.front().tau, Kappa5(p.knots.back()) - *p.knots.front().kappa};
}

void Check(bool ok, const std::string& option, const std::string& range) {
  if (!ok) throw UsageError(option + " must be " + range);
}

// Off means no relation in this season, not only in the population: the athletes' changes lose
// their sample regression on epsilon_0m (12 independent draws would still give |r| up to ~0.5).
void RemoveLinearTrend(std::vector<SeasonAthlete>& athletes) {
  const double n = static_cast<double>(athletes.size());
  double me = 0, mt = 0, mk = 0;
  for (const auto& a : athletes) me += a.epsilon_0m / n, mt += a.delta_tau / n, mk += a.delta_kappa / n;
  double see = 0, set = 0, sek = 0;
  for (const auto& a : athletes) {
    const double e = a.epsilon_0m - me;
    see += e * e, set += e * (a.delta_tau - mt), sek += e * (a.delta_kappa - mk);
  }
  for (auto& a : athletes) {
    a.delta_tau -= set / see * (a.epsilon_0m - me);
    a.delta_kappa -= sek / see * (a.epsilon_0m - me);
  }
}

}  // namespace

PosturePreset IndividualPosture(double epsilon_0m, double tau_offset, double delta_tau, double delta_kappa) {
  const PosturePreset large = PosturePresetByName("hip_large"), small = PosturePresetByName("hip_small");
  const double eps_small = *small.knots[0].epsilon, eps_large = *large.knots[0].epsilon;
  const double w = std::clamp((epsilon_0m - eps_small) / (eps_large - eps_small), -0.6, 1.6);
  PosturePreset p = small;
  for (size_t k = 0; k < p.knots.size(); ++k) {
    PostureKnot& knot = p.knots[k];
    const PostureKnot &a = small.knots[k], &b = large.knots[k];
    knot.epsilon = LerpOptional(a.epsilon, b.epsilon, w), knot.theta = LerpOptional(a.theta, b.theta, w);
    knot.tau = LerpOptional(a.tau, b.tau, w), knot.kappa = LerpOptional(a.kappa, b.kappa, w);
    knot.gamma = LerpOptional(a.gamma, b.gamma, w), knot.alpha = LerpOptional(a.alpha, b.alpha, w);
  }
  p.knee_0 = Lerp(small.knee_0, large.knee_0, w);
  p.edge_speed = Lerp(small.edge_speed, large.edge_speed, w);
  p.vmax = Lerp(small.vmax, large.vmax, w);
  p.f2_f1 = Lerp(small.f2_f1, large.f2_f1, w);
  p.aero_model = w >= 0.5 ? large.aero_model : small.aero_model;
  // Take-off: the athlete's epsilon, tau moved by the offset with kappa (epsilon stays).
  PostureKnot& k0 = p.knots.front();
  const double tau0_groups = *k0.tau, kappa0_groups = *k0.epsilon - 180 + *k0.tau;
  k0.epsilon = epsilon_0m;
  k0.tau = tau0_groups + tau_offset;
  k0.kappa = epsilon_0m - 180 + *k0.tau;
  k0.theta = *k0.tau - *k0.gamma;
  PostureKnot& k5 = p.knots.back();
  const double dtau_groups = Tau5(k5) - tau0_groups, dkappa_groups = Kappa5(k5) - kappa0_groups;
  if (std::isfinite(delta_tau) && std::isfinite(delta_kappa)) {
    // Between the ends, the groups' curves shifted by a part growing linearly with the distance.
    auto shift = [&](double d, double change, double groups) { return tau_offset + d / 5 * (change - groups); };
    for (size_t k = 1; k + 1 < p.knots.size(); ++k) {
      PostureKnot& knot = p.knots[k];
      const double ct = shift(knot.at, delta_tau, dtau_groups), ck = shift(knot.at, delta_kappa, dkappa_groups);
      if (knot.tau) *knot.tau += ct;
      if (knot.theta) *knot.theta += ct;
      if (knot.kappa) *knot.kappa += ck;
      if (knot.epsilon) *knot.epsilon += ck - ct;
    }
    k5.tau = *k0.tau + delta_tau;
    k5.kappa = *k0.kappa + delta_kappa;
  } else {
    k5.tau = Tau5(k5), k5.kappa = Kappa5(k5);
  }
  k5.epsilon = 180 + *k5.kappa - *k5.tau;
  k5.theta = *k5.tau - *k5.gamma;
  k5.alpha.reset();  // gamma is given: the ski follows it exactly
  char text[160];
  std::snprintf(text, sizeof text, "individual (epsilon_0m %.1f deg, delta_tau %.1f, delta_kappa %.1f deg)", epsilon_0m,
                *k5.tau - *k0.tau, *k5.kappa - *k0.kappa);
  p.name = "individual";
  p.description = text;
  p.notes = {"the thesis's Hip_Small and Hip_Large 0-5 m knots interpolated at the athlete's epsilon_0m, tau and "
             "kappa moved so that the changes over 0-5 m are the season's drawn values (synth/season.h)"};
  return p;
}

SeasonPlan PlanSeason(const SeasonOptions& o, const Json& reference) {
  Check(o.athletes >= 2 && o.athletes <= 200, "--season", "between 2 and 200 athletes");
  Check(o.jumps >= 1 && o.jumps <= 20, "--jumps", "between 1 and 20");
  const SeasonRelation& rel = o.relation;
  Check(std::isfinite(rel.tau_slope) && std::abs(rel.tau_slope) <= 3, "--relation-tau-slope", "between -3 and 3 deg/deg");
  Check(std::isfinite(rel.kappa_slope) && std::abs(rel.kappa_slope) <= 3, "--relation-kappa-slope",
        "between -3 and 3 deg/deg");
  Check(std::abs(rel.tau_r) > 0.05 && std::abs(rel.tau_r) < 1 && (rel.tau_r > 0) == (rel.tau_slope > 0),
        "--relation-tau-r", "between 0.05 and 1 in size, with the sign of the slope");
  Check(std::abs(rel.kappa_r) > 0.05 && std::abs(rel.kappa_r) < 1 && (rel.kappa_r > 0) == (rel.kappa_slope > 0),
        "--relation-kappa-r", "between 0.05 and 1 in size, with the sign of the slope");
  const Json& groups = reference.at("experiment3_chapter4").at("groups");
  const GroupStats large = GroupFromReference(groups, "Hip_Large"), small = GroupFromReference(groups, "Hip_Small");
  // The season's spread of epsilon_0m: half the athletes from each group.
  const double eps_mean = (large.eps_mean + small.eps_mean) / 2;
  const double eps_sd = std::sqrt((large.eps_sd * large.eps_sd + small.eps_sd * small.eps_sd) / 2 +
                                  std::pow((large.eps_mean - small.eps_mean) / 2, 2));
  const Changes centre = PresetChanges(eps_mean);
  // y's SD from slope and r: sd_y = |slope| sd_eps / |r|; the residual's, sd_y sqrt(1 - r^2).
  const double tau_sd = std::abs(rel.tau_slope) * eps_sd / std::abs(rel.tau_r);
  const double kappa_sd = std::abs(rel.kappa_slope) * eps_sd / std::abs(rel.kappa_r);
  const double tau_res = rel.on ? tau_sd * std::sqrt(1 - rel.tau_r * rel.tau_r) : tau_sd;
  const double kappa_res = rel.on ? kappa_sd * std::sqrt(1 - rel.kappa_r * rel.kappa_r) : kappa_sd;
  const double tau_slope = rel.on ? rel.tau_slope : 0, kappa_slope = rel.on ? rel.kappa_slope : 0;

  SeasonPlan plan;
  std::mt19937_64 rng(o.seed * 0x9E3779B97F4A7C15ULL + 17);
  std::normal_distribution<double> normal(0, 1);
  for (int i = 0; i < o.athletes; ++i) {
    const bool is_large = i % 2 == 0;
    const GroupStats& g = is_large ? large : small;
    SeasonAthlete a;
    char name[32];
    std::snprintf(name, sizeof name, "S%02d", i + 1);
    a.name = name;
    a.group = is_large ? "Hip_Large" : "Hip_Small";
    a.epsilon_0m = std::clamp(g.eps_mean + g.eps_sd * normal(rng), 100.0, 140.0);
    a.height = std::clamp(g.height_mean + g.height_sd * normal(rng), 1.55, 1.95);
    a.body_mass = std::clamp(g.mass_mean + g.mass_sd * normal(rng) - kEquipmentMass, 50.0, 80.0);
    a.tau_0m = 1.5 * normal(rng);  // offset from the groups' tau at this epsilon (Fig. 19a: SD 0.9-2.7 deg)
    a.delta_tau = centre.tau + tau_slope * (a.epsilon_0m - eps_mean) + tau_res * normal(rng);
    a.delta_kappa = centre.kappa + kappa_slope * (a.epsilon_0m - eps_mean) + kappa_res * normal(rng);
    const PosturePreset p = IndividualPosture(a.epsilon_0m, a.tau_0m, a.delta_tau, a.delta_kappa);
    a.edge_speed = p.edge_speed + 0.15 * normal(rng);
    a.vmax = std::clamp(p.vmax + 0.05 * normal(rng), 2.1, 2.45);
    a.f2_f1 = std::clamp(p.f2_f1 + 0.05 * normal(rng), 1.08, 1.45);
    a.knee_0 = p.knee_0;
    plan.athletes.push_back(a);
  }
  if (!rel.on) RemoveLinearTrend(plan.athletes);
  for (int i = 0; i < o.athletes; ++i) {
    const SeasonAthlete& a = plan.athletes[i];
    for (int j = 0; j < o.jumps; ++j) {
      SeasonJump jump;
      char id[32];
      std::snprintf(id, sizeof id, "%s_j%d", a.name.c_str(), j + 1);
      jump.id = id;
      jump.athlete = i, jump.jump = j + 1;
      jump.seed = o.seed * 1000 + static_cast<uint64_t>(i * 20 + j + 1);
      // Jump to jump: about 1 deg of epsilon_0m, the changes following the athlete's relation.
      const double de = 1.0 * normal(rng);
      jump.epsilon_0m = a.epsilon_0m + de;
      jump.delta_tau = a.delta_tau + tau_slope * de + 0.3 * normal(rng);
      jump.delta_kappa = a.delta_kappa + kappa_slope * de + 0.3 * normal(rng);
      jump.edge_speed = a.edge_speed + 0.05 * normal(rng);
      jump.posture = IndividualPosture(jump.epsilon_0m, a.tau_0m + 0.3 * normal(rng), jump.delta_tau, jump.delta_kappa);
      jump.posture.knee_0 = a.knee_0;
      jump.posture.vmax = a.vmax;
      jump.posture.f2_f1 = a.f2_f1;
      jump.posture.edge_speed = jump.edge_speed;
      plan.jumps.push_back(std::move(jump));
    }
  }
  plan.population = {
      {"source", "data/thesis_reference.json experiment3_chapter4.groups (thesis 4.2.1, Fig. 18a) and Fig. 20 (4.3.1.b, 4.4.3.b)"},
      {"groups", {{"Hip_Large", {{"epsilon_0m", large.eps_mean}, {"sd", large.eps_sd}}},
                  {"Hip_Small", {{"epsilon_0m", small.eps_mean}, {"sd", small.eps_sd}}}}},
      {"epsilon_0m_mean", eps_mean}, {"epsilon_0m_sd", eps_sd},
      {"relation", {{"on", rel.on}, {"tau_slope", tau_slope}, {"tau_r", rel.on ? rel.tau_r : 0.0},
                    {"kappa_slope", kappa_slope}, {"kappa_r", rel.on ? rel.kappa_r : 0.0},
                    {"delta_tau_at_mean", centre.tau}, {"delta_kappa_at_mean", centre.kappa},
                    {"delta_tau_sd", tau_sd}, {"delta_kappa_sd", kappa_sd},
                    {"delta_tau_residual_sd", tau_res}, {"delta_kappa_residual_sd", kappa_res}}}};
  return plan;
}

}  // namespace skjump

namespace skjump {
namespace {

// Least-squares slope and Pearson r of y on x.
Json Line(const std::vector<double>& x, const std::vector<double>& y) {
  const double n = static_cast<double>(x.size());
  const double mx = std::accumulate(x.begin(), x.end(), 0.0) / n, my = std::accumulate(y.begin(), y.end(), 0.0) / n;
  double sxx = 0, syy = 0, sxy = 0;
  for (size_t i = 0; i < x.size(); ++i)
    sxx += (x[i] - mx) * (x[i] - mx), syy += (y[i] - my) * (y[i] - my), sxy += (x[i] - mx) * (y[i] - my);
  return {{"n", x.size()}, {"slope", sxy / sxx}, {"intercept", my - sxy / sxx * mx}, {"r", sxy / std::sqrt(sxx * syy)}};
}

const std::vector<std::string> kTruthQuantities = {"epsilon", "theta", "alpha", "gamma", "beta", "tau", "tau_dot",
                                                   "kappa", "kappa_dot", "Vx", "Vy", "V", "dVy", "DCGy", "knee"};

// The season's own truth: each athlete's mean over its jumps, the median split by epsilon_0m (the
// study's rule: upper half Hip_Large), the groups' per-metre means and SDs, Fig. 20's lines.
Json SeasonTruth(const SeasonPlan& plan, const std::vector<Json>& truths) {
  const size_t n = plan.athletes.size();
  std::vector<std::map<std::string, double>> means(n);
  std::vector<int> counts(n, 0);
  for (size_t k = 0; k < plan.jumps.size(); ++k) {
    const Json& t = truths[k];
    auto& m = means[plan.jumps[k].athlete];
    ++counts[plan.jumps[k].athlete];
    // epsilon_0m is the 0 m row's epsilon (added with the rows below), as in the study's metrics.
    m["delta_tau"] += t["delta_tau"].get<double>();
    m["delta_kappa"] += t["delta_kappa"].get<double>();
    for (const Json& row : t["by_distance"])
      for (const auto& q : kTruthQuantities) m[q + "_" + std::to_string(row["distance"].get<int>()) + "m"] += row[q].get<double>();
  }
  for (size_t i = 0; i < n; ++i)
    for (auto& [name, v] : means[i]) v /= counts[i];
  std::vector<size_t> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) { return means[a]["epsilon_0m"] > means[b]["epsilon_0m"]; });
  Json athletes = Json::array(), groups = Json::object();
  std::vector<double> eps, dtau, dkappa;
  for (size_t i = 0; i < n; ++i) {
    eps.push_back(means[i]["epsilon_0m"]), dtau.push_back(means[i]["delta_tau"]), dkappa.push_back(means[i]["delta_kappa"]);
    const size_t rank = static_cast<size_t>(std::find(order.begin(), order.end(), i) - order.begin());
    const std::string group = rank < n / 2 ? "Hip_Large" : rank >= n - n / 2 ? "Hip_Small" : "";
    athletes.push_back({{"name", plan.athletes[i].name}, {"split_group", group}, {"means", means[i]}});
  }
  for (const std::string group : {"Hip_Large", "Hip_Small"}) {
    Json g = Json::object();
    for (const auto& [name, unused] : means[0]) {
      std::vector<double> v;
      for (size_t i = 0; i < n; ++i)
        if (athletes[i]["split_group"] == group) v.push_back(means[i][name]);
      const double mean = std::accumulate(v.begin(), v.end(), 0.0) / v.size();
      double ss = 0;
      for (double x : v) ss += (x - mean) * (x - mean);
      g[name] = {{"mean", mean}, {"sd", v.size() > 1 ? std::sqrt(ss / (v.size() - 1)) : 0.0}, {"n", v.size()}};
    }
    groups[group] = g;
  }
  return {{"athletes", athletes},
          {"split_groups", groups},
          {"epsilon_0m_vs_delta_tau", Line(eps, dtau)},
          {"epsilon_0m_vs_delta_kappa", Line(eps, dkappa)}};
}

}  // namespace

void WriteSeason(const SeasonOptions& options, const std::filesystem::path& out, bool force,
                 const SynthProgress& progress) {
  const Json reference = ReadJsonFile(DataDirectory() / "thesis_reference.json");
  const SeasonPlan plan = PlanSeason(options, reference);
  ValidateSynthOptions(options.trial);
  OutputDirectory dir(out, force);
  std::vector<Json> truths;
  Json jumps = Json::array();
  for (const SeasonJump& jump : plan.jumps) {
    const SeasonAthlete& a = plan.athletes[jump.athlete];
    SynthOptions trial = options.trial;
    trial.seed = jump.seed;
    trial.individual = jump.posture;
    trial.athlete_name = a.name;
    trial.athlete_height = a.height;
    trial.body_mass = a.body_mass;
    trial.trial_fields = {{"id", jump.id}, {"round", jump.jump},
                          {"session", {{"date", "2026-01-" + std::string(jump.jump < 10 ? "0" : "") + std::to_string(jump.jump)},
                                       {"hill", "hakuba_k90"}, {"conditions", "synthetic season"}}}};
    if (progress) progress("trial " + std::to_string(truths.size() + 1) + "/" + std::to_string(plan.jumps.size()) + ": " + jump.id);
    WriteSyntheticTrial(trial, dir.staging() / jump.id, false);
    truths.push_back(ReadJsonFile(dir.staging() / jump.id / "truth" / "takeoff.json"));
    jumps.push_back({{"id", jump.id}, {"athlete", a.name}, {"jump", jump.jump}, {"seed", jump.seed},
                     {"drawn", {{"epsilon_0m", jump.epsilon_0m}, {"delta_tau", jump.delta_tau}, {"delta_kappa", jump.delta_kappa},
                                {"edge_speed", jump.edge_speed}}},
                     {"truth", {{"epsilon_0m", truths.back()["by_distance"][0]["epsilon"]},
                                {"delta_tau", truths.back()["delta_tau"]}, {"delta_kappa", truths.back()["delta_kappa"]}}}});
  }
  Json athletes = Json::array();
  for (const SeasonAthlete& a : plan.athletes)
    athletes.push_back({{"name", a.name}, {"drawn_from", a.group}, {"height", a.height}, {"body_mass", a.body_mass},
                        {"epsilon_0m", a.epsilon_0m}, {"tau_offset", a.tau_0m}, {"delta_tau", a.delta_tau},
                        {"delta_kappa", a.delta_kappa}, {"edge_speed", a.edge_speed}, {"vmax", a.vmax}, {"f2_f1", a.f2_f1}});
  const Json season = {{"athletes_count", plan.athletes.size()}, {"jumps_per_athlete", options.jumps},
                       {"seed", options.seed}, {"population", plan.population}, {"athletes", athletes},
                       {"jumps", jumps}, {"truth", SeasonTruth(plan, truths)}};
  dir.Write("season.json", DumpJson(season));
  dir.Commit();
}

}  // namespace skjump
