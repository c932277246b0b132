#include "services/study/study_report.hpp"

#include <algorithm>
#include <cstdio>
#include <map>
#include <stdexcept>

#include "services/study/paired_stats.hpp"

namespace tweezers::study {

using nlohmann::json;

namespace {

// The metrics by name, in the report's order.
const std::vector<std::pair<const char*, double TrialMetrics::*>>& metric_fields() {
  static const std::vector<std::pair<const char*, double TrialMetrics::*>> f = {
      {"touchdown_error_px", &TrialMetrics::touchdown_error_px},
      {"touchdown_jerk_m_s3", &TrialMetrics::touchdown_jerk_m_s3},
      {"slip_events", &TrialMetrics::slip_events},
      {"turn_events_air", &TrialMetrics::turn_events_air},
      {"close_rel_speed_m_s", &TrialMetrics::close_rel_speed_m_s},
      {"touch_rel_speed_m_s", &TrialMetrics::touch_rel_speed_m_s},
      {"flip_margin_m_s", &TrialMetrics::flip_margin_m_s},
  };
  return f;
}

json number(double v) {
  return std::isfinite(v) ? json(v) : json(nullptr);
}
double number(const json& j) {
  return j.is_number() ? j.get<double>() : kNaN;
}

MetricSummary summarize(std::vector<double> v) {
  MetricSummary s;
  v.erase(std::remove_if(v.begin(), v.end(), [](double x) { return !std::isfinite(x); }), v.end());
  s.count = v.size();
  if (v.empty()) return s;
  std::sort(v.begin(), v.end());
  const std::size_t h = v.size() / 2;
  s.median = v.size() % 2 ? v[h] : 0.5 * (v[h - 1] + v[h]);
  double sum = 0.0;
  for (double x : v) sum += x;
  s.mean = sum / static_cast<double>(v.size());
  return s;
}

const Cell* find_cell(const StudyReport& r, const std::string& variant,
                      const std::string& scenario) {
  for (const auto& c : r.cells)
    if (c.variant == variant && c.scenario == scenario) return &c;
  return nullptr;
}

std::vector<bool> successes(const Cell& c) {
  std::vector<bool> s;
  for (const auto& t : c.trials) s.push_back(t.outcome == "grasped");
  return s;
}

bool same_indexes(const Cell& a, const Cell& b) {
  if (a.trials.size() != b.trials.size()) return false;
  for (std::size_t i = 0; i < a.trials.size(); ++i)
    if (a.trials[i].index != b.trials[i].index || a.trials[i].seed != b.trials[i].seed)
      return false;
  return true;
}

}  // namespace

CellSummary summarize_cell(const StudyReport& r, const Cell& c) {
  CellSummary s;
  s.n = c.trials.size();
  std::map<std::string, std::size_t> outcomes;
  std::vector<double> ttg;
  for (const auto& t : c.trials) {
    if (t.outcome == "grasped") {
      ++s.grasped;
      ttg.push_back(t.time_to_grasp_ms);
    } else {
      ++outcomes[t.outcome];
    }
  }
  s.outcomes.assign(outcomes.begin(), outcomes.end());
  s.rate = s.n ? static_cast<double>(s.grasped) / static_cast<double>(s.n) : 0.0;
  const Interval ci = common::wilson_interval(s.grasped, s.n);
  s.ci_low = ci.low;
  s.ci_high = ci.high;
  const Cell* base = find_cell(r, r.baseline, c.scenario);
  if (c.variant != r.baseline && base && same_indexes(*base, c)) {
    const PairedDifference d = paired_difference(count_pairs(successes(c), successes(*base)));
    s.paired = true;
    s.diff = d.difference;
    s.diff_low = d.ci95.low;
    s.diff_high = d.ci95.high;
    s.mcnemar_p = d.mcnemar_p;
  }
  s.metrics.emplace_back("time_to_grasp_ms", summarize(ttg));
  for (const auto& [name, field] : metric_fields()) {
    std::vector<double> v;
    for (const auto& t : c.trials) v.push_back(t.metrics.*field);
    s.metrics.emplace_back(name, summarize(v));
  }
  return s;
}

StudyReport empty_report(const Study& study, std::size_t trials, std::uint64_t seed, Shard shard) {
  StudyReport r;
  r.study = study.name;
  r.seed = seed;
  r.trials = trials;
  r.baseline = study.baseline;
  r.shard = shard;
  r.scenarios = study.scenarios;
  for (const auto& v : study.variants) {
    json set = json::object();
    for (const auto& o : v.set) {
      YAML::Emitter e;
      e << YAML::Flow << o.value;
      set[o.key] = e.c_str();
    }
    json jv = {{"name", v.name}, {"claim", v.claim}, {"set", set}};
    if (!v.axis.empty()) {
      jv["axis"] = v.axis;
      jv["x"] = v.x;
    }
    r.variants.push_back(jv);
  }
  for (const auto& sw : study.sweeps) {
    json js = {{"axis", sw.axis}, {"unit", sw.unit}};
    js["nominal"] = sw.has_nominal ? json(sw.nominal) : json(nullptr);
    r.sweeps.push_back(js);
  }
  return r;
}

json to_json(const StudyReport& r) {
  json j = {{"study", r.study},       {"seed", r.seed},           {"trials", r.trials},
            {"baseline", r.baseline}, {"scenarios", r.scenarios}, {"variants", r.variants},
            {"sweeps", r.sweeps}};
  if (r.shard.count > 1) j["shard"] = {{"index", r.shard.index}, {"count", r.shard.count}};
  json cells = json::array();
  for (const auto& c : r.cells) {
    const CellSummary s = summarize_cell(r, c);
    json jc = {
        {"variant", c.variant}, {"scenario", c.scenario}, {"n", s.n},
        {"grasped", s.grasped}, {"success_rate", s.rate}, {"success_ci95", {s.ci_low, s.ci_high}}};
    json fails = json::object();
    for (const auto& [name, k] : s.outcomes) fails[name] = k;
    jc["failures"] = fails;
    if (s.paired) {
      jc["vs_baseline"] = {{"difference", s.diff},
                           {"ci95_newcombe", {s.diff_low, s.diff_high}},
                           {"mcnemar_exact_p", s.mcnemar_p}};
    }
    json metrics = json::object();
    for (const auto& [name, m] : s.metrics)
      metrics[name] = {{"count", m.count}, {"median", number(m.median)}, {"mean", number(m.mean)}};
    jc["metrics"] = metrics;
    json trials = json::array();
    for (const auto& t : c.trials) {
      json jt = {{"index", t.index},
                 {"seed", t.seed},
                 {"outcome", t.outcome},
                 {"time_to_grasp_ms", number(t.time_to_grasp_ms)}};
      for (const auto& [name, field] : metric_fields()) jt[name] = number(t.metrics.*field);
      trials.push_back(jt);
    }
    jc["trials"] = trials;
    cells.push_back(jc);
  }
  j["cells"] = cells;
  return j;
}

StudyReport from_json(const json& j, const std::string& file) {
  try {
    StudyReport r;
    r.study = j.at("study").get<std::string>();
    r.seed = j.at("seed").get<std::uint64_t>();
    r.trials = j.at("trials").get<std::size_t>();
    r.baseline = j.at("baseline").get<std::string>();
    r.scenarios = j.at("scenarios").get<std::vector<std::string>>();
    r.variants = j.at("variants");
    r.sweeps = j.at("sweeps");
    if (j.contains("shard")) {
      r.shard = {j["shard"].at("index").get<int>(), j["shard"].at("count").get<int>()};
    }
    for (const auto& jc : j.at("cells")) {
      Cell c{jc.at("variant").get<std::string>(), jc.at("scenario").get<std::string>(), {}};
      for (const auto& jt : jc.at("trials")) {
        TrialResult t;
        t.index = jt.at("index").get<std::size_t>();
        t.seed = jt.at("seed").get<std::uint64_t>();
        t.outcome = jt.at("outcome").get<std::string>();
        t.time_to_grasp_ms = number(jt.at("time_to_grasp_ms"));
        for (const auto& [name, field] : metric_fields()) t.metrics.*field = number(jt.at(name));
        c.trials.push_back(t);
      }
      r.cells.push_back(std::move(c));
    }
    return r;
  } catch (const json::exception& e) {
    throw std::runtime_error(file + ": not a study report: " + e.what());
  }
}

StudyReport merge_reports(const std::vector<StudyReport>& shards) {
  if (shards.empty()) throw std::runtime_error("merge: no reports");
  const StudyReport& first = shards.front();
  const int count = first.shard.count;
  if (static_cast<int>(shards.size()) != count) {
    throw std::runtime_error("merge: " + std::to_string(shards.size()) + " reports for " +
                             std::to_string(count) + " shards");
  }
  std::vector<bool> seen(static_cast<std::size_t>(count), false);
  StudyReport out = first;
  out.shard = {0, 1};
  for (auto& c : out.cells) c.trials.clear();
  for (const auto& s : shards) {
    if (s.study != first.study || s.seed != first.seed || s.trials != first.trials ||
        s.baseline != first.baseline || s.scenarios != first.scenarios ||
        s.variants != first.variants || s.shard.count != count ||
        s.cells.size() != first.cells.size())
      throw std::runtime_error("merge: shard " + std::to_string(s.shard.index) +
                               " is not of the same study, seed, trial count and shard count");
    if (seen[static_cast<std::size_t>(s.shard.index)])
      throw std::runtime_error("merge: shard " + std::to_string(s.shard.index) + " given twice");
    seen[static_cast<std::size_t>(s.shard.index)] = true;
    for (std::size_t i = 0; i < s.cells.size(); ++i) {
      if (s.cells[i].variant != out.cells[i].variant ||
          s.cells[i].scenario != out.cells[i].scenario)
        throw std::runtime_error("merge: shard " + std::to_string(s.shard.index) +
                                 "'s cells differ from the first report's");
      auto& dst = out.cells[i].trials;
      dst.insert(dst.end(), s.cells[i].trials.begin(), s.cells[i].trials.end());
    }
  }
  for (auto& c : out.cells) {
    std::sort(c.trials.begin(), c.trials.end(),
              [](const TrialResult& a, const TrialResult& b) { return a.index < b.index; });
    for (std::size_t i = 0; i < c.trials.size(); ++i) {
      if (c.trials[i].index != i || c.trials.size() != out.trials)
        throw std::runtime_error("merge: cell " + c.variant + "/" + c.scenario + " has " +
                                 std::to_string(c.trials.size()) + " trials, want indexes 0.." +
                                 std::to_string(out.trials - 1) + " once each");
    }
  }
  return out;
}

}  // namespace tweezers::study
