#include "services/trials/trace_writer.hpp"

#include <fstream>

#include "common/trace_stamps.hpp"
#include "services/trials/trace_columns.hpp"

namespace tweezers::trials {

namespace {

constexpr const char* kHeader =
    "frame_seq,t,true_target_u,true_target_v,visible,true_tip_u,true_tip_v,tip_z,contact,"
    "tip_on_table,grip_force,tip_gap,target_valid,target_u,target_v,target_du,target_dv,"
    "tip_valid,tip_u,tip_v,target_sd_px,tip_sd_px,grasp,phase,error_u,error_v,gain,servo_grip,"
    "tracker_us,tracker_processing_us,sim_us,servo_us,command_us,e2e_us";

void truth_cells(std::ostream& f, const msgs::GroundTruth& g) {
  f << g.frame_seq() << ',' << g.sim_time() << ',' << g.target_u() << ',' << g.target_v() << ','
    << g.target_visible() << ',' << g.tip_u() << ',' << g.tip_v() << ',' << g.tip_pos().z() << ','
    << static_cast<int>(g.contact()) << ',' << g.tip_on_table() << ',' << g.grip_force() << ','
    << g.tip_gap();
}

void feature_cells(std::ostream& f, const msgs::Features* ft) {
  if (!ft) {
    f << ",,,,,,,,,,";
    return;
  }
  f << ',' << ft->target().valid() << ',' << ft->target().u() << ',' << ft->target().v() << ','
    << ft->target().du() << ',' << ft->target().dv() << ',' << ft->tip().valid() << ','
    << ft->tip().u() << ',' << ft->tip().v() << ',' << ft->target().position_sd_px() << ','
    << ft->tip().position_sd_px();
}

void status_cells(std::ostream& f, const msgs::ServoStatus* st) {
  if (!st) {
    f << ",,,,,,";
    return;
  }
  f << ',' << static_cast<int>(st->grasp()) << ',' << st->phase() << ',' << st->error_u() << ','
    << st->error_v() << ',' << st->gain() << ',' << st->grip_force();
}

// An interval in microseconds, or an empty cell when a stamp is missing or out of order.
void interval_cell(std::ostream& f, std::uint64_t from, std::uint64_t to) {
  f << ',';
  if (const auto d = common::stamp_delta(from, to)) f << static_cast<double>(*d) / 1e3;
}

// Where the frame's time went. From its features: frame written -> features written, and
// the tracker's own share of it (the rest is the frame's delivery). From the trace of the
// command that answered it as the sim applied it: exposure -> frame written, features ->
// command written, command -> applied, and end to end.
void timing_cells(std::ostream& f, const msgs::Features* ft, const msgs::Trace* a) {
  if (ft) {
    interval_cell(f, ft->trace().frame_pub_ns(), ft->trace().features_pub_ns());
    f << ',' << static_cast<double>(ft->processing_ns()) / 1e3;
  } else {
    f << ",,";
  }
  if (a) {
    interval_cell(f, a->exposure_ns(), a->frame_pub_ns());
    interval_cell(f, a->features_pub_ns(), a->command_pub_ns());
    interval_cell(f, a->command_pub_ns(), a->applied_ns());
    interval_cell(f, a->exposure_ns(), a->applied_ns());
  } else {
    f << ",,,,";
  }
}

template <class Map>
const typename Map::mapped_type* find_in(const Map& m, std::uint64_t key) {
  const auto it = m.find(key);
  return it == m.end() ? nullptr : &it->second;
}

}  // namespace

void TraceWriter::write_row(std::ostream& f, const msgs::GroundTruth& g) const {
  const msgs::Features* ft = find_in(features_, g.frame_seq());
  truth_cells(f, g);
  feature_cells(f, ft);
  status_cells(f, find_in(status_, g.frame_seq()));
  timing_cells(f, ft, find_in(applied_, g.frame_seq()));
  write_truth_extra(f, g);
  f << ',' << static_cast<int>(g.outcome()) << '\n';
}

void TraceWriter::write(std::ostream& out) const {
  out << kHeader << kTruthExtraHeader << ",outcome\n";
  for (const auto& g : truth_) write_row(out, g);
}

bool TraceWriter::write_file(const std::string& path) const {
  std::ofstream f(path);
  write(f);
  f.flush();
  return static_cast<bool>(f);
}

void TraceWriter::clear() {
  truth_.clear();
  features_.clear();
  status_.clear();
  applied_.clear();
}

}  // namespace tweezers::trials
