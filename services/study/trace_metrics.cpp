#include "services/study/trace_metrics.hpp"

#include <charconv>
#include <fstream>
#include <limits>
#include <map>
#include <stdexcept>
#include <vector>

namespace tweezers::study {

namespace {

// ServoStatus.grasp (idl GraspState): GRASP_CLOSE and later mean the servo is closing.
constexpr double kGraspClose = 2.0;
constexpr double kContactPoint = 1.0, kContactSliding = 2.0;

struct Table {
  std::map<std::string, std::size_t> column;
  std::vector<std::vector<double>> rows;
  const std::string* path = nullptr;
  std::size_t col(const std::string& name) const {
    const auto it = column.find(name);
    if (it == column.end()) throw std::runtime_error(*path + ": no column '" + name + "'");
    return it->second;
  }
};

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::size_t start = 0;
  while (true) {
    const std::size_t c = line.find(',', start);
    out.push_back(line.substr(start, c == std::string::npos ? c : c - start));
    if (c == std::string::npos) return out;
    start = c + 1;
  }
}

Table read_table(const std::string& path) {
  std::ifstream f(path);
  if (!f) throw std::runtime_error(path + ": cannot read the trace");
  Table t;
  t.path = &path;
  std::string line;
  if (!std::getline(f, line)) throw std::runtime_error(path + ":1: empty trace");
  const auto header = split(line);
  for (std::size_t i = 0; i < header.size(); ++i) t.column[header[i]] = i;
  std::size_t n = 1;
  while (std::getline(f, line)) {
    ++n;
    const auto cells = split(line);
    if (cells.size() != header.size())
      throw std::runtime_error(path + ":" + std::to_string(n) + ": " +
                               std::to_string(cells.size()) + " cells, the header has " +
                               std::to_string(header.size()));
    std::vector<double> row(cells.size(), kNaN);
    for (std::size_t i = 0; i < cells.size(); ++i) {
      if (cells[i].empty()) continue;
      double v = 0.0;
      const auto [end, ec] = std::from_chars(cells[i].data(), cells[i].data() + cells[i].size(), v);
      if (ec != std::errc() || end != cells[i].data() + cells[i].size())
        throw std::runtime_error(path + ":" + std::to_string(n) + ": column '" + header[i] +
                                 "': '" + cells[i] + "' is not a number");
      row[i] = v;
    }
    t.rows.push_back(std::move(row));
  }
  return t;
}

double rel_speed(const Table& t, const std::vector<double>& r) {
  const double dx = r[t.col("target_vx")] - r[t.col("tip_vx")];
  const double dy = r[t.col("target_vy")] - r[t.col("tip_vy")];
  const double dz = r[t.col("target_vz")] - r[t.col("tip_vz")];
  return std::sqrt(dx * dx + dy * dy + dz * dz);
}

void touchdown(const Table& t, const TraceParams& p, TrialMetrics& m) {
  const std::size_t on_table = t.col("tip_on_table"), time = t.col("t");
  std::size_t first = t.rows.size();
  for (std::size_t i = 0; i < t.rows.size(); ++i) {
    if (t.rows[i][on_table] == 1.0) {
      first = i;
      break;
    }
  }
  if (first == t.rows.size()) {
    // The tips never reached the table (the grasp closed above it): the window starts
    // where the descent ends, the first frame within 0.5 mm of the trial's lowest tip.
    const std::size_t z = t.col("tip_z");
    double lowest = std::numeric_limits<double>::infinity();
    for (const auto& r : t.rows) lowest = std::min(lowest, r[z]);
    for (first = 0; first < t.rows.size() && !(t.rows[first][z] <= lowest + 5e-4); ++first) {
    }
    if (first == t.rows.size()) return;
  }
  const std::size_t tu = t.col("true_target_u"), tv = t.col("true_target_v");
  const std::size_t pu = t.col("true_tip_u"), pv = t.col("true_tip_v"), vis = t.col("visible");
  const std::size_t vx = t.col("tip_vx"), vy = t.col("tip_vy"), vz = t.col("tip_vz");
  const double end = t.rows[first][time] + p.after_touchdown_s;
  double err2 = 0.0, jerk2 = 0.0;
  int n_err = 0, n_jerk = 0;
  for (std::size_t i = first; i < t.rows.size() && t.rows[i][time] <= end + 1e-9; ++i) {
    const auto& r = t.rows[i];
    if (r[vis] == 1.0) {
      err2 += std::pow(r[tu] - r[pu], 2) + std::pow(r[tv] - r[pv], 2);
      ++n_err;
    }
    if (i + 2 < t.rows.size()) {
      const auto& r1 = t.rows[i + 1];
      const auto& r2 = t.rows[i + 2];
      const double dt1 = r1[time] - r[time], dt2 = r2[time] - r1[time];
      if (!(dt1 > 0.0 && dt2 > 0.0)) continue;
      double j2 = 0.0;
      for (std::size_t c : {vx, vy, vz}) {
        const double a0 = (r1[c] - r[c]) / dt1, a1 = (r2[c] - r1[c]) / dt2;
        j2 += std::pow((a1 - a0) / (0.5 * (dt1 + dt2)), 2);
      }
      jerk2 += j2;
      ++n_jerk;
    }
  }
  if (n_err > 0) m.touchdown_error_px = std::sqrt(err2 / n_err);
  if (n_jerk > 0) m.touchdown_jerk_m_s3 = std::sqrt(jerk2 / n_jerk);
}

void contact_events(const Table& t, TrialMetrics& m) {
  const std::size_t contact = t.col("contact"), on_table = t.col("tip_on_table");
  int slips = 0, turns = 0;
  double prev = kNaN;
  for (const auto& r : t.rows) {
    const double c = r[contact];
    if (c == kContactSliding && prev != kContactSliding) ++slips;
    if (c == kContactPoint && prev != kContactPoint && r[on_table] != 1.0) ++turns;
    prev = c;
  }
  m.slip_events = slips;
  m.turn_events_air = turns;
}

void closing(const Table& t, const TraceParams& p, TrialMetrics& m) {
  const std::size_t grasp = t.col("grasp"), gap = t.col("tip_gap");
  const std::size_t ty = t.col("target_y"), py = t.col("tip_y");
  bool closing = false;
  for (std::size_t i = 0; i < t.rows.size(); ++i) {
    const auto& r = t.rows[i];
    if (!closing && r[grasp] >= kGraspClose) {
      closing = true;
      m.close_rel_speed_m_s = rel_speed(t, r);
    }
    // The sim's touch rule: the nearer arm reaches the grain once half the tip gap is
    // within the grain's lateral offset plus its radius.
    if (closing && 0.5 * r[gap] <= std::abs(r[ty] - r[py]) + p.grain_radius_m) {
      // The frame before: by this one the grain may be held, moving with the tips.
      m.touch_rel_speed_m_s = rel_speed(t, i > 0 ? t.rows[i - 1] : r);
      m.flip_margin_m_s = p.flip_speed_m_s - m.touch_rel_speed_m_s;
      return;
    }
  }
}

}  // namespace

TrialMetrics trace_metrics(const std::string& csv_path, const TraceParams& p) {
  const Table t = read_table(csv_path);
  TrialMetrics m;
  if (t.rows.empty()) return m;
  touchdown(t, p, m);
  contact_events(t, m);
  closing(t, p, m);
  return m;
}

}  // namespace tweezers::study
