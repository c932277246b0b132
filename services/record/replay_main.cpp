// tweezers-replay: publishes a recording's topics again, at the recorded pace (--rate X
// scales it; 0 = as fast as possible) or in lockstep with a tracker and a servo: each
// frame goes out once the previous frame's vision/features and hand/joint_command came
// back, so a lockstep recording replayed into the same tracker and servo code gives back
// the same features and commands.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <exception>
#include <map>
#include <memory>
#include <thread>

#include "common/cli.hpp"
#include "common/clock.hpp"
#include "common/json.hpp"
#include "common/log.hpp"
#include "common/run_main.hpp"
#include "runtime/options.hpp"
#include "runtime/shutdown.hpp"
#include "services/record/catalog.hpp"
#include "services/record/lockstep_queue.hpp"
#include "services/record/mcap_reader.hpp"
#include "services/record/record_options.hpp"
#include "services/record/replay_out.hpp"

namespace {

using namespace tweezers;
namespace rt = tweezers::runtime;
namespace rec = tweezers::record;
using std::chrono::milliseconds;

struct Options {
  std::string file;
  std::vector<std::string> topics;  // empty: every topic in the file
  double rate = 1.0;
  double start_s = 0.0, end_s = -1.0;
  bool lockstep = false;
  std::uint64_t answer_timeout_ns = 2'000'000'000ULL;
  double wait_s = 10.0;
};

// Waits for what a tracker and a servo send back for a frame, and for the servo's answer
// to a trial message.
class Answers {
 public:
  explicit Answers(rt::Node& node)
      : features_(node.make_reader<msgs::FeaturesPubSubType>(rt::topics::kFeatures,
                                                             rt::Role::kFeatures, {.depth = 64})),
        commands_(node.make_reader<msgs::JointCommandPubSubType>(
            rt::topics::kJointCommand, rt::Role::kCommand, {.depth = 64})),
        status_(node.make_reader<msgs::ServoStatusPubSubType>(rt::topics::kServoStatus,
                                                              rt::Role::kStatus, {.depth = 64})) {}
  // True once features and a command for frame_seq came (or until_ns passes: false).
  bool frame_answered(std::uint64_t frame_seq, std::uint64_t until_ns, rt::ShutdownSignal& s) {
    bool f = false, c = false;
    while (!(f && c) && common::monotonic_ns() < until_ns && !s.requested()) {
      features_.wait(milliseconds(1));
      while (features_.take(fm_)) f = f || fm_.trace().frame_seq() == frame_seq;
      while (commands_.take(cm_)) c = c || cm_.trace().frame_seq() == frame_seq;
    }
    return f && c;
  }
  bool trial_answered(std::uint64_t trial_id, std::uint64_t until_ns, rt::ShutdownSignal& s) {
    while (common::monotonic_ns() < until_ns && !s.requested()) {
      status_.wait(milliseconds(5));
      while (status_.take(sm_)) {
        if (sm_.trial_id() == trial_id) return true;
      }
    }
    return false;
  }
  bool ready() const { return features_.matched() > 0 && commands_.matched() > 0; }

 private:
  rt::Reader<msgs::FeaturesPubSubType> features_;
  rt::Reader<msgs::JointCommandPubSubType> commands_;
  rt::Reader<msgs::ServoStatusPubSubType> status_;
  msgs::Features fm_;
  msgs::JointCommand cm_;
  msgs::ServoStatus sm_;
};

struct Replay {
  std::map<std::string, std::unique_ptr<rec::OutBase>> outs;
  std::map<std::uint16_t, const rec::TopicInfo*> channel_topic;
  std::uint64_t misses = 0, trial_misses = 0, undecodable = 0;
};

// Lockstep: publishes one message and waits for what answers it.
void publish_lockstep(const rec::TopicInfo& t, const std::uint8_t* data, std::size_t size,
                      Replay& r, Answers& answers, const Options& o, rt::ShutdownSignal& s) {
  if (!r.outs.at(t.topic)->publish(data, size)) return;
  const std::uint64_t until = common::monotonic_ns() + o.answer_timeout_ns;
  if (t.kind == rec::TopicKind::kFrame) {
    if (!answers.frame_answered(rec::frame_seq_of(data, size), until, s)) ++r.misses;
  } else if (t.kind == rec::TopicKind::kTrial) {
    if (!answers.trial_answered(rec::trial_id_of(data, size), until, s)) ++r.trial_misses;
  }
}

// Publishes the file's messages, paced by log time, or in lockstep (joint states from the
// feed, each before the frames stamped at or after it).
class Player {
 public:
  Player(const Options& o, Replay& r, Answers* answers, rec::JointStateFeed* feed,
         rt::ShutdownSignal& s)
      : o_(o), r_(r), answers_(answers), feed_(feed), s_(s) {}
  bool on_message(const rec::ChannelInfo& c, const rec::MessageView& m) {
    if (s_.requested()) return false;
    if (!have_first_) first_log_ = m.log_time, have_first_ = true;
    const auto it = r_.channel_topic.find(c.id);
    if (it == r_.channel_topic.end()) return true;
    const rec::TopicInfo& t = *it->second;
    const double at_s =
        static_cast<double>(static_cast<std::int64_t>(m.log_time - first_log_)) * 1e-9;
    // A lockstep recording's frames and joint states are on the image clock, behind the
    // wall-clock stamps of the rest: without --start nothing is skipped for that.
    if (o_.start_s > 0 && at_s < o_.start_s) return true;
    if (o_.end_s >= 0 && at_s > o_.end_s) return false;
    if (answers_ == nullptr) {
      pace(m.log_time);
      r_.outs.at(t.topic)->publish(m.data, m.size);
      return true;
    }
    if (t.kind == rec::TopicKind::kJointState) return true;  // from the feed
    if (t.kind == rec::TopicKind::kFrame) {
      feed_->take_until(rec::frame_exposure_of(m.data, m.size), [&](const rec::Pending& p) {
        publish_lockstep(*joint_state_, p.data.data(), p.data.size(), r_, *answers_, o_, s_);
      });
    }
    publish_lockstep(t, m.data, m.size, r_, *answers_, o_, s_);
    return true;
  }
  void finish() {
    if (feed_ == nullptr || joint_state_ == nullptr) return;
    feed_->take_rest([&](const rec::Pending& p) {
      publish_lockstep(*joint_state_, p.data.data(), p.data.size(), r_, *answers_, o_, s_);
    });
  }
  void set_joint_state_topic(const rec::TopicInfo* t) { joint_state_ = t; }

 private:
  // Sleeps until the message's recorded offset from the first one played, over --rate.
  void pace(std::uint64_t log_time) {
    if (o_.rate <= 0) return;
    if (!pacing_) {
      pacing_ = true;
      log0_ = log_time;
      wall0_ = common::monotonic_ns();
      return;
    }
    if (log_time <= log0_) return;
    const auto offset = static_cast<std::uint64_t>(static_cast<double>(log_time - log0_) / o_.rate);
    common::sleep_until_ns(wall0_ + offset);
  }
  const Options& o_;
  Replay& r_;
  Answers* answers_;
  rec::JointStateFeed* feed_;
  rt::ShutdownSignal& s_;
  const rec::TopicInfo* joint_state_ = nullptr;
  bool have_first_ = false, pacing_ = false;
  std::uint64_t first_log_ = 0, log0_ = 0, wall0_ = 0;
};

// Lockstep's first pass: every joint state of the file, in stamp order.
void read_joint_states(const std::string& file, const Replay& r, rec::JointStateFeed& feed) {
  rec::McapReader reader(file);
  rec::McapReader::Handlers h;
  h.on_message = [&](const rec::ChannelInfo& c, const rec::MessageView& m) {
    const auto it = r.channel_topic.find(c.id);
    if (it != r.channel_topic.end() && it->second->kind == rec::TopicKind::kJointState) {
      feed.add(rec::joint_state_stamp_of(m.data, m.size), m.data, m.size);
    }
    return true;
  };
  reader.read(h);
  feed.seal();
}

Options read_options(const common::Cli& cli) {
  Options o;
  if (cli.positionals().size() != 1) throw common::CliError("give one FILE.mcap");
  o.file = cli.positionals()[0];
  if (cli.has("topics")) o.topics = rec::parse_topics(cli.get("topics"));
  o.rate = cli.get_double("rate");
  if (o.rate < 0) throw common::CliError("--rate must be >= 0 (0: as fast as possible)");
  o.start_s = cli.get_double("start");
  if (cli.has("end")) o.end_s = cli.get_double("end");
  if (o.start_s < 0 || (cli.has("end") && o.end_s < o.start_s)) {
    throw common::CliError("--start must be >= 0 and --end >= --start");
  }
  o.lockstep = cli.has("lockstep");
  const double timeout_ms = cli.get_double("answer-timeout-ms");
  if (!(timeout_ms > 0 && timeout_ms <= 60000)) {
    throw common::CliError("--answer-timeout-ms must be in (0, 60000]");
  }
  o.answer_timeout_ns = static_cast<std::uint64_t>(timeout_ms * 1e6);
  o.wait_s = cli.get_double("wait");
  return o;
}

// Every channel of the file, so that every writer exists, and is matched, before anything
// is published: from the summary, or (a file cut short has none) from a pass over the data
// section. tweezers-record declares its channels before the first message, other writers
// where each channel's first message goes, inside a chunk.
std::map<std::uint16_t, rec::ChannelInfo> channels_of(const std::string& file) {
  rec::McapReader reader(file);
  if (!reader.read_summary({})) {
    rec::McapReader::Handlers h;
    h.on_message = [](const rec::ChannelInfo&, const rec::MessageView&) { return true; };
    reader.read(h);
  }
  return {reader.channels().begin(), reader.channels().end()};
}

void wait_for_readers(Replay& r, Answers* answers, double wait_s, common::Logger& log,
                      rt::ShutdownSignal& s) {
  const std::uint64_t until = common::monotonic_ns() + static_cast<std::uint64_t>(wait_s * 1e9);
  const auto all_matched = [&] {
    for (const auto& [topic, out] : r.outs) {
      if (out->matched() == 0) return false;
    }
    return answers == nullptr || answers->ready();
  };
  while (!all_matched() && common::monotonic_ns() < until && !s.requested()) {
    std::this_thread::sleep_for(milliseconds(20));
  }
  for (const auto& [topic, out] : r.outs) {
    if (out->matched() == 0)
      log.warn("%s: no reader after %.1f s; publishing anyway", topic.c_str(), wait_s);
  }
  // Discovery is two-sided: give the readers' side of the match a moment too.
  std::this_thread::sleep_for(milliseconds(300));
}

void print_report(const Replay& r, const rec::ReadResult& res, double secs, bool json) {
  common::JsonWriter j;
  j.begin_object();
  j.key("seconds").value(secs);
  j.key("lockstep_misses").value(r.misses);
  j.key("trial_misses").value(r.trial_misses);
  j.key("file_truncated").value(res.truncated);
  j.key("file_error").value(res.error);
  j.key("topics").begin_object();
  for (const auto& [topic, out] : r.outs) {
    j.key(topic).begin_object().key("published").value(out->published);
    j.key("failed").value(out->failed).end_object();
    if (!json) {
      std::printf("%-20s published %8llu  failed %6llu\n", topic.c_str(),
                  static_cast<unsigned long long>(out->published),
                  static_cast<unsigned long long>(out->failed));
    }
  }
  j.end_object().end_object();
  if (json) {
    std::puts(j.str().c_str());
  } else {
    std::printf("%.2f s, %llu lockstep misses, %llu trial messages unanswered%s\n", secs,
                static_cast<unsigned long long>(r.misses),
                static_cast<unsigned long long>(r.trial_misses),
                res.truncated ? " (the file ends early: an interrupted recording)" : "");
  }
}

int run(const common::Cli& cli, common::Logger& log, rt::ShutdownSignal& shutdown) {
  Options o = read_options(cli);
  rt::NodeOptions node_options = rt::node_options(cli);
  if (o.lockstep) node_options.deadlines.camera_rate_hz = 0.0;  // lockstep has no deadlines
  const auto channels = channels_of(o.file);
  rt::Node node(node_options, log);
  Replay r;  // after the node: its writers go first
  for (const auto& [id, c] : channels) {
    const rec::TopicInfo* t = rec::find_topic(c.topic);
    if (t == nullptr || c.message_encoding != "cdr") {
      log.warn("%s: not a topic of this pipeline (or not CDR); not replayed", c.topic.c_str());
      continue;
    }
    if (!o.topics.empty() &&
        std::find(o.topics.begin(), o.topics.end(), c.topic) == o.topics.end()) {
      continue;
    }
    r.channel_topic[id] = t;
    if (!r.outs.count(t->topic)) r.outs[t->topic] = rec::make_out(node, *t);
  }
  if (r.outs.empty()) throw std::runtime_error(o.file + ": none of the requested topics is in it");
  std::unique_ptr<Answers> answers;
  if (o.lockstep) answers = std::make_unique<Answers>(node);
  wait_for_readers(r, answers.get(), o.wait_s, log, shutdown);

  rec::JointStateFeed feed;
  if (o.lockstep) read_joint_states(o.file, r, feed);
  const std::uint64_t t0 = common::monotonic_ns();
  Player player(o, r, answers.get(), o.lockstep ? &feed : nullptr, shutdown);
  player.set_joint_state_topic(rec::find_topic(rt::topics::kJointState));
  rec::McapReader reader(o.file);
  rec::McapReader::Handlers h;
  h.on_message = [&](const rec::ChannelInfo& c, const rec::MessageView& m) {
    return player.on_message(c, m);
  };
  const rec::ReadResult res = reader.read(h);
  player.finish();
  std::this_thread::sleep_for(milliseconds(200));  // the last samples reach their readers
  print_report(r, res, static_cast<double>(common::monotonic_ns() - t0) * 1e-9, cli.has("json"));
  if (res.truncated) log.warn("%s", res.truncation.c_str());
  if (!res.error.empty()) {
    log.error("%s", res.error.c_str());  // names the file and the offset
    return 1;
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  rt::ShutdownSignal shutdown;
  common::Cli cli("tweezers-replay",
                  "Publishes a tweezers-record file's topics again: at the recorded pace, "
                  "faster, or in lockstep with a tracker and a servo.");
  rt::add_node_options(cli, "replay", "");
  cli.positional("FILE.mcap", "the recording")
      .option("topics", "T1,T2", "topics to publish (default: every topic in the file)")
      .option("rate", "X", "pace: X times the recorded rate (0: as fast as possible)", "1")
      .option("start", "S", "skip the first S seconds of the recording", "0")
      .option("end", "S", "stop S seconds into the recording")
      .flag("lockstep",
            "publish each frame once the previous frame's vision/features and "
            "hand/joint_command came back (and each system/trial once servo/status answers)")
      .option("answer-timeout-ms", "MS", "lockstep: how long to wait for an answer", "2000")
      .option("wait", "S", "how long to wait for subscribers before publishing", "10")
      .flag("json", "print the report as JSON")
      .epilog(
          "Exit codes: 0 replayed, 1 unreadable file or set-up failure, 2 usage error.\n"
          "Example: tweezers-replay run.mcap --domain 13 --lockstep "
          "--topics camera/frame,hand/joint_state,system/trial");
  if (auto rc = cli.parse(argc, argv)) return *rc;
  common::Logger log("replay");
  return common::run_main(log, [&]() -> int {
    rt::configure_logger(cli, log);
    return run(cli, log, shutdown);
  });
}
