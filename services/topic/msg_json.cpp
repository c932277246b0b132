#include "services/topic/msg_json.hpp"

namespace tweezers::topic {

namespace {

void point(common::JsonWriter& j, const char* name, const msgs::ImagePoint& p) {
  j.key(name).begin_object();
  j.key("valid").value(p.valid());
  j.key("quality").value(p.quality());
  j.key("position_sd_px").value(p.position_sd_px());
  j.key("u").value(p.u());
  j.key("v").value(p.v());
  j.key("du").value(p.du());
  j.key("dv").value(p.dv());
  j.end_object();
}

template <class Array>
void doubles(common::JsonWriter& j, const char* name, const Array& a, unsigned count) {
  j.key(name).begin_array();
  for (unsigned i = 0; i < count && i < a.size(); ++i) j.value(a[i]);
  j.end_array();
}

void vec(common::JsonWriter& j, const char* name, const msgs::Vec3& v) {
  j.key(name).begin_array().value(v.x()).value(v.y()).value(v.z()).end_array();
}

}  // namespace

void to_json(common::JsonWriter& j, const msgs::Trace& m) {
  j.begin_object();
  j.key("frame_seq").value(m.frame_seq());
  j.key("exposure_ns").value(m.exposure_ns());
  j.key("frame_pub_ns").value(m.frame_pub_ns());
  j.key("features_pub_ns").value(m.features_pub_ns());
  j.key("command_pub_ns").value(m.command_pub_ns());
  j.key("applied_ns").value(m.applied_ns());
  j.end_object();
}

void to_json(common::JsonWriter& j, const msgs::Frame& m) {
  j.begin_object();
  j.key("trace");
  to_json(j, m.trace());
  j.key("trial_id").value(m.trial_id());
  j.key("exposure_us").value(m.exposure_us());
  j.key("width").value(unsigned{m.width()});
  j.key("height").value(unsigned{m.height()});
  j.key("roi_x").value(unsigned{m.roi_x()});
  j.key("roi_y").value(unsigned{m.roi_y()});
  j.key("sensor_width").value(unsigned{m.sensor_width()});
  j.key("sensor_height").value(unsigned{m.sensor_height()});
  j.end_object();
}

void to_json(common::JsonWriter& j, const msgs::Features& m) {
  j.begin_object();
  j.key("trace");
  to_json(j, m.trace());
  point(j, "target", m.target());
  point(j, "tip", m.tip());
  j.key("target_radius_px").value(m.target_radius_px());
  j.key("processing_ns").value(m.processing_ns());
  j.key("tracker_seq").value(m.tracker_seq());
  j.end_object();
}

void to_json(common::JsonWriter& j, const msgs::JointState& m) {
  j.begin_object();
  j.key("last_applied");
  to_json(j, m.last_applied());
  j.key("seq").value(m.seq());
  j.key("stamp_ns").value(m.stamp_ns());
  j.key("model_hash").value(m.model_hash());
  j.key("count").value(unsigned{m.count()});
  doubles(j, "q", m.q(), m.count());
  doubles(j, "qdot", m.qdot(), m.count());
  doubles(j, "effort", m.effort(), m.count());
  j.key("grip_opening").value(m.grip_opening());
  j.key("grip_force").value(m.grip_force());
  j.key("passive_angle").value(m.passive_angle());
  j.end_object();
}

void to_json(common::JsonWriter& j, const msgs::JointCommand& m) {
  j.begin_object();
  j.key("trace");
  to_json(j, m.trace());
  j.key("incarnation").value(m.incarnation());
  j.key("seq").value(m.seq());
  j.key("model_hash").value(m.model_hash());
  j.key("count").value(unsigned{m.count()});
  j.key("mode").value(m.mode());
  doubles(j, "qdot_d", m.qdot_d(), m.count());
  doubles(j, "q_d", m.q_d(), m.count());
  j.key("grip_force").value(m.grip_force());
  j.key("close").value(m.close());
  // Printed although always 0: echo shows every IDL field, so a reader can check the
  // padding that keeps the type's wire size its size in memory.
  j.key("tail_pad").begin_array();
  for (const std::uint8_t b : m.tail_pad()) j.value(unsigned{b});
  j.end_array();
  j.end_object();
}

void to_json(common::JsonWriter& j, const msgs::ServoStatus& m) {
  j.begin_object();
  j.key("trace");
  to_json(j, m.trace());
  j.key("trial_id").value(m.trial_id());
  j.key("stamp_ns").value(m.stamp_ns());
  j.key("strategy").value(static_cast<int>(m.strategy()));
  j.key("phase").value(unsigned{m.phase()});
  j.key("contact").value(static_cast<int>(m.contact()));
  j.key("grasp").value(static_cast<int>(m.grasp()));
  j.key("error_u").value(m.error_u());
  j.key("error_v").value(m.error_v());
  j.key("gain").value(m.gain());
  j.key("damping").value(m.damping());
  j.key("min_singular_value").value(m.min_singular_value());
  j.key("grip_force").value(m.grip_force());
  j.key("stale_features").value(m.stale_features());
  j.key("saturated").value(m.saturated());
  j.key("reason").value(m.reason().to_string());
  j.end_object();
}

void to_json(common::JsonWriter& j, const msgs::GroundTruth& m) {
  j.begin_object();
  j.key("trial_id").value(m.trial_id());
  j.key("seed").value(m.seed());
  j.key("step").value(m.step());
  j.key("frame_seq").value(m.frame_seq());
  j.key("sim_time").value(m.sim_time());
  vec(j, "target_pos", m.target_pos());
  vec(j, "target_vel", m.target_vel());
  vec(j, "tip_pos", m.tip_pos());
  vec(j, "tip_vel", m.tip_vel());
  j.key("target_visible").value(m.target_visible());
  j.key("target_u").value(m.target_u());
  j.key("target_v").value(m.target_v());
  j.key("tip_u").value(m.tip_u());
  j.key("tip_v").value(m.tip_v());
  j.key("passive_angle").value(m.passive_angle());
  j.key("passive_rate").value(m.passive_rate());
  j.key("contact").value(static_cast<int>(m.contact()));
  j.key("tip_on_table").value(m.tip_on_table());
  j.key("grip_force").value(m.grip_force());
  j.key("tip_gap").value(m.tip_gap());
  j.key("outcome").value(static_cast<int>(m.outcome()));
  j.key("first_visible_time").value(m.first_visible_time());
  j.key("outcome_time").value(m.outcome_time());
  j.end_object();
}

void to_json(common::JsonWriter& j, const msgs::Diagnostics& m) {
  j.begin_object();
  j.key("node").value(m.node().to_string());
  j.key("stamp_ns").value(m.stamp_ns());
  j.key("loop_iterations").value(m.loop_iterations());
  j.key("loop_overruns").value(m.loop_overruns());
  j.key("loop_period_us").value(m.loop_period_us());
  j.key("loop_lateness_p99_us").value(m.loop_lateness_p99_us());
  j.key("loop_lateness_max_us").value(m.loop_lateness_max_us());
  j.key("loop_lateness_buckets").begin_array();
  for (const auto b : m.loop_lateness_buckets()) j.value(b);
  j.end_array();
  j.key("loop_lateness_sum_s").value(m.loop_lateness_sum_s());
  j.key("topics").begin_array();
  for (const auto& t : m.topics()) {
    j.begin_object();
    j.key("topic").value(t.topic().to_string());
    j.key("samples").value(t.samples());
    j.key("deadline_missed").value(t.deadline_missed());
    j.key("liveliness_lost").value(t.liveliness_lost());
    j.key("liveliness_changes").value(t.liveliness_changes());
    j.key("samples_lost").value(t.samples_lost());
    j.key("malformed").value(t.malformed());
    j.end_object();
  }
  j.end_array();
  j.key("counters").begin_object();
  for (const auto& c : m.counters()) j.key(c.name().to_string()).value(c.value());
  j.end_object();
  j.end_object();
}

void to_json(common::JsonWriter& j, const msgs::TrialControl& m) {
  j.begin_object();
  j.key("trial_id").value(m.trial_id());
  j.key("command").value(m.command() == msgs::TRIAL_START ? "start" : "stop");
  j.key("scenario").value(m.scenario().to_string());
  j.key("seed").value(m.seed());
  j.key("stamp_ns").value(m.stamp_ns());
  j.end_object();
}

void to_json(common::JsonWriter& j, const msgs::EStop& m) {
  j.begin_object();
  j.key("engage").value(m.engage());
  j.key("seq").value(m.seq());
  j.key("stamp_ns").value(m.stamp_ns());
  j.key("source").value(m.source().to_string());
  j.key("reason").value(m.reason().to_string());
  j.end_object();
}

}  // namespace tweezers::topic
